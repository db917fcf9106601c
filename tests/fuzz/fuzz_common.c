/*
 * fuzz_common.c — input reader, frame records and the protocol oracle, see fuzz_common.h.
 */
#include "fuzz_common.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "e2e_p05.h"

void FuzzFail(const char *what, const char *file, int line)
{
    (void)fprintf(stderr, "fuzz check failed: %s (%s:%d)\n", what, file, line);
    (void)fflush(stderr);
    abort();
}

/* ---- reader ------------------------------------------------------------------------------ */
void FuzzReaderInitialise(FuzzReader *r, const uint8_t *data, size_t size)
{
    r->data = data;
    r->size = (data != NULL) ? size : 0u;
    r->pos = 0u;
}

bool FuzzReaderDone(const FuzzReader *r)
{
    return r->pos >= r->size;
}

uint8_t FuzzReadU8(FuzzReader *r)
{
    uint8_t b = 0u;
    if (r->pos < r->size) {
        b = r->data[r->pos];
        r->pos++;
    }
    return b;
}

uint16_t FuzzReadU16(FuzzReader *r)
{
    const uint16_t lo = FuzzReadU8(r);
    const uint16_t hi = FuzzReadU8(r);
    return (uint16_t)(lo | (uint16_t)(hi << 8));
}

uint32_t FuzzReadU32(FuzzReader *r)
{
    const uint32_t lo = FuzzReadU16(r);
    const uint32_t hi = FuzzReadU16(r);
    return lo | (hi << 16);
}

float FuzzRead_f32(FuzzReader *r)
{
    const uint32_t bits = FuzzReadU32(r);
    float f;
    (void)memcpy(&f, &bits, sizeof(f));
    return f;
}

double FuzzRead_f64(FuzzReader *r)
{
    const uint64_t lo = FuzzReadU32(r);
    const uint64_t hi = FuzzReadU32(r);
    const uint64_t bits = lo | (hi << 32);
    double d;
    (void)memcpy(&d, &bits, sizeof(d));
    return d;
}

/* ---- frame records ---------------------------------------------------------------------- */
ProtocolFrameKind FuzzKindOfId(uint32_t id)
{
    uint32_t k;
    for (k = 0u; k < (uint32_t)PROTOCOL_FRAME_KIND_COUNT; ++k) {
        uint32_t kid = 0u;
        uint8_t len = 0u;
        uint16_t dataId = 0u;
        bool fd = false;
        if ((ProtocolFrameInfo((ProtocolFrameKind)k, &kid, &len, &dataId, &fd) == PROTOCOL_OK) &&
            (kid == id)) {
            return (ProtocolFrameKind)k;
        }
    }
    return PROTOCOL_FRAME_KIND_COUNT;
}

static uint32_t IdOfKind(ProtocolFrameKind kind)
{
    uint32_t id = 0u;
    uint8_t len = 0u;
    uint16_t dataId = 0u;
    bool fd = false;
    FUZZ_CHECK(ProtocolFrameInfo(kind, &id, &len, &dataId, &fd) == PROTOCOL_OK);
    return id;
}

static uint8_t DefinedLength(uint32_t id)
{
    const ProtocolFrameKind kind = FuzzKindOfId(id);
    uint32_t kid = 0u;
    uint8_t len = HAL_CAN_MAX_DATA;
    uint16_t dataId = 0u;
    bool fd = false;
    if (kind != PROTOCOL_FRAME_KIND_COUNT) {
        FUZZ_CHECK(ProtocolFrameInfo(kind, &kid, &len, &dataId, &fd) == PROTOCOL_OK);
    }
    return len;
}

