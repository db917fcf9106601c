/*
 * frametool_main.c — build/host/coneatt-frametool: encode/decode coneatt frames with the frame
 * codec of lib/coneatt_can, for cross-checks against tools/coneatt.dbc
 * (tests/py/test_dbc_roundtrip.py).
 *
 * Reads commands from stdin, one per line, writes one answer line per command:
 *   encode KIND COUNTER NAME=VALUE ...   ->  ok ID LENGTH FD HEXDATA      |  err STATUS
 *   decode ID FD HEXDATA                 ->  ok KIND VERDICT NAME=VALUE ...|  err STATUS
 * KIND is the DBC message name (Command, GyroFd, GyroClassic, Attitude, Status, Truth, EndOfRun,
 * RobustStatus),
 * NAME a DBC signal name, VALUE the raw (unscaled) integer; ID is hex, FD 0/1, HEXDATA the bytes.
 * decode uses a fresh receive state per line (Counter 0xFF, as after init: AUTOSAR Profile 5 has
 * no INITIAL status), so VERDICT is OK for counter 0, OK_SOME_LOST for 1..MaxDeltaCounter-1,
 * REPEATED for 255 and WRONG_SEQUENCE otherwise.
 * Unknown signal names are an error ("err FIELD name"), never ignored.
 */
#include <errno.h>
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "protocol.h"

#define LINE_MAX_CHARS 8192
#define MAX_TOKENS     128

static const char *const kindNames[PROTOCOL_FRAME_KIND_COUNT] = {
    "Command", "GyroFd",   "GyroClassic",  "Attitude",   "Status",
    "Truth",   "EndOfRun", "RobustStatus", "AuthCommand"
};

static const char *const verdictNames[] = { "OK",       "UNUSED",         "OK_SOME_LOST",
                                            "REPEATED", "WRONG_SEQUENCE", "ERROR" };

static const char *const statusNames[] = { "OK",         "NULL_POINTER", "UNKNOWN_ID",
                                           "WRONG_KIND", "WRONG_LENGTH", "WRONG_FORMAT",
                                           "CRC",        "RANGE",        "INTERNAL" };

static const char *StatusName(ProtocolStatus status)
{
    if ((unsigned)status < sizeof(statusNames) / sizeof(statusNames[0])) {
        return statusNames[status];
    }
    return "UNKNOWN";
}

/* ---- a tiny name/value table ------------------------------------------------------------- */
typedef enum { F_U8, F_U16, F_U32, F_S32, F_S64, F_BIT, F_LE32 } FieldType; /* F_LE32: 4 bytes */

typedef struct {
    char name[40];
    FieldType type;
    void *target;
    uint8_t bit; /* F_BIT: mask within the uint8_t target */
} Field;

typedef struct {
    Field fields[96];
    uint32_t count;
} FieldTable;

static void AddField(FieldTable *table, const char *name, FieldType type, void *target, uint8_t bit)
{
    Field *f;
    if (table->count >= sizeof(table->fields) / sizeof(table->fields[0])) {
        fprintf(stderr, "frametool: field table full\n");
        exit(3);
    }
    f = &table->fields[table->count++];
    (void)snprintf(f->name, sizeof(f->name), "%s", name);
    f->type = type;
    f->target = target;
    f->bit = bit;
}

static int SetField(const Field *f, int64_t v)
{
    switch (f->type) {
    case F_U8:
        if ((v < 0) || (v > 255)) {
            return -1;
        }
        *(uint8_t *)f->target = (uint8_t)v;
        break;
    case F_U16:
        if ((v < 0) || (v > 65535)) {
            return -1;
        }
        *(uint16_t *)f->target = (uint16_t)v;
        break;
    case F_U32:
        if ((v < 0) || (v > (int64_t)UINT32_MAX)) {
            return -1;
        }
        *(uint32_t *)f->target = (uint32_t)v;
        break;
    case F_S32:
        if ((v < (int64_t)INT32_MIN) || (v > (int64_t)INT32_MAX)) {
            return -1;
        }
        *(int32_t *)f->target = (int32_t)v;
        break;
    case F_S64: *(int64_t *)f->target = v; break;
    case F_LE32:
        if ((v < 0) || (v > (int64_t)UINT32_MAX)) {
            return -1;
        }
        {
            const uint32_t u = (uint32_t)v;
            uint8_t b[4];
            b[0] = (uint8_t)u;
            b[1] = (uint8_t)(u >> 8);
            b[2] = (uint8_t)(u >> 16);
            b[3] = (uint8_t)(u >> 24);
            (void)memcpy(f->target, b, sizeof(b));
        }
        break;
    case F_BIT:
        if ((v != 0) && (v != 1)) {
            return -1;
        }
        if (v != 0) {
            *(uint8_t *)f->target = (uint8_t)(*(uint8_t *)f->target | f->bit);
        } else {
            *(uint8_t *)f->target = (uint8_t)(*(uint8_t *)f->target & (uint8_t)~f->bit);
        }
        break;
    default: return -1;
    }
    return 0;
}

