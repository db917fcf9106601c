/*
 * hal_gyro_stm32g4.c — hal_gyro.h on the STM32G474 board: one triaxial rate measurement from two
 * sensors, sampled together on a hardware timer.
 *
 * Sensors (body axes as in coneatt.h: x longitudinal/spin, y and z radial):
 *   x: Analog Devices ADXRS649, analog single-axis MEMS gyro, ±20,000 °/s rated (extendable to
 *      ±50,000 °/s with an external resistor), 10,000 g powered-shock survival. Datasheet values
 *      used: sensitivity 0.1 mV/(°/s) nominal, output ratiometric to VRATIO (5 V).
 *      Assumed (check against the datasheet's specification table and the board): null =
 *      VRATIO / 2 = 2.5 V; linear output swing 0.25..4.75 V (±20,000 °/s = ±2.0 V fits).
 *      Front end (board assumption): RATEOUT -> divider 3/5 + op-amp buffer -> PA0 = ADC1_IN1,
 *      VREF+ = VDDA = 3.3 V: null at 1.5 V, ±20,000 °/s = ±1.2 V at the pin (0.3..2.7 V).
 *      ADC1: 12 bit, 47.5-cycle sampling, hardware oversampling x16 (sum 0..65520, no shift):
 *      0.839 °/s per summed count.
 *   y, z: BMI088 gyroscope die over SPI1 (bmi088_gyro.h): ±2000 °/s, 16 bit. Mounting
 *      (assumption): sensor Z along body x, body y = sensor X, body z = sensor Y (a cyclic
 *      permutation, so right-handed, no sign change). Sensor Z (spin axis, saturated in flight) is
 *      not used.
 *
 * Sampling: TIM6 (basic timer, RM0440 §31) counts at 1 MHz with ARR = 10^6/fs - 1; its update
 * event is TRGO, which starts ADC1's regular conversion (EXTSEL = TIM6_TRGO, rising edge): the x
 * axis is sampled by hardware at exact instants, jitter-free. The ADC end-of-conversion interrupt
 * (priority 1) then reads the ADC result, reads the BMI088 over SPI (7 bytes, ~11 µs), converts,
 * and queues the sample in a 16-entry ring that HalGyroRead polls (no RTOS; the ring absorbs a
 * slow loop iteration without losing samples).
 *
 * Sequence numbers count sampling instants, not conversions: the instant index is computed from
 * the HAL clock, k = floor((now - t0 - 20 µs) / T) - 1, where t0 is the TIM6 start time and
 * 20 µs is below the trigger-to-interrupt latency (16 conversions x 60 cycles at 42.5 MHz =
 * 22.6 µs). If the interrupt was held off for more than a period (or the ring was full), the
 * skipped instants never get a sample: they appear as a gap in `sequence` and are counted in
 * overruns. timestampUs is the instant itself: t0 + (k + 1) T (TIM2 and TIM6 run from the same
 * 170 MHz timer clock; their 1 MHz prescalers are not phase-locked: within ±1 µs).
 * On HalGyroInitialise again (e.g. a new sample rate), sampling restarts and sequences continue from
 * the last one + 1, so the firmware does not see the stream go backwards.
 *
 * Scaling and saturation: rates in rad/s. An axis is saturated (HAL_GYRO_QUALITY_SATURATED, mask bit
 * set, value clipped to ±full scale) when its raw value is at the converter limit (ADC sum within
 * 1 % of either rail; BMI088 count at ±32767/-32768) or the rate exceeds the effective full
 * scale = min(settings.fullScaleRadps, sensor range: 349.07 rad/s for x, 34.91 rad/s for y/z).
 * A failed SPI read makes that sampling instant a HAL_GYRO_ERR_TRANSPORT result (no sample).
 * HAL_GYRO_QUALITY_FAULT is never produced: neither sensor flags individual samples.
 * Calibration (null, scale, misalignment, temperature) is not done here: constants below are
 * nominal and must be replaced by bench calibration.
 *
 * Requires HalClockInitialise first (timestamps and instant indices come from it).
 */
#include "hal_gyro.h"

