/*
 * coneatt_edges_twin.inc — the library's edges found by the hostile-bus review (issue 11, item 12),
 * for one precision twin (included by tests/unit/test_coneatt_robust.c after coneatt_twin.h and
 * tests/reliability/coneatt_robust_twin.inc, whose helpers it uses):
 *   - an initial or reference nutation outside (0, π) whose sine clears the limit (2π + 0.1) is
 *     refused, not turned into a nutation of 365.7° after a step;
 *   - the sample index refuses to wrap to 0 (the step is refused, state unchanged) and the count
 *     of skipped correction steps stops at its maximum instead of wrapping;
 *   - the two pure functions of eqs. (3) and (4) refuse non-finite inputs and report an overflow,
 *     never OK with NaN/Inf out, and write nothing on error.
 */

static void CA_NAME(EdgeNutationOutsideZeroPi)(void)
{
    static const double bad[] = { 6.283185307179586 + 0.1, 3.141592653589793 + 0.1,
                                  -6.283185307179586 + 0.1, 4.0 * 3.141592653589793 + 0.5 };
    CA_NAME(ConeattState) s;
    CA_NAME(ConeattState) before;
    CA_NAME(ConeattSettings) c;
    unsigned i;
    memset(&s, 0x5A, sizeof s);
    before = s;
    for (i = 0u; i < sizeof bad / sizeof bad[0]; i++) {
        c = CA_NAME(coneattSettingsDefault);
        c.initial.nutation = (CA_REAL)bad[i];
        TEST_ASSERT_EQUAL_INT(CONEATT_ERR_INVALID_SETTINGS, CA_NAME(ConeattInitialise)(&s, &c));
        c = CA_NAME(coneattSettingsDefault);
        c.referenceNutationRad = (CA_REAL)bad[i];
        TEST_ASSERT_EQUAL_INT(CONEATT_ERR_INVALID_SETTINGS, CA_NAME(ConeattInitialise)(&s, &c));
        TEST_ASSERT_EQUAL_MEMORY(&before, &s, sizeof s);
    }
    /* just inside (0, π) stays accepted */
    c = CA_NAME(coneattSettingsDefault);
    c.initial.nutation = CA_C(3.0);
    c.referenceNutationRad = CA_C(3.0);
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattInitialise)(&s, &c));
}

static void CA_NAME(EdgeSampleIndexDoesNotWrap)(void)
{
    CA_NAME(ConeattState) s;
    CA_NAME(ConeattState) before;
    CA_NAME(ConeattVector3) v;
    CA_NAME(ConeattAttitude) att;
    CA_NAME(InitDefault)(&s);
    s.sampleIndex = 0xFFFFFFFCu; /* two steps before the end of the counter */
    CA_NAME(Feed)(&s, 0, 3);     /* one step: 0xFFFFFFFE, the last index the counter holds */
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattGetAttitude)(&s, &att));
    TEST_ASSERT_EQUAL_HEX32(0xFFFFFFFEu, att.sampleIndex);
    v = CA_NAME(Cone)(3);
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattUpdate)(&s, &v)); /* mid sample: no step */
    before = s;
    v = CA_NAME(Cone)(4);
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_INPUT_RANGE, CA_NAME(ConeattUpdate)(&s, &v));
    TEST_ASSERT_EQUAL_MEMORY(&before, &s, sizeof s);
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattGetAttitude)(&s, &att));
    TEST_ASSERT_EQUAL_HEX32(0xFFFFFFFEu, att.sampleIndex);
}

static void CA_NAME(EdgeCorrectionSkipsSaturate)(void)
{
    CA_NAME(ConeattState) s;
    CA_NAME(ConeattAngle) corr;
    uint32_t skips = 0u;
    CA_NAME(ConeattVector3) v;
    int i;
    CA_NAME(InitDefault)(&s); /* correction PAPER */
    s.correctionSkips = 0xFFFFFFFEu;
    v.x = CA_C(25.0); /* no radial rate: the radial phase is unobservable, every step skips */
    v.y = CA_C(0.0);
    v.z = CA_C(0.0);
    for (i = 0; i < 7; i++) {
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattUpdate)(&s, &v));
    }
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattGetRollCorrection)(&s, &corr, &skips));
    TEST_ASSERT_EQUAL_HEX32(0xFFFFFFFFu, skips);
}

