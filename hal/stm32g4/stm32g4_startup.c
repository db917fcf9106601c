/*
 * stm32g4_startup.c — vector table, Reset_Handler and fault handling for the STM32G474RE.
 * See stm32g4_startup.h. Vector table layout: ARMv7-M (word 0 initial MSP, words 1..15 system
 * exceptions), then the 102 STM32G474 peripheral vectors of RM0440 §13.3 Table 97 (positions
 * 0..101; 85 is reserved). The linker script puts .isr_vector at 0x08000000 (flash; aliased at 0
 * when booting from main flash) and checks its size (4 x 118 bytes).
 */
#include "stm32g4_startup.h"

#include "stm32g474_regs.h"
#include "stm32g4_clock.h"
#include "stm32g4_timeout.h"

#include <stddef.h>

int main(void);

/* Symbols of stm32g474re.ld. */
extern uint32_t __stack_top;
extern uint32_t __data_start, __data_end, __data_load;
extern uint32_t __bss_start, __bss_end;
typedef void (*Stm32g4InitFunction)(void);
extern Stm32g4InitFunction __preinit_array_start[], __preinit_array_end[];
extern Stm32g4InitFunction __init_array_start[], __init_array_end[];

typedef void (*Stm32g4Handler)(void);

typedef struct {
    uint32_t *initialStack;        /* word 0: MSP at reset = top of SRAM */
    Stm32g4Handler exceptions[15]; /* words 1..15: Reset .. SysTick */
    Stm32g4Handler interrupts[STM32G4_IRQ_COUNT];
} Stm32g4VectorTable;

/* Fault record kept across resets (.noinit: neither loaded nor zeroed). */
#define FAULT_RECORD_MAGIC 0xFA017C0Du
typedef struct {
    uint32_t magic;
    uint32_t exception;
    uint32_t faultResets;
    uint32_t check; /* ~(magic ^ exception ^ faultResets) */
} FaultRecord;

__attribute__((section(".noinit"))) static FaultRecord faultRecord;

#define STM32G4_WEAK_HANDLER __attribute__((weak, alias("Stm32g4DefaultHandler")))
void NMI_Handler(void) STM32G4_WEAK_HANDLER;
void HardFault_Handler(void) STM32G4_WEAK_HANDLER;
void MemManage_Handler(void) STM32G4_WEAK_HANDLER;
void BusFault_Handler(void) STM32G4_WEAK_HANDLER;
void UsageFault_Handler(void) STM32G4_WEAK_HANDLER;
void SVC_Handler(void) STM32G4_WEAK_HANDLER;
void DebugMon_Handler(void) STM32G4_WEAK_HANDLER;
void PendSV_Handler(void) STM32G4_WEAK_HANDLER;
void SysTick_Handler(void) STM32G4_WEAK_HANDLER;
void ADC1_2_IRQHandler(void) STM32G4_WEAK_HANDLER;
void TIM2_IRQHandler(void) STM32G4_WEAK_HANDLER;

/* Referenced by the linker script (KEEP) and by VTOR. */
extern const Stm32g4VectorTable stm32g4VectorTable;

