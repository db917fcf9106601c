/*
 * bench_loops.h — the timed loops. Each loop calls its update function through a pointer, so the
 * loop that calls the real update and the loop that calls the empty stand-in are the same machine
 * code: their difference is the work done inside the update (minus the stand-in's own body, which
 * the driver counts from the disassembly: `return CONEATT_OK;` = 2 instructions on Thumb and x86).
 * The loops live in their own translation unit and are noinline/noclone, so the compiler can
 * neither specialise them for a known pointer nor inline the stand-in.
 */
#ifndef BENCH_LOOPS_H
#define BENCH_LOOPS_H

#include <stdint.h>

#include "baseline_quat.h"
#include "coneatt.h"

typedef ConeattStatus (*BenchUpdateFn_f32)(ConeattState_f32 *state,
                                           const ConeattVector3_f32 *rates);
typedef ConeattStatus (*BenchUpdateFnQuat)(BaselineQuatState *state,
                                           const ConeattVector3_f32 *rates);

/* Calls fn(state, &rates[i]) for i = 0..n-1; returns the number of non-OK statuses. */
uint32_t BenchRunLoop_f32(BenchUpdateFn_f32 fn, ConeattState_f32 *state,
                          const ConeattVector3_f32 *rates, uint32_t n);
uint32_t BenchRunLoopQuat(BenchUpdateFnQuat fn, BaselineQuatState *state,
                          const ConeattVector3_f32 *rates, uint32_t n);

/* The empty stand-ins (same signatures, return CONEATT_OK). */
ConeattStatus BenchNullUpdate_f32(ConeattState_f32 *state, const ConeattVector3_f32 *rates);
ConeattStatus BenchNullUpdateQuat(BaselineQuatState *state, const ConeattVector3_f32 *rates);

/* n × {Initialise; fn(first sample)}: with fn = ConeattUpdate_f32 minus with fn =
 * BenchNullUpdate_f32 it gives the cost of the sample-storing call (the one that does not complete
 * an RK4 step). */
uint32_t BenchRunInitialiseLoop_f32(BenchUpdateFn_f32 fn, ConeattState_f32 *state,
                                    const ConeattSettings_f32 *settings,
                                    const ConeattVector3_f32 *rates, uint32_t n);

#if defined(CONEATT_ENABLE_F64)
typedef ConeattStatus (*BenchUpdateFn_f64)(ConeattState_f64 *state,
                                           const ConeattVector3_f64 *rates);
uint32_t BenchRunLoop_f64(BenchUpdateFn_f64 fn, ConeattState_f64 *state,
                          const ConeattVector3_f64 *rates, uint32_t n);
ConeattStatus BenchNullUpdate_f64(ConeattState_f64 *state, const ConeattVector3_f64 *rates);
#endif

#endif /* BENCH_LOOPS_H */
