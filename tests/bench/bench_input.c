/* bench_input.c — eq. (2) sample stream for the benchmarks (see bench_input.h). */
#include "bench_input.h"

#include <math.h>

#define BENCH_PI  3.14159265358979323846
#define BENCH_DEG (BENCH_PI / 180.0)

void BenchMotionDefault(BenchMotion *m)
{
    m->spinDps = 1440.0;
    m->coningDps = 180.0;
    m->alphaDeg = 5.0;
    m->rateHz = 1000.0;
    m->scale = 1.0e-3;
    m->phaseDeg = 0.0;
}

/* φ = (Ω − ω0)·t wrapped to one turn before the trig: the difference frequency in turns per sample
 * times the index, with the whole turns taken out in double (exact for index < 2^53). */
static double PhaseRad(const BenchMotion *m, uint64_t index)
{
    const double turnsPerSample = (m->coningDps - m->spinDps) / 360.0 / m->rateHz;
    const double turns = turnsPerSample * (double)index + m->phaseDeg / 360.0;
    return (turns - floor(turns)) * 2.0 * BENCH_PI;
}

void BenchRatesAt(const BenchMotion *m, uint64_t index, double w[3])
{
    const double omega = m->coningDps * BENCH_DEG;
    const double spin = m->spinDps * BENCH_DEG;
    const double alpha = m->alphaDeg * BENCH_DEG;
    const double phase = PhaseRad(m, index);
    const double gain = 1.0 + m->scale;
    w[0] = gain * (omega * (cos(alpha) - 1.0) + spin);
    w[1] = gain * (-omega * cos(phase) * sin(alpha));
    w[2] = gain * (-omega * sin(phase) * sin(alpha));
}

void BenchTruthAt(const BenchMotion *m, uint64_t index, double cone[3])
{
    const double t = (double)index / m->rateHz;
    cone[0] = m->phaseDeg * BENCH_DEG + m->coningDps * BENCH_DEG * t;
    cone[1] = m->alphaDeg * BENCH_DEG;
    cone[2] = m->spinDps * BENCH_DEG * t;
}

void BenchFillInput_f32(const BenchMotion *m, uint64_t first, uint32_t n, ConeattVector3_f32 *out)
{
    uint32_t i;
    for (i = 0u; i < n; i++) {
        double w[3];
        BenchRatesAt(m, first + i, w);
        out[i].x = (float)w[0];
        out[i].y = (float)w[1];
        out[i].z = (float)w[2];
    }
}

#if defined(CONEATT_ENABLE_F64)
void BenchFillInput_f64(const BenchMotion *m, uint64_t first, uint32_t n, ConeattVector3_f64 *out)
{
    uint32_t i;
    for (i = 0u; i < n; i++) {
        double w[3];
        BenchRatesAt(m, first + i, w);
        out[i].x = w[0];
        out[i].y = w[1];
        out[i].z = w[2];
    }
}
#endif
