/*
 * coneatt_prefilter.inc — the measurement pre-processing of coneatt_prefilter.h (rest biases,
 * spin-synchronous radial offset removal, known-filter compensation, pre-launch rest-bias
 * estimate), written once and compiled per precision after coneatt_impl.inc by coneatt_f32.c and
 * coneatt_f64.c (same macro vocabulary: CA_REAL, CA_NAME, CA_C ...; SinCos of coneatt_math.inc). The method and its
 * equations are in coneatt_prefilter.h. This part: the settings, the state's check, the
 * initialisation and the filter-compensation coefficients; the fit and the update are in
 * coneatt_prefilter_fit.inc, the pre-launch rest biases in coneatt_restbias.inc (the twins include
 * the three in this order).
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
