/*
 * stm32g474_regs.h — the STM32G474RE registers this port touches, nothing more.
 *
 * Written for this project from ST RM0440 ("STM32G4 Series advanced Arm-based 32-bit MCUs",
 * reference manual; chapter numbers as in Rev 4..8: 3 FLASH, 6 PWR, 7 RCC, 9 GPIO, 13 NVIC,
 * 21 ADC, 29 TIM2..TIM5, 31 TIM6/TIM7, 39 SPI, 44 FDCAN — the chapter titles are authoritative if
 * a revision renumbers them) and ARM DUI 0553 (Cortex-M4 Devices Generic User Guide) for the core
 * registers (SCB, NVIC, DWT). No vendor (CMSIS/HAL/LL) header is used or copied.
 *
 * Conventions: STM32G4_xxx_BASE is a peripheral base address, STM32G4_<PERIPH>_<REG> a register
 * (volatile uint32_t lvalue), STM32G4_<PERIPH>_<REG>_<FIELD> a bit mask or shift (_POS).
 */
#ifndef STM32G474_REGS_H
#define STM32G474_REGS_H

#include <stdint.h>

#define STM32G4_REG32(address) (*(volatile uint32_t *)(uintptr_t)(address))
#define STM32G4_REG8(address)  (*(volatile uint8_t *)(uintptr_t)(address))

/* ---- memory map (RM0440 §2.2.2, Table 4) ----------------------------------------------------- */
#define STM32G4_FLASH_BASE        0x08000000u /* 512 KB main flash (G474RE) */
#define STM32G4_SRAM_BASE         0x20000000u /* SRAM1 80 KB + SRAM2 16 KB, contiguous */
#define STM32G4_CCMSRAM_BASE      0x10000000u /* CCM SRAM 32 KB (also aliased at 0x20018000) */
#define STM32G4_TIM2_BASE         0x40000000u
#define STM32G4_TIM3_BASE         0x40000400u
#define STM32G4_TIM6_BASE         0x40001000u
#define STM32G4_FDCAN1_BASE       0x40006400u
#define STM32G4_FDCAN_CONFIG_BASE 0x40006500u /* FDCAN_CKDIV, common to the three instances */
#define STM32G4_PWR_BASE          0x40007000u
#define STM32G4_SRAMCAN_BASE      0x4000A400u /* FDCAN message RAM: 3 x 212 words, FDCAN1 first */
#define STM32G4_SPI1_BASE         0x40013000u
#define STM32G4_RCC_BASE          0x40021000u
#define STM32G4_FLASH_R_BASE      0x40022000u
#define STM32G4_GPIOA_BASE        0x48000000u
#define STM32G4_GPIOB_BASE        0x48000400u
#define STM32G4_ADC1_BASE         0x50000000u
#define STM32G4_ADC12_COMMON_BASE 0x50000300u

/* ---- Cortex-M4 core (ARM DUI 0553: 4.2 NVIC, 4.3 SCB, 4.6 FPU; ARMv7-M ARM C1.8 DWT) -------- */
#define STM32G4_SCB_ICSR                 STM32G4_REG32(0xE000ED04u)
#define STM32G4_SCB_VTOR                 STM32G4_REG32(0xE000ED08u)
#define STM32G4_SCB_AIRCR                STM32G4_REG32(0xE000ED0Cu)
#define STM32G4_SCB_AIRCR_RESET          0x05FA0004u /* VECTKEY | SYSRESETREQ */
#define STM32G4_SCB_CPACR                STM32G4_REG32(0xE000ED88u)
#define STM32G4_SCB_CPACR_CP10_CP11_FULL ((uint32_t)0xFu << 20)
#define STM32G4_SCB_CPACR_ADDRESS        0xE000ED88u
#define STM32G4_CORE_DEMCR               STM32G4_REG32(0xE000EDFCu)
#define STM32G4_CORE_DEMCR_TRCENA        ((uint32_t)1u << 24)
#define STM32G4_DWT_CTRL                 STM32G4_REG32(0xE0001000u)
#define STM32G4_DWT_CTRL_CYCCNTENA       ((uint32_t)1u << 0)
#define STM32G4_DWT_CYCCNT               STM32G4_REG32(0xE0001004u)
#define STM32G4_NVIC_ISER(n)             STM32G4_REG32(0xE000E100u + 4u * (n))
#define STM32G4_NVIC_ICER(n)             STM32G4_REG32(0xE000E180u + 4u * (n))
#define STM32G4_NVIC_ICPR(n)             STM32G4_REG32(0xE000E280u + 4u * (n))
#define STM32G4_NVIC_IPR8(irq)           STM32G4_REG8(0xE000E400u + (irq))
#define STM32G4_NVIC_PRIO_BITS           4u /* STM32G4 implements 4 priority bits */