#include "bmi088_gyro.h"
#include "hal_clock.h"
#include "stm32g474_regs.h"
#include "stm32g4_clock.h"
#include "stm32g4_startup.h"
#include "stm32g4_timeout.h"

#include <stdbool.h>
#include <stddef.h>

/* ---- sensor and front-end constants (nominal, see the header comment) ----------------------- */
#define DEG_TO_RAD_F     0.017453292f
#define X_SENS_V_PER_DPS 0.0001f                   /* ADXRS649: 0.1 mV/(°/s) at VRATIO = 5 V */
#define X_NULL_V         2.5f                      /* VRATIO / 2 */
#define X_FRONTEND_GAIN  0.6f                      /* RATEOUT -> ADC pin */
#define ADC_VREF_V       3.3f                      /* VREF+ = VDDA */
#define ADC_SUM_SPAN     65536.0f                  /* 16 x 4096: sum / 65536 = Vpin / VREF+ */
#define ADC_SUM_MAX      65520u                    /* 16 x 4095 */
#define ADC_RAIL_MARGIN  655u                      /* 1 % of the span */
#define X_RANGE_RADPS    (20000.0f * DEG_TO_RAD_F) /* 349.07 rad/s */
#define X_NULL_SUM       (X_NULL_V * X_FRONTEND_GAIN / ADC_VREF_V * ADC_SUM_SPAN)
#define X_RADPS_PER_SUM                                                                            \
    (ADC_VREF_V / (ADC_SUM_SPAN * X_FRONTEND_GAIN * X_SENS_V_PER_DPS) * DEG_TO_RAD_F)
#define RADIAL_RADPS_PER_LSB (DEG_TO_RAD_F / BMI088_GYRO_LSB_PER_DPS)
#define RADIAL_RANGE_RADPS   (BMI088_GYRO_FULL_SCALE_DPS * DEG_TO_RAD_F) /* 34.91 rad/s */
#define RADIAL_RAW_LIMIT     32767

/* ---- sampling ----------------------------------------------------------------------------- */
#define TICK_HZ             1000000u /* TIM6 counts µs */
#define MIN_PERIOD_US       500u     /* fs <= 2000 Hz (BMI088 ODR) */
#define MAX_PERIOD_US       65536u   /* TIM6 is 16 bit: fs >= 15.26 Hz */
#define PERIOD_TOLERANCE    2.0e-5f  /* 10^6/fs must be an integer (relative) */
#define ADC_LATENCY_MIN_US  20u      /* trigger -> end of 16 conversions, lower bound */
#define ADC_OVERSAMPLE_16   3u       /* OVSR: 2^(3+1) = 16 */
#define ADC_CHANNEL_X       1u       /* PA0 = ADC1_IN1 */
#define PIN_X               0u
#define ADC_IRQ_PRIORITY    1u
#define ADC_REGULATOR_US    20u /* tADCVREG_STUP */
#define ADC_FLAG_TIMEOUT_US 10000u
#define RING_SIZE           16u /* power of two */

typedef struct {
    HalGyroSample sample;
    HalGyroStatus status; /* OK (see sample.quality) or ERR_TRANSPORT */
} RingEntry;

static RingEntry ring[RING_SIZE];
static volatile uint32_t ringHead; /* written by the ADC interrupt only */
static volatile uint32_t ringTail; /* written by HalGyroRead only */
static volatile bool gyroInitialised;
static volatile bool samplingActive;
static uint64_t startUs; /* t0: TIM6 start on the HAL clock */
static uint32_t periodUs;
static bool haveLastIndex;
static uint64_t lastIndex;
static uint32_t sequenceBase;
static float fullScaleX;
static float fullScaleRadial;
static HalGyroDiagnostics diagnostics; /* samples: thread; transportFrames, overruns: ISR */

static void MemoryBarrier(void)
{
    __asm__ volatile("dmb" ::: "memory");
}

static void AddSaturating(uint32_t *counter, uint64_t amount)
{
    uint64_t sum = (uint64_t)*counter + amount;
    *counter = (sum > 0xFFFFFFFFull) ? 0xFFFFFFFFu : (uint32_t)sum;
}

static float Clip(float value, float fullScale, bool *clipped)
{
    if (value > fullScale) {
        *clipped = true;
        return fullScale;
    }
    if (value < -fullScale) {
        *clipped = true;
        return -fullScale;
    }
    return value;
}