bool FuzzNextFrame(FuzzReader *r, ProtocolFrameKind defaultA, ProtocolFrameKind defaultB,
                   HalCanFrame *frame, uint8_t *ctl)
{
    uint8_t c;
    uint32_t sel;
    uint8_t lenByte;
    uint32_t i;
    if (FuzzReaderDone(r)) {
        return false;
    }
    (void)memset(frame, 0, sizeof(*frame));
    c = FuzzReadU8(r);
    sel = (uint32_t)c >> FUZZ_ID_SHIFT;
    if (sel < (uint32_t)PROTOCOL_FRAME_KIND_COUNT) {
        frame->id = IdOfKind((ProtocolFrameKind)sel);
    } else if (sel < FUZZ_ID_DEFAULT_B) {
        frame->id = IdOfKind(defaultA);
    } else if (sel < FUZZ_ID_RAW) {
        frame->id = IdOfKind(defaultB);
    } else {
        frame->id = (uint32_t)FuzzReadU16(r) & HAL_CAN_STD_ID_MAX;
    }
    if ((c & FUZZ_CTL_FD) != 0u) {
        frame->flags = (uint8_t)(frame->flags | HAL_CAN_FLAG_FD | HAL_CAN_FLAG_BRS);
    }
    if ((c & FUZZ_CTL_EXTENDED) != 0u) {
        frame->flags = (uint8_t)(frame->flags | HAL_CAN_FLAG_EXTENDED);
    }
    lenByte = FuzzReadU8(r);
    frame->length = (lenByte <= HAL_CAN_MAX_DATA) ? lenByte : DefinedLength(frame->id);
    for (i = 0u; i < frame->length; ++i) {
        frame->data[i] = FuzzReadU8(r);
    }
    if (((c & FUZZ_CTL_FIX_CRC) != 0u) && (frame->length >= E2E_P05_MIN_LENGTH)) {
        uint16_t crc = 0u;
        FUZZ_CHECK(E2eP05ComputeCrc(frame->data, frame->length,
                                    (uint16_t)(PROTOCOL_DATA_ID_BASE | frame->id),
                                    &crc) == E2E_P05_OK);
        frame->data[0] = (uint8_t)(crc & 0xFFu);
        frame->data[1] = (uint8_t)(crc >> 8);
    }
    *ctl = c;
    return true;
}

bool FuzzWriteFrame(uint8_t *buf, size_t cap, size_t *len, const HalCanFrame *frame, uint8_t ctl)
{
    const ProtocolFrameKind kind = FuzzKindOfId(frame->id);
    size_t need = 2u + (size_t)frame->length + ((kind == PROTOCOL_FRAME_KIND_COUNT) ? 2u : 0u);
    uint8_t c = (uint8_t)(ctl & (FUZZ_CTL_FIX_CRC | FUZZ_CTL_ALT));
    size_t p = *len;
    if ((cap < p) || ((cap - p) < need) || (frame->length > HAL_CAN_MAX_DATA)) {
        return false;
    }
    if ((frame->flags & HAL_CAN_FLAG_FD) != 0u) {
        c = (uint8_t)(c | FUZZ_CTL_FD);
    }
    if ((frame->flags & HAL_CAN_FLAG_EXTENDED) != 0u) {
        c = (uint8_t)(c | FUZZ_CTL_EXTENDED);
    }
    if (kind != PROTOCOL_FRAME_KIND_COUNT) {
        buf[p++] = (uint8_t)(c | (uint8_t)((uint32_t)kind << FUZZ_ID_SHIFT));
    } else {
        buf[p++] = (uint8_t)(c | (uint8_t)(FUZZ_ID_RAW << FUZZ_ID_SHIFT));
        buf[p++] = (uint8_t)(frame->id & 0xFFu);
        buf[p++] = (uint8_t)((frame->id >> 8) & 0x07u);
    }
    buf[p++] = frame->length;
    (void)memcpy(&buf[p], frame->data, frame->length);
    p += frame->length;
    *len = p;
    return true;
}