/* Interrupt numbers used (RM0440 §13.3, Table 97: 102 peripheral vectors, 0..101). */
#define STM32G4_IRQ_COUNT  102u
#define STM32G4_IRQ_ADC1_2 18u
#define STM32G4_IRQ_TIM2   28u

/* ---- FLASH (RM0440 §3.7.1 FLASH_ACR; wait states §3.3.3 Table 9) ---------------------------- */
#define STM32G4_FLASH_ACR              STM32G4_REG32(STM32G4_FLASH_R_BASE + 0x00u)
#define STM32G4_FLASH_ACR_LATENCY_MASK 0xFu
#define STM32G4_FLASH_ACR_PRFTEN       ((uint32_t)1u << 8)
#define STM32G4_FLASH_ACR_ICEN         ((uint32_t)1u << 9)
#define STM32G4_FLASH_ACR_DCEN         ((uint32_t)1u << 10)

/* ---- PWR (RM0440 §6.4.18 PWR_CR5; boost mode §6.1.5) ------------------------------------------ */
#define STM32G4_PWR_CR5        STM32G4_REG32(STM32G4_PWR_BASE + 0x80u)
#define STM32G4_PWR_CR5_R1MODE ((uint32_t)1u << 8) /* 1 = range 1 normal, 0 = range 1 boost */