static float ConvertX(uint32_t sum, bool *saturated)
{
    float rate = ((float)sum - X_NULL_SUM) * X_RADPS_PER_SUM;
    if ((sum <= ADC_RAIL_MARGIN) || (sum >= ADC_SUM_MAX - ADC_RAIL_MARGIN)) {
        *saturated = true;
    }
    return Clip(rate, fullScaleX, saturated);
}

static float ConvertRadial(int16_t raw, bool *saturated)
{
    float rate = (float)raw * RADIAL_RADPS_PER_LSB;
    if ((raw >= RADIAL_RAW_LIMIT) || (raw <= -RADIAL_RAW_LIMIT)) {
        *saturated = true;
    }
    return Clip(rate, fullScaleRadial, saturated);
}

/* ---- ADC1 ---------------------------------------------------------------------------------- */

/* Writes one "rs" control bit of ADC_CR without re-triggering the others (RM0440 §21.7.3). */
static void AdcCrSet(uint32_t bit)
{
    uint32_t keep = STM32G4_ADC_CR(STM32G4_ADC1_BASE) & STM32G4_ADC_CR_ADVREGEN;
    STM32G4_ADC_CR(STM32G4_ADC1_BASE) = keep | bit;
}

static bool StopSampling(void)
{
    bool ok = true;
    volatile const uint32_t *cr = &STM32G4_ADC_CR(STM32G4_ADC1_BASE);

    samplingActive = false;
    STM32G4_TIM_CR1(STM32G4_TIM6_BASE) = 0u;
    Stm32g4NvicDisable(STM32G4_IRQ_ADC1_2);
    if ((*cr & STM32G4_ADC_CR_ADSTART) != 0u) {
        AdcCrSet(STM32G4_ADC_CR_ADSTP);
        ok = Stm32g4WaitFlag(cr, STM32G4_ADC_CR_ADSTART, 0u, ADC_FLAG_TIMEOUT_US);
    }
    if (ok && ((*cr & STM32G4_ADC_CR_ADEN) != 0u)) {
        AdcCrSet(STM32G4_ADC_CR_ADDIS);
        ok = Stm32g4WaitFlag(cr, STM32G4_ADC_CR_ADEN, 0u, ADC_FLAG_TIMEOUT_US);
    }
    STM32G4_ADC_IER(STM32G4_ADC1_BASE) = 0u;
    STM32G4_ADC_ISR(STM32G4_ADC1_BASE) = STM32G4_ADC_ISR_ALL;
    return ok;
}

/* RM0440 §21.4.6..§21.4.9: deep power-down exit, regulator, calibration, enable; then the
 * regular group: one channel, triggered by TIM6 TRGO, oversampled x16. */
