/*
 * app.c — the coneatt firmware step function, see app.h.
 */
#include "app.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

#define APP_GUARD            0x41505031u  /* "APP1" */
#define SLOT_ATTITUDE        0u
#define SLOT_STATUS          1u
#define MAX_GAP_FILL_LIMIT   100000u
#define MAX_COMMANDS_LIMIT   16u
#define PI_F                 3.14159265f
#define HALF_PI_F            1.57079633f
#define DEG_TO_RAD_F         0.0174532925f

const AppSettings appSettingsDefault = {
    1000u,                     /* sampleRateHz */
    100u,                      /* outputRateHz */
    100u,                      /* statusPeriodMs */
    CONEATT_CORRECTION_PAPER,  /* correction */
    0.0f,                      /* initialPrecessionRad */
    5.0f * DEG_TO_RAD_F,       /* initialNutationRad */
    0.0f,                      /* initialSpinRad */
    0.0f,                      /* referenceNutationRad: = initial */
    256u,                      /* maxGapFillSamples */
    16u,                       /* resyncAfterOutOfOrder */
    0u,                        /* canChannel */
    1000u,                     /* commandPollPeriodUs */
    4u                         /* maxCommandsPerPoll */
};

/* ---- small helpers ------------------------------------------------------------------------ */
static void Inc(uint32_t *counter)
{
    if (*counter < UINT32_MAX) {
        (*counter)++;
    }
}

static void Add(uint32_t *counter, uint32_t amount)
{
    *counter = (UINT32_MAX - *counter < amount) ? UINT32_MAX : (*counter + amount);
}

static uint32_t SatAdd(uint32_t a, uint32_t b)
{
    return (UINT32_MAX - a < b) ? UINT32_MAX : (a + b);
}

static bool OutputRateValid(uint16_t outputRateHz, uint32_t sampleRateHz)
{
    /* the attitude moves every second sample: at most fs/2 frames per second */
    return (outputRateHz == 0u) || (2u * (uint32_t)outputRateHz <= sampleRateHz);
}

static bool SettingsValid(const AppSettings *s)
{
    return (s->sampleRateHz >= 1u) && (s->sampleRateHz <= PROTOCOL_SAMPLE_RATE_MAX_HZ) &&
           OutputRateValid(s->outputRateHz, s->sampleRateHz) &&
           ((s->correction == CONEATT_CORRECTION_NONE) ||
            (s->correction == CONEATT_CORRECTION_PAPER)) &&
           isfinite(s->initialPrecessionRad) && isfinite(s->initialSpinRad) &&
           isfinite(s->initialNutationRad) && (s->initialNutationRad > 0.0f) &&
           (s->initialNutationRad < PI_F) && isfinite(s->referenceNutationRad) &&
           (s->referenceNutationRad >= 0.0f) && (s->referenceNutationRad < HALF_PI_F) &&
           (s->maxGapFillSamples <= MAX_GAP_FILL_LIMIT) && (s->resyncAfterOutOfOrder >= 1u) &&
           (s->canChannel < HAL_CAN_MAX_CHANNELS) && (s->maxCommandsPerPoll >= 1u) &&
           (s->maxCommandsPerPoll <= MAX_COMMANDS_LIMIT);
}

static ConeattSettings_f32 LibrarySettingsFor(const AppSettings *s, const ConeattCone_f32 *initial,
                                              ConeattCorrection mode)
{
    ConeattSettings_f32 ls = coneattSettingsDefault_f32;
    ls.sampleRateHz = (float)s->sampleRateHz;
    ls.initial = *initial;
    ls.correction = mode;
    ls.referenceNutationRad = (s->referenceNutationRad > 0.0f) ? s->referenceNutationRad
                                                               : s->initialNutationRad;
    return ls;
}

static ConeattCone_f32 InitialCone(const AppSettings *s)
{
    ConeattCone_f32 c;
    c.precession = s->initialPrecessionRad;
    c.nutation = s->initialNutationRad;
    c.spin = s->initialSpinRad;
    return c;
}

