/*
 * mps2_bench_startup.c — minimal board support for the benchmark images on QEMU mps2-an385
 * (Cortex-M3, soft float) and mps2-an500 (Cortex-M7, FPv5-D16): vector table at the reset address
 * 0, reset handler, semihosting console and exit. Written for the benchmarks only (hal/ holds the
 * project's board support for mps2-an386).
 *
 * Reset: enable the FPU when the image uses one (before any VFP instruction), copy .data, zero
 * .bss, call main(), exit through semihosting SYS_EXIT_EXTENDED with main's return value.
 * Any other exception prints its number and exits with 128 + number.
 */
#include <stddef.h>
#include <stdint.h>

#include "bench_board.h"

extern uint32_t __bench_stack_top;
extern uint32_t __bench_data_start, __bench_data_end, __bench_data_load;
extern uint32_t __bench_bss_start, __bench_bss_end;

void BenchResetHandler(void) __attribute__((noreturn));
void BenchDefaultHandler(void) __attribute__((noreturn));

/* The image may define SysTick_Handler; otherwise SysTick ends the run like any other exception. */
__attribute__((weak)) void SysTick_Handler(void)
{
    BenchDefaultHandler();
}

typedef void (*BenchHandler)(void);

typedef struct {
    uint32_t *initialStack;
    BenchHandler exceptions[15]; /* Reset (1) .. SysTick (15) */
    BenchHandler interrupts[32];
} BenchVectorTable;

extern const BenchVectorTable benchVectorTable;

__attribute__((section(".bench_vectors"), used)) const BenchVectorTable benchVectorTable = {
    &__bench_stack_top,
    {
        BenchResetHandler,                           /* 1 reset */
        BenchDefaultHandler,                         /* 2 NMI */
        BenchDefaultHandler,                         /* 3 HardFault */
        BenchDefaultHandler,                         /* 4 MemManage */
        BenchDefaultHandler,                         /* 5 BusFault */
        BenchDefaultHandler,                         /* 6 UsageFault */
        NULL, NULL, NULL, NULL, BenchDefaultHandler, /* 11 SVCall */
        BenchDefaultHandler,                         /* 12 DebugMonitor */
        NULL, BenchDefaultHandler,                   /* 14 PendSV */
        SysTick_Handler                              /* 15 SysTick */
    },
    { BenchDefaultHandler, BenchDefaultHandler, BenchDefaultHandler, BenchDefaultHandler,
      BenchDefaultHandler, BenchDefaultHandler, BenchDefaultHandler, BenchDefaultHandler,
      BenchDefaultHandler, BenchDefaultHandler, BenchDefaultHandler, BenchDefaultHandler,
      BenchDefaultHandler, BenchDefaultHandler, BenchDefaultHandler, BenchDefaultHandler,
      BenchDefaultHandler, BenchDefaultHandler, BenchDefaultHandler, BenchDefaultHandler,
      BenchDefaultHandler, BenchDefaultHandler, BenchDefaultHandler, BenchDefaultHandler,
      BenchDefaultHandler, BenchDefaultHandler, BenchDefaultHandler, BenchDefaultHandler,
      BenchDefaultHandler, BenchDefaultHandler, BenchDefaultHandler, BenchDefaultHandler }
};

/* ---- semihosting (Arm semihosting specification: BKPT 0xAB, r0 = operation, r1 = block) ----
 * The console is the special file ":tt" opened for writing (mode 4, "w"): QEMU sends it to its own
 * stdout. (SYS_WRITE0 would go to QEMU's stderr.) */
#define BENCH_SH_SYS_OPEN          0x01u
#define BENCH_SH_SYS_WRITE         0x05u
#define BENCH_SH_SYS_EXIT          0x18u
#define BENCH_SH_SYS_EXIT_EXTENDED 0x20u
#define BENCH_SH_APPLICATION_EXIT  0x20026u
#define BENCH_SH_MODE_WRITE        4u

static uint32_t BenchSemihost(uint32_t operation, const void *block)
{
    register uint32_t r0 __asm__("r0") = operation;
    register const void *r1 __asm__("r1") = block;
    __asm__ volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}

static uint32_t benchConsole = 0xFFFFFFFFu;

void BenchBoardPuts(const char *text)
{
    uint32_t len = 0u;
    uint32_t block[3];
    while (text[len] != '\0') {
        len++;
    }
    if (benchConsole == 0xFFFFFFFFu) {
        static const char name[] = ":tt";
        block[0] = (uint32_t)(uintptr_t)name;
        block[1] = BENCH_SH_MODE_WRITE;
        block[2] = (uint32_t)(sizeof name - 1u);
        benchConsole = BenchSemihost(BENCH_SH_SYS_OPEN, block);
    }
    block[0] = benchConsole;
    block[1] = (uint32_t)(uintptr_t)text;
    block[2] = len;
    (void)BenchSemihost(BENCH_SH_SYS_WRITE, block);
}

static void BenchExit(int status) __attribute__((noreturn));
static void BenchExit(int status)
{
    const uint32_t block[2] = { BENCH_SH_APPLICATION_EXIT, (uint32_t)status };
    (void)BenchSemihost(BENCH_SH_SYS_EXIT_EXTENDED, block);
    (void)BenchSemihost(BENCH_SH_SYS_EXIT, (const void *)(uintptr_t)BENCH_SH_APPLICATION_EXIT);
    for (;;) {
    }
}

void BenchResetHandler(void)
{
    uint32_t *dst;
    const uint32_t *src;
#if defined(__ARM_FP)
    BENCH_SCB_CPACR |= (0xFu << 20); /* CP10, CP11: full access */
    __asm__ volatile("dsb\n\tisb" ::: "memory");
#endif
    BENCH_SCB_VTOR = (uint32_t)(uintptr_t)&benchVectorTable;
    src = &__bench_data_load;
    for (dst = &__bench_data_start; dst < &__bench_data_end; ++dst, ++src) {
        *dst = *src;
    }
    for (dst = &__bench_bss_start; dst < &__bench_bss_end; ++dst) {
        *dst = 0u;
    }
    BenchExit(main());
}

void BenchDefaultHandler(void)
{
    uint32_t ipsr;
    char text[] = "bench board: exception 000\n";
    const uint32_t at = (uint32_t)sizeof text - 5u;
    __asm__ volatile("mrs %0, ipsr" : "=r"(ipsr));
    ipsr &= 0x1FFu;
    text[at] = (char)('0' + (ipsr / 100u) % 10u);
    text[at + 1u] = (char)('0' + (ipsr / 10u) % 10u);
    text[at + 2u] = (char)('0' + ipsr % 10u);
    BenchBoardPuts(text);
    BenchExit((int)(128u + (ipsr & 0x7Fu)));
}
