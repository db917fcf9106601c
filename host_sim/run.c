/*
 * run.c — the run loop: stream -> library (f32, f64 or q31) -> scored against the truth
 * (see scenario.h). Reentrant: every state lives in the caller's frame.
 */
#include <math.h>
#include <string.h>

#include "coneatt_prefilter.h"
#include "sim_internal.h"

/* ---------------------------------------------------------------------------------------------
 * run
 * ------------------------------------------------------------------------------------------- */
/* The library, any twin, behind one face. The q31 twin gets the settings and the rates converted
 * with its SI helpers (rates rounded to Q20 rad/s, angles to binary angles). */
typedef struct {
    SimPrecision precision;
    uint32_t prefilter; /* 1: the measurement pre-processing runs in front of the update */
    ConeattState_f32 s32;
    ConeattState_f64 s64;
    ConeattState_q31 s31;
    ConeattRobustState_f32 r32; /* attached in robust mode only */
    ConeattRobustState_f64 r64;
    ConeattPrefilterState_f32 p32;
    ConeattPrefilterState_f64 p64;
} LibBox;

/* The pre-processing is told what the flight computer would know about its gyro: the constant
 * biases as a pre-launch rest estimate gives them (plus --rest-bias-error-dps), and the gyro
 * filter (--assumed-bandwidth-hz, by default the model's own), as a Butterworth on every axis. */
static ConeattStatus prefilterInitialise(LibBox *box, const SimConfig *cfg)
{
    const double fc = (cfg->assumedBandwidthHz < 0.0) ? cfg->bandwidthHz : cfg->assumedBandwidthHz;
    uint32_t i;
    if (cfg->precision == SIM_PRECISION_F64) {
        ConeattPrefilterSettings_f64 p = coneattPrefilterSettingsDefault_f64;
        p.sampleRateHz = cfg->rateHz;
        for (i = 0u; i < 3u; ++i) {
            p.restBiasRadps[i] = (cfg->biasDps[i] + cfg->restBiasErrorDps) * (SIM_TWO_PI / 360.0);
            if (fc > 0.0) {
                p.filter[i].type = CONEATT_GYRO_FILTER_BUTTERWORTH2;
                p.filter[i].cutoffHz = fc;
            }
        }
        return ConeattPrefilterInitialise_f64(&box->p64, &p);
    } else {
        ConeattPrefilterSettings_f32 p = coneattPrefilterSettingsDefault_f32;
        p.sampleRateHz = (float)cfg->rateHz;
        for (i = 0u; i < 3u; ++i) {
            p.restBiasRadps[i] =
                (float)((cfg->biasDps[i] + cfg->restBiasErrorDps) * (SIM_TWO_PI / 360.0));
            if (fc > 0.0) {
                p.filter[i].type = CONEATT_GYRO_FILTER_BUTTERWORTH2;
                p.filter[i].cutoffHz = (float)fc;
            }
        }
        return ConeattPrefilterInitialise_f32(&box->p32, &p);
    }
}

typedef struct {
    uint32_t sampleIndex;
    int32_t rev[2]; /* precession, spin: whole revolutions */
    double rad[2];  /* wrapped part (angle + angleLow) */
    double nutationRad;
} LibAttitude;

static ConeattStatus prefilterStep(LibBox *box, const GyroSample *g)
{
    if (box->precision == SIM_PRECISION_F64) {
        ConeattVector3_f64 clean;
        return ConeattPrefilterUpdate_f64(&box->p64, &g->rates64, &clean);
    }
    {
        ConeattVector3_f32 clean;
        return ConeattPrefilterUpdate_f32(&box->p32, &g->rates32, &clean);
    }
}

/* The pre-processing runs before the attitude starts, as on a flight computer that powers up
 * before it initialises the attitude: over --prefilter-warmup-s of the motion before t = 0 (the
 * truth is the static initial cone there: ramps start at t >= 0), measured by a gyro model of the
 * same settings on its own noise draws (so the run's own samples are those of --prefilter off).
 * With a gyro filter it is settled at the first warm-up input and fed the oversampled rates. */