/* Initialises a library state for settings s; commits into app only on success. */
static bool StartLibrary(App *app, const AppSettings *s)
{
    ConeattCone_f32 initial = InitialCone(s);
    ConeattSettings_f32 ls = LibrarySettingsFor(s, &initial, s->correction);
    ConeattState_f32 fresh;
    if (ConeattInitialise_f32(&fresh, &ls) != CONEATT_OK) {
        Inc(&app->counters.libraryErrors);
        return false;
    }
    app->library = fresh;
    app->librarySettings = ls;
    app->settings = *s;
    app->haveLast = false;
    app->accountedAhead = 0u;
    app->backwardRun = 0u;
    app->samplesFed = 0u;
    app->precessionRevOffset = 0;
    app->spinRevOffset = 0;
    app->sampleIndexOffset = 0u;
    app->haveAttitudeIndex = false;
    app->lastAttitudeIndex = 0u;
    app->modeChangePending = false;
    app->publishCount = 0u;
    app->flagsSincePublish = 0u;
    app->substitutedSincePublish = 0u;
    app->timeBaseBroken = false;
    app->libraryFault = false;
    return true;
}

/* ---- sending -------------------------------------------------------------------------------- */
static void CountSent(App *app, uint32_t slot)
{
    if (slot == SLOT_ATTITUDE) {
        Inc(&app->counters.attitudeFrames);
    } else {
        Inc(&app->counters.statusFrames);
    }
}

static void SendSlot(App *app, uint32_t slot, const HalCanFrame *frame)
{
    HalCanStatus status;
    if (app->pendingValid[slot]) {
        Inc(&app->counters.txDropped);   /* the queued older frame is superseded */
        app->pendingValid[slot] = false;
    }
    status = HalCanSend(app->settings.canChannel, frame);
    if (status == HAL_CAN_OK) {
        app->lastSent[slot] = *frame;
        CountSent(app, slot);
        return;
    }
    Inc(&app->counters.txErrors);
    if (status == HAL_CAN_BUSY) {
        app->pending[slot] = *frame;     /* retried on the next step */
        app->pendingValid[slot] = true;
    }
}

static void RetryPending(App *app)
{
    uint32_t slot;
    for (slot = 0u; slot < APP_TX_SLOTS; ++slot) {
        HalCanStatus status;
        if (!app->pendingValid[slot]) {
            continue;
        }
        status = HalCanSend(app->settings.canChannel, &app->pending[slot]);
        if (status == HAL_CAN_OK) {
            app->lastSent[slot] = app->pending[slot];
            app->pendingValid[slot] = false;
            Inc(&app->counters.txRetries);
            CountSent(app, slot);
        } else if (status != HAL_CAN_BUSY) {
            Inc(&app->counters.txErrors);
            app->pendingValid[slot] = false;
        } else {
            /* still busy: keep it, already counted once */
        }
    }
}

/* ---- attitude ---------------------------------------------------------------------------- */
static ProtocolHealth Health(const App *app)
{
    if (!app->haveLast && (app->samplesFed == 0u)) {
        return PROTOCOL_HEALTH_WAITING;
    }
    if (app->timeBaseBroken || app->libraryFault) {
        return PROTOCOL_HEALTH_FAULT;
    }
    if (app->eventsSinceStatus) {
        return PROTOCOL_HEALTH_DEGRADED;
    }
    return PROTOCOL_HEALTH_OK;
}

static bool AngleWithOffset(const ConeattAngle_f32 *angle, int32_t revOffset, int64_t *value)
{
    int64_t revs = (int64_t)angle->revolutions + (int64_t)revOffset;
    if ((revs > INT32_MAX) || (revs < INT32_MIN)) {
        return false;
    }
    return ProtocolAngle64FromParts((int32_t)revs, angle->angle, angle->angleLow, value) ==
           PROTOCOL_OK;
}

