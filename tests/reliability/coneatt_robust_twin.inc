/*
 * coneatt_robust_twin.inc — bad input at the library API, for one precision twin. Included by
 * tests/unit/test_coneatt_robust.c once per twin, in the twin vocabulary of coneatt_twin.h
 * (CA_REAL, CA_NAME(name), CA_C(literal), CA_MAX, CA_NEXTAFTER).
 *
 * The contract (coneatt.h): every error returns a status and leaves the state exactly as it was,
 * nothing is written through an output pointer on error, and no NaN ever comes out.
 */

static void CA_NAME(InitDefault)(CA_NAME(ConeattState) * s)
{
    TEST_ASSERT_EQUAL_INT(CONEATT_OK,
                          CA_NAME(ConeattInitialise)(s, &CA_NAME(coneattSettingsDefault)));
}

/* Body rates of the static cone of eq. (2) (1440 deg/s spin, 180 deg/s coning, alpha 5 deg) at
 * sample i of 1 kHz, written here from the closed form. */
static CA_NAME(ConeattVector3) CA_NAME(Cone)(int i)
{
    double w[3];
    CA_NAME(ConeattVector3) v;
    StaticConePaperRates((unsigned long)i, w);
    v.x = (CA_REAL)w[0];
    v.y = (CA_REAL)w[1];
    v.z = (CA_REAL)w[2];
    return v;
}

static void CA_NAME(Feed)(CA_NAME(ConeattState) * s, int from, int n)
{
    int i;
    for (i = from; i < from + n; i++) {
        const CA_NAME(ConeattVector3) v = CA_NAME(Cone)(i);
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattUpdate)(s, &v));
    }
}

static bool CA_NAME(AttitudeFinite)(const CA_NAME(ConeattState) * s)
{
    CA_NAME(ConeattAttitude) a;
    CA_NAME(ConeattAngle) c;
    uint32_t skips = 0u;
    if ((CA_NAME(ConeattGetAttitude)(s, &a) != CONEATT_OK) ||
        (CA_NAME(ConeattGetRollCorrection)(s, &c, &skips) != CONEATT_OK)) {
        return false;
    }
    return isfinite(a.nutation) && isfinite(a.precession.angle) &&
           isfinite(a.precession.angleLow) && isfinite(a.spin.angle) && isfinite(a.spin.angleLow) &&
           isfinite(c.angle) && isfinite(c.angleLow);
}

/* Every call of the state-reading API on *s gives `want`, writes nothing, changes nothing. */
static void CA_NAME(ExpectRefused)(CA_NAME(ConeattState) * s, ConeattStatus want)
{
    CA_NAME(ConeattState) before;
    CA_NAME(ConeattAttitude) att;
    CA_NAME(ConeattAttitude) attBefore;
    CA_NAME(ConeattAngle) corr;
    CA_NAME(ConeattAngle) corrBefore;
    uint32_t skips = 0xA5A5A5A5u;
    const CA_NAME(ConeattVector3) v = CA_NAME(Cone)(0);
    (void)memcpy(&before, s, sizeof(before));
    (void)memset(&att, 0x5A, sizeof(att));
    (void)memset(&corr, 0x5A, sizeof(corr));
    attBefore = att;
    corrBefore = corr;
    TEST_ASSERT_EQUAL_INT(want, CA_NAME(ConeattUpdate)(s, &v));
    TEST_ASSERT_EQUAL_INT(want, CA_NAME(ConeattGetAttitude)(s, &att));
    TEST_ASSERT_EQUAL_INT(want, CA_NAME(ConeattGetRollCorrection)(s, &corr, &skips));
    TEST_ASSERT_EQUAL_MEMORY(&before, s, sizeof(before));
    TEST_ASSERT_EQUAL_MEMORY(&attBefore, &att, sizeof(att));
    TEST_ASSERT_EQUAL_MEMORY(&corrBefore, &corr, sizeof(corr));
    TEST_ASSERT_EQUAL_HEX32(0xA5A5A5A5u, skips);
}

