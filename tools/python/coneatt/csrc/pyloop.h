/*
 * pyloop.h — the C side of the coneatt Python binding: one call feeds N gyro samples to the
 * library (the loop runs in C) through the firmware's sample sequencer, and writes the attitude
 * after every input row into caller-allocated arrays (numpy buffers).
 *
 * Host code of the Python package (tools/python/coneatt); it uses only the public API of
 * lib/coneatt (coneatt.h). Compiled by cffi (API mode) together with the library sources.
 *
 * The attitude is read (ConeattGetAttitude) only after a row that may have moved it: the
 * library moves it when it completes an RK4 step, at its 3rd, 5th, 7th ... accepted sample
 * (coneatt.h); other rows repeat the previous row's values.
 *
 * Sequencer: the firmware's own, firmware/sample_sequencer.h (SequencerPush/Next/Done, the policy
 * firmware/app.c ProcessSample runs; the binding's samples carry no gyro fault), so there is one
 * source of the gap policy:
 *   * rows carry sequence numbers (uint32, wrapping); without them row i has number i + offset;
 *   * a gap of 1..maxGapFill missing numbers is filled by linear interpolation (t = j/(gap+1))
 *     between the last accepted sample and this one, each fill fed to the library, counted as
 *     filled; a longer gap is flagged (largeGaps), not filled: the time base is broken from there
 *     and this sample is fed as the next one;
 *   * a repeated number is dropped (duplicates); an older one is dropped (outOfOrder) and after
 *     resyncAfter consecutive older numbers the stream is taken from there (resyncs);
 *   * a sample the library rejects (non-finite, out of range) counts as missing and is filled by
 *     the next gap fill.
 * The f32 twin feeds the sequencer's fills as they are (bit for bit the firmware's); the f64 and
 * q31 twins take the sequencer's decisions and compute the same interpolation in double, from
 * the last accepted sample in double (a float fill would cost them their precision).
 */
#ifndef CONEATT_PYLOOP_H
#define CONEATT_PYLOOP_H

#include <stdint.h>

#include "coneatt.h"
#include "sample_sequencer.h"

/* per-row flags */
#define CPY_FLAG_FILLED       1u  /* a gap before this row was filled by interpolation */
#define CPY_FLAG_LARGE_GAP    2u  /* a gap before this row was too long: not filled */
#define CPY_FLAG_DUPLICATE    4u  /* row dropped: sequence number already fed */
#define CPY_FLAG_OUT_OF_ORDER 8u  /* row dropped: sequence number older than the last fed */
#define CPY_FLAG_RESYNC       16u /* the stream was re-taken at this row */
#define CPY_FLAG_REJECTED     32u /* the library refused this row's sample (status says why) */
#define CPY_FLAG_FILL_FAILED  64u /* the library refused a fill sample before this row */

/* row status when the row's own sample never reached the library (dropped) */
#define CPY_STATUS_DROPPED (-1)

typedef struct {
    uint64_t rows;     /* input rows consumed */
    uint64_t fed;      /* samples the library accepted (fills included) */
    uint64_t filled;   /* of those, interpolated fills */
    uint64_t lost;     /* sequence numbers seen missing */
    uint64_t rejected; /* library refusals (rows and fills) */
    uint64_t duplicates;
    uint64_t outOfOrder;
    uint64_t largeGaps;
    uint64_t resyncs;
} CpyCounters;

typedef struct {
    Sequencer sequencer; /* firmware/sample_sequencer.h: the policy and its state */
    double lastRates[3]; /* the last accepted sample or fill (rad/s), in double: the f64 and
                          * q31 twins' interpolation start */
    uint64_t accepted;   /* samples the library accepted since its initialisation (through
                          * CpyRun, or counted by the caller): tells when the attitude moves */
} CpySequencer;

/* Output arrays, each NULL or n long. */
typedef struct {
    uint32_t *index;        /* attitude sample index (library count, fills included) */
    double *precession;     /* δ1 total (rad) = 2π·rev + (angle + angleLow) */
    double *nutation;       /* δ2 (rad) */
    double *spin;           /* δ3 total (rad) */
    int32_t *precessionRev; /* δ1 whole revolutions */
    double *precessionRad;  /* δ1 wrapped part angle + angleLow (rad) */
    int32_t *spinRev;
    double *spinRad;
    int8_t *status;     /* the library's status for this row's sample, or CPY_STATUS_DROPPED */
    uint8_t *flags;     /* CPY_FLAG_* */
    uint64_t *fedAfter; /* samples the library accepted since initialisation, after this
                               * row (CpySequencer.accepted) */
} CpyOutputs;

void CpySequencerInitialise(CpySequencer *sq, uint32_t maxGapFill, uint32_t resyncAfter);

/* Feeds rows [0, n) (rates: n×3 row-major, rad/s; sequence: n numbers or NULL for
 * firstImplicit + i). stopOnError != 0: stop before the row whose own sample (or a fill before
 * it) the library refuses, and return that status (the row is not consumed: counters->rows tells
 * where it stopped; the library state is as after the previous row). Otherwise every row is
 * consumed and CONEATT_OK returned. A bad argument (NULL state/rates/counters) returns
 * CONEATT_ERR_NULL_POINTER. */
ConeattStatus CpyRun_f32(ConeattState_f32 *st, CpySequencer *sq, const float *rates,
                         const uint32_t *sequence, uint32_t firstImplicit, uint64_t n,
                         int32_t stopOnError, const CpyOutputs *out, CpyCounters *counters);
ConeattStatus CpyRun_f64(ConeattState_f64 *st, CpySequencer *sq, const double *rates,
                         const uint32_t *sequence, uint32_t firstImplicit, uint64_t n,
                         int32_t stopOnError, const CpyOutputs *out, CpyCounters *counters);

/* The fixed-point twin: rates as double rad/s, converted to Q20 (ConeattQ31RateFromRadps) at the
 * library's boundary; fills interpolated in double; the attitude written in rad (SI helpers). */
ConeattStatus CpyRun_q31(ConeattState_q31 *st, CpySequencer *sq, const double *rates,
                         const uint32_t *sequence, uint32_t firstImplicit, uint64_t n,
                         int32_t stopOnError, const CpyOutputs *out, CpyCounters *counters);

/* The bare C loop the binding is measured against (make bench): ConeattUpdate on every sample,
 * the attitude read after each one into the same outputs as CpyRun (index, totals, status).
 * Returns the number of samples the library accepted. */
uint64_t CpyBareLoop_f32(ConeattState_f32 *st, const float *rates, uint64_t n,
                         const CpyOutputs *out);

#endif /* CONEATT_PYLOOP_H */
