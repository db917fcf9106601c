/*
 * coneatt_robust.inc — the robust roll correction (CONEATT_CORRECTION_ROBUST), written once and
 * compiled into both precision twins by coneatt_impl.inc (same macro vocabulary: CA_REAL, CA_NAME,
 * CA_C, CA_SIN ...). docs/ROBUST.md derives what is used here.
 *
 * The mode estimates the longitudinal gyro's scale error k (measured ωx = (1 + k)·ωx) and feeds
 * ωx/(1 + k̂) to the RK4 update; it never rewrites δ3 per step (the paper's Δε of eq. 26 carries
 * the radial phase noise of every sample into the roll, and reads every change of the nutation as
 * k). Two estimators:
 *
 * 1. Static-cone estimator (RobustStaticStep, RobustBlockEnd). In a static cone the paper's
 *    innovation E = Σ Δε (eqs. 16, 22, 25 on the raw samples, reference nutation = the initial
 *    one) grows as k·X with X = ∫ωx dt. The samples are cut into blocks; a block is committed only
 *    if the radial rate R = |ω_r| stayed static (gate: its variance about the block mean within
 *    noise, its mean within noise or gateDriftK of the first block's), otherwise it is rolled back
 *    and the estimate frozen for good (a static phase after a dynamic one has an unknown nutation,
 *    which eq. 22 would need). k̂ = (Ē_b − Ē_0)/(X̄_b − X̄_0) between the first block and the last
 *    committed one: the radial phase telescopes, so its noise enters only at the two ends.
 *
 * 2. Cone-centre estimator (RobustCentreStep, RobustRevolutionEnd). With a residual error κ on ωx
 *    the library's cone settles on a self-consistent one whose nutation α̂ solves
 *    tan α̂ = R/(R cot α + s·κ·ωx) (s = sign of δ1'), and the estimate starts at the true α: the
 *    difference α − α̂ becomes an undamped libration of δ2 at the precession rate, phased on the
 *    precession angle at that moment. In p = sin δ2·e^{iδ1} it is a circle whose centre is offset
 *    from the reference axis by ½cos α̂·(α − α̂)·e^{iδ1(0)}. That centre is set by the start and
 *    survives slow changes of α and of the coning rate (an adiabatic shrink or growth of the
 *    circle moves no centre). Every later change of k̂ adds a libration of its own, booked in the
 *    centre model M(k) = m0 + m1·k + m2·k² (second order in κ). The centre is measured once per
 *    precession revolution: a box mean over the first revolution, then a triangular window over
 *    the last two (it cancels the bias a linear drift of the radius puts in a box mean); the
 *    model is averaged over the same windows, and k solved from it (Gauss-Newton, 4 iterations).
 *    It assumes the cone axis fixed in inertial space.
 *
 * Feedback priority: the static estimate while the gate is open and its σ < acceptRelSigma·|k̂|,
 * else a trusted centre estimate, else the frozen static one, else 0.
 */

#define CA_ROBUST_GN_ITERATIONS 4u
#define CA_ROBUST_GUARD         UINT32_C(0x524F4255) /* "ROBU" */
/* steps summed plainly before the compensated add (a partial of 32 terms keeps float32's error
 * of each at ~32·2^-24 of the partial, random across partials; the per-step cost is one add) */
#define CA_ROBUST_PART_STEPS 32u

/* *sum += x with Kahan's compensation in *low: the revolution integrals add ~10^4 terms whose
 * sum is a small difference of large parts (a circle integrates to ~0), which float32 would
 * otherwise lose and the float64 twin would not. */
static void CA_NAME(KahanAdd)(CA_REAL *sum, CA_REAL *low, CA_REAL x)
{
    const CA_REAL y = x - *low;
    const CA_REAL t = *sum + y;
    *low = (t - *sum) - y;
    *sum = t;
}

static bool CA_NAME(RobustSettingsValid)(const CA_NAME(ConeattRobustSettings) * r)
{
    const CA_REAL v[11] = { r->blockS,         r->gateSigmas,     r->gateDriftK,
                            r->acceptRelSigma, r->maxScaleError,  r->centreResidRel,
                            r->centreResidAbs, r->centreAgreeRel, r->radialLowPassS,
                            r->centreSigmas,   r->maxRateShare };
    uint32_t i;
    if (r->centreRevolutions < 1u || r->centreRevolutions > 1000u ||
        !(r->centreSigmas >= CA_C(0.0)) || !(r->centreSigmas <= CA_C(100.0))) {
        return false;
    }
    if (!(r->maxRateShare > CA_C(0.0)) || !(r->maxRateShare <= CA_C(1.0))) {
        return false;
    }
    for (i = 0u; i < 11u; i++) {
        if (!CA_NAME(IsFinite)(v[i])) {
            return false;
        }
    }
    return r->blockS >= CA_C(1.0e-3) && r->blockS <= CA_C(10.0) && r->gateSigmas >= CA_C(1.0) &&
           r->gateSigmas <= CA_C(100.0) && r->gateDriftK >= CA_C(0.0) &&
           r->gateDriftK <= CA_C(1.0) && r->acceptRelSigma > CA_C(0.0) &&
           r->acceptRelSigma <= CA_C(1.0) && r->maxScaleError > CA_C(0.0) &&
           r->maxScaleError <= CA_C(0.5) && r->centreResidRel >= CA_C(0.0) &&
           r->centreResidRel <= CA_C(10.0) && r->centreResidAbs >= CA_C(0.0) &&
           r->centreResidAbs <= CA_C(1.0) && r->centreAgreeRel >= CA_C(0.0) &&
           r->centreAgreeRel <= CA_C(10.0) && r->radialLowPassS >= CA_C(1.0e-4) &&
           r->radialLowPassS <= CA_C(10.0);
}