static int64_t GetField(const Field *f)
{
    switch (f->type) {
    case F_U8: return *(const uint8_t *)f->target;
    case F_U16: return *(const uint16_t *)f->target;
    case F_U32: return *(const uint32_t *)f->target;
    case F_S32: return *(const int32_t *)f->target;
    case F_S64: return *(const int64_t *)f->target;
    case F_BIT: return ((*(const uint8_t *)f->target & f->bit) != 0u) ? 1 : 0;
    case F_LE32: {
        uint8_t b[4];
        uint32_t u;
        (void)memcpy(b, f->target, sizeof(b));
        u = (uint32_t)b[0] | ((uint32_t)b[1] << 8) | ((uint32_t)b[2] << 16) |
            ((uint32_t)b[3] << 24);
        return (int64_t)u;
    }
    default: return 0;
    }
}

/* ---- field tables per kind (over the payload union of protocol.h) -------------------------- */

/* Command fields depend on the code: all are registered; decode prints only the code's own. */
static void AddCommandFields(FieldTable *t, ProtocolCommand *c, uint8_t commandCode)
{
    AddField(t, "CommandCode", F_U8, &c->code, 0u);
    if ((commandCode == 0u) || (commandCode == PROTOCOL_CMD_RESET)) {
        AddField(t, "Reset_InitialPrecession", F_S32, &c->initialPrecession, 0u);
        AddField(t, "Reset_InitialNutation", F_S32, &c->initialNutation, 0u);
        AddField(t, "Reset_InitialSpin", F_S32, &c->initialSpin, 0u);
    }
    if ((commandCode == 0u) || (commandCode == PROTOCOL_CMD_SET_CORRECTION)) {
        AddField(t, "SetCorrection_Mode", F_U8, &c->correctionMode, 0u);
    }
    if ((commandCode == 0u) || (commandCode == PROTOCOL_CMD_SET_OUTPUT_RATE)) {
        AddField(t, "SetOutputRate_Hz", F_U16, &c->outputRateHz, 0u);
    }
    if ((commandCode == 0u) || (commandCode == PROTOCOL_CMD_REQUEST_STATUS)) {
        /* the reserved byte: the protocol requires 0, so it has no storage */
    }
    if ((commandCode == 0u) || (commandCode == PROTOCOL_CMD_CONFIGURE)) {
        AddField(t, "Configure_SampleRateHz", F_U32, &c->sampleRateHz, 0u);
        AddField(t, "Configure_RefNutation", F_S32, &c->referenceNutation, 0u);
        AddField(t, "Configure_OutputRateHz", F_U16, &c->outputRateHz, 0u);
        AddField(t, "Configure_CorrectionMode", F_U8, &c->correctionMode, 0u);
    }
}