static SimStatus prefilterWarmup(LibBox *box, const SimConfig *cfg)
{
    TruthModel tm;
    GyroModelConfig gc;
    GyroModel gyro;
    ConeattVector3_f64 w;
    GyroSample g;
    uint64_t n;
    uint64_t k;
    uint32_t m;
    double fo;
    if (!(cfg->prefilterWarmupS > 0.0)) {
        return SIM_OK;
    }
    if (TruthInitialise(&tm, &cfg->motion) != TRUTH_OK) {
        return SIM_ERR_SETUP;
    }
    SimGyroConfigFrom(cfg, &gc);
    gc.rrwDpsRtS = 0.0; /* the run's bias walk starts at t = 0 */
    if (GyroModelInitialise(&gyro, &gc, cfg->seed ^ UINT64_C(0x50524546494C5452)) != GYRO_OK) {
        return SIM_ERR_SETUP;
    }
    m = gyro.oversample;
    fo = cfg->rateHz * (double)m;
    n = (uint64_t)llround(cfg->prefilterWarmupS * cfg->rateHz) * (uint64_t)m;
    for (k = n; k >= 1u; --k) {
        const double kd = (double)k;
        const double tHi = -kd / fo;
        const double tLo = fma(tHi, -fo, -kd) / fo; /* −k/fo − tHi */
        if (TruthBodyRatesAt(&tm, tHi, tLo, &w) != TRUTH_OK) {
            return SIM_ERR_TRUTH;
        }
        if (gyro.filtered != 0u) {
            const GyroStatus gs =
                (k == n) ? GyroModelFilterSettle(&gyro, &w) : GyroModelFilterPush(&gyro, &w);
            if (gs != GYRO_OK) {
                return SIM_ERR_GYRO;
            }
        }
        if ((k % m) == 0u) {
            if (GyroModelMeasure(&gyro, &w, &g) != GYRO_OK) {
                return SIM_ERR_GYRO;
            }
            if (prefilterStep(box, &g) != CONEATT_OK) {
                return SIM_ERR_LIBRARY;
            }
        }
    }
    return SIM_OK;
}

static ConeattStatus libInitialise(LibBox *box, const SimConfig *cfg, const TruthState *t0)
{
    const double p0 = SimTurnsToRad(&t0->precession);
    const double s0 = SimTurnsToRad(&t0->spin);
    const double refNut = t0->nutationRad;
    box->precision = cfg->precision;
    box->prefilter = cfg->prefilter;
    if (cfg->prefilter != 0u) {
        const ConeattStatus ps = prefilterInitialise(box, cfg);
        if (ps != CONEATT_OK) {
            return ps;
        }
    }
    if (cfg->precision == SIM_PRECISION_Q31) {
        ConeattSettings_f64 s = coneattSettingsDefault_f64;
        ConeattSettings_q31 q;
        ConeattStatus st;
        s.sampleRateHz = cfg->rateHz;
        s.initial.precession = p0;
        s.initial.nutation = t0->nutationRad;
        s.initial.spin = s0;
        s.correction = cfg->correction;
        s.referenceNutationRad = refNut;
        st = ConeattQ31SettingsFromF64(&s, &q);
        if (st != CONEATT_OK) {
            return st;
        }
        return ConeattInitialise_q31(&box->s31, &q);
    }
    if (cfg->precision == SIM_PRECISION_F64) {
        ConeattSettings_f64 s = coneattSettingsDefault_f64;
        s.sampleRateHz = cfg->rateHz;
        s.initial.precession = p0;
        s.initial.nutation = t0->nutationRad;
        s.initial.spin = s0;
        s.correction = cfg->correction;
        s.referenceNutationRad = refNut;
        if (s.correction == CONEATT_CORRECTION_ROBUST) {
            return ConeattInitialiseRobust_f64(&box->s64, &box->r64, &s);
        }
        return ConeattInitialise_f64(&box->s64, &s);
    } else {
        ConeattSettings_f32 s = coneattSettingsDefault_f32;
        s.sampleRateHz = (float)cfg->rateHz;
        s.initial.precession = (float)p0;
        s.initial.nutation = (float)t0->nutationRad;
        s.initial.spin = (float)s0;
        s.correction = cfg->correction;
        s.referenceNutationRad = (float)refNut;
        if (s.correction == CONEATT_CORRECTION_ROBUST) {
            return ConeattInitialiseRobust_f32(&box->s32, &box->r32, &s);
        }
        return ConeattInitialise_f32(&box->s32, &s);
    }
}