AppStatus AppGetAttitude(const App *app, ProtocolAttitude *attitude)
{
    ConeattAttitude_f32 att;
    ProtocolAttitude out;
    if ((app == NULL) || (attitude == NULL)) {
        return APP_ERR_NULL_POINTER;
    }
    if (app->guard != APP_GUARD) {
        return APP_ERR_NOT_INITIALISED;
    }
    if (ConeattGetAttitude_f32(&app->library, &att) != CONEATT_OK) {
        return APP_ERR_NOT_INITIALISED;
    }
    (void)memset(&out, 0, sizeof(out));
    out.correctionMode = (uint8_t)app->librarySettings.correction;
    out.sampleIndex = app->sampleIndexOffset + att.sampleIndex;
    if (!AngleWithOffset(&att.precession, app->precessionRevOffset, &out.precession) ||
        !AngleWithOffset(&att.spin, app->spinRevOffset, &out.spin) ||
        (ProtocolAngle32FromRadF(att.nutation, &out.nutation) != PROTOCOL_OK)) {
        return APP_ERR_SETTINGS;
    }
    out.health = (uint8_t)Health(app);
    out.flags = app->flagsSincePublish;
    if (!app->timeBaseBroken && !app->libraryFault) {
        out.flags = (uint8_t)(out.flags | PROTOCOL_ATT_VALID);
    }
    out.substitutedSamples = app->substitutedSincePublish;
    *attitude = out;
    return APP_RUNNING;
}

static void PublishAttitude(App *app, bool final)
{
    ProtocolAttitude att;
    HalCanFrame frame;
    if (AppGetAttitude(app, &att) != APP_RUNNING) {
        Inc(&app->counters.libraryErrors);
        return;
    }
    if (final) {
        att.flags = (uint8_t)(att.flags | PROTOCOL_ATT_FINAL);
    }
    if (ProtocolEncodeAttitude(&app->tx, &att, &frame) != PROTOCOL_OK) {
        Inc(&app->counters.txErrors);
        return;
    }
    SendSlot(app, SLOT_ATTITUDE, &frame);
    app->flagsSincePublish = 0u;
    app->substitutedSincePublish = 0u;
}

static void SendStatus(App *app)
{
    ProtocolStatusFrame st;
    HalGyroDiagnostics gyro;
    HalCanBusStatus bus;
    HalCanFrame frame;
    uint64_t uptimeMs = (app->nowUs >= app->startUs) ? (app->nowUs - app->startUs) / 1000u : 0u;
    const AppCounters *c = &app->counters;

    (void)memset(&gyro, 0, sizeof(gyro));
    (void)memset(&bus, 0, sizeof(bus));
    if (HalGyroGetDiagnostics(&gyro) != HAL_GYRO_OK) {
        Inc(&app->counters.gyroErrors);
        (void)memset(&gyro, 0, sizeof(gyro));
    }
    if (HalCanGetBusStatus(app->settings.canChannel, &bus) != HAL_CAN_OK) {
        Inc(&app->counters.rxErrors);
        (void)memset(&bus, 0, sizeof(bus));
    }
    (void)memset(&st, 0, sizeof(st));
    st.health = (uint8_t)Health(app);
    st.uptimeMs = (uptimeMs > UINT32_MAX) ? UINT32_MAX : (uint32_t)uptimeMs;
    st.samplesProcessed = c->samplesProcessed;
    st.crcErrors = SatAdd(c->crcErrors, gyro.integrityErrors);
    st.frameErrors = SatAdd(c->frameErrors, gyro.lengthErrors);
    st.counterErrors = SatAdd(c->counterErrors, gyro.counterErrors);
    st.lostSamples = c->lostSamples;
    st.duplicateSamples = c->duplicateSamples;
    st.outOfOrderSamples = c->outOfOrderSamples;
    st.saturations = c->saturations;
    st.gyroFaults = SatAdd(c->gyroFaults, c->gyroErrors);
    st.busErrors = SatAdd(SatAdd(SatAdd(bus.errorReports, bus.rxOverflowDrops),
                                 SatAdd(bus.busOffEvents, gyro.overruns)), c->rxErrors);
    st.rejectedCommands = SatAdd(c->commandsRejected, c->commandsFailed);
    st.libraryErrors = c->libraryErrors;
    st.txErrors = c->txErrors;
    st.lastCommand = app->lastCommand;
    st.lastCommandResult = app->lastCommandResult;
    st.busState = (uint8_t)((unsigned)bus.state & 3u);
    st.correctionMode = (uint8_t)app->librarySettings.correction;
    st.protocolVersion = (uint8_t)PROTOCOL_VERSION;
    st.txErrorCounter = bus.txErrorCounter;
    st.rxErrorCounter = bus.rxErrorCounter;
    if (ProtocolEncodeStatus(&app->tx, &st, &frame) != PROTOCOL_OK) {
        Inc(&app->counters.txErrors);
        return;
    }
    SendSlot(app, SLOT_STATUS, &frame);
    app->lastStatusUs = app->nowUs;
    app->eventsSinceStatus = false;
    app->statusRequested = false;
}

