/*
 * app_commands.c — the firmware's command channel: Command, AuthCommand and EndOfRun frames
 * decoded, checked (CRC, length, alive counter, MAC and freshness, ranges) and executed; every
 * result reported. See app.h.
 */
#include <stddef.h>
#include <string.h>

#include "app.h"
#include "app_auth.h"
#include "app_internal.h"

/* ---- commands ------------------------------------------------------------------------------ */
/* A protocol correction code (checked <= 2 by the caller) as the library's mode. */
static ConeattCorrection AppCorrectionFromCode(uint8_t code)
{
    if (code == 0u) {
        return CONEATT_CORRECTION_NONE;
    }
    return (code == 1u) ? CONEATT_CORRECTION_PAPER : CONEATT_CORRECTION_ROBUST;
}

/* The result of one command frame. A valid command is always answered at once (a Status frame
 * follows). A rejected frame is answered at once only if no rejected frame was answered within
 * rejectAnswerPeriodMs; otherwise its answer is deferred to the end of that period (counted in
 * answersSuppressed), where one Status frame answers all the rejections of the period (the last
 * one's result; every rejection counted): a flood of garbage costs at most one Status frame per
 * period on the bus. */
static void CommandResult(App *app, uint8_t code, ProtocolCommandResult result)
{
    app->lastCommand = (code <= (uint8_t)PROTOCOL_CMD_CONFIGURE) ? code : 0u;
    app->lastCommandResult = (uint8_t)result;
    if ((result == PROTOCOL_CMD_RESULT_ACCEPTED) || (result == PROTOCOL_CMD_RESULT_FAILED)) {
        app->statusRequested = true;
    } else if (!app->rejectAnswered || ((app->nowUs - app->lastRejectAnswerUs) >=
                                        (uint64_t)app->settings.rejectAnswerPeriodMs * 1000u)) {
        app->statusRequested = true;
        app->rejectAnswered = true;
        app->lastRejectAnswerUs = app->nowUs;
    } else {
        app->answerDeferred = true;
        AppInc(&app->counters.answersSuppressed);
    }
    if (result == PROTOCOL_CMD_RESULT_ACCEPTED) {
        AppInc(&app->counters.commandsAccepted);
    } else if (result == PROTOCOL_CMD_RESULT_FAILED) {
        AppInc(&app->counters.commandsFailed);
    } else {
        if (result == PROTOCOL_CMD_RESULT_REJECTED_LOCKED) {
            AppInc(&app->counters.commandsLocked);
        }
        AppInc(&app->counters.commandsRejected);
    }
}

/* Flight-phase interlock: once a gyro sample was used, nothing unauthenticated may re-initialise
 * or change the estimator (any node could reset the attitude in flight). */
static bool LockedInFlight(const App *app, uint8_t code, bool authenticated)
{
    return app->inFlight && !authenticated &&
           ((code == (uint8_t)PROTOCOL_CMD_RESET) || (code == (uint8_t)PROTOCOL_CMD_CONFIGURE) ||
            (code == (uint8_t)PROTOCOL_CMD_SET_CORRECTION));
}

