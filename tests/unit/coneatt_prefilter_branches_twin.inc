/*
 * coneatt_prefilter_branches_twin.inc — the measurement pre-processing's paths (coneatt_prefilter.h)
 * the other prefilter tests leave untaken, for one precision twin. Included by
 * tests/unit/test_coneatt_prefilter_branches.c once per twin, in the twin vocabulary of
 * coneatt_twin.h. Expected values come from the documented ranges and the error contract
 * (coneatt_prefilter_types.inc, coneatt_prefilter.h: a refused call writes nothing) and from
 * arithmetic done here by hand (mean and standard deviation of 1, 2, 3; an input passed through
 * untouched when there is no filter and no offset removal).
 */

/* One settings field set to one value (the field chosen by index, so one table drives it). */
static void CA_NAME(PfSetField)(CA_NAME(ConeattPrefilterSettings) * c, int field, CA_REAL v)
{
    switch (field) {
    case 0: c->sampleRateHz = v; break;
    case 1: c->restBiasRadps[2] = v; break;
    case 2: c->offsetWindowRevolutions = v; break;
    case 3: c->maxOffsetWindowS = v; break;
    case 4: c->frequencyWindowRevolutions = v; break;
    case 5: c->frequencyMinWindowS = v; break;
    case 6: c->restartFraction = v; break;
    case 7: c->minRadialRateRadps = v; break;
    case 8: c->maxRateRadps = v; break;
    case 9:
        c->filter[1].type = CONEATT_GYRO_FILTER_BUTTERWORTH2;
        c->filter[1].cutoffHz = v;
        break;
    default:
        c->filter[0].type = CONEATT_GYRO_FILTER_BUTTERWORTH2;
        c->filter[0].cutoffHz = v;
        break;
    }
}

static ConeattStatus CA_NAME(PfInitialiseWith)(int field, CA_REAL v)
{
    CA_NAME(ConeattPrefilterSettings) c = CA_NAME(coneattPrefilterSettingsDefault);
    CA_NAME(ConeattPrefilterState) s;
    CA_NAME(ConeattPrefilterState) before;
    ConeattStatus status;
    CA_NAME(PfSetField)(&c, field, v);
    (void)memset(&s, 0x3C, sizeof s);
    before = s;
    status = CA_NAME(ConeattPrefilterInitialise)(&s, &c);
    if (status != CONEATT_OK) {
        TEST_ASSERT_EQUAL_MEMORY(&before, &s, sizeof s);
    }
    return status;
}

/* Every real field of the settings: NaN, just outside each end of its documented range, and each
 * end (defaults: fs = 1000 Hz, K = 8, so 4·K·Δt = 0.032 s, 2·K·Δt = 0.016 s, maxOffsetWindowS = 2). */
