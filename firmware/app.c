/*
 * app.c — the coneatt firmware step function, see app.h: settings, the library and what feeds it,
 * the step, end of run and the public getters. Publishing is app_publish.c, commands
 * app_commands.c, the sample sequence policy sample_sequencer.c.
 */
#include "app.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

#include "app_internal.h"

#define MAX_GAP_FILL_LIMIT 100000u
#define MAX_COMMANDS_LIMIT 16u
#define PI_F               3.14159265f
#define HALF_PI_F          1.57079633f
#define DEG_TO_RAD_F       0.0174532925f

const AppSettings appSettingsDefault = {
    1000u,                    /* sampleRateHz */
    100u,                     /* outputRateHz */
    100u,                     /* statusPeriodMs */
    CONEATT_CORRECTION_PAPER, /* correction */
    0.0f,                     /* initialPrecessionRad */
    5.0f * DEG_TO_RAD_F,      /* initialNutationRad */
    0.0f,                     /* initialSpinRad */
    0.0f,                     /* referenceNutationRad: = initial */
    256u,                     /* maxGapFillSamples */
    16u,                      /* resyncAfterOutOfOrder */
    0u,                       /* canChannel */
    1000u,                    /* commandPollPeriodUs */
    4u,                       /* maxCommandsPerPoll */
    100u,                     /* rejectAnswerPeriodMs */
    false,                    /* authEnabled */
    { 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u } /* authKey: none */
};

/* ---- small helpers ------------------------------------------------------------------------ */
void AppInc(uint32_t *counter)
{
    if (*counter < UINT32_MAX) {
        (*counter)++;
    }
}

void AppAdd(uint32_t *counter, uint32_t amount)
{
    *counter = (UINT32_MAX - *counter < amount) ? UINT32_MAX : (*counter + amount);
}

uint32_t AppSatAdd(uint32_t a, uint32_t b)
{
    return (UINT32_MAX - a < b) ? UINT32_MAX : (a + b);
}

bool AppOutputRateValid(uint16_t outputRateHz, uint32_t sampleRateHz)
{
    /* the attitude moves every second sample: at most fs/2 frames per second */
    return (outputRateHz == 0u) || (2u * (uint32_t)outputRateHz <= sampleRateHz);
}

