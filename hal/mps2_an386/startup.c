/*
 * startup.c — reset and exception vectors for QEMU mps2-an386 (Cortex-M4F).
 *
 * The vector table goes to the section .vectors, which the linker script puts at address 0, the
 * reset address of this machine (VTOR resets to 0). Word 0 is the initial main stack pointer,
 * word 1 the reset handler, then the 14 other system exceptions and the 32 external interrupts.
 */
#include "mps2_an386.h"
#include "semihost.h"

#include <stdint.h>
#include <stdlib.h>

/* Symbols of mps2_an386.ld. */
extern uint32_t __stack_top;
extern uint32_t __data_start, __data_end, __data_load;
extern uint32_t __bss_start, __bss_end;
typedef void (*Mps2InitFunction)(void);
extern Mps2InitFunction __preinit_array_start[], __preinit_array_end[];
extern Mps2InitFunction __init_array_start[], __init_array_end[];

typedef void (*Mps2Handler)(void);

typedef struct {
    uint32_t *initialStack;     /* word 0: loaded into MSP at reset */
    Mps2Handler exceptions[15]; /* words 1..15: Reset .. SysTick */
    Mps2Handler interrupts[MPS2_AN386_IRQ_COUNT];
} Mps2VectorTable;

#define MPS2_WEAK_HANDLER __attribute__((weak, alias("Mps2DefaultHandler")))
void NMI_Handler(void) MPS2_WEAK_HANDLER;
void HardFault_Handler(void) MPS2_WEAK_HANDLER;
void MemManage_Handler(void) MPS2_WEAK_HANDLER;
void BusFault_Handler(void) MPS2_WEAK_HANDLER;
void UsageFault_Handler(void) MPS2_WEAK_HANDLER;
void SVC_Handler(void) MPS2_WEAK_HANDLER;
void DebugMon_Handler(void) MPS2_WEAK_HANDLER;
void PendSV_Handler(void) MPS2_WEAK_HANDLER;
void SysTick_Handler(void) MPS2_WEAK_HANDLER;

/* Declared for -Wmissing-prototypes; referenced from the linker script's KEEP. */
extern const Mps2VectorTable mps2VectorTable;

__attribute__((section(".vectors"), used))
const Mps2VectorTable mps2VectorTable = {
    .initialStack = &__stack_top,
    .exceptions = {
        [0] = Reset_Handler,        /* 1 */
        [1] = NMI_Handler,          /* 2 */
        [2] = HardFault_Handler,    /* 3 */
        [3] = MemManage_Handler,    /* 4 */
        [4] = BusFault_Handler,     /* 5 */
        [5] = UsageFault_Handler,   /* 6 */
        /* 7..10 reserved */
        [10] = SVC_Handler,         /* 11 */
        [11] = DebugMon_Handler,    /* 12 */
        /* 13 reserved */
        [13] = PendSV_Handler,      /* 14 */
        [14] = SysTick_Handler,     /* 15 */
    },
    .interrupts = {
        Mps2DefaultHandler, Mps2DefaultHandler, Mps2DefaultHandler, Mps2DefaultHandler,
        Mps2DefaultHandler, Mps2DefaultHandler, Mps2DefaultHandler, Mps2DefaultHandler,
        Mps2DefaultHandler, Mps2DefaultHandler, Mps2DefaultHandler, Mps2DefaultHandler,
        Mps2DefaultHandler, Mps2DefaultHandler, Mps2DefaultHandler, Mps2DefaultHandler,
        Mps2DefaultHandler, Mps2DefaultHandler, Mps2DefaultHandler, Mps2DefaultHandler,
        Mps2DefaultHandler, Mps2DefaultHandler, Mps2DefaultHandler, Mps2DefaultHandler,
        Mps2DefaultHandler, Mps2DefaultHandler, Mps2DefaultHandler, Mps2DefaultHandler,
        Mps2DefaultHandler, Mps2DefaultHandler, Mps2DefaultHandler, Mps2DefaultHandler,
    },
};

void Reset_Handler(void)
{
    /* 1. FPU: CP10 and CP11 full access (CPACR bits 20..23), then DSB/ISB so the next instruction
     *    sees it. Nothing before this point may execute a VFP instruction. */
    MPS2_SCB_CPACR |= (0xFu << 20);
    __asm__ volatile("dsb\n\tisb" ::: "memory");

    MPS2_SCB_VTOR = (uint32_t)(uintptr_t)&mps2VectorTable;

    /* 2. .data: copy the initial values from their load address (after the code) to SRAM. */
    const uint32_t *src = &__data_load;
    for (uint32_t *dst = &__data_start; dst < &__data_end; ++dst, ++src) {
        *dst = *src;
    }
    /* 3. .bss: zero. */
    for (uint32_t *dst = &__bss_start; dst < &__bss_end; ++dst) {
        *dst = 0u;
    }
    /* 4. Constructors, if any (C code rarely has them; newlib's own need none). */
    for (Mps2InitFunction *f = __preinit_array_start; f < __preinit_array_end; ++f) {
        (*f)();
    }
    for (Mps2InitFunction *f = __init_array_start; f < __init_array_end; ++f) {
        (*f)();
    }

    /* 5. main, then exit(): flushes stdio and ends in _exit (syscalls.c), i.e. semihosting
     *    SYS_EXIT_EXTENDED with main's return value as QEMU's exit status. */
    exit(main());
}

void Mps2DefaultHandler(void)
{
    uint32_t ipsr;
    __asm__ volatile("mrs %0, ipsr" : "=r"(ipsr));
    const uint32_t exception = ipsr & 0x1FFu;

    char message[] = "mps2_an386: unexpected exception 000\n";
    const uint32_t at = sizeof message - 5u;
    message[at] = (char)('0' + (exception / 100u) % 10u);
    message[at + 1u] = (char)('0' + (exception / 10u) % 10u);
    message[at + 2u] = (char)('0' + exception % 10u);
    const uint32_t status = 128u + (exception & 0x7Fu); /* 128..255 */
    SemihostPuts(message);
    SemihostExit((int)status);
}