__attribute__((section(".isr_vector"), used))
const Stm32g4VectorTable stm32g4VectorTable = {
    .initialStack = &__stack_top,
    .exceptions = {
        Reset_Handler,         /*  1 */
        NMI_Handler,           /*  2 (also the HSE clock security system) */
        HardFault_Handler,     /*  3 */
        MemManage_Handler,     /*  4 */
        BusFault_Handler,      /*  5 */
        UsageFault_Handler,    /*  6 */
        NULL, NULL, NULL, NULL,/*  7..10 reserved */
        SVC_Handler,           /* 11 */
        DebugMon_Handler,      /* 12 */
        NULL,                  /* 13 reserved */
        PendSV_Handler,        /* 14 */
        SysTick_Handler,       /* 15 */
    },
    .interrupts = {
        Stm32g4DefaultHandler, /*   0 */
        Stm32g4DefaultHandler, /*   1 */
        Stm32g4DefaultHandler, /*   2 */
        Stm32g4DefaultHandler, /*   3 */
        Stm32g4DefaultHandler, /*   4 */
        Stm32g4DefaultHandler, /*   5 */
        Stm32g4DefaultHandler, /*   6 */
        Stm32g4DefaultHandler, /*   7 */
        Stm32g4DefaultHandler, /*   8 */
        Stm32g4DefaultHandler, /*   9 */
        Stm32g4DefaultHandler, /*  10 */
        Stm32g4DefaultHandler, /*  11 */
        Stm32g4DefaultHandler, /*  12 */
        Stm32g4DefaultHandler, /*  13 */
        Stm32g4DefaultHandler, /*  14 */
        Stm32g4DefaultHandler, /*  15 */
        Stm32g4DefaultHandler, /*  16 */
        Stm32g4DefaultHandler, /*  17 */
        ADC1_2_IRQHandler,     /*  18 */
        Stm32g4DefaultHandler, /*  19 */
        Stm32g4DefaultHandler, /*  20 */
        Stm32g4DefaultHandler, /*  21 */
        Stm32g4DefaultHandler, /*  22 */
        Stm32g4DefaultHandler, /*  23 */
        Stm32g4DefaultHandler, /*  24 */
        Stm32g4DefaultHandler, /*  25 */
        Stm32g4DefaultHandler, /*  26 */
        Stm32g4DefaultHandler, /*  27 */
        TIM2_IRQHandler,       /*  28 */
        Stm32g4DefaultHandler, /*  29 */
        Stm32g4DefaultHandler, /*  30 */
        Stm32g4DefaultHandler, /*  31 */
        Stm32g4DefaultHandler, /*  32 */
        Stm32g4DefaultHandler, /*  33 */
        Stm32g4DefaultHandler, /*  34 */
        Stm32g4DefaultHandler, /*  35 */
        Stm32g4DefaultHandler, /*  36 */
        Stm32g4DefaultHandler, /*  37 */
        Stm32g4DefaultHandler, /*  38 */
        Stm32g4DefaultHandler, /*  39 */
        Stm32g4DefaultHandler, /*  40 */
        Stm32g4DefaultHandler, /*  41 */
        Stm32g4DefaultHandler, /*  42 */
        Stm32g4DefaultHandler, /*  43 */
        Stm32g4DefaultHandler, /*  44 */
        Stm32g4DefaultHandler, /*  45 */
        Stm32g4DefaultHandler, /*  46 */
        Stm32g4DefaultHandler, /*  47 */
        Stm32g4DefaultHandler, /*  48 */
        Stm32g4DefaultHandler, /*  49 */
        Stm32g4DefaultHandler, /*  50 */
        Stm32g4DefaultHandler, /*  51 */
        Stm32g4DefaultHandler, /*  52 */
        Stm32g4DefaultHandler, /*  53 */
        Stm32g4DefaultHandler, /*  54 */
        Stm32g4DefaultHandler, /*  55 */
        Stm32g4DefaultHandler, /*  56 */
        Stm32g4DefaultHandler, /*  57 */
        Stm32g4DefaultHandler, /*  58 */
        Stm32g4DefaultHandler, /*  59 */
        Stm32g4DefaultHandler, /*  60 */
        Stm32g4DefaultHandler, /*  61 */
        Stm32g4DefaultHandler, /*  62 */
        Stm32g4DefaultHandler, /*  63 */
        Stm32g4DefaultHandler, /*  64 */
        Stm32g4DefaultHandler, /*  65 */
        Stm32g4DefaultHandler, /*  66 */
        Stm32g4DefaultHandler, /*  67 */
        Stm32g4DefaultHandler, /*  68 */
        Stm32g4DefaultHandler, /*  69 */
        Stm32g4DefaultHandler, /*  70 */
        Stm32g4DefaultHandler, /*  71 */
        Stm32g4DefaultHandler, /*  72 */
        Stm32g4DefaultHandler, /*  73 */
        Stm32g4DefaultHandler, /*  74 */
        Stm32g4DefaultHandler, /*  75 */
        Stm32g4DefaultHandler, /*  76 */
        Stm32g4DefaultHandler, /*  77 */
        Stm32g4DefaultHandler, /*  78 */
        Stm32g4DefaultHandler, /*  79 */
        Stm32g4DefaultHandler, /*  80 */
        Stm32g4DefaultHandler, /*  81 */
        Stm32g4DefaultHandler, /*  82 */
        Stm32g4DefaultHandler, /*  83 */
        Stm32g4DefaultHandler, /*  84 */
        Stm32g4DefaultHandler, /*  85 */
        Stm32g4DefaultHandler, /*  86 */
        Stm32g4DefaultHandler, /*  87 */
        Stm32g4DefaultHandler, /*  88 */
        Stm32g4DefaultHandler, /*  89 */
        Stm32g4DefaultHandler, /*  90 */
        Stm32g4DefaultHandler, /*  91 */
        Stm32g4DefaultHandler, /*  92 */
        Stm32g4DefaultHandler, /*  93 */
        Stm32g4DefaultHandler, /*  94 */
        Stm32g4DefaultHandler, /*  95 */
        Stm32g4DefaultHandler, /*  96 */
        Stm32g4DefaultHandler, /*  97 */
        Stm32g4DefaultHandler, /*  98 */
        Stm32g4DefaultHandler, /*  99 */
        Stm32g4DefaultHandler, /* 100 */
        Stm32g4DefaultHandler, /* 101 */
    },
};

