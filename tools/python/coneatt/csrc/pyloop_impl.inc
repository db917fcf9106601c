/*
 * pyloop_impl.inc — one precision twin of the binding's loop (see pyloop.h). Included by
 * pyloop.c once per twin, with CPY_REAL (the type of the input rates: float or double),
 * CPY_NAME(name) (appends _f32, _f64 or _q31) and CONEATT_NAME_OF(name) (the library twin's
 * names). With CPY_OWN_FEED defined the includer supplies Record and Feed (the q31 twin, whose
 * rates and angles are integers, converts at that boundary).
 */

/* Copies row i-1's attitude into row i (the attitude did not move). */
static void CPY_NAME(RepeatRow)(const CpyOutputs *out, uint64_t i)
{
    if (out->index != NULL) {
        out->index[i] = out->index[i - 1u];
    }
    if (out->precession != NULL) {
        out->precession[i] = out->precession[i - 1u];
    }
    if (out->nutation != NULL) {
        out->nutation[i] = out->nutation[i - 1u];
    }
    if (out->spin != NULL) {
        out->spin[i] = out->spin[i - 1u];
    }
    if (out->precessionRev != NULL) {
        out->precessionRev[i] = out->precessionRev[i - 1u];
    }
    if (out->precessionRad != NULL) {
        out->precessionRad[i] = out->precessionRad[i - 1u];
    }
    if (out->spinRev != NULL) {
        out->spinRev[i] = out->spinRev[i - 1u];
    }
    if (out->spinRad != NULL) {
        out->spinRad[i] = out->spinRad[i - 1u];
    }
}

/* The attitude moves only when the library completes an RK4 step: when its count of accepted
 * samples reaches 3, 5, 7, ... (coneatt.h: every second sample after the first). fedBefore and
 * fed are the counts before and after this row (this call's counters; base = accepted before
 * the call). Returns 1 if the attitude may have moved, so it must be read again. */
static uint32_t CPY_NAME(MayHaveMoved)(uint64_t base, uint64_t fedBefore, uint64_t fed)
{
    const uint64_t before = base + fedBefore;
    const uint64_t after = base + fed;
    if (after == before) {
        return 0u;
    }
    return ((after - before >= 2u) || ((after & 1u) == 1u)) ? 1u : 0u;
}

#if !defined(CPY_OWN_FEED) /* the q31 twin brings its own Record and Feed (pyloop.c) */
static void CPY_NAME(Record)(const CONEATT_NAME_OF(ConeattState) * st, const CpyOutputs *out,
                             uint64_t i, int8_t status, uint8_t flags, uint64_t fed,
                             uint32_t mustRead)
{
    CONEATT_NAME_OF(ConeattAttitude) a;
    if (out == NULL) {
        return;
    }
    if (out->status != NULL) {
        out->status[i] = status;
    }
    if (out->flags != NULL) {
        out->flags[i] = flags;
    }
    if (out->fedAfter != NULL) {
        out->fedAfter[i] = fed;
    }
    if ((mustRead == 0u) && (i > 0u)) {
        CPY_NAME(RepeatRow)(out, i);
        return;
    }
    if (CONEATT_NAME_OF(ConeattGetAttitude)(st, &a) != CONEATT_OK) {
        /* cannot happen on a state that accepted its settings; leave NaN so it shows */
        (void)memset(&a, 0, sizeof a);
        a.nutation = (CPY_REAL)NAN;
        a.precession.angle = (CPY_REAL)NAN;
        a.spin.angle = (CPY_REAL)NAN;
    }
    {
        const double pRad = (double)a.precession.angle + (double)a.precession.angleLow;
        const double sRad = (double)a.spin.angle + (double)a.spin.angleLow;
        if (out->index != NULL) {
            out->index[i] = a.sampleIndex;
        }
        if (out->precession != NULL) {
            out->precession[i] = CPY_TWO_PI * (double)a.precession.revolutions + pRad;
        }
        if (out->nutation != NULL) {
            out->nutation[i] = (double)a.nutation;
        }
        if (out->spin != NULL) {
            out->spin[i] = CPY_TWO_PI * (double)a.spin.revolutions + sRad;
        }
        if (out->precessionRev != NULL) {
            out->precessionRev[i] = a.precession.revolutions;
        }
        if (out->precessionRad != NULL) {
            out->precessionRad[i] = pRad;
        }
        if (out->spinRev != NULL) {
            out->spinRev[i] = a.spin.revolutions;
        }
        if (out->spinRad != NULL) {
            out->spinRad[i] = sRad;
        }
    }
}

static ConeattStatus CPY_NAME(Feed)(CONEATT_NAME_OF(ConeattState) * st, const CPY_REAL r[3],
                                    CpyCounters *c)
{
    CONEATT_NAME_OF(ConeattVector3) v;
    ConeattStatus s;
    v.x = r[0];
    v.y = r[1];
    v.z = r[2];
    s = CONEATT_NAME_OF(ConeattUpdate)(st, &v);
    if (s == CONEATT_OK) {
        c->fed += 1u;
    } else {
        c->rejected += 1u;
    }
    return s;
}

#endif

/* The input rates as the sequencer's float vector: the f32 twin gives it the sample (its fills are
 * the sequencer's own, bit for bit the firmware's); the other twins interpolate in their own
 * precision below and give it zeros (a double beyond float's range must not be converted). */
