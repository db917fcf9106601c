/*
 * coneatt_prefilter.inc — the measurement pre-processing of coneatt_prefilter.h (rest biases,
 * spin-synchronous radial offset removal, known-filter compensation, pre-launch rest-bias
 * estimate), written once and compiled per precision after coneatt_impl.inc by coneatt_f32.c and
 * coneatt_f64.c (same macro vocabulary: CA_REAL, CA_NAME, CA_C ...; SinCos of coneatt_math.inc). The method and its
 * equations are in coneatt_prefilter.h.
 */

#define CA_PREFILTER_GUARD UINT32_C(0x50524546) /* "PREF" */
#define CA_RESTBIAS_GUARD  UINT32_C(0x52455354) /* "REST" */

#define CA_PF_READY         UINT32_C(1)  /* the offset fit spans enough of a turn */
#define CA_PF_HAVE_PREV     UINT32_C(2)  /* prevX / prevRadial hold the previous sample */
#define CA_PF_RADIAL_DIFFER UINT32_C(4)  /* y and z filters differ: widely-linear inverse */
#define CA_PF_RADIAL_FILTER UINT32_C(8)  /* a radial filter is compensated */
#define CA_PF_X_FILTER      UINT32_C(16) /* the x filter's delay is compensated */
#define CA_PF_FREQUENCY_ON  UINT32_C(32) /* the radial frequency is being tracked */
#define CA_PF_SETTLED       UINT32_C(64) /* a half-full window agreed with νc: the fit has settled */
#define CA_PF_REMOVING      UINT32_C(128) /* the offsets are being removed from the output */
#define CA_PF_FLAGS_MASK    UINT32_C(255)

/* The reference step e^{iν̂KΔt} is recomputed with sin/cos every CA_PF_BLOCK fit steps, or sooner
 * when ν̂ has moved by more than CA_PF_MAX_STEP_DELTA rad per fit step; in between it is corrected
 * to second order, e^{iν̂KΔt} = e^{iν̂0KΔt}·(1 − Δ²/2 + iΔ), Δ = (ν̂ − ν̂0)KΔt, error |Δ|³/6 < 2e-7 rad. */
#define CA_PF_BLOCK          8u
#define CA_PF_MAX_DECIMATION 64u
#define CA_PF_MAX_STEP_DELTA CA_C(0.01)
/* The fit is used once S0² − |S1|² >= CA_PF_READY_RATIO·S0² (about half a turn in the window). */
#define CA_PF_READY_RATIO CA_C(0.5)
/* λ never below 1 − CA_PF_MAX_ONE_MINUS_LAMBDA (a window of at least 2 samples). */
#define CA_PF_MAX_ONE_MINUS_LAMBDA CA_C(0.5)
#define CA_SQRT2                   CA_C(1.41421356237309504880)

const CA_NAME(ConeattPrefilterSettings) CA_NAME(coneattPrefilterSettingsDefault) = {
    CA_C(1000.0),                        /* sampleRateHz */
    { CA_C(0.0), CA_C(0.0), CA_C(0.0) }, /* restBiasRadps */
    { { CONEATT_GYRO_FILTER_NONE, CA_C(0.0) },
      { CONEATT_GYRO_FILTER_NONE, CA_C(0.0) },
      { CONEATT_GYRO_FILTER_NONE, CA_C(0.0) } }, /* filter x, y, z */
    true,                                        /* removeRadialOffsets */
    8u,                                          /* fitDecimation */
    CA_C(2.0),                                   /* offsetWindowRevolutions */
    CA_C(2.0),                                   /* maxOffsetWindowS */
    CA_C(2.0),                                   /* frequencyWindowRevolutions */
    CA_C(0.05),                                  /* frequencyMinWindowS */
    CA_C(1.0e-3),                                /* restartFraction */
    CA_C(1.0e-3),                                /* minRadialRateRadps */
    CA_C(2000.0)                                 /* maxRateRadps */
};

const CA_NAME(ConeattRestBiasSettings) CA_NAME(coneattRestBiasSettingsDefault) = {
    1000u,                        /* minSamples */
    CA_C(0.174532925199432957692) /* maxRestRateRadps: 10 °/s */
};

