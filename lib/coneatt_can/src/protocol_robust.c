/*
 * protocol_robust.c — the RobustStatus frame (0x301, 48 B FD+BRS): the robust correction's
 * estimator read-out, see protocol.h and coneatt.dbc. Float-only conversions for the flight path
 * (no double arithmetic is generated from these: make stm32g4-check).
 *
 * Layout (bit offsets, little endian, every field byte aligned but gate/source):
 *   0 CRC 16 | 16 Counter 8 | 24 Gate 2 | 26 Source 2 | 28 reserved 4 | 32 SampleIndex u32 |
 *   64 KApplied s32 | 96 KSigma u32 | 128 KStatic s32 | 160 KStaticSigma u32 | 192 KCentre s32 |
 *   224 CentreResidK s32 | 256 BlocksCommitted u32 | 288 CentreEstimates u32 |
 *   320 RadialOffsetY s32 | 352 RadialOffsetZ s32
 */
#include "protocol.h"
#include "protocol_internal.h"

#include <stddef.h>
#include <string.h>

#define RB_FLAGS_BYTE    3u
#define RB_GATE_MASK     0x03u
#define RB_SOURCE_SHIFT  2u
#define RB_RESERVED_MASK 0xF0u
#define RB_WORDS         11u /* 32-bit fields from byte 4 on, to the frame's end */
#define RB_FIRST_WORD    4u
#define INT32_MAX_AS_F   2147483520.0f /* the largest float below 2^31 */
#define UINT32_BELOW_MAX 4294967040.0f /* the largest float below 2^32 - 1 */

static void PutWord(uint8_t *data, uint32_t word, uint32_t value)
{
    uint32_t at = RB_FIRST_WORD + 4u * word;
    data[at] = (uint8_t)(value & 0xFFu);
    data[at + 1u] = (uint8_t)((value >> 8) & 0xFFu);
    data[at + 2u] = (uint8_t)((value >> 16) & 0xFFu);
    data[at + 3u] = (uint8_t)((value >> 24) & 0xFFu);
}

static uint32_t GetWord(const uint8_t *data, uint32_t word)
{
    uint32_t at = RB_FIRST_WORD + 4u * word;
    return (uint32_t)data[at] | ((uint32_t)data[at + 1u] << 8) | ((uint32_t)data[at + 2u] << 16) |
           ((uint32_t)data[at + 3u] << 24);
}

/* two's complement without relying on an implementation-defined conversion */
static uint32_t FromSigned(int32_t v)
{
    uint32_t u;
    if (v >= 0) {
        u = (uint32_t)v;
    } else {
        int32_t magnitudeLess1 = -(v + 1); /* 0 .. INT32_MAX */
        u = ~(uint32_t)magnitudeLess1;
    }
    return u;
}

static int32_t ToSigned(uint32_t u)
{
    int32_t v;
    if (u <= 0x7FFFFFFFu) {
        v = (int32_t)u;
    } else {
        uint32_t magnitudeLess1 = ~u; /* 0 .. INT32_MAX */
        v = -(int32_t)magnitudeLess1 - 1;
    }
    return v;
}

static void Words(const ProtocolRobustStatus *r, uint32_t w[RB_WORDS])
{
    w[0] = r->sampleIndex;
    w[1] = FromSigned(r->kApplied);
    w[2] = r->kSigma;
    w[3] = FromSigned(r->kStatic);
    w[4] = r->kStaticSigma;
    w[5] = FromSigned(r->kCentre);
    w[6] = FromSigned(r->centreResidK);
    w[7] = r->blocksCommitted;
    w[8] = r->centreEstimates;
    w[9] = FromSigned(r->radialOffsetY);
    w[10] = FromSigned(r->radialOffsetZ);
}

ProtocolStatus ProtocolEncodeRobust(ProtocolTxState *tx, const ProtocolRobustStatus *robust,
                                    HalCanFrame *frame)
{
    uint32_t w[RB_WORDS];
    uint32_t i;
    if ((tx == NULL) || (robust == NULL) || (frame == NULL)) {
        return PROTOCOL_ERR_NULL_POINTER;
    }
    if ((robust->gate > 3u) || (robust->source > 3u)) {
        return PROTOCOL_ERR_RANGE;
    }
    ProtocolFrameBegin(PROTOCOL_FRAME_ROBUST, frame);
    frame->data[RB_FLAGS_BYTE] =
        (uint8_t)(robust->gate | (uint8_t)(robust->source << RB_SOURCE_SHIFT));
    Words(robust, w);
    for (i = 0u; i < RB_WORDS; ++i) {
        PutWord(frame->data, i, w[i]);
    }
    return ProtocolFrameFinish(tx, PROTOCOL_FRAME_ROBUST, frame);
}