static ConeattStatus libUpdate(LibBox *box, const GyroSample *g)
{
    if (box->precision == SIM_PRECISION_Q31) {
        ConeattVector3_q31 w;
        w.x = ConeattQ31RateFromRadps(g->rates64.x);
        w.y = ConeattQ31RateFromRadps(g->rates64.y);
        w.z = ConeattQ31RateFromRadps(g->rates64.z);
        return ConeattUpdate_q31(&box->s31, &w);
    }
    if (box->precision == SIM_PRECISION_F64) {
        if (box->prefilter != 0u) {
            ConeattVector3_f64 clean;
            const ConeattStatus ps = ConeattPrefilterUpdate_f64(&box->p64, &g->rates64, &clean);
            return (ps != CONEATT_OK) ? ps : ConeattUpdate_f64(&box->s64, &clean);
        }
        return ConeattUpdate_f64(&box->s64, &g->rates64);
    }
    if (box->prefilter != 0u) {
        ConeattVector3_f32 clean;
        const ConeattStatus ps = ConeattPrefilterUpdate_f32(&box->p32, &g->rates32, &clean);
        return (ps != CONEATT_OK) ? ps : ConeattUpdate_f32(&box->s32, &clean);
    }
    return ConeattUpdate_f32(&box->s32, &g->rates32);
}

static ConeattStatus libAttitude(const LibBox *box, LibAttitude *out)
{
    ConeattStatus st;
    if (box->precision == SIM_PRECISION_Q31) {
        ConeattAttitude_q31 a;
        st = ConeattGetAttitude_q31(&box->s31, &a);
        if (st == CONEATT_OK) {
            ConeattAngle_q31 wrapped;
            out->sampleIndex = a.sampleIndex;
            wrapped = a.precession;
            wrapped.revolutions = 0;
            out->rev[0] = a.precession.revolutions;
            out->rad[0] = ConeattQ31AngleTotalRad(&wrapped);
            wrapped = a.spin;
            wrapped.revolutions = 0;
            out->rev[1] = a.spin.revolutions;
            out->rad[1] = ConeattQ31AngleTotalRad(&wrapped);
            out->nutationRad = ConeattQ31AngleToRad(a.nutation);
        }
        return st;
    }
    if (box->precision == SIM_PRECISION_F64) {
        ConeattAttitude_f64 a;
        st = ConeattGetAttitude_f64(&box->s64, &a);
        if (st == CONEATT_OK) {
            out->sampleIndex = a.sampleIndex;
            out->rev[0] = a.precession.revolutions;
            out->rad[0] = a.precession.angle + a.precession.angleLow;
            out->rev[1] = a.spin.revolutions;
            out->rad[1] = a.spin.angle + a.spin.angleLow;
            out->nutationRad = a.nutation;
        }
    } else {
        ConeattAttitude_f32 a;
        st = ConeattGetAttitude_f32(&box->s32, &a);
        if (st == CONEATT_OK) {
            out->sampleIndex = a.sampleIndex;
            out->rev[0] = a.precession.revolutions;
            out->rad[0] = (double)a.precession.angle + (double)a.precession.angleLow;
            out->rev[1] = a.spin.revolutions;
            out->rad[1] = (double)a.spin.angle + (double)a.spin.angleLow;
            out->nutationRad = (double)a.nutation;
        }
    }
    return st;
}