static bool CA_NAME(PrefilterSettingsValid)(const CA_NAME(ConeattPrefilterSettings) * c)
{
    CA_REAL dt;
    uint32_t i;
    if (!CA_NAME(IsFinite)(c->sampleRateHz) || !(c->sampleRateHz >= CA_C(1.0)) ||
        !(c->sampleRateHz <= CA_C(1.0e6))) {
        return false;
    }
    dt = CA_C(1.0) / c->sampleRateHz;
    for (i = 0u; i < 3u; i++) {
        if (!CA_NAME(IsFinite)(c->restBiasRadps[i]) ||
            !(CA_FABS(c->restBiasRadps[i]) <= CA_C(10.0))) {
            return false;
        }
        if (c->filter[i].type == CONEATT_GYRO_FILTER_BUTTERWORTH2) {
            if (!CA_NAME(IsFinite)(c->filter[i].cutoffHz) || !(c->filter[i].cutoffHz > CA_C(0.0)) ||
                !(c->filter[i].cutoffHz < CA_C(0.5) * c->sampleRateHz)) {
                return false;
            }
        } else if (c->filter[i].type != CONEATT_GYRO_FILTER_NONE) {
            return false;
        } else {
            /* NONE: the cutoff is not used */
        }
    }
    if (c->fitDecimation < 1u || c->fitDecimation > CA_PF_MAX_DECIMATION) {
        return false;
    }
    if (!CA_NAME(IsFinite)(c->offsetWindowRevolutions) ||
        !(c->offsetWindowRevolutions >= CA_C(0.5)) ||
        !(c->offsetWindowRevolutions <= CA_C(1000.0))) {
        return false;
    }
    if (!CA_NAME(IsFinite)(c->maxOffsetWindowS) ||
        !(c->maxOffsetWindowS >= CA_C(4.0) * (CA_REAL)c->fitDecimation * dt) ||
        !(c->maxOffsetWindowS <= CA_C(1000.0))) {
        return false;
    }
    if (!CA_NAME(IsFinite)(c->frequencyWindowRevolutions) ||
        !(c->frequencyWindowRevolutions >= CA_C(0.5)) ||
        !(c->frequencyWindowRevolutions <= CA_C(1000.0))) {
        return false;
    }
    if (!CA_NAME(IsFinite)(c->frequencyMinWindowS) ||
        !(c->frequencyMinWindowS >= CA_C(2.0) * (CA_REAL)c->fitDecimation * dt) ||
        !(c->frequencyMinWindowS <= c->maxOffsetWindowS)) {
        return false;
    }
    if (!CA_NAME(IsFinite)(c->restartFraction) || !(c->restartFraction > CA_C(0.0)) ||
        !(c->restartFraction <= CA_C(1.0))) {
        return false;
    }
    if (!CA_NAME(IsFinite)(c->minRadialRateRadps) || !(c->minRadialRateRadps >= CA_C(0.0)) ||
        !(c->minRadialRateRadps <= CA_C(1.0e5))) {
        return false;
    }
    if (!CA_NAME(IsFinite)(c->maxRateRadps) || !(c->maxRateRadps > CA_C(0.0)) ||
        !(c->maxRateRadps <= CA_C(1.0e5))) {
        return false;
    }
    return true;
}

/* Guard, flags, and every real the update reads: one finiteness test of their sum (a NaN or an
 * infinity anywhere makes the sum non-finite; finite fields of a valid state are far below the
 * float range, so the sum cannot overflow). */
static bool CA_NAME(PrefilterStateValid)(const CA_NAME(ConeattPrefilterState) * s)
{
    const CA_NAME(ConeattPrefilterSettings) *c = &s->settings;
    CA_REAL sum;
    if (s->guard != CA_PREFILTER_GUARD || (s->flags & ~CA_PF_FLAGS_MASK) != 0u ||
        s->blockCount > CA_PF_BLOCK || s->settings.fitDecimation == 0u ||
        s->settings.fitDecimation > CA_PF_MAX_DECIMATION ||
        s->fitPhase >= s->settings.fitDecimation) {
        return false;
    }
    sum = c->sampleRateHz + c->restBiasRadps[0] + c->restBiasRadps[1] + c->restBiasRadps[2] +
          c->minRadialRateRadps + c->maxRateRadps + s->sampleIntervalS + s->lambdaPerRadian +
          s->minOneMinusLambda + s->frequencyPerRadian + s->maxFrequencyGain + s->groupDelayX +
          s->inverseCutoff[0] + s->inverseCutoff[1] + s->prevX + s->prevRadial[0] +
          s->prevRadial[1] + s->coningRate + s->coningRateFast + s->restartConingRate +
          s->radialFrequency + s->refStepNu + s->stepRe + s->stepIm + s->phasorRe + s->phasorIm +
          s->offsetRe + s->offsetIm + s->offsetLagRe + s->offsetLagIm + s->offsetSlopeRe +
          s->offsetSlopeIm + s->fitIntervalS + s->compARe + s->compAIm + s->compBRe + s->compBIm +
          s->s0 + s->s1Re + s->s1Im + s->r0Re + s->r0Im + s->r1Re + s->r1Im;
    return CA_NAME(IsFinite)(sum) && CA_FABS(c->maxRateRadps) <= CA_C(1.0e5) &&
           CA_FABS(s->s0) <= CA_C(1.0e12);
}