/* ---- RCC (RM0440 §7.4) ---------------------------------------------------------------------- */
#define STM32G4_RCC_CR                  STM32G4_REG32(STM32G4_RCC_BASE + 0x00u)
#define STM32G4_RCC_CR_HSION            ((uint32_t)1u << 8)
#define STM32G4_RCC_CR_HSIRDY           ((uint32_t)1u << 10)
#define STM32G4_RCC_CR_HSEON            ((uint32_t)1u << 16)
#define STM32G4_RCC_CR_HSERDY           ((uint32_t)1u << 17)
#define STM32G4_RCC_CR_HSEBYP           ((uint32_t)1u << 18)
#define STM32G4_RCC_CR_CSSON            ((uint32_t)1u << 19)
#define STM32G4_RCC_CR_PLLON            ((uint32_t)1u << 24)
#define STM32G4_RCC_CR_PLLRDY           ((uint32_t)1u << 25)
#define STM32G4_RCC_CFGR                STM32G4_REG32(STM32G4_RCC_BASE + 0x08u)
#define STM32G4_RCC_CFGR_SW_MASK        0x3u
#define STM32G4_RCC_CFGR_SW_HSI         0x1u
#define STM32G4_RCC_CFGR_SW_PLL         0x3u
#define STM32G4_RCC_CFGR_SWS_POS        2u
#define STM32G4_RCC_CFGR_HPRE_MASK      ((uint32_t)0xFu << 4)
#define STM32G4_RCC_CFGR_HPRE_DIV2      ((uint32_t)0x8u << 4)
#define STM32G4_RCC_CFGR_PPRE1_MASK     ((uint32_t)0x7u << 8)
#define STM32G4_RCC_CFGR_PPRE2_MASK     ((uint32_t)0x7u << 11)
#define STM32G4_RCC_PLLCFGR             STM32G4_REG32(STM32G4_RCC_BASE + 0x0Cu)
#define STM32G4_RCC_PLLCFGR_PLLSRC_HSI  0x2u
#define STM32G4_RCC_PLLCFGR_PLLSRC_HSE  0x3u
#define STM32G4_RCC_PLLCFGR_PLLM_POS    4u /* divider M = field + 1, 1..16 */
#define STM32G4_RCC_PLLCFGR_PLLN_POS    8u /* multiplier N, 8..127 */
#define STM32G4_RCC_PLLCFGR_PLLQEN      ((uint32_t)1u << 20)
#define STM32G4_RCC_PLLCFGR_PLLQ_POS    21u /* 00 = /2, 01 = /4, 10 = /6, 11 = /8 */
#define STM32G4_RCC_PLLCFGR_PLLREN      ((uint32_t)1u << 24)
#define STM32G4_RCC_PLLCFGR_PLLR_POS    25u /* 00 = /2, 01 = /4, 10 = /6, 11 = /8 */
#define STM32G4_RCC_CICR                STM32G4_REG32(STM32G4_RCC_BASE + 0x20u)
#define STM32G4_RCC_CICR_CSSC           ((uint32_t)1u << 8)
#define STM32G4_RCC_AHB2ENR             STM32G4_REG32(STM32G4_RCC_BASE + 0x4Cu)
#define STM32G4_RCC_AHB2ENR_GPIOAEN     ((uint32_t)1u << 0)
#define STM32G4_RCC_AHB2ENR_GPIOBEN     ((uint32_t)1u << 1)
#define STM32G4_RCC_AHB2ENR_ADC12EN     ((uint32_t)1u << 13)
#define STM32G4_RCC_APB1ENR1            STM32G4_REG32(STM32G4_RCC_BASE + 0x58u)
#define STM32G4_RCC_APB1ENR1_TIM2EN     ((uint32_t)1u << 0)
#define STM32G4_RCC_APB1ENR1_TIM3EN     ((uint32_t)1u << 1)
#define STM32G4_RCC_APB1ENR1_TIM6EN     ((uint32_t)1u << 4)
#define STM32G4_RCC_APB1ENR1_FDCANEN    ((uint32_t)1u << 25)
#define STM32G4_RCC_APB1ENR1_PWREN      ((uint32_t)1u << 28)
#define STM32G4_RCC_APB2ENR             STM32G4_REG32(STM32G4_RCC_BASE + 0x60u)
#define STM32G4_RCC_APB2ENR_SPI1EN      ((uint32_t)1u << 12)
#define STM32G4_RCC_CCIPR               STM32G4_REG32(STM32G4_RCC_BASE + 0x88u)
#define STM32G4_RCC_CCIPR_FDCANSEL_MASK ((uint32_t)0x3u << 24)
#define STM32G4_RCC_CCIPR_FDCANSEL_PLLQ ((uint32_t)0x1u << 24) /* 00 HSE, 01 PLL "Q", 10 PCLK1 */

/* ---- GPIO (RM0440 §9.4) ----------------------------------------------------------------------- */
#define STM32G4_GPIO_MODER(base)                                                                   \
    STM32G4_REG32((base) + 0x00u) /* 2 bits/pin: 00 in, 01 out,
                                                                    * 10 AF, 11 analog */
#define STM32G4_GPIO_OTYPER(base)  STM32G4_REG32((base) + 0x04u)
#define STM32G4_GPIO_OSPEEDR(base) STM32G4_REG32((base) + 0x08u)
#define STM32G4_GPIO_PUPDR(base)   STM32G4_REG32((base) + 0x0Cu)
#define STM32G4_GPIO_BSRR(base)    STM32G4_REG32((base) + 0x18u) /* low half set, high half reset */
#define STM32G4_GPIO_AFRL(base)    STM32G4_REG32((base) + 0x20u) /* 4 bits/pin, pins 0..7 */
#define STM32G4_GPIO_AFRH(base)    STM32G4_REG32((base) + 0x24u) /* pins 8..15 */
#define STM32G4_GPIO_MODE_OUTPUT   0x1u
#define STM32G4_GPIO_MODE_AF       0x2u
#define STM32G4_GPIO_MODE_ANALOG   0x3u