static bool AdcInitialise(void)
{
    volatile const uint32_t *cr = &STM32G4_ADC_CR(STM32G4_ADC1_BASE);
    volatile const uint32_t *isr = &STM32G4_ADC_ISR(STM32G4_ADC1_BASE);

    STM32G4_RCC_AHB2ENR |= STM32G4_RCC_AHB2ENR_ADC12EN | STM32G4_RCC_AHB2ENR_GPIOAEN;
    (void)STM32G4_RCC_AHB2ENR;
    STM32G4_GPIO_MODER(STM32G4_GPIOA_BASE) |= STM32G4_GPIO_MODE_ANALOG << (2u * PIN_X);
    STM32G4_GPIO_PUPDR(STM32G4_GPIOA_BASE) &= ~(0x3u << (2u * PIN_X));

    /* synchronous clock HCLK/4 = 42.5 MHz (<= 60 MHz), deterministic trigger latency */
    STM32G4_ADC12_CCR = (STM32G4_ADC12_CCR & ~(0x3u << 16)) | STM32G4_ADC12_CCR_CKMODE_HCLK_DIV4;
    STM32G4_ADC_CR(STM32G4_ADC1_BASE) = 0u; /* DEEPPWD = 0 */
    STM32G4_ADC_CR(STM32G4_ADC1_BASE) = STM32G4_ADC_CR_ADVREGEN;
    Stm32g4BusyDelayUs(ADC_REGULATOR_US);

    AdcCrSet(STM32G4_ADC_CR_ADCAL); /* single-ended calibration */
    if (!Stm32g4WaitFlag(cr, STM32G4_ADC_CR_ADCAL, 0u, ADC_FLAG_TIMEOUT_US)) {
        return false;
    }
    Stm32g4BusyDelayUs(1u); /* >= 4 ADC cycles */

    STM32G4_ADC_DIFSEL(STM32G4_ADC1_BASE) = 0u;
    STM32G4_ADC_ISR(STM32G4_ADC1_BASE) = STM32G4_ADC_ISR_ADRDY;
    AdcCrSet(STM32G4_ADC_CR_ADEN);
    if (!Stm32g4WaitFlag(isr, STM32G4_ADC_ISR_ADRDY, STM32G4_ADC_ISR_ADRDY, ADC_FLAG_TIMEOUT_US)) {
        return false;
    }
    STM32G4_ADC_ISR(STM32G4_ADC1_BASE) = STM32G4_ADC_ISR_ADRDY;

    STM32G4_ADC_CFGR(STM32G4_ADC1_BASE) =
        STM32G4_ADC_CFGR_JQDIS | STM32G4_ADC_CFGR_OVRMOD | STM32G4_ADC_CFGR_EXTEN_RISING |
        (STM32G4_ADC_CFGR_EXTSEL_TIM6_TRGO << STM32G4_ADC_CFGR_EXTSEL_POS); /* 12 bit, single */
    STM32G4_ADC_CFGR2(STM32G4_ADC1_BASE) =
        STM32G4_ADC_CFGR2_ROVSE | (ADC_OVERSAMPLE_16 << STM32G4_ADC_CFGR2_OVSR_POS); /* no shift */
    STM32G4_ADC_SMPR1(STM32G4_ADC1_BASE) = STM32G4_ADC_SMP_47_5 << (3u * ADC_CHANNEL_X);
    STM32G4_ADC_SQR1(STM32G4_ADC1_BASE) = ADC_CHANNEL_X << STM32G4_ADC_SQR1_SQ1_POS; /* L = 0 */
    STM32G4_ADC_ISR(STM32G4_ADC1_BASE) = STM32G4_ADC_ISR_ALL;
    STM32G4_ADC_IER(STM32G4_ADC1_BASE) = STM32G4_ADC_IER_EOCIE;
    return true;
}

/* TIM6 at 1 MHz, update -> TRGO every periodUs. Loaded (UG) before the ADC is armed: the UG
 * update also drives TRGO. */
static void SamplingTimerInitialise(uint32_t period)
{
    STM32G4_RCC_APB1ENR1 |= STM32G4_RCC_APB1ENR1_TIM6EN;
    (void)STM32G4_RCC_APB1ENR1;
    STM32G4_TIM_CR1(STM32G4_TIM6_BASE) = STM32G4_TIM_CR1_URS;
    STM32G4_TIM_DIER(STM32G4_TIM6_BASE) = 0u;
    STM32G4_TIM_CR2(STM32G4_TIM6_BASE) = STM32G4_TIM_CR2_MMS_UPDATE;
    STM32G4_TIM_PSC(STM32G4_TIM6_BASE) = Stm32g4ClockTimerHz() / TICK_HZ - 1u;
    STM32G4_TIM_ARR(STM32G4_TIM6_BASE) = period - 1u;
    STM32G4_TIM_EGR(STM32G4_TIM6_BASE) = STM32G4_TIM_EGR_UG;
    STM32G4_TIM_CNT(STM32G4_TIM6_BASE) = 0u;
    STM32G4_TIM_SR(STM32G4_TIM6_BASE) = 0u;
}