/* ---- feeding the library ------------------------------------------------------------------ */

/* Re-initialises the library at its current attitude with the pending correction mode, then
 * re-feeds the sample the attitude belongs to as the new state's first sample. Called when the
 * state holds exactly one sample (an RK4 step boundary). */
static void ApplyModeChange(App *app, const ConeattAttitude_f32 *att, const ConeattVector3_f32 *rates)
{
    ConeattCone_f32 initial;
    ConeattSettings_f32 ls;
    ConeattState_f32 fresh;
    AppSettings s = app->settings;
    int64_t precRevs = (int64_t)app->precessionRevOffset + att->precession.revolutions;
    int64_t spinRevs = (int64_t)app->spinRevOffset + att->spin.revolutions;

    app->modeChangePending = false;
    initial.precession = att->precession.angle + att->precession.angleLow;
    initial.nutation = att->nutation;
    initial.spin = att->spin.angle + att->spin.angleLow;
    s.correction = app->pendingMode;
    ls = LibrarySettingsFor(&s, &initial, app->pendingMode);
    if ((precRevs > INT32_MAX) || (precRevs < INT32_MIN) || (spinRevs > INT32_MAX) ||
        (spinRevs < INT32_MIN) || (ConeattInitialise_f32(&fresh, &ls) != CONEATT_OK) ||
        (ConeattUpdate_f32(&fresh, rates) != CONEATT_OK)) {
        Inc(&app->counters.libraryErrors);
        Inc(&app->counters.commandsFailed);
        app->lastCommand = (uint8_t)PROTOCOL_CMD_SET_CORRECTION;
        app->lastCommandResult = (uint8_t)PROTOCOL_CMD_RESULT_FAILED;
        app->statusRequested = true;
        return;
    }
    app->library = fresh;
    app->librarySettings = ls;
    app->settings.correction = app->pendingMode;
    app->precessionRevOffset = (int32_t)precRevs;
    app->spinRevOffset = (int32_t)spinRevs;
    app->sampleIndexOffset += att->sampleIndex;
    app->samplesFed = 1u;
    app->lastAttitudeIndex = 0u;
}

static bool PublishDue(App *app, uint32_t index)
{
    uint64_t rate = app->settings.outputRateHz;
    if (rate == 0u) {
        return true;
    }
    if ((uint64_t)index * rate >= app->publishCount * (uint64_t)app->settings.sampleRateHz) {
        app->publishCount = ((uint64_t)index * rate) / app->settings.sampleRateHz + 1u;
        return true;
    }
    return false;
}

static void AfterFeed(App *app, const ConeattVector3_f32 *rates)
{
    ConeattAttitude_f32 att;
    bool isNew;
    if (ConeattGetAttitude_f32(&app->library, &att) != CONEATT_OK) {
        Inc(&app->counters.libraryErrors);
        app->libraryFault = true;
        return;
    }
    isNew = !app->haveAttitudeIndex || (att.sampleIndex != app->lastAttitudeIndex);
    if (!isNew) {
        return;
    }
    if (app->haveAttitudeIndex) {
        Inc(&app->counters.attitudeUpdates);
    }
    app->haveAttitudeIndex = true;
    app->lastAttitudeIndex = att.sampleIndex;
    /* an odd number of samples fed: the state holds just sample k, an RK4 step boundary */
    if (app->modeChangePending && ((app->samplesFed & 1u) == 1u)) {
        ApplyModeChange(app, &att, rates);
    }
    if (PublishDue(app, app->sampleIndexOffset + app->lastAttitudeIndex)) {
        PublishAttitude(app, false);
    }
}