/* ---- the protocol oracle ------------------------------------------------------------------ */
static void CheckRoundTrip(ProtocolFrameKind kind, const ProtocolPayload *p,
                           const HalCanFrame *frame)
{
    ProtocolTxState tx;
    HalCanFrame again;
    FUZZ_CHECK(ProtocolTxInitialise(&tx) == PROTOCOL_OK);
    tx.counters[kind].counter = frame->data[2];
    FUZZ_CHECK(ProtocolEncode(&tx, kind, p, &again) == PROTOCOL_OK);
    FUZZ_CHECK(again.id == frame->id);
    FUZZ_CHECK(again.length == frame->length);
    FUZZ_CHECK(((again.flags ^ frame->flags) & HAL_CAN_FLAG_FD) == 0u);
    if (kind == PROTOCOL_FRAME_GYRO_FD) {
        /* slots past SampleCount are ignored on receive and sent as 0: the re-encoded frame
         * decodes to the same block */
        ProtocolRxState rx;
        ProtocolGyroBlock block;
        ProtocolCounterCheck verdict;
        FUZZ_CHECK(ProtocolRxInitialise(&rx) == PROTOCOL_OK);
        FUZZ_CHECK(ProtocolDecodeGyroFd(&rx, &again, &block, &verdict) == PROTOCOL_OK);
        FUZZ_CHECK(memcmp(&block, &p->gyroFd, sizeof(block)) == 0);
        FUZZ_CHECK(memcmp(again.data + 3, frame->data + 3, 5u) == 0); /* sequence, count */
        return;
    }
    FUZZ_CHECK(memcmp(again.data, frame->data, frame->length) == 0);
}

static void CheckAssembler(ProtocolClassicAssembler *assembler, const ProtocolGyroAxis *axis)
{
    ProtocolGyroBlock block;
    ProtocolTxState tx;
    HalCanFrame out;
    bool complete = true;
    const uint32_t incompleteBefore = assembler->incompleteSamples;
    FUZZ_CHECK(ProtocolClassicAssemblerAdd(assembler, axis, &block, &complete) == PROTOCOL_OK);
    FUZZ_CHECK(assembler->incompleteSamples - incompleteBefore <= 1u);
    FUZZ_CHECK(assembler->axesPresent <= 0x07u);
    if (complete) {
        FUZZ_CHECK(block.count == 1u);
        FUZZ_CHECK((uint8_t)(block.firstSequence & 0xFFu) == axis->sequenceLow);
        FUZZ_CHECK(!assembler->collecting);
        /* a completed sample is a valid GyroFd block */
        FUZZ_CHECK(ProtocolTxInitialise(&tx) == PROTOCOL_OK);
        FUZZ_CHECK(ProtocolEncodeGyroFd(&tx, &block, &out) == PROTOCOL_OK);
    } else {
        FUZZ_CHECK(assembler->collecting);
    }
}