/* ---- NULL at every pointer of every public function ------------------------------------------- */
static void CA_NAME(NullPointers)(void)
{
    CA_NAME(ConeattState) s;
    CA_NAME(ConeattState) before;
    CA_NAME(ConeattSettings) c = CA_NAME(coneattSettingsDefault);
    CA_NAME(ConeattAttitude) att;
    CA_NAME(ConeattAngle) corr;
    uint32_t skips = 7u;
    const CA_NAME(ConeattVector3) v = CA_NAME(Cone)(0);
    const CA_NAME(ConeattCone) ang = { CA_C(0.1), CA_C(0.2), CA_C(0.3) };
    CA_NAME(ConeattCone) cone = { CA_C(1.0), CA_C(2.0), CA_C(3.0) };
    const CA_NAME(ConeattCone) coneBefore = cone;
    CA_NAME(ConeattVector3) body = { CA_C(4.0), CA_C(5.0), CA_C(6.0) };
    const CA_NAME(ConeattVector3) bodyBefore = body;

    CA_NAME(InitDefault)(&s);
    CA_NAME(Feed)(&s, 0, 1);
    (void)memcpy(&before, &s, sizeof(s));
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NULL_POINTER, CA_NAME(ConeattInitialise)(NULL, &c));
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NULL_POINTER, CA_NAME(ConeattInitialise)(&s, NULL));
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NULL_POINTER, CA_NAME(ConeattUpdate)(NULL, &v));
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NULL_POINTER, CA_NAME(ConeattUpdate)(&s, NULL));
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NULL_POINTER, CA_NAME(ConeattGetAttitude)(NULL, &att));
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NULL_POINTER, CA_NAME(ConeattGetAttitude)(&s, NULL));
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NULL_POINTER,
                          CA_NAME(ConeattGetRollCorrection)(NULL, &corr, &skips));
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NULL_POINTER,
                          CA_NAME(ConeattGetRollCorrection)(&s, NULL, &skips));
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NULL_POINTER,
                          CA_NAME(ConeattGetRollCorrection)(&s, &corr, NULL));
    TEST_ASSERT_EQUAL_UINT32(7u, skips);
    TEST_ASSERT_EQUAL_MEMORY(&before, &s, sizeof(s));

    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NULL_POINTER,
                          CA_NAME(ConeattBodyRatesFromCone)(NULL, &cone, &body));
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NULL_POINTER,
                          CA_NAME(ConeattBodyRatesFromCone)(&ang, NULL, &body));
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NULL_POINTER,
                          CA_NAME(ConeattBodyRatesFromCone)(&ang, &cone, NULL));
    TEST_ASSERT_EQUAL_MEMORY(&bodyBefore, &body, sizeof(body));
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NULL_POINTER,
                          CA_NAME(ConeattConeRatesFromBody)(NULL, &body, CA_C(1e-3), &cone));
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NULL_POINTER,
                          CA_NAME(ConeattConeRatesFromBody)(&ang, NULL, CA_C(1e-3), &cone));
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NULL_POINTER,
                          CA_NAME(ConeattConeRatesFromBody)(&ang, &body, CA_C(1e-3), NULL));
    TEST_ASSERT_EQUAL_MEMORY(&coneBefore, &cone, sizeof(cone));
    TEST_ASSERT_EQUAL_DOUBLE(0.0, CA_NAME(ConeattAngleToDouble)(NULL));
}

/* ---- a state that was never initialised: zeros, ones, a pattern, one bit off the guard ---------- */
static void CA_NAME(UninitialisedState)(void)
{
    static const uint8_t patterns[] = { 0x00u, 0xFFu, 0xA5u, 0x43u };
    CA_NAME(ConeattState) s;
    size_t p;
    for (p = 0u; p < sizeof(patterns); ++p) {
        (void)memset(&s, patterns[p], sizeof(s));
        CA_NAME(ExpectRefused)(&s, CONEATT_ERR_NOT_INITIALISED);
    }
    CA_NAME(InitDefault)(&s);
    s.guard ^= 0x00010000u;
    CA_NAME(ExpectRefused)(&s, CONEATT_ERR_NOT_INITIALISED);
}