static void BuildTable(ProtocolFrameKind kind, ProtocolPayload *p, FieldTable *t,
                       uint8_t commandCode)
{
    char name[40];
    uint32_t i;
    t->count = 0u;
    switch (kind) {
    case PROTOCOL_FRAME_COMMAND: AddCommandFields(t, &p->command, commandCode); break;
    case PROTOCOL_FRAME_AUTH_COMMAND:
        AddCommandFields(t, &p->authCommand.command, commandCode);
        AddField(t, "Freshness", F_U32, &p->authCommand.freshness, 0u);
        AddField(t, "MacLow", F_LE32, &p->authCommand.mac[0], 0u);
        AddField(t, "MacHigh", F_LE32, &p->authCommand.mac[4], 0u);
        break;
    case PROTOCOL_FRAME_GYRO_FD:
        AddField(t, "FirstSequence", F_U32, &p->gyroFd.firstSequence, 0u);
        AddField(t, "SampleCount", F_U8, &p->gyroFd.count, 0u);
        for (i = 0u; i < PROTOCOL_GYRO_FD_MAX_SAMPLES; ++i) {
            (void)snprintf(name, sizeof(name), "Sat%" PRIu32, i);
            AddField(t, name, F_BIT, &p->gyroFd.flags[i], PROTOCOL_GYRO_SAT_X);
            t->fields[t->count - 1u].type = F_U8; /* 3-bit mask: whole low bits */
            (void)snprintf(name, sizeof(name), "Fault%" PRIu32, i);
            AddField(t, name, F_BIT, &p->gyroFd.flags[i], PROTOCOL_GYRO_FAULT);
            (void)snprintf(name, sizeof(name), "RateX%" PRIu32, i);
            AddField(t, name, F_S32, &p->gyroFd.rate[i][0], 0u);
            (void)snprintf(name, sizeof(name), "RateY%" PRIu32, i);
            AddField(t, name, F_S32, &p->gyroFd.rate[i][1], 0u);
            (void)snprintf(name, sizeof(name), "RateZ%" PRIu32, i);
            AddField(t, name, F_S32, &p->gyroFd.rate[i][2], 0u);
        }
        break;
    case PROTOCOL_FRAME_GYRO_CLASSIC:
        AddField(t, "SequenceLow", F_U8, &p->gyroClassic.sequenceLow, 0u);
        AddField(t, "Axis", F_U8, &p->gyroClassic.axis, 0u);
        AddField(t, "Saturated", F_BIT, &p->gyroClassic.flags, PROTOCOL_GYRO_SAT_X);
        AddField(t, "Fault", F_BIT, &p->gyroClassic.flags, PROTOCOL_GYRO_FAULT);
        /* the rate signal's name depends on the axis (multiplexed) */
        if ((commandCode == 0u) || (commandCode == 1u)) {
            AddField(t, "RateX", F_S32, &p->gyroClassic.rate, 0u);
        }
        if ((commandCode == 0u) || (commandCode == 2u)) {
            AddField(t, "RateY", F_S32, &p->gyroClassic.rate, 0u);
        }
        if ((commandCode == 0u) || (commandCode == 3u)) {
            AddField(t, "RateZ", F_S32, &p->gyroClassic.rate, 0u);
        }
        break;
    case PROTOCOL_FRAME_ATTITUDE:
        AddField(t, "CorrectionMode", F_U8, &p->attitude.correctionMode, 0u);
        AddField(t, "SampleIndex", F_U32, &p->attitude.sampleIndex, 0u);
        AddField(t, "Precession", F_S64, &p->attitude.precession, 0u);
        AddField(t, "Nutation", F_S32, &p->attitude.nutation, 0u);
        AddField(t, "Spin", F_S64, &p->attitude.spin, 0u);
        AddField(t, "FlagValid", F_BIT, &p->attitude.flags, PROTOCOL_ATT_VALID);
        AddField(t, "FlagGapFilled", F_BIT, &p->attitude.flags, PROTOCOL_ATT_GAP_FILLED);
        AddField(t, "FlagSaturated", F_BIT, &p->attitude.flags, PROTOCOL_ATT_SATURATED);
        AddField(t, "FlagLibraryError", F_BIT, &p->attitude.flags, PROTOCOL_ATT_LIBRARY_ERROR);
        AddField(t, "FlagLargeGap", F_BIT, &p->attitude.flags, PROTOCOL_ATT_LARGE_GAP);
        AddField(t, "FlagFinal", F_BIT, &p->attitude.flags, PROTOCOL_ATT_FINAL);
        AddField(t, "Health", F_U8, &p->attitude.health, 0u);
        AddField(t, "SubstitutedSamples", F_U16, &p->attitude.substitutedSamples, 0u);
        break;
    case PROTOCOL_FRAME_STATUS:
        AddField(t, "Health", F_U8, &p->status.health, 0u);
        AddField(t, "UptimeMs", F_U32, &p->status.uptimeMs, 0u);
        AddField(t, "SamplesProcessed", F_U32, &p->status.samplesProcessed, 0u);
        AddField(t, "CrcErrors", F_U32, &p->status.crcErrors, 0u);
        AddField(t, "FrameErrors", F_U32, &p->status.frameErrors, 0u);
        AddField(t, "CounterErrors", F_U32, &p->status.counterErrors, 0u);
        AddField(t, "LostSamples", F_U32, &p->status.lostSamples, 0u);
        AddField(t, "DuplicateSamples", F_U32, &p->status.duplicateSamples, 0u);
        AddField(t, "OutOfOrderSamples", F_U32, &p->status.outOfOrderSamples, 0u);
        AddField(t, "Saturations", F_U32, &p->status.saturations, 0u);
        AddField(t, "GyroFaults", F_U32, &p->status.gyroFaults, 0u);
        AddField(t, "BusErrors", F_U32, &p->status.busErrors, 0u);
        AddField(t, "RejectedCommands", F_U32, &p->status.rejectedCommands, 0u);
        AddField(t, "LibraryErrors", F_U32, &p->status.libraryErrors, 0u);
        AddField(t, "TxErrors", F_U32, &p->status.txErrors, 0u);
        AddField(t, "LastCommand", F_U8, &p->status.lastCommand, 0u);
        AddField(t, "LastCommandResult", F_U8, &p->status.lastCommandResult, 0u);
        AddField(t, "BusState", F_U8, &p->status.busState, 0u);
        AddField(t, "CorrectionMode", F_U8, &p->status.correctionMode, 0u);
        AddField(t, "ProtocolVersion", F_U8, &p->status.protocolVersion, 0u);
        AddField(t, "TxErrorCounter", F_U8, &p->status.txErrorCounter, 0u);
        AddField(t, "RxErrorCounter", F_U8, &p->status.rxErrorCounter, 0u);
        break;
    case PROTOCOL_FRAME_TRUTH:
        AddField(t, "ScenarioId", F_U8, &p->truth.scenarioId, 0u);
        AddField(t, "SampleIndex", F_U32, &p->truth.sampleIndex, 0u);
        AddField(t, "Precession", F_S64, &p->truth.precession, 0u);
        AddField(t, "Nutation", F_S32, &p->truth.nutation, 0u);
        AddField(t, "Spin", F_S64, &p->truth.spin, 0u);
        break;
    case PROTOCOL_FRAME_ROBUST:
        AddField(t, "Gate", F_U8, &p->robust.gate, 0u);
        AddField(t, "Source", F_U8, &p->robust.source, 0u);
        AddField(t, "SampleIndex", F_U32, &p->robust.sampleIndex, 0u);
        AddField(t, "KApplied", F_S32, &p->robust.kApplied, 0u);
        AddField(t, "KSigma", F_U32, &p->robust.kSigma, 0u);
        AddField(t, "KStatic", F_S32, &p->robust.kStatic, 0u);
        AddField(t, "KStaticSigma", F_U32, &p->robust.kStaticSigma, 0u);
        AddField(t, "KCentre", F_S32, &p->robust.kCentre, 0u);
        AddField(t, "CentreResidK", F_S32, &p->robust.centreResidK, 0u);
        AddField(t, "BlocksCommitted", F_U32, &p->robust.blocksCommitted, 0u);
        AddField(t, "CentreEstimates", F_U32, &p->robust.centreEstimates, 0u);
        AddField(t, "RadialOffsetY", F_S32, &p->robust.radialOffsetY, 0u);
        AddField(t, "RadialOffsetZ", F_S32, &p->robust.radialOffsetZ, 0u);
        break;
    case PROTOCOL_FRAME_END_OF_RUN:
        AddField(t, "Reason", F_U8, &p->endOfRun.reason, 0u);
        AddField(t, "SamplesSent", F_U32, &p->endOfRun.samplesSent, 0u);
        break;
    default: break;
    }
}

