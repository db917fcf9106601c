/*
 * coneatt_prefilter_fit.inc — the pre-processing's work per sample (coneatt_prefilter.h): the
 * offset and radial-frequency fit of a fit sample, ConeattPrefilterUpdate and
 * ConeattPrefilterGetEstimates. Compiled per precision right after coneatt_prefilter.inc, whose
 * flags, constants and compensation coefficients it uses.
 */

/* The work of a fit sample (every settings.fitDecimation-th sample, K): the reference step
 * q^K = e^{iν̂KΔt}, the radial compensation coefficients at ν̂, the offset fit, the radial
 * frequency. (y, z) are the compensated radial rates of this sample; returns nothing, cannot fail. */
static void CA_NAME(PrefilterFitStep)(CA_NAME(ConeattPrefilterState) * s, CA_REAL wx, CA_REAL y,
                                      CA_REAL z)
{
    const CA_REAL kdt = s->fitIntervalS; /* K·Δt */
    const bool havePrevFit = (s->flags & CA_PF_HAVE_PREV) != 0u;
    CA_REAL nu = s->coningRate - wx;
    CA_REAL delta = (nu - s->refStepNu) * kdt;
    CA_REAL qRe;
    CA_REAL qIm;
    CA_REAL rcRe;
    CA_REAL rcIm;

    /* q^K: sin/cos every CA_PF_BLOCK fit steps (or when ν̂ has moved), else corrected to second
     * order: e^{iν̂KΔt} = e^{iν̂0KΔt}·(1 − Δ²/2 + iΔ), Δ = (ν̂ − ν̂0)KΔt, error |Δ|³/6 */
    if (s->blockCount == 0u || s->blockCount >= CA_PF_BLOCK ||
        CA_FABS(delta) > CA_PF_MAX_STEP_DELTA) {
        const CA_REAL angle = nu * kdt;
        /* the library's own SinCos (coneatt_math.inc); |angle| <= (|ωx| + |νc|)·KΔt stays far
         * inside its domain, and outside it the step would be 1 (no rotation), not NaN */
        (void)CA_NAME(SinCos)(angle, &s->stepIm, &s->stepRe);
        s->refStepNu = nu;
        s->blockCount = 0u;
        delta = CA_C(0.0);
    }
    {
        const CA_REAL cRe = CA_C(1.0) - CA_C(0.5) * delta * delta;
        qRe = s->stepRe * cRe - s->stepIm * delta;
        qIm = s->stepRe * delta + s->stepIm * cRe;
    }
    s->blockCount++;

    /* 2. spin-synchronous offset removal: the exponentially weighted fit r = o + a·p */
    if (s->settings.removeRadialOffsets) {
        CA_REAL pRe = s->phasorRe;
        CA_REAL pIm = s->phasorIm;
        CA_REAL oneMinusLambda;
        CA_REAL lambda;
        CA_REAL dRe;
        CA_REAL dIm;
        CA_REAL det;
        if (havePrevFit) {
            const CA_REAL re = pRe * qRe - pIm * qIm;
            const CA_REAL im = pRe * qIm + pIm * qRe;
            const CA_REAL g = CA_C(1.5) - CA_C(0.5) * (re * re + im * im); /* |p| = 1 (Newton) */
            pRe = re * g;
            pIm = im * g;
        }
        oneMinusLambda = CA_FABS(nu) * kdt * s->lambdaPerRadian;
        if (oneMinusLambda < s->minOneMinusLambda) {
            oneMinusLambda = s->minOneMinusLambda;
        }
        if (oneMinusLambda > CA_PF_MAX_ONE_MINUS_LAMBDA) {
            oneMinusLambda = CA_PF_MAX_ONE_MINUS_LAMBDA;
        }
        lambda = CA_C(1.0) - oneMinusLambda;
        /* the window's data were fitted with the ν̂ of their time: when νc has moved by more than
         * restartFraction·|ν̂| since the fit started, they no longer match the model (a leak of
         * ≈ |a|·Δν/|ν|): forget them (at most once per half window) and start again from the
         * current offset */
        if (s->s0 * oneMinusLambda >= CA_C(0.5) && !(CA_FABS(s->coningRate - s->restartConingRate) >
                                                     s->settings.restartFraction * CA_FABS(nu))) {
            s->flags |= CA_PF_SETTLED;
        }
        if (s->s0 * oneMinusLambda >= CA_C(0.5) && CA_FABS(s->coningRate - s->restartConingRate) >
                                                       s->settings.restartFraction * CA_FABS(nu)) {
            s->s0 = CA_C(0.0);
            s->s1Re = CA_C(0.0);
            s->s1Im = CA_C(0.0);
            s->r0Re = CA_C(0.0);
            s->r0Im = CA_C(0.0);
            s->r1Re = CA_C(0.0);
            s->r1Im = CA_C(0.0);
            s->restartConingRate = s->coningRate;
            if (s->restarts != UINT32_MAX) {
                s->restarts++;
            }
        }
        dRe = y - s->offsetRe; /* the sums hold r − o: re-centred on the current offset */
        dIm = z - s->offsetIm;
        s->s0 = lambda * s->s0 + CA_C(1.0);
        s->s1Re = lambda * s->s1Re + pRe;
        s->s1Im = lambda * s->s1Im + pIm;
        s->r0Re = lambda * s->r0Re + dRe;
        s->r0Im = lambda * s->r0Im + dIm;
        s->r1Re = lambda * s->r1Re + (dRe * pRe + dIm * pIm);
        s->r1Im = lambda * s->r1Im + (dIm * pRe - dRe * pIm);
        s->phasorRe = pRe;
        s->phasorIm = pIm;
        det = s->s0 * s->s0 - (s->s1Re * s->s1Re + s->s1Im * s->s1Im);
        if (det >= CA_PF_READY_RATIO * s->s0 * s->s0) {
            /* δo = (R0·S0 − S1·R1) / (S0² − |S1|²); then o += δo and the sums follow:
             * R0 −= δo·S0, R1 −= δo·conj(S1) */
            const CA_REAL inv = CA_C(1.0) / det;
            const CA_REAL doRe = (s->r0Re * s->s0 - (s->s1Re * s->r1Re - s->s1Im * s->r1Im)) * inv;
            const CA_REAL doIm = (s->r0Im * s->s0 - (s->s1Re * s->r1Im + s->s1Im * s->r1Re)) * inv;
            s->offsetRe += doRe;
            s->offsetIm += doIm;
            s->r0Re -= doRe * s->s0;
            s->r0Im -= doIm * s->s0;
            s->r1Re -= doRe * s->s1Re + doIm * s->s1Im;
            s->r1Im -= doIm * s->s1Re - doRe * s->s1Im;
            if ((s->flags & CA_PF_READY) != 0u) {
                /* ō += (1 − λ)(o − ō), kept as the small lag o − ō: lag ← λ·(lag + δo); Brown's
                 * trend per fit step is (1 − λ)/λ·lag, per sample that over K */
                const CA_REAL trend =
                    oneMinusLambda / (lambda * (CA_REAL)s->settings.fitDecimation);
                s->offsetLagRe = lambda * (s->offsetLagRe + doRe);
                s->offsetLagIm = lambda * (s->offsetLagIm + doIm);
                s->offsetSlopeRe = trend * s->offsetLagRe;
                s->offsetSlopeIm = trend * s->offsetLagIm;
            }
            s->flags |= CA_PF_READY;
            if ((s->flags & CA_PF_REMOVING) == 0u) {
                /* Until the fit has settled its offset is removed only where it exceeds the
                 * rotating part |a|: a fit at a wrong ν̂ (ν = −ωx is 14 % off at 1,440 °/s) leaks
                 * ≈ |a|·δ/|ν| of the coning into o, so a small early o is more likely leak than
                 * offset and the raw signal is the better output; a large one (a 0.1° tilt at
                 * 100,000 °/s: 175 °/s on a 16 °/s signal) is removed at once. */
                const CA_REAL aRe =
                    (s->s0 * s->r1Re - (s->s1Re * s->r0Re + s->s1Im * s->r0Im)) * inv;
                const CA_REAL aIm =
                    (s->s0 * s->r1Im - (s->s1Re * s->r0Im - s->s1Im * s->r0Re)) * inv;
                const CA_REAL oRe = s->offsetRe + s->offsetLagRe;
                const CA_REAL oIm = s->offsetIm + s->offsetLagIm;
                if ((s->flags & CA_PF_SETTLED) != 0u ||
                    oRe * oRe + oIm * oIm > aRe * aRe + aIm * aIm) {
                    s->flags |= CA_PF_REMOVING;
                }
            }
            if (s->s0 * oneMinusLambda >= CA_C(0.5)) {
                s->flags |= CA_PF_FREQUENCY_ON; /* the fit has a half-full window: rc is clean */
            }
        }
    }
    rcRe = y - (s->offsetRe + s->offsetLagRe);
    rcIm = z - (s->offsetIm + s->offsetLagIm);

    /* the radial frequency: ε = arg(r_n·conj(r_n−K)·conj(q^K)) ≈ Im/Re of it, the measured
     * phase increment over the K samples less the predicted one; νc follows (ν̂ + ε/(KΔt)) + ωx */
    if (havePrevFit &&
        ((s->flags & CA_PF_FREQUENCY_ON) != 0u || !s->settings.removeRadialOffsets)) {
        const CA_REAL minSq = s->settings.minRadialRateRadps * s->settings.minRadialRateRadps;
        const CA_REAL prRe = s->prevRadial[0];
        const CA_REAL prIm = s->prevRadial[1];
        if (rcRe * rcRe + rcIm * rcIm > minSq && prRe * prRe + prIm * prIm > minSq) {
            const CA_REAL z1Re = rcRe * prRe + rcIm * prIm;
            const CA_REAL z1Im = rcIm * prRe - rcRe * prIm;
            const CA_REAL z2Re = z1Re * qRe + z1Im * qIm;
            const CA_REAL z2Im = z1Im * qRe - z1Re * qIm;
            if (z2Re > CA_C(0.0)) {
                /* an EMA over Nν turns of the phasor, but at least frequencyMinWindowS and at
                 * most maxOffsetWindowS: gain per fit step |ν̂KΔt|/(2π·Nν) within those bounds;
                 * a running mean while fewer fit steps have been seen */
                CA_REAL gain = CA_FABS(nu) * kdt * s->frequencyPerRadian;
                CA_REAL meanGain;
                if (gain > s->maxFrequencyGain) {
                    gain = s->maxFrequencyGain;
                }
                if (gain < s->minOneMinusLambda) {
                    gain = s->minOneMinusLambda;
                }
                if (s->frequencyUpdates < UINT32_MAX) {
                    s->frequencyUpdates++;
                }
                meanGain = CA_C(1.0) / (CA_REAL)s->frequencyUpdates;
                if (meanGain > gain) {
                    gain = meanGain;
                }
                /* two cascaded stages: a single EMA passes the phase wobble of an elliptical
                 * phasor or of a residual offset, at ν and 2ν, as a rate ripple of about
                 * wobble/window; the second stage divides it by ~|ν|·window */
                s->coningRateFast +=
                    gain * ((s->coningRate - s->coningRateFast) + (z2Im / z2Re) / kdt);
                s->coningRate += gain * (s->coningRateFast - s->coningRate);
            }
        }
    }
    s->prevRadial[0] = rcRe;
    s->prevRadial[1] = rcIm;
    nu = s->coningRate - wx;
    s->radialFrequency = nu;

    /* 3 (y, z): the compensation coefficients for the next K samples, at this ν̂ */
    if ((s->flags & CA_PF_RADIAL_DIFFER) != 0u) {
        CA_NAME(CompensationCoefficients)(s, nu);
    }
}

