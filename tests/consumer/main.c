/*
 * tests/consumer/main.c — a firmware team's program that takes coneatt as a dependency (not part
 * of the library). It is built four ways by tests/py/test_consumer.py: CMake add_subdirectory for
 * the host, CMake with lib/coneatt/cmake/arm-none-eabi.cmake for Cortex-M4F (run under QEMU
 * mps2-an386), pkg-config against `make install`, and find_package(coneatt) against the same
 * install. The project's own Makefile builds it as build/host/consumer/consumer_ref, the
 * reference every other build must reproduce.
 *
 * It runs the paper's static cone, eq. (2): α = 5°, Ω = 180 °/s, ω0 = 1440 °/s at 1 kHz for 1 s,
 * with a longitudinal scale error k = 1e-3 and the paper's correction, and prints the attitude,
 * then the same attitude as a CAN Attitude frame from the frame codec library (lib/coneatt_can):
 *     consumer.<quantity> real <value>        (%.9g)
 *     consumer.attitude_frame hex <bytes>
 * framed by "consumer begin <version>" and "consumer end". Exit status: 0, or 1 when a library
 * call failed or the header and the linked library disagree on the version.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>

#include "coneatt.h"
#include "protocol.h"

#define DEG     0.0174532925199432957692f
#define SAMPLES 1001u

static void PrintReal(const char *quantity, double value)
{
    printf("consumer.%s real %.9g\n", quantity, value);
}

int main(void)
{
    const float alpha = 5.0f * DEG;
    const float omega = 180.0f * DEG;
    const float spin = 1440.0f * DEG;
    const float fs = 1000.0f;
    ConeattSettings_f32 cfg = coneattSettingsDefault_f32;
    ConeattState_f32 st;
    ConeattAttitude_f32 att;
    ProtocolTxState tx;
    ProtocolAttitude frameAtt = { 0 };
    HalCanFrame frame;
    uint32_t k;
    if (ConeattVersion() != CONEATT_VERSION) {
        printf("consumer: header version %lu, library %lu\n", (unsigned long)CONEATT_VERSION,
               (unsigned long)ConeattVersion());
        return 1;
    }
    printf("consumer begin %s\n", ConeattVersionString());
    cfg.sampleRateHz = fs;
    cfg.initial.nutation = alpha;
    cfg.referenceNutationRad = alpha;
    cfg.correction = CONEATT_CORRECTION_PAPER;
    if (ConeattInitialise_f32(&st, &cfg) != CONEATT_OK) {
        printf("consumer: ConeattInitialise_f32 failed\n");
        return 1;
    }
    for (k = 0u; k < SAMPLES; ++k) {
        const float t = (float)k / fs;
        const float phase = (omega - spin) * t;
        ConeattVector3_f32 w;
        ConeattStatus s;
        w.x = (omega * (cosf(alpha) - 1.0f) + spin) * 1.001f;
        w.y = -omega * cosf(phase) * sinf(alpha);
        w.z = -omega * sinf(phase) * sinf(alpha);
        s = ConeattUpdate_f32(&st, &w);
        if (s != CONEATT_OK) {
            printf("consumer: ConeattUpdate_f32: %s at sample %lu\n", ConeattStatusName(s),
                   (unsigned long)k);
            return 1;
        }
    }
    if (ConeattGetAttitude_f32(&st, &att) != CONEATT_OK) {
        printf("consumer: ConeattGetAttitude_f32 failed\n");
        return 1;
    }
    PrintReal("sample_index", (double)att.sampleIndex);
    PrintReal("precession_rad", ConeattAngleToDouble_f32(&att.precession));
    PrintReal("nutation_rad", (double)att.nutation);
    PrintReal("spin_rad", ConeattAngleToDouble_f32(&att.spin));
    frameAtt.correctionMode = (uint8_t)CONEATT_CORRECTION_PAPER;
    frameAtt.sampleIndex = att.sampleIndex;
    if (ProtocolAngle64FromParts(att.precession.revolutions, att.precession.angle,
                                 att.precession.angleLow, &frameAtt.precession) != PROTOCOL_OK ||
        ProtocolAngle64FromParts(att.spin.revolutions, att.spin.angle, att.spin.angleLow,
                                 &frameAtt.spin) != PROTOCOL_OK ||
        ProtocolAngle32FromRadF(att.nutation, &frameAtt.nutation) != PROTOCOL_OK ||
        ProtocolTxInitialise(&tx) != PROTOCOL_OK ||
        ProtocolEncodeAttitude(&tx, &frameAtt, &frame) != PROTOCOL_OK) {
        printf("consumer: encoding the Attitude frame failed\n");
        return 1;
    }
    printf("consumer.attitude_frame hex ");
    for (k = 0u; k < (uint32_t)frame.length; ++k) {
        printf("%02x", (unsigned)frame.data[k]);
    }
    printf("\n");
    printf("consumer end\n");
    return 0;
}