ProtocolStatus FuzzDecodeAll(ProtocolRxState *rx, ProtocolClassicAssembler *assembler,
                             const HalCanFrame *frame)
{
    ProtocolFrameKind kind = PROTOCOL_FRAME_KIND_COUNT;
    ProtocolStatus idStatus;
    ProtocolStatus own = PROTOCOL_ERR_UNKNOWN_ID;
    ProtocolCounterCheck ownVerdict = E2E_P05_CHECK_ERROR;
    const bool extended = (frame->flags & HAL_CAN_FLAG_EXTENDED) != 0u;
    ProtocolRxState probe = *rx;
    ProtocolRxState viaDecode = *rx;
    ProtocolMessage message;
    ProtocolStatus decodeStatus;
    uint32_t k;

    /* identify only (an empty set of accepted kinds): nothing decoded, no counter touched */
    idStatus = ProtocolDecode(&probe, frame, 0u, &message);
    FUZZ_CHECK(memcmp(&probe, rx, sizeof(probe)) == 0);
    kind = message.kind;
    if (idStatus == PROTOCOL_ERR_WRONG_KIND) {
        FUZZ_CHECK(!extended);
        FUZZ_CHECK(kind < PROTOCOL_FRAME_KIND_COUNT);
        FUZZ_CHECK(IdOfKind(kind) == frame->id);
    } else {
        FUZZ_CHECK(idStatus == PROTOCOL_ERR_UNKNOWN_ID);
        FUZZ_CHECK(kind == PROTOCOL_FRAME_KIND_COUNT);
    }
    /* the tagged decode of every kind must agree with the frame's own decoder (checked below) */
    decodeStatus = ProtocolDecode(&viaDecode, frame, PROTOCOL_KINDS_ALL, &message);
    FUZZ_CHECK(message.kind == kind);
    for (k = 0u; k < (uint32_t)PROTOCOL_FRAME_KIND_COUNT; ++k) {
        const ProtocolFrameKind dk = (ProtocolFrameKind)k;
        ProtocolRxState before = *rx;
        ProtocolPayload p;
        ProtocolPayload sentinel;
        ProtocolCounterCheck verdict;
        ProtocolCounterCheck verdictSentinel;
        ProtocolStatus st;
        (void)memset(&p, 0xA5, sizeof(p));
        (void)memset(&verdict, 0x5A, sizeof(verdict));
        sentinel = p;
        verdictSentinel = verdict;
        st = ProtocolDecodeAs(rx, frame, dk, &p, &verdict);
        if (extended) {
            FUZZ_CHECK(st == PROTOCOL_ERR_UNKNOWN_ID);
        } else if (dk != kind) {
            FUZZ_CHECK(st == PROTOCOL_ERR_WRONG_KIND);
        } else {
            own = st;
            ownVerdict = verdict;
        }
        if (st == PROTOCOL_ERR_RANGE) {
            /* good CRC, a field out of range: the counter is taken (Profile 5), nothing else */
            FUZZ_CHECK(dk == kind);
            FUZZ_CHECK(memcmp(&sentinel, &p, sizeof(p)) == 0);
            FUZZ_CHECK((verdict == E2E_P05_CHECK_OK) || (verdict == E2E_P05_CHECK_OK_SOME_LOST) ||
                       (verdict == E2E_P05_CHECK_REPEATED) ||
                       (verdict == E2E_P05_CHECK_WRONG_SEQUENCE));
            FUZZ_CHECK(rx->counters[k].lastCounter == frame->data[2]);
            continue;
        }
        if (st != PROTOCOL_OK) {
            FUZZ_CHECK(st != PROTOCOL_ERR_NULL_POINTER);
            FUZZ_CHECK(st != PROTOCOL_ERR_INTERNAL);
            FUZZ_CHECK(memcmp(&before, rx, sizeof(before)) == 0);
            FUZZ_CHECK(memcmp(&sentinel, &p, sizeof(p)) == 0);
            FUZZ_CHECK(memcmp(&verdictSentinel, &verdict, sizeof(verdict)) == 0);
            continue;
        }
        FUZZ_CHECK(dk == kind);
        FUZZ_CHECK((verdict == E2E_P05_CHECK_OK) || (verdict == E2E_P05_CHECK_OK_SOME_LOST) ||
                   (verdict == E2E_P05_CHECK_REPEATED) ||
                   (verdict == E2E_P05_CHECK_WRONG_SEQUENCE));
        FUZZ_CHECK(rx->counters[k].lastCounter == frame->data[2]);
        CheckRoundTrip(dk, &p, frame);
        if ((dk == PROTOCOL_FRAME_GYRO_CLASSIC) && (assembler != NULL)) {
            CheckAssembler(assembler, &p.gyroClassic);
        }
    }
    FUZZ_CHECK(decodeStatus == own);
    FUZZ_CHECK(memcmp(&viaDecode, rx, sizeof(viaDecode)) == 0);
    if (own == PROTOCOL_OK) {
        FUZZ_CHECK(message.counter == ownVerdict);
        CheckRoundTrip(kind, &message.payload, frame);
    }
    return own;
}