static void CA_NAME(RobustBlockReset)(CA_NAME(ConeattRobustState) * r)
{
    r->blockN = 0u;
    r->eLocal = CA_C(0.0);
    r->xLocal = CA_C(0.0);
    r->sumE = CA_C(0.0);
    r->sumX = CA_C(0.0);
    r->sumXX = CA_C(0.0);
    r->sumXE = CA_C(0.0);
    r->sumR = CA_C(0.0);
    r->sumR2 = CA_C(0.0);
    r->sumDR2 = CA_C(0.0);
}

/* Fresh estimators starting at the attitude (precession, nutation) (rad): every field before the
 * step constants cleared; they, the settings, the block length and the prefilter are the
 * caller's. */
static void CA_NAME(RobustStart)(CA_NAME(ConeattRobustState) * r, CA_REAL precession,
                                 CA_REAL nutation)
{
    const uint32_t blockSteps = r->blockSteps;
    (void)memset(r, 0, offsetof(CA_NAME(ConeattRobustState), stepS));
    r->guard = CA_ROBUST_GUARD;
    r->blockSteps = blockSteps;
    r->gate = (uint32_t)CONEATT_ROBUST_GATE_WARMUP;
    r->source = (uint32_t)CONEATT_ROBUST_SOURCE_NONE;
    CA_NAME(RobustBlockReset)(r);
    r->radialPrev = CA_C(-1.0);
    r->kStaticSigma = CA_C(-1.0);
    r->cosP0 = CA_COS(precession);
    r->sinP0 = CA_SIN(precession);
    r->pRe = CA_SIN(nutation) * r->cosP0;
    r->pIm = CA_SIN(nutation) * r->sinP0;
    r->nutationMean = nutation;
    r->cotAlpha0 = CA_COS(nutation) / CA_SIN(nutation);
    r->alpha0 = nutation;
    r->kApplied = CA_C(0.0);
}

/* Initial robust state from the (validated) settings: fs, the initial attitude, settings.robust.
 * The prefilter is not touched (ConeattInitialiseRobust initialises it first, so that its
 * refusal leaves the robust state unchanged). */
static void CA_NAME(RobustInitialise)(CA_NAME(ConeattRobustState) * r,
                                      const CA_NAME(ConeattSettings) * c)
{
    /* one step = 2 samples; at least 4 steps per block */
    const CA_REAL steps = c->robust.blockS * c->sampleRateHz * CA_C(0.5);
    r->settings = c->robust;
    r->blockSteps = steps < CA_C(4.0) ? 4u : (steps > CA_C(1.0e8) ? 100000000u : (uint32_t)steps);
    /* per-step constants: the step 2/fs (s) and the |ω_r| low-pass gain, at most 1 */
    r->stepS = CA_C(2.0) * (CA_C(1.0) / c->sampleRateHz);
    r->lpGain = r->stepS / c->robust.radialLowPassS;
    if (!(r->lpGain < CA_C(1.0))) {
        r->lpGain = CA_C(1.0);
    }
    CA_NAME(RobustStart)(r, c->initial.precession, c->initial.nutation);
}

/* Restart at a switch into ROBUST (ConeattSetCorrection): fresh estimators from the attitude of
 * the step boundary, the prefilter (if used) fresh from its kept settings. A prefilter that
 * refuses its own kept settings was corrupted: the robust state is then marked invalid, and the
 * next call refuses the state. */
static void CA_NAME(RobustRestart)(const CA_NAME(ConeattState) * st)
{
    CA_NAME(ConeattRobustState) *r = st->robust;
    CA_NAME(RobustStart)(r, st->precession.angle + st->precession.angleLow, st->nutation);
    if (r->settings.usePrefilter != 0u) {
        const CA_NAME(ConeattPrefilterSettings) pf = r->prefilter.settings;
        if (CA_NAME(ConeattPrefilterInitialise)(&r->prefilter, &pf) != CONEATT_OK) {
            r->guard = 0u;
        }
    }
}

/* Every real of the robust state finite, the enums in range (corruption check, robust mode). */
static bool CA_NAME(RobustStateValid)(const CA_NAME(ConeattRobustState) * r)
{
    /* the reals folded into one sum of x·0 (±0 for a finite x, NaN otherwise) and tested once,
     * as the state check of coneatt_impl.inc does (one vfma each on the M4F) */
    const CA_REAL v[12] = { r->kApplied, r->kStatic, r->kCentre, r->m0Re, r->m0Im, r->m1Re,
                            r->m1Im,     r->m2Re,    r->m2Im,    r->aRe,  r->bRe,  r->phase };
    CA_REAL acc = CA_C(0.0);
    uint32_t i;
    if (r->guard != CA_ROBUST_GUARD || r->gate > 3u || r->source > 3u || r->blockSteps < 4u ||
        r->blockN > r->blockSteps) {
        return false;
    }
    for (i = 0u; i < 12u; i++) {
#if CA_FAST_FMA
        acc = CA_FMA(v[i], CA_C(0.0), acc);
#else
        acc = acc + v[i] * CA_C(0.0);
#endif
    }
    return acc == CA_C(0.0);
}

