/*
 * q31_target.c — the fixed-point twin on fixed scenarios, built from this one source for the host
 * (build/host/q31/q31_target) and for QEMU `microbit` (Cortex-M0, build/q31/m0/q31_target.elf) and
 * `mps2-an385` (Cortex-M3, build/q31/m3/q31_target.elf). tests/q31/compare.py runs all three and
 * requires the value lines to be identical: the twin is integer only, so host and targets must
 * agree to the last bit.
 *
 * The gyro samples are made with integers only (eq. 2 of the paper for a static cone, the phase a
 * binary angle advancing by a constant per sample, sin/cos from ConeattSinCos_q31), so the inputs
 * are the same bits everywhere too.
 *
 * Output:  "Q31 <scenario>.<quantity> <integer>"  value lines (compared)
 *          "TICKS <key> <integer>"                  SysTick counts (targets only, not compared)
 *          "STACK <key> <bytes>"                    stack used by one update (targets only)
 * framed by "q31_target begin" and "q31_target end <number of value lines>". The exit status is
 * the number of expectations (statuses, unchanged state on error) that did not hold.
 */
#include <stdint.h>
#include <string.h>

#include "coneatt.h"

#if defined(Q31_TARGET_HOST)
#include <stdio.h>
static void BoardPuts(const char *text)
{
    (void)fputs(text, stdout);
}
#define BOARD_HAS_TICKS 0
#else
#include "bench_board.h"
static void BoardPuts(const char *text)
{
    BenchBoardPuts(text);
}
#define BOARD_HAS_TICKS 1
#endif

static uint32_t valueLines;
static uint32_t failedExpectations;

static void PutLine(const char *tag, const char *scenario, const char *quantity, int64_t value)
{
    char line[128];
    char digits[24];
    uint32_t n = 0u;
    uint32_t len = 0u;
    uint64_t mag = (value < 0) ? ((uint64_t)0 - (uint64_t)value) : (uint64_t)value;
    const char *parts[4];
    uint32_t p;
    parts[0] = tag;
    parts[1] = " ";
    parts[2] = scenario;
    parts[3] = (quantity[0] != '\0') ? "." : "";
    for (p = 0u; p < 4u; p++) {
        const char *s = parts[p];
        while (*s != '\0' && len < 100u) {
            line[len++] = *s++;
        }
    }
    while (*quantity != '\0' && len < 100u) {
        line[len++] = *quantity++;
    }
    line[len++] = ' ';
    if (value < 0) {
        line[len++] = '-';
    }
    do {
        digits[n++] = (char)('0' + (char)(mag % 10u));
        mag /= 10u;
    } while (mag != 0u);
    while (n > 0u) {
        line[len++] = digits[--n];
    }
    line[len++] = '\n';
    line[len] = '\0';
    BoardPuts(line);
}

static void Value(const char *scenario, const char *quantity, int64_t value)
{
    PutLine("Q31", scenario, quantity, value);
    valueLines++;
}

static void Expect(const char *scenario, const char *what, int holds)
{
    if (!holds) {
        BoardPuts("# expectation failed: ");
        BoardPuts(scenario);
        BoardPuts(" ");
        BoardPuts(what);
        BoardPuts("\n");
        failedExpectations++;
    }
}

/* FNV-1a over bytes, 32 bit */
static uint32_t Fnv(uint32_t h, const void *data, uint32_t n)
{
    const uint8_t *b = (const uint8_t *)data;
    uint32_t i;
    for (i = 0u; i < n; i++) {
        h ^= b[i];
        h *= 16777619u;
    }
    return h;
}

static uint32_t HashAngle(uint32_t h, const ConeattAngle_q31 *a)
{
    const uint32_t w[3] = { (uint32_t)a->revolutions, a->angle, (uint32_t)a->angleLow };
    return Fnv(h, w, sizeof w);
}

/* eq. (2), static cone: ωx constant, (ωy, ωz) = -A (cos φ, sin φ), φ advancing by dPhase per
 * sample (binary angle); all in Q20 / BAM (values for α = 5°, Ω = 180 °/s, k = 1e-3 scale error
 * on all axes, see Scenario). */