static bool Feed(App *app, const ConeattVector3_f32 *rates)
{
    ConeattStatus status = ConeattUpdate_f32(&app->library, rates);
    if (status != CONEATT_OK) {
        Inc(&app->counters.libraryErrors);
        app->flagsSincePublish = (uint8_t)(app->flagsSincePublish | PROTOCOL_ATT_LIBRARY_ERROR);
        app->eventsSinceStatus = true;
        if ((status == CONEATT_ERR_SINGULAR_NUTATION) || (status == CONEATT_ERR_NOT_INITIALISED)) {
            app->libraryFault = true;
        }
        return false;
    }
    app->libraryFault = false;
    Inc(&app->counters.samplesProcessed);
    app->samplesFed++;
    AfterFeed(app, rates);
    return true;
}

static void NoteEvent(App *app, uint8_t attitudeFlag)
{
    app->eventsSinceStatus = true;
    app->flagsSincePublish = (uint8_t)(app->flagsSincePublish | attitudeFlag);
}

/* Samples at offsets accountedAhead+1 .. upTo-1 after lastSequence are newly known lost. */
static void CountLost(App *app, uint32_t upTo)
{
    if (upTo > app->accountedAhead + 1u) {
        Add(&app->counters.lostSamples, upTo - 1u - app->accountedAhead);
        app->eventsSinceStatus = true;
    }
}

static void FeedFirst(App *app, uint32_t sequence, const ConeattVector3_f32 *rates)
{
    if (Feed(app, rates)) {
        app->haveLast = true;
        app->lastSequence = sequence;
        app->lastRates = *rates;
        app->accountedAhead = 0u;
        app->backwardRun = 0u;
    }
}

static void ProcessSample(App *app, HalGyroStatus status, const HalGyroSample *sample)
{
    ConeattVector3_f32 rates;
    uint32_t diff;
    uint32_t gap;

    Inc(&app->counters.samplesReceived);
    if (status == HAL_GYRO_SATURATED) {
        Inc(&app->counters.saturations);
        NoteEvent(app, PROTOCOL_ATT_SATURATED);
    }
    diff = sample->sequence - app->lastSequence;
    if (status == HAL_GYRO_FAULT) {
        Inc(&app->counters.gyroFaults);
        NoteEvent(app, 0u);
        if (app->haveLast && (diff >= 1u) && (diff <= 0x7FFFFFFFu)) {
            CountLost(app, diff);
            if (diff > app->accountedAhead) {
                app->accountedAhead = diff;    /* will be filled like a lost sample */
            }
        }
        return;
    }
    rates.x = sample->xRadps;
    rates.y = sample->yRadps;
    rates.z = sample->zRadps;
    if (!app->haveLast) {
        FeedFirst(app, sample->sequence, &rates);
        return;
    }
    if (diff == 0u) {
        Inc(&app->counters.duplicateSamples);
        NoteEvent(app, 0u);
        return;
    }
    if (diff > 0x7FFFFFFFu) {
        Inc(&app->counters.outOfOrderSamples);
        NoteEvent(app, 0u);
        app->backwardRun++;
        if (app->backwardRun >= app->settings.resyncAfterOutOfOrder) {
            /* the source restarted its numbering: take the stream from here, time base lost */
            Inc(&app->counters.sequenceResyncs);
            NoteEvent(app, PROTOCOL_ATT_LARGE_GAP);
            app->timeBaseBroken = true;
            app->haveLast = false;
            FeedFirst(app, sample->sequence, &rates);
        }
        return;
    }
    app->backwardRun = 0u;
    gap = diff - 1u;
    if (gap > 0u) {
        CountLost(app, diff);
        if (gap > app->settings.maxGapFillSamples) {
            Inc(&app->counters.largeGaps);
            NoteEvent(app, PROTOCOL_ATT_LARGE_GAP);
            app->timeBaseBroken = true;
        } else {
            ConeattVector3_f32 from = app->lastRates;
            const uint32_t intervals = gap + 1u;
            uint32_t j;
            for (j = 1u; j <= gap; ++j) {
                ConeattVector3_f32 fill;
                float t = (float)j / (float)intervals;
                fill.x = from.x + (rates.x - from.x) * t;
                fill.y = from.y + (rates.y - from.y) * t;
                fill.z = from.z + (rates.z - from.z) * t;
                if (!Feed(app, &fill)) {
                    /* the rest of the gap and this sample stay missing (already counted) */
                    app->accountedAhead = sample->sequence - app->lastSequence;
                    return;
                }
                app->lastSequence++;
                app->lastRates = fill;
                app->accountedAhead = (app->accountedAhead > 0u) ? app->accountedAhead - 1u : 0u;
                Inc(&app->counters.substitutedSamples);
                if (app->substitutedSincePublish < UINT16_MAX) {
                    app->substitutedSincePublish++;
                }
                NoteEvent(app, PROTOCOL_ATT_GAP_FILLED);
            }
        }
    }
    if (Feed(app, &rates)) {
        app->lastSequence = sample->sequence;
        app->lastRates = rates;
        app->accountedAhead = 0u;
    } else {
        /* rejected (non-finite, out of range): missing, filled by the next gap fill */
        app->accountedAhead = sample->sequence - app->lastSequence;
    }
}