/* ---- interrupt: one sampling instant --------------------------------------------------------- */
void ADC1_2_IRQHandler(void)
{
    uint32_t flags = STM32G4_ADC_ISR(STM32G4_ADC1_BASE);
    uint32_t sum;
    uint64_t nowUs;
    uint64_t elapsed;
    uint64_t index;
    uint32_t head;
    RingEntry *entry;
    int16_t raw[3] = { 0, 0, 0 };
    bool satX = false;
    bool satY = false;
    bool satZ = false;

    if ((flags & STM32G4_ADC_ISR_EOC) == 0u) {
        STM32G4_ADC_ISR(STM32G4_ADC1_BASE) = flags; /* stray flags */
        return;
    }
    sum = STM32G4_ADC_DR(STM32G4_ADC1_BASE) & 0xFFFFu; /* clears EOC */
    STM32G4_ADC_ISR(STM32G4_ADC1_BASE) = STM32G4_ADC_ISR_EOS | STM32G4_ADC_ISR_OVR;
    if (!samplingActive) {
        return;
    }
    if (HalClockNowUs(&nowUs) != HAL_CLOCK_OK) {
        AddSaturating(&diagnostics.overruns, 1u);
        return;
    }
    elapsed = nowUs - startUs;
    if (elapsed < (uint64_t)ADC_LATENCY_MIN_US + periodUs) {
        return; /* before the first instant */
    }
    index = (elapsed - ADC_LATENCY_MIN_US) / periodUs - 1u;
    if (haveLastIndex && (index <= lastIndex)) {
        AddSaturating(&diagnostics.overruns, 1u); /* cannot happen: two EOCs in 1 T */
        return;
    }
    AddSaturating(&diagnostics.overruns, haveLastIndex ? (index - lastIndex - 1u) : index);
    haveLastIndex = true;
    lastIndex = index;

    head = ringHead;
    if ((head - ringTail) >= RING_SIZE) {
        AddSaturating(&diagnostics.overruns, 1u); /* reader too slow: instant lost */
        return;
    }
    entry = &ring[head % RING_SIZE];
    entry->sample.timestampUs = startUs + (index + 1u) * periodUs;
    entry->sample.sequence = sequenceBase + (uint32_t)(index & 0xFFFFFFFFu);
    entry->sample.xRadps = ConvertX(sum, &satX);
    if (Bmi088GyroReadRates(raw) != BMI088_OK) {
        entry->status = HAL_GYRO_ERR_TRANSPORT;
        entry->sample.yRadps = 0.0f;
        entry->sample.zRadps = 0.0f;
        entry->sample.saturatedMask = 0u;
    } else {
        AddSaturating(&diagnostics.transportFrames, 1u);
        entry->sample.yRadps = ConvertRadial(raw[0], &satY); /* body y = sensor X */
        entry->sample.zRadps = ConvertRadial(raw[1], &satZ); /* body z = sensor Y */
        entry->sample.saturatedMask =
            (uint8_t)((satX ? HAL_GYRO_AXIS_X : 0u) | (satY ? HAL_GYRO_AXIS_Y : 0u) |
                      (satZ ? HAL_GYRO_AXIS_Z : 0u));
        entry->sample.quality =
            (entry->sample.saturatedMask != 0u) ? HAL_GYRO_QUALITY_SATURATED : HAL_GYRO_QUALITY_OK;
        entry->status = HAL_GYRO_OK;
    }
    MemoryBarrier(); /* entry before head */
    ringHead = head + 1u;
}