static ProtocolCommandResult ExecuteCommand(App *app, const ProtocolCommand *cmd,
                                            bool authenticated)
{
    AppSettings s = app->settings;
    float a = 0.0f;
    float b = 0.0f;
    float c = 0.0f;

    if (LockedInFlight(app, cmd->code, authenticated)) {
        return PROTOCOL_CMD_RESULT_REJECTED_LOCKED;
    }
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
        if (!AppSettingsValid(&s)) {
            return PROTOCOL_CMD_RESULT_REJECTED_RANGE;
        }
        return AppStartLibrary(app, &s) ? PROTOCOL_CMD_RESULT_ACCEPTED : PROTOCOL_CMD_RESULT_FAILED;
    case PROTOCOL_CMD_SET_CORRECTION:
        if (cmd->correctionMode > (uint8_t)CONEATT_CORRECTION_ROBUST) {
            return PROTOCOL_CMD_RESULT_REJECTED_RANGE;
        }
        /* the library switches at its next step boundary, the attitude continuous */
        if (ConeattSetCorrection_f32(&app->library, AppCorrectionFromCode(cmd->correctionMode)) !=
            CONEATT_OK) {
            AppInc(&app->counters.libraryErrors);
            return PROTOCOL_CMD_RESULT_FAILED;
        }
        app->settings.correction = AppCorrectionFromCode(cmd->correctionMode);
        app->librarySettings.correction = app->settings.correction;
        return PROTOCOL_CMD_RESULT_ACCEPTED;
    case PROTOCOL_CMD_SET_OUTPUT_RATE:
        if (!AppOutputRateValid(cmd->outputRateHz, app->settings.sampleRateHz)) {
            return PROTOCOL_CMD_RESULT_REJECTED_RANGE;
        }
        app->settings.outputRateHz = cmd->outputRateHz;
        /* the next frame is due one output period after the current attitude (or at once if
         * there is none yet) */
        app->publishCount = app->haveAttitudeIndex
                                ? ((uint64_t)app->lastAttitudeIndex * cmd->outputRateHz) /
                                          app->settings.sampleRateHz +
                                      1u
                                : 0u;
        return PROTOCOL_CMD_RESULT_ACCEPTED;
    case PROTOCOL_CMD_REQUEST_STATUS: return PROTOCOL_CMD_RESULT_ACCEPTED;
    case PROTOCOL_CMD_CONFIGURE:
        s.sampleRateHz = cmd->sampleRateHz;
        if (ProtocolRadFFromAngle32(cmd->referenceNutation, &a) != PROTOCOL_OK) {
            return PROTOCOL_CMD_RESULT_REJECTED_RANGE;
        }
        s.referenceNutationRad = a;
        s.outputRateHz = cmd->outputRateHz;
        if (cmd->correctionMode > (uint8_t)CONEATT_CORRECTION_ROBUST) {
            return PROTOCOL_CMD_RESULT_REJECTED_RANGE;
        }
        s.correction = AppCorrectionFromCode(cmd->correctionMode);
        if (!AppSettingsValid(&s)) {
            return PROTOCOL_CMD_RESULT_REJECTED_RANGE;
        }
        return AppStartLibrary(app, &s) ? PROTOCOL_CMD_RESULT_ACCEPTED : PROTOCOL_CMD_RESULT_FAILED;
    default: return PROTOCOL_CMD_RESULT_REJECTED_RANGE;
    }
}

/* A decode error on the command channel: counted by kind. */
static void CountFrameError(App *app, ProtocolStatus status)
{
    if (status == PROTOCOL_ERR_CRC) {
        AppInc(&app->counters.crcErrors);
    } else if (status != PROTOCOL_ERR_RANGE) {
        AppInc(&app->counters.frameErrors);
    } else {
        /* RANGE: the frame was intact; the caller reports the value as out of range */
    }
}

/* The MAC of an AuthCommand frame, over its own bytes: true when it is genuine (a key is
 * provisioned and the truncated CMAC matches); *freshness is the frame's. */
static bool AuthGenuine(const App *app, const HalCanFrame *frame, uint32_t *freshness)
{
    uint8_t data[PROTOCOL_AUTH_DATA_BYTES];
    uint8_t sent[PROTOCOL_AUTH_MAC_BYTES];
    uint8_t cmac[APP_AUTH_CMAC_BYTES];
    if (!app->settings.authEnabled ||
        (ProtocolAuthDataOfFrame(frame, data, freshness, sent) != PROTOCOL_OK) ||
        !AppAuthCmac(app->settings.authKey, data, sizeof(data), cmac)) {
        return false;
    }
    return AppAuthEqual(cmac, sent, PROTOCOL_AUTH_MAC_BYTES);
}

/* The E2E part of a Command or AuthCommand frame, one rule (AUTOSAR Profile 5): a frame that is
 * not CRC-valid is a frame error; a CRC-valid frame's counter is judged first, whatever its
 * content, then its values (in the decoder or in ExecuteCommand alike). Records the rejection
 * and returns false, or returns true (a lost command before this one is counted, the frame
 * goes on). */