/* ---- an initialised state, then one field corrupted -------------------------------------------- */
static void CA_NAME(CorruptedFields)(void)
{
    const CA_REAL bad[3] = { (CA_REAL)NAN, (CA_REAL)INFINITY, -(CA_REAL)INFINITY };
    CA_NAME(ConeattState) good;
    uint32_t phase;
    size_t b;
    for (phase = 0u; phase < 3u; ++phase) { /* with 0, 1 and 2 samples of the step stored */
        CA_NAME(InitDefault)(&good);
        CA_NAME(Feed)(&good, 0, (int)(phase + 2u));
        TEST_ASSERT_TRUE(CA_NAME(AttitudeFinite)(&good));
        for (b = 0u; b < 3u; ++b) {
            CA_NAME(ConeattState) s;
            CA_REAL *fields[24];
            size_t n = 0u;
            size_t f;
            (void)memcpy(&s, &good, sizeof(s));
            fields[n++] = &s.nutation;
            fields[n++] = &s.precession.angle;
            fields[n++] = &s.precession.angleLow;
            fields[n++] = &s.spin.angle;
            fields[n++] = &s.spin.angleLow;
            fields[n++] = &s.rollCorrection.angle;
            fields[n++] = &s.rollCorrection.angleLow;
            fields[n++] = &s.stepSixthHi;
            fields[n++] = &s.stepSixthLo;
            fields[n++] = &s.sampleIntervalS;
            fields[n++] = &s.cotReferenceNutation;
            fields[n++] = &s.sinNutationLimit;
            fields[n++] = &s.maxRateRadps;
            fields[n++] = &s.minRadialRateSq;
            fields[n++] = &s.sampleK.x;
            fields[n++] = &s.sampleK.y;
            fields[n++] = &s.sampleK.z;
            fields[n++] = &s.sampleMid.x;
            fields[n++] = &s.sampleMid.y;
            fields[n++] = &s.sampleMid.z;
            fields[n++] = &s.radialPhaseK;
            for (f = 0u; f < n; ++f) {
                const CA_REAL keep = *fields[f];
                *fields[f] = bad[b];
                CA_NAME(ExpectRefused)(&s, CONEATT_ERR_NOT_INITIALISED);
                *fields[f] = keep;
            }
            TEST_ASSERT_EQUAL_MEMORY(&good, &s, sizeof(s));
        }
    }
    /* a step phase that cannot be */
    CA_NAME(InitDefault)(&good);
    good.samplesInStep = 3u;
    CA_NAME(ExpectRefused)(&good, CONEATT_ERR_NOT_INITIALISED);
}