/* The 3-bit Sat mask of GyroFd shares its byte with Fault: set/get only the low 3 bits. */
static int SetTableField(FieldTable *t, const char *name, int64_t v)
{
    uint32_t i;
    for (i = 0u; i < t->count; ++i) {
        Field *f = &t->fields[i];
        if (strcmp(f->name, name) != 0) {
            continue;
        }
        if ((strncmp(name, "Sat", 3) == 0) && (f->type == F_U8)) {
            uint8_t *flags = (uint8_t *)f->target;
            if ((v < 0) || (v > 7)) {
                return -1;
            }
            *flags = (uint8_t)((*flags & PROTOCOL_GYRO_FAULT) | (uint8_t)v);
            return 0;
        }
        return SetField(f, v);
    }
    return -2;
}

static int64_t GetTableField(const Field *f)
{
    if ((strncmp(f->name, "Sat", 3) == 0) && (f->type == F_U8)) {
        return *(const uint8_t *)f->target & 0x07u;
    }
    return GetField(f);
}

static int KindFromName(const char *name, ProtocolFrameKind *kind)
{
    uint32_t k;
    for (k = 0u; k < (uint32_t)PROTOCOL_FRAME_KIND_COUNT; ++k) {
        if (strcmp(kindNames[k], name) == 0) {
            *kind = (ProtocolFrameKind)k;
            return 0;
        }
    }
    return -1;
}