ConeattStatus CA_NAME(ConeattPrefilterInitialise)(CA_NAME(ConeattPrefilterState) * state,
                                                  const CA_NAME(ConeattPrefilterSettings) *
                                                      settings)
{
    CA_NAME(ConeattPrefilterState) st;
    const CA_REAL twoPi = CA_TWO_PI_HI;
    uint32_t i;
    if (state == NULL || settings == NULL) {
        return CONEATT_ERR_NULL_POINTER;
    }
    if (!CA_NAME(PrefilterSettingsValid)(settings)) {
        return CONEATT_ERR_INVALID_SETTINGS;
    }
    st.guard = CA_PREFILTER_GUARD;
    st.samples = 0u;
    st.blockCount = 0u;
    st.flags = 0u;
    st.settings = *settings;
    st.sampleIntervalS = CA_C(1.0) / settings->sampleRateHz;
    st.lambdaPerRadian = CA_C(1.0) / (twoPi * settings->offsetWindowRevolutions);
    st.minOneMinusLambda =
        (CA_REAL)settings->fitDecimation * st.sampleIntervalS / settings->maxOffsetWindowS;
    st.frequencyPerRadian = CA_C(1.0) / (twoPi * settings->frequencyWindowRevolutions);
    st.maxFrequencyGain =
        (CA_REAL)settings->fitDecimation * st.sampleIntervalS / settings->frequencyMinWindowS;
    st.groupDelayX = CA_C(0.0);
    if (settings->filter[0].type == CONEATT_GYRO_FILTER_BUTTERWORTH2) {
        st.groupDelayX = CA_SQRT2 / (twoPi * settings->filter[0].cutoffHz);
        st.flags |= CA_PF_X_FILTER;
    }
    for (i = 0u; i < 2u; i++) {
        const CA_NAME(ConeattGyroFilter) *f = &settings->filter[i + 1u];
        st.inverseCutoff[i] = CA_C(0.0);
        if (f->type == CONEATT_GYRO_FILTER_BUTTERWORTH2) {
            st.inverseCutoff[i] = CA_C(1.0) / (twoPi * f->cutoffHz);
            st.flags |= CA_PF_RADIAL_FILTER;
        }
    }
    if (settings->filter[1].type != settings->filter[2].type ||
        (settings->filter[1].type == CONEATT_GYRO_FILTER_BUTTERWORTH2 &&
         settings->filter[1].cutoffHz != settings->filter[2].cutoffHz)) {
        st.flags |= CA_PF_RADIAL_DIFFER;
    }
    st.prevX = CA_C(0.0);
    st.prevRadial[0] = CA_C(0.0);
    st.prevRadial[1] = CA_C(0.0);
    st.coningRate = CA_C(0.0);
    st.coningRateFast = CA_C(0.0);
    st.restartConingRate = CA_C(0.0);
    st.restarts = 0u;
    st.frequencyUpdates = 0u;
    st.fitPhase = 0u;
    st.fitIntervalS = (CA_REAL)settings->fitDecimation * st.sampleIntervalS;
    st.compARe = CA_C(1.0);
    st.compAIm = CA_C(0.0);
    st.compBRe = CA_C(0.0);
    st.compBIm = CA_C(0.0);
    st.radialFrequency = CA_C(0.0);
    st.refStepNu = CA_C(0.0);
    st.stepRe = CA_C(1.0);
    st.stepIm = CA_C(0.0);
    st.phasorRe = CA_C(1.0);
    st.phasorIm = CA_C(0.0);
    st.offsetRe = CA_C(0.0);
    st.offsetIm = CA_C(0.0);
    st.offsetLagRe = CA_C(0.0);
    st.offsetLagIm = CA_C(0.0);
    st.offsetSlopeRe = CA_C(0.0);
    st.offsetSlopeIm = CA_C(0.0);
    st.s0 = CA_C(0.0);
    st.s1Re = CA_C(0.0);
    st.s1Im = CA_C(0.0);
    st.r0Re = CA_C(0.0);
    st.r0Im = CA_C(0.0);
    st.r1Re = CA_C(0.0);
    st.r1Im = CA_C(0.0);
    if (!CA_NAME(PrefilterStateValid)(&st)) {
        return CONEATT_ERR_INVALID_SETTINGS;
    }
    *state = st;
    return CONEATT_OK;
}

