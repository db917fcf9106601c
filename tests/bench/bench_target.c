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

#define BENCH_N 2000u        /* samples per timed loop (1000 RK4 steps) */
#define BENCH_N_INIT 2000u   /* iterations of the Initialise(+store) loops */
#define BENCH_NOP_REPEATS 1000u
#define BENCH_NOP_BLOCK 1000u
#define BENCH_STACK_PAINT_WORDS 2048u
#define BENCH_STACK_PATTERN 0xA5C3E10Fu

static ConeattVector3_f32 benchRates[BENCH_N];
static ConeattState_f32 benchState;
static BaselineQuatState benchQuat;
static volatile uint32_t benchWraps;

/* Read through volatiles so the compiler cannot see which function a loop calls. */
static BenchUpdateFn_f32 volatile benchUpdate = ConeattUpdate_f32;
static BenchUpdateFn_f32 volatile benchNull = BenchNullUpdate_f32;
static BenchUpdateFnQuat volatile benchQuatUpdate = BaselineQuatUpdate;
static BenchUpdateFnQuat volatile benchQuatNull = BenchNullUpdateQuat;

void SysTick_Handler(void) {
    benchWraps++;
}

static uint64_t Ticks(void) {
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

static void SysTickStart(void) {
    BENCH_SYST_CSR = 0u;
    BENCH_SYST_RVR = 0xFFFFFFu;
    BENCH_SYST_CVR = 0u;       /* any write clears the counter */
    BENCH_SYST_CSR = 7u;       /* enable, exception on reload, core clock */
}

/* ---- output: "BENCH key value" -------------------------------------------------------------- */
static void PutLine(const char *key, int negative, uint64_t magnitude) {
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

static void PutU64(const char *key, uint64_t value) {
    PutLine(key, 0, value);
}

static void PutI64(const char *key, int64_t value) {
    PutLine(key, value < 0, value < 0 ? (uint64_t)0 - (uint64_t)value : (uint64_t)value);
}

static void PutPass(const char *prefix, const char *name, uint64_t value) {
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
static uint64_t NopBlockTicks(void) {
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

static uint64_t EmptyTicks(void) {
    uint64_t t0;
    uint64_t t1;
    t0 = Ticks();
    __asm__ volatile("" ::: "memory");
    t1 = Ticks();
    return t1 - t0;
}

/* ---- the measured segments ----------------------------------------------------------------- */
static uint64_t LoopTicks_f32(BenchUpdateFn_f32 fn, const ConeattSettings_f32 *cfg, uint32_t *bad) {
    uint64_t t0;
    uint64_t t1;
    (void)ConeattInitialise_f32(&benchState, cfg);
    t0 = Ticks();
    *bad += BenchRunLoop_f32(fn, &benchState, benchRates, BENCH_N);
    t1 = Ticks();
    return t1 - t0;
}

static uint64_t InitLoopTicks_f32(BenchUpdateFn_f32 fn, const ConeattSettings_f32 *cfg,
                                  uint32_t *bad) {
    uint64_t t0;
    uint64_t t1;
    t0 = Ticks();
    *bad += BenchRunInitLoop_f32(fn, &benchState, cfg, benchRates, BENCH_N_INIT);
    t1 = Ticks();
    return t1 - t0;
}

static uint64_t LoopTicksQuat(BenchUpdateFnQuat fn, const BenchMotion *m, uint32_t *bad) {
    /* initial attitude δ1 = δ3 = 0, δ2 = α: q0 = rotation by α about z (see bench_accuracy.c) */
    const float halfAlpha = (float)(0.5 * m->alphaDeg * 0.017453292519943295);
    float q0[4];
    uint64_t t0;
    uint64_t t1;
    q0[0] = cosf(halfAlpha);
    q0[1] = 0.0f;
    q0[2] = 0.0f;
    q0[3] = sinf(halfAlpha);
    BaselineQuatInit(&benchQuat, (float)m->rateHz, q0);
    t0 = Ticks();
    *bad += BenchRunLoopQuat(fn, &benchQuat, benchRates, BENCH_N);
    t1 = Ticks();
    return t1 - t0;
}

static ConeattSettings_f32 Settings(const BenchMotion *m, ConeattCorrection correction) {
    ConeattSettings_f32 cfg = coneattSettingsDefault_f32;
    const float alpha = (float)(m->alphaDeg * 0.017453292519943295);
    cfg.sampleRateHz = (float)m->rateHz;
    cfg.initial.nutation = alpha;
    cfg.referenceNutationRad = alpha;
    cfg.correction = correction;
    return cfg;
}

/* Stack high-water of ConeattUpdate_f32 (and everything it calls, libm included): paint the
 * words below the current stack pointer, run updates, find the deepest word that changed. */
static uint32_t StackHighWater(const ConeattSettings_f32 *cfg) {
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

int main(void) {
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
    PutU64("bad_status_count", bad);
    BenchBoardPuts("BENCH end 1\n");
    return bad == 0u ? 0 : 1;
}
