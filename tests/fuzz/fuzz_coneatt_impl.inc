/*
 * fuzz_coneatt_impl.inc — the body of the `coneatt` harness for one precision twin; included by
 * fuzz_coneatt.c once per twin, in the twin vocabulary of coneatt_twin.h (CA_REAL, CA_NAME(x),
 * CA_FABS; CA_NAME(FuzzRead) reads one real). See fuzz_coneatt.c for the input format and the contracts checked.
 */

static void CA_NAME(CheckAttitude)(const CA_NAME(ConeattState) * st)
{
    CA_NAME(ConeattAttitude) att;
    CA_NAME(ConeattAngle) corr;
    uint32_t skips = 0u;
    FUZZ_CHECK(CA_NAME(ConeattGetAttitude)(st, &att) == CONEATT_OK);
    /* no NaN (or infinity) ever comes out */
    FUZZ_CHECK(isfinite(att.nutation) && isfinite(att.precession.angle) &&
               isfinite(att.precession.angleLow) && isfinite(att.spin.angle) &&
               isfinite(att.spin.angleLow));
    /* the wrapped part stays near [-pi, pi) (TwoSum rounding may leave it one ulp outside) */
    FUZZ_CHECK((CA_FABS(att.precession.angle) <= (CA_REAL)3.2) &&
               (CA_FABS(att.spin.angle) <= (CA_REAL)3.2));
    FUZZ_CHECK(att.sampleIndex == st->sampleIndex);
    FUZZ_CHECK(CA_NAME(ConeattGetRollCorrection)(st, &corr, &skips) == CONEATT_OK);
    FUZZ_CHECK(isfinite(corr.angle) && isfinite(corr.angleLow));
    FUZZ_CHECK(CA_FABS(corr.angle) <= (CA_REAL)3.2);
}

static bool CA_NAME(Finite3)(const CA_NAME(ConeattVector3) * v)
{
    return isfinite(v->x) && isfinite(v->y) && isfinite(v->z);
}

static void CA_NAME(PureFunctions)(FuzzReader *r)
{
    CA_NAME(ConeattCone) angles;
    CA_NAME(ConeattCone) rates;
    CA_NAME(ConeattCone) out;
    CA_NAME(ConeattCone) outBefore;
    CA_NAME(ConeattVector3) body;
    CA_REAL limit;
    ConeattStatus s;
    angles.precession = CA_NAME(FuzzRead)(r);
    angles.nutation = CA_NAME(FuzzRead)(r);
    angles.spin = CA_NAME(FuzzRead)(r);
    rates.precession = CA_NAME(FuzzRead)(r);
    rates.nutation = CA_NAME(FuzzRead)(r);
    rates.spin = CA_NAME(FuzzRead)(r);
    limit = CA_NAME(FuzzRead)(r);
    /* OK only with finite inputs and finite outputs; on error nothing written (issue 11) */
    (void)memset(&body, 0x5A, sizeof(body));
    s = CA_NAME(ConeattBodyRatesFromCone)(&angles, &rates, &body);
    FUZZ_CHECK((s == CONEATT_OK) || (s == CONEATT_ERR_NON_FINITE_INPUT) ||
               (s == CONEATT_ERR_INPUT_RANGE));
    if (s != CONEATT_OK) {
        CA_NAME(ConeattVector3) untouched;
        (void)memset(&untouched, 0x5A, sizeof(untouched));
        FUZZ_CHECK(memcmp(&body, &untouched, sizeof(body)) == 0);
        body.x = angles.precession; /* feed eq. (4) something anyway */
        body.y = rates.precession;
        body.z = limit;
    } else {
        FUZZ_CHECK(CA_NAME(Finite3)(&body));
    }
    (void)memset(&out, 0x5A, sizeof(out));
    outBefore = out;
    s = CA_NAME(ConeattConeRatesFromBody)(&angles, &body, limit, &out);
    FUZZ_CHECK((s == CONEATT_OK) || (s == CONEATT_ERR_SINGULAR_NUTATION) ||
               (s == CONEATT_ERR_NON_FINITE_INPUT) || (s == CONEATT_ERR_INPUT_RANGE));
    if (s != CONEATT_OK) {
        FUZZ_CHECK(memcmp(&out, &outBefore, sizeof(out)) == 0);
    } else {
        FUZZ_CHECK(isfinite(out.precession) && isfinite(out.nutation) && isfinite(out.spin));
    }
    FUZZ_CHECK(CA_NAME(ConeattBodyRatesFromCone)(NULL, &rates, &body) == CONEATT_ERR_NULL_POINTER);
    FUZZ_CHECK(CA_NAME(ConeattConeRatesFromBody)(&angles, NULL, limit, &out) ==
               CONEATT_ERR_NULL_POINTER);
    FUZZ_CHECK(CA_NAME(ConeattAngleToDouble)(NULL) == 0.0);
}