typedef struct {
    const char *name;
    uint32_t fs;
    int32_t wx;        /* Q20 */
    int32_t amplitude; /* Q20: Ω sin α (1 + k) */
    int32_t dPhase;    /* BAM per sample: (Ω - ω0)/fs */
    uint32_t samples;
    ConeattCorrection correction;
} Scenario;

static ConeattVector3_q31 Sample(const Scenario *sc, uint32_t k)
{
    const uint32_t phase = (uint32_t)k * (uint32_t)sc->dPhase;
    int32_t s;
    int32_t c;
    ConeattVector3_q31 w;
    ConeattSinCos_q31(phase, &s, &c);
    w.x = sc->wx;
    w.y = (int32_t)(-(((int64_t)sc->amplitude * c) / (INT64_C(1) << 30)));
    w.z = (int32_t)(-(((int64_t)sc->amplitude * s) / (INT64_C(1) << 30)));
    return w;
}

static void PrintAttitude(const char *name, const ConeattState_q31 *st)
{
    ConeattAttitude_q31 att;
    ConeattAngle_q31 corr;
    uint32_t skips = 0u;
    memset(&att, 0, sizeof att);
    memset(&corr, 0, sizeof corr);
    Expect(name, "GetAttitude ok", ConeattGetAttitude_q31(st, &att) == CONEATT_OK);
    Expect(name, "GetRollCorrection ok",
           ConeattGetRollCorrection_q31(st, &corr, &skips) == CONEATT_OK);
    Value(name, "sample_index", att.sampleIndex);
    Value(name, "precession.rev", att.precession.revolutions);
    Value(name, "precession.angle", att.precession.angle);
    Value(name, "precession.low", att.precession.angleLow);
    Value(name, "nutation", att.nutation);
    Value(name, "spin.rev", att.spin.revolutions);
    Value(name, "spin.angle", att.spin.angle);
    Value(name, "spin.low", att.spin.angleLow);
    Value(name, "correction.rev", corr.revolutions);
    Value(name, "correction.angle", corr.angle);
    Value(name, "correction.low", corr.angleLow);
    Value(name, "correction.skips", skips);
}

static ConeattState_q31 state;

static void RunScenario(const Scenario *sc)
{
    ConeattSettings_q31 s = coneattSettingsDefault_q31;
    uint32_t k;
    uint32_t hash = 2166136261u;
    s.sampleRateHz = sc->fs;
    s.correction = sc->correction;
    Expect(sc->name, "Initialise ok", ConeattInitialise_q31(&state, &s) == CONEATT_OK);
    for (k = 0u; k < sc->samples; k++) {
        const ConeattVector3_q31 w = Sample(sc, k);
        const ConeattStatus status = ConeattUpdate_q31(&state, &w);
        if (status != CONEATT_OK) {
            Expect(sc->name, "Update ok", 0);
            Value(sc->name, "failed_at", k);
            return;
        }
        if (state.samplesInStep == 1u) {
            hash = HashAngle(hash, &state.precession);
            hash = HashAngle(hash, &state.spin);
            hash = HashAngle(hash, &state.rollCorrection);
            hash = Fnv(hash, &state.nutation, sizeof state.nutation);
        }
    }
    Value(sc->name, "hash_every_step", hash);
    PrintAttitude(sc->name, &state);
}

static const Scenario kScenarios[] = {
    { "cone1k_paper", 1000u, 26367395, 287395, -15032386, 6001u, CONEATT_CORRECTION_PAPER },
    { "cone1k_none", 1000u, 26367395, 287395, -15032386, 6001u, CONEATT_CORRECTION_NONE },
    { "spin100k_20k_paper", 20000u, 1831927928, 287395, -59544949, 6001u,
      CONEATT_CORRECTION_PAPER },
    { "spin100k_20k_none", 20000u, 1831927928, 287395, -59544949, 6001u, CONEATT_CORRECTION_NONE },
};

