/*
 * bench_target.c — the Cortex-M benchmark image (mps2-an386 M4F, mps2-an500 M7, mps2-an385 M3).
 *
 * Counts its own instructions: QEMU runs it with `-icount shift=0`, so virtual time advances by
 * exactly 1 ns per executed instruction, and SysTick (clocked from the 25 MHz core clock of the
 * MPS2 model, counting down, 24-bit, reload 0xFFFFFF) then decrements once per 40 instructions.
 * The image prints raw tick counts; run_bench.py turns them into instructions with the scale that
 * the nop-block check below measures (and reports the check).
 *
 * Wraps: the SysTick exception counts every reload, and a reading takes (wraps, CVR) with
 * interrupts masked, re-reading CVR when a reload is pending but not yet counted, so a segment
 * may span any number of 2^24-tick periods.
 *
 * Every figure is a difference of two segments that run the same machine code: the loop calling
 * ConeattUpdate_f32 (or the baseline) through a pointer, minus the same loop calling an empty
 * stand-in. Output lines are "BENCH <key> <value>" (integers), parsed by run_bench.py.
 */
#include <math.h>
#include <stdint.h>

#include "baseline_quat.h"
#include "bench_board.h"
#include "bench_input.h"
#include "bench_loops.h"
#include "coneatt.h"

#ifndef BENCH_MACHINE
#define BENCH_MACHINE "unknown"
#endif

#define BENCH_N                 2000u /* samples per timed loop (1000 RK4 steps) */
#define BENCH_N_INIT            2000u /* iterations of the Initialise(+store) loops */
#define BENCH_NOP_REPEATS       1000u
#define BENCH_NOP_BLOCK         1000u
#define BENCH_STACK_PAINT_WORDS 2048u
#define BENCH_STACK_PATTERN     0xA5C3E10Fu

static ConeattVector3_f32 benchRates[BENCH_N];
static ConeattState_f32 benchState;
static ConeattRobustState_f32 benchRobust; /* attached in the robust loop */
static BaselineQuatState benchQuat;
static volatile uint32_t benchWraps;

/* Read through volatiles so the compiler cannot see which function a loop calls. */
static BenchUpdateFn_f32 volatile benchUpdate = ConeattUpdate_f32;
static BenchUpdateFn_f32 volatile benchNull = BenchNullUpdate_f32;
static BenchUpdateFnQuat volatile benchQuatUpdate = BaselineQuatUpdate;
static BenchUpdateFnQuat volatile benchQuatNull = BenchNullUpdateQuat;

void SysTick_Handler(void)
{
    benchWraps++;
}

static uint64_t Ticks(void)
{
    uint32_t primask;
    uint32_t wraps;
    uint32_t cvr;
    __asm__ volatile("mrs %0, primask\n\tcpsid i" : "=r"(primask)::"memory");
    wraps = benchWraps;
    cvr = BENCH_SYST_CVR;
    if ((BENCH_SCB_ICSR & BENCH_ICSR_PENDSTSET) != 0u) {
        /* reloaded but not yet counted: the CVR read above may be from either period */
        wraps++;
        cvr = BENCH_SYST_CVR;
    }
    __asm__ volatile("msr primask, %0" ::"r"(primask) : "memory");
    return (uint64_t)wraps * 0x1000000u + (uint64_t)(0xFFFFFFu - cvr);
}

static void SysTickStart(void)
{
    BENCH_SYST_CSR = 0u;
    BENCH_SYST_RVR = 0xFFFFFFu;
    BENCH_SYST_CVR = 0u; /* any write clears the counter */
    BENCH_SYST_CSR = 7u; /* enable, exception on reload, core clock */
}

