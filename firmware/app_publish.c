/*
 * app_publish.c — what the firmware sends: the attitude and status frames, their send queue (one
 * slot per kind, retried on the next step) and the output-rate schedule. See app.h.
 */
#include <math.h>
#include <stddef.h>
#include <string.h>

#include "app.h"
#include "app_internal.h"

/* ---- sending -------------------------------------------------------------------------------- */
static void CountSent(App *app, uint32_t slot)
{
    if (slot == APP_SLOT_ATTITUDE) {
        AppInc(&app->counters.attitudeFrames);
    } else if (slot == APP_SLOT_ROBUST) {
        AppInc(&app->counters.robustFrames);
    } else {
        AppInc(&app->counters.statusFrames);
    }
}

static void SendSlot(App *app, uint32_t slot, const HalCanFrame *frame)
{
    HalCanStatus status;
    if (app->pendingValid[slot]) {
        AppInc(&app->counters.txDropped); /* the queued older frame is superseded */
        app->pendingValid[slot] = false;
    }
    status = HalCanSend(app->settings.canChannel, frame);
    if (status == HAL_CAN_OK) {
        app->lastSent[slot] = *frame;
        CountSent(app, slot);
        return;
    }
    AppInc(&app->counters.txErrors);
    if (status == HAL_CAN_BUSY) {
        app->pending[slot] = *frame; /* retried on the next step */
        app->pendingValid[slot] = true;
    }
}

void AppRetryPending(App *app)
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
            AppInc(&app->counters.txRetries);
            CountSent(app, slot);
        } else if (status != HAL_CAN_BUSY) {
            AppInc(&app->counters.txErrors);
            app->pendingValid[slot] = false;
        } else {
            /* still busy: keep it, already counted once */
        }
    }
}

