/**
 * @file coneatt_prefilter.h
 * @brief Measurement pre-processing in front of the cone-attitude update.
 *
 * Measurement pre-processing in front of the cone-attitude update: what a
 * real MEMS gyro adds and the flight computer can remove before integrating. Usable on its own,
 * in front of any correction mode:
 *
 * @code
 *     ConeattPrefilterState_f32 pf;
 *     ConeattPrefilterSettings_f32 pcfg = coneattPrefilterSettingsDefault_f32;
 *     pcfg.sampleRateHz = 20000.0f;
 *     pcfg.filter[1].type = pcfg.filter[2].type = CONEATT_GYRO_FILTER_BUTTERWORTH2;
 *     pcfg.filter[1].cutoffHz = pcfg.filter[2].cutoffHz = 500.0f;
 *     if (ConeattPrefilterInitialise_f32(&pf, &pcfg) != CONEATT_OK) { ... }
 *     // per sample:
 *     ConeattPrefilterUpdate_f32(&pf, &raw, &clean); ConeattUpdate_f32(&st, &clean);
 * @endcode
 *
 * Per sample, in this order:
 * 1. Rest biases (settings.restBiasRadps, measured before launch, see ConeattRestBias*) subtracted.
 * 2. Known-filter compensation (settings.filter, per axis, NONE or BUTTERWORTH2 with its cutoff
 *    ωc = 2π·fc): H(s) = ωc²/(s² + √2ωc·s + ωc²). With u = ν̂/ωc, 1/H(iν) = (1 − u²) + i√2·u.
 *    Equal radial filters: r ← r·(1/H(iν̂)), r = ωy + iωz. Different y and z filters: a circular
 *    input X gives r = S·X + conj(D)·conj(X), S = (Hy+Hz)/2, D = (Hy−Hz)/2, inverted exactly as
 *    X = (conj(S)·r − conj(D)·conj(r)) / (|S|² − |D|²). The longitudinal rate gets the filter's
 *    low-frequency delay back: ωx + τg·dωx/dt, τg = √2/ωc (backward difference). This runs BEFORE
 *    the offset removal: a body-fixed offset stays a constant through the inverse (the getter
 *    maps the fitted offset back to the sensor axes), while the
 *    elliptical part that different y/z filters leave (rotating at −ν) would leak into the fit.
 * 3. Spin-synchronous offset removal on the radial axes. The coning part of r rotates in the body
 *    frame at ν = Ω cos α − ωx (r = −δ1' sin δ2 e^{i(δ1−δ3)}, eq. 14), while a radial bias and the
 *    misalignment coupling ωx·sin(tilt) are body-fixed. The model r_k = o + a·p_k, p_k = e^{iθ_k},
 *    θ' = ν̂, is fitted by exponentially weighted least squares,
 *        minimise Σ λ^(n−k) |r_k − o − a·p_k|²,
 *    whose normal equations need five running sums (S0 = Σλ^k, S1 = Σλ^k p, R0 = Σλ^k r,
 *    R1 = Σλ^k r·p̄):  o = (R0·S0 − S1·R1) / (S0² − |S1|²).  A phasor rotating exactly at ν̂ is fitted
 *    exactly: it does not leak into o at all (|H(iν)| = 0), and o is usable once the window spans
 *    half a turn (no buffer). Near ν the leak is |H(i(ν+δ))| ≈ |δ|/|ν|: ν̂ = νc − ωx, νc a mean of
 *    the offset-free radial phase rate plus ωx (≈ Ω cos α; two cascaded EMAs over
 *    frequencyWindowRevolutions turns, at least frequencyMinWindowS), so δ is the noise of that
 *    mean (≈ 1e-4·|ν| at 20 kHz with 7e-4 °/√s). The window is N turns (1/(1−λ) = 2πN/|ν̂KΔt| fit
 *    samples), capped by maxOffsetWindowS; the sums are re-centred on o every fit sample so float32
 *    rounds at the size of the coning signal, not of the offset. The fit restarts (keeping o) when
 *    νc has moved by restartFraction since it started (its old data were fitted at a wrong ν).
 *    Until the fit has settled (a half-full window agreeing with νc) its offset is removed only
 *    where it exceeds the rotating part |a| (a fit at a wrong ν̂ leaks ≈ |a|·δ/|ν| of the coning
 *    into o: a small early o is more likely leak, and the raw signal the better output; a large
 *    one, a 0.1° tilt at 100,000 °/s, is removed at once). Large offsets are still in the output
 *    for the first half turn (the fit is not usable yet): start the attitude after the estimates'
 *    `removing` (or `settled`), e.g. ~0.3 s at 100,000 °/s, ~5 s at 1,440 °/s.
 *    A ramping offset (misalignment coupling under spin decay) is followed without lag by Brown's
 *    double smoothing: the offset removed is 2o − ō (ō the EMA of o over the same window) plus
 *    Brown's trend between fit samples. The fit, the frequency and the different-filter
 *    coefficients run on every settings.fitDecimation-th sample (K = 8 by default): a least-squares
 *    fit is exact on any subset of samples, and the cost per sample falls to ~1/K.
 * Measured (f32, clean, test_coneatt_prefilter): a 315 °/s radial offset (0.5 °/s bias + 0.1° tilt
 * at 100,000 °/s) leaves 1.6e-5 °/s rms; M4F cost 143 instructions per sample (168 with equal
 * Butterworth filters, 180 with different ones); state 256 bytes (f32).
 *
 * Every function returns a ConeattStatus; every error leaves the state exactly as it was. Types:
 * coneatt_prefilter_types.inc (generated per twin by coneatt.h, so a correction mode's state can
 * embed a prefilter state); this header adds the functions. Definitions:
 * lib/coneatt/src/coneatt_prefilter.inc.
 */
