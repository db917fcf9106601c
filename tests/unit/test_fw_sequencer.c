/*
 * test_fw_sequencer.c — the firmware's gyro sample sequence policy (firmware/sample_sequencer.c)
 * with plain values: no CAN, no HAL mocks, no library. Expected values are written from the policy
 * in sample_sequencer.h (linear interpolation between the neighbours of a gap).
 */
#include <stdbool.h>
#include <stdint.h>
#include <string.h>

#include "sample_sequencer.h"
#include "unity.h"

static Sequencer seq;
/* what the last PushFeed offered: the x of each offer, whether it was a substitute, how many */
static float out[16];
static bool subs[16];
static uint32_t n;

static void Start(uint32_t maxGap, uint32_t resyncAfter)
{
    SequencerSettings s;
    s.maxGapFillSamples = maxGap;
    s.resyncAfterOutOfOrder = resyncAfter;
    SequencerInitialise(&seq, &s);
}

void setUp(void)
{
    Start(4u, 3u);
}
void tearDown(void) {}

static ConeattVector3_f32 V(float x)
{
    ConeattVector3_f32 v;
    v.x = x;
    v.y = 2.0f * x;
    v.z = -x;
    return v;
}

/* Pushes one good sample with rates V(x) and feeds everything offered; the library accepts all.
 * Returns the plan; out[] gets the x of every offer (substitutes marked by subs[]), n the count. */
static SequencerPlan PushFeed(uint32_t sequence, float x)
{
    const ConeattVector3_f32 r = V(x);
    ConeattVector3_f32 got;
    bool substitute = false;
    SequencerPlan plan = SequencerPush(&seq, sequence, false, &r);
    n = 0u;
    while (SequencerNext(&seq, &got, &substitute)) {
        TEST_ASSERT_TRUE(n < 16u);
        TEST_ASSERT_EQUAL_FLOAT(2.0f * got.x, got.y);
        TEST_ASSERT_EQUAL_FLOAT(-got.x, got.z);
        out[n] = got.x;
        subs[n] = substitute;
        n++;
        SequencerDone(&seq, true);
    }
    return plan;
}

/* Pushes without feeding (fault: the sensor flagged the sample invalid). */
static SequencerPlan Push(uint32_t sequence, bool fault, float x)
{
    const ConeattVector3_f32 r = V(x);
    return SequencerPush(&seq, sequence, fault, &r);
}

/* The next offer (rates dropped): true if there is one, *substitute as offered. */
static bool Offered(bool *substitute)
{
    ConeattVector3_f32 got;
    return SequencerNext(&seq, &got, substitute);
}

void test_in_order_samples_are_fed_once_each(void)
{
    uint32_t i;
    for (i = 0u; i < 5u; ++i) {
        SequencerPlan p = PushFeed(100u + i, (float)i);
        TEST_ASSERT_TRUE(p.feed);
        TEST_ASSERT_EQUAL_UINT32(0u, p.lost);
        TEST_ASSERT_EQUAL_UINT32(0u, p.fills);
        TEST_ASSERT_FALSE(p.duplicate || p.outOfOrder || p.resync || p.largeGap);
        TEST_ASSERT_EQUAL_UINT32(1u, n);
        TEST_ASSERT_EQUAL_FLOAT((float)i, out[0]);
        TEST_ASSERT_FALSE(subs[0]);
    }
    TEST_ASSERT_TRUE(seq.haveLast);
    TEST_ASSERT_EQUAL_UINT32(104u, seq.lastSequence);
}

void test_gap_is_filled_by_linear_interpolation_before_the_sample(void)
{
    SequencerPlan p;
    (void)PushFeed(10u, 0.0f);
    p = PushFeed(14u, 8.0f); /* 11, 12, 13 lost */
    TEST_ASSERT_EQUAL_UINT32(3u, p.lost);
    TEST_ASSERT_EQUAL_UINT32(3u, p.fills);
    TEST_ASSERT_FALSE(p.largeGap);
    TEST_ASSERT_EQUAL_UINT32(4u, n);
    TEST_ASSERT_EQUAL_FLOAT(2.0f, out[0]); /* 0 + (8 - 0)·1/4 */
    TEST_ASSERT_EQUAL_FLOAT(4.0f, out[1]);
    TEST_ASSERT_EQUAL_FLOAT(6.0f, out[2]);
    TEST_ASSERT_EQUAL_FLOAT(8.0f, out[3]); /* then the sample itself */
    TEST_ASSERT_TRUE(subs[0] && subs[1] && subs[2]);
    TEST_ASSERT_FALSE(subs[3]);
    TEST_ASSERT_EQUAL_UINT32(14u, seq.lastSequence);
}

