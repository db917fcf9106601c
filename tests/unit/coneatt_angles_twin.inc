/*
 * coneatt_angles_twin.inc — the update's angle arithmetic on steps far larger than the paper's
 * (the stage turns RotateMid/RotateSmall beyond their inline cases, the radial phase unwrapped
 * over whole turns per step), for one precision twin. Included by tests/unit/test_coneatt_angles.c
 * once per twin. The expected attitude is the closed form of a cone with constant rates,
 * δ1 = Ω t, δ2 = α0 + β t, δ3 = ω0 t, its body rates by eq. (3) written out here in double:
 *     ωx = Ω (cos δ2 − 1) + ω0,  ωy = −Ω cos φ sin δ2 − β sin φ,  ωz = −Ω sin φ sin δ2 + β cos φ,
 * φ = δ1 − δ3.
 */

typedef struct {
    double coning;   /* Ω (rad/s) */
    double nutation; /* α0 (rad) */
    double rate;     /* β (rad/s) */
    double spin;     /* ω0 (rad/s) */
} CA_NAME(AngCone);

static CA_NAME(ConeattVector3) CA_NAME(AngRates)(const CA_NAME(AngCone) * m, double t)
{
    const double phase = (m->coning - m->spin) * t;
    const double nutation = m->nutation + m->rate * t;
    CA_NAME(ConeattVector3) v;
    v.x = (CA_REAL)(m->coning * (cos(nutation) - 1.0) + m->spin);
    v.y = (CA_REAL)(-m->coning * cos(phase) * sin(nutation) - m->rate * sin(phase));
    v.z = (CA_REAL)(-m->coning * sin(phase) * sin(nutation) + m->rate * cos(phase));
    return v;
}

/* Runs the cone for `samples` samples at fs and returns the largest error (rad) of the three
 * angles against the closed form over every update. */
static double CA_NAME(AngMaxError)(const CA_NAME(AngCone) * m, double fs, int samples,
                                   ConeattCorrection mode)
{
    CA_NAME(ConeattState) s;
    CA_NAME(ConeattSettings) c = CA_NAME(coneattSettingsDefault);
    CA_NAME(ConeattAttitude) att;
    double worst = 0.0;
    int i;
    c.sampleRateHz = (CA_REAL)fs;
    c.initial.nutation = (CA_REAL)m->nutation;
    c.referenceNutationRad = (CA_REAL)m->nutation;
    c.correction = mode;
    TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattInitialise)(&s, &c));
    for (i = 0; i < samples; i++) {
        const CA_NAME(ConeattVector3) v = CA_NAME(AngRates)(m, (double)i / fs);
        double t;
        double e[3];
        int k;
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattUpdate)(&s, &v));
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, CA_NAME(ConeattGetAttitude)(&s, &att));
        t = (double)att.sampleIndex / fs;
        e[0] = CA_NAME(ConeattAngleToDouble)(&att.precession) - m->coning * t;
        e[1] = (double)att.nutation - (m->nutation + m->rate * t);
        e[2] = CA_NAME(ConeattAngleToDouble)(&att.spin) - m->spin * t;
        for (k = 0; k < 3; k++) {
            if (fabs(e[k]) > worst) {
                worst = fabs(e[k]);
            }
        }
    }
    TEST_ASSERT_EQUAL_UINT32((uint32_t)(samples - 1 - ((samples - 1) % 2)), att.sampleIndex);
    return worst;
}
