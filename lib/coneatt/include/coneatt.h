/*
 * coneatt.h — cone-attitude update and radial-gyro roll correction for spinning bodies.
 *
 * Method: S. Zhang, X. Li, J. Yu, "Attitude correction method of spinning bodies based on radial
 * gyroscopes", Journal of Computers 31(5), 2020 (the "paper" below).
 *
 * Cone attitude (paper, Fig. 2): δ1 precession, δ2 nutation, δ3 spin (roll). Body axes: x is the
 * longitudinal (spin) axis, y and z the radial axes. Units: rad, rad/s, s, Hz.
 *
 * Usage (caller-allocated state, no malloc, no globals, no I/O):
 *     ConeattState_f32 st;
 *     ConeattSettings_f32 cfg = coneattSettingsDefault_f32;      // then edit fields
 *     if (ConeattInitialise_f32(&st, &cfg) != CONEATT_OK) { ... }
 *     for each gyro sample: status = ConeattUpdate_f32(&st, &rates);
 *     ConeattGetAttitude_f32(&st, &att);                          // cone attitude + total roll
 *
 * Integration: RK4 (paper eqs. 27–31) with a step of h = 2/fs over the samples k, k+1, k+2: the
 * sample k feeds K1, the middle sample k+1 feeds K2 and K3, sample k+2 feeds K4. This is the
 * classical RK4 with its (t, t+h/2, t+h) abscissae landing exactly on samples, so it keeps fourth
 * order on sampled rates without interpolating. The attitude therefore advances on every second
 * sample; ConeattGetAttitude reports the sample index it belongs to.
 *
 * Every function exists as a float32 twin (suffix _f32, for the target) and, where
 * CONEATT_ENABLE_F64 is defined (host builds), a float64 twin (_f64) compiled from the same source.
 * The declarations are generated from coneatt_api.inc; the names are:
 *     ConeattSettings_fXX, ConeattState_fXX, ConeattVector3_fXX, ConeattCone_fXX,
 *     ConeattAttitude_fXX, coneattSettingsDefault_fXX,
 *     ConeattInitialise_fXX, ConeattUpdate_fXX, ConeattGetAttitude_fXX, ConeattGetRollCorrection_fXX,
 *     ConeattBodyRatesFromCone_fXX (eq. 3), ConeattConeRatesFromBody_fXX (eq. 4).
 */
#ifndef CONEATT_H
#define CONEATT_H

#include <stdbool.h>
#include <stdint.h>

#include "coneatt_version.h"

/* One status enum for the whole library. Every error leaves the state exactly as it was. */
typedef enum {
    CONEATT_OK = 0,
    CONEATT_ERR_NULL_POINTER = 1,       /* a pointer argument was NULL */
    CONEATT_ERR_NOT_INITIALISED = 2,    /* state never initialised, or corrupted (guard word wrong,
                                         * a field out of range, NaN or ±Inf) */
    CONEATT_ERR_INVALID_SETTINGS = 3,   /* a settings field out of range or non-finite, or a derived
                                         * value (e.g. cot of the reference nutation) overflows */
    CONEATT_ERR_NON_FINITE_INPUT = 4,   /* a rate was NaN or ±Inf: sample dropped */
    CONEATT_ERR_SINGULAR_NUTATION = 5,  /* sin δ2 fell below the limit during the step: precession
                                         * undefined (eq. 4 divides by sin δ2); step dropped */
    CONEATT_ERR_INPUT_RANGE = 6         /* |rate| above settings.maxRateRadps, or the step would take
                                         * an angle beyond what the state can hold (non-finite, or
                                         * more revolutions than int32): sample dropped */
} ConeattStatus;

/* Roll-correction mode. */
typedef enum {
    CONEATT_CORRECTION_NONE = 0,        /* plain RK4 on the gyro rates */
    CONEATT_CORRECTION_PAPER = 1,       /* radial-gyro roll correction, paper eqs. (15)–(26) */
    CONEATT_CORRECTION_ROBUST = 2       /* estimate the longitudinal scale error k and feed ωx/(1+k̂)
                                         * back: static-cone-gated estimator on the paper's
                                         * innovation, cone-centre estimator otherwise
                                         * (coneatt_robust.inc, docs/ROBUST.md) */
} ConeattCorrection;

/* Robust mode: state of the static-cone gate (the monitor on the radial rate |ω_r|). */
typedef enum {
    CONEATT_ROBUST_GATE_WARMUP = 0,     /* first block not complete yet */
    CONEATT_ROBUST_GATE_OPEN = 1,       /* every block so far static: the static estimator runs */
    CONEATT_ROBUST_GATE_CLOSED = 2,     /* a block failed after >= 1 static block: estimate frozen */
    CONEATT_ROBUST_GATE_REFUSED = 3     /* the first block already failed: no static estimate */
} ConeattRobustGate;

/* Robust mode: which estimate of k is fed back. */
typedef enum {
    CONEATT_ROBUST_SOURCE_NONE = 0,     /* no estimate trusted yet: k̂ = 0 (uncorrected) */
    CONEATT_ROBUST_SOURCE_STATIC = 1,   /* static-cone estimator, gate open */
    CONEATT_ROBUST_SOURCE_CENTRE = 2,   /* cone-centre estimator */
    CONEATT_ROBUST_SOURCE_FROZEN = 3    /* the static estimate frozen when the gate closed */
} ConeattRobustSource;

/* Human-readable name of a status (static string, never NULL). */
const char *ConeattStatusName(ConeattStatus status);

/* The version of the linked library as CONEATT_VERSION (0x00MMmmpp): compare it with the
 * header's CONEATT_VERSION to catch a header/library mismatch. */
uint32_t ConeattVersion(void);

/* The version of the linked library as "MAJOR.MINOR.PATCH" (static string, never NULL). */
const char *ConeattVersionString(void);

#define CONEATT_REAL float
#define CONEATT_NAME(name) name##_f32
#include "coneatt_api.inc"
#undef CONEATT_REAL
#undef CONEATT_NAME

#if defined(CONEATT_ENABLE_F64)
#define CONEATT_REAL double
#define CONEATT_NAME(name) name##_f64
#include "coneatt_api.inc"
#undef CONEATT_REAL
#undef CONEATT_NAME
#endif

#endif /* CONEATT_H */