void test_gap_longer_than_the_limit_is_not_filled(void)
{
    SequencerPlan p;
    (void)PushFeed(0u, 1.0f);
    p = PushFeed(6u, 3.0f); /* 5 lost > 4: believed once 3 in a row (resyncAfter) continue it */
    TEST_ASSERT_TRUE(p.heldAhead && !p.feed && !p.largeGap);
    TEST_ASSERT_EQUAL_UINT32(0u, n);
    p = PushFeed(7u, 3.0f);
    TEST_ASSERT_TRUE(p.heldAhead && !p.feed);
    p = PushFeed(8u, 3.0f); /* the third: confirmed, 1..7 lost (6, 7 dropped while held) */
    TEST_ASSERT_TRUE(p.largeGap && !p.heldAhead);
    TEST_ASSERT_EQUAL_UINT32(7u, p.lost);
    TEST_ASSERT_EQUAL_UINT32(0u, p.fills);
    TEST_ASSERT_EQUAL_UINT32(1u, n);
    TEST_ASSERT_EQUAL_FLOAT(3.0f, out[0]);
    TEST_ASSERT_EQUAL_UINT32(8u, seq.lastSequence);
    /* a gap exactly at the limit is filled at once */
    p = PushFeed(13u, 8.0f);
    TEST_ASSERT_FALSE(p.largeGap);
    TEST_ASSERT_EQUAL_UINT32(4u, p.fills);
    TEST_ASSERT_EQUAL_UINT32(5u, n);
}

/* A frame delivered early (seen on vcan under a flood: 3 GyroFd frames 365 samples ahead arrived
 * before the 73 frames between), or one forged far ahead: dropped, the stream goes on where it
 * was, and the early samples' slots are filled when the stream reaches them. (Failed before: the
 * jump was adopted at once, the late frames were then behind, dropped, and the gap was never
 * filled: the time base broke, 1,157 deg of attitude error in test_e2e_hostile.) */
void test_a_far_jump_not_continued_is_not_believed(void)
{
    SequencerPlan p;
    uint32_t i;
    (void)PushFeed(100u, 1.0f);
    for (i = 0u; i < 2u; ++i) { /* 2 early samples far ahead (resyncAfter = 3) */
        p = PushFeed(500u + i, 9.0f);
        TEST_ASSERT_TRUE(p.heldAhead && !p.feed);
        TEST_ASSERT_EQUAL_UINT32(0u, p.lost);
    }
    p = PushFeed(101u, 2.0f); /* the stream resumes where it was */
    TEST_ASSERT_TRUE(p.feed && !p.largeGap && !p.outOfOrder);
    TEST_ASSERT_EQUAL_UINT32(0u, p.lost);
    TEST_ASSERT_EQUAL_UINT32(1u, n);
    TEST_ASSERT_EQUAL_UINT32(101u, seq.lastSequence);
    p = PushFeed(500u, 9.0f); /* a new run of the far jump starts from one again */
    TEST_ASSERT_TRUE(p.heldAhead);
    p = PushFeed(102u, 3.0f);
    TEST_ASSERT_TRUE(p.feed && (p.lost == 0u));
    /* non-consecutive far samples never confirm each other */
    p = PushFeed(600u, 9.0f);
    TEST_ASSERT_TRUE(p.heldAhead);
    p = PushFeed(700u, 9.0f);
    TEST_ASSERT_TRUE(p.heldAhead);
    p = PushFeed(800u, 9.0f);
    TEST_ASSERT_TRUE(p.heldAhead && !p.largeGap);
    TEST_ASSERT_EQUAL_UINT32(102u, seq.lastSequence);
}

void test_duplicates_and_out_of_order_samples_are_dropped(void)
{
    SequencerPlan p;
    (void)PushFeed(5u, 1.0f);
    (void)PushFeed(6u, 2.0f);
    p = PushFeed(6u, 9.0f);
    TEST_ASSERT_TRUE(p.duplicate);
    TEST_ASSERT_FALSE(p.feed);
    TEST_ASSERT_EQUAL_UINT32(0u, n);
    p = PushFeed(4u, 9.0f);
    TEST_ASSERT_TRUE(p.outOfOrder);
    TEST_ASSERT_FALSE(p.resync || p.feed);
    TEST_ASSERT_EQUAL_UINT32(0u, n);
    /* the stream goes on where it was */
    p = PushFeed(7u, 3.0f);
    TEST_ASSERT_TRUE(p.feed);
    TEST_ASSERT_EQUAL_UINT32(0u, p.lost);
    TEST_ASSERT_EQUAL_FLOAT(3.0f, out[0]);
}

