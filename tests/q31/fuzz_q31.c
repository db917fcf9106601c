/*
 * fuzz_q31.c — the fuzz harness of the q31 twin: its public API on fuzzed settings, rates, call
 * order and corrupted states. Built two ways:
 *   - `make q31-fuzz`: a libFuzzer binary (clang, ASan + UBSan, -fno-sanitize-recover), run for
 *     Q31_FUZZ_SECONDS (60) s, crashes kept in build/q31/fuzz/;
 *   - test_q31_fuzz (Unity, part of `make test`, and of `make check` with ASan + UBSan): the same
 *     harness on 20,000 inputs from a fixed xorshift stream.
 *
 * Input: byte 0 says which settings fields come from the input (bit 0 sampleRateHz, 1 initial
 * cone, 2 correction, 3 referenceNutation, 4 nutationLimit, 5 minRadialRate, 6 maxRate), each then
 * read as a raw uint32/int32; then operations, one byte each (+ operands): 0 a sample of three raw
 * int32, 1 a sample of three int16·2^10 (±32 rad/s), 2 the last sample again, 3 eq. (3)/(4) on raw
 * values, 4 flip one byte of the state (a corrupted state), 5 a getter.
 * Contracts checked (coneatt_q31.h): settings accepted, or refused with INVALID_SETTINGS and the
 * state untouched; every ConeattUpdate_q31 returns OK, INPUT_RANGE, SINGULAR_NUTATION or (on a
 * corrupted state) NOT_INITIALISED, never NON_FINITE_INPUT; every error leaves the state byte for
 * byte as it was; an OK sample advances the step phase 0 → 1 → 2 → 1 and the sample index by two
 * on a completed step; the getters succeed exactly when the state is valid.
 */
#include "fuzz_q31.h"

#include <stdlib.h>
#include <string.h>

#include "coneatt.h"

typedef struct {
    const uint8_t *data;
    size_t size;
    size_t pos;
} Reader;

static uint8_t ReadU8(Reader *r)
{
    return (r->pos < r->size) ? r->data[r->pos++] : 0u;
}

static uint32_t ReadU32(Reader *r)
{
    uint32_t v = 0u;
    uint32_t i;
    for (i = 0u; i < 4u; i++) {
        v |= (uint32_t)ReadU8(r) << (8u * i);
    }
    return v;
}

static int32_t ReadI32(Reader *r)
{
    const uint32_t u = ReadU32(r);
    return (u <= (uint32_t)INT32_MAX) ? (int32_t)u : (-(int32_t)(~u) - 1);
}

static int16_t ReadI16(Reader *r)
{
    const uint32_t u = (uint32_t)ReadU8(r) | ((uint32_t)ReadU8(r) << 8);
    return (int16_t)((u <= 0x7FFFu) ? (int32_t)u : ((int32_t)u - 65536));
}

/* the harness fails by aborting: libFuzzer and the Unity test both see it */
static void Check(int holds)
{
    if (!holds) {
        abort();
    }
}