static void CA_NAME(PfSettingsEdges)(void)
{
    const CA_REAL nan = (CA_REAL)NAN;
    /* field, refused values (3), accepted ends (2) */
    static const struct {
        int field;
        double bad[3];
        double good[2];
    } t[] = {
        { 0, { 0.999, 1.0e6 * 1.001, -1.0 }, { 500.0, 1.0e6 } }, /* 1 Hz: 4·K·Δt > 2 s */
        { 1, { 10.001, -10.001, 1.0e30 }, { 10.0, -10.0 } },
        { 2, { 0.499, 1000.001, 0.0 }, { 0.5, 1000.0 } },
        { 3, { 0.0319, 1000.001, -1.0 }, { 0.05, 1000.0 } }, /* >= frequencyMinWindowS */
        { 4, { 0.499, 1000.001, 0.0 }, { 0.5, 1000.0 } },
        { 5, { 0.0159, 2.001, -1.0 }, { 0.0161, 2.0 } },
        { 6, { 0.0, 1.001, -0.5 }, { 1.0e-9, 1.0 } },
        { 7, { -1.0e-9, 1.0e5 * 1.001, -1.0 }, { 0.0, 1.0e5 } },
        { 8, { 0.0, 1.0e5 * 1.001, -1.0 }, { 1.0e-9, 1.0e5 } },
        { 9, { 0.0, 500.0, -1.0 }, { 499.9, 1.0e-3 } },
        { 10, { 0.0, 500.0, 1.0e9 }, { 499.9, 1.0e-3 } },
    };
    size_t i;
    int j;
    for (i = 0u; i < sizeof t / sizeof t[0]; i++) {
        TEST_ASSERT_EQUAL_INT(CONEATT_ERR_INVALID_SETTINGS,
                              CA_NAME(PfInitialiseWith)(t[i].field, nan));
        for (j = 0; j < 3; j++) {
            TEST_ASSERT_EQUAL_INT(CONEATT_ERR_INVALID_SETTINGS,
                                  CA_NAME(PfInitialiseWith)(t[i].field, (CA_REAL)t[i].bad[j]));
        }
        for (j = 0; j < 2; j++) {
            TEST_ASSERT_EQUAL_INT(CONEATT_OK,
                                  CA_NAME(PfInitialiseWith)(t[i].field, (CA_REAL)t[i].good[j]));
        }
    }
    {
        CA_NAME(ConeattPrefilterSettings) c = CA_NAME(coneattPrefilterSettingsDefault);
        CA_NAME(ConeattPrefilterState) s;
        c.filter[2].type = (ConeattGyroFilterType)7; /* neither NONE nor BUTTERWORTH2 */
        TEST_ASSERT_EQUAL_INT(CONEATT_ERR_INVALID_SETTINGS,
                              CA_NAME(ConeattPrefilterInitialise)(&s, &c));
        c = CA_NAME(coneattPrefilterSettingsDefault);
        c.fitDecimation = 0u;
        TEST_ASSERT_EQUAL_INT(CONEATT_ERR_INVALID_SETTINGS,
                              CA_NAME(ConeattPrefilterInitialise)(&s, &c));
        c.fitDecimation = 65u;
        TEST_ASSERT_EQUAL_INT(CONEATT_ERR_INVALID_SETTINGS,
                              CA_NAME(ConeattPrefilterInitialise)(&s, &c));
        c.fitDecimation = 64u; /* 4·64·Δt = 0.256 s <= maxOffsetWindowS, 2·64·Δt > 0.05 s */
        c.frequencyMinWindowS = CA_C(0.128);
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattPrefilterInitialise)(&s, &c));
        TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NULL_POINTER,
                              CA_NAME(ConeattPrefilterInitialise)(NULL, &c));
        TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NULL_POINTER,
                              CA_NAME(ConeattPrefilterInitialise)(&s, NULL));
    }
    /* a cutoff in range whose derived group delay √2/(2π·fc) is beyond the float range: the
     * initialisation's own check of the state it built refuses it */
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_INVALID_SETTINGS, CA_NAME(PfInitialiseWith)(10, CA_TINY));
}

/* A state initialised with the defaults and fed n zero samples. */
static void CA_NAME(PfStarted)(CA_NAME(ConeattPrefilterState) * s, uint32_t n)
{
    const CA_NAME(ConeattVector3) zero = { CA_C(0.0), CA_C(0.0), CA_C(0.0) };
    CA_NAME(ConeattVector3) out;
    uint32_t i;
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattPrefilterInitialise)(
                                          s, &CA_NAME(coneattPrefilterSettingsDefault)));
    for (i = 0u; i < n; i++) {
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattPrefilterUpdate)(s, &zero, &out));
    }
}

/* One corruption of a started state (at a fit sample: phase 0), chosen by index. */
static void CA_NAME(PfCorrupt)(CA_NAME(ConeattPrefilterState) * s, int k)
{
    switch (k) {
    case 0: s->guard ^= 1u; break;
    case 1: s->flags |= 256u; break; /* beyond the eight documented bits */
    case 2: s->blockCount = 9u; break;
    case 3: s->settings.fitDecimation = 0u; break;
    case 4: s->settings.fitDecimation = 65u; break;
    case 5: s->fitPhase = 8u; break; /* K = 8: the phase is in [0, 8) */
    case 6: s->prevRadial[1] = (CA_REAL)NAN; break;
    case 7: s->settings.maxRateRadps = CA_C(2.0e5); break; /* finite, beyond 1e5 */
    default: s->s0 = CA_C(2.0e12); break;                  /* finite, beyond any window */
    }
}

/* Every check of the state: the update (at a fit sample) and the estimates refuse it, write
 * nothing. */