/* End of a static block: the gate, then commit or roll back. */
static void CA_NAME(RobustBlockEnd)(const CA_NAME(ConeattState) * st,
                                    CA_NAME(ConeattRobustState) * r)
{
    const CA_NAME(ConeattRobustSettings) *cfg = &r->settings;
    const CA_REAL n = (CA_REAL)r->blockN;
    const CA_REAL meanDr = r->sumR / n;
    const CA_REAL var = r->sumR2 / n - meanDr * meanDr;
    /* first differences of white noise have twice its variance; R is sampled once per step */
    const CA_REAL nDiff = (r->gate == (uint32_t)CONEATT_ROBUST_GATE_WARMUP) ? n - CA_C(1.0) : n;
    const CA_REAL noiseVar = r->sumDR2 / (CA_C(2.0) * (nDiff > CA_C(1.0) ? nDiff : CA_C(1.0)));
    /* the |ω_r| change that would bias k by gateDriftK if it were a nutation change */
    const CA_REAL wxBlock = CA_FABS(r->xLocal) / (n * CA_C(2.0) * st->sampleIntervalS);
    const CA_REAL biasDrift =
        cfg->gateDriftK * CA_FABS(CA_SIN(CA_C(2.0) * r->alpha0)) * CA_C(0.5) * wxBlock;
    const bool steady = var <= noiseVar * (CA_C(1.0) + cfg->gateSigmas * CA_SQRT(CA_C(2.0) / n)) +
                                   biasDrift * biasDrift;
    /* the block's own slope of E on X: in a static cone every block has the same one (k); a
     * nutation ripple changes the innovation rate by R·Δcot α within a fraction of its period */
    const CA_REAL sxx = r->sumXX - r->sumX * (r->sumX / n);
    const CA_REAL sxe = r->sumXE - r->sumX * (r->sumE / n);
    const CA_REAL radialNow =
        (r->gate == (uint32_t)CONEATT_ROBUST_GATE_WARMUP) ? r->radial0 + meanDr : r->radial0;
    const CA_REAL phaseVar = noiseVar / (radialNow > CA_C(0.0) ? radialNow * radialNow : CA_C(1.0));
    const CA_REAL kBlock = sxx > CA_C(0.0) ? sxe / sxx : CA_C(0.0);
    const CA_REAL kBlockVar = sxx > CA_C(0.0) ? phaseVar / sxx : CA_C(0.0);
    const CA_REAL slopeTol2 = cfg->gateSigmas * cfg->gateSigmas * (kBlockVar + r->kRefVar) +
                              cfg->gateDriftK * cfg->gateDriftK;
    const bool sameSlope = (r->gate == (uint32_t)CONEATT_ROBUST_GATE_WARMUP) ||
                           ((kBlock - r->kRef) * (kBlock - r->kRef) <= slopeTol2);
    if (r->gate == (uint32_t)CONEATT_ROBUST_GATE_WARMUP) {
        /* the block's reference R was its first sample (radial0 holds it) */
        r->radial0 += meanDr;
        r->noiseVar = noiseVar;
        if (steady) {
            r->kRef = kBlock;
            r->kRefVar = kBlockVar;
            r->meanE0 = r->sumE / n;
            r->meanX0 = r->sumX / n;
            r->noiseVar0 = noiseVar;
            r->n0 = r->blockN;
            r->spanEHi = r->eLocal;
            r->spanELo = CA_C(0.0);
            r->spanXHi = r->xLocal;
            r->spanXLo = CA_C(0.0);
            r->gate = (uint32_t)CONEATT_ROBUST_GATE_OPEN;
        } else {
            r->gate = (uint32_t)CONEATT_ROBUST_GATE_REFUSED;
        }
    } else {
        const CA_REAL n0 = (CA_REAL)r->n0;
        const CA_REAL noiseDrift =
            cfg->gateSigmas * CA_SQRT(r->noiseVar0 * (CA_C(1.0) / n0 + CA_C(1.0) / n));
        const CA_REAL tol = noiseDrift > biasDrift ? noiseDrift : biasDrift;
        if (steady && sameSlope && CA_FABS(meanDr) <= tol) {
            /* a passing block is held one block before it is committed: the onset of a change
             * may pass the gate in the block where it begins (a nutation rate steps the radial
             * phase by atan(α'/(Ω sin α)) at once), and is then rolled back with the next */
            CA_REAL e;
            r->kRef = kBlock;
            r->kRefVar = kBlockVar;
            if (r->pendingN > 0u && CA_FABS(r->pendingDX) > CA_C(0.0)) {
                /* the held block is confirmed by this one: commit it, and feed it back */
                r->kStatic = r->pendingK;
                r->kStaticSigma = r->pendingSigma;
                r->blocksCommitted++;
            }
            r->pendingDE = (r->spanEHi - r->meanE0) + r->spanELo + r->sumE / n;
            r->pendingDX = (r->spanXHi - r->meanX0) + r->spanXLo + r->sumX / n;
            r->pendingN = r->blockN;
            if (CA_FABS(r->pendingDX) > CA_C(0.0) && r->radial0 > CA_C(0.0) &&
                wxBlock > CA_C(0.0)) {
                /* noise makes |ω_r| read high by σ²/(2|ω_r|) (two axes), which eq. (22) turns
                 * into a k bias of −σ²·cot α0/(2|ω_r|·|ωx|): add it back */
                r->pendingK = r->pendingDE / r->pendingDX +
                              r->noiseVar0 * r->cotAlpha0 / (CA_C(2.0) * r->radial0 * wxBlock);
                r->pendingSigma = CA_SQRT(r->noiseVar0 * (CA_C(1.0) / n0 + CA_C(1.0) / n)) /
                                  (r->radial0 * CA_FABS(r->pendingDX));
            } else {
                r->pendingN = 0u;
            }
            CA_NAME(TwoSum)(r->spanEHi, r->eLocal, &r->spanEHi, &e);
            r->spanELo += e;
            CA_NAME(TwoSum)(r->spanXHi, r->xLocal, &r->spanXHi, &e);
            r->spanXLo += e;
        } else {
            /* roll back: this block and the one held are dropped, the estimate frozen at the
             * last committed one (none: no static estimate) */
            r->pendingN = 0u;
            r->gate = (uint32_t)CONEATT_ROBUST_GATE_CLOSED;
        }
    }
    CA_NAME(RobustBlockReset)(r);
}

