/*
 * fuzz_seed_writer.h — what the seed corpus (fuzz_seeds.c) is written with: the seed buffer and
 * its writers (bytes, numbers, text, frames in the harness input format), and real frames of the
 * paper's static cone (eq. 2) and of a ground station's commands, made by the protocol's own
 * encoders. Test-only (fuzz_seed_writer.c).
 */
#ifndef FUZZ_SEED_WRITER_H
#define FUZZ_SEED_WRITER_H

#include <stddef.h>
#include <stdint.h>

#include "fuzz_common.h"
#include "fuzz_harnesses.h"

#define SEED_CAP 65536u
#define PI_D     3.14159265358979323846
#define DEG_D    (PI_D / 180.0)

typedef struct {
    uint8_t buf[SEED_CAP];
    size_t len;
    const char *harness;
    uint32_t count;
    FuzzSeedSink sink;
    void *ctx;
} Seed;

void SeedBegin(Seed *s);
void SeedEmit(Seed *s);
void SeedPutU8(Seed *s, uint8_t v);
void SeedPutU16(Seed *s, uint16_t v);
void SeedPutU32(Seed *s, uint32_t v);
void SeedPutF32(Seed *s, float f);
void SeedPutF64(Seed *s, double d);
void SeedPutText(Seed *s, const char *text);
void SeedPutFrame(Seed *s, const HalCanFrame *frame, uint8_t ctl);
void SeedConeRates(double t, double w[3]);
int32_t SeedCounts(double radps);
void SeedConeBlock(uint32_t first, uint8_t count, ProtocolGyroBlock *b);
void SeedGyroFdFrames(Seed *s, ProtocolTxState *tx, uint32_t firstSeq, uint32_t frames,
                      uint8_t ctl);
void SeedGyroClassicFrames(Seed *s, ProtocolTxState *tx, uint32_t firstSeq, uint32_t samples,
                           uint8_t ctl);
void SeedCommandFrame(Seed *s, ProtocolTxState *tx, const ProtocolCommand *cmd, uint8_t ctl);
ProtocolCommand SeedCommand(uint8_t code);
void SeedEndOfRunFrame(Seed *s, ProtocolTxState *tx, uint32_t samplesSent, uint8_t ctl);
void SeedTelemetryFrames(Seed *s, ProtocolTxState *tx, uint32_t index, uint8_t ctl);

#endif /* FUZZ_SEED_WRITER_H */