static void PrintFrame(const HalCanFrame *frame)
{
    uint32_t i;
    printf("ok %03" PRIX32 " %u %u ", frame->id, (unsigned)frame->length,
           (frame->flags & HAL_CAN_FLAG_FD) != 0u ? 1u : 0u);
    for (i = 0u; i < frame->length; ++i) {
        printf("%02X", (unsigned)frame->data[i]);
    }
    printf("\n");
}

static void DoEncode(char **tok, uint32_t ntok)
{
    ProtocolFrameKind kind;
    ProtocolTxState tx;
    ProtocolPayload p;
    FieldTable table;
    HalCanFrame frame;
    ProtocolStatus status;
    uint32_t i;
    long counter;

    if ((ntok < 3u) || (KindFromName(tok[1], &kind) != 0)) {
        printf("err USAGE\n");
        return;
    }
    counter = strtol(tok[2], NULL, 0);
    if ((counter < 0) || (counter > 255)) {
        printf("err USAGE\n");
        return;
    }
    (void)memset(&p, 0, sizeof(p));
    BuildTable(kind, &p, &table, 0u);
    for (i = 3u; i < ntok; ++i) {
        char *eq = strchr(tok[i], '=');
        char *end = NULL;
        long long v;
        int rc;
        if (eq == NULL) {
            printf("err USAGE\n");
            return;
        }
        *eq = '\0';
        errno = 0;
        v = strtoll(eq + 1, &end, 0);
        if ((errno != 0) || (end == NULL) || (*end != '\0')) {
            printf("err VALUE %s\n", tok[i]);
            return;
        }
        rc = SetTableField(&table, tok[i], (int64_t)v);
        if (rc == -2) {
            printf("err FIELD %s\n", tok[i]);
            return;
        }
        if (rc != 0) {
            printf("err VALUE %s\n", tok[i]);
            return;
        }
    }
    if (ProtocolTxInitialise(&tx) != PROTOCOL_OK) {
        printf("err INTERNAL\n");
        return;
    }
    tx.counters[kind].counter = (uint8_t)counter;
    status = ProtocolEncode(&tx, kind, &p, &frame);
    if (status != PROTOCOL_OK) {
        printf("err %s\n", StatusName(status));
        return;
    }
    PrintFrame(&frame);
}

static int HexNibble(char c)
{
    if ((c >= '0') && (c <= '9')) {
        return c - '0';
    }
    if ((c >= 'a') && (c <= 'f')) {
        return c - 'a' + 10;
    }
    if ((c >= 'A') && (c <= 'F')) {
        return c - 'A' + 10;
    }
    return -1;
}

/* "ID FD HEXDATA" (tok[1..3]) into *frame; false (after printing err USAGE) if malformed. */
static bool ParseFrame(char **tok, uint32_t ntok, HalCanFrame *frame)
{
    size_t hexLen;
    uint32_t i;
    if (ntok != 4u) {
        printf("err USAGE\n");
        return false;
    }
    (void)memset(frame, 0, sizeof(*frame));
    frame->id = (uint32_t)strtoul(tok[1], NULL, 16);
    frame->flags = (strcmp(tok[2], "1") == 0) ? (uint8_t)(HAL_CAN_FLAG_FD | HAL_CAN_FLAG_BRS) : 0u;
    hexLen = strlen(tok[3]);
    if (((hexLen % 2u) != 0u) || (hexLen / 2u > HAL_CAN_MAX_DATA)) {
        printf("err USAGE\n");
        return false;
    }
    for (i = 0u; i < hexLen / 2u; ++i) {
        int hi = HexNibble(tok[3][(size_t)i * 2u]);
        int lo = HexNibble(tok[3][(size_t)i * 2u + 1u]);
        if ((hi < 0) || (lo < 0)) {
            printf("err USAGE\n");
            return false;
        }
        frame->data[i] = (uint8_t)((hi << 4) | lo);
    }
    frame->length = (uint8_t)(hexLen / 2u);
    return true;
}