/* The static estimator's share of one step, on the RAW samples (before the feedback). */
static void CA_NAME(RobustStaticStep)(const CA_NAME(ConeattState) * st,
                                      const CA_NAME(StepSamples) * raw,
                                      CA_NAME(ConeattRobustState) * r)
{
    CA_NAME(RadialEnd) radialEnd; /* the phase at sample k+2 is not kept in robust mode */
    CA_REAL hi;
    CA_REAL lo;
    CA_REAL radial;
    CA_REAL dr;
    if (r->gate != (uint32_t)CONEATT_ROBUST_GATE_WARMUP &&
        r->gate != (uint32_t)CONEATT_ROBUST_GATE_OPEN) {
        return;
    }
    radialEnd.phaseEnd = CA_C(0.0);
    radialEnd.phaseEndSet = false;
    if (!CA_NAME(RollErrorStep)(st, raw, &radialEnd, &hi, &lo)) {
        /* radial phase lost: not a static cone */
        r->gate = (uint32_t)(r->gate == (uint32_t)CONEATT_ROBUST_GATE_WARMUP
                                 ? CONEATT_ROBUST_GATE_REFUSED
                                 : CONEATT_ROBUST_GATE_CLOSED);
        CA_NAME(RobustBlockReset)(r);
        return;
    }
    radial = CA_SQRT(raw->w2->y * raw->w2->y + raw->w2->z * raw->w2->z);
    if (r->gate == (uint32_t)CONEATT_ROBUST_GATE_WARMUP && r->blockN == 0u) {
        r->radial0 = radial; /* reference of block 0's sums, replaced by its mean at the end */
    }
    r->eLocal += hi + lo;
    r->xLocal += raw->spinFromXHi + raw->spinFromXLo;
    r->sumE += r->eLocal;
    r->sumX += r->xLocal;
    r->sumXX += r->xLocal * r->xLocal;
    r->sumXE += r->xLocal * r->eLocal;
    dr = radial - r->radial0;
    r->sumR += dr;
    r->sumR2 += dr * dr;
    if (r->radialPrev >= CA_C(0.0)) {
        const CA_REAL d = radial - r->radialPrev;
        r->sumDR2 += d * d;
    }
    r->radialPrev = radial;
    r->blockN++;
    if (r->blockN >= r->blockSteps) {
        CA_NAME(RobustBlockEnd)(st, r);
    }
}

/* ∂α̂/∂κ (g) and half the second derivative (h) of the self-consistent nutation
 * α̂(κ) = atan(R/(R cot α + B κ)), B = s·ωx: α̂(κ) ≈ α − g κ + h κ². */
static void CA_NAME(RobustLibrationGain)(CA_REAL radial, CA_REAL cotAlpha, CA_REAL b, CA_REAL *g,
                                         CA_REAL *h)
{
    const CA_REAL a = radial * cotAlpha;
    const CA_REAL rho2 = a * a + radial * radial;
    if (!(rho2 > CA_C(0.0))) {
        *g = CA_C(0.0);
        *h = CA_C(0.0);
        return;
    }
    *g = radial * b / rho2;
    *h = radial * b * b * a / (rho2 * rho2);
}

/* The initial libration, booked once block 0 has given R and ωx at the start. */
static void CA_NAME(RobustBookStart)(CA_NAME(ConeattRobustState) * r, CA_REAL radial)
{
    CA_REAL g;
    CA_REAL h;
    CA_NAME(RobustLibrationGain)(radial, r->cotAlpha0, r->precessionSign * r->wx0, &g, &h);
    /* α − α̂(k) ≈ g k − h k², phased on δ1(0) */
    r->m1Re += g * r->cosP0;
    r->m1Im += g * r->sinP0;
    r->m2Re += -h * r->cosP0;
    r->m2Im += -h * r->sinP0;
    if (r->revolution == 0u) {
        /* the libration exists from t = 0: give the window integrals their share so far */
        const CA_REAL u = r->phase;
        const CA_REAL u2 = CA_C(0.5) * u * u;
        r->mw[2] += g * r->cosP0 * u;
        r->mw[3] += g * r->sinP0 * u;
        r->mw[4] += -h * r->cosP0 * u;
        r->mw[5] += -h * r->sinP0 * u;
        r->mw[8] += g * r->cosP0 * u2;
        r->mw[9] += g * r->sinP0 * u2;
        r->mw[10] += -h * r->cosP0 * u2;
        r->mw[11] += -h * r->sinP0 * u2;
    }
}