/* Issue 11 item 4: a run of backward samples (a replay of old frames looks exactly like a
 * restarted source) is reported once as a resync but never adopted: nothing of it is fed, the
 * stream goes on where it was and nothing is declared lost. (Failed before: the third backward
 * sample was fed as the start of a new stream and lastSequence jumped back to 5.) */
void test_backward_run_is_reported_never_adopted(void)
{
    SequencerPlan p;
    uint32_t i;
    (void)PushFeed(1000u, 1.0f);
    p = PushFeed(3u, 2.0f);
    TEST_ASSERT_TRUE(p.outOfOrder && !p.resync && !p.feed);
    p = PushFeed(4u, 2.0f);
    TEST_ASSERT_TRUE(p.outOfOrder && !p.resync && !p.feed);
    p = PushFeed(5u, 5.0f); /* the third in a row (resyncAfter = 3): reported */
    TEST_ASSERT_TRUE(p.outOfOrder && p.resync);
    TEST_ASSERT_FALSE(p.feed);
    TEST_ASSERT_EQUAL_UINT32(0u, n);
    TEST_ASSERT_EQUAL_UINT32(1000u, seq.lastSequence);
    for (i = 6u; i < 20u; ++i) { /* a long replay is reported once only */
        p = PushFeed(i, 5.0f);
        TEST_ASSERT_TRUE(p.outOfOrder && !p.resync && !p.feed);
    }
    p = PushFeed(1001u, 6.0f); /* the live stream continues */
    TEST_ASSERT_TRUE(p.feed && !p.outOfOrder);
    TEST_ASSERT_EQUAL_UINT32(0u, p.lost);
    TEST_ASSERT_EQUAL_UINT32(1u, n);
    TEST_ASSERT_EQUAL_FLOAT(6.0f, out[0]);
}

void test_sequence_numbers_wrap_at_2_pow_32(void)
{
    SequencerPlan p;
    (void)PushFeed(0xFFFFFFFEu, 0.0f);
    p = PushFeed(1u, 6.0f); /* 0xFFFFFFFF and 0 lost */
    TEST_ASSERT_EQUAL_UINT32(2u, p.lost);
    TEST_ASSERT_EQUAL_UINT32(2u, p.fills);
    TEST_ASSERT_EQUAL_FLOAT(2.0f, out[0]);
    TEST_ASSERT_EQUAL_FLOAT(4.0f, out[1]);
    TEST_ASSERT_EQUAL_UINT32(1u, seq.lastSequence);
}

void test_fault_sample_is_counted_once_and_filled_by_the_next(void)
{
    bool substitute = false;
    SequencerPlan p;
    (void)PushFeed(20u, 1.0f);
    p = Push(21u, true, 1000.0f); /* the sensor flags 21 invalid */
    TEST_ASSERT_FALSE(p.feed);
    TEST_ASSERT_EQUAL_UINT32(0u, p.lost); /* a fault, not a lost sample */
    TEST_ASSERT_FALSE(Offered(&substitute));
    p = Push(23u, true, 1000.0f); /* 22 never came, 23 faulty */
    TEST_ASSERT_EQUAL_UINT32(1u, p.lost);
    p = PushFeed(24u, 5.0f); /* 21..23 filled, none counted again */
    TEST_ASSERT_EQUAL_UINT32(0u, p.lost);
    TEST_ASSERT_EQUAL_UINT32(3u, p.fills);
    TEST_ASSERT_EQUAL_UINT32(4u, n);
    TEST_ASSERT_EQUAL_FLOAT(2.0f, out[0]); /* 1 + (5 - 1)·1/4 */
    TEST_ASSERT_EQUAL_FLOAT(5.0f, out[3]);
}