static void CA_NAME(PfCorruptStates)(void)
{
    const CA_NAME(ConeattVector3) in = { CA_C(1.0), CA_C(0.5), CA_C(-0.5) };
    CA_NAME(ConeattPrefilterState) s;
    CA_NAME(ConeattPrefilterState) before;
    CA_NAME(ConeattVector3) out = { CA_C(7.0), CA_C(7.0), CA_C(7.0) };
    CA_NAME(ConeattPrefilterEstimates) e;
    CA_NAME(ConeattPrefilterEstimates) eBefore;
    int k;
    (void)memset(&e, 0x5A, sizeof e);
    eBefore = e;
    for (k = 0; k < 9; k++) {
        CA_NAME(PfStarted)(&s, 8u); /* 8 samples: the next is a fit sample */
        TEST_ASSERT_EQUAL_UINT32(0u, s.fitPhase);
        CA_NAME(PfCorrupt)(&s, k);
        before = s;
        TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NOT_INITIALISED,
                              CA_NAME(ConeattPrefilterUpdate)(&s, &in, &out));
        TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NOT_INITIALISED,
                              CA_NAME(ConeattPrefilterGetEstimates)(&s, &e));
        TEST_ASSERT_EQUAL_MEMORY(&before, &s, sizeof s);
        TEST_ASSERT_EQUAL_MEMORY(&eBefore, &e, sizeof e);
        TEST_ASSERT_EQUAL_DOUBLE(7.0, (double)out.x);
    }
    CA_NAME(PfStarted)(&s, 1u);
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NULL_POINTER,
                          CA_NAME(ConeattPrefilterGetEstimates)(&s, NULL));
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NULL_POINTER,
                          CA_NAME(ConeattPrefilterGetEstimates)(NULL, &e));
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NULL_POINTER,
                          CA_NAME(ConeattPrefilterUpdate)(&s, NULL, &out));
}

/* Between fit samples (phase 1..K−1) only a few fields are read: a bad maximum rate, a NaN rest
 * bias and a bad phase are caught there too, and nothing is written. */
static void CA_NAME(PfCorruptLightPath)(void)
{
    const CA_NAME(ConeattVector3) in = { CA_C(1.0), CA_C(0.5), CA_C(-0.5) };
    CA_NAME(ConeattPrefilterState) s;
    CA_NAME(ConeattPrefilterState) before;
    CA_NAME(ConeattVector3) out;
    int k;
    for (k = 0; k < 3; k++) {
        CA_NAME(PfStarted)(&s, 3u);
        TEST_ASSERT_EQUAL_UINT32(3u, s.fitPhase);
        if (k == 0) {
            s.settings.maxRateRadps = (CA_REAL)NAN; /* every input compares false with it */
        } else if (k == 1) {
            s.settings.restBiasRadps[0] = (CA_REAL)NAN;
        } else {
            s.settings.fitDecimation = 3u; /* the phase 3 is then out of [0, 3) */
        }
        before = s;
        TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NOT_INITIALISED,
                              CA_NAME(ConeattPrefilterUpdate)(&s, &in, &out));
        TEST_ASSERT_EQUAL_MEMORY(&before, &s, sizeof s);
    }
}

/* Without offset removal and without filters the output is the input (no rest bias): whatever
 * the radial frequency estimate does. Runs a radial rate that stands still (ν = 0: the window
 * bounds of the fit and of the frequency EMA are at their minimum), one that reverses every fit
 * sample (no phase increment can be measured) and one below minRadialRateRadps; the frequency
 * counter saturates instead of wrapping. */