int Q31FuzzOne(const uint8_t *data, size_t size)
{
    Reader r;
    ConeattSettings_q31 s = coneattSettingsDefault_q31;
    ConeattState_q31 st;
    ConeattState_q31 before;
    ConeattVector3_q31 last = { 0, 0, 0 };
    uint32_t fields;
    uint32_t op;
    int corrupted = 0;
    ConeattStatus status;
    r.data = data;
    r.size = size;
    r.pos = 0u;
    fields = ReadU8(&r);
    if ((fields & 1u) != 0u) {
        s.sampleRateHz = ReadU32(&r);
    }
    if ((fields & 2u) != 0u) {
        s.initial.precession = ReadU32(&r);
        s.initial.nutation = ReadU32(&r);
        s.initial.spin = ReadU32(&r);
    }
    if ((fields & 4u) != 0u) {
        s.correction = (ConeattCorrection)ReadU8(&r);
    }
    if ((fields & 8u) != 0u) {
        s.referenceNutation = ReadU32(&r);
    }
    if ((fields & 16u) != 0u) {
        s.nutationLimit = ReadU32(&r);
    }
    if ((fields & 32u) != 0u) {
        s.minRadialRate = ReadI32(&r);
    }
    if ((fields & 64u) != 0u) {
        s.maxRate = ReadI32(&r);
    }
    memset(&st, 0x5A, sizeof st);
    /* an uninitialised state is refused and left alone */
    memcpy(&before, &st, sizeof st);
    Check(ConeattUpdate_q31(&st, &last) == CONEATT_ERR_NOT_INITIALISED);
    Check(memcmp(&before, &st, sizeof st) == 0);
    status = ConeattInitialise_q31(&st, &s);
    if (status != CONEATT_OK) {
        Check(status == CONEATT_ERR_INVALID_SETTINGS);
        Check(memcmp(&before, &st, sizeof st) == 0);
        return 0;
    }
    for (op = 0u; op < 4096u && r.pos < r.size; op++) {
        const uint8_t code = (uint8_t)(ReadU8(&r) % 6u);
        ConeattVector3_q31 w = last;
        if (code == 0u) {
            w.x = ReadI32(&r);
            w.y = ReadI32(&r);
            w.z = ReadI32(&r);
        } else if (code == 1u) {
            w.x = (int32_t)ReadI16(&r) * 1024;
            w.y = (int32_t)ReadI16(&r) * 1024;
            w.z = (int32_t)ReadI16(&r) * 1024;
        } else if (code == 3u) {
            ConeattCone_q31 ang;
            ConeattConeRates_q31 cr;
            ConeattVector3_q31 body;
            ConeattStatus e3;
            ConeattStatus e4;
            ang.precession = ReadU32(&r);
            ang.nutation = ReadU32(&r);
            ang.spin = ReadU32(&r);
            cr.precession = ReadI32(&r);
            cr.nutation = ReadI32(&r);
            cr.spin = ReadI32(&r);
            e3 = ConeattBodyRatesFromCone_q31(&ang, &cr, &body);
            Check(e3 == CONEATT_OK || e3 == CONEATT_ERR_INPUT_RANGE);
            e4 = ConeattConeRatesFromBody_q31(&ang, &w, ReadI32(&r), &cr);
            Check(e4 == CONEATT_OK || e4 == CONEATT_ERR_INPUT_RANGE ||
                  e4 == CONEATT_ERR_SINGULAR_NUTATION);
            continue;
        } else if (code == 4u) {
            const uint32_t at = ReadU8(&r) % (uint32_t)sizeof st;
            ((uint8_t *)&st)[at] ^= (uint8_t)(ReadU8(&r) | 1u);
            corrupted = 1;
            continue;
        } else if (code == 5u) {
            ConeattAttitude_q31 att;
            ConeattAngle_q31 corr;
            uint32_t skips;
            const ConeattStatus ga = ConeattGetAttitude_q31(&st, &att);
            const ConeattStatus gc = ConeattGetRollCorrection_q31(&st, &corr, &skips);
            Check(ga == gc);
            Check(ga == CONEATT_OK || (corrupted && ga == CONEATT_ERR_NOT_INITIALISED));
            continue;
        } else {
            /* code 2: the last sample again */
        }
        memcpy(&before, &st, sizeof st);
        status = ConeattUpdate_q31(&st, &w);
        if (status == CONEATT_OK) {
            Check(st.samplesInStep >= 1u && st.samplesInStep <= 2u);
            if (before.samplesInStep == 2u) {
                Check(st.samplesInStep == 1u);
                Check(st.sampleIndex == before.sampleIndex + 2u);
            } else {
                Check(st.samplesInStep == before.samplesInStep + 1u);
                Check(st.sampleIndex == before.sampleIndex);
            }
            last = w;
        } else {
            Check(status == CONEATT_ERR_INPUT_RANGE || status == CONEATT_ERR_SINGULAR_NUTATION ||
                  (corrupted && status == CONEATT_ERR_NOT_INITIALISED));
            Check(memcmp(&before, &st, sizeof st) == 0);
        }
    }
    Check(ConeattUpdate_q31(NULL, &last) == CONEATT_ERR_NULL_POINTER);
    return 0;
}