static bool E2eVerdictPasses(App *app, const HalCanFrame *frame, ProtocolStatus status,
                             ProtocolCounterCheck verdict)
{
    if ((status != PROTOCOL_OK) && (status != PROTOCOL_ERR_RANGE)) {
        CountFrameError(app, status);
        CommandResult(app, 0u, PROTOCOL_CMD_RESULT_REJECTED_FRAME);
        return false;
    }
    if ((verdict == E2E_P05_CHECK_REPEATED) || (verdict == E2E_P05_CHECK_WRONG_SEQUENCE)) {
        AppInc(&app->counters.counterErrors);
        CommandResult(app, frame->data[3], PROTOCOL_CMD_RESULT_REJECTED_COUNTER);
        return false;
    }
    if (verdict == E2E_P05_CHECK_OK_SOME_LOST) {
        AppInc(&app->counters.counterErrors); /* a command frame was lost; this one is fine */
    }
    return true;
}

/* An AuthCommand frame (SecOC style): the E2E verdict first as for a Command, then the MAC,
 * then the freshness (strictly above the last accepted one), then the values; a genuine frame
 * consumes its freshness whatever its values. Executed with the interlock lifted. */
static void HandleAuthCommand(App *app, const HalCanFrame *frame, ProtocolStatus status,
                              ProtocolCounterCheck verdict, const ProtocolAuthCommand *auth)
{
    uint32_t freshness = 0u;
    if (!E2eVerdictPasses(app, frame, status, verdict)) {
        return;
    }
    if (!AuthGenuine(app, frame, &freshness)) {
        AppInc(&app->counters.authFailures);
        CommandResult(app, frame->data[3], PROTOCOL_CMD_RESULT_REJECTED_AUTH);
        return;
    }
    if (freshness <= app->authFreshness) {
        AppInc(&app->counters.authStale); /* a replay, or an old frame held back */
        CommandResult(app, frame->data[3], PROTOCOL_CMD_RESULT_REJECTED_AUTH);
        return;
    }
    app->authFreshness = freshness;
    if (status == PROTOCOL_ERR_RANGE) {
        CommandResult(app, frame->data[3], PROTOCOL_CMD_RESULT_REJECTED_RANGE);
        return;
    }
    CommandResult(app, auth->command.code, ExecuteCommand(app, &auth->command, true));
}

static void HandleCommandFrame(App *app, const HalCanFrame *frame)
{
    ProtocolMessage message;
    ProtocolCounterCheck verdict;
    ProtocolStatus status;

    message.counter = E2E_P05_CHECK_ERROR; /* written by the decode on success or RANGE */
    status = ProtocolDecode(&app->rx, frame,
                            PROTOCOL_KIND_BIT(PROTOCOL_FRAME_COMMAND) |
                                PROTOCOL_KIND_BIT(PROTOCOL_FRAME_AUTH_COMMAND) |
                                PROTOCOL_KIND_BIT(PROTOCOL_FRAME_END_OF_RUN),
                            &message);
    verdict = message.counter;

    if ((status == PROTOCOL_ERR_UNKNOWN_ID) || (status == PROTOCOL_ERR_WRONG_KIND)) {
        AppInc(&app->counters.frameErrors); /* not a coneatt frame, or one that is not for us */
        return;
    }
    if (message.kind == PROTOCOL_FRAME_COMMAND) {
        if (!E2eVerdictPasses(app, frame, status, verdict)) {
            return;
        }
        if (status == PROTOCOL_ERR_RANGE) {
            CommandResult(app, frame->data[3], PROTOCOL_CMD_RESULT_REJECTED_RANGE);
            return;
        }
        CommandResult(app, message.payload.command.code,
                      ExecuteCommand(app, &message.payload.command, false));
    } else if (message.kind == PROTOCOL_FRAME_AUTH_COMMAND) {
        HandleAuthCommand(app, frame, status, verdict, &message.payload.authCommand);
    } else { /* PROTOCOL_FRAME_END_OF_RUN */
        if (status != PROTOCOL_OK) {
            CountFrameError(app, status);
            if (status == PROTOCOL_ERR_RANGE) {
                AppInc(&app->counters.frameErrors);
            }
            return;
        }
        if ((verdict == E2E_P05_CHECK_REPEATED) || (verdict == E2E_P05_CHECK_WRONG_SEQUENCE)) {
            AppInc(&app->counters.counterErrors);
            return;
        }
        app->endRequested = true;
        app->endSamplesSent = message.payload.endOfRun.samplesSent;
    }
}

void AppPollCommands(App *app)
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
            AppInc(&app->counters.rxErrors);
            break;
        }
        HandleCommandFrame(app, &frame);
    }
}
