/*
 * bench_input.h — the gyro stream the benchmarks time: the paper's static coning with spin, eq. (2),
 * sampled at fs, optionally with a scale-factor error k on every axis (measured = (1 + k)·true).
 *
 *   δ1 = φ0 + Ω t, δ2 = α, δ3 = ω0 t, φ = δ1 − δ3 = φ0 + (Ω − ω0) t   (φ0 = 0 by default)
 *   ωx = Ω(cos α − 1) + ω0,  ωy = −Ω cos φ sin α,  ωz = −Ω sin φ sin α
 *
 * Computed in double and rounded once to float for the float32 runs, on host and target alike, so
 * every image times the same kind of data (the trig of newlib and glibc may differ by an ulp; that
 * changes no code path of the library).
 */
#ifndef BENCH_INPUT_H
#define BENCH_INPUT_H

#include <stdint.h>

#include "coneatt.h"

typedef struct {
    double spinDps;   /* ω0 */
    double coningDps; /* Ω */
    double alphaDeg;  /* α: half cone angle = nutation */
    double rateHz;    /* fs */
    double scale;     /* k on all three axes */
    double phaseDeg;  /* φ at t = 0 (δ1(0) = φ(0), δ3(0) = 0); 0 in the default workload */
} BenchMotion;

/* The workload every timing figure uses: the paper's S7/S15 motion (ω0 = 1440 °/s, Ω = 180 °/s,
 * α = 5°) at 1 kHz with k = 1e-3. */
void BenchMotionDefault(BenchMotion *m);

/* Eq. (2) at sample `index` (t = index / fs), including the scale error (rad/s). */
void BenchRatesAt(const BenchMotion *m, uint64_t index, double w[3]);

/* Truth at sample `index`: δ1, δ2, δ3 (rad; δ1 and δ3 as totals). */
void BenchTruthAt(const BenchMotion *m, uint64_t index, double cone[3]);

/* Fills out[0..n-1] with samples first .. first+n-1, rounded to float. */
void BenchFillInput_f32(const BenchMotion *m, uint64_t first, uint32_t n, ConeattVector3_f32 *out);

#if defined(CONEATT_ENABLE_F64)
/* The same samples in double (no rounding to float). */
void BenchFillInput_f64(const BenchMotion *m, uint64_t first, uint32_t n, ConeattVector3_f64 *out);
#endif

#endif /* BENCH_INPUT_H */
