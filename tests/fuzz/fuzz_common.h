/*
 * fuzz_common.h — shared pieces of the coneatt fuzz harnesses (tests/fuzz/fuzz_*.c).
 *
 * Every harness is a function `int FuzzOne_<name>(const uint8_t *data, size_t size)` (declared in
 * fuzz_harnesses.h). The same code runs in three places:
 *   - under libFuzzer (build/fuzz/<name>, clang -fsanitize=fuzzer,address,undefined): fuzz_entry.c
 *     turns it into LLVMFuzzerTestOneInput;
 *   - in the Unity test test_fuzz_regressions (make test, make check): every seed of the seed
 *     generator and every file under tests/fuzz/regressions/<name>/ is replayed through it;
 *   - in build/fuzz/seedgen, which writes the seed corpus (fuzz_seeds.c).
 * A harness checks the code's documented contracts as well as crash-freedom: a broken contract
 * calls FUZZ_CHECK's failure path, which prints the condition and aborts (a libFuzzer crash, a
 * failing Unity test).
 *
 * Frame records (the protocol, gyro-bus and firmware-app harnesses read their input as a
 * sequence of CAN frames, FuzzNextFrame):
 *   byte 0  ctl  bit 0  FUZZ_CTL_FIX_CRC  after the data bytes are read, bytes 0..1 get the
 *                                          AUTOSAR E2E P05 CRC for Data ID 0xC000 | id, so the
 *                                          decoder gets past its CRC check (the fuzzer still
 *                                          controls the alive counter, byte 2)
 *                bit 1  FUZZ_CTL_FD       HAL_CAN_FLAG_FD | HAL_CAN_FLAG_BRS
 *                bit 2  FUZZ_CTL_EXTENDED HAL_CAN_FLAG_EXTENDED
 *                bit 3  FUZZ_CTL_ALT      harness-specific (the app harness: 1 = gyro channel)
 *                bits 4..7 identifier:  0..6   the id of ProtocolFrameKind 0..6
 *                                       7..10  the harness's first default kind
 *                                       11..14 its second default kind
 *                                       15     a raw id: the next two bytes, little endian, & 0x7FF
 *   byte 1  len  0..64 as is; 65..255: the defined length of the id's frame kind (64 if none)
 *   then    len data bytes (zeros once the input is exhausted)
 * FuzzWriteFrame is the inverse (the seed generator wraps encoder output with it).
 */
#ifndef FUZZ_COMMON_H
#define FUZZ_COMMON_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "hal_can.h"
#include "protocol.h"

#define FUZZ_CTL_FIX_CRC  0x01u
#define FUZZ_CTL_FD       0x02u
#define FUZZ_CTL_EXTENDED 0x04u
#define FUZZ_CTL_ALT      0x08u
#define FUZZ_ID_SHIFT     4u
#define FUZZ_ID_DEFAULT_A 7u
#define FUZZ_ID_DEFAULT_B 11u
#define FUZZ_ID_RAW       15u
#define FUZZ_LEN_DEFINED  255u

/* Prints "fuzz check failed: <what> (file:line)" to stderr and aborts. */
void FuzzFail(const char *what, const char *file, int line);
#define FUZZ_CHECK(cond)                                                                           \
    do {                                                                                           \
        if (!(cond)) {                                                                             \
            FuzzFail(#cond, __FILE__, __LINE__);                                                   \
        }                                                                                          \
    } while (0)

/* A cursor over the input: reads past the end give zeros; FuzzReaderDone tells the end. */
typedef struct {
    const uint8_t *data;
    size_t size;
    size_t pos;
} FuzzReader;

void FuzzReaderInitialise(FuzzReader *r, const uint8_t *data, size_t size);
bool FuzzReaderDone(const FuzzReader *r);
uint8_t FuzzReadU8(FuzzReader *r);
uint16_t FuzzReadU16(FuzzReader *r); /* little endian */
uint32_t FuzzReadU32(FuzzReader *r); /* little endian */
float FuzzRead_f32(FuzzReader *r);   /* raw IEEE-754 bits, little endian: NaN, Inf included */
double FuzzRead_f64(FuzzReader *r);

/* Reads one frame record (see above) into *frame; *ctl gets the control byte. False when the
 * input was already exhausted (nothing read). */
bool FuzzNextFrame(FuzzReader *r, ProtocolFrameKind defaultA, ProtocolFrameKind defaultB,
                   HalCanFrame *frame, uint8_t *ctl);

/* Appends one frame record for *frame to buf (capacity cap) at *len: the identifier as its frame
 * kind's selector (or raw), the exact length, the frame's flags, extra bits of ctl (e.g.
 * FUZZ_CTL_FIX_CRC, FUZZ_CTL_ALT). False when it does not fit. */
bool FuzzWriteFrame(uint8_t *buf, size_t cap, size_t *len, const HalCanFrame *frame, uint8_t ctl);

/* Frame kind of a coneatt identifier, or PROTOCOL_FRAME_KIND_COUNT. */
ProtocolFrameKind FuzzKindOfId(uint32_t id);

/* The protocol oracle used by several harnesses: runs *frame through ProtocolIdentify and all
 * seven decoders with the receive state *rx and checks the decoders' contracts:
 *   - a decoder of another kind returns PROTOCOL_ERR_WRONG_KIND (or UNKNOWN_ID for an extended
 *     id) and touches nothing;
 *   - on any error the payload and the counter verdict are not written and *rx is unchanged;
 *   - on PROTOCOL_OK the payload is in range, and re-encoding it with the alive counter of
 *     byte 2 gives back exactly the received identifier, length, FD flag and bytes (so the
 *     decoder accepted nothing the encoder cannot produce: no ignored reserved bit, no lost
 *     field).
 * Decoded GyroClassic axes go into *assembler (ProtocolClassicAssemblerAdd, checked too).
 * Returns the status of the decoder of the frame's own kind (PROTOCOL_ERR_UNKNOWN_ID if none). */
ProtocolStatus FuzzDecodeAll(ProtocolRxState *rx, ProtocolClassicAssembler *assembler,
                             const HalCanFrame *frame);

#endif /* FUZZ_COMMON_H */