/*
 * Reset entry. Naked and in assembly on purpose: the FPU (CP10/CP11) must be enabled before the
 * first floating-point instruction, and a C function could be given one (a VFP register save,
 * a float copy) by the compiler. CPACR = 0xE000ED88 (ARM DUI 0553 §4.6.1), bits 20..23 = 0b1111.
 */
__attribute__((naked)) void Reset_Handler(void)
{
    __asm__ volatile("movw   r0, #0xED88          \n\t"
                     "movt   r0, #0xE000          \n\t"
                     "ldr    r1, [r0]             \n\t"
                     "orr    r1, r1, #0x00F00000  \n\t"
                     "str    r1, [r0]             \n\t"
                     "dsb                         \n\t"
                     "isb                         \n\t"
                     "b      Stm32g4StartupRun    \n\t");
}

void Stm32g4StartupRun(void)
{
    const uint32_t *src = &__data_load;
    uint32_t *dst;
    Stm32g4InitFunction *f;
    Stm32g4ClockStatus clock;

    for (dst = &__data_start; dst < &__data_end; ++dst, ++src) {
        *dst = *src;
    }
    for (dst = &__bss_start; dst < &__bss_end; ++dst) {
        *dst = 0u;
    }
    STM32G4_SCB_VTOR = (uint32_t)(uintptr_t)&stm32g4VectorTable;
    __asm__ volatile("dsb\n\tisb" ::: "memory");

    /* C99 code has no constructors; the loops cost nothing and keep libraries honest. */
    for (f = __preinit_array_start; f < __preinit_array_end; ++f) {
        (*f)();
    }
    for (f = __init_array_start; f < __init_array_end; ++f) {
        (*f)();
    }

    Stm32g4TimeoutInitialise();
    clock = Stm32g4ClockInitialise(); /* also kept by the clock module: main checks it */
    if (clock == STM32G4_CLOCK_NOT_RUN) {
        Stm32g4SystemReset(); /* cannot happen: Init always sets a result */
    }
    (void)main(); /* main runs forever; a return is an error */
    Stm32g4SystemReset();
}

static bool FaultRecordValid(void)
{
    return (faultRecord.magic == FAULT_RECORD_MAGIC) &&
           (faultRecord.check ==
            ~(faultRecord.magic ^ faultRecord.exception ^ faultRecord.faultResets));
}

bool Stm32g4StartupLastFault(uint32_t *exception, uint32_t *faultResets)
{
    if ((exception == NULL) || (faultResets == NULL) || !FaultRecordValid()) {
        return false;
    }
    *exception = faultRecord.exception;
    *faultResets = faultRecord.faultResets;
    return true;
}

void Stm32g4SystemReset(void)
{
    __asm__ volatile("dsb" ::: "memory");
    STM32G4_SCB_AIRCR = STM32G4_SCB_AIRCR_RESET;
    __asm__ volatile("dsb" ::: "memory");
    for (;;) {
        /* the reset takes effect within a few cycles */
        __asm__ volatile("nop");
    }
}

void Stm32g4DefaultHandler(void)
{
    uint32_t ipsr;
    uint32_t resets;

    __asm__ volatile("mrs %0, ipsr" : "=r"(ipsr));
    resets = FaultRecordValid() ? faultRecord.faultResets + 1u : 1u;
    faultRecord.magic = FAULT_RECORD_MAGIC;
    faultRecord.exception = ipsr & 0x1FFu;
    faultRecord.faultResets = resets;
    faultRecord.check = ~(faultRecord.magic ^ faultRecord.exception ^ faultRecord.faultResets);
    STM32G4_RCC_CICR = STM32G4_RCC_CICR_CSSC; /* CSS NMI flag (harmless otherwise) */
    Stm32g4SystemReset();
}
