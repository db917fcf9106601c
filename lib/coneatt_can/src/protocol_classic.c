/*
 * protocol_classic.c — GyroClassic reassembly: three axis frames -> one sample, see protocol.h.
 */
#include "protocol.h"
#include "protocol_internal.h"

#include <stddef.h>
#include <string.h>

/* ---- GyroClassic reassembly ------------------------------------------------------------ */
ProtocolStatus ProtocolClassicAssemblerInitialise(ProtocolClassicAssembler *assembler)
{
    if (assembler == NULL) {
        return PROTOCOL_ERR_NULL_POINTER;
    }
    (void)memset(assembler, 0, sizeof(*assembler));
    return PROTOCOL_OK;
}

static uint32_t UnwrapSequence(const ProtocolClassicAssembler *assembler, uint8_t low)
{
    uint32_t expected;
    int32_t delta;
    int64_t unwrapped;
    if (!assembler->haveSequence) {
        return low;
    }
    expected = assembler->lastSequence + 1u;
    delta = (int32_t)(int8_t)(uint8_t)(low - (uint8_t)(expected & 0xFFu));
    unwrapped = (int64_t)expected + delta;
    return (uint32_t)unwrapped; /* modulo 2^32: the sequence wraps */
}

ProtocolStatus ProtocolClassicAssemblerAdd(ProtocolClassicAssembler *assembler,
                                           const ProtocolGyroAxis *axis, ProtocolGyroBlock *block,
                                           bool *complete)
{
    uint32_t sequence;
    uint8_t bit;

    if ((assembler == NULL) || (axis == NULL) || (block == NULL) || (complete == NULL)) {
        return PROTOCOL_ERR_NULL_POINTER;
    }
    if (!ProtocolGyroAxisValid(axis)) {
        return PROTOCOL_ERR_RANGE;
    }
    *complete = false;
    sequence =
        assembler->collecting ? assembler->sequence : UnwrapSequence(assembler, axis->sequenceLow);
    if (assembler->collecting && ((uint8_t)(sequence & 0xFFu) != axis->sequenceLow)) {
        /* a new sample started before the previous one was complete */
        assembler->incompleteSamples++;
        assembler->collecting = false;
        sequence = UnwrapSequence(assembler, axis->sequenceLow);
    }
    if (!assembler->collecting) {
        assembler->collecting = true;
        assembler->sequence = sequence;
        assembler->axesPresent = 0u;
        assembler->flags = 0u;
        assembler->rate[0] = 0;
        assembler->rate[1] = 0;
        assembler->rate[2] = 0;
        assembler->haveSequence = true;
        assembler->lastSequence = sequence;
    }
    bit = (uint8_t)(1u << axis->axis);
    if ((assembler->axesPresent & bit) != 0u) {
        assembler->repeatedAxes++;
    }
    assembler->axesPresent = (uint8_t)(assembler->axesPresent | bit);
    assembler->rate[axis->axis] = axis->rate;
    if ((axis->flags & PROTOCOL_GYRO_SAT_X) != 0u) {
        assembler->flags = (uint8_t)(assembler->flags | bit);
    }
    if ((axis->flags & PROTOCOL_GYRO_FAULT) != 0u) {
        assembler->flags = (uint8_t)(assembler->flags | PROTOCOL_GYRO_FAULT);
    }
    if (assembler->axesPresent == 0x07u) {
        (void)memset(block, 0, sizeof(*block));
        block->firstSequence = assembler->sequence;
        block->count = 1u;
        block->rate[0][0] = assembler->rate[0];
        block->rate[0][1] = assembler->rate[1];
        block->rate[0][2] = assembler->rate[2];
        block->flags[0] = assembler->flags;
        assembler->collecting = false;
        *complete = true;
    }
    return PROTOCOL_OK;
}