/* 1/H(iν) of the 2nd-order Butterworth with 1/ωc = inverseCutoff: (1 − u²) + i√2·u, u = ν/ωc;
 * 1 without a filter (inverseCutoff 0). */
static void CA_NAME(ButterworthInverse)(CA_REAL nu, CA_REAL inverseCutoff, CA_REAL *re, CA_REAL *im)
{
    const CA_REAL u = nu * inverseCutoff;
    *re = CA_C(1.0) - u * u;
    *im = CA_SQRT2 * u;
}

/* Step 3's coefficients at ν: the compensated phasor is X = A·r + B·conj(r). Equal radial filters:
 * A = 1/H(iν), B = 0. Different ones: A = conj(S)/(|S|² − |D|²), B = −conj(D)/(|S|² − |D|²),
 * S = (Hy + Hz)/2, D = (Hy − Hz)/2. */
static void CA_NAME(CompensationCoefficients)(CA_NAME(ConeattPrefilterState) * s, CA_REAL nu)
{
    CA_REAL gyRe;
    CA_REAL gyIm;
    CA_NAME(ButterworthInverse)(nu, s->inverseCutoff[0], &gyRe, &gyIm);
    s->compBRe = CA_C(0.0);
    s->compBIm = CA_C(0.0);
    if ((s->flags & CA_PF_RADIAL_DIFFER) == 0u) {
        s->compARe = gyRe;
        s->compAIm = gyIm;
    } else {
        CA_REAL gzRe;
        CA_REAL gzIm;
        CA_REAL m;
        CA_REAL hyRe;
        CA_REAL hyIm;
        CA_REAL hzRe;
        CA_REAL hzIm;
        CA_REAL den;
        CA_NAME(ButterworthInverse)(nu, s->inverseCutoff[1], &gzRe, &gzIm);
        m = CA_C(1.0) / (gyRe * gyRe + gyIm * gyIm);
        hyRe = gyRe * m;
        hyIm = -gyIm * m;
        m = CA_C(1.0) / (gzRe * gzRe + gzIm * gzIm);
        hzRe = gzRe * m;
        hzIm = -gzIm * m;
        den = hyRe * hzRe + hyIm * hzIm; /* |S|² − |D|² = Re(Hy·conj(Hz)) */
        if (!(den > CA_C(1.0e-6))) {
            /* the two filters' phases differ by ~90° or more at ν: no stable inverse; the mean
             * inverse instead (documented fallback, never reached with cutoffs within ~2×) */
            s->compARe = CA_C(0.5) * (gyRe + gzRe);
            s->compAIm = CA_C(0.5) * (gyIm + gzIm);
            return;
        }
        den = CA_C(0.5) / den;
        s->compARe = (hyRe + hzRe) * den; /* conj(S)/den */
        s->compAIm = -(hyIm + hzIm) * den;
        s->compBRe = -(hyRe - hzRe) * den; /* −conj(D)/den */
        s->compBIm = (hyIm - hzIm) * den;
    }
}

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

/* ---- pre-launch rest biases ----------------------------------------------------------------- */

static bool CA_NAME(RestBiasSettingsValid)(const CA_NAME(ConeattRestBiasSettings) * c)
{
    return c->minSamples >= 2u && CA_NAME(IsFinite)(c->maxRestRateRadps) &&
           c->maxRestRateRadps > CA_C(0.0) && c->maxRestRateRadps <= CA_C(1.0e5);
}

static bool CA_NAME(RestBiasStateValid)(const CA_NAME(ConeattRestBiasState) * s)
{
    CA_REAL sum = s->settings.maxRestRateRadps;
    uint32_t i;
    if (s->guard != CA_RESTBIAS_GUARD || !CA_NAME(RestBiasSettingsValid)(&s->settings) ||
        s->movingSamples > s->samples) {
        return false;
    }
    for (i = 0u; i < 3u; i++) {
        sum += s->shift[i] + s->sum[i] + s->sumLow[i] + s->sumSq[i] + s->sumSqLow[i];
    }
    return CA_NAME(IsFinite)(sum);
}