#ifndef CONEATT_PREFILTER_H
#define CONEATT_PREFILTER_H

#include "coneatt.h"

/* ---- float32 twin ---------------------------------------------------------------------------- */

/** Default pre-processing settings: fs 1000 Hz; rest biases 0; no sensor filter on any axis;
 * offset removal on, fit on every 8th sample, window 2 turns, capped at 2 s; radial-frequency
 * window 2 turns but at least 0.05 s; restart fraction 1e-3; min radial rate 1e-3 rad/s; max rate
 * 2000 rad/s. */
extern const ConeattPrefilterSettings_f32 coneattPrefilterSettingsDefault_f32;

/**
 * @brief Checks the settings and starts the state (empty fit, no offsets yet).
 * @param state    caller-allocated state; written only on CONEATT_OK
 * @param settings the settings (e.g. a copy of coneattPrefilterSettingsDefault_f32, edited);
 *                 ranges in ConeattPrefilterSettings_f32
 * @return CONEATT_OK; CONEATT_ERR_NULL_POINTER (state or settings NULL);
 *         CONEATT_ERR_INVALID_SETTINGS (a setting non-finite or out of its range, an unknown
 *         filter type, or a state derived from the settings that would not be finite)
 */
ConeattStatus ConeattPrefilterInitialise_f32(ConeattPrefilterState_f32 *state,
                                             const ConeattPrefilterSettings_f32 *settings);

/**
 * @brief One raw gyro sample in, the pre-processed sample out (rest biases, filter compensation,
 *        spin-synchronous offset removal, in the order of the file description).
 * @param state an initialised state
 * @param raw   the raw body rates ωx, ωy, ωz (rad/s)
 * @param out   the pre-processed rates (rad/s), e.g. the input of ConeattUpdate_f32
 * @return CONEATT_OK; on every error neither the state nor out is written:
 *         CONEATT_ERR_NULL_POINTER (an argument NULL); CONEATT_ERR_NOT_INITIALISED (a state never
 *         initialised or corrupted); CONEATT_ERR_NON_FINITE_INPUT (NaN/Inf in raw);
 *         CONEATT_ERR_INPUT_RANGE (|rate| above settings.maxRateRadps on an axis)
 */
ConeattStatus ConeattPrefilterUpdate_f32(ConeattPrefilterState_f32 *state,
                                         const ConeattVector3_f32 *raw, ConeattVector3_f32 *out);

/**
 * @brief The offsets being removed, the radial frequency ν̂, the coning amplitude, readiness.
 * @param state     an initialised state
 * @param estimates where the estimates go (units in ConeattPrefilterEstimates_f32); written only
 *                  on CONEATT_OK
 * @return CONEATT_OK; CONEATT_ERR_NULL_POINTER (an argument NULL); CONEATT_ERR_NOT_INITIALISED
 *         (a state never initialised or corrupted)
 */
ConeattStatus ConeattPrefilterGetEstimates_f32(const ConeattPrefilterState_f32 *state,
                                               ConeattPrefilterEstimates_f32 *estimates);

/** Default rest-bias settings: at least 1000 samples; at rest means |ω| <= 0.175 rad/s (10 °/s) on
 * every axis. */
extern const ConeattRestBiasSettings_f32 coneattRestBiasSettingsDefault_f32;