ProtocolStatus ProtocolDecodeRobust(ProtocolRxState *rx, const HalCanFrame *frame,
                                    ProtocolRobustStatus *robust, ProtocolCounterCheck *counter)
{
    E2eP05CheckState newState;
    ProtocolCounterCheck verdict = E2E_P05_CHECK_ERROR;
    ProtocolRobustStatus out;
    ProtocolStatus result;
    uint8_t flags;

    if ((rx == NULL) || (frame == NULL) || (robust == NULL) || (counter == NULL)) {
        return PROTOCOL_ERR_NULL_POINTER;
    }
    result = ProtocolFrameCheck(rx, PROTOCOL_FRAME_ROBUST, frame, &newState, &verdict);
    if (result != PROTOCOL_OK) {
        return result;
    }
    flags = frame->data[RB_FLAGS_BYTE];
    if ((flags & RB_RESERVED_MASK) != 0u) {
        /* a good CRC: the counter is taken whatever the content (one rule, protocol.h) */
        return ProtocolRangeError(rx, PROTOCOL_FRAME_ROBUST, &newState, verdict, counter);
    }
    (void)memset(&out, 0, sizeof(out));
    out.gate = (uint8_t)(flags & RB_GATE_MASK);
    out.source = (uint8_t)((flags >> RB_SOURCE_SHIFT) & RB_GATE_MASK);
    out.sampleIndex = GetWord(frame->data, 0u);
    out.kApplied = ToSigned(GetWord(frame->data, 1u));
    out.kSigma = GetWord(frame->data, 2u);
    out.kStatic = ToSigned(GetWord(frame->data, 3u));
    out.kStaticSigma = GetWord(frame->data, 4u);
    out.kCentre = ToSigned(GetWord(frame->data, 5u));
    out.centreResidK = ToSigned(GetWord(frame->data, 6u));
    out.blocksCommitted = GetWord(frame->data, 7u);
    out.centreEstimates = GetWord(frame->data, 8u);
    out.radialOffsetY = ToSigned(GetWord(frame->data, 9u));
    out.radialOffsetZ = ToSigned(GetWord(frame->data, 10u));
    *robust = out;
    ProtocolFrameCommit(rx, PROTOCOL_FRAME_ROBUST, &newState, verdict, counter);
    return PROTOCOL_OK;
}

/* ---- conversions (float only) ---------------------------------------------------------------- */
ProtocolStatus ProtocolScaledCountsFromF(float value, float countsPerUnit, int32_t *counts)
{
    float scaled;
    if (counts == NULL) {
        return PROTOCOL_ERR_NULL_POINTER;
    }
    scaled = value * countsPerUnit;
    if (scaled != scaled) { /* NaN */
        *counts = 0;
        return PROTOCOL_ERR_RANGE;
    }
    if (scaled >= INT32_MAX_AS_F) {
        *counts = INT32_MAX;
        return PROTOCOL_ERR_RANGE;
    }
    if (scaled <= -INT32_MAX_AS_F) {
        *counts = -INT32_MAX;
        return PROTOCOL_ERR_RANGE;
    }
    *counts = (scaled >= 0.0f) ? (int32_t)(scaled + 0.5f) : -(int32_t)(0.5f - scaled);
    return PROTOCOL_OK;
}

ProtocolStatus ProtocolSigmaCountsFromF(float sigma, float countsPerUnit, uint32_t *counts)
{
    float scaled;
    if (counts == NULL) {
        return PROTOCOL_ERR_NULL_POINTER;
    }
    scaled = sigma * countsPerUnit;
    if (!(scaled >= 0.0f)) { /* negative ("none") or NaN */
        *counts = PROTOCOL_ROBUST_SIGMA_UNKNOWN;
        return PROTOCOL_OK;
    }
    if (scaled >= UINT32_BELOW_MAX) {
        *counts = PROTOCOL_ROBUST_SIGMA_UNKNOWN - 1u;
        return PROTOCOL_ERR_RANGE;
    }
    *counts = (uint32_t)(scaled + 0.5f);
    return PROTOCOL_OK;
}
