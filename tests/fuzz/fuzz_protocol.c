/*
 * fuzz_protocol.c — the four protocol harnesses (gyro_fd, gyro_classic, command, telemetry).
 *
 * Input: frame records (fuzz_common.h) decoded one after the other with ONE receive state and one
 * GyroClassic assembler, so the E2E counter evaluation and the reassembly see sequences. Every
 * frame goes through FuzzDecodeAll: all seven decoders, their no-side-effect-on-error contract and
 * the decode -> encode round trip. The harnesses differ only in the frame kinds the record's
 * "default" identifier selectors stand for (the kinds the seed corpus is built from).
 */
#include "fuzz_common.h"
#include "fuzz_harnesses.h"

#define MAX_FRAMES_PER_INPUT 512u

static int RunFrames(const uint8_t *data, size_t size, ProtocolFrameKind a, ProtocolFrameKind b)
{
    FuzzReader reader;
    ProtocolRxState rx;
    ProtocolClassicAssembler assembler;
    HalCanFrame frame;
    uint8_t ctl = 0u;
    uint32_t n = 0u;
    FuzzReaderInitialise(&reader, data, size);
    FUZZ_CHECK(ProtocolRxInitialise(&rx) == PROTOCOL_OK);
    FUZZ_CHECK(ProtocolClassicAssemblerInitialise(&assembler) == PROTOCOL_OK);
    while ((n < MAX_FRAMES_PER_INPUT) && FuzzNextFrame(&reader, a, b, &frame, &ctl)) {
        (void)FuzzDecodeAll(&rx, &assembler, &frame);
        n++;
    }
    return 0;
}

int FuzzOne_gyro_fd(const uint8_t *data, size_t size)
{
    return RunFrames(data, size, PROTOCOL_FRAME_GYRO_FD, PROTOCOL_FRAME_GYRO_FD);
}

int FuzzOne_gyro_classic(const uint8_t *data, size_t size)
{
    return RunFrames(data, size, PROTOCOL_FRAME_GYRO_CLASSIC, PROTOCOL_FRAME_GYRO_CLASSIC);
}

int FuzzOne_command(const uint8_t *data, size_t size)
{
    return RunFrames(data, size, PROTOCOL_FRAME_COMMAND, PROTOCOL_FRAME_END_OF_RUN);
}

int FuzzOne_telemetry(const uint8_t *data, size_t size)
{
    return RunFrames(data, size, PROTOCOL_FRAME_ATTITUDE, PROTOCOL_FRAME_STATUS);
}