/* ---- TIM2/TIM3 (RM0440 §29.5) and TIM6 (§31.4): same offsets for what is used here ----------- */
#define STM32G4_TIM_CR1(base)      STM32G4_REG32((base) + 0x00u)
#define STM32G4_TIM_CR2(base)      STM32G4_REG32((base) + 0x04u)
#define STM32G4_TIM_DIER(base)     STM32G4_REG32((base) + 0x0Cu)
#define STM32G4_TIM_SR(base)       STM32G4_REG32((base) + 0x10u)
#define STM32G4_TIM_EGR(base)      STM32G4_REG32((base) + 0x14u)
#define STM32G4_TIM_CNT(base)      STM32G4_REG32((base) + 0x24u)
#define STM32G4_TIM_PSC(base)      STM32G4_REG32((base) + 0x28u)
#define STM32G4_TIM_ARR(base)      STM32G4_REG32((base) + 0x2Cu)
#define STM32G4_TIM_CR1_CEN        ((uint32_t)1u << 0)
#define STM32G4_TIM_CR1_URS        ((uint32_t)1u << 2)   /* only over/underflow sets UIF */
#define STM32G4_TIM_CR2_MMS_UPDATE ((uint32_t)0x2u << 4) /* TRGO = update event */
#define STM32G4_TIM_DIER_UIE       ((uint32_t)1u << 0)
#define STM32G4_TIM_SR_UIF         ((uint32_t)1u << 0) /* rc_w0 */
#define STM32G4_TIM_EGR_UG         ((uint32_t)1u << 0)

/* ---- SPI (RM0440 §39.6) ----------------------------------------------------------------------- */
#define STM32G4_SPI_CR1(base)     STM32G4_REG32((base) + 0x00u)
#define STM32G4_SPI_CR2(base)     STM32G4_REG32((base) + 0x04u)
#define STM32G4_SPI_SR(base)      STM32G4_REG32((base) + 0x08u)
#define STM32G4_SPI_DR8(base)     STM32G4_REG8((base) + 0x0Cu) /* 8-bit access: one frame */
#define STM32G4_SPI_CR1_CPHA      ((uint32_t)1u << 0)
#define STM32G4_SPI_CR1_CPOL      ((uint32_t)1u << 1)
#define STM32G4_SPI_CR1_MSTR      ((uint32_t)1u << 2)
#define STM32G4_SPI_CR1_BR_POS    3u /* fPCLK / 2^(BR+1) */
#define STM32G4_SPI_CR1_SPE       ((uint32_t)1u << 6)
#define STM32G4_SPI_CR1_SSI       ((uint32_t)1u << 8)
#define STM32G4_SPI_CR1_SSM       ((uint32_t)1u << 9)
#define STM32G4_SPI_CR2_DS_8BIT   ((uint32_t)0x7u << 8)
#define STM32G4_SPI_CR2_FRXTH     ((uint32_t)1u << 12) /* RXNE at 8 bits */
#define STM32G4_SPI_SR_RXNE       ((uint32_t)1u << 0)
#define STM32G4_SPI_SR_TXE        ((uint32_t)1u << 1)
#define STM32G4_SPI_SR_MODF       ((uint32_t)1u << 5)
#define STM32G4_SPI_SR_OVR        ((uint32_t)1u << 6)
#define STM32G4_SPI_SR_BSY        ((uint32_t)1u << 7)
#define STM32G4_SPI_SR_FRLVL_MASK ((uint32_t)0x3u << 9)

