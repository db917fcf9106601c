/* bench_loops.c — the timed loops (see bench_loops.h). Each loop and each empty update is one
 * generator below, instantiated per state type, so every twin's loop is the same code. */
#include "bench_loops.h"

#define BENCH_LOOP_ATTR __attribute__((noinline, noclone))

/* uint32_t NAME(fn, state, rates, n): n calls fn(state, &rates[i]), returns how many failed */
#define BENCH_RUN_LOOP(NAME, FN, STATE, VEC)                                                       \
    BENCH_LOOP_ATTR uint32_t NAME(FN fn, STATE *state, const VEC *rates, uint32_t n)               \
    {                                                                                              \
        uint32_t bad = 0u;                                                                         \
        uint32_t i;                                                                                \
        for (i = 0u; i < n; i++) {                                                                 \
            if (fn(state, &rates[i]) != CONEATT_OK) {                                              \
                bad++;                                                                             \
            }                                                                                      \
        }                                                                                          \
        return bad;                                                                                \
    }

/* an update that does nothing: the call's own cost */
#define BENCH_NULL_UPDATE(NAME, STATE, VEC)                                                        \
    BENCH_LOOP_ATTR ConeattStatus NAME(STATE *state, const VEC *rates)                             \
    {                                                                                              \
        (void)state;                                                                               \
        (void)rates;                                                                               \
        return CONEATT_OK;                                                                         \
    }

BENCH_RUN_LOOP(BenchRunLoop_f32, BenchUpdateFn_f32, ConeattState_f32, ConeattVector3_f32)
BENCH_RUN_LOOP(BenchRunLoopQuat, BenchUpdateFnQuat, BaselineQuatState, ConeattVector3_f32)
BENCH_NULL_UPDATE(BenchNullUpdate_f32, ConeattState_f32, ConeattVector3_f32)
BENCH_NULL_UPDATE(BenchNullUpdateQuat, BaselineQuatState, ConeattVector3_f32)

BENCH_LOOP_ATTR uint32_t BenchRunInitialiseLoop_f32(BenchUpdateFn_f32 fn, ConeattState_f32 *state,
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
BENCH_RUN_LOOP(BenchRunLoop_f64, BenchUpdateFn_f64, ConeattState_f64, ConeattVector3_f64)
BENCH_NULL_UPDATE(BenchNullUpdate_f64, ConeattState_f64, ConeattVector3_f64)
#endif