static ConeattStatus libRollCorrection(const LibBox *box, double *totalRad, uint32_t *skips)
{
    ConeattStatus st;
    if (box->precision == SIM_PRECISION_Q31) {
        ConeattAngle_q31 c;
        st = ConeattGetRollCorrection_q31(&box->s31, &c, skips);
        if (st == CONEATT_OK) {
            *totalRad = ConeattQ31AngleTotalRad(&c);
        }
        return st;
    }
    if (box->precision == SIM_PRECISION_F64) {
        ConeattAngle_f64 c;
        st = ConeattGetRollCorrection_f64(&box->s64, &c, skips);
        if (st == CONEATT_OK) {
            *totalRad = ConeattAngleToDouble_f64(&c);
        }
    } else {
        ConeattAngle_f32 c;
        st = ConeattGetRollCorrection_f32(&box->s32, &c, skips);
        if (st == CONEATT_OK) {
            *totalRad = ConeattAngleToDouble_f32(&c);
        }
    }
    return st;
}

/* The robust estimator's read-out at the end of the run, into the result. */
static ConeattStatus libRobust(const LibBox *box, SimResult *r)
{
    ConeattStatus st;
    if (box->precision == SIM_PRECISION_F64) {
        ConeattRobustEstimate_f64 e;
        st = ConeattGetRobustEstimate_f64(&box->s64, &e);
        if (st == CONEATT_OK) {
            r->robustK[0] = e.kApplied;
            r->robustK[1] = e.kStatic;
            r->robustK[2] = e.kStaticSigma;
            r->robustK[3] = e.kCentre;
            r->robustK[4] = e.centreResidK;
            r->robustGate = (uint32_t)e.gate;
            r->robustSource = (uint32_t)e.source;
            r->robustBlocks = e.blocksCommitted;
            r->robustCentres = e.centreEstimates;
        }
    } else {
        ConeattRobustEstimate_f32 e;
        st = ConeattGetRobustEstimate_f32(&box->s32, &e);
        if (st == CONEATT_OK) {
            r->robustK[0] = (double)e.kApplied;
            r->robustK[1] = (double)e.kStatic;
            r->robustK[2] = (double)e.kStaticSigma;
            r->robustK[3] = (double)e.kCentre;
            r->robustK[4] = (double)e.centreResidK;
            r->robustGate = (uint32_t)e.gate;
            r->robustSource = (uint32_t)e.source;
            r->robustBlocks = e.blocksCommitted;
            r->robustCentres = e.centreEstimates;
        }
    }
    return st;
}

/* estimate − truth of a total angle (rad): whole turns subtracted apart, no cancellation */
static double totalDiffRad(int32_t rev, double wrapped, const SimTurns *truth)
{
    return SIM_TWO_PI * ((double)rev - (double)truth->turns) + (wrapped - SIM_TWO_PI * truth->frac);
}

static double wrapDeg180(double d)
{
    return d - 360.0 * ceil((d - 180.0) / 360.0);
}

/* x − 2π·round(x / 2π) */
static double wrapRad(double x)
{
    return x - SIM_TWO_PI * floor(x / SIM_TWO_PI + 0.5);
}

/* Frame-independent error (attitude.h) of one update; the roll (twist) is continued from the
 * previous update's total *rollTotalRad. The estimate's DCM from its wrapped angles. */