static void CPY_NAME(SequencerRates)(const CPY_REAL r[3], ConeattVector3_f32 *v)
{
#if defined(CPY_SEQUENCER_RATES)
    v->x = r[0];
    v->y = r[1];
    v->z = r[2];
#else
    (void)r;
    v->x = 0.0f;
    v->y = 0.0f;
    v->z = 0.0f;
#endif
}

/* The rates of the offer: the sample itself, or substitute j of fills (t = j/(fills+1) from the
 * last accepted sample, as SequencerNext computes it). */
static void CPY_NAME(OfferRates)(const CPY_REAL r[3], const CPY_REAL from[3],
                                 const ConeattVector3_f32 *offer, uint32_t j, uint32_t fills,
                                 bool substitute, CPY_REAL v[3])
{
    if (!substitute) {
        v[0] = r[0];
        v[1] = r[1];
        v[2] = r[2];
        return;
    }
#if defined(CPY_SEQUENCER_RATES)
    (void)from;
    (void)j;
    (void)fills;
    v[0] = offer->x;
    v[1] = offer->y;
    v[2] = offer->z;
#else
    {
        const CPY_REAL t = (CPY_REAL)j / (CPY_REAL)(fills + 1u);
        (void)offer;
        v[0] = from[0] + (r[0] - from[0]) * t;
        v[1] = from[1] + (r[1] - from[1]) * t;
        v[2] = from[2] + (r[2] - from[2]) * t;
    }
#endif
}

ConeattStatus CPY_NAME(CpyRun)(CONEATT_NAME_OF(ConeattState) * st, CpySequencer *sq,
                               const CPY_REAL *rates, const uint32_t *sequence,
                               uint32_t firstImplicit, uint64_t n, int32_t stopOnError,
                               const CpyOutputs *out, CpyCounters *c)
{
    uint64_t i;
    uint64_t acceptedBefore;
    if ((st == NULL) || (sq == NULL) || ((rates == NULL) && (n > 0u)) || (c == NULL)) {
        return CONEATT_ERR_NULL_POINTER;
    }
    acceptedBefore = sq->accepted - c->fed;
    for (i = 0u; i < n; ++i) {
        const CPY_REAL *r = &rates[3u * i];
        const uint32_t seq = (sequence != NULL) ? sequence[i] : (firstImplicit + (uint32_t)i);
        const uint64_t fedBefore = c->fed;
        uint8_t flags = 0u;
        int8_t rowStatus = CPY_STATUS_DROPPED;
        ConeattStatus fail = CONEATT_OK;
        ConeattVector3_f32 in32;
        ConeattVector3_f32 offer;
        SequencerPlan plan;
        CPY_REAL from[3];
        bool substitute = false;
        uint32_t j = 0u;
        c->rows += 1u;
        /* the interpolation start: the last accepted sample, at the push (as the sequencer) */
        from[0] = (CPY_REAL)sq->lastRates[0];
        from[1] = (CPY_REAL)sq->lastRates[1];
        from[2] = (CPY_REAL)sq->lastRates[2];
        CPY_NAME(SequencerRates)(r, &in32);
        plan = SequencerPush(&sq->sequencer, seq, false, &in32);
        c->lost += (uint64_t)plan.lost;
        if (plan.duplicate) {
            c->duplicates += 1u;
            flags = (uint8_t)(flags | CPY_FLAG_DUPLICATE);
        }
        if (plan.outOfOrder) {
            c->outOfOrder += 1u;
            flags = (uint8_t)(flags | CPY_FLAG_OUT_OF_ORDER);
        }
        if (plan.resync) {
            /* the source restarted its numbering: the stream is taken from here */
            c->resyncs += 1u;
            flags = (uint8_t)(flags | CPY_FLAG_RESYNC | CPY_FLAG_LARGE_GAP);
        }
        if (plan.largeGap) {
            c->largeGaps += 1u;
            flags = (uint8_t)(flags | CPY_FLAG_LARGE_GAP);
        }
        while (SequencerNext(&sq->sequencer, &offer, &substitute)) {
            CPY_REAL v[3];
            ConeattStatus s;
            if (substitute) {
                j += 1u;
            }
            CPY_NAME(OfferRates)(r, from, &offer, j, plan.fills, substitute, v);
            s = CPY_NAME(Feed)(st, v, c);
            SequencerDone(&sq->sequencer, s == CONEATT_OK);
            if (!substitute) {
                rowStatus = (int8_t)s;
            }
            if (s == CONEATT_OK) {
                sq->lastRates[0] = (double)v[0];
                sq->lastRates[1] = (double)v[1];
                sq->lastRates[2] = (double)v[2];
                if (substitute) {
                    c->filled += 1u;
                    flags = (uint8_t)(flags | CPY_FLAG_FILLED);
                }
            } else {
                /* missing (the rest of the gap and this sample): filled by the next gap fill */
                flags = (uint8_t)(flags | (substitute ? CPY_FLAG_FILL_FAILED : CPY_FLAG_REJECTED));
                fail = s;
            }
        }
        sq->accepted = acceptedBefore + c->fed;
        CPY_NAME(Record)
        (st, out, i, rowStatus, flags, sq->accepted,
         CPY_NAME(MayHaveMoved)(acceptedBefore, fedBefore, c->fed));
        if ((fail != CONEATT_OK) && (stopOnError != 0)) {
            return fail;
        }
    }
    return CONEATT_OK;
}