/* Errors leave the state unchanged, on the target as on the host. */
static void ErrorContract(void)
{
    static ConeattState_q31 before;
    ConeattVector3_q31 w = Sample(&kScenarios[0], 0u);
    ConeattStatus st;
    uint32_t i;
    (void)ConeattInitialise_q31(&state, &coneattSettingsDefault_q31);
    for (i = 0u; i < 3u; i++) {
        ConeattVector3_q31 bad = w;
        bad.y = INT32_MIN;
        before = state;
        st = ConeattUpdate_q31(&state, &bad);
        Value("errors", "input_range", (int64_t)st);
        Expect("errors", "unchanged after input range", memcmp(&before, &state, sizeof state) == 0);
        Expect("errors", "Update ok", ConeattUpdate_q31(&state, &w) == CONEATT_OK);
    }
    {
        ConeattSettings_q31 s = coneattSettingsDefault_q31;
        s.sampleRateHz = 0u;
        before = state;
        Value("errors", "invalid_settings", (int64_t)ConeattInitialise_q31(&state, &s));
        Expect("errors", "unchanged after invalid settings",
               memcmp(&before, &state, sizeof state) == 0);
    }
    Value("errors", "state_bytes", (int64_t)sizeof(ConeattState_q31));
}

/* Primitives on a grid: a hash of every result (bit-identical everywhere). */
static void Primitives(void)
{
    uint32_t h = 2166136261u;
    uint32_t i;
    for (i = 0u; i < 4096u; i++) {
        const uint32_t a = i * 1048573u + 12345u;
        int32_t s;
        int32_t c;
        uint32_t r[3];
        ConeattSinCos_q31(a, &s, &c);
        r[0] = ConeattAtan2_q31(s, c) ^ ConeattAtan2_q31((int32_t)a, (int32_t)(a * 7u));
        r[1] = ConeattSqrt_q31(((uint64_t)a << 32) | (uint64_t)(a * 2654435761u));
        r[2] = ConeattReciprocal_q31(a | 0x80000000u);
        h = Fnv(h, &s, sizeof s);
        h = Fnv(h, &c, sizeof c);
        h = Fnv(h, r, sizeof r);
    }
    Value("primitives", "hash", h);
}

#if BOARD_HAS_TICKS
/* ---- instruction counts (QEMU -icount shift=0; SysTick from the core clock) ---------------- */
static volatile uint32_t wraps;
void SysTick_Handler(void)
{
    wraps++;
}
#define SYST_CSR (*(volatile uint32_t *)0xE000E010u)
#define SYST_RVR (*(volatile uint32_t *)0xE000E014u)
#define SYST_CVR (*(volatile uint32_t *)0xE000E018u)
#define SCB_ICSR (*(volatile uint32_t *)0xE000ED04u)

static volatile int32_t sink;

static uint64_t Ticks(void)
{
    uint32_t w;
    uint32_t cvr;
    __asm__ volatile("cpsid i" ::: "memory");
    w = wraps;
    cvr = SYST_CVR;
    if ((SCB_ICSR & (1u << 26)) != 0u) {
        w++;
        cvr = SYST_CVR;
    }
    __asm__ volatile("cpsie i" ::: "memory");
    return (uint64_t)w * 0x1000000u + (uint64_t)(0xFFFFFFu - cvr);
}

typedef ConeattStatus (*UpdateFn)(ConeattState_q31 *, const ConeattVector3_q31 *);
static ConeattStatus NullUpdate(ConeattState_q31 *st, const ConeattVector3_q31 *w)
{
    (void)st;
    (void)w;
    return CONEATT_OK;
}
static UpdateFn volatile updateFn = ConeattUpdate_q31;
static UpdateFn volatile nullFn = NullUpdate;

#define BENCH_SAMPLES 400u
static ConeattVector3_q31 benchRates[BENCH_SAMPLES];

static uint64_t TimeLoop(UpdateFn fn)
{
    uint64_t t0;
    uint64_t t1;
    uint32_t k;
    t0 = Ticks();
    for (k = 0u; k < BENCH_SAMPLES; k++) {
        (void)fn(&state, &benchRates[k]);
    }
    t1 = Ticks();
    return t1 - t0;
}

/* 1000 nops (+ call and return), 100 times, for the ticks -> instructions scale */
static void __attribute__((noinline)) Nops1000(void)
{
    __asm__ volatile(".rept 1000\n\tnop\n\t.endr" ::: "memory");
}
static uint64_t TimeNops(void)
{
    uint64_t t0;
    uint32_t r;
    t0 = Ticks();
    for (r = 0u; r < 100u; r++) {
        Nops1000();
    }
    return Ticks() - t0;
}

