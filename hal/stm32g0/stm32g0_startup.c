/*
 * stm32g0_startup.c — vector table, Reset_Handler, SysTick and the default handler of the
 * STM32G0B1RE (Cortex-M0+: 16 core vectors, 32 peripheral vectors, RM0444 §12.1 table 54). The
 * linker script hal/stm32g0/stm32g0b1re.ld puts .isr_vector at 0x08000000. No FPU (nothing to
 * enable before C runs), no C library start-up: .data copied, .bss zeroed, then main.
 */
#include "stm32g0_startup.h"

#include <stddef.h>
#include <stdint.h>

#define STM32G0_SCB_VTOR    (*(volatile uint32_t *)0xE000ED08u)
#define STM32G0_SCB_AIRCR   (*(volatile uint32_t *)0xE000ED0Cu)
#define STM32G0_AIRCR_RESET 0x05FA0004u /* VECTKEY | SYSRESETREQ */
#define STM32G0_SYST_CSR    (*(volatile uint32_t *)0xE000E010u)
#define STM32G0_SYST_RVR    (*(volatile uint32_t *)0xE000E014u)
#define STM32G0_SYST_CVR    (*(volatile uint32_t *)0xE000E018u)
#define STM32G0_SYST_ENABLE 7u /* ENABLE | TICKINT | CLKSOURCE = core clock */

extern uint32_t __data_load;
extern uint32_t __data_start;
extern uint32_t __data_end;
extern uint32_t __bss_start;
extern uint32_t __bss_end;
extern uint32_t __stack_top;

int main(void);
void Reset_Handler(void);
void SysTick_Handler(void);

static volatile uint32_t millis;

typedef void (*Stm32g0Vector)(void);

typedef struct {
    uint32_t *stackTop;
    Stm32g0Vector vectors[15 + 32];
} Stm32g0VectorTable;

#define STM32G0_WEAK_HANDLER __attribute__((weak, alias("Stm32g0DefaultHandler")))
void NMI_Handler(void) STM32G0_WEAK_HANDLER;
void HardFault_Handler(void) STM32G0_WEAK_HANDLER;
void SVC_Handler(void) STM32G0_WEAK_HANDLER;
void PendSV_Handler(void) STM32G0_WEAK_HANDLER;
void TIM16_FDCAN_IT0_IRQHandler(void) STM32G0_WEAK_HANDLER;
void TIM17_FDCAN_IT1_IRQHandler(void) STM32G0_WEAK_HANDLER;