/* ---- calls in an unexpected order ---------------------------------------------------------------- */
static void CA_NAME(WrongOrder)(void)
{
    CA_NAME(ConeattState) s;
    CA_NAME(ConeattState) before;
    CA_NAME(ConeattSettings) c = CA_NAME(coneattSettingsDefault);
    CA_NAME(ConeattAttitude) att;
    CA_NAME(ConeattAngle) corr;
    uint32_t skips = 9u;
    /* getters right after Initialise: the initial attitude, index 0, no correction */
    CA_NAME(InitDefault)(&s);
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattGetAttitude)(&s, &att));
    TEST_ASSERT_EQUAL_UINT32(0u, att.sampleIndex);
    TEST_ASSERT_EQUAL_DOUBLE((double)c.initial.nutation, (double)att.nutation);
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattGetRollCorrection)(&s, &corr, &skips));
    TEST_ASSERT_EQUAL_UINT32(0u, skips);
    TEST_ASSERT_EQUAL_DOUBLE(0.0, CA_NAME(ConeattAngleToDouble)(&corr));
    /* a refused re-initialisation leaves a running state running, untouched */
    CA_NAME(Feed)(&s, 0, 5);
    (void)memcpy(&before, &s, sizeof(s));
    c.sampleRateHz = CA_C(0.0);
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_INVALID_SETTINGS, CA_NAME(ConeattInitialise)(&s, &c));
    TEST_ASSERT_EQUAL_MEMORY(&before, &s, sizeof(s));
    CA_NAME(Feed)(&s, 5, 3);
    /* a good re-initialisation starts over */
    CA_NAME(InitDefault)(&s);
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattGetAttitude)(&s, &att));
    TEST_ASSERT_EQUAL_UINT32(0u, att.sampleIndex);
    TEST_ASSERT_EQUAL_UINT32(0u, s.samplesInStep);
    /* the same sample fed over and over is an input like any other */
    CA_NAME(Feed)(&s, 0, 1);
    {
        const CA_NAME(ConeattVector3) v = CA_NAME(Cone)(0);
        int i;
        for (i = 0; i < 9; i++) {
            TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattUpdate)(&s, &v));
        }
    }
    TEST_ASSERT_TRUE(CA_NAME(AttitudeFinite)(&s));
}

/* ---- rates: NaN, infinities, huge, at and just above the limit, at every step phase ------------- */
static void CA_NAME(BadRates)(void)
{
    const CA_REAL nonFinite[3] = { (CA_REAL)NAN, (CA_REAL)INFINITY, -(CA_REAL)INFINITY };
    const CA_REAL limit = CA_NAME(coneattSettingsDefault).maxRateRadps;
    const CA_REAL huge[3] = { CA_NEXTAFTER(limit, INFINITY), -CA_NEXTAFTER(limit, INFINITY),
                              CA_MAX };
    CA_NAME(ConeattState) s;
    CA_NAME(ConeattState) before;
    uint32_t phase;
    int axis;
    size_t k;
    CA_NAME(InitDefault)(&s);
    for (phase = 0u; phase < 3u; ++phase) {
        CA_NAME(Feed)(&s, (int)phase, 1);
        for (axis = 0; axis < 3; axis++) {
            for (k = 0u; k < 3u; ++k) {
                CA_NAME(ConeattVector3) v = CA_NAME(Cone)(0);
                CA_NAME(ConeattVector3) h = CA_NAME(Cone)(0);
                CA_REAL *pv = (axis == 0) ? &v.x : ((axis == 1) ? &v.y : &v.z);
                CA_REAL *ph = (axis == 0) ? &h.x : ((axis == 1) ? &h.y : &h.z);
                *pv = nonFinite[k];
                *ph = huge[k];
                (void)memcpy(&before, &s, sizeof(s));
                TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NON_FINITE_INPUT, CA_NAME(ConeattUpdate)(&s, &v));
                TEST_ASSERT_EQUAL_INT(CONEATT_ERR_INPUT_RANGE, CA_NAME(ConeattUpdate)(&s, &h));
                TEST_ASSERT_EQUAL_MEMORY(&before, &s, sizeof(s));
            }
        }
    }
    /* exactly the limit is accepted, on either side, and −0 (the float32 twin compares the
     * rates' bit patterns with the sign shifted out) */
    {
        CA_NAME(ConeattVector3) v = { limit, -CA_C(0.0), -limit };
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattUpdate)(&s, &v));
    }
    TEST_ASSERT_TRUE(CA_NAME(AttitudeFinite)(&s));
}

