/*
 * coneatt_correction_twin.inc — ConeattSetCorrection / ConeattGetCorrection for one precision twin,
 * in the vocabulary of coneatt_twin.h. Included by test_coneatt_correction.c once per twin.
 *
 * References are runs of the library without a switch: a switch may change nothing but the mode,
 * and from the next step boundary on a switched state steps exactly like one that had the new mode.
 */

/* Body rates of the static cone of eq. (2) (1440 °/s spin, 180 °/s coning, α = 5°) at sample i of
 * 1 kHz, with a longitudinal scale error k = 1e-3 (the error the correction removes). */
static CA_NAME(ConeattVector3) CA_NAME(CorrCone)(uint32_t i)
{
    double w[3];
    CA_NAME(ConeattVector3) v;
    StaticConePaperRates((unsigned long)i, w);
    v.x = (CA_REAL)(w[0] * 1.001);
    v.y = (CA_REAL)w[1];
    v.z = (CA_REAL)w[2];
    return v;
}

static void CA_NAME(CorrInitialise)(CA_NAME(ConeattState) * s, ConeattCorrection mode)
{
    CA_NAME(ConeattSettings) c = CA_NAME(coneattSettingsDefault);
    c.correction = mode;
    (void)memset(s, 0, sizeof(*s));
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattInitialise)(s, &c));
}

static void CA_NAME(CorrFeed)(CA_NAME(ConeattState) * s, uint32_t from, uint32_t n)
{
    uint32_t i;
    for (i = from; i < from + n; ++i) {
        const CA_NAME(ConeattVector3) v = CA_NAME(CorrCone)(i);
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattUpdate)(s, &v));
    }
}

static void CA_NAME(ExpectModes)(const CA_NAME(ConeattState) * s, ConeattCorrection current,
                                 ConeattCorrection next)
{
    ConeattCorrection c = (ConeattCorrection)99;
    ConeattCorrection n = (ConeattCorrection)99;
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattGetCorrection)(s, &c, &n));
    TEST_ASSERT_EQUAL_INT(current, c);
    TEST_ASSERT_EQUAL_INT(next, n);
}

/* The step in progress keeps the old mode; the switched state equals an unswitched one but for the
 * mode; from the boundary on it steps exactly like a state that has the new mode. Both with two
 * samples held (k, k+1) and with one (k). */
static void CA_NAME(SwitchAtNextBoundary)(uint32_t held)
{
    CA_NAME(ConeattState) x;
    CA_NAME(ConeattState) y;
    CA_NAME(ConeattAttitude) ax;
    CA_NAME(ConeattAttitude) ay;
    const uint32_t before = 201u + (held - 1u); /* 201 samples: 100 steps + sample k held */
    const uint32_t toBoundary = 3u - held;      /* samples that complete the step in progress */
    CA_NAME(CorrInitialise)(&x, CONEATT_CORRECTION_NONE);
    CA_NAME(CorrFeed)(&x, 0u, before);
    y = x;
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattSetCorrection)(&x, CONEATT_CORRECTION_PAPER));
    CA_NAME(ExpectModes)(&x, CONEATT_CORRECTION_NONE, CONEATT_CORRECTION_PAPER);
    CA_NAME(CorrFeed)(&x, before, toBoundary);
    CA_NAME(CorrFeed)(&y, before, toBoundary);
    CA_NAME(ExpectModes)(&x, CONEATT_CORRECTION_PAPER, CONEATT_CORRECTION_PAPER);
    /* the step in progress ran uncorrected: the same attitude, revolutions, index as y (zeroed
     * first: the getter writes the fields, not the padding) */
    (void)memset(&ax, 0, sizeof(ax));
    (void)memset(&ay, 0, sizeof(ay));
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattGetAttitude)(&x, &ax));
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattGetAttitude)(&y, &ay));
    TEST_ASSERT_EQUAL_MEMORY(&ay, &ax, sizeof(ax));
    /* y with the new mode written in is now x, byte for byte */
    y.correction = CONEATT_CORRECTION_PAPER;
    y.nextCorrection = CONEATT_CORRECTION_PAPER;
    TEST_ASSERT_EQUAL_MEMORY(&y, &x, sizeof(x));
    /* ... and both step alike under PAPER, which now corrects (Δε != 0 at k = 1e-3) */
    CA_NAME(CorrFeed)(&x, before + toBoundary, 40u);
    CA_NAME(CorrFeed)(&y, before + toBoundary, 40u);
    TEST_ASSERT_EQUAL_MEMORY(&y, &x, sizeof(x));
    {
        CA_NAME(ConeattAngle) corr;
        uint32_t skips = 1u;
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattGetRollCorrection)(&x, &corr, &skips));
        TEST_ASSERT_EQUAL_UINT32(0u, skips);
        TEST_ASSERT_TRUE(corr.angle != CA_C(0.0));
    }
}