ConeattStatus CA_NAME(ConeattRestBiasInitialise)(CA_NAME(ConeattRestBiasState) * state,
                                                 const CA_NAME(ConeattRestBiasSettings) * settings)
{
    CA_NAME(ConeattRestBiasState) st;
    uint32_t i;
    if (state == NULL || settings == NULL) {
        return CONEATT_ERR_NULL_POINTER;
    }
    if (!CA_NAME(RestBiasSettingsValid)(settings)) {
        return CONEATT_ERR_INVALID_SETTINGS;
    }
    st.guard = CA_RESTBIAS_GUARD;
    st.samples = 0u;
    st.movingSamples = 0u;
    st.settings = *settings;
    for (i = 0u; i < 3u; i++) {
        st.shift[i] = CA_C(0.0);
        st.sum[i] = CA_C(0.0);
        st.sumLow[i] = CA_C(0.0);
        st.sumSq[i] = CA_C(0.0);
        st.sumSqLow[i] = CA_C(0.0);
    }
    *state = st;
    return CONEATT_OK;
}

/* sum + low += v (Neumaier's compensated summation: the error of every addition kept in low). */
static void CA_NAME(CompensatedAdd)(CA_REAL *sum, CA_REAL *low, CA_REAL v)
{
    const CA_REAL t = *sum + v;
    if (CA_FABS(*sum) >= CA_FABS(v)) {
        *low += (*sum - t) + v;
    } else {
        *low += (v - t) + *sum;
    }
    *sum = t;
}

ConeattStatus CA_NAME(ConeattRestBiasAdd)(CA_NAME(ConeattRestBiasState) * state,
                                          const CA_NAME(ConeattVector3) * rates)
{
    CA_REAL w[3];
    bool moving = false;
    uint32_t i;
    if (state == NULL || rates == NULL) {
        return CONEATT_ERR_NULL_POINTER;
    }
    if (!CA_NAME(RestBiasStateValid)(state)) {
        return CONEATT_ERR_NOT_INITIALISED;
    }
    w[0] = rates->x;
    w[1] = rates->y;
    w[2] = rates->z;
    for (i = 0u; i < 3u; i++) {
        if (!CA_NAME(IsFinite)(w[i])) {
            return CONEATT_ERR_NON_FINITE_INPUT;
        }
        if (CA_FABS(w[i]) > state->settings.maxRestRateRadps) {
            moving = true;
        }
    }
    if (state->samples == UINT32_MAX) {
        return CONEATT_ERR_INPUT_RANGE; /* the count would wrap */
    }
    if (moving) {
        /* counted, not summed: the window is refused anyway, and a huge rate must not overflow
         * the squares */
        state->movingSamples++;
        state->samples++;
        return CONEATT_OK;
    }
    if (state->samples == state->movingSamples) {
        /* first summed sample: the sums are of ω − shift, so they stay small */
        for (i = 0u; i < 3u; i++) {
            state->shift[i] = w[i];
        }
    }
    for (i = 0u; i < 3u; i++) {
        const CA_REAL d = w[i] - state->shift[i];
        CA_NAME(CompensatedAdd)(&state->sum[i], &state->sumLow[i], d);
        CA_NAME(CompensatedAdd)(&state->sumSq[i], &state->sumSqLow[i], d * d);
    }
    state->samples++;
    return CONEATT_OK;
}

ConeattStatus CA_NAME(ConeattRestBiasFinish)(const CA_NAME(ConeattRestBiasState) * state,
                                             CA_NAME(ConeattRestBiasResult) * result)
{
    CA_NAME(ConeattRestBiasResult) r;
    CA_REAL n;
    uint32_t i;
    if (state == NULL || result == NULL) {
        return CONEATT_ERR_NULL_POINTER;
    }
    if (!CA_NAME(RestBiasStateValid)(state)) {
        return CONEATT_ERR_NOT_INITIALISED;
    }
    if (state->movingSamples > 0u) {
        return CONEATT_ERR_NOT_AT_REST;
    }
    if (state->samples < state->settings.minSamples) {
        return CONEATT_ERR_TOO_FEW_SAMPLES;
    }
    n = (CA_REAL)state->samples;
    for (i = 0u; i < 3u; i++) {
        const CA_REAL sum = state->sum[i] + state->sumLow[i];
        const CA_REAL sumSq = state->sumSq[i] + state->sumSqLow[i];
        const CA_REAL meanShifted = sum / n;
        CA_REAL variance = (sumSq - sum * meanShifted) / (n - CA_C(1.0));
        if (!(variance > CA_C(0.0))) {
            variance = CA_C(0.0);
        }
        r.meanRadps[i] = state->shift[i] + meanShifted;
        r.sampleStdRadps[i] = CA_SQRT(variance);
        r.standardErrorRadps[i] = r.sampleStdRadps[i] / CA_SQRT(n);
    }
    r.samples = state->samples;
    *result = r;
    return CONEATT_OK;
}
