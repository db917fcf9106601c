/*
 * fw_test_frames.h — helpers shared by the firmware unit tests (test_fw_app.c, test_fw_commands.c):
 * decode the last Attitude / Status frame the app handed to HalCanSend, asserting that it decodes.
 * Test-only; include after unity.h and app.h.
 */
#ifndef FW_TEST_FRAMES_H
#define FW_TEST_FRAMES_H

/* The last frame the app sent on slot `slot` (0 attitude, 1 status), decoded as `kind`. */
static inline ProtocolPayload SentPayload(const App *a, uint32_t slot, ProtocolFrameKind kind)
{
    ProtocolRxState rx;
    ProtocolPayload p;
    ProtocolCounterCheck v;
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolRxInitialise(&rx));
    TEST_ASSERT_EQUAL(PROTOCOL_OK, ProtocolDecodeAs(&rx, &a->lastSent[slot], kind, &p, &v));
    return p;
}

static inline ProtocolAttitude SentAttitude(const App *a)
{
    return SentPayload(a, 0u, PROTOCOL_FRAME_ATTITUDE).attitude;
}

static inline ProtocolStatusFrame SentStatus(const App *a)
{
    return SentPayload(a, 1u, PROTOCOL_FRAME_STATUS).status;
}

#endif /* FW_TEST_FRAMES_H */