/* ---- sample rate fs <= 0, non-finite, out of [1, 1e6] Hz ----------------------------------------- */
static void CA_NAME(BadSampleRate)(void)
{
    const CA_REAL rates[9] = { CA_C(0.0),    -CA_C(0.0),        -CA_C(1000.0),
                               CA_C(1e-30),  CA_C(0.999),       CA_NEXTAFTER(CA_C(1.0e6), INFINITY),
                               (CA_REAL)NAN, (CA_REAL)INFINITY, -(CA_REAL)INFINITY };
    CA_NAME(ConeattState) s;
    CA_NAME(ConeattState) before;
    size_t i;
    (void)memset(&s, 0x3C, sizeof(s));
    (void)memcpy(&before, &s, sizeof(s));
    for (i = 0u; i < 9u; ++i) {
        CA_NAME(ConeattSettings) c = CA_NAME(coneattSettingsDefault);
        c.sampleRateHz = rates[i];
        TEST_ASSERT_EQUAL_INT(CONEATT_ERR_INVALID_SETTINGS, CA_NAME(ConeattInitialise)(&s, &c));
        TEST_ASSERT_EQUAL_MEMORY(&before, &s, sizeof(s));
    }
    { /* the ends of the range work */
        CA_NAME(ConeattSettings) c = CA_NAME(coneattSettingsDefault);
        c.sampleRateHz = CA_C(1.0);
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattInitialise)(&s, &c));
        c.sampleRateHz = CA_C(1.0e6);
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattInitialise)(&s, &c));
    }
}

/* ---- nutation driven to 0: the step that would cross the limit is refused ------------------------ */
static void CA_NAME(NutationToZero)(void)
{
    CA_NAME(ConeattState) s;
    CA_NAME(ConeattState) before;
    CA_NAME(ConeattSettings) c = CA_NAME(coneattSettingsDefault);
    CA_NAME(ConeattAttitude) att;
    int i;
    int singular = 0;
    c.initial.nutation = CA_C(0.01);
    c.referenceNutationRad = CA_C(0.01);
    c.correction = CONEATT_CORRECTION_NONE;
    for (i = 0; (i < 400) && (singular < 3); i++) {
        /* phi = 0 stays 0: eq. (4) gives nutation rate = wz = -1 rad/s, the cone closes in 10 ms */
        const CA_NAME(ConeattVector3) v = { CA_C(10.0), CA_C(0.0), CA_C(-1.0) };
        ConeattStatus st;
        if (i == 0) {
            TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattInitialise)(&s, &c));
        }
        (void)memcpy(&before, &s, sizeof(s));
        st = CA_NAME(ConeattUpdate)(&s, &v);
        if (st == CONEATT_ERR_SINGULAR_NUTATION) {
            singular++; /* and it stays refused */
            TEST_ASSERT_EQUAL_MEMORY(&before, &s, sizeof(s));
        } else {
            TEST_ASSERT_EQUAL_INT(CONEATT_OK, st);
            TEST_ASSERT_EQUAL_INT(0, singular);
        }
        TEST_ASSERT_TRUE(CA_NAME(AttitudeFinite)(&s));
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattGetAttitude)(&s, &att));
        TEST_ASSERT_TRUE(sin((double)att.nutation) > 0.0);
    }
    TEST_ASSERT_EQUAL_INT(3, singular);
    { /* eq. (4) on its own: below the limit, a status and the output untouched */
        const CA_NAME(ConeattCone) ang = { CA_C(0.0), CA_C(1e-6), CA_C(0.0) };
        const CA_NAME(ConeattVector3) w = { CA_C(1.0), CA_C(1.0), CA_C(1.0) };
        CA_NAME(ConeattCone) out = { CA_C(7.0), CA_C(8.0), CA_C(9.0) };
        TEST_ASSERT_EQUAL_INT(CONEATT_ERR_SINGULAR_NUTATION,
                              CA_NAME(ConeattConeRatesFromBody)(&ang, &w, CA_C(1e-3), &out));
        TEST_ASSERT_EQUAL_DOUBLE(7.0, (double)out.precession);
        TEST_ASSERT_EQUAL_DOUBLE(9.0, (double)out.spin);
    }
}

/* ---- settings the library accepts but that drive a step out of range (found by the fuzzer) ------- */
/* A nutation limit and reference nutation next to zero: the precession rate (1/sin d2) and the
 * correction's Sum 2 (cot of the reference) reach 1e10 rad per step. Such a step is refused with
 * CONEATT_ERR_INPUT_RANGE, the state untouched, nothing out of range or NaN ever reported. */
