/* bench_loops.c — the timed loops (see bench_loops.h). */
#include "bench_loops.h"

#define BENCH_LOOP_ATTR __attribute__((noinline, noclone))

BENCH_LOOP_ATTR uint32_t BenchRunLoop_f32(BenchUpdateFn_f32 fn, ConeattState_f32 *state,
                                          const ConeattVector3_f32 *rates, uint32_t n)
{
    uint32_t bad = 0u;
    uint32_t i;
    for (i = 0u; i < n; i++) {
        if (fn(state, &rates[i]) != CONEATT_OK) {
            bad++;
        }
    }
    return bad;
}

BENCH_LOOP_ATTR uint32_t BenchRunLoopQuat(BenchUpdateFnQuat fn, BaselineQuatState *state,
                                          const ConeattVector3_f32 *rates, uint32_t n)
{
    uint32_t bad = 0u;
    uint32_t i;
    for (i = 0u; i < n; i++) {
        if (fn(state, &rates[i]) != CONEATT_OK) {
            bad++;
        }
    }
    return bad;
}

BENCH_LOOP_ATTR ConeattStatus BenchNullUpdate_f32(ConeattState_f32 *state,
                                                  const ConeattVector3_f32 *rates)
{
    (void)state;
    (void)rates;
    return CONEATT_OK;
}

BENCH_LOOP_ATTR ConeattStatus BenchNullUpdateQuat(BaselineQuatState *state,
                                                  const ConeattVector3_f32 *rates)
{
    (void)state;
    (void)rates;
    return CONEATT_OK;
}

BENCH_LOOP_ATTR uint32_t BenchRunInitLoop_f32(BenchUpdateFn_f32 fn, ConeattState_f32 *state,
                                              const ConeattSettings_f32 *settings,
                                              const ConeattVector3_f32 *rates, uint32_t n)
{
    uint32_t bad = 0u;
    uint32_t i;
    for (i = 0u; i < n; i++) {
        if (ConeattInitialise_f32(state, settings) != CONEATT_OK) {
            bad++;
        }
        if (fn(state, &rates[i]) != CONEATT_OK) {
            bad++;
        }
    }
    return bad;
}

#if defined(CONEATT_ENABLE_F64)
BENCH_LOOP_ATTR uint32_t BenchRunLoop_f64(BenchUpdateFn_f64 fn, ConeattState_f64 *state,
                                          const ConeattVector3_f64 *rates, uint32_t n)
{
    uint32_t bad = 0u;
    uint32_t i;
    for (i = 0u; i < n; i++) {
        if (fn(state, &rates[i]) != CONEATT_OK) {
            bad++;
        }
    }
    return bad;
}

BENCH_LOOP_ATTR ConeattStatus BenchNullUpdate_f64(ConeattState_f64 *state,
                                                  const ConeattVector3_f64 *rates)
{
    (void)state;
    (void)rates;
    return CONEATT_OK;
}
#endif
