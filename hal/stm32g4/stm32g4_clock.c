/*
 * stm32g4_clock.c — clock tree setup, see stm32g4_clock.h for the numbers and the reasons.
 *
 * Sequence (RM0440 §6.1.5 "range 1 normal -> range 1 boost", §7.2):
 *   1. PWR clock on; HSE on, wait HSERDY (100 ms);
 *   2. PLL (off) configured: source, M, N = 85, R = /2 and Q = /4 enabled; PLLON, wait PLLRDY;
 *   3. AHB prescaler /2 before going faster; PWR_CR5.R1MODE = 0 (boost);
 *   4. flash latency 4 WS + prefetch + caches, read back;
 *   5. SYSCLK = PLL, wait SWS; wait >= 1 µs; AHB (and both APB) prescalers back to /1;
 *   6. clock security system on (HSE failure -> NMI -> reset, see stm32g4_startup.c);
 *   7. FDCAN kernel clock = PLLQ.
 * Every wait has a timeout; on HSE failure the PLL is run from HSI16 instead (status says so).
 */
#include "stm32g4_clock.h"

#include "stm32g474_regs.h"
#include "stm32g4_timeout.h"

#define HSI16_HZ               16000000u
#define HSE_STARTUP_TIMEOUT_US 100000u /* 8 MHz crystals start in a few ms */
#define HSI_STARTUP_TIMEOUT_US 1000u
#define PLL_LOCK_TIMEOUT_US    2000u
#define SWITCH_TIMEOUT_US      1000u
#define FLASH_WAIT_STATES      4u /* 136 < HCLK <= 170 MHz, range 1 boost */
#define PLL_N                  85u
#define PLL_M_FROM_HSE         2u   /* 8 MHz / 2 = 4 MHz */
#define PLL_M_FROM_HSI         4u   /* 16 MHz / 4 = 4 MHz */
#define PLL_Q_DIV4             0x1u /* PLLQ field: 01 = /4 -> 85 MHz */
#define PLL_R_DIV2             0x0u /* PLLR field: 00 = /2 -> 170 MHz */
#define HALF_SPEED_HZ          (STM32G4_SYSCLK_HZ / 2u)

static Stm32g4ClockStatus clockStatus = STM32G4_CLOCK_NOT_RUN;
static uint32_t coreHz = HSI16_HZ;

static void SetCoreHz(uint32_t hz)
{
    coreHz = hz;
    Stm32g4TimeoutSetCoreClock(hz);
}

static bool StartPll(uint32_t source, uint32_t divM)
{
    if ((STM32G4_RCC_CR & STM32G4_RCC_CR_PLLON) != 0u) {
        STM32G4_RCC_CR &= ~STM32G4_RCC_CR_PLLON;
        if (!Stm32g4WaitFlag(&STM32G4_RCC_CR, STM32G4_RCC_CR_PLLRDY, 0u, PLL_LOCK_TIMEOUT_US)) {
            return false;
        }
    }
    STM32G4_RCC_PLLCFGR =
        source | ((divM - 1u) << STM32G4_RCC_PLLCFGR_PLLM_POS) |
        ((uint32_t)PLL_N << STM32G4_RCC_PLLCFGR_PLLN_POS) | STM32G4_RCC_PLLCFGR_PLLQEN |
        ((uint32_t)PLL_Q_DIV4 << STM32G4_RCC_PLLCFGR_PLLQ_POS) | STM32G4_RCC_PLLCFGR_PLLREN |
        ((uint32_t)PLL_R_DIV2 << STM32G4_RCC_PLLCFGR_PLLR_POS);
    STM32G4_RCC_CR |= STM32G4_RCC_CR_PLLON;
    return Stm32g4WaitFlag(&STM32G4_RCC_CR, STM32G4_RCC_CR_PLLRDY, STM32G4_RCC_CR_PLLRDY,
                           PLL_LOCK_TIMEOUT_US);
}