/* ---- ADC (RM0440 §21.7 ADC1 registers, §21.8 common registers) -------------------------------- */
#define STM32G4_ADC_ISR(base)              STM32G4_REG32((base) + 0x00u)
#define STM32G4_ADC_IER(base)              STM32G4_REG32((base) + 0x04u)
#define STM32G4_ADC_CR(base)               STM32G4_REG32((base) + 0x08u)
#define STM32G4_ADC_CFGR(base)             STM32G4_REG32((base) + 0x0Cu)
#define STM32G4_ADC_CFGR2(base)            STM32G4_REG32((base) + 0x10u)
#define STM32G4_ADC_SMPR1(base)            STM32G4_REG32((base) + 0x14u)
#define STM32G4_ADC_SQR1(base)             STM32G4_REG32((base) + 0x30u)
#define STM32G4_ADC_DR(base)               STM32G4_REG32((base) + 0x40u)
#define STM32G4_ADC_DIFSEL(base)           STM32G4_REG32((base) + 0xB0u)
#define STM32G4_ADC12_CCR                  STM32G4_REG32(STM32G4_ADC12_COMMON_BASE + 0x08u)
#define STM32G4_ADC_ISR_ADRDY              ((uint32_t)1u << 0)
#define STM32G4_ADC_ISR_EOC                ((uint32_t)1u << 2)
#define STM32G4_ADC_ISR_EOS                ((uint32_t)1u << 3)
#define STM32G4_ADC_ISR_OVR                ((uint32_t)1u << 4)
#define STM32G4_ADC_ISR_ALL                0x7FFu
#define STM32G4_ADC_IER_EOCIE              ((uint32_t)1u << 2)
#define STM32G4_ADC_CR_ADEN                ((uint32_t)1u << 0)
#define STM32G4_ADC_CR_ADDIS               ((uint32_t)1u << 1)
#define STM32G4_ADC_CR_ADSTART             ((uint32_t)1u << 2)
#define STM32G4_ADC_CR_ADSTP               ((uint32_t)1u << 4)
#define STM32G4_ADC_CR_ADVREGEN            ((uint32_t)1u << 28)
#define STM32G4_ADC_CR_DEEPPWD             ((uint32_t)1u << 29)
#define STM32G4_ADC_CR_ADCAL               ((uint32_t)1u << 31)
#define STM32G4_ADC_CFGR_EXTSEL_POS        5u
#define STM32G4_ADC_CFGR_EXTSEL_TIM6_TRGO  13u /* ADC12 regular trigger EXT13 (Table 163) */
#define STM32G4_ADC_CFGR_EXTEN_RISING      ((uint32_t)0x1u << 10)
#define STM32G4_ADC_CFGR_OVRMOD            ((uint32_t)1u << 12) /* overwrite DR on overrun */
#define STM32G4_ADC_CFGR_JQDIS             ((uint32_t)1u << 31)
#define STM32G4_ADC_CFGR2_ROVSE            ((uint32_t)1u << 0)
#define STM32G4_ADC_CFGR2_OVSR_POS         2u   /* ratio 2^(OVSR+1) */
#define STM32G4_ADC_CFGR2_OVSS_POS         5u   /* right shift */
#define STM32G4_ADC_SMP_47_5               0x4u /* 47.5 ADC clock cycles */
#define STM32G4_ADC_SQR1_SQ1_POS           6u
#define STM32G4_ADC12_CCR_CKMODE_HCLK_DIV4 ((uint32_t)0x3u << 16)