/* ---- commands ------------------------------------------------------------------------------ */
static void CommandResult(App *app, uint8_t code, ProtocolCommandResult result)
{
    app->lastCommand = (code <= (uint8_t)PROTOCOL_CMD_CONFIGURE) ? code : 0u;
    app->lastCommandResult = (uint8_t)result;
    app->statusRequested = true;
    if (result == PROTOCOL_CMD_RESULT_ACCEPTED) {
        Inc(&app->counters.commandsAccepted);
    } else if (result == PROTOCOL_CMD_RESULT_FAILED) {
        Inc(&app->counters.commandsFailed);
    } else {
        Inc(&app->counters.commandsRejected);
    }
}

static ProtocolCommandResult ExecuteCommand(App *app, const ProtocolCommand *cmd)
{
    AppSettings s = app->settings;
    float a = 0.0f;
    float b = 0.0f;
    float c = 0.0f;

    switch (cmd->code) {
    case PROTOCOL_CMD_RESET:
        if ((ProtocolRadFFromAngle32(cmd->initialPrecession, &a) != PROTOCOL_OK) ||
            (ProtocolRadFFromAngle32(cmd->initialNutation, &b) != PROTOCOL_OK) ||
            (ProtocolRadFFromAngle32(cmd->initialSpin, &c) != PROTOCOL_OK)) {
            return PROTOCOL_CMD_RESULT_REJECTED_RANGE;
        }
        s.initialPrecessionRad = a;
        s.initialNutationRad = b;
        s.initialSpinRad = c;
        if (!SettingsValid(&s)) {
            return PROTOCOL_CMD_RESULT_REJECTED_RANGE;
        }
        return StartLibrary(app, &s) ? PROTOCOL_CMD_RESULT_ACCEPTED : PROTOCOL_CMD_RESULT_FAILED;
    case PROTOCOL_CMD_SET_CORRECTION:
        if (cmd->correctionMode > 1u) {
            return PROTOCOL_CMD_RESULT_REJECTED_RANGE;
        }
        if (app->samplesFed == 0u) {
            s.correction = (ConeattCorrection)cmd->correctionMode;
            return StartLibrary(app, &s) ? PROTOCOL_CMD_RESULT_ACCEPTED
                                         : PROTOCOL_CMD_RESULT_FAILED;
        }
        app->pendingMode = (ConeattCorrection)cmd->correctionMode;
        app->modeChangePending = (app->pendingMode != app->librarySettings.correction);
        return PROTOCOL_CMD_RESULT_ACCEPTED;
    case PROTOCOL_CMD_SET_OUTPUT_RATE:
        if (!OutputRateValid(cmd->outputRateHz, app->settings.sampleRateHz)) {
            return PROTOCOL_CMD_RESULT_REJECTED_RANGE;
        }
        app->settings.outputRateHz = cmd->outputRateHz;
        /* the next frame is due one output period after the current attitude (or at once if
         * there is none yet) */
        app->publishCount = app->haveAttitudeIndex
            ? ((uint64_t)(app->sampleIndexOffset + app->lastAttitudeIndex) * cmd->outputRateHz) /
                  app->settings.sampleRateHz + 1u
            : 0u;
        return PROTOCOL_CMD_RESULT_ACCEPTED;
    case PROTOCOL_CMD_REQUEST_STATUS:
        return PROTOCOL_CMD_RESULT_ACCEPTED;
    case PROTOCOL_CMD_CONFIGURE:
        s.sampleRateHz = cmd->sampleRateHz;
        if (ProtocolRadFFromAngle32(cmd->referenceNutation, &a) != PROTOCOL_OK) {
            return PROTOCOL_CMD_RESULT_REJECTED_RANGE;
        }
        s.referenceNutationRad = a;
        s.outputRateHz = cmd->outputRateHz;
        s.correction = (cmd->correctionMode == 0u) ? CONEATT_CORRECTION_NONE
                                                    : CONEATT_CORRECTION_PAPER;
        if ((cmd->correctionMode > 1u) || !SettingsValid(&s)) {
            return PROTOCOL_CMD_RESULT_REJECTED_RANGE;
        }
        return StartLibrary(app, &s) ? PROTOCOL_CMD_RESULT_ACCEPTED : PROTOCOL_CMD_RESULT_FAILED;
    default:
        return PROTOCOL_CMD_RESULT_REJECTED_RANGE;
    }
}