bool AppSettingsValid(const AppSettings *s)
{
    return (s->sampleRateHz >= 1u) && (s->sampleRateHz <= PROTOCOL_SAMPLE_RATE_MAX_HZ) &&
           AppOutputRateValid(s->outputRateHz, s->sampleRateHz) &&
           ((s->correction == CONEATT_CORRECTION_NONE) ||
            (s->correction == CONEATT_CORRECTION_PAPER) ||
            (s->correction == CONEATT_CORRECTION_ROBUST)) &&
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
    ls.referenceNutationRad =
        (s->referenceNutationRad > 0.0f) ? s->referenceNutationRad : s->initialNutationRad;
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
bool AppStartLibrary(App *app, const AppSettings *s)
{
    ConeattCone_f32 initial = InitialCone(s);
    ConeattSettings_f32 ls = LibrarySettingsFor(s, &initial, s->correction);
    ConeattState_f32 fresh;
    SequencerSettings sequence;
    /* the robust state is attached whatever the mode (a later SET_CORRECTION may switch into
     * ROBUST); it is written only on success */
    if (ConeattInitialiseRobust_f32(&fresh, &app->libraryRobust, &ls) != CONEATT_OK) {
        AppInc(&app->counters.libraryErrors);
        return false;
    }
    app->library = fresh;
    app->librarySettings = ls;
    app->settings = *s;
    sequence.maxGapFillSamples = s->maxGapFillSamples;
    sequence.resyncAfterOutOfOrder = s->resyncAfterOutOfOrder;
    SequencerInitialise(&app->sequencer, &sequence);
    app->samplesFed = 0u;
    app->haveAttitudeIndex = false;
    app->lastAttitudeIndex = 0u;
    app->publishCount = 0u;
    app->flagsSincePublish = 0u;
    app->substitutedSincePublish = 0u;
    app->timeBaseBroken = false;
    app->libraryFault = false;
    app->inFlight = false; /* only reachable before flight (the interlock) */
    return true;
}

/* ---- feeding the library ------------------------------------------------------------------ */

static void AfterFeed(App *app)
{
    ConeattAttitude_f32 att;
    bool isNew;
    if (ConeattGetAttitude_f32(&app->library, &att) != CONEATT_OK) {
        AppInc(&app->counters.libraryErrors);
        app->libraryFault = true;
        return;
    }
    isNew = !app->haveAttitudeIndex || (att.sampleIndex != app->lastAttitudeIndex);
    if (!isNew) {
        return;
    }
    if (app->haveAttitudeIndex) {
        AppInc(&app->counters.attitudeUpdates);
    }
    app->haveAttitudeIndex = true;
    app->lastAttitudeIndex = att.sampleIndex;
    if (AppPublishDue(app, app->lastAttitudeIndex)) {
        AppPublishAttitude(app, false);
    }
}

static bool Feed(App *app, const ConeattVector3_f32 *rates)
{
    ConeattStatus status = ConeattUpdate_f32(&app->library, rates);
    if (status != CONEATT_OK) {
        AppInc(&app->counters.libraryErrors);
        app->flagsSincePublish = (uint8_t)(app->flagsSincePublish | PROTOCOL_ATT_LIBRARY_ERROR);
        app->eventsSinceStatus = true;
        if ((status == CONEATT_ERR_SINGULAR_NUTATION) || (status == CONEATT_ERR_NOT_INITIALISED)) {
            app->libraryFault = true;
        }
        return false;
    }
    app->libraryFault = false;
    AppInc(&app->counters.samplesProcessed);
    app->samplesFed++;
    app->inFlight = true;
    AfterFeed(app);
    return true;
}

void AppNoteEvent(App *app, uint8_t attitudeFlag)
{
    app->eventsSinceStatus = true;
    app->flagsSincePublish = (uint8_t)(app->flagsSincePublish | attitudeFlag);
}

/* One sample from the gyro HAL: counted, classified by the sequencer (sample_sequencer.h), then
 * the substitutes and the sample it offers are fed. */
static void ProcessSample(App *app, const HalGyroSample *sample)
{
    ConeattVector3_f32 rates;
    SequencerPlan plan;
    bool substitute = false;

    AppInc(&app->counters.samplesReceived);
    if (sample->quality == HAL_GYRO_QUALITY_SATURATED) {
        AppInc(&app->counters.saturations);
        AppNoteEvent(app, PROTOCOL_ATT_SATURATED);
    }
    if (sample->quality == HAL_GYRO_QUALITY_FAULT) {
        AppInc(&app->counters.gyroFaults);
        AppNoteEvent(app, 0u);
    }
    rates.x = sample->xRadps;
    rates.y = sample->yRadps;
    rates.z = sample->zRadps;
    plan = SequencerPush(&app->sequencer, sample->sequence,
                         sample->quality == HAL_GYRO_QUALITY_FAULT, &rates);
    if (plan.lost > 0u) {
        AppAdd(&app->counters.lostSamples, plan.lost);
        app->eventsSinceStatus = true;
    }
    if (plan.duplicate) {
        AppInc(&app->counters.duplicateSamples);
        AppNoteEvent(app, 0u);
    }
    if (plan.outOfOrder || plan.heldAhead) {
        AppInc(&app->counters.outOfOrderSamples);
        AppNoteEvent(app, 0u);
    }
    if (plan.resync) {
        /* reported only: the stream was not taken from the backward run, the time base holds */
        AppInc(&app->counters.sequenceResyncs);
        AppNoteEvent(app, PROTOCOL_ATT_LARGE_GAP);
    }
    if (plan.largeGap) {
        AppInc(&app->counters.largeGaps);
        AppNoteEvent(app, PROTOCOL_ATT_LARGE_GAP);
        app->timeBaseBroken = true;
    }
    while (SequencerNext(&app->sequencer, &rates, &substitute)) {
        const bool fed = Feed(app, &rates);
        SequencerDone(&app->sequencer, fed);
        if (fed && substitute) {
            AppInc(&app->counters.substitutedSamples);
            if (app->substitutedSincePublish < UINT16_MAX) {
                app->substitutedSincePublish++;
            }
            AppNoteEvent(app, PROTOCOL_ATT_GAP_FILLED);
        }
    }
}

/* ---- end of run --------------------------------------------------------------------------- */
static void FinishRun(App *app)
{
    if (app->endRequested) {
        /* samples the source sent after the last one we saw never arrived */
        AppAdd(&app->counters.lostSamples,
               SequencerTailLost(&app->sequencer, app->endSamplesSent, app->samplesFed != 0u));
    }
    AppPublishAttitude(app, true);
    AppSendStatus(app);
    app->finished = true;
}

/* ---- public ------------------------------------------------------------------------------ */
AppStatus AppInitialise(App *app, const AppSettings *settings, uint64_t nowUs)
{
    if ((app == NULL) || (settings == NULL)) {
        return APP_ERR_NULL_POINTER;
    }
    if (!AppSettingsValid(settings)) {
        return APP_ERR_SETTINGS;
    }
    (void)memset(app, 0, sizeof(*app));
    if ((ProtocolTxInitialise(&app->tx) != PROTOCOL_OK) ||
        (ProtocolRxInitialise(&app->rx) != PROTOCOL_OK)) {
        return APP_ERR_SETTINGS;
    }
    if (!AppStartLibrary(app, settings)) {
        return APP_ERR_SETTINGS;
    }
    app->nowUs = nowUs;
    app->startUs = nowUs;
    app->lastStatusUs = nowUs;
    app->lastCommandPollUs = nowUs;
    app->guard = APP_GUARD;
    return APP_OK;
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
    AppRetryPending(app);
    if (!app->polledOnce || (nowUs - app->lastCommandPollUs >= app->settings.commandPollPeriodUs)) {
        AppPollCommands(app);
    }
    (void)memset(&sample, 0, sizeof(sample));
    gyro = HalGyroRead(&sample, app->endRequested ? 0u : gyroTimeoutMs);
    switch (gyro) {
    case HAL_GYRO_OK: ProcessSample(app, &sample); break;
    case HAL_GYRO_NO_DATA:
        if (app->endRequested) {
            FinishRun(app);
            return APP_FINISHED;
        }
        if (app->polledOnce && (app->lastCommandPollUs != nowUs)) {
            AppPollCommands(app); /* idle: look for commands now */
        }
        break;
    default:
        AppInc(&app->counters.gyroErrors);
        app->eventsSinceStatus = true;
        break;
    }
    if (app->answerDeferred && ((nowUs - app->lastRejectAnswerUs) >=
                                (uint64_t)app->settings.rejectAnswerPeriodMs * 1000u)) {
        app->answerDeferred = false; /* the deferred answer to the period's rejections */
        app->statusRequested = true;
        app->lastRejectAnswerUs = nowUs;
    }
    if (app->statusRequested ||
        ((app->settings.statusPeriodMs > 0u) &&
         (nowUs - app->lastStatusUs >= (uint64_t)app->settings.statusPeriodMs * 1000u))) {
        AppSendStatus(app);
    }
    return APP_OK;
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

/* A getter's checks: both pointers given, the app initialised. */
static AppStatus Readable(const App *app, const void *out)
{
    if ((app == NULL) || (out == NULL)) {
        return APP_ERR_NULL_POINTER;
    }
    return (app->guard == APP_GUARD) ? APP_OK : APP_ERR_NOT_INITIALISED;
}

AppStatus AppGetCounters(const App *app, AppCounters *counters)
{
    const AppStatus status = Readable(app, counters);
    if (status == APP_OK) {
        *counters = app->counters;
    }
    return status;
}

AppStatus AppGetSampleRateHz(const App *app, uint32_t *sampleRateHz)
{
    const AppStatus status = Readable(app, sampleRateHz);
    if (status == APP_OK) {
        *sampleRateHz = app->settings.sampleRateHz;
    }
    return status;
}

const char *AppStatusName(AppStatus status)
{
    static const char *const names[] = { "ok", "null pointer", "finished", "invalid settings",
                                         "not initialised" };
    const uint32_t i = (uint32_t)status;
    return (i < sizeof(names) / sizeof(names[0])) ? names[i] : "unknown app status";
}