/* Choose k̂ for this step and book a change of it in the centre model. */
static void CA_NAME(RobustChooseK)(const CA_NAME(ConeattState) * st,
                                   const CA_NAME(StepSamples) * raw,
                                   CA_NAME(ConeattRobustState) * r)
{
    const CA_NAME(ConeattRobustSettings) *cfg = &r->settings;
    /* |k̂·ωx| beyond maxRateShare·|Ω cos α| (= R cot α) would turn the library's cone over */
    const CA_REAL coningShare = cfg->maxRateShare * r->radialLp * r->cotAlpha0;
    const CA_REAL wxAbs = CA_FABS(raw->w0->x);
    const bool staticGood = r->kStaticSigma > CA_C(0.0) &&
                            r->kStaticSigma <= cfg->acceptRelSigma * CA_FABS(r->kStatic) &&
                            CA_FABS(r->kStatic) <= cfg->maxScaleError &&
                            CA_FABS(r->kStatic) * wxAbs <= coningShare;
    const bool centreGood =
        r->centreTrusted != 0u && CA_FABS(r->kCentreTrusted) * wxAbs <= coningShare;
    /* a committed static estimate exists (committed blocks give σ > 0) */
    const bool staticKnown = r->kStaticSigma > CA_C(0.0);
    const CA_REAL ss2 = r->kStaticSigma * r->kStaticSigma;
    const CA_REAL sc2 = r->centreTrustedSigma * r->centreTrustedSigma;
    CA_REAL k = CA_C(0.0);
    ConeattRobustSource source = CONEATT_ROBUST_SOURCE_NONE;
    if (r->startBooked == 0u && r->startSteps >= r->blockSteps) {
        /* ωx and the precession rate δ1' over the first block: at the start the estimate still
         * has the true nutation and phase, so δ1' is the true coning rate Ω (the radial rate
         * |ω_r| would also carry the nutation rate) */
        const CA_REAL span = (CA_REAL)r->startSteps * CA_C(2.0) * st->sampleIntervalS;
        const CA_REAL omega0 = CA_FABS(r->startPrecession) / span;
        r->wx0 = r->startX / span;
        CA_NAME(RobustBookStart)(r, omega0 * CA_SIN(r->alpha0));
        r->startBooked = 1u;
    }
    const bool gateOpen = r->gate == (uint32_t)CONEATT_ROBUST_GATE_OPEN ||
                          r->gate == (uint32_t)CONEATT_ROBUST_GATE_WARMUP;
    if (gateOpen) {
        /* while every block is static the static estimator is far better than the centre (its
         * noise enters at two ends only; the centre's grows with the attitude random walk): the
         * centre is not used, and until the static k̂ is significant nothing is fed back */
        if (staticGood) {
            k = r->kStatic;
            source = CONEATT_ROBUST_SOURCE_STATIC;
        }
    } else if (centreGood && !staticKnown) {
        k = r->kCentreTrusted;
        source = CONEATT_ROBUST_SOURCE_CENTRE;
    } else if (centreGood && r->centreCount >= 2u &&
               (r->kCentreTrusted - r->kStatic) * (r->kCentreTrusted - r->kStatic) <=
                   cfg->gateSigmas * cfg->gateSigmas * (sc2 + ss2)) {
        /* a frozen static estimate (significant or not: k̂ ≈ 0 ± σ is information too) and a
         * centre one that agrees with it (not the first, box, estimate: a drifting radius biases
         * it): weighted by their inverse variances; one that disagrees is not used */
        const CA_REAL ws = CA_C(1.0) / (ss2 + CA_C(1.0e-30));
        const CA_REAL wc = CA_C(1.0) / (sc2 + CA_C(1.0e-30));
        const CA_REAL fused = (ws * r->kStatic + wc * r->kCentreTrusted) / (ws + wc);
        if (CA_FABS(fused) * CA_SQRT(ws + wc) >= cfg->centreSigmas) {
            k = fused;
            source = CONEATT_ROBUST_SOURCE_CENTRE;
        }
    } else if (staticGood) {
        k = r->kStatic;
        source = CONEATT_ROBUST_SOURCE_FROZEN;
    } else {
        /* nothing trusted: k̂ = 0, the mode is exactly CONEATT_CORRECTION_NONE */
    }
    r->source = (uint32_t)source;
    if (k != r->kApplied && r->precessionSign != CA_C(0.0)) {
        /* book the libration this change starts: amplitude α̂(κ_old) − α̂(κ_new), phased on δ1 */
        const CA_REAL delta = k - r->kApplied;
        const CA_REAL radial = r->radialLp > CA_C(0.0) ? r->radialLp : r->radial0;
        CA_REAL radialUsed = radial;
        const CA_REAL b = r->precessionSign * raw->w0->x;
        const CA_REAL cosNow = CA_COS(st->precession.angle + st->precession.angleLow);
        const CA_REAL sinNow = CA_SIN(st->precession.angle + st->precession.angleLow);
        CA_REAL cotAlpha = r->cotAlpha0;
        CA_REAL g;
        CA_REAL h;
        CA_REAL c0;
        CA_REAL c1;
        if (r->revolution >= 1u && r->radialEnd > CA_C(0.0)) {
            /* the equilibrium nutation and in-phase radial rate at the last revolution's end
             * (means over the revolution, so a nutation ripple averages out; extrapolated from
             * its halves, so a ramp does not lag); cot α = cot α̂ − B κ/R, κ = k − k̂_old */
            const CA_REAL sinE = CA_SIN(r->nutationEnd);
            radialUsed = r->radialEnd;
            if (sinE > CA_C(0.0)) {
                cotAlpha = CA_COS(r->nutationEnd) / sinE - b * delta / radialUsed;
            }
        } else if (radial > CA_C(0.0)) {
            /* the true nutation now: δ2 less the libration the model predicts at this phase,
             * Re(M(k)·e^{−iδ1}), is the equilibrium under κ = k − k̂_old; then
             * cot α = cot α̂ − B κ/R */
            const CA_REAL libration = (r->m0Re + (r->m1Re + r->m2Re * k) * k) * cosNow +
                                      (r->m0Im + (r->m1Im + r->m2Im * k) * k) * sinNow;
            const CA_REAL equilibrium = st->nutation - libration;
            const CA_REAL sinE = CA_SIN(equilibrium);
            if (sinE > CA_C(0.0)) {
                cotAlpha = CA_COS(equilibrium) / sinE - b * delta / radial;
            }
        } else {
            /* no radial rate yet: the initial nutation */
        }
        CA_NAME(RobustLibrationGain)(radialUsed, cotAlpha, b, &g, &h);
        c0 = -g * delta - h * delta * (r->kApplied + k);
        c1 = CA_C(2.0) * h * delta;
        r->m0Re += c0 * cosNow;
        r->m0Im += c0 * sinNow;
        r->m1Re += c1 * cosNow;
        r->m1Im += c1 * sinNow;
        r->kApplied = k;
    } else if (r->precessionSign != CA_C(0.0)) {
        r->kApplied = k;
    } else {
        /* before the first step: nothing to feed back yet */
    }
}