ConeattStatus CA_NAME(ConeattPrefilterUpdate)(CA_NAME(ConeattPrefilterState) * state,
                                              const CA_NAME(ConeattVector3) * raw,
                                              CA_NAME(ConeattVector3) * out)
{
    CA_NAME(ConeattPrefilterState) *s = state;
    CA_REAL x;
    CA_REAL y;
    CA_REAL z;
    CA_REAL wx;
    CA_REAL maxRate;
    CA_REAL m;
    CA_REAL oy;
    CA_REAL oz;
    uint32_t phase;
    if (state == NULL || raw == NULL || out == NULL) {
        return CONEATT_ERR_NULL_POINTER;
    }
    phase = s->fitPhase;
    if (s->guard != CA_PREFILTER_GUARD || (s->flags & ~CA_PF_FLAGS_MASK) != 0u ||
        s->settings.fitDecimation > CA_PF_MAX_DECIMATION || phase >= s->settings.fitDecimation) {
        return CONEATT_ERR_NOT_INITIALISED;
    }
    /* a fit sample reads (and writes) the whole state: every real is checked first. The other
     * K − 1 samples read a few fields and write only counters: their outputs are checked instead
     * (finite input, finite state ⇒ finite output), before anything is written */
    if (phase == 0u && !CA_NAME(PrefilterStateValid)(state)) {
        return CONEATT_ERR_NOT_INITIALISED;
    }
    maxRate = s->settings.maxRateRadps;
    /* one comparison per axis catches NaN as well (it compares false) */
    if (!(CA_FABS(raw->x) <= maxRate) || !(CA_FABS(raw->y) <= maxRate) ||
        !(CA_FABS(raw->z) <= maxRate)) {
        if (!CA_NAME(IsFinite)(raw->x) || !CA_NAME(IsFinite)(raw->y) ||
            !CA_NAME(IsFinite)(raw->z)) {
            return CONEATT_ERR_NON_FINITE_INPUT;
        }
        return CA_NAME(IsFinite)(maxRate) ? CONEATT_ERR_INPUT_RANGE : CONEATT_ERR_NOT_INITIALISED;
    }

    /* 1. rest biases */
    x = raw->x - s->settings.restBiasRadps[0];
    y = raw->y - s->settings.restBiasRadps[1];
    z = raw->z - s->settings.restBiasRadps[2];

    /* 3 (x). the x filter's low-frequency delay back: ωx + τg·dωx/dt */
    wx = x;
    if ((s->flags & CA_PF_X_FILTER) != 0u && s->samples != 0u) {
        wx = x + s->groupDelayX * ((x - s->prevX) * s->settings.sampleRateHz);
    }

    /* 3 (y, z). the known radial filters, BEFORE the offset fit: a constant offset stays a
     * constant through the (linear, instantaneous) inverse X = A·r + B·conj(r), while the inverse
     * turns the filtered phasor back into a circular one; fitted after it, the elliptical part
     * that different y and z filters leave (rotating at −ν) would leak into the offset
     * (|D/S| ≈ 0.12 at 450/560 Hz). Equal filters: A = 1/H(iν̂) at this sample's ν̂; different
     * ones: A, B of ν̂ at the last fit sample (on the first sample: ν̂ = −ωx). */
    if ((s->flags & CA_PF_RADIAL_FILTER) != 0u) {
        CA_REAL t;
        if ((s->flags & CA_PF_RADIAL_DIFFER) == 0u) {
            CA_REAL aRe;
            CA_REAL aIm;
            CA_NAME(ButterworthInverse)(s->coningRate - wx, s->inverseCutoff[0], &aRe, &aIm);
            t = aRe * y - aIm * z;
            z = aRe * z + aIm * y;
        } else {
            if (s->samples == 0u) {
                CA_NAME(CompensationCoefficients)(s, s->coningRate - wx); /* a fit sample */
            }
            t = s->compARe * y - s->compAIm * z + (s->compBRe * y + s->compBIm * z);
            z = s->compARe * z + s->compAIm * y + (s->compBIm * y - s->compBRe * z);
        }
        y = t;
    }

    if (phase == 0u) {
        CA_NAME(PrefilterFitStep)(s, wx, y, z);
        s->flags |= CA_PF_HAVE_PREV;
    }
    /* 2 (output). the fit's offset lags a ramp (misalignment coupling under spin decay) by the
     * window's centroid; its own EMA ō over the same window lags by as much again: 2·o − ō =
     * o + (o − ō) removes the lag of a ramp (Brown's double smoothing) and keeps the zero at ν;
     * between fit samples the offset moves on with Brown's trend (m samples on: + m·slope) */
    m = (CA_REAL)phase;
    oy = y;
    oz = z;
    if ((s->flags & CA_PF_REMOVING) != 0u) {
        oy = y - ((s->offsetRe + s->offsetLagRe) + m * s->offsetSlopeRe);
        oz = z - ((s->offsetIm + s->offsetLagIm) + m * s->offsetSlopeIm);
    }
    if (phase != 0u && !CA_NAME(IsFinite)(wx + oy + oz)) {
        return CONEATT_ERR_NOT_INITIALISED; /* a corrupted field of the light path: nothing written */
    }
    s->fitPhase = (phase + 1u < s->settings.fitDecimation) ? phase + 1u : 0u;
    s->prevX = x;
    if (s->samples != UINT32_MAX) {
        s->samples++;
    }
    out->x = wx;
    out->y = oy;
    out->z = oz;
    return CONEATT_OK;
}