/* ---- output: "BENCH key value" -------------------------------------------------------------- */
static void PutLine(const char *key, int negative, uint64_t magnitude)
{
    char digits[24];
    char line[96];
    uint32_t n = 0u;
    uint32_t at = 0u;
    const char *prefix = "BENCH ";
    do {
        digits[n++] = (char)('0' + (uint32_t)(magnitude % 10u));
        magnitude /= 10u;
    } while (magnitude != 0u && n < sizeof digits);
    while (*prefix != '\0') {
        line[at++] = *prefix++;
    }
    while (*key != '\0' && at < 64u) {
        line[at++] = *key++;
    }
    line[at++] = ' ';
    if (negative) {
        line[at++] = '-';
    }
    while (n > 0u) {
        line[at++] = digits[--n];
    }
    line[at++] = '\n';
    line[at] = '\0';
    BenchBoardPuts(line);
}

static void PutU64(const char *key, uint64_t value)
{
    PutLine(key, 0, value);
}

static void PutI64(const char *key, int64_t value)
{
    PutLine(key, value < 0, value < 0 ? (uint64_t)0 - (uint64_t)value : (uint64_t)value);
}

static void PutPass(const char *prefix, const char *name, uint64_t value)
{
    char key[48];
    uint32_t k = 0u;
    while (*prefix != '\0' && k < 8u) {
        key[k++] = *prefix++;
    }
    while (*name != '\0' && k < sizeof key - 1u) {
        key[k++] = *name++;
    }
    key[k] = '\0';
    PutU64(key, value);
}

/* ---- method check: a block of exactly known length --------------------------------------- */
/* 1 (movs) + BENCH_NOP_REPEATS × (BENCH_NOP_BLOCK nops + subs + bne) instructions. */
static uint64_t NopBlockTicks(void)
{
    uint64_t t0;
    uint64_t t1;
    t0 = Ticks();
    __asm__ volatile("movs r0, %0\n"
                     "1:\n\t"
                     ".rept 1000\n\t"
                     "nop\n\t"
                     ".endr\n\t"
                     "subs r0, r0, #1\n\t"
                     "bne 1b\n"
                     :
                     : "i"(BENCH_NOP_REPEATS)
                     : "r0", "cc", "memory");
    t1 = Ticks();
    return t1 - t0;
}

static uint64_t EmptyTicks(void)
{
    uint64_t t0;
    uint64_t t1;
    t0 = Ticks();
    __asm__ volatile("" ::: "memory");
    t1 = Ticks();
    return t1 - t0;
}

/* ---- the measured segments ----------------------------------------------------------------- */
static uint64_t LoopTicks_f32(BenchUpdateFn_f32 fn, const ConeattSettings_f32 *cfg, uint32_t *bad)
{
    uint64_t t0;
    uint64_t t1;
    if (cfg->correction == CONEATT_CORRECTION_ROBUST) {
        (void)ConeattInitialiseRobust_f32(&benchState, &benchRobust, cfg);
    } else {
        (void)ConeattInitialise_f32(&benchState, cfg);
    }
    t0 = Ticks();
    *bad += BenchRunLoop_f32(fn, &benchState, benchRates, BENCH_N);
    t1 = Ticks();
    return t1 - t0;
}

static uint64_t InitLoopTicks_f32(BenchUpdateFn_f32 fn, const ConeattSettings_f32 *cfg,
                                  uint32_t *bad)
{
    uint64_t t0;
    uint64_t t1;
    t0 = Ticks();
    *bad += BenchRunInitialiseLoop_f32(fn, &benchState, cfg, benchRates, BENCH_N_INIT);
    t1 = Ticks();
    return t1 - t0;
}

static uint64_t LoopTicksQuat(BenchUpdateFnQuat fn, const BenchMotion *m, uint32_t *bad)
{
    /* initial attitude δ1 = δ3 = 0, δ2 = α: q0 = rotation by α about z (see bench_accuracy.c) */
    const float halfAlpha = (float)(0.5 * m->alphaDeg * 0.017453292519943295);
    float q0[4];
    uint64_t t0;
    uint64_t t1;
    q0[0] = cosf(halfAlpha);
    q0[1] = 0.0f;
    q0[2] = 0.0f;
    q0[3] = sinf(halfAlpha);
    BaselineQuatInitialise(&benchQuat, (float)m->rateHz, q0);
    t0 = Ticks();
    *bad += BenchRunLoopQuat(fn, &benchQuat, benchRates, BENCH_N);
    t1 = Ticks();
    return t1 - t0;
}