/* The centre estimate at the end of a precession revolution. */
static void CA_NAME(RobustRevolutionEnd)(const CA_NAME(ConeattState) * st,
                                         CA_NAME(ConeattRobustState) * r, const CA_REAL mw[12],
                                         const CA_REAL mwPrev[12])
{
    const CA_NAME(ConeattRobustSettings) *cfg = &r->settings;
    const CA_REAL twoPi = CA_TWO_PI_HI;
    CA_REAL cRe;
    CA_REAL cIm;
    CA_REAL w[6]; /* window means of m0, m1, m2 (re, im) */
    CA_REAL scale;
    CA_REAL k;
    CA_REAL rRe;
    CA_REAL rIm;
    CA_REAL j2 = CA_C(0.0);
    uint32_t i;
    r->nutationMean = r->nutationSum / twoPi;
    if (r->revolution == 0u) {
        cRe = r->aRe / twoPi;
        cIm = r->aIm / twoPi;
        for (i = 0u; i < 6u; i++) {
            w[i] = mw[i] / twoPi;
        }
    } else {
        /* triangle over the last two revolutions: rising on the previous, falling on this one */
        const CA_REAL norm = CA_C(1.0) / (twoPi * twoPi);
        cRe = (r->bPrevRe + twoPi * r->aRe - r->bRe) * norm;
        cIm = (r->bPrevIm + twoPi * r->aIm - r->bIm) * norm;
        for (i = 0u; i < 6u; i++) {
            w[i] = (mwPrev[i + 6u] + twoPi * mw[i] - mw[i + 6u]) * norm;
        }
    }
    /* p-plane centre = ½·cos α̂·(libration amplitude) */
    scale = CA_COS(r->nutationMean);
    cRe /= scale;
    cIm /= scale;
    k = r->kApplied;
    for (i = 0u; i < CA_ROBUST_GN_ITERATIONS; i++) {
        const CA_REAL mRe = w[0] + (w[2] + w[4] * k) * k;
        const CA_REAL mIm = w[1] + (w[3] + w[5] * k) * k;
        const CA_REAL jRe = w[2] + CA_C(2.0) * w[4] * k;
        const CA_REAL jIm = w[3] + CA_C(2.0) * w[5] * k;
        rRe = cRe - mRe;
        rIm = cIm - mIm;
        j2 = jRe * jRe + jIm * jIm;
        if (!(j2 > CA_C(0.0))) {
            break;
        }
        k += (jRe * rRe + jIm * rIm) / j2;
    }
    {
        const CA_REAL mRe = w[0] + (w[2] + w[4] * k) * k;
        const CA_REAL mIm = w[1] + (w[3] + w[5] * k) * k;
        rRe = cRe - mRe;
        rIm = cIm - mIm;
    }
    {
        /* equilibrium nutation and in-phase radial rate at the end of this revolution */
        const CA_REAL m1n = r->eqHalf[0] / CA_PI_HI;
        const CA_REAL m2n = r->eqHalf[1] / CA_PI_HI;
        const CA_REAL m1r = r->eqHalf[2] / CA_PI_HI;
        const CA_REAL m2r = r->eqHalf[3] / CA_PI_HI;
        r->nutationEnd = CA_C(0.5) * (CA_C(3.0) * m2n - m1n);
        r->radialEnd = CA_C(0.5) * (CA_C(3.0) * m2r - m1r);
    }
    if (r->centreFrozen != 0u) {
        return;
    }
    r->kCentrePrev = r->kCentre;
    if (j2 > CA_C(0.0) && CA_NAME(IsFinite)(k)) {
        const CA_REAL resid = CA_SQRT((rRe * rRe + rIm * rIm) / j2);
        const CA_REAL tol = cfg->centreResidRel * CA_FABS(k) + cfg->centreResidAbs;
        const CA_REAL agree = cfg->centreAgreeRel * CA_FABS(k) + cfg->centreResidAbs;
        /* the radial-rate noise walks the estimated axis by σ·sqrt(Δt·t) (p-plane), i.e. by
         * that over |∂(centre)/∂k| = scale·|J| in k */
        const CA_REAL walk =
            CA_SQRT(r->noiseVar * st->sampleIntervalS * r->elapsedS) / (scale * CA_SQRT(j2));
        r->kCentre = k;
        r->centreResidK = resid;
        r->centreSigma = CA_SQRT(walk * walk + resid * resid);
        r->centreCount++;
        if (resid <= tol && CA_FABS(k) <= cfg->maxScaleError &&
            CA_FABS(k) >= cfg->centreSigmas * walk &&
            (r->centreCount == 1u || CA_FABS(k - r->kCentrePrev) <= agree)) {
            /* fed back until a better-trusted one comes; an untrusted estimate changes nothing */
            r->centreTrusted = 1u;
            r->kCentreTrusted = k;
            r->centreTrustedSigma = r->centreSigma;
        }
        if (r->centreTrusted != 0u) {
            r->centreTrustedCount++;
            if (r->centreTrustedCount >= cfg->centreRevolutions) {
                r->centreFrozen = 1u;
            }
        }
    } else {
        r->centreTrusted = 0u;
    }
}