static void CA_NAME(PfPassThrough)(void)
{
    CA_NAME(ConeattPrefilterSettings) c = CA_NAME(coneattPrefilterSettingsDefault);
    CA_NAME(ConeattPrefilterState) s;
    CA_NAME(ConeattVector3) in;
    CA_NAME(ConeattVector3) out;
    CA_NAME(ConeattPrefilterEstimates) e;
    int run;
    uint32_t i;
    c.removeRadialOffsets = false;
    c.fitDecimation = 1u;
    c.minRadialRateRadps = CA_C(0.1);
    for (run = 0; run < 3; run++) {
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattPrefilterInitialise)(&s, &c));
        s.frequencyUpdates = UINT32_MAX - 1u;
        for (i = 0u; i < 20u; i++) {
            in.x = CA_C(0.0);
            in.y = (run == 0)   ? CA_C(0.75)
                   : (run == 1) ? (((i & 1u) != 0u) ? CA_C(-0.75) : CA_C(0.75))
                                : CA_C(0.0625);                    /* below minRadialRateRadps */
            in.z = (run == 2 && i == 10u) ? CA_C(0.5) : CA_C(0.0); /* one sample above it */
            TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattPrefilterUpdate)(&s, &in, &out));
            TEST_ASSERT_EQUAL_DOUBLE((double)in.x, (double)out.x);
            TEST_ASSERT_EQUAL_DOUBLE((double)in.y, (double)out.y);
            TEST_ASSERT_EQUAL_DOUBLE((double)in.z, (double)out.z);
        }
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattPrefilterGetEstimates)(&s, &e));
        /* a standing radial rate: zero phase increment, νc stays 0 */
        TEST_ASSERT_EQUAL_DOUBLE(0.0, (double)e.coningRateRadps);
        TEST_ASSERT_EQUAL_UINT32(20u, e.samples);
        /* 19 fit samples with a previous one, each counted (run 0), saturating at 2^32 − 1 */
        TEST_ASSERT_EQUAL_UINT32(run == 0 ? UINT32_MAX : UINT32_MAX - 1u, s.frequencyUpdates);
    }
    /* the sample counter saturates */
    s.samples = UINT32_MAX;
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattPrefilterUpdate)(&s, &in, &out));
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattPrefilterGetEstimates)(&s, &e));
    TEST_ASSERT_EQUAL_UINT32(UINT32_MAX, e.samples);
}

/* A spin so fast for the sample rate that 1 − λ, |ν|·K·Δt/(2π·N), exceeds its cap of 0.5: fs =
 * 1 Hz, K = 1, N = 0.5 turns, ωx = 2 rad/s, no radial rate: 2/(2π·0.5) = 0.64. A state with no
 * radial rate has nothing to remove (the fit's offsets and rotating part stay 0), so the output is
 * the input. */
static void CA_NAME(PfWindowCap)(void)
{
    CA_NAME(ConeattPrefilterSettings) c = CA_NAME(coneattPrefilterSettingsDefault);
    CA_NAME(ConeattPrefilterState) s;
    const CA_NAME(ConeattVector3) in = { CA_C(2.0), CA_C(0.0), CA_C(0.0) };
    CA_NAME(ConeattVector3) out;
    CA_NAME(ConeattPrefilterEstimates) e;
    uint32_t i;
    c.sampleRateHz = CA_C(1.0);
    c.fitDecimation = 1u;
    c.offsetWindowRevolutions = CA_C(0.5);
    c.maxOffsetWindowS = CA_C(100.0);
    c.frequencyMinWindowS = CA_C(2.0);
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattPrefilterInitialise)(&s, &c));
    for (i = 0u; i < 6u; i++) {
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattPrefilterUpdate)(&s, &in, &out));
        TEST_ASSERT_EQUAL_DOUBLE(2.0, (double)out.x);
        TEST_ASSERT_EQUAL_DOUBLE(0.0, (double)out.y);
        TEST_ASSERT_EQUAL_DOUBLE(0.0, (double)out.z);
    }
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattPrefilterGetEstimates)(&s, &e));
    /* λ = 0.5: Σλ^k over 6 fit samples = 2 − 2^−5 = 1.96875 */
    TEST_ASSERT_EQUAL_DOUBLE(1.96875, (double)e.windowSamples);
    TEST_ASSERT_EQUAL_DOUBLE(0.0, (double)e.coningAmplitudeRadps);
    TEST_ASSERT_EQUAL_DOUBLE(0.0, (double)e.offsetRadps[0]);
}

/* ---- pre-launch rest biases -------------------------------------------------------------- */

static ConeattStatus CA_NAME(RbInitialiseWith)(uint32_t minSamples, CA_REAL maxRest)
{
    CA_NAME(ConeattRestBiasSettings) c = CA_NAME(coneattRestBiasSettingsDefault);
    CA_NAME(ConeattRestBiasState) s;
    CA_NAME(ConeattRestBiasState) before;
    ConeattStatus status;
    c.minSamples = minSamples;
    c.maxRestRateRadps = maxRest;
    (void)memset(&s, 0xC3, sizeof s);
    before = s;
    status = CA_NAME(ConeattRestBiasInitialise)(&s, &c);
    if (status != CONEATT_OK) {
        TEST_ASSERT_EQUAL_MEMORY(&before, &s, sizeof s);
    }
    return status;
}

/* The settings' ranges (minSamples >= 2, maxRestRateRadps finite in (0, 1e5]), the NULL
 * arguments, and a corrupted accumulator refused by Add and Finish. */