/* ---- hal_gyro.h ----------------------------------------------------------------------------- */
HalGyroStatus HalGyroInitialise(const HalGyroSettings *settings)
{
    float periodF;
    float error;
    uint32_t period;
    uint64_t nowUs;

    if (settings == NULL) {
        return HAL_GYRO_ERR_NULL_POINTER;
    }
    if (!(settings->sampleRateHz > 0.0f) || !(settings->sampleRateHz <= 1.0e6f) ||
        !(settings->fullScaleRadps > 0.0f) || !(settings->fullScaleRadps <= 1.0e6f)) {
        return HAL_GYRO_ERR_PARAM; /* also NaN and infinities */
    }
    periodF = (float)TICK_HZ / settings->sampleRateHz;
    if ((periodF < (float)MIN_PERIOD_US - 0.5f) || (periodF > (float)MAX_PERIOD_US + 0.5f)) {
        return HAL_GYRO_ERR_PARAM;
    }
    period = (uint32_t)(periodF + 0.5f);
    error = periodF - (float)period;
    if ((period < MIN_PERIOD_US) || (period > MAX_PERIOD_US) ||
        (error > PERIOD_TOLERANCE * periodF) || (-error > PERIOD_TOLERANCE * periodF)) {
        return HAL_GYRO_ERR_PARAM; /* fs must divide 1 MHz */
    }
    if (HalClockNowUs(&nowUs) != HAL_CLOCK_OK) {
        return HAL_GYRO_ERR_NOT_INITIALISED; /* HalClockInitialise first */
    }

    if (gyroInitialised || samplingActive) {
        gyroInitialised = false;
        if (!StopSampling()) {
            return HAL_GYRO_ERR_TRANSPORT;
        }
        if (haveLastIndex) {
            sequenceBase += (uint32_t)(lastIndex & 0xFFFFFFFFu) + 1u;
        }
    }
    haveLastIndex = false;
    lastIndex = 0u;
    ringHead = 0u;
    ringTail = 0u;
    diagnostics.samples = 0u;
    diagnostics.transportFrames = 0u;
    diagnostics.integrityErrors = 0u;
    diagnostics.lengthErrors = 0u;
    diagnostics.counterErrors = 0u;
    diagnostics.overruns = 0u;
    fullScaleX =
        (settings->fullScaleRadps < X_RANGE_RADPS) ? settings->fullScaleRadps : X_RANGE_RADPS;
    fullScaleRadial = (settings->fullScaleRadps < RADIAL_RANGE_RADPS) ? settings->fullScaleRadps
                                                                      : RADIAL_RANGE_RADPS;
    periodUs = period;

    if (Bmi088GyroInitialise() != BMI088_OK) {
        return HAL_GYRO_ERR_TRANSPORT;
    }
    SamplingTimerInitialise(period);
    if (!AdcInitialise()) {
        (void)StopSampling();
        return HAL_GYRO_ERR_TRANSPORT;
    }
    Stm32g4NvicEnable(STM32G4_IRQ_ADC1_2, ADC_IRQ_PRIORITY);
    AdcCrSet(STM32G4_ADC_CR_ADSTART); /* armed: waits for TRGO */
    if (HalClockNowUs(&nowUs) != HAL_CLOCK_OK) {
        (void)StopSampling();
        return HAL_GYRO_ERR_NOT_INITIALISED;
    }
    startUs = nowUs;
    samplingActive = true;
    STM32G4_TIM_CR1(STM32G4_TIM6_BASE) = STM32G4_TIM_CR1_URS | STM32G4_TIM_CR1_CEN;
    gyroInitialised = true;
    return HAL_GYRO_OK;
}

HalGyroStatus HalGyroRead(HalGyroSample *sample, uint32_t timeoutMs)
{
    Stm32g4Timeout timeout;

    if (sample == NULL) {
        return HAL_GYRO_ERR_NULL_POINTER;
    }
    if (!gyroInitialised) {
        return HAL_GYRO_ERR_NOT_INITIALISED;
    }
    Stm32g4TimeoutStart(&timeout, (uint64_t)timeoutMs * 1000u);
    for (;;) {
        uint32_t tail = ringTail;
        if (ringHead != tail) {
            RingEntry entry;
            MemoryBarrier(); /* head before entry */
            entry = ring[tail % RING_SIZE];
            MemoryBarrier(); /* entry before tail */
            ringTail = tail + 1u;
            if (entry.status == HAL_GYRO_ERR_TRANSPORT) {
                return HAL_GYRO_ERR_TRANSPORT;
            }
            *sample = entry.sample;
            if (diagnostics.samples != 0xFFFFFFFFu) {
                diagnostics.samples++;
            }
            return entry.status;
        }
        if ((timeoutMs == 0u) || Stm32g4TimeoutExpired(&timeout)) {
            return HAL_GYRO_NO_DATA;
        }
    }
}

HalGyroStatus HalGyroGetDiagnostics(HalGyroDiagnostics *out)
{
    uint32_t primask;

    if (out == NULL) {
        return HAL_GYRO_ERR_NULL_POINTER;
    }
    if (!gyroInitialised) {
        return HAL_GYRO_ERR_NOT_INITIALISED;
    }
    primask = Stm32g4IrqSave();
    *out = diagnostics;
    Stm32g4IrqRestore(primask);
    return HAL_GYRO_OK;
}
