/*
 * sample_sequencer.c — the gyro sample sequence policy, see sample_sequencer.h.
 */
#include "sample_sequencer.h"

#include <stddef.h>
#include <string.h>

#define HALF_RANGE 0x7FFFFFFFu /* sequence differences above this are "behind" */

void SequencerInitialise(Sequencer *s, const SequencerSettings *settings)
{
    (void)memset(s, 0, sizeof(*s));
    s->settings = *settings;
}

/* Samples at offsets accountedAhead+1 .. upTo-1 after lastSequence are newly known lost. */
static uint32_t NewlyLost(const Sequencer *s, uint32_t upTo)
{
    return (upTo > s->accountedAhead + 1u) ? (upTo - 1u - s->accountedAhead) : 0u;
}

static void Offer(Sequencer *s, uint32_t sequence, const ConeattVector3_f32 *rates, bool first,
                  uint32_t fills)
{
    s->active = true;
    s->first = first;
    s->offeredFill = false;
    s->sequence = sequence;
    s->rates = *rates;
    s->from = s->lastRates;
    s->fillsLeft = fills;
    s->fillIndex = 0u;
    s->intervals = fills + 1u;
}

SequencerPlan SequencerPush(Sequencer *s, uint32_t sequence, bool fault,
                            const ConeattVector3_f32 *rates)
{
    SequencerPlan plan;
    const uint32_t diff = sequence - s->lastSequence;
    (void)memset(&plan, 0, sizeof(plan));
    s->active = false;
    if (fault) {
        if (s->haveLast && (diff >= 1u) && (diff <= HALF_RANGE)) {
            plan.lost = NewlyLost(s, diff);
            if (diff > s->accountedAhead) {
                s->accountedAhead = diff; /* will be filled like a lost sample */
            }
        }
        return plan;
    }
    if (!s->haveLast) {
        Offer(s, sequence, rates, true, 0u);
        plan.feed = true;
        return plan;
    }
    if (diff == 0u) {
        plan.duplicate = true;
        return plan;
    }
    if (diff > HALF_RANGE) {
        plan.outOfOrder = true;
        s->backwardRun++;
        if (s->backwardRun == s->settings.resyncAfterOutOfOrder) {
            /* a restarted source and old frames replayed look alike: the run is reported once,
             * never adopted (a replay would rewind the roll for good); a real restart is
             * announced by CONFIGURE/RESET, which starts a new stream */
            plan.resync = true;
        }
        return plan;
    }
    s->backwardRun = 0u;
    if ((diff - 1u) > s->settings.maxGapFillSamples) {
        /* too far ahead to fill: believed only when resyncAfterOutOfOrder consecutive samples
         * continue it (a frame delivered early, ahead of frames still to come, or one forged
         * far ahead, must not break the time base; a source that really skipped continues) */
        if ((s->aheadRun > 0u) && (sequence == s->aheadNext)) {
            s->aheadRun++;
        } else {
            s->aheadRun = 1u;
        }
        s->aheadNext = sequence + 1u;
        if (s->aheadRun < s->settings.resyncAfterOutOfOrder) {
            plan.heldAhead = true;
            return plan;
        }
        plan.largeGap = true;
        plan.lost = NewlyLost(s, diff);
    } else if (diff > 1u) {
        plan.lost = NewlyLost(s, diff);
        plan.fills = diff - 1u;
    } else {
        /* the next one */
    }
    s->aheadRun = 0u;
    Offer(s, sequence, rates, false, plan.fills);
    plan.feed = true;
    return plan;
}

bool SequencerNext(Sequencer *s, ConeattVector3_f32 *rates, bool *substitute)
{
    if (!s->active) {
        return false;
    }
    if (s->fillIndex < s->fillsLeft) {
        const uint32_t j = s->fillIndex + 1u;
        const float t = (float)j / (float)s->intervals;
        rates->x = s->from.x + (s->rates.x - s->from.x) * t;
        rates->y = s->from.y + (s->rates.y - s->from.y) * t;
        rates->z = s->from.z + (s->rates.z - s->from.z) * t;
        s->offered = *rates;
        s->offeredFill = true;
        *substitute = true;
        return true;
    }
    *rates = s->rates;
    s->offeredFill = false;
    *substitute = false;
    return true;
}

void SequencerDone(Sequencer *s, bool accepted)
{
    if (!s->active) {
        return;
    }
    if (!accepted) {
        if (!s->first) {
            /* the rest of the gap and this sample stay missing (already counted) */
            s->accountedAhead = s->sequence - s->lastSequence;
        }
        s->active = false;
        return;
    }
    if (s->offeredFill) {
        s->lastSequence++;
        s->lastRates = s->offered;
        s->accountedAhead = (s->accountedAhead > 0u) ? s->accountedAhead - 1u : 0u;
        s->fillIndex++;
        return;
    }
    if (s->first) {
        s->haveLast = true;
        s->backwardRun = 0u;
    }
    s->lastSequence = s->sequence;
    s->lastRates = s->rates;
    s->accountedAhead = 0u;
    s->active = false;
}

uint32_t SequencerTailLost(const Sequencer *s, uint32_t samplesSent, bool anyFed)
{
    const uint32_t expected = s->haveLast ? s->lastSequence + 1u : 0u;
    const uint32_t tail = samplesSent - expected;
    if ((s->haveLast || !anyFed) && (tail <= HALF_RANGE) && (tail > 0u)) {
        const uint32_t counted = (s->accountedAhead < tail) ? s->accountedAhead : tail;
        return tail - counted;
    }
    return 0u;
}