static void CA_NAME(ExtremeSettingsNoOverflow)(void)
{
    CA_NAME(ConeattState) s;
    CA_NAME(ConeattState) before;
    CA_NAME(ConeattSettings) c = CA_NAME(coneattSettingsDefault);
    int i;
    int refused = 0;
    c.sampleRateHz = CA_C(1.0);
    c.maxRateRadps = CA_C(1.0e5);
    c.nutationLimitRad = CA_C(1e-9);
    c.initial.nutation = CA_C(1e-7);
    c.referenceNutationRad = CA_C(1e-7);
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattInitialise)(&s, &c));
    for (i = 0; i < 60; i++) {
        const CA_NAME(ConeattVector3)
            v = { CA_C(100.0), (CA_REAL)(3.0e3 * cos(0.7 * i)), (CA_REAL)(3.0e3 * sin(0.7 * i)) };
        ConeattStatus st;
        (void)memcpy(&before, &s, sizeof(s));
        st = CA_NAME(ConeattUpdate)(&s, &v);
        TEST_ASSERT_TRUE((st == CONEATT_OK) || (st == CONEATT_ERR_INPUT_RANGE) ||
                         (st == CONEATT_ERR_SINGULAR_NUTATION));
        if (st != CONEATT_OK) {
            refused++;
            TEST_ASSERT_EQUAL_MEMORY(&before, &s, sizeof(s));
        }
        TEST_ASSERT_TRUE(CA_NAME(AttitudeFinite)(&s));
    }
    TEST_ASSERT_TRUE(refused > 0);
}

/* The revolution counters are int32: spinning at the largest rate the settings allow for long
 * enough reaches 2^31 turns (about 37 h at 1e5 rad/s); that step is refused, the counter never
 * wraps. fs = 1 Hz makes it 67,000 steps. Both directions. */
static void CA_NAME(RevolutionCounterLimit)(void)
{
    int sign;
    for (sign = -1; sign <= 1; sign += 2) {
        CA_NAME(ConeattState) s;
        CA_NAME(ConeattState) before;
        CA_NAME(ConeattSettings) c = CA_NAME(coneattSettingsDefault);
        CA_NAME(ConeattAttitude) att;
        const CA_NAME(ConeattVector3) v = { (CA_REAL)sign * CA_C(1.0e5), CA_C(0.0), CA_C(0.0) };
        ConeattStatus st = CONEATT_OK;
        long n;
        c.sampleRateHz = CA_C(1.0);
        c.maxRateRadps = CA_C(1.0e5);
        c.correction = CONEATT_CORRECTION_NONE;
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattInitialise)(&s, &c));
        for (n = 0; (n < 200000L) && (st == CONEATT_OK); n++) {
            (void)memcpy(&before, &s, sizeof(s));
            st = CA_NAME(ConeattUpdate)(&s, &v);
        }
        TEST_ASSERT_EQUAL_INT(CONEATT_ERR_INPUT_RANGE, st);
        TEST_ASSERT_EQUAL_MEMORY(&before, &s, sizeof(s));
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattGetAttitude)(&s, &att));
        /* within one step (2e5 rad = 31,831 turns) of the int32 end, on the right side */
        if (sign > 0) {
            TEST_ASSERT_TRUE(att.spin.revolutions > INT32_MAX - 40000);
        } else {
            TEST_ASSERT_TRUE(att.spin.revolutions < INT32_MIN + 40000);
        }
        TEST_ASSERT_TRUE(CA_NAME(AttitudeFinite)(&s));
        /* and it stays refused */
        TEST_ASSERT_EQUAL_INT(CONEATT_ERR_INPUT_RANGE, CA_NAME(ConeattUpdate)(&s, &v));
        TEST_ASSERT_EQUAL_MEMORY(&before, &s, sizeof(s));
    }
}