/**
 * @brief Starts an empty rest-bias accumulator.
 * @param state    caller-allocated accumulator; written only on CONEATT_OK
 * @param settings the settings (e.g. a copy of coneattRestBiasSettingsDefault_f32, edited)
 * @return CONEATT_OK; CONEATT_ERR_NULL_POINTER (an argument NULL); CONEATT_ERR_INVALID_SETTINGS
 *         (minSamples < 2, or maxRestRateRadps not finite or outside (0, 1e5])
 */
ConeattStatus ConeattRestBiasInitialise_f32(ConeattRestBiasState_f32 *state,
                                            const ConeattRestBiasSettings_f32 *settings);

/**
 * @brief Adds one stationary sample. A sample above maxRestRateRadps on any axis is counted as
 *        moving, not summed (the window will be refused by ConeattRestBiasFinish_f32).
 * @param state an initialised accumulator
 * @param rates the body rates ωx, ωy, ωz (rad/s)
 * @return CONEATT_OK (also for a moving sample); on every error the sample is not added and the
 *         state not written: CONEATT_ERR_NULL_POINTER (an argument NULL);
 *         CONEATT_ERR_NOT_INITIALISED (an accumulator never initialised or corrupted);
 *         CONEATT_ERR_NON_FINITE_INPUT (NaN/Inf in rates); CONEATT_ERR_INPUT_RANGE (already
 *         UINT32_MAX samples: the count would wrap)
 */
ConeattStatus ConeattRestBiasAdd_f32(ConeattRestBiasState_f32 *state,
                                     const ConeattVector3_f32 *rates);

/**
 * @brief Mean, its standard error and the sample standard deviation per axis.
 * @param state  an initialised accumulator (not changed)
 * @param result where the result goes (rad/s); written only on CONEATT_OK
 * @return CONEATT_OK; CONEATT_ERR_NULL_POINTER (an argument NULL); CONEATT_ERR_NOT_INITIALISED
 *         (an accumulator never initialised or corrupted); CONEATT_ERR_NOT_AT_REST (a sample was
 *         above maxRestRateRadps; checked first); CONEATT_ERR_TOO_FEW_SAMPLES (fewer than
 *         minSamples)
 */
ConeattStatus ConeattRestBiasFinish_f32(const ConeattRestBiasState_f32 *state,
                                        ConeattRestBiasResult_f32 *result);

/* ---- float64 twin (host builds, CONEATT_ENABLE_F64) ----------------------------------------- */
#if defined(CONEATT_ENABLE_F64)
/** Float64 twin of coneattPrefilterSettingsDefault_f32 (the same values). */
extern const ConeattPrefilterSettings_f64 coneattPrefilterSettingsDefault_f64;
/** Float64 twin: @copydoc ConeattPrefilterInitialise_f32 */
ConeattStatus ConeattPrefilterInitialise_f64(ConeattPrefilterState_f64 *state,
                                             const ConeattPrefilterSettings_f64 *settings);
/** Float64 twin: @copydoc ConeattPrefilterUpdate_f32 */
ConeattStatus ConeattPrefilterUpdate_f64(ConeattPrefilterState_f64 *state,
                                         const ConeattVector3_f64 *raw, ConeattVector3_f64 *out);
/** Float64 twin: @copydoc ConeattPrefilterGetEstimates_f32 */
ConeattStatus ConeattPrefilterGetEstimates_f64(const ConeattPrefilterState_f64 *state,
                                               ConeattPrefilterEstimates_f64 *estimates);
/** Float64 twin of coneattRestBiasSettingsDefault_f32 (the same values). */
extern const ConeattRestBiasSettings_f64 coneattRestBiasSettingsDefault_f64;
/** Float64 twin: @copydoc ConeattRestBiasInitialise_f32 */
ConeattStatus ConeattRestBiasInitialise_f64(ConeattRestBiasState_f64 *state,
                                            const ConeattRestBiasSettings_f64 *settings);
/** Float64 twin: @copydoc ConeattRestBiasAdd_f32 */
ConeattStatus ConeattRestBiasAdd_f64(ConeattRestBiasState_f64 *state,
                                     const ConeattVector3_f64 *rates);
/** Float64 twin: @copydoc ConeattRestBiasFinish_f32 */
ConeattStatus ConeattRestBiasFinish_f64(const ConeattRestBiasState_f64 *state,
                                        ConeattRestBiasResult_f64 *result);
#endif

#endif /* CONEATT_PREFILTER_H */