/* Steps 3..5 of the sequence. On failure SYSCLK stays on HSI16 (HCLK restored to /1). */
static bool SwitchToPll(void)
{
    uint32_t acr;

    STM32G4_RCC_CFGR =
        (STM32G4_RCC_CFGR & ~STM32G4_RCC_CFGR_HPRE_MASK) | STM32G4_RCC_CFGR_HPRE_DIV2;
    STM32G4_PWR_CR5 &= ~STM32G4_PWR_CR5_R1MODE;

    acr = STM32G4_FLASH_ACR & ~STM32G4_FLASH_ACR_LATENCY_MASK;
    STM32G4_FLASH_ACR = acr | FLASH_WAIT_STATES | STM32G4_FLASH_ACR_PRFTEN |
                        STM32G4_FLASH_ACR_ICEN | STM32G4_FLASH_ACR_DCEN;
    if (!Stm32g4WaitFlag(&STM32G4_FLASH_ACR, STM32G4_FLASH_ACR_LATENCY_MASK, FLASH_WAIT_STATES,
                         SWITCH_TIMEOUT_US)) {
        STM32G4_RCC_CFGR &= ~STM32G4_RCC_CFGR_HPRE_MASK;
        return false;
    }

    STM32G4_RCC_CFGR = (STM32G4_RCC_CFGR & ~STM32G4_RCC_CFGR_SW_MASK) | STM32G4_RCC_CFGR_SW_PLL;
    if (!Stm32g4WaitFlag(&STM32G4_RCC_CFGR, STM32G4_RCC_CFGR_SW_MASK << STM32G4_RCC_CFGR_SWS_POS,
                         STM32G4_RCC_CFGR_SW_PLL << STM32G4_RCC_CFGR_SWS_POS, SWITCH_TIMEOUT_US)) {
        STM32G4_RCC_CFGR =
            (STM32G4_RCC_CFGR & ~(STM32G4_RCC_CFGR_SW_MASK | STM32G4_RCC_CFGR_HPRE_MASK)) |
            STM32G4_RCC_CFGR_SW_HSI;
        return false;
    }
    SetCoreHz(HALF_SPEED_HZ);
    Stm32g4BusyDelayUs(2u); /* >= 1 µs at half speed before full speed */
    STM32G4_RCC_CFGR &=
        ~(STM32G4_RCC_CFGR_HPRE_MASK | STM32G4_RCC_CFGR_PPRE1_MASK | STM32G4_RCC_CFGR_PPRE2_MASK);
    SetCoreHz(STM32G4_SYSCLK_HZ);
    return true;
}

Stm32g4ClockStatus Stm32g4ClockInitialise(void)
{
    bool hseOk;
    bool pllOk = false;

    SetCoreHz(HSI16_HZ);
    STM32G4_RCC_APB1ENR1 |= STM32G4_RCC_APB1ENR1_PWREN;
    (void)STM32G4_RCC_APB1ENR1; /* read back: the enable takes effect before use */

    STM32G4_RCC_CR = (STM32G4_RCC_CR & ~STM32G4_RCC_CR_HSEBYP) | STM32G4_RCC_CR_HSEON;
    hseOk = Stm32g4WaitFlag(&STM32G4_RCC_CR, STM32G4_RCC_CR_HSERDY, STM32G4_RCC_CR_HSERDY,
                            HSE_STARTUP_TIMEOUT_US);
    if (hseOk) {
        pllOk = StartPll(STM32G4_RCC_PLLCFGR_PLLSRC_HSE, PLL_M_FROM_HSE);
        hseOk = pllOk;
    }
    if (!hseOk) {
        STM32G4_RCC_CR &= ~STM32G4_RCC_CR_HSEON;
        STM32G4_RCC_CR |= STM32G4_RCC_CR_HSION;
        if (Stm32g4WaitFlag(&STM32G4_RCC_CR, STM32G4_RCC_CR_HSIRDY, STM32G4_RCC_CR_HSIRDY,
                            HSI_STARTUP_TIMEOUT_US)) {
            pllOk = StartPll(STM32G4_RCC_PLLCFGR_PLLSRC_HSI, PLL_M_FROM_HSI);
        }
    }
    if (pllOk && SwitchToPll()) {
        clockStatus = hseOk ? STM32G4_CLOCK_OK : STM32G4_CLOCK_HSE_FAILED;
    } else {
        SetCoreHz(HSI16_HZ);
        clockStatus = STM32G4_CLOCK_FAILED;
    }
    if (clockStatus == STM32G4_CLOCK_OK) {
        STM32G4_RCC_CR |= STM32G4_RCC_CR_CSSON;
    }
    STM32G4_RCC_CCIPR =
        (STM32G4_RCC_CCIPR & ~STM32G4_RCC_CCIPR_FDCANSEL_MASK) | STM32G4_RCC_CCIPR_FDCANSEL_PLLQ;
    return clockStatus;
}

Stm32g4ClockStatus Stm32g4ClockGetStatus(void)
{
    return clockStatus;
}

uint32_t Stm32g4ClockCoreHz(void)
{
    return coreHz;
}

uint32_t Stm32g4ClockTimerHz(void)
{
    return coreHz;
}

bool Stm32g4ClockIsExact(void)
{
    return clockStatus == STM32G4_CLOCK_OK;
}