__attribute__((section(".isr_vector"), used)) static const Stm32g0VectorTable stm32g0VectorTable = {
    &__stack_top,
    {
        Reset_Handler,              /*  1 */
        NMI_Handler,                /*  2 */
        HardFault_Handler,          /*  3 */
        NULL,                       /*  4 reserved (no MemManage on Armv6-M) */
        NULL,                       /*  5 reserved */
        NULL,                       /*  6 reserved */
        NULL,                       /*  7 reserved */
        NULL,                       /*  8 reserved */
        NULL,                       /*  9 reserved */
        NULL,                       /* 10 reserved */
        SVC_Handler,                /* 11 */
        NULL,                       /* 12 reserved */
        NULL,                       /* 13 reserved */
        PendSV_Handler,             /* 14 */
        SysTick_Handler,            /* 15 */
        Stm32g0DefaultHandler,      /* IRQ 0 WWDG */
        Stm32g0DefaultHandler,      /* IRQ 1 PVD_VDDIO2 */
        Stm32g0DefaultHandler,      /* IRQ 2 RTC_TAMP */
        Stm32g0DefaultHandler,      /* IRQ 3 FLASH */
        Stm32g0DefaultHandler,      /* IRQ 4 RCC_CRS */
        Stm32g0DefaultHandler,      /* IRQ 5 EXTI0_1 */
        Stm32g0DefaultHandler,      /* IRQ 6 EXTI2_3 */
        Stm32g0DefaultHandler,      /* IRQ 7 EXTI4_15 */
        Stm32g0DefaultHandler,      /* IRQ 8 USB_UCPD1_2 */
        Stm32g0DefaultHandler,      /* IRQ 9 DMA1_Channel1 */
        Stm32g0DefaultHandler,      /* IRQ 10 DMA1_Channel2_3 */
        Stm32g0DefaultHandler,      /* IRQ 11 DMA1_Ch4_7_DMA2_Ch1_5_DMAMUX_OVR */
        Stm32g0DefaultHandler,      /* IRQ 12 ADC1_COMP */
        Stm32g0DefaultHandler,      /* IRQ 13 TIM1_BRK_UP_TRG_COM */
        Stm32g0DefaultHandler,      /* IRQ 14 TIM1_CC */
        Stm32g0DefaultHandler,      /* IRQ 15 TIM2 */
        Stm32g0DefaultHandler,      /* IRQ 16 TIM3_TIM4 */
        Stm32g0DefaultHandler,      /* IRQ 17 TIM6_DAC_LPTIM1 */
        Stm32g0DefaultHandler,      /* IRQ 18 TIM7_LPTIM2 */
        Stm32g0DefaultHandler,      /* IRQ 19 TIM14 */
        Stm32g0DefaultHandler,      /* IRQ 20 TIM15 */
        TIM16_FDCAN_IT0_IRQHandler, /* IRQ 21 TIM16_FDCAN_IT0 */
        TIM17_FDCAN_IT1_IRQHandler, /* IRQ 22 TIM17_FDCAN_IT1 */
        Stm32g0DefaultHandler,      /* IRQ 23 I2C1 */
        Stm32g0DefaultHandler,      /* IRQ 24 I2C2_3 */
        Stm32g0DefaultHandler,      /* IRQ 25 SPI1 */
        Stm32g0DefaultHandler,      /* IRQ 26 SPI2_3 */
        Stm32g0DefaultHandler,      /* IRQ 27 USART1 */
        Stm32g0DefaultHandler,      /* IRQ 28 USART2_LPUART2 */
        Stm32g0DefaultHandler,      /* IRQ 29 USART3_4_5_6_LPUART1 */
        Stm32g0DefaultHandler,      /* IRQ 30 CEC */
        Stm32g0DefaultHandler,      /* IRQ 31 AES_RNG */
    },
};

void Reset_Handler(void)
{
    const uint32_t *src = &__data_load;
    uint32_t *dst;
    for (dst = &__data_start; dst < &__data_end; ++dst, ++src) {
        *dst = *src;
    }
    for (dst = &__bss_start; dst < &__bss_end; ++dst) {
        *dst = 0u;
    }
    STM32G0_SCB_VTOR = (uint32_t)(uintptr_t)&stm32g0VectorTable;
    __asm__ volatile("dsb\n\tisb" ::: "memory");
    (void)main(); /* main runs forever; a return is an error */
    Stm32g0SystemReset();
}

void Stm32g0TickStart(uint32_t coreClockHz)
{
    STM32G0_SYST_CSR = 0u;
    STM32G0_SYST_RVR = (coreClockHz / 1000u) - 1u;
    STM32G0_SYST_CVR = 0u;
    STM32G0_SYST_CSR = STM32G0_SYST_ENABLE;
}

void SysTick_Handler(void)
{
    millis = millis + 1u;
}

uint32_t Stm32g0Millis(void)
{
    return millis;
}

void Stm32g0SystemReset(void)
{
    __asm__ volatile("dsb" ::: "memory");
    STM32G0_SCB_AIRCR = STM32G0_AIRCR_RESET;
    __asm__ volatile("dsb" ::: "memory");
    for (;;) {
        /* the reset takes effect within a few cycles */
        __asm__ volatile("nop");
    }
}

void Stm32g0DefaultHandler(void)
{
    Stm32g0SystemReset();
}
