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

static void CPY_NAME(Accept)(CpySequencer *sq, uint32_t sequence, const CPY_REAL r[3])
{
    sq->lastSequence = sequence;
    sq->lastRates[0] = (double)r[0];
    sq->lastRates[1] = (double)r[1];
    sq->lastRates[2] = (double)r[2];
    sq->accountedAhead = 0u;
}

/* the first sample of a stream (or after a resync) */
static ConeattStatus CPY_NAME(FeedFirst)(CONEATT_NAME_OF(ConeattState) * st, CpySequencer *sq,
                                         uint32_t sequence, const CPY_REAL r[3], CpyCounters *c)
{
    const ConeattStatus s = CPY_NAME(Feed)(st, r, c);
    if (s == CONEATT_OK) {
        sq->haveLast = 1u;
        CPY_NAME(Accept)(sq, sequence, r);
        sq->backwardRun = 0u;
    }
    return s;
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
        c->rows += 1u;
        if (sq->haveLast == 0u) {
            const ConeattStatus s = CPY_NAME(FeedFirst)(st, sq, seq, r, c);
            rowStatus = (int8_t)s;
            if (s != CONEATT_OK) {
                flags = (uint8_t)(flags | CPY_FLAG_REJECTED);
                fail = s;
            }
        } else {
            const uint32_t diff = seq - sq->lastSequence;
            if (diff == 0u) {
                c->duplicates += 1u;
                flags = (uint8_t)(flags | CPY_FLAG_DUPLICATE);
            } else if (diff > 0x7FFFFFFFu) {
                c->outOfOrder += 1u;
                flags = (uint8_t)(flags | CPY_FLAG_OUT_OF_ORDER);
                sq->backwardRun += 1u;
                if (sq->backwardRun >= sq->resyncAfter) {
                    /* the source restarted its numbering: take the stream from here */
                    ConeattStatus s;
                    c->resyncs += 1u;
                    flags = (uint8_t)(flags | CPY_FLAG_RESYNC | CPY_FLAG_LARGE_GAP);
                    sq->haveLast = 0u;
                    s = CPY_NAME(FeedFirst)(st, sq, seq, r, c);
                    rowStatus = (int8_t)s;
                    if (s != CONEATT_OK) {
                        flags = (uint8_t)(flags | CPY_FLAG_REJECTED);
                        fail = s;
                    }
                }
            } else {
                const uint32_t gap = diff - 1u;
                ConeattStatus s;
                uint32_t fillOk = 1u;
                sq->backwardRun = 0u;
                if (gap > 0u) {
                    if (diff > sq->accountedAhead + 1u) {
                        c->lost += (uint64_t)(diff - 1u - sq->accountedAhead);
                    }
                    if (gap > sq->maxGapFill) {
                        c->largeGaps += 1u;
                        flags = (uint8_t)(flags | CPY_FLAG_LARGE_GAP);
                    } else {
                        CPY_REAL from[3];
                        const uint32_t intervals = gap + 1u;
                        uint32_t j;
                        from[0] = (CPY_REAL)sq->lastRates[0];
                        from[1] = (CPY_REAL)sq->lastRates[1];
                        from[2] = (CPY_REAL)sq->lastRates[2];
                        for (j = 1u; j <= gap; ++j) {
                            CPY_REAL fill[3];
                            const CPY_REAL t = (CPY_REAL)j / (CPY_REAL)intervals;
                            fill[0] = from[0] + (r[0] - from[0]) * t;
                            fill[1] = from[1] + (r[1] - from[1]) * t;
                            fill[2] = from[2] + (r[2] - from[2]) * t;
                            s = CPY_NAME(Feed)(st, fill, c);
                            if (s != CONEATT_OK) {
                                /* the rest of the gap and this sample stay missing */
                                sq->accountedAhead = seq - sq->lastSequence;
                                flags = (uint8_t)(flags | CPY_FLAG_FILL_FAILED);
                                fail = s;
                                fillOk = 0u;
                                break;
                            }
                            sq->lastSequence += 1u;
                            sq->lastRates[0] = (double)fill[0];
                            sq->lastRates[1] = (double)fill[1];
                            sq->lastRates[2] = (double)fill[2];
                            sq->accountedAhead =
                                (sq->accountedAhead > 0u) ? (sq->accountedAhead - 1u) : 0u;
                            c->filled += 1u;
                            flags = (uint8_t)(flags | CPY_FLAG_FILLED);
                        }
                    }
                }
                if (fillOk != 0u) {
                    s = CPY_NAME(Feed)(st, r, c);
                    rowStatus = (int8_t)s;
                    if (s == CONEATT_OK) {
                        CPY_NAME(Accept)(sq, seq, r);
                    } else {
                        /* missing: filled by the next gap fill */
                        sq->accountedAhead = seq - sq->lastSequence;
                        flags = (uint8_t)(flags | CPY_FLAG_REJECTED);
                        fail = s;
                    }
                }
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