static void CA_NAME(Run)(FuzzReader *r)
{
    static CA_NAME(ConeattState) st;
    CA_NAME(ConeattState) before;
    /* the robust estimator's state, attached when the fuzzed mode is ROBUST (2) */
    static CA_NAME(ConeattRobustState) rob;
    static CA_NAME(ConeattRobustState) robBefore;
    bool robust = false;
    CA_NAME(ConeattSettings) cfg = CA_NAME(coneattSettingsDefault);
    CA_NAME(ConeattVector3) last = { (CA_REAL)0.0, (CA_REAL)0.0, (CA_REAL)0.0 };
    const uint8_t fields = FuzzReadU8(r);
    ConeattStatus s;
    uint32_t n;
    bool initialised;

    if ((fields & 0x01u) != 0u) {
        cfg.sampleRateHz = CA_NAME(FuzzRead)(r);
    }
    if ((fields & 0x02u) != 0u) {
        cfg.initial.precession = CA_NAME(FuzzRead)(r);
        cfg.initial.nutation = CA_NAME(FuzzRead)(r);
        cfg.initial.spin = CA_NAME(FuzzRead)(r);
    }
    if ((fields & 0x04u) != 0u) {
        cfg.correction = (ConeattCorrection)FuzzReadU8(r);
    }
    if ((fields & 0x08u) != 0u) {
        cfg.referenceNutationRad = CA_NAME(FuzzRead)(r);
    }
    if ((fields & 0x10u) != 0u) {
        cfg.nutationLimitRad = CA_NAME(FuzzRead)(r);
    }
    if ((fields & 0x20u) != 0u) {
        cfg.minRadialRateRadps = CA_NAME(FuzzRead)(r);
    }
    if ((fields & 0x40u) != 0u) {
        cfg.maxRateRadps = CA_NAME(FuzzRead)(r);
    }

    /* an uninitialised (garbage) state is refused by every call and left alone */
    (void)memset(&st, (int)(fields | 0x01u), sizeof(st));
    before = st;
    FUZZ_CHECK(CA_NAME(ConeattUpdate)(&st, &last) == CONEATT_ERR_NOT_INITIALISED);
    FUZZ_CHECK(memcmp(&st, &before, sizeof(st)) == 0);

    if (cfg.correction == CONEATT_CORRECTION_ROBUST) {
        /* ROBUST needs a robust state: the plain initialise refuses it, state untouched */
        FUZZ_CHECK(CA_NAME(ConeattInitialise)(&st, &cfg) == CONEATT_ERR_INVALID_SETTINGS);
        FUZZ_CHECK(memcmp(&st, &before, sizeof(st)) == 0);
        (void)memset(&rob, 0xA5, sizeof(rob));
        (void)memcpy(&robBefore, &rob, sizeof(rob));
        s = CA_NAME(ConeattInitialiseRobust)(&st, &rob, &cfg);
        robust = (s == CONEATT_OK);
        if (!robust) {
            FUZZ_CHECK(memcmp(&rob, &robBefore, sizeof(rob)) == 0);
        }
    } else {
        s = CA_NAME(ConeattInitialise)(&st, &cfg);
    }
    FUZZ_CHECK((s == CONEATT_OK) || (s == CONEATT_ERR_INVALID_SETTINGS));
    initialised = (s == CONEATT_OK);
    if (!initialised) {
        FUZZ_CHECK(memcmp(&st, &before, sizeof(st)) == 0);
        /* the default settings always work */
        FUZZ_CHECK(CA_NAME(ConeattInitialise)(&st, &CA_NAME(coneattSettingsDefault)) == CONEATT_OK);
        cfg = CA_NAME(coneattSettingsDefault);
    }
    CA_NAME(CheckAttitude)(&st);

    for (n = 0u; (n < 4096u) && !FuzzReaderDone(r); ++n) {
        const uint8_t op = FuzzReadU8(r);
        CA_NAME(ConeattVector3) w = last;
        uint32_t indexBefore;
        uint32_t inStepBefore;
        switch (op & 0x03u) {
        case 0u: /* raw IEEE values: NaN, Inf, huge, denormal */
            w.x = CA_NAME(FuzzRead)(r);
            w.y = CA_NAME(FuzzRead)(r);
            w.z = CA_NAME(FuzzRead)(r);
            break;
        case 1u: /* a plausible rate: int16 steps of 0.05 rad/s */
            w.x = (CA_REAL)(int16_t)FuzzReadU16(r) * (CA_REAL)0.05;
            w.y = (CA_REAL)(int16_t)FuzzReadU16(r) * (CA_REAL)0.05;
            w.z = (CA_REAL)(int16_t)FuzzReadU16(r) * (CA_REAL)0.05;
            break;
        case 2u: /* the previous sample again */ break;
        default: /* the pure functions of eqs. (3) and (4) */ CA_NAME(PureFunctions)(r); continue;
        }
        before = st;
        if (robust) {
            (void)memcpy(&robBefore, &rob, sizeof(rob));
        }
        indexBefore = st.sampleIndex;
        inStepBefore = st.samplesInStep;
        s = CA_NAME(ConeattUpdate)(&st, &w);
        if (s != CONEATT_OK) {
            FUZZ_CHECK(memcmp(&st, &before, sizeof(st)) == 0); /* errors change nothing */
            FUZZ_CHECK(!robust || memcmp(&rob, &robBefore, sizeof(rob)) == 0); /* nor there */
        }
        if (!CA_NAME(Finite3)(&w)) {
            FUZZ_CHECK(s == CONEATT_ERR_NON_FINITE_INPUT);
        } else if ((CA_FABS(w.x) > cfg.maxRateRadps) || (CA_FABS(w.y) > cfg.maxRateRadps) ||
                   (CA_FABS(w.z) > cfg.maxRateRadps)) {
            FUZZ_CHECK(s == CONEATT_ERR_INPUT_RANGE);
        } else if (inStepBefore < 2u) {
            FUZZ_CHECK(s == CONEATT_OK); /* the first two samples of a step are only stored */
        } else {
            /* a step: done, or refused near the singular nutation or out of the angle range */
            FUZZ_CHECK((s == CONEATT_OK) || (s == CONEATT_ERR_SINGULAR_NUTATION) ||
                       (s == CONEATT_ERR_INPUT_RANGE));
        }
        if (s == CONEATT_OK) {
            if (inStepBefore == 2u) {
                FUZZ_CHECK(st.sampleIndex == indexBefore + 2u);
                FUZZ_CHECK(st.samplesInStep == 1u);
            } else {
                FUZZ_CHECK(st.sampleIndex == indexBefore);
                FUZZ_CHECK(st.samplesInStep == inStepBefore + 1u);
            }
            last = w;
        }
        CA_NAME(CheckAttitude)(&st);
    }
    /* NULL anywhere: a status, nothing written */
    before = st;
    FUZZ_CHECK(CA_NAME(ConeattUpdate)(&st, NULL) == CONEATT_ERR_NULL_POINTER);
    FUZZ_CHECK(CA_NAME(ConeattGetAttitude)(&st, NULL) == CONEATT_ERR_NULL_POINTER);
    FUZZ_CHECK(CA_NAME(ConeattGetRollCorrection)(&st, NULL, NULL) == CONEATT_ERR_NULL_POINTER);
    FUZZ_CHECK(CA_NAME(ConeattInitialise)(&st, NULL) == CONEATT_ERR_NULL_POINTER);
    FUZZ_CHECK(memcmp(&st, &before, sizeof(st)) == 0);
}
