/*
 * stm32g4_fdcan_timing.c — the FDCAN's bit-timing search and DLC coding (stm32g4_fdcan_timing.h).
 */
#include "stm32g4_fdcan_timing.h"

const uint8_t stm32g4FdcanDlcToLength[16] = { 0u, 1u,  2u,  3u,  4u,  5u,  6u,  7u,
                                              8u, 12u, 16u, 20u, 24u, 32u, 48u, 64u };

bool Stm32g4FdcanLengthToDlc(uint8_t length, bool fd, uint32_t *dlc)
{
    uint32_t i;
    if (length <= 8u) {
        *dlc = length;
        return true;
    }
    if (!fd) {
        return false;
    }
    for (i = 9u; i < 16u; ++i) {
        if (stm32g4FdcanDlcToLength[i] == length) {
            *dlc = i;
            return true;
        }
    }
    return false;
}

bool Stm32g4FdcanTiming(uint32_t clockHz, uint32_t bitrate, uint32_t spPermille,
                        const Stm32g4FdcanLimits *limits, Stm32g4FdcanBitTiming *out)
{
    uint32_t prescaler;
    uint32_t bestError = 0xFFFFFFFFu;

    if (bitrate == 0u) {
        return false;
    }
    for (prescaler = 1u; prescaler <= limits->maxPrescaler; ++prescaler) {
        uint64_t perBit = (uint64_t)prescaler * bitrate;
        uint32_t tq;
        uint32_t samplePoint;
        uint32_t tseg1;
        uint32_t tseg2;
        uint32_t achieved;
        uint32_t error;

        if ((perBit > clockHz) || (((uint64_t)clockHz % perBit) != 0u)) {
            continue;
        }
        tq = (uint32_t)((uint64_t)clockHz / perBit);
        if ((tq < limits->minTq) || (tq > 1u + limits->maxTseg1 + limits->maxTseg2)) {
            continue;
        }
        samplePoint = (tq * spPermille + 500u) / 1000u; /* tq from the bit start */
        if (samplePoint < 2u) {
            samplePoint = 2u;
        }
        if (samplePoint > tq - 1u) {
            samplePoint = tq - 1u;
        }
        tseg1 = samplePoint - 1u;
        tseg2 = tq - samplePoint;
        if (tseg2 > limits->maxTseg2) {
            tseg2 = limits->maxTseg2;
            tseg1 = tq - 1u - tseg2;
        }
        if (tseg1 > limits->maxTseg1) {
            tseg1 = limits->maxTseg1;
            tseg2 = tq - 1u - tseg1;
        }
        if ((tseg1 < 1u) || (tseg2 < 1u) || (tseg1 > limits->maxTseg1) ||
            (tseg2 > limits->maxTseg2)) {
            continue;
        }
        achieved = (1000u * (1u + tseg1) + tq / 2u) / tq; /* permille */
        error = (achieved > spPermille) ? (achieved - spPermille) : (spPermille - achieved);
        if (error < bestError) {
            bestError = error;
            out->prescaler = prescaler;
            out->tseg1 = tseg1;
            out->tseg2 = tseg2;
            out->sjw = (tseg2 < limits->maxSjw) ? tseg2 : limits->maxSjw;
        }
    }
    return bestError != 0xFFFFFFFFu;
}