/* The partial sums into the window integrals (compensated), and cleared. */
static void CA_NAME(RobustFlush)(CA_NAME(ConeattRobustState) * r)
{
    uint32_t i;
    CA_NAME(KahanAdd)(&r->aRe, &r->accLow[0], r->part[0]);
    CA_NAME(KahanAdd)(&r->aIm, &r->accLow[1], r->part[1]);
    CA_NAME(KahanAdd)(&r->bRe, &r->accLow[2], r->part[2]);
    CA_NAME(KahanAdd)(&r->bIm, &r->accLow[3], r->part[3]);
    for (i = 0u; i < 6u; i++) {
        CA_NAME(KahanAdd)(&r->mw[i], &r->mwLow[i], r->part[4u + i]);
        CA_NAME(KahanAdd)(&r->mw[i + 6u], &r->mwLow[i + 6u], r->part[10u + i]);
    }
    for (i = 0u; i < 16u; i++) {
        r->part[i] = CA_C(0.0);
    }
    r->partN = 0u;
}

/* The centre estimator's share of one step: accumulate p = sin δ2·e^{iδ1} (new attitude) over the
 * precession travelled in this step, trapezoid in the phase u. */
static void CA_NAME(RobustCentreStep)(const CA_NAME(ConeattState) * st,
                                      CA_NAME(ConeattRobustState) * r,
                                      const CA_NAME(ConeattAngle) * precession, CA_REAL nutation,
                                      CA_REAL precessionInc, CA_REAL xInc)
{
    const CA_REAL twoPi = CA_TWO_PI_HI;
    CA_REAL sinN = CA_C(0.0);
    CA_REAL cosN = CA_C(1.0);
    CA_REAL sinP = CA_C(0.0);
    CA_REAL cosP = CA_C(1.0);
    /* the library's own sin/cos (coneatt_math.inc; the C library's in the float64 twin): both
     * angles are in range (δ2 in (0, π), δ1 wrapped to [-π, π)) */
    (void)CA_NAME(SinCosPair)(nutation, &sinN, &cosN, precession->angle + precession->angleLow,
                              &sinP, &cosP);
    const CA_REAL pRe = sinN * cosP;
    const CA_REAL pIm = sinN * sinP;
    CA_REAL du;
    CA_REAL uMid;
    CA_REAL midRe;
    CA_REAL midIm;
    CA_REAL m[6];
    uint32_t i;
    /* the in-phase radial rate |δ1'|·sin δ2 = Ω sin α: unlike |ω_r| it holds no nutation rate */
    const CA_REAL inPhase = CA_FABS(precessionInc) / r->stepS * sinN;
    if (r->precessionSign == CA_C(0.0)) {
        r->precessionSign = precessionInc >= CA_C(0.0) ? CA_C(1.0) : CA_C(-1.0);
        r->radialLp = inPhase;
    } else {
        r->radialLp += r->lpGain * (inPhase - r->radialLp);
    }
    if (r->startSteps < r->blockSteps) {
        r->startPrecession += precessionInc;
        r->startX += xInc;
        r->startSteps++;
    }
    du = r->precessionSign * precessionInc;
    uMid = r->phase + CA_C(0.5) * du;
    midRe = CA_C(0.5) * (pRe + r->pRe);
    midIm = CA_C(0.5) * (pIm + r->pIm);
    r->part[0] += midRe * du;
    r->part[1] += midIm * du;
    r->part[2] += midRe * uMid * du;
    r->part[3] += midIm * uMid * du;
    r->nutationSum += nutation * du;
    r->elapsedS += r->stepS;
    {
        /* δ2 less the libration the centre model predicts here, Re(M(k̂)·e^{−iδ1}) */
        const CA_REAL kRef = r->centreCount > 0u ? r->kCentre : r->kApplied;
        const CA_REAL cosD = cosP;
        const CA_REAL sinD = sinP;
        const CA_REAL libration = (r->m0Re + (r->m1Re + r->m2Re * kRef) * kRef) * cosD +
                                  (r->m0Im + (r->m1Im + r->m2Im * kRef) * kRef) * sinD;
        uint32_t half = 0u;
        if (uMid >= CA_PI_HI) {
            half = 1u;
        }
        r->eqHalf[half] += (nutation - libration) * du;
        r->eqHalf[half + 2u] += inPhase * du;
    }
    {
        /* the model's share of p at this step: a libration of complex amplitude m (Σ A_j e^{iδ1_j})
         * moves δ2 by Re(m·e^{−iδ1}), i.e. p by Re(m·e^{−iδ1})·e^{iδ1} (·cos δ2, applied to the
         * measured centre). Over a whole revolution that averages to m/2; inside a window that
         * does not hold whole libration cycles (a change of k̂ in it) its e^{2iδ1} half counts */
        const CA_REAL cosD = cosP;
        const CA_REAL sinD = sinP;
        const CA_REAL a0 = r->m0Re * cosD + r->m0Im * sinD;
        const CA_REAL a1 = r->m1Re * cosD + r->m1Im * sinD;
        const CA_REAL a2 = r->m2Re * cosD + r->m2Im * sinD;
        m[0] = a0 * cosD;
        m[1] = a0 * sinD;
        m[2] = a1 * cosD;
        m[3] = a1 * sinD;
        m[4] = a2 * cosD;
        m[5] = a2 * sinD;
    }
    for (i = 0u; i < 6u; i++) {
        r->part[4u + i] += m[i] * du;
        r->part[10u + i] += m[i] * uMid * du;
    }
    r->partN++;
    r->pRe = pRe;
    r->pIm = pIm;
    r->phase += du;
    if (r->partN >= CA_ROBUST_PART_STEPS || r->phase >= twoPi) {
        CA_NAME(RobustFlush)(r);
    }
    if (r->phase >= twoPi) {
        CA_NAME(RobustRevolutionEnd)(st, r, r->mw, r->mwPrev);
        r->bPrevRe = r->bRe;
        r->bPrevIm = r->bIm;
        for (i = 0u; i < 12u; i++) {
            r->mwPrev[i] = r->mw[i];
            r->mw[i] = CA_C(0.0);
            r->mwLow[i] = CA_C(0.0);
        }
        r->aRe = CA_C(0.0);
        r->aIm = CA_C(0.0);
        r->bRe = CA_C(0.0);
        r->bIm = CA_C(0.0);
        r->nutationSum = CA_C(0.0);
        for (i = 0u; i < 4u; i++) {
            r->eqHalf[i] = CA_C(0.0);
            r->accLow[i] = CA_C(0.0);
        }
        r->phase -= twoPi;
        r->revolution++;
    } else if (r->phase < CA_C(0.0)) {
        r->phase = CA_C(0.0); /* a backward step at the very start: stay in this revolution */
    } else {
        /* inside the revolution */
    }
}