static ConeattSettings_f32 Settings(const BenchMotion *m, ConeattCorrection correction)
{
    ConeattSettings_f32 cfg = coneattSettingsDefault_f32;
    const float alpha = (float)(m->alphaDeg * 0.017453292519943295);
    cfg.sampleRateHz = (float)m->rateHz;
    cfg.initial.precession = (float)(m->phaseDeg * 0.017453292519943295);
    cfg.initial.nutation = alpha;
    cfg.referenceNutationRad = alpha;
    cfg.correction = correction;
    return cfg;
}

/* ---- per-call cost: the worst case -------------------------------------------------------- */
/* One call measured on its own: BENCH_REP times {restore the state from a copy; call}, so the
 * tick count (40 instructions each) divided by BENCH_REP resolves 40/BENCH_REP instructions; the
 * same loop with the empty stand-in is subtracted (run_bench.py). After it the state is the one
 * after the call, as in an ordinary run. */
#define BENCH_REP 20u
static ConeattState_f32 benchSaved;

static uint64_t RepeatedCallTicks(BenchUpdateFn_f32 fn, const ConeattVector3_f32 *rate,
                                  uint32_t *bad)
{
    uint64_t t0;
    uint64_t t1 = 0u;
    uint32_t r;
    uint32_t attempt;
    ConeattStatus status = CONEATT_OK;
    benchSaved = benchState;
    t0 = 0u;
    /* a reading that straddles a SysTick reload was seen to count the reload twice on the M7
     * model (2^24 ticks too many): such a measurement is taken again (icount is deterministic) */
    for (attempt = 0u; attempt < 3u; attempt++) {
        t0 = Ticks();
        for (r = 0u; r < BENCH_REP; r++) {
            benchState = benchSaved;
            status = fn(&benchState, rate);
        }
        t1 = Ticks();
        if (t1 - t0 < 0x400000u) {
            break;
        }
    }
    if (status != CONEATT_OK) {
        (*bad)++;
    }
    return t1 - t0;
}

typedef struct {
    uint64_t worstCall; /* ticks for BENCH_REP calls, the largest over the calls */
    uint64_t worstStep; /* the same for a store call + its step call */
    uint64_t sum;       /* over every call */
    uint64_t calls;
    uint64_t steps;
} CallStats;

/* Every call of a stream of n samples from a fresh Initialise, timed one by one. */
static void PerCall(const ConeattSettings_f32 *cfg, const ConeattVector3_f32 *rates, uint32_t n,
                    CallStats *st, uint32_t *bad)
{
    uint64_t previous = 0u;
    uint32_t i;
    (void)ConeattInitialise_f32(&benchState, cfg);
    for (i = 0u; i < n; i++) {
        const uint32_t phase = benchState.samplesInStep;
        const uint64_t t = RepeatedCallTicks(benchUpdate, &rates[i], bad);
        st->sum += t;
        st->calls++;
        if (t > st->worstCall) {
            st->worstCall = t;
        }
        if (phase == 2u) { /* a step call: with the store call before it */
            st->steps++;
            if (previous + t > st->worstStep) {
                st->worstStep = previous + t;
            }
        }
        previous = t;
    }
}