static void CA_NAME(RbContract)(void)
{
    CA_NAME(ConeattRestBiasState) s;
    CA_NAME(ConeattRestBiasState) before;
    CA_NAME(ConeattRestBiasResult) r;
    const CA_NAME(ConeattVector3) v = { CA_C(0.0), CA_C(0.0), CA_C(0.0) };
    int k;
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_INVALID_SETTINGS, CA_NAME(RbInitialiseWith)(1u, CA_C(0.1)));
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_INVALID_SETTINGS,
                          CA_NAME(RbInitialiseWith)(2u, (CA_REAL)NAN));
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_INVALID_SETTINGS, CA_NAME(RbInitialiseWith)(2u, CA_C(0.0)));
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_INVALID_SETTINGS,
                          CA_NAME(RbInitialiseWith)(2u, CA_C(1.0001e5)));
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_INVALID_SETTINGS,
                          CA_NAME(RbInitialiseWith)(2u, (CA_REAL)INFINITY));
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(RbInitialiseWith)(2u, CA_C(1.0e5)));
    TEST_ASSERT_EQUAL_INT(
        CONEATT_ERR_NULL_POINTER,
        CA_NAME(ConeattRestBiasInitialise)(NULL, &CA_NAME(coneattRestBiasSettingsDefault)));
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NULL_POINTER, CA_NAME(ConeattRestBiasInitialise)(&s, NULL));
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattRestBiasInitialise)(
                                          &s, &CA_NAME(coneattRestBiasSettingsDefault)));
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NULL_POINTER, CA_NAME(ConeattRestBiasAdd)(NULL, &v));
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NULL_POINTER, CA_NAME(ConeattRestBiasAdd)(&s, NULL));
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NULL_POINTER, CA_NAME(ConeattRestBiasFinish)(NULL, &r));
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NULL_POINTER, CA_NAME(ConeattRestBiasFinish)(&s, NULL));
    for (k = 0; k < 4; k++) {
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattRestBiasInitialise)(
                                              &s, &CA_NAME(coneattRestBiasSettingsDefault)));
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattRestBiasAdd)(&s, &v));
        switch (k) {
        case 0: s.guard ^= 1u; break;
        case 1: s.settings.minSamples = 1u; break;
        case 2: s.movingSamples = 2u; break; /* more moving samples than samples */
        default: s.sumSq[1] = (CA_REAL)INFINITY; break;
        }
        before = s;
        TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NOT_INITIALISED, CA_NAME(ConeattRestBiasAdd)(&s, &v));
        TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NOT_INITIALISED, CA_NAME(ConeattRestBiasFinish)(&s, &r));
        TEST_ASSERT_EQUAL_MEMORY(&before, &s, sizeof s);
    }
}

/* The statistics, worked out by hand: samples 1, 2, 3 (+ a shift) have mean 2, sample standard
 * deviation 1, standard error 1/√3; a constant window has deviation 0 exactly; a moving sample,
 * a short window, a non-finite input and a full counter are refused. */