/* A decode error on the command channel: counted by kind. */
static void CountFrameError(App *app, ProtocolStatus status)
{
    if (status == PROTOCOL_ERR_CRC) {
        Inc(&app->counters.crcErrors);
    } else if (status != PROTOCOL_ERR_RANGE) {
        Inc(&app->counters.frameErrors);
    } else {
        /* RANGE: the frame was intact; the caller reports the value as out of range */
    }
}

static void HandleCommandFrame(App *app, const HalCanFrame *frame)
{
    ProtocolMessage message;
    ProtocolCounterCheck verdict;
    ProtocolStatus status;

    message.counter = E2E_P05_CHECK_ERROR;     /* written by the decode on success only */
    status = ProtocolDecode(&app->rx, frame,
                            PROTOCOL_KIND_BIT(PROTOCOL_FRAME_COMMAND) |
                            PROTOCOL_KIND_BIT(PROTOCOL_FRAME_END_OF_RUN), &message);
    verdict = message.counter;

    if ((status == PROTOCOL_ERR_UNKNOWN_ID) || (status == PROTOCOL_ERR_WRONG_KIND)) {
        Inc(&app->counters.frameErrors);       /* not a coneatt frame, or one that is not for us */
        return;
    }
    if (message.kind == PROTOCOL_FRAME_COMMAND) {
        if (status == PROTOCOL_ERR_RANGE) {
            CommandResult(app, frame->data[3], PROTOCOL_CMD_RESULT_REJECTED_RANGE);
            return;
        }
        if (status != PROTOCOL_OK) {
            CountFrameError(app, status);
            CommandResult(app, 0u, PROTOCOL_CMD_RESULT_REJECTED_FRAME);
            return;
        }
        if ((verdict == E2E_P05_CHECK_REPEATED) || (verdict == E2E_P05_CHECK_WRONG_SEQUENCE)) {
            Inc(&app->counters.counterErrors);
            CommandResult(app, message.payload.command.code, PROTOCOL_CMD_RESULT_REJECTED_COUNTER);
            return;
        }
        if (verdict == E2E_P05_CHECK_OK_SOME_LOST) {
            Inc(&app->counters.counterErrors); /* a command frame was lost; this one is fine */
        }
        CommandResult(app, message.payload.command.code,
                      ExecuteCommand(app, &message.payload.command));
    } else {                                   /* PROTOCOL_FRAME_END_OF_RUN */
        if (status != PROTOCOL_OK) {
            CountFrameError(app, status);
            if (status == PROTOCOL_ERR_RANGE) {
                Inc(&app->counters.frameErrors);
            }
            return;
        }
        if ((verdict == E2E_P05_CHECK_REPEATED) || (verdict == E2E_P05_CHECK_WRONG_SEQUENCE)) {
            Inc(&app->counters.counterErrors);
            return;
        }
        app->endRequested = true;
        app->endSamplesSent = message.payload.endOfRun.samplesSent;
    }
}

static void PollCommands(App *app)
{
    uint32_t i;
    app->lastCommandPollUs = app->nowUs;
    app->polledOnce = true;
    for (i = 0u; i < app->settings.maxCommandsPerPoll; ++i) {
        HalCanFrame frame;
        HalCanStatus status = HalCanReceive(app->settings.canChannel, &frame, 0u);
        if (status == HAL_CAN_NO_DATA) {
            break;
        }
        if (status != HAL_CAN_OK) {
            Inc(&app->counters.rxErrors);
            break;
        }
        HandleCommandFrame(app, &frame);
    }
}

