/*
 * baseline_quat.h — BENCHMARK BASELINE ONLY (an illustration, not the paper's method and not part
 * of the flight library): a conventional float32 quaternion strapdown attitude update with
 * two-sample coning compensation, the classic algorithm family of the paper's refs [4]–[8]
 * (Miller 1983; Lee et al. 1990; Ignagni 1996; ...).
 *
 * Per attitude update (every second gyro sample, the same cadence and the same three samples
 * k, k+1, k+2 as ConeattUpdate_f32):
 *   Δθ1 = (ω_k + ω_k+1)·Δt/2,  Δθ2 = (ω_k+1 + ω_k+2)·Δt/2      rate samples -> incremental angles
 *                                                              (trapezoid over one sample step)
 *   φ   = Δθ1 + Δθ2 + (2/3)·Δθ1 × Δθ2                          two-sample rotation vector
 *   q  <- q ⊗ [cos(|φ|/2), sin(|φ|/2)·φ/|φ|],  then q /= |q|   rotation-vector exponential
 * q rotates body vectors into the reference (cone) frame: q' = ½ q ⊗ (0, ω_body).
 * No input validation beyond what the arithmetic needs: it exists to be timed and scored.
 */
#ifndef BASELINE_QUAT_H
#define BASELINE_QUAT_H

#include <stdint.h>

#include "coneatt.h"

typedef struct {
    float q[4];                   /* w, x, y, z */
    float halfInterval;           /* Δt/2 (s) */
    ConeattVector3_f32 sampleK;   /* sample k */
    ConeattVector3_f32 sampleMid; /* sample k+1 */
    uint32_t samplesInStep;       /* 0, 1 or 2, as in the library */
    uint32_t sampleIndex;         /* index of the sample the attitude belongs to */
} BaselineQuatState;

/* q0: initial attitude (w, x, y, z), normalised here. */
void BaselineQuatInitialise(BaselineQuatState *s, float sampleRateHz, const float q0[4]);

/* Feeds one rate sample (rad/s); every second call advances q. Returns CONEATT_OK. */
ConeattStatus BaselineQuatUpdate(BaselineQuatState *s, const ConeattVector3_f32 *rates);

#endif /* BASELINE_QUAT_H */