static void CA_NAME(RbStatistics)(void)
{
    CA_NAME(ConeattRestBiasSettings) c = CA_NAME(coneattRestBiasSettingsDefault);
    CA_NAME(ConeattRestBiasState) s;
    CA_NAME(ConeattRestBiasState) before;
    CA_NAME(ConeattRestBiasResult) r;
    CA_NAME(ConeattVector3) v;
    uint32_t i;
    c.minSamples = 3u;
    c.maxRestRateRadps = CA_C(10.0);
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattRestBiasInitialise)(&s, &c));
    for (i = 1u; i <= 3u; i++) {
        v.x = (CA_REAL)i * CA_C(0.5);  /* 0.5, 1, 1.5: mean 1, std 0.5 */
        v.y = CA_C(0.25);              /* constant */
        v.z = CA_C(-4.0) + (CA_REAL)i; /* -3, -2, -1: mean -2, std 1 */
        if (i < 3u) {
            TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattRestBiasAdd)(&s, &v));
            TEST_ASSERT_EQUAL_INT(CONEATT_ERR_TOO_FEW_SAMPLES,
                                  CA_NAME(ConeattRestBiasFinish)(&s, &r));
        } else {
            TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattRestBiasAdd)(&s, &v));
        }
    }
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattRestBiasFinish)(&s, &r));
    TEST_ASSERT_EQUAL_UINT32(3u, r.samples);
    TEST_ASSERT_DOUBLE_WITHIN(1e-6, 1.0, (double)r.meanRadps[0]);
    TEST_ASSERT_DOUBLE_WITHIN(1e-6, 0.5, (double)r.sampleStdRadps[0]);
    TEST_ASSERT_DOUBLE_WITHIN(1e-6, 0.5 / sqrt(3.0), (double)r.standardErrorRadps[0]);
    TEST_ASSERT_EQUAL_DOUBLE(0.25, (double)r.meanRadps[1]);
    TEST_ASSERT_EQUAL_DOUBLE(0.0, (double)r.sampleStdRadps[1]);
    TEST_ASSERT_EQUAL_DOUBLE(0.0, (double)r.standardErrorRadps[1]);
    TEST_ASSERT_DOUBLE_WITHIN(1e-6, -2.0, (double)r.meanRadps[2]);
    TEST_ASSERT_DOUBLE_WITHIN(1e-6, 1.0, (double)r.sampleStdRadps[2]);
    /* a non-finite input: refused, nothing written */
    before = s;
    v.x = CA_C(0.0);
    v.y = (CA_REAL)NAN;
    v.z = CA_C(0.0);
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NON_FINITE_INPUT, CA_NAME(ConeattRestBiasAdd)(&s, &v));
    v.y = CA_C(0.0);
    v.z = (CA_REAL)-INFINITY;
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NON_FINITE_INPUT, CA_NAME(ConeattRestBiasAdd)(&s, &v));
    TEST_ASSERT_EQUAL_MEMORY(&before, &s, sizeof s);
    /* the counter full: refused before it wraps */
    s.samples = UINT32_MAX;
    v.z = CA_C(0.0);
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_INPUT_RANGE, CA_NAME(ConeattRestBiasAdd)(&s, &v));
    /* a moving sample (|ωz| = 11 > 10): counted, the window refused */
    s.samples = 3u;
    v.z = CA_C(11.0);
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattRestBiasAdd)(&s, &v));
    TEST_ASSERT_EQUAL_UINT32(4u, s.samples);
    TEST_ASSERT_EQUAL_UINT32(1u, s.movingSamples);
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NOT_AT_REST, CA_NAME(ConeattRestBiasFinish)(&s, &r));
    /* a moving first sample: the shift is taken from the first sample summed */
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattRestBiasInitialise)(&s, &c));
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattRestBiasAdd)(&s, &v));
    v.z = CA_C(3.0);
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattRestBiasAdd)(&s, &v));
    TEST_ASSERT_EQUAL_DOUBLE(3.0, (double)s.shift[2]);
}

/* Radial filters whose phases differ by more than 90° at ν (y: Butterworth at 1 Hz, z: none, ν =
 * −ωx = −100 rad/s, u = ν/ωc = −15.9): no stable widely-linear inverse exists, the documented
 * fallback is the mean inverse A = (1/Hy + 1/Hz)/2, B = 0, with 1/H(iν) = (1 − u²) + i√2·u and
 * 1/Hz = 1. On the first sample the output is that A applied to (y, z) = (1e-3, 0). */
static void CA_NAME(PfFilterFallback)(void)
{
    CA_NAME(ConeattPrefilterSettings) c = CA_NAME(coneattPrefilterSettingsDefault);
    CA_NAME(ConeattPrefilterState) s;
    const CA_NAME(ConeattVector3) in = { CA_C(100.0), CA_C(1.0e-3), CA_C(0.0) };
    CA_NAME(ConeattVector3) out;
    const double u = -100.0 / (2.0 * 3.14159265358979323846 * 1.0);
    const double aRe = 0.5 * ((1.0 - u * u) + 1.0);
    const double aIm = 0.5 * (1.41421356237309504880 * u);
    c.filter[1].type = CONEATT_GYRO_FILTER_BUTTERWORTH2;
    c.filter[1].cutoffHz = CA_C(1.0);
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattPrefilterInitialise)(&s, &c));
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattPrefilterUpdate)(&s, &in, &out));
    TEST_ASSERT_EQUAL_DOUBLE(100.0, (double)out.x);
    TEST_ASSERT_DOUBLE_WITHIN(1e-4 * fabs(aRe) * 1.0e-3, aRe * 1.0e-3, (double)out.y);
    TEST_ASSERT_DOUBLE_WITHIN(1e-4 * fabs(aIm) * 1.0e-3, aIm * 1.0e-3, (double)out.z);
}