/* ---- end of run --------------------------------------------------------------------------- */
static void FinishRun(App *app)
{
    if (app->endRequested) {
        /* samples the source sent after the last one we saw never arrived */
        uint32_t expected = app->haveLast ? app->lastSequence + 1u : 0u;
        uint32_t tail = app->endSamplesSent - expected;
        if (((app->haveLast) || (app->samplesFed == 0u)) && (tail <= 0x7FFFFFFFu) && (tail > 0u)) {
            uint32_t counted = (app->accountedAhead < tail) ? app->accountedAhead : tail;
            Add(&app->counters.lostSamples, tail - counted);
        }
    }
    PublishAttitude(app, true);
    SendStatus(app);
    app->finished = true;
}

/* ---- public ------------------------------------------------------------------------------ */
AppStatus AppInit(App *app, const AppSettings *settings, uint64_t nowUs)
{
    if ((app == NULL) || (settings == NULL)) {
        return APP_ERR_NULL_POINTER;
    }
    if (!SettingsValid(settings)) {
        return APP_ERR_SETTINGS;
    }
    (void)memset(app, 0, sizeof(*app));
    if ((ProtocolTxInit(&app->tx) != PROTOCOL_OK) || (ProtocolRxInit(&app->rx) != PROTOCOL_OK)) {
        return APP_ERR_SETTINGS;
    }
    if (!StartLibrary(app, settings)) {
        return APP_ERR_SETTINGS;
    }
    app->nowUs = nowUs;
    app->startUs = nowUs;
    app->lastStatusUs = nowUs;
    app->lastCommandPollUs = nowUs;
    app->guard = APP_GUARD;
    return APP_RUNNING;
}

AppStatus AppStep(App *app, uint64_t nowUs, uint32_t gyroTimeoutMs)
{
    HalGyroSample sample;
    HalGyroStatus gyro;

    if (app == NULL) {
        return APP_ERR_NULL_POINTER;
    }
    if (app->guard != APP_GUARD) {
        return APP_ERR_NOT_INITIALISED;
    }
    if (app->finished) {
        return APP_FINISHED;
    }
    app->nowUs = nowUs;
    RetryPending(app);
    if (!app->polledOnce || (nowUs - app->lastCommandPollUs >= app->settings.commandPollPeriodUs)) {
        PollCommands(app);
    }
    (void)memset(&sample, 0, sizeof(sample));
    gyro = HalGyroRead(&sample, app->endRequested ? 0u : gyroTimeoutMs);
    switch (gyro) {
    case HAL_GYRO_OK:
    case HAL_GYRO_SATURATED:
    case HAL_GYRO_FAULT:
        ProcessSample(app, gyro, &sample);
        break;
    case HAL_GYRO_NO_DATA:
        if (app->endRequested) {
            FinishRun(app);
            return APP_FINISHED;
        }
        if (app->polledOnce && (app->lastCommandPollUs != nowUs)) {
            PollCommands(app);             /* idle: look for commands now */
        }
        break;
    default:
        Inc(&app->counters.gyroErrors);
        app->eventsSinceStatus = true;
        break;
    }
    if (app->statusRequested ||
        ((app->settings.statusPeriodMs > 0u) &&
         (nowUs - app->lastStatusUs >= (uint64_t)app->settings.statusPeriodMs * 1000u))) {
        SendStatus(app);
    }
    return APP_RUNNING;
}

AppStatus AppFinish(App *app, uint64_t nowUs)
{
    if (app == NULL) {
        return APP_ERR_NULL_POINTER;
    }
    if (app->guard != APP_GUARD) {
        return APP_ERR_NOT_INITIALISED;
    }
    if (!app->finished) {
        app->nowUs = nowUs;
        FinishRun(app);
    }
    return APP_FINISHED;
}

AppStatus AppGetCounters(const App *app, AppCounters *counters)
{
    if ((app == NULL) || (counters == NULL)) {
        return APP_ERR_NULL_POINTER;
    }
    if (app->guard != APP_GUARD) {
        return APP_ERR_NOT_INITIALISED;
    }
    *counters = app->counters;
    return APP_RUNNING;
}