void test_refused_fill_gives_up_the_rest_and_the_next_sample_refills(void)
{
    bool substitute = false;
    SequencerPlan p;
    (void)PushFeed(0u, 1.0f);
    p = Push(3u, false, 9.0f); /* 1, 2 lost: two fills, then 3 */
    TEST_ASSERT_EQUAL_UINT32(2u, p.lost);
    TEST_ASSERT_TRUE(Offered(&substitute));
    TEST_ASSERT_TRUE(substitute);
    SequencerDone(&seq, true); /* fill for 1 taken */
    TEST_ASSERT_TRUE(Offered(&substitute));
    SequencerDone(&seq, false); /* fill for 2 refused by the library */
    TEST_ASSERT_FALSE(Offered(&substitute));
    TEST_ASSERT_EQUAL_UINT32(1u, seq.lastSequence);
    /* 4 arrives: 2 and 3 are filled again, not counted lost a second time */
    p = PushFeed(4u, 5.0f);
    TEST_ASSERT_EQUAL_UINT32(0u, p.lost);
    TEST_ASSERT_EQUAL_UINT32(2u, p.fills);
    TEST_ASSERT_EQUAL_UINT32(3u, n);
    TEST_ASSERT_EQUAL_UINT32(4u, seq.lastSequence);
}

void test_refused_first_sample_leaves_the_stream_unstarted(void)
{
    bool substitute = false;
    SequencerPlan p = Push(50u, false, 1.0f);
    TEST_ASSERT_TRUE(p.feed);
    TEST_ASSERT_TRUE(Offered(&substitute));
    SequencerDone(&seq, false);
    TEST_ASSERT_FALSE(seq.haveLast);
    p = PushFeed(60u, 2.0f); /* still a first sample: no gap */
    TEST_ASSERT_EQUAL_UINT32(0u, p.lost);
    TEST_ASSERT_EQUAL_UINT32(1u, n);
    TEST_ASSERT_TRUE(seq.haveLast);
}

void test_tail_lost_at_the_end_of_the_run(void)
{
    TEST_ASSERT_EQUAL_UINT32(7u, SequencerTailLost(&seq, 7u, false)); /* nothing ever came */
    (void)PushFeed(0u, 1.0f);
    (void)PushFeed(1u, 1.0f);
    TEST_ASSERT_EQUAL_UINT32(0u, SequencerTailLost(&seq, 2u, true));
    TEST_ASSERT_EQUAL_UINT32(3u, SequencerTailLost(&seq, 5u, true)); /* 2, 3, 4 */
    (void)Push(3u, true, 0.0f);                                      /* 2 lost, 3 faulty */
    TEST_ASSERT_EQUAL_UINT32(1u, SequencerTailLost(&seq, 5u, true)); /* only 4 is new */
}

void test_fault_before_the_stream_or_not_ahead_changes_nothing(void)
{
    bool substitute = false;
    SequencerPlan p;
    p = Push(7u, true, 1.0f); /* nothing fed yet: no reference to count from */
    TEST_ASSERT_FALSE(p.feed);
    TEST_ASSERT_EQUAL_UINT32(0u, p.lost);
    TEST_ASSERT_FALSE(Offered(&substitute)); /* nothing active */
    TEST_ASSERT_EQUAL_UINT32(0u, SequencerTailLost(&seq, 0u, false));
    (void)PushFeed(10u, 1.0f);
    p = Push(10u, true, 1.0f); /* faulty repeat of the last one */
    TEST_ASSERT_EQUAL_UINT32(0u, p.lost);
    p = Push(8u, true, 1.0f); /* faulty and behind */
    TEST_ASSERT_EQUAL_UINT32(0u, p.lost);
    p = Push(13u, true, 1.0f); /* 11, 12 lost, 13 faulty */
    TEST_ASSERT_EQUAL_UINT32(2u, p.lost);
    p = Push(12u, true, 1.0f); /* already counted as missing: not again */
    TEST_ASSERT_EQUAL_UINT32(0u, p.lost);
    p = PushFeed(14u, 5.0f); /* 11..13 filled, none counted again */
    TEST_ASSERT_EQUAL_UINT32(0u, p.lost);
    TEST_ASSERT_EQUAL_UINT32(3u, p.fills);
    TEST_ASSERT_EQUAL_UINT32(4u, n);
}

void test_tail_lost_is_zero_when_the_source_sent_no_more_or_fewer(void)
{
    (void)PushFeed(0u, 1.0f);
    (void)PushFeed(1u, 1.0f);
    (void)PushFeed(2u, 1.0f);
    TEST_ASSERT_EQUAL_UINT32(0u, SequencerTailLost(&seq, 3u, true)); /* all arrived */
    TEST_ASSERT_EQUAL_UINT32(0u, SequencerTailLost(&seq, 1u, true)); /* claims fewer */
    TEST_ASSERT_EQUAL_UINT32(0u, SequencerTailLost(&seq, 0u, true));
    TEST_ASSERT_EQUAL_UINT32(2u, SequencerTailLost(&seq, 5u, true));
}
