/*
 * microbit_startup.c — minimal board support for the q31 test images on QEMU `microbit`
 * (Cortex-M0, ARMv6-M: no VTOR, no FPU): vector table at the reset address 0, reset handler
 * (copy .data, zero .bss, main, exit through semihosting with main's return value), the console
 * (semihosting ":tt", which QEMU sends to its stdout) behind bench_board.h's BenchBoardPuts.
 * Any other exception prints its number and exits with 128 + number.
 */
#include <stddef.h>
#include <stdint.h>

#include "bench_board.h"

extern uint32_t __q31_stack_top;
extern uint32_t __q31_data_start, __q31_data_end, __q31_data_load;
extern uint32_t __q31_bss_start, __q31_bss_end;

void Q31ResetHandler(void) __attribute__((noreturn));
void Q31DefaultHandler(void) __attribute__((noreturn));

__attribute__((weak)) void SysTick_Handler(void)
{
    Q31DefaultHandler();
}

typedef void (*Q31Handler)(void);

typedef struct {
    uint32_t *initialStack;
    Q31Handler exceptions[15]; /* Reset (1) .. SysTick (15) */
} Q31VectorTable;

extern const Q31VectorTable q31VectorTable;

__attribute__((section(".q31_vectors"), used))
const Q31VectorTable q31VectorTable = { &__q31_stack_top,
                                        {
                                            Q31ResetHandler,   /* 1 reset */
                                            Q31DefaultHandler, /* 2 NMI */
                                            Q31DefaultHandler, /* 3 HardFault */
                                            NULL, NULL, NULL, NULL, NULL, NULL, NULL,
                                            Q31DefaultHandler,             /* 11 SVCall */
                                            NULL, NULL, Q31DefaultHandler, /* 14 PendSV */
                                            SysTick_Handler                /* 15 SysTick */
                                        } };

/* Arm semihosting: BKPT 0xAB, r0 = operation, r1 = parameter block. */
#define Q31_SH_SYS_OPEN          0x01u
#define Q31_SH_SYS_WRITE         0x05u
#define Q31_SH_SYS_EXIT          0x18u
#define Q31_SH_SYS_EXIT_EXTENDED 0x20u
#define Q31_SH_APPLICATION_EXIT  0x20026u

static uint32_t Semihost(uint32_t operation, const void *block)
{
    register uint32_t r0 __asm__("r0") = operation;
    register const void *r1 __asm__("r1") = block;
    __asm__ volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}

static uint32_t console = 0xFFFFFFFFu;

void BenchBoardPuts(const char *text)
{
    uint32_t len = 0u;
    uint32_t block[3];
    while (text[len] != '\0') {
        len++;
    }
    if (console == 0xFFFFFFFFu) {
        static const char name[] = ":tt";
        block[0] = (uint32_t)(uintptr_t)name;
        block[1] = 4u; /* "w" */
        block[2] = (uint32_t)(sizeof name - 1u);
        console = Semihost(Q31_SH_SYS_OPEN, block);
    }
    block[0] = console;
    block[1] = (uint32_t)(uintptr_t)text;
    block[2] = len;
    (void)Semihost(Q31_SH_SYS_WRITE, block);
}

static void Exit(int status) __attribute__((noreturn));
static void Exit(int status)
{
    const uint32_t block[2] = { Q31_SH_APPLICATION_EXIT, (uint32_t)status };
    (void)Semihost(Q31_SH_SYS_EXIT_EXTENDED, block);
    (void)Semihost(Q31_SH_SYS_EXIT, (const void *)(uintptr_t)Q31_SH_APPLICATION_EXIT);
    for (;;) {
    }
}

void Q31ResetHandler(void)
{
    uint32_t *dst;
    const uint32_t *src = &__q31_data_load;
    for (dst = &__q31_data_start; dst < &__q31_data_end; ++dst, ++src) {
        *dst = *src;
    }
    for (dst = &__q31_bss_start; dst < &__q31_bss_end; ++dst) {
        *dst = 0u;
    }
    Exit(main());
}

void Q31DefaultHandler(void)
{
    uint32_t ipsr;
    char text[] = "microbit board: exception 000\n";
    const uint32_t at = (uint32_t)sizeof text - 5u;
    __asm__ volatile("mrs %0, ipsr" : "=r"(ipsr));
    ipsr &= 0x3Fu;
    text[at] = (char)('0' + (ipsr / 100u) % 10u);
    text[at + 1u] = (char)('0' + (ipsr / 10u) % 10u);
    text[at + 2u] = (char)('0' + ipsr % 10u);
    BenchBoardPuts(text);
    Exit((int)(128u + ipsr));
}