static void CA_NAME(SwitchBeforeFirstSample)(void)
{
    CA_NAME(ConeattState) x;
    CA_NAME(ConeattState) z;
    CA_NAME(CorrInitialise)(&x, CONEATT_CORRECTION_PAPER);
    CA_NAME(CorrInitialise)(&z, CONEATT_CORRECTION_NONE);
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattSetCorrection)(&x, CONEATT_CORRECTION_NONE));
    CA_NAME(ExpectModes)(&x, CONEATT_CORRECTION_NONE, CONEATT_CORRECTION_NONE);
    /* from the first step: the same as a state initialised with NONE */
    CA_NAME(CorrFeed)(&x, 0u, 31u);
    CA_NAME(CorrFeed)(&z, 0u, 31u);
    TEST_ASSERT_EQUAL_MEMORY(&z, &x, sizeof(x));
}

static void CA_NAME(SwitchBackBeforeBoundary)(void)
{
    CA_NAME(ConeattState) x;
    CA_NAME(ConeattState) y;
    CA_NAME(CorrInitialise)(&x, CONEATT_CORRECTION_PAPER);
    CA_NAME(CorrFeed)(&x, 0u, 12u); /* k and k+1 held */
    y = x;
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattSetCorrection)(&x, CONEATT_CORRECTION_NONE));
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattSetCorrection)(&x, CONEATT_CORRECTION_PAPER));
    TEST_ASSERT_EQUAL_MEMORY(&y, &x, sizeof(x)); /* the later call replaced the pending one */
    CA_NAME(CorrFeed)(&x, 12u, 9u);
    CA_NAME(CorrFeed)(&y, 12u, 9u);
    TEST_ASSERT_EQUAL_MEMORY(&y, &x, sizeof(x));
}

static void CA_NAME(SetCorrectionErrors)(void)
{
    CA_NAME(ConeattState) x;
    CA_NAME(ConeattState) before;
    ConeattCorrection c;
    ConeattCorrection n;
    CA_NAME(CorrInitialise)(&x, CONEATT_CORRECTION_PAPER);
    CA_NAME(CorrFeed)(&x, 0u, 7u);
    before = x;
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_INVALID_SETTINGS,
                          CA_NAME(ConeattSetCorrection)(&x, (ConeattCorrection)7));
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_INVALID_SETTINGS,
                          CA_NAME(ConeattSetCorrection)(&x, (ConeattCorrection)-1));
    TEST_ASSERT_EQUAL_MEMORY(&before, &x, sizeof(x));
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NULL_POINTER,
                          CA_NAME(ConeattSetCorrection)(NULL, CONEATT_CORRECTION_NONE));
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NULL_POINTER, CA_NAME(ConeattGetCorrection)(&x, NULL, &n));
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NULL_POINTER, CA_NAME(ConeattGetCorrection)(&x, &c, NULL));
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NULL_POINTER, CA_NAME(ConeattGetCorrection)(NULL, &c, &n));
    /* a state never initialised or corrupted: refused, untouched */
    x.guard ^= 1u;
    before = x;
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NOT_INITIALISED,
                          CA_NAME(ConeattSetCorrection)(&x, CONEATT_CORRECTION_NONE));
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NOT_INITIALISED, CA_NAME(ConeattGetCorrection)(&x, &c, &n));
    TEST_ASSERT_EQUAL_MEMORY(&before, &x, sizeof(x));
    /* a corrupted pending mode makes the state invalid for every call */
    x.guard ^= 1u;
    x.nextCorrection = (ConeattCorrection)5;
    {
        const CA_NAME(ConeattVector3) v = CA_NAME(CorrCone)(7u);
        before = x;
        TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NOT_INITIALISED, CA_NAME(ConeattUpdate)(&x, &v));
        TEST_ASSERT_EQUAL_MEMORY(&before, &x, sizeof(x));
    }
}