ConeattStatus CA_NAME(ConeattGetRobustEstimate)(const CA_NAME(ConeattState) * state,
                                                CA_NAME(ConeattRobustEstimate) * estimate)
{
    const CA_NAME(ConeattRobustState) * r;
    CA_NAME(ConeattRobustEstimate) e;
    if (state == NULL || estimate == NULL) {
        return CONEATT_ERR_NULL_POINTER;
    }
    if (!CA_NAME(StateValid)(state)) {
        return CONEATT_ERR_NOT_INITIALISED;
    }
    if (state->correction != CONEATT_CORRECTION_ROBUST) {
        return CONEATT_ERR_INVALID_SETTINGS;
    }
    r = state->robust;
    e.kApplied = r->kApplied;
    e.kStatic = r->kStatic;
    e.kStaticSigma = r->kStaticSigma;
    e.kCentre = r->kCentre;
    e.centreResidK = r->centreResidK;
    switch (r->source) {
    case (uint32_t)CONEATT_ROBUST_SOURCE_STATIC:
    case (uint32_t)CONEATT_ROBUST_SOURCE_FROZEN:
        e.kVariance = r->kStaticSigma * r->kStaticSigma;
        break;
    case (uint32_t)CONEATT_ROBUST_SOURCE_CENTRE:
        e.kVariance = r->centreSigma * r->centreSigma;
        break;
    default: e.kVariance = CA_C(-1.0); break;
    }
    e.gate = (ConeattRobustGate)r->gate;
    e.source = (ConeattRobustSource)r->source;
    e.blocksCommitted = r->blocksCommitted;
    e.centreEstimates = r->centreCount;
    e.radialOffsetY = CA_C(0.0);
    e.radialOffsetZ = CA_C(0.0);
    if (r->settings.usePrefilter != 0u) {
        CA_NAME(ConeattPrefilterEstimates) pf;
        if (CA_NAME(ConeattPrefilterGetEstimates)(&r->prefilter, &pf) == CONEATT_OK) {
            e.radialOffsetY = pf.offsetRadps[0];
            e.radialOffsetZ = pf.offsetRadps[1];
        }
    }
    *estimate = e;
    return CONEATT_OK;
}