static void scoreAttitude(const LibAttitude *att, const TruthState *truth, double *rollTotalRad,
                          SimUpdateRecord *rec)
{
    SimDcm est;
    SimDcm tru;
    double angle = 0.0;
    double roll = 0.0;
    SimDcmFromCone(att->rad[0], att->nutationRad, wrapRad(att->rad[1] - att->rad[0]), &est);
    TruthDcm(truth, &tru);
    SimAttitudeError(&est, &tru, &angle, &roll);
    *rollTotalRad += wrapRad(roll - *rollTotalRad);
    rec->attitudeErrDeg = angle * SIM_RAD_TO_DEG;
    rec->rollErrDeg = *rollTotalRad * SIM_RAD_TO_DEG;
}

static void scoreRecord(const LibAttitude *att, const TruthState *truth, SimUpdateRecord *rec)
{
    rec->sampleIndex = att->sampleIndex;
    rec->tS = truth->tS;
    rec->truthDeg[0] = 360.0 * ((double)truth->precession.turns + truth->precession.frac);
    rec->truthDeg[1] = truth->nutationRad * SIM_RAD_TO_DEG;
    rec->truthDeg[2] = 360.0 * ((double)truth->spin.turns + truth->spin.frac);
    rec->estDeg[0] = (SIM_TWO_PI * (double)att->rev[0] + att->rad[0]) * SIM_RAD_TO_DEG;
    rec->estDeg[1] = att->nutationRad * SIM_RAD_TO_DEG;
    rec->estDeg[2] = (SIM_TWO_PI * (double)att->rev[1] + att->rad[1]) * SIM_RAD_TO_DEG;
    rec->errDeg[0] = totalDiffRad(att->rev[0], att->rad[0], &truth->precession) * SIM_RAD_TO_DEG;
    rec->errDeg[1] = (att->nutationRad - truth->nutationRad) * SIM_RAD_TO_DEG;
    rec->errDeg[2] = totalDiffRad(att->rev[1], att->rad[1], &truth->spin) * SIM_RAD_TO_DEG;
}

static void countStatus(SimResult *r, ConeattStatus st, uint64_t sampleIndex)
{
    const uint32_t slot =
        ((uint32_t)st < (SIM_STATUS_SLOTS - 1u)) ? (uint32_t)st : (SIM_STATUS_SLOTS - 1u);
    r->statusCounts[slot] += 1u;
    if ((st != CONEATT_OK) && (r->firstErrorStatus == 0)) {
        r->firstErrorStatus = (int32_t)st;
        r->firstErrorSample = sampleIndex;
    }
}

