/*
 * sample_sequencer.h — the firmware's gyro sample sequence policy, pure: no HAL, no CAN, no
 * library call, so every case is testable with plain values (tests/unit/test_fw_sequencer.c).
 *
 * Per sample (sequence numbers from HalGyroSample.sequence, modulo 2^32):
 *   next expected   -> fed;
 *   ahead by g+1    -> g samples lost: g <= maxGapFillSamples: g substitutes interpolated linearly
 *                      between the last fed sample and this one are fed first (the RK4 time step
 *                      stays 2/fs); a longer gap is not filled, and is believed only when
 *                      resyncAfterOutOfOrder consecutive samples continue it (heldAhead until
 *                      then: dropped, not fed; the one that confirms it is fed, largeGap: time
 *                      base compromised). A frame delivered early, ahead of frames still to come
 *                      (seen on vcan under a flood), or a single frame forged far ahead, then
 *                      costs a few filled samples instead of the time base;
 *   same as last    -> duplicate, dropped;
 *   behind          -> out of order (its slot was already filled), dropped; a run of
 *                      resyncAfterOutOfOrder in a row is reported once (resync) but never
 *                      adopted: old frames replayed look exactly like a restarted source, so a
 *                      restart must be announced (CONFIGURE/RESET start a new stream);
 *   fault           -> not fed; counts as missing (filled by the next gap fill).
 * A sample the library rejects (SequencerDone(false)) counts as missing too.
 *
 * Use: plan = SequencerPush(...); count what the plan says; then
 *      while (SequencerNext(&s, &rates, &substitute)) { ok = feed(rates); SequencerDone(&s, ok); }
 */
#ifndef SAMPLE_SEQUENCER_H
#define SAMPLE_SEQUENCER_H

#include <stdbool.h>
#include <stdint.h>

#include "coneatt.h"

typedef struct {
    uint32_t maxGapFillSamples;     /* longest gap filled by interpolation (samples) */
    uint32_t resyncAfterOutOfOrder; /* consecutive backward samples reported as a resync, and
                                     * consecutive samples that confirm a jump ahead beyond
                                     * maxGapFillSamples, >= 1 */
} SequencerSettings;

/* What one pushed sample means. */
typedef struct {
    uint32_t lost;  /* sequence numbers newly known lost (not yet counted) */
    uint32_t fills; /* substitutes that will be offered before the sample */
    bool duplicate;
    bool outOfOrder;
    bool resync;    /* resyncAfterOutOfOrder backward samples in a row (also outOfOrder): a
                    * restart or a replay, reported only, the stream is not taken from here */
    bool largeGap;  /* a gap too long to fill, confirmed: not filled, the sample fed */
    bool heldAhead; /* too far ahead, not (yet) confirmed: dropped */
    bool feed;      /* the sample itself will be offered (after the fills) */
} SequencerPlan;

/* Caller-allocated; treat the fields as private (the firmware reads haveLast). */
typedef struct {
    SequencerSettings settings;
    bool haveLast;                /* a sample has been fed since the (re)start */
    uint32_t lastSequence;        /* sequence of the last sample fed (or substituted) */
    ConeattVector3_f32 lastRates; /* its rates (rad/s) */
    uint32_t accountedAhead;      /* offsets after lastSequence already counted as missing */
    uint32_t backwardRun;         /* consecutive out-of-order samples */
    uint32_t aheadRun;            /* consecutive samples continuing an unconfirmed far jump */
    uint32_t aheadNext;           /* the sequence that would continue it */
    /* the sample being offered */
    bool active;
    bool first;       /* fed as the first sample of a stream */
    bool offeredFill; /* the last offer was a substitute */
    uint32_t sequence;
    ConeattVector3_f32 rates;
    ConeattVector3_f32 from;    /* interpolation start: lastRates at the push */
    ConeattVector3_f32 offered; /* the last substitute offered */
    uint32_t fillsLeft;
    uint32_t fillIndex; /* 1 .. fills */
    uint32_t intervals; /* fills + 1 */
} Sequencer;

void SequencerInitialise(Sequencer *s, const SequencerSettings *settings);

/* Classifies one sample (fault: the sensor flagged it invalid, rates not used). */
SequencerPlan SequencerPush(Sequencer *s, uint32_t sequence, bool fault,
                            const ConeattVector3_f32 *rates);

/* The next rates to feed for the pushed sample (*substitute: an interpolated fill); false when
 * nothing is left. Every offer must be answered with SequencerDone before the next call. */
bool SequencerNext(Sequencer *s, ConeattVector3_f32 *rates, bool *substitute);

/* The outcome of the last offer: accepted (fed), or refused (missing: the rest of the gap and the
 * sample are then given up, to be filled by the next gap fill). */
void SequencerDone(Sequencer *s, bool accepted);

/* At the end of the run, samples the source says it sent (samplesSent = last sequence + 1) that
 * were never seen and not yet counted lost. anyFed: the library took a sample since (re)start. */
uint32_t SequencerTailLost(const Sequencer *s, uint32_t samplesSent, bool anyFed);

#endif /* SAMPLE_SEQUENCER_H */