static void PutStats(const char *prefix, const CallStats *st)
{
    char key[48];
    static const char *const names[5] = { "worst_call_ticks", "worst_step_ticks", "sum_ticks",
                                          "calls", "steps" };
    const uint64_t v[5] = { st->worstCall, st->worstStep, st->sum, st->calls, st->steps };
    uint32_t f;
    for (f = 0u; f < 5u; f++) {
        uint32_t k = 0u;
        const char *a = prefix;
        const char *b = names[f];
        while (*a != '\0' && k < 24u) {
            key[k++] = *a++;
        }
        while (*b != '\0' && k < sizeof key - 1u) {
            key[k++] = *b++;
        }
        key[k] = '\0';
        PutU64(key, v[f]);
    }
}

/* The sweep: nutation 1°..80° x spin phase 0°..315° (the bench motion otherwise), 600 samples
 * each (300 steps: the spin wraps about twice, the radial phase about twice, so every wrap path
 * of the angle arithmetic is met), both correction modes. */
#define BENCH_SWEEP_N 600u
#if defined(__ARM_FP)
static void Sweep(const BenchMotion *base, uint32_t *bad)
{
    static const double nutationsDeg[8] = { 1.0, 2.0, 5.0, 10.0, 20.0, 40.0, 60.0, 80.0 };
    CallStats st[2];
    uint32_t a;
    uint32_t p;
    uint32_t c;
    for (c = 0u; c < 2u; c++) {
        st[c].worstCall = 0u;
        st[c].worstStep = 0u;
        st[c].sum = 0u;
        st[c].calls = 0u;
        st[c].steps = 0u;
    }
    for (a = 0u; a < 8u; a++) {
        for (p = 0u; p < 8u; p++) {
            BenchMotion m = *base;
            m.alphaDeg = nutationsDeg[a];
            m.phaseDeg = 45.0 * (double)p;
            BenchFillInput_f32(&m, 0u, BENCH_SWEEP_N, benchRates);
            for (c = 0u; c < 2u; c++) {
                const ConeattSettings_f32 cfg =
                    Settings(&m, c == 0u ? CONEATT_CORRECTION_NONE : CONEATT_CORRECTION_PAPER);
                PerCall(&cfg, benchRates, BENCH_SWEEP_N, &st[c], bad);
            }
        }
    }
    PutStats("sweep_none_", &st[0]);
    PutStats("sweep_paper_", &st[1]);
}
#endif

/* Stack high-water of ConeattUpdate_f32 (and everything it calls, libm included): paint the
 * words below the current stack pointer, run updates, find the deepest word that changed. */
static uint32_t StackHighWater(const ConeattSettings_f32 *cfg)
{
    uint32_t sp;
    volatile uint32_t *bottom;
    uint32_t i;
    uint32_t depth = 0u;
    __asm__ volatile("mov %0, sp" : "=r"(sp));
    bottom = (volatile uint32_t *)(uintptr_t)(sp - 4u * BENCH_STACK_PAINT_WORDS);
    for (i = 0u; i < BENCH_STACK_PAINT_WORDS - 16u; i++) {
        bottom[i] = BENCH_STACK_PATTERN;
    }
    (void)ConeattInitialise_f32(&benchState, cfg);
    for (i = 0u; i < 64u; i++) {
        (void)ConeattUpdate_f32(&benchState, &benchRates[i]);
    }
    for (i = 0u; i < BENCH_STACK_PAINT_WORDS - 16u; i++) {
        if (bottom[i] != BENCH_STACK_PATTERN) {
            depth = sp - (uint32_t)(uintptr_t)&bottom[i];
            break;
        }
    }
    return depth;
}