SimStatus SimRun(const SimConfig *cfg, SimUpdateFn onUpdate, void *ctx, SimResult *result)
{
    SimStream stream;
    LibBox box;
    SimResult r;
    TruthState truth;
    TruthState truthAt;
    GyroSample sample;
    GyroSample held;
    uint32_t haveHeld = 0u;
    uint64_t index = 0u;
    uint32_t lastScored;
    LibAttitude att;
    SimUpdateRecord rec;
    SimStatus sst;
    uint64_t guard;
    uint32_t i;
    double rollTotalRad = 0.0;
    char err[160];

    if ((cfg == NULL) || (result == NULL)) {
        return SIM_ERR_NULL_POINTER;
    }
    memset(&r, 0, sizeof r);
    memset(&rec, 0, sizeof rec);
    *result = r;
    if (SimConfigCheck(cfg, err, sizeof err) != 0) {
        return SIM_ERR_SETUP;
    }
    sst = SimStreamInitialise(&stream, cfg);
    if (sst != SIM_OK) {
        return sst;
    }
    if (TruthAtSample(&stream.truth, 0u, cfg->rateHz, &truth) != TRUTH_OK) {
        return SIM_ERR_TRUTH;
    }
    if (libInitialise(&box, cfg, &truth) != CONEATT_OK) {
        return SIM_ERR_LIBRARY;
    }
    if (cfg->prefilter != 0u) {
        sst = prefilterWarmup(&box, cfg);
        if (sst != SIM_OK) {
            return sst;
        }
    }
    if (libAttitude(&box, &att) != CONEATT_OK) {
        return SIM_ERR_LIBRARY;
    }
    lastScored = att.sampleIndex;
    scoreRecord(&att, &truth, &rec);
    scoreAttitude(&att, &truth, &rollTotalRad, &rec);
    if ((onUpdate != NULL) && (onUpdate(ctx, &rec) != 0)) {
        return SIM_ERR_CALLBACK;
    }

    for (guard = 0u; guard <= stream.count; ++guard) {
        ConeattStatus st;
        sst = SimStreamNext(&stream, &index, &truth, &sample);
        if (sst == SIM_END) {
            break;
        }
        if (sst != SIM_OK) {
            *result = r;
            return sst;
        }
        st = libUpdate(&box, &sample);
        countStatus(&r, st, index);
        if (st == CONEATT_OK) {
            held = sample;
            haveHeld = 1u;
        } else {
            /* fill the gap with the last accepted sample so the library's count stays aligned */
            ConeattStatus st2 = CONEATT_ERR_INPUT_RANGE;
            if (haveHeld != 0u) {
                st2 = libUpdate(&box, &held);
            }
            if (st2 != CONEATT_OK) {
                r.aborted = 1u;
                break;
            }
            r.filledSamples += 1u;
        }
        r.samples += 1u;
        if (libAttitude(&box, &att) != CONEATT_OK) {
            r.aborted = 1u;
            break;
        }
        if (att.sampleIndex != lastScored) {
            const TruthState *tp = &truth;
            if ((uint64_t)att.sampleIndex != index) {
                if (TruthAtSampleNear(&stream.truth, att.sampleIndex, cfg->rateHz, &stream.last,
                                      &truthAt) != TRUTH_OK) {
                    *result = r;
                    return SIM_ERR_TRUTH;
                }
                tp = &truthAt;
            }
            lastScored = att.sampleIndex;
            scoreRecord(&att, tp, &rec);
            scoreAttitude(&att, tp, &rollTotalRad, &rec);
            if (rec.attitudeErrDeg > r.maxAttitudeErrDeg) {
                r.maxAttitudeErrDeg = rec.attitudeErrDeg;
            }
            if (fabs(rec.rollErrDeg) > r.maxRollErrDeg) {
                r.maxRollErrDeg = fabs(rec.rollErrDeg);
            }
            r.finalAttitudeErrDeg = rec.attitudeErrDeg;
            r.finalRollErrDeg = rec.rollErrDeg;
            r.updates += 1u;
            for (i = 0u; i < 3u; ++i) {
                const double e = rec.errDeg[i];
                if (fabs(e) > r.maxAbsErrDeg[i]) {
                    r.maxAbsErrDeg[i] = fabs(e);
                    r.maxSignedErrDeg[i] = e;
                    r.maxAbsErrTimeS[i] = rec.tS;
                }
                r.finalErrDeg[i] = e;
            }
            r.finalTimeS = rec.tS;
            if ((onUpdate != NULL) && (onUpdate(ctx, &rec) != 0)) {
                *result = r;
                return SIM_ERR_CALLBACK;
            }
        }
    }
    r.finalWrappedErrDeg[0] = wrapDeg180(r.finalErrDeg[0]);
    r.finalWrappedErrDeg[1] = r.finalErrDeg[1];
    r.finalWrappedErrDeg[2] = wrapDeg180(r.finalErrDeg[2]);
    r.saturatedSamples = stream.gyro.saturatedSamples;
    {
        double corr = 0.0;
        uint32_t skips = 0u;
        if (libRollCorrection(&box, &corr, &skips) == CONEATT_OK) {
            r.rollCorrectionDeg = corr * SIM_RAD_TO_DEG;
            r.correctionSkips = skips;
        }
    }
    if (cfg->correction == CONEATT_CORRECTION_ROBUST) {
        r.robustValid = (libRobust(&box, &r) == CONEATT_OK) ? 1u : 0u;
    }
    *result = r;
    return (r.aborted != 0u) ? SIM_ERR_LIBRARY : SIM_OK;
}