/* The SecOC DataToAuthenticator of an AuthCommand frame (what its MAC covers). */
static void DoAuthData(char **tok, uint32_t ntok)
{
    HalCanFrame frame;
    uint8_t data[PROTOCOL_AUTH_DATA_BYTES];
    uint8_t mac[PROTOCOL_AUTH_MAC_BYTES];
    uint32_t freshness = 0u;
    ProtocolStatus status;
    uint32_t i;
    if (!ParseFrame(tok, ntok, &frame)) {
        return;
    }
    status = ProtocolAuthDataOfFrame(&frame, data, &freshness, mac);
    if (status != PROTOCOL_OK) {
        printf("err %s\n", StatusName(status));
        return;
    }
    printf("ok ");
    for (i = 0u; i < PROTOCOL_AUTH_DATA_BYTES; ++i) {
        printf("%02X", (unsigned)data[i]);
    }
    printf("\n");
}

static void DoDecode(char **tok, uint32_t ntok)
{
    HalCanFrame frame;
    ProtocolRxState rx;
    ProtocolFrameKind kind;
    ProtocolCounterCheck verdict;
    ProtocolStatus status;
    ProtocolMessage message;
    ProtocolPayload p;
    FieldTable table;
    uint32_t i;
    uint8_t selector = 0u;

    if (!ParseFrame(tok, ntok, &frame)) {
        return;
    }
    if (ProtocolRxInitialise(&rx) != PROTOCOL_OK) {
        printf("err INTERNAL\n");
        return;
    }
    (void)memset(&message, 0, sizeof(message));
    status = ProtocolDecode(&rx, &frame, PROTOCOL_KINDS_ALL, &message);
    if (status != PROTOCOL_OK) {
        printf("err %s\n", StatusName(status));
        return;
    }
    kind = message.kind;
    verdict = message.counter;
    p = message.payload;
    if (kind == PROTOCOL_FRAME_COMMAND) {
        selector = p.command.code;
    } else if (kind == PROTOCOL_FRAME_AUTH_COMMAND) {
        selector = p.authCommand.command.code;
    } else if (kind == PROTOCOL_FRAME_GYRO_CLASSIC) {
        selector = (uint8_t)(p.gyroClassic.axis + 1u);
    } else {
        /* the other kinds have no multiplexer */
    }
    BuildTable(kind, &p, &table, selector);
    printf("ok %s %s Counter=%u", kindNames[kind], verdictNames[verdict], (unsigned)frame.data[2]);
    for (i = 0u; i < table.count; ++i) {
        printf(" %s=%" PRId64, table.fields[i].name, GetTableField(&table.fields[i]));
    }
    printf("\n");
}

int main(int argc, char **argv)
{
    static char line[LINE_MAX_CHARS];
    char *tok[MAX_TOKENS];

    if ((argc > 1) && ((strcmp(argv[1], "--help") == 0) || (strcmp(argv[1], "-h") == 0))) {
        printf("usage: coneatt-frametool < commands\n"
               "  encode KIND COUNTER NAME=VALUE ...  ->  ok ID LENGTH FD HEXDATA | err STATUS\n"
               "  decode ID FD HEXDATA                ->  ok KIND VERDICT NAME=VALUE ... | err "
               "STATUS\n"
               "  authdata ID FD HEXDATA              ->  ok HEX (an AuthCommand's SecOC "
               "DataToAuthenticator) | err STATUS\n"
               "KIND/NAME: DBC message/signal names of tools/coneatt.dbc; VALUE: raw integer.\n");
        return 0;
    }
    if (argc > 1) {
        fprintf(stderr, "coneatt-frametool: unexpected argument %s (try --help)\n", argv[1]);
        return 2;
    }
    while (fgets(line, sizeof(line), stdin) != NULL) {
        uint32_t ntok = 0u;
        char *save = line;
        char *t;
        while ((ntok < MAX_TOKENS) && ((t = strtok(save, " \t\r\n")) != NULL)) {
            tok[ntok++] = t;
            save = NULL;
        }
        if (ntok == 0u) {
            continue;
        }
        if (strcmp(tok[0], "encode") == 0) {
            DoEncode(tok, ntok);
        } else if (strcmp(tok[0], "decode") == 0) {
            DoDecode(tok, ntok);
        } else if (strcmp(tok[0], "authdata") == 0) {
            DoAuthData(tok, ntok);
        } else {
            printf("err USAGE\n");
        }
        if (fflush(stdout) != 0) {
            return 1;
        }
    }
    return 0;
}