int main(void)
{
    BenchMotion motion;
    ConeattSettings_f32 none;
    ConeattSettings_f32 paper;
    ConeattSettings_f32 robust;
    ConeattAttitude_f32 att;
    uint32_t bad = 0u;
    uint32_t pass;

    BenchBoardPuts("BENCH machine " BENCH_MACHINE "\n");
    BenchMotionDefault(&motion);
    BenchFillInput_f32(&motion, 0u, BENCH_N, benchRates);
    none = Settings(&motion, CONEATT_CORRECTION_NONE);
    paper = Settings(&motion, CONEATT_CORRECTION_PAPER);
    robust = Settings(&motion, CONEATT_CORRECTION_ROBUST);
    PutU64("n_samples", BENCH_N);
    PutU64("n_init", BENCH_N_INIT);
    PutU64("sizeof_state_f32", sizeof(ConeattState_f32));
    PutU64("sizeof_robust_state_f32", sizeof(ConeattRobustState_f32));
    PutU64("sizeof_settings_f32", sizeof(ConeattSettings_f32));
    PutU64("sizeof_baseline_state", sizeof(BaselineQuatState));

    SysTickStart();
    PutU64("check_nop_expected_instr", 1u + (uint64_t)BENCH_NOP_REPEATS * (BENCH_NOP_BLOCK + 2u));
    PutU64("check_empty_ticks", EmptyTicks());
    PutU64("check_nop_ticks", NopBlockTicks());

    /* two passes: the second must repeat the first tick for tick (icount is deterministic) */
    for (pass = 0u; pass < 2u; pass++) {
        const char *p = (pass == 0u) ? "p0_" : "p1_";
        PutPass(p, "loop_null_ticks", LoopTicks_f32(benchNull, &none, &bad));
        PutPass(p, "loop_none_ticks", LoopTicks_f32(benchUpdate, &none, &bad));
        PutPass(p, "loop_paper_ticks", LoopTicks_f32(benchUpdate, &paper, &bad));
        PutPass(p, "loop_robust_ticks", LoopTicks_f32(benchUpdate, &robust, &bad));
        PutPass(p, "init_null_ticks", InitLoopTicks_f32(benchNull, &none, &bad));
        PutPass(p, "init_update_ticks", InitLoopTicks_f32(benchUpdate, &none, &bad));
        PutPass(p, "quat_null_ticks", LoopTicksQuat(benchQuatNull, &motion, &bad));
        PutPass(p, "quat_update_ticks", LoopTicksQuat(benchQuatUpdate, &motion, &bad));
    }

    /* sanity of the run itself: the paper-mode attitude after the whole stream */
    (void)ConeattInitialise_f32(&benchState, &paper);
    bad += BenchRunLoop_f32(ConeattUpdate_f32, &benchState, benchRates, BENCH_N);
    (void)ConeattGetAttitude_f32(&benchState, &att);
    PutU64("final_sample_index", att.sampleIndex);
    PutI64("final_spin_revolutions", att.spin.revolutions);
    PutI64("final_spin_angle_urad", (int64_t)(att.spin.angle * 1.0e6f));
    PutU64("stack_update_bytes", StackHighWater(&paper));

    /* per call: the bench run itself, then the sweep (it overwrites benchRates last) */
    {
        CallStats st;
        ConeattState_f32 probe;
        const ConeattVector3_f32 zero = { 0.0f, 0.0f, 0.0f };
        PutU64("rep", BENCH_REP);
        (void)ConeattInitialise_f32(&benchState, &none);
        probe = benchState;
        PutU64("null_call_ticks", RepeatedCallTicks(benchNull, &zero, &bad));
        benchState = probe;
        st.worstCall = 0u;
        st.worstStep = 0u;
        st.sum = 0u;
        st.calls = 0u;
        st.steps = 0u;
        PerCall(&none, benchRates, BENCH_N, &st, &bad);
        PutStats("run_none_", &st);
        st.worstCall = 0u;
        st.worstStep = 0u;
        st.sum = 0u;
        st.calls = 0u;
        st.steps = 0u;
        PerCall(&paper, benchRates, BENCH_N, &st, &bad);
        PutStats("run_paper_", &st);
#if defined(__ARM_FP)
        Sweep(&motion, &bad); /* not on the soft-float M3: 40 times slower, and no goal there */
#endif
    }
    PutU64("bad_status_count", bad);
    BenchBoardPuts("BENCH end 1\n");
    return bad == 0u ? 0 : 1;
}