ConeattStatus CA_NAME(ConeattPrefilterGetEstimates)(const CA_NAME(ConeattPrefilterState) * state,
                                                    CA_NAME(ConeattPrefilterEstimates) * estimates)
{
    CA_NAME(ConeattPrefilterEstimates) e;
    CA_REAL det;
    if (state == NULL || estimates == NULL) {
        return CONEATT_ERR_NULL_POINTER;
    }
    if (!CA_NAME(PrefilterStateValid)(state)) {
        return CONEATT_ERR_NOT_INITIALISED;
    }
    e.ready = (state->flags & CA_PF_READY) != 0u;
    e.settled = (state->flags & CA_PF_SETTLED) != 0u;
    e.removing = (state->flags & CA_PF_REMOVING) != 0u;
    e.offsetRadps[0] = state->offsetRe + state->offsetLagRe;
    e.offsetRadps[1] = state->offsetIm + state->offsetLagIm;
    {
        /* the offset removed from the last sample, m samples after its fit sample */
        const uint32_t last =
            (state->fitPhase != 0u) ? state->fitPhase - 1u : state->settings.fitDecimation - 1u;
        const CA_REAL m = (CA_REAL)last;
        e.offsetRadps[0] += m * state->offsetSlopeRe;
        e.offsetRadps[1] += m * state->offsetSlopeIm;
    }
    if ((state->flags & CA_PF_RADIAL_FILTER) != 0u) {
        /* the fit sees the compensated axes: back to the sensor's own axes, r = S·X + conj(D)·conj(X)
         * with S = (Hy + Hz)/2, D = (Hy − Hz)/2 at ν̂ (a constant passes the filters with H(0) = 1) */
        CA_REAL g[2][2];
        CA_REAL h[2][2];
        CA_REAL sRe;
        CA_REAL sIm;
        CA_REAL dRe;
        CA_REAL dIm;
        const CA_REAL oRe = e.offsetRadps[0];
        const CA_REAL oIm = e.offsetRadps[1];
        uint32_t i;
        for (i = 0u; i < 2u; i++) {
            CA_REAL m;
            CA_NAME(ButterworthInverse)
            (state->radialFrequency, state->inverseCutoff[i], &g[i][0], &g[i][1]);
            m = CA_C(1.0) / (g[i][0] * g[i][0] + g[i][1] * g[i][1]);
            h[i][0] = g[i][0] * m;
            h[i][1] = -g[i][1] * m;
        }
        sRe = CA_C(0.5) * (h[0][0] + h[1][0]);
        sIm = CA_C(0.5) * (h[0][1] + h[1][1]);
        dRe = CA_C(0.5) * (h[0][0] - h[1][0]);
        dIm = CA_C(0.5) * (h[0][1] - h[1][1]);
        /* S·o + conj(D)·conj(o) */
        e.offsetRadps[0] = (sRe * oRe - sIm * oIm) + (dRe * oRe - dIm * oIm);
        e.offsetRadps[1] = (sRe * oIm + sIm * oRe) - (dRe * oIm + dIm * oRe);
    }
    e.radialFrequencyRadps = state->radialFrequency;
    e.coningRateRadps = state->coningRate;
    e.windowSamples = state->s0;
    e.samples = state->samples;
    e.restarts = state->restarts;
    e.coningAmplitudeRadps = CA_C(0.0);
    det = state->s0 * state->s0 - (state->s1Re * state->s1Re + state->s1Im * state->s1Im);
    if (e.ready && det > CA_C(0.0)) {
        /* a = (S0·R1 − conj(S1)·R0) / det, of the re-centred sums */
        const CA_REAL aRe =
            (state->s0 * state->r1Re - (state->s1Re * state->r0Re + state->s1Im * state->r0Im)) /
            det;
        const CA_REAL aIm =
            (state->s0 * state->r1Im - (state->s1Re * state->r0Im - state->s1Im * state->r0Re)) /
            det;
        e.coningAmplitudeRadps = CA_SQRT(aRe * aRe + aIm * aIm);
    }
    *estimates = e;
    return CONEATT_OK;
}