static void CA_NAME(EdgePureFunctionsRefuseNonFinite)(void)
{
    static const CA_REAL marker = CA_C(-12345.0);
    CA_NAME(ConeattCone) a;
    CA_NAME(ConeattCone) r;
    CA_NAME(ConeattCone) out;
    CA_NAME(ConeattVector3) w;
    CA_NAME(ConeattVector3) bw;
    const CA_REAL nan = (CA_REAL)NAN;
    const CA_REAL inf = (CA_REAL)INFINITY;
    const CA_REAL lim = (CA_REAL)sin(0.05 * STATIC_CONE_DEG);
    int field;
    for (field = 0; field < 6; field++) {
        a.precession = CA_C(0.3);
        a.nutation = CA_C(0.1);
        a.spin = CA_C(-1.0);
        r.precession = CA_C(3.0);
        r.nutation = CA_C(0.0);
        r.spin = CA_C(25.0);
        w.x = CA_C(25.0);
        w.y = CA_C(1.0);
        w.z = CA_C(-1.0);
        switch (field) {
        case 0: a.precession = nan; break;
        case 1: a.nutation = inf; break;
        case 2: a.spin = -inf; break;
        case 3:
            r.precession = nan;
            w.x = nan;
            break;
        case 4:
            r.nutation = inf;
            w.y = inf;
            break;
        default:
            r.spin = nan;
            w.z = -inf;
            break;
        }
        bw.x = bw.y = bw.z = marker;
        TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NON_FINITE_INPUT,
                              CA_NAME(ConeattBodyRatesFromCone)(&a, &r, &bw));
        TEST_ASSERT_TRUE(bw.x == marker && bw.y == marker && bw.z == marker);
        out.precession = out.nutation = out.spin = marker;
        if (field == 1) { /* a non-finite nutation: also not a usable sine */
            TEST_ASSERT_NOT_EQUAL_INT(CONEATT_OK,
                                      CA_NAME(ConeattConeRatesFromBody)(&a, &w, lim, &out));
        } else {
            TEST_ASSERT_EQUAL_INT(CONEATT_ERR_NON_FINITE_INPUT,
                                  CA_NAME(ConeattConeRatesFromBody)(&a, &w, lim, &out));
        }
        TEST_ASSERT_TRUE(out.precession == marker && out.nutation == marker && out.spin == marker);
    }
    /* finite inputs whose result overflows: refused, nothing written. Eq. (3)'s y term is
     * -δ1' cos φ sin δ2 - δ2' sin φ: with φ = -0.8, δ2 = 1.5, δ1' = MAX, δ2' = -MAX it is 1.4 MAX */
    a.precession = CA_C(0.2);
    a.nutation = CA_C(1.5);
    a.spin = CA_C(1.0);
    r.precession = CA_MAX;
    r.nutation = -CA_MAX;
    r.spin = CA_C(0.0);
    bw.x = bw.y = bw.z = marker;
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_INPUT_RANGE, CA_NAME(ConeattBodyRatesFromCone)(&a, &r, &bw));
    TEST_ASSERT_TRUE(bw.x == marker && bw.y == marker && bw.z == marker);
    a.precession = CA_C(0.3); /* φ = 1.3, δ2 = 0.1: eq. (4)'s δ1' = -(cos φ ωy + sin φ ωz)/sin δ2 */
    a.nutation = CA_C(0.1);
    a.spin = CA_C(-1.0);
    w.x = CA_MAX;
    w.y = CA_MAX;
    w.z = -CA_MAX;
    out.precession = out.nutation = out.spin = marker;
    TEST_ASSERT_EQUAL_INT(CONEATT_ERR_INPUT_RANGE,
                          CA_NAME(ConeattConeRatesFromBody)(&a, &w, lim, &out));
    TEST_ASSERT_TRUE(out.precession == marker && out.nutation == marker && out.spin == marker);
    /* and a plain call still works */
    w.x = CA_C(25.0);
    w.y = CA_C(1.0);
    w.z = CA_C(-1.0);
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattConeRatesFromBody)(&a, &w, lim, &out));
    TEST_ASSERT_TRUE(isfinite(out.precession) && isfinite(out.nutation) && isfinite(out.spin));
}
