/*
 * coneatt_restbias.inc — the pre-launch rest-bias estimate of coneatt_prefilter.h
 * (ConeattRestBias*). Compiled per precision after coneatt_prefilter_fit.inc (its guard
 * CA_RESTBIAS_GUARD is defined in coneatt_prefilter.inc).
 */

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