/* ---- FDCAN (RM0440 §44.4 registers, §44.3.3 message RAM) -------------------------------------- */
#define STM32G4_FDCAN_DBTP(base)        STM32G4_REG32((base) + 0x00Cu)
#define STM32G4_FDCAN_CCCR(base)        STM32G4_REG32((base) + 0x018u)
#define STM32G4_FDCAN_NBTP(base)        STM32G4_REG32((base) + 0x01Cu)
#define STM32G4_FDCAN_TSCC(base)        STM32G4_REG32((base) + 0x020u)
#define STM32G4_FDCAN_ECR(base)         STM32G4_REG32((base) + 0x040u)
#define STM32G4_FDCAN_PSR(base)         STM32G4_REG32((base) + 0x044u)
#define STM32G4_FDCAN_TDCR(base)        STM32G4_REG32((base) + 0x048u)
#define STM32G4_FDCAN_IR(base)          STM32G4_REG32((base) + 0x050u)
#define STM32G4_FDCAN_IE(base)          STM32G4_REG32((base) + 0x054u)
#define STM32G4_FDCAN_ILE(base)         STM32G4_REG32((base) + 0x05Cu)
#define STM32G4_FDCAN_RXGFC(base)       STM32G4_REG32((base) + 0x080u)
#define STM32G4_FDCAN_XIDAM(base)       STM32G4_REG32((base) + 0x084u)
#define STM32G4_FDCAN_RXF0S(base)       STM32G4_REG32((base) + 0x090u)
#define STM32G4_FDCAN_RXF0A(base)       STM32G4_REG32((base) + 0x094u)
#define STM32G4_FDCAN_TXBC(base)        STM32G4_REG32((base) + 0x0C0u)
#define STM32G4_FDCAN_TXFQS(base)       STM32G4_REG32((base) + 0x0C4u)
#define STM32G4_FDCAN_TXBAR(base)       STM32G4_REG32((base) + 0x0CCu)
#define STM32G4_FDCAN_CCCR_INIT         ((uint32_t)1u << 0)
#define STM32G4_FDCAN_CCCR_CCE          ((uint32_t)1u << 1)
#define STM32G4_FDCAN_CCCR_CSA          ((uint32_t)1u << 3)
#define STM32G4_FDCAN_CCCR_CSR          ((uint32_t)1u << 4)
#define STM32G4_FDCAN_CCCR_FDOE         ((uint32_t)1u << 8)
#define STM32G4_FDCAN_CCCR_BRSE         ((uint32_t)1u << 9)
#define STM32G4_FDCAN_NBTP_NSJW_POS     25u /* each field = value - 1 */
#define STM32G4_FDCAN_NBTP_NBRP_POS     16u
#define STM32G4_FDCAN_NBTP_NTSEG1_POS   8u
#define STM32G4_FDCAN_NBTP_NTSEG2_POS   0u
#define STM32G4_FDCAN_DBTP_TDC          ((uint32_t)1u << 23)
#define STM32G4_FDCAN_DBTP_DBRP_POS     16u
#define STM32G4_FDCAN_DBTP_DTSEG1_POS   8u
#define STM32G4_FDCAN_DBTP_DTSEG2_POS   4u
#define STM32G4_FDCAN_DBTP_DSJW_POS     0u
#define STM32G4_FDCAN_TDCR_TDCO_POS     8u
#define STM32G4_FDCAN_TSCC_TSS_EXTERNAL 0x2u /* timestamp = TIM3 counter (CAN FD needs it) */
#define STM32G4_FDCAN_ECR_TEC_MASK      0xFFu
#define STM32G4_FDCAN_ECR_REC_POS       8u
#define STM32G4_FDCAN_ECR_REC_MASK      0x7Fu
#define STM32G4_FDCAN_ECR_RP            ((uint32_t)1u << 15)
#define STM32G4_FDCAN_ECR_CEL_POS       16u
#define STM32G4_FDCAN_ECR_CEL_MASK      0xFFu
#define STM32G4_FDCAN_PSR_LEC_MASK      0x7u
#define STM32G4_FDCAN_PSR_EP            ((uint32_t)1u << 5)
#define STM32G4_FDCAN_PSR_EW            ((uint32_t)1u << 6)
#define STM32G4_FDCAN_PSR_BO            ((uint32_t)1u << 7)
#define STM32G4_FDCAN_PSR_DLEC_POS      8u
#define STM32G4_FDCAN_IR_RF0L           ((uint32_t)1u << 2)
#define STM32G4_FDCAN_IR_ELO            ((uint32_t)1u << 16)
#define STM32G4_FDCAN_IR_EP             ((uint32_t)1u << 17)
#define STM32G4_FDCAN_IR_EW             ((uint32_t)1u << 18)
#define STM32G4_FDCAN_IR_BO             ((uint32_t)1u << 19)
#define STM32G4_FDCAN_IR_PEA            ((uint32_t)1u << 21)
#define STM32G4_FDCAN_IR_PED            ((uint32_t)1u << 22)
#define STM32G4_FDCAN_IR_ALL            0x00FFFFFFu
#define STM32G4_FDCAN_RXGFC_RRFE        ((uint32_t)1u << 0)
#define STM32G4_FDCAN_RXGFC_RRFS        ((uint32_t)1u << 1)
#define STM32G4_FDCAN_RXGFC_ANFE_REJECT ((uint32_t)0x2u << 2)
#define STM32G4_FDCAN_RXGFC_ANFS_REJECT ((uint32_t)0x2u << 4)
#define STM32G4_FDCAN_RXGFC_LSS_POS     16u /* 0..28 standard filter elements */
#define STM32G4_FDCAN_RXGFC_LSE_POS     24u /* 0..8 extended filter elements */
#define STM32G4_FDCAN_RXF0S_F0FL_MASK   0xFu
#define STM32G4_FDCAN_RXF0S_F0GI_POS    8u
#define STM32G4_FDCAN_RXF0S_F0GI_MASK   0x3u
#define STM32G4_FDCAN_TXBC_TFQM         ((uint32_t)1u << 24) /* 0 = FIFO, 1 = queue */
#define STM32G4_FDCAN_TXFQS_TFQPI_POS   16u
#define STM32G4_FDCAN_TXFQS_TFQPI_MASK  0x3u
#define STM32G4_FDCAN_TXFQS_TFQF        ((uint32_t)1u << 21)