/* ---- attitude ---------------------------------------------------------------------------- */
ProtocolHealth AppHealth(const App *app)
{
    if (!app->sequencer.haveLast && (app->samplesFed == 0u)) {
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

static bool Angle64(const ConeattAngle_f32 *angle, int64_t *value)
{
    return ProtocolAngle64FromParts(angle->revolutions, angle->angle, angle->angleLow, value) ==
           PROTOCOL_OK;
}

/* The mode of the library's step in progress (ConeattSetCorrection switches at step boundaries). */
static uint8_t CurrentMode(const App *app)
{
    ConeattCorrection current = app->settings.correction;
    ConeattCorrection next = app->settings.correction;
    if (ConeattGetCorrection_f32(&app->library, &current, &next) != CONEATT_OK) {
        return (uint8_t)app->settings.correction;
    }
    return (uint8_t)current;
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
    out.correctionMode = CurrentMode(app);
    out.sampleIndex = att.sampleIndex;
    if (!Angle64(&att.precession, &out.precession) || !Angle64(&att.spin, &out.spin) ||
        (ProtocolAngle32FromRadF(att.nutation, &out.nutation) != PROTOCOL_OK)) {
        return APP_ERR_SETTINGS;
    }
    out.health = (uint8_t)AppHealth(app);
    out.flags = app->flagsSincePublish;
    if (!app->timeBaseBroken && !app->libraryFault) {
        out.flags = (uint8_t)(out.flags | PROTOCOL_ATT_VALID);
    }
    out.substitutedSamples = app->substitutedSincePublish;
    *attitude = out;
    return APP_OK;
}

void AppPublishAttitude(App *app, bool final)
{
    ProtocolAttitude att;
    HalCanFrame frame;
    if (AppGetAttitude(app, &att) != APP_OK) {
        AppInc(&app->counters.libraryErrors);
        return;
    }
    if (final) {
        att.flags = (uint8_t)(att.flags | PROTOCOL_ATT_FINAL);
    }
    if (ProtocolEncodeAttitude(&app->tx, &att, &frame) != PROTOCOL_OK) {
        AppInc(&app->counters.txErrors);
        return;
    }
    SendSlot(app, APP_SLOT_ATTITUDE, &frame);
    app->flagsSincePublish = 0u;
    app->substitutedSincePublish = 0u;
}

/* The robust estimator's read-out as a RobustStatus frame (fields saturated at their range). */
static bool RobustFrame(const App *app, ProtocolRobustStatus *out)
{
    ConeattRobustEstimate_f32 e;
    ConeattAttitude_f32 att;
    (void)memset(out, 0, sizeof(*out));
    if ((ConeattGetRobustEstimate_f32(&app->library, &e) != CONEATT_OK) ||
        (ConeattGetAttitude_f32(&app->library, &att) != CONEATT_OK)) {
        return false;
    }
    out->gate = (uint8_t)((unsigned)e.gate & 3u);
    out->source = (uint8_t)((unsigned)e.source & 3u);
    out->sampleIndex = att.sampleIndex;
    /* a value out of a field's range is sent saturated (the codec's RANGE result is that) */
    (void)ProtocolScaledCountsFromF(e.kApplied, PROTOCOL_ROBUST_K_COUNTS, &out->kApplied);
    (void)ProtocolSigmaCountsFromF((e.kVariance >= 0.0f) ? sqrtf(e.kVariance) : -1.0f,
                                   PROTOCOL_ROBUST_K_COUNTS, &out->kSigma);
    (void)ProtocolScaledCountsFromF(e.kStatic, PROTOCOL_ROBUST_K_COUNTS, &out->kStatic);
    (void)ProtocolSigmaCountsFromF(e.kStaticSigma, PROTOCOL_ROBUST_K_COUNTS, &out->kStaticSigma);
    (void)ProtocolScaledCountsFromF(e.kCentre, PROTOCOL_ROBUST_K_COUNTS, &out->kCentre);
    (void)ProtocolScaledCountsFromF(e.centreResidK, PROTOCOL_ROBUST_K_COUNTS, &out->centreResidK);
    out->blocksCommitted = e.blocksCommitted;
    out->centreEstimates = e.centreEstimates;
    (void)ProtocolScaledCountsFromF(e.radialOffsetY, PROTOCOL_ROBUST_OFFSET_COUNTS,
                                    &out->radialOffsetY);
    (void)ProtocolScaledCountsFromF(e.radialOffsetZ, PROTOCOL_ROBUST_OFFSET_COUNTS,
                                    &out->radialOffsetZ);
    return true;
}

static void SendRobust(App *app)
{
    ProtocolRobustStatus r;
    HalCanFrame frame;
    if (!RobustFrame(app, &r)) {
        AppInc(&app->counters.libraryErrors);
        return;
    }
    if (ProtocolEncodeRobust(&app->tx, &r, &frame) != PROTOCOL_OK) {
        AppInc(&app->counters.txErrors);
        return;
    }
    SendSlot(app, APP_SLOT_ROBUST, &frame);
}

void AppSendStatus(App *app)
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
        AppInc(&app->counters.gyroErrors);
        (void)memset(&gyro, 0, sizeof(gyro));
    }
    if (HalCanGetBusStatus(app->settings.canChannel, &bus) != HAL_CAN_OK) {
        AppInc(&app->counters.rxErrors);
        (void)memset(&bus, 0, sizeof(bus));
    }
    (void)memset(&st, 0, sizeof(st));
    st.health = (uint8_t)AppHealth(app);
    st.uptimeMs = (uptimeMs > UINT32_MAX) ? UINT32_MAX : (uint32_t)uptimeMs;
    st.samplesProcessed = c->samplesProcessed;
    st.crcErrors = AppSatAdd(c->crcErrors, gyro.integrityErrors);
    st.frameErrors = AppSatAdd(c->frameErrors, gyro.lengthErrors);
    st.counterErrors = AppSatAdd(c->counterErrors, gyro.counterErrors);
    st.lostSamples = c->lostSamples;
    st.duplicateSamples = c->duplicateSamples;
    st.outOfOrderSamples = c->outOfOrderSamples;
    st.saturations = c->saturations;
    st.gyroFaults = AppSatAdd(c->gyroFaults, c->gyroErrors);
    /* bus errors incl. bus-off recoveries and error frames that were not our controller's own
     * (spoofed: ignored for the state, counted here so they are seen) */
    st.busErrors = AppSatAdd(AppSatAdd(AppSatAdd(AppSatAdd(bus.errorReports, bus.rxOverflowDrops),
                                                 AppSatAdd(bus.busOffEvents, gyro.overruns)),
                                       c->rxErrors),
                             AppSatAdd(bus.busOffRecoveries, bus.ignoredErrorFrames));
    st.rejectedCommands = AppSatAdd(c->commandsRejected, c->commandsFailed);
    st.libraryErrors = c->libraryErrors;
    st.txErrors = c->txErrors;
    st.lastCommand = app->lastCommand;
    st.lastCommandResult = app->lastCommandResult;
    st.busState = (uint8_t)((unsigned)bus.state & 3u);
    st.correctionMode = CurrentMode(app);
    st.protocolVersion = (uint8_t)PROTOCOL_VERSION;
    st.txErrorCounter = bus.txErrorCounter;
    st.rxErrorCounter = bus.rxErrorCounter;
    if (ProtocolEncodeStatus(&app->tx, &st, &frame) != PROTOCOL_OK) {
        AppInc(&app->counters.txErrors);
        return;
    }
    SendSlot(app, APP_SLOT_STATUS, &frame);
    if (st.correctionMode == (uint8_t)CONEATT_CORRECTION_ROBUST) {
        SendRobust(app);
    }
    app->lastStatusUs = app->nowUs;
    app->eventsSinceStatus = false;
    app->statusRequested = false;
    app->answerDeferred = false; /* this Status reports the last result too */
}

/* ---- the output rate ---------------------------------------------------------------------- */

/* True when the attitude of sample `index` is due at the configured output rate. */
bool AppPublishDue(App *app, uint32_t index)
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