static void Bench(void)
{
    uint32_t mode;
    SYST_CSR = 0u;
    SYST_RVR = 0xFFFFFFu;
    SYST_CVR = 0u;
    SYST_CSR = 7u;
    for (mode = 0u; mode < 2u; mode++) {
        ConeattSettings_q31 s = coneattSettingsDefault_q31;
        uint32_t k;
        uint64_t full;
        uint64_t empty;
        s.correction = (mode == 0u) ? CONEATT_CORRECTION_NONE : CONEATT_CORRECTION_PAPER;
        for (k = 0u; k < BENCH_SAMPLES; k++) {
            benchRates[k] = Sample(&kScenarios[0], k);
        }
        (void)ConeattInitialise_q31(&state, &s);
        full = TimeLoop(updateFn);
        empty = TimeLoop(nullFn);
        PutLine("TICKS", (mode == 0u) ? "none.loop" : "paper.loop", "", (int64_t)full);
        PutLine("TICKS", (mode == 0u) ? "none.empty" : "paper.empty", "", (int64_t)empty);
    }
    PutLine("TICKS", "nops100000", "", (int64_t)TimeNops());
    {
        /* the primitives, 400 calls each (per-call figures in compare.py) */
        uint64_t t0;
        uint32_t k;
        int32_t sv;
        int32_t cv;
        t0 = Ticks();
        for (k = 0u; k < BENCH_SAMPLES; k++) {
            ConeattSinCos_q31(k * 10737419u, &sv, &cv);
            sink = sv + cv;
        }
        PutLine("TICKS", "prim.sincos", "", (int64_t)(Ticks() - t0));
        t0 = Ticks();
        for (k = 0u; k < BENCH_SAMPLES; k++) {
            sink = (int32_t)ConeattAtan2_q31(benchRates[k].z, benchRates[k].y);
        }
        PutLine("TICKS", "prim.atan2", "", (int64_t)(Ticks() - t0));
        t0 = Ticks();
        for (k = 0u; k < BENCH_SAMPLES; k++) {
            sink = (int32_t)ConeattSqrt_q31((uint64_t)k * 0x9E3779B97F4Au + 12345u);
        }
        PutLine("TICKS", "prim.sqrt", "", (int64_t)(Ticks() - t0));
        t0 = Ticks();
        for (k = 0u; k < BENCH_SAMPLES; k++) {
            sink = (int32_t)ConeattReciprocal_q31(0x80000000u | (k * 5368709u));
        }
        PutLine("TICKS", "prim.reciprocal", "", (int64_t)(Ticks() - t0));
    }
    PutLine("TICKS", "steps", "", (int64_t)(BENCH_SAMPLES / 2u) + (int64_t)(sink & 0));
}

/* Stack used by one update (the step-completing sample): paint below SP, run, find the low mark. */
#define PAINT_WORDS 512u
static void StackDepth(void)
{
    uint32_t spValue;
    volatile uint32_t *sp;
    uint32_t i;
    uint32_t used = 0u;
    ConeattVector3_q31 w = Sample(&kScenarios[0], 0u);
    (void)ConeattInitialise_q31(&state, &coneattSettingsDefault_q31);
    (void)ConeattUpdate_q31(&state, &w);
    (void)ConeattUpdate_q31(&state, &w);
    __asm__ volatile("mov %0, sp" : "=r"(spValue));
    sp = (volatile uint32_t *)(uintptr_t)(spValue - 4u * PAINT_WORDS);
    for (i = 0u; i < PAINT_WORDS - 64u; i++) {
        sp[i] = 0xA5C3E10Fu;
    }
    (void)updateFn(&state, &w);
    for (i = 0u; i < PAINT_WORDS - 64u; i++) {
        if (sp[i] != 0xA5C3E10Fu) {
            used = (PAINT_WORDS - i) * 4u;
            break;
        }
    }
    PutLine("STACK", "update_paper", "", (int64_t)used);
}
#endif

int main(void)
{
    uint32_t i;
    BoardPuts("q31_target begin\n");
    Primitives();
    for (i = 0u; i < (uint32_t)(sizeof kScenarios / sizeof kScenarios[0]); i++) {
        RunScenario(&kScenarios[i]);
    }
    ErrorContract();
#if BOARD_HAS_TICKS
    StackDepth();
    Bench();
#endif
    PutLine("q31_target", "end", "", (int64_t)valueLines);
    return (int)failedExpectations;
}