/* Message RAM of one instance (RM0440 §44.3.3, Figure 656): fixed layout, 212 words, offsets in
 * 32-bit words from the instance's start. 64-byte data fields: 18 words per Rx/Tx element. */
#define STM32G4_FDCAN_RAM_WORDS         212u
#define STM32G4_FDCAN_RAM_STD_FILTERS   0u   /* 28 elements x 1 word */
#define STM32G4_FDCAN_RAM_EXT_FILTERS   28u  /* 8 elements x 2 words */
#define STM32G4_FDCAN_RAM_RX_FIFO0      44u  /* 3 elements x 18 words */
#define STM32G4_FDCAN_RAM_RX_FIFO1      98u  /* 3 elements x 18 words (unused) */
#define STM32G4_FDCAN_RAM_TX_EVENTS     152u /* 3 elements x 2 words (unused) */
#define STM32G4_FDCAN_RAM_TX_BUFFERS    158u /* 3 elements x 18 words */
#define STM32G4_FDCAN_RAM_ELEMENT_WORDS 18u
#define STM32G4_FDCAN_STD_FILTER_COUNT  28u
#define STM32G4_FDCAN_EXT_FILTER_COUNT  8u
#define STM32G4_FDCAN_RX_FIFO_COUNT     3u
#define STM32G4_FDCAN_TX_FIFO_COUNT     3u

/* ---- small core helpers --------------------------------------------------------------------- */

/* Masks interrupts (PRIMASK) and returns the previous PRIMASK for Stm32g4IrqRestore. */
static inline uint32_t Stm32g4IrqSave(void)
{
    uint32_t primask;
    __asm__ volatile("mrs %0, primask\n\tcpsid i" : "=r"(primask)::"memory");
    return primask;
}

static inline void Stm32g4IrqRestore(uint32_t primask)
{
    __asm__ volatile("msr primask, %0" ::"r"(primask) : "memory");
}

static inline void Stm32g4NvicEnable(uint32_t irq, uint32_t priority)
{
    STM32G4_NVIC_IPR8(irq) = (uint8_t)((priority << (8u - STM32G4_NVIC_PRIO_BITS)) & 0xFFu);
    STM32G4_NVIC_ICPR(irq / 32u) = (uint32_t)1u << (irq % 32u);
    STM32G4_NVIC_ISER(irq / 32u) = (uint32_t)1u << (irq % 32u);
}

static inline void Stm32g4NvicDisable(uint32_t irq)
{
    STM32G4_NVIC_ICER(irq / 32u) = (uint32_t)1u << (irq % 32u);
    __asm__ volatile("dsb\n\tisb" ::: "memory");
}

#endif /* STM32G474_REGS_H */
