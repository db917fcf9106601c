/*
 * hal_can_stm32g4.c — hal_can.h on the STM32G474's FDCAN1 (RM0440 §44), register level.
 *
 * Channel 0 = FDCAN1 on PA11 (FDCAN1_RX) / PA12 (FDCAN1_TX), alternate function 9, to a CAN FD
 * transceiver rated for 5 Mbit/s (e.g. TI TCAN1044A or NXP TJA1462; its standby pin assumed
 * strapped to normal mode). Channels 1..3 (FDCAN2/3 and beyond) are not supported by this port:
 * every function returns HAL_CAN_ERR_PARAM for them.
 *
 * Bit timing: stm32g4_fdcan_timing.h (the search, from the 85 MHz kernel clock).
 * ISO CAN FD (CCCR.NISO = 0), automatic retransmission on, FD operation and bit-rate switching
 * enabled when settings.fdEnabled.
 *
 * Message RAM (RM0440 §44.3.3): FDCAN1 owns the first 212 words at 0x4000A400, fixed layout:
 * 28 standard filters, 8 extended filters, Rx FIFO 0 (3 x 18 words, used), Rx FIFO 1, Tx event
 * FIFO (unused), 3 Tx buffers used as a FIFO (TXBC.TFQM = 0). It is zeroed at open.
 *
 * Filters (HalCanSetFilters): each HalCanFilter becomes a classic id/mask element, standard
 * (SFT = 10, SFEC = store in FIFO 0) and/or extended (EFT = 10, EFEC = FIFO 0): a filter with
 * matchExtended = false gives one of each (if its id/mask can match that format at all), with
 * matchExtended = true only the one of its format. Non-matching frames are then rejected
 * (RXGFC.ANFS/ANFE = reject); with no filters (after open) every frame goes to FIFO 0. Remote
 * frames are always rejected. More than 8 extended elements: HAL_CAN_ERR_TOO_MANY_FILTERS.
 * Changing filters re-enters INIT for a moment (frames in flight are lost, Rx/Tx FIFOs reset).
 *
 * Send: Tx FIFO put index (TXFQS.TFQPI), element written word by word, TXBAR; FIFO full
 * (TXFQS.TFQF) -> HAL_CAN_BUSY (counted in txBusy). Bus-off -> HAL_CAN_ERR_BUS_OFF.
 * Receive: Rx FIFO 0 polled (RXF0S fill level / get index, RXF0A acknowledge), waiting up to the
 * timeout. Timestamps: the FDCAN captures TIM3's counter (TSCC.TSS = 10, the external timestamp
 * needed for CAN FD) at the start of frame; TIM3 runs at 1 MHz (16 bit), so the age of the frame
 * is (TIM3 now - RXTS) mod 2^16 µs and timestampUs = HalClockNowUs - age (valid while a frame
 * waits less than 65 ms in the FIFO; 0 if the HAL clock is not running).
 *
 * Bus status, refreshed at every call on the channel: state from PSR (BO -> bus-off, EP ->
 * passive, EW -> warning, else active), TEC/REC from ECR (REC reported as 128 when ECR.RP),
 * errorReports += ECR.CEL (protocol errors since the last read, if settings.receiveErrorFrames),
 * busOffEvents on every entry into bus-off, rxOverflowDrops += 1 for each IR.RF0L seen (FIFO 0
 * full, a frame lost; several losses between two calls count once: a lower bound). Bus-off
 * recovery is automatic: the FDCAN sets CCCR.INIT on bus-off; the next call clears it, which
 * starts the 128 x 11 recessive-bit recovery sequence.
 */
#include "hal_can.h"

#include "hal_clock.h"
#include "stm32g474_regs.h"
#include "stm32g4_clock.h"
#include "stm32g4_fdcan_timing.h"
#include "stm32g4_timeout.h"

#include <stddef.h>

#define CAN_BASE             STM32G4_FDCAN1_BASE
#define RAM_BASE             STM32G4_SRAMCAN_BASE /* FDCAN1: first 212 words */
#define INIT_TIMEOUT_US      10000u
#define NOMINAL_MIN_BITRATE  10000u
#define NOMINAL_MAX_BITRATE  1000000u
#define DATA_MAX_BITRATE     8000000u
#define TDC_MIN_DATA_BITRATE 1000000u
#define NOMINAL_SP_PERMILLE  800u
#define DATA_SP_PERMILLE     750u
#define PIN_RX               11u /* PA11 = FDCAN1_RX */
#define PIN_TX               12u /* PA12 = FDCAN1_TX */
#define FDCAN_AF             9u
#define TIMESTAMP_TICK_HZ    1000000u /* TIM3 */
#define ID_STD_SHIFT         18u      /* standard id in element bits 28:18 */
#define ELEMENT_XTD          ((uint32_t)1u << 30)
#define ELEMENT_RTR          ((uint32_t)1u << 29)
#define ELEMENT_ESI          ((uint32_t)1u << 31)
#define ELEMENT_FDF          ((uint32_t)1u << 21)
#define ELEMENT_BRS          ((uint32_t)1u << 20)
#define ELEMENT_DLC_POS      16u
#define FILTER_CLASSIC       ((uint32_t)0x2u << 30) /* SFT / EFT = 10: id + mask */
#define FILTER_STD_TO_FIFO0  ((uint32_t)0x1u << 27) /* SFEC = 001 */
#define FILTER_EXT_TO_FIFO0  ((uint32_t)0x1u << 29) /* EFEC = 001 */
#define KNOWN_SEND_FLAGS     (HAL_CAN_FLAG_EXTENDED | HAL_CAN_FLAG_FD | HAL_CAN_FLAG_BRS)

typedef struct {
    bool open;
    bool fdEnabled;
    bool countErrors; /* settings.receiveErrorFrames */
    HalCanBusStatus status;
} Channel;

static Channel can;

/* ---- helpers ---------------------------------------------------------------------------------- */
static volatile uint32_t *RamWord(uint32_t wordOffset)
{
    return (volatile uint32_t *)(uintptr_t)(RAM_BASE + 4u * wordOffset);
}

/* INIT = 1 (waits for the handshake), then CCE = 1: protected registers writable. */
static bool EnterInitialise(void)
{
    volatile const uint32_t *cccr = &STM32G4_FDCAN_CCCR(CAN_BASE);

    if ((*cccr & STM32G4_FDCAN_CCCR_CSR) != 0u) {
        STM32G4_FDCAN_CCCR(CAN_BASE) &= ~STM32G4_FDCAN_CCCR_CSR;
        if (!Stm32g4WaitFlag(cccr, STM32G4_FDCAN_CCCR_CSA, 0u, INIT_TIMEOUT_US)) {
            return false;
        }
    }
    STM32G4_FDCAN_CCCR(CAN_BASE) |= STM32G4_FDCAN_CCCR_INIT;
    if (!Stm32g4WaitFlag(cccr, STM32G4_FDCAN_CCCR_INIT, STM32G4_FDCAN_CCCR_INIT, INIT_TIMEOUT_US)) {
        return false;
    }
    STM32G4_FDCAN_CCCR(CAN_BASE) |= STM32G4_FDCAN_CCCR_CCE;
    return true;
}

/* CCE = 0, INIT = 0 (waits for the handshake; the FDCAN then joins the bus after 11 recessive
 * bits). */
static bool LeaveInitialise(void)
{
    STM32G4_FDCAN_CCCR(CAN_BASE) &= ~STM32G4_FDCAN_CCCR_CCE;
    STM32G4_FDCAN_CCCR(CAN_BASE) &= ~STM32G4_FDCAN_CCCR_INIT;
    return Stm32g4WaitFlag(&STM32G4_FDCAN_CCCR(CAN_BASE), STM32G4_FDCAN_CCCR_INIT, 0u,
                           INIT_TIMEOUT_US);
}

static void PinAlternate(uint32_t pin)
{
    uint32_t base = STM32G4_GPIOA_BASE;
    uint32_t shift = 4u * (pin - 8u);
    STM32G4_GPIO_AFRH(base) = (STM32G4_GPIO_AFRH(base) & ~(0xFu << shift)) | (FDCAN_AF << shift);
    STM32G4_GPIO_OSPEEDR(base) =
        (STM32G4_GPIO_OSPEEDR(base) & ~(0x3u << (2u * pin))) | (0x2u << (2u * pin));
    STM32G4_GPIO_PUPDR(base) &= ~(0x3u << (2u * pin));
    STM32G4_GPIO_MODER(base) =
        (STM32G4_GPIO_MODER(base) & ~(0x3u << (2u * pin))) | (STM32G4_GPIO_MODE_AF << (2u * pin));
}

static void TimestampTimerStart(void)
{
    STM32G4_RCC_APB1ENR1 |= STM32G4_RCC_APB1ENR1_TIM3EN;
    (void)STM32G4_RCC_APB1ENR1;
    STM32G4_TIM_CR1(STM32G4_TIM3_BASE) = STM32G4_TIM_CR1_URS;
    STM32G4_TIM_DIER(STM32G4_TIM3_BASE) = 0u;
    STM32G4_TIM_PSC(STM32G4_TIM3_BASE) = Stm32g4ClockTimerHz() / TIMESTAMP_TICK_HZ - 1u;
    STM32G4_TIM_ARR(STM32G4_TIM3_BASE) = 0xFFFFu;
    STM32G4_TIM_EGR(STM32G4_TIM3_BASE) = STM32G4_TIM_EGR_UG;
    STM32G4_TIM_SR(STM32G4_TIM3_BASE) = 0u;
    STM32G4_TIM_CR1(STM32G4_TIM3_BASE) = STM32G4_TIM_CR1_URS | STM32G4_TIM_CR1_CEN;
}

static HalCanBusState StateFromPsr(uint32_t psr)
{
    if ((psr & STM32G4_FDCAN_PSR_BO) != 0u) {
        return HAL_CAN_BUS_OFF;
    }
    if ((psr & STM32G4_FDCAN_PSR_EP) != 0u) {
        return HAL_CAN_BUS_ERROR_PASSIVE;
    }
    if ((psr & STM32G4_FDCAN_PSR_EW) != 0u) {
        return HAL_CAN_BUS_ERROR_WARNING;
    }
    return HAL_CAN_BUS_ERROR_ACTIVE;
}

static void AddCounter(uint32_t *counter, uint32_t amount)
{
    *counter = (0xFFFFFFFFu - *counter < amount) ? 0xFFFFFFFFu : (*counter + amount);
}

/* Refreshes the bus status from IR/PSR/ECR and restarts after bus-off. */
static void ServiceBus(void)
{
    const uint32_t consumed = STM32G4_FDCAN_IR_RF0L | STM32G4_FDCAN_IR_ELO | STM32G4_FDCAN_IR_EP |
                              STM32G4_FDCAN_IR_EW | STM32G4_FDCAN_IR_BO | STM32G4_FDCAN_IR_PEA |
                              STM32G4_FDCAN_IR_PED;
    uint32_t ir = STM32G4_FDCAN_IR(CAN_BASE);
    uint32_t psr = STM32G4_FDCAN_PSR(CAN_BASE); /* read resets LEC/DLEC */
    uint32_t ecr = STM32G4_FDCAN_ECR(CAN_BASE); /* read resets CEL */
    HalCanBusState state = StateFromPsr(psr);
    uint32_t rec = (ecr >> STM32G4_FDCAN_ECR_REC_POS) & STM32G4_FDCAN_ECR_REC_MASK;

    STM32G4_FDCAN_IR(CAN_BASE) = ir & consumed; /* write 1 to clear */
    if ((ir & STM32G4_FDCAN_IR_RF0L) != 0u) {
        AddCounter(&can.status.rxOverflowDrops, 1u);
    }
    if (can.countErrors) {
        AddCounter(&can.status.errorReports,
                   (ecr >> STM32G4_FDCAN_ECR_CEL_POS) & STM32G4_FDCAN_ECR_CEL_MASK);
    }
    if ((state == HAL_CAN_BUS_OFF) && (can.status.state != HAL_CAN_BUS_OFF)) {
        AddCounter(&can.status.busOffEvents, 1u);
    }
    if ((state != HAL_CAN_BUS_OFF) && (can.status.state == HAL_CAN_BUS_OFF)) {
        AddCounter(&can.status.busOffRecoveries, 1u); /* the FDCAN finished its recovery */
    }
    can.status.state = state;
    can.status.txErrorCounter = (uint8_t)(ecr & STM32G4_FDCAN_ECR_TEC_MASK);
    can.status.rxErrorCounter = ((ecr & STM32G4_FDCAN_ECR_RP) != 0u) ? 128u : (uint8_t)rec;
    if ((state == HAL_CAN_BUS_OFF) &&
        ((STM32G4_FDCAN_CCCR(CAN_BASE) & STM32G4_FDCAN_CCCR_INIT) != 0u)) {
        STM32G4_FDCAN_CCCR(CAN_BASE) &= ~(STM32G4_FDCAN_CCCR_CCE | STM32G4_FDCAN_CCCR_INIT);
    }
}

static HalCanStatus CheckChannel(uint8_t channel)
{
    if (channel != 0u) {
        return HAL_CAN_ERR_PARAM; /* only FDCAN1 in this port */
    }
    return can.open ? HAL_CAN_OK : HAL_CAN_ERR_NOT_OPEN;
}

/* ---- hal_can.h ---------------------------------------------------------------------------------- */
HalCanStatus HalCanOpen(uint8_t channel, const HalCanSettings *settings)
{
    /* NBTP: NBRP 9 bits, NTSEG1 8 bits, NTSEG2 7 bits, NSJW 7 bits; DBTP: DBRP 5, DTSEG1 5,
     * DTSEG2 4, DSJW 4 bits (RM0440 §44.4.3, §44.4.8). */
    static const Stm32g4FdcanLimits nominalLimits = { 512u, 256u, 128u, 128u, 8u };
    static const Stm32g4FdcanLimits dataLimits = { 32u, 32u, 16u, 16u, 5u };
    Stm32g4FdcanBitTiming nominal;
    Stm32g4FdcanBitTiming data;
    uint32_t dataBitrate;
    uint32_t dbtp;
    uint32_t tdcr = 0u;
    uint32_t i;

    if (settings == NULL) {
        return HAL_CAN_ERR_NULL_POINTER;
    }
    if (channel != 0u) {
        return HAL_CAN_ERR_PARAM;
    }
    if (can.open) {
        return HAL_CAN_ERR_ALREADY_OPEN;
    }
    if ((settings->nominalBitrate < NOMINAL_MIN_BITRATE) ||
        (settings->nominalBitrate > NOMINAL_MAX_BITRATE)) {
        return HAL_CAN_ERR_PARAM;
    }
    dataBitrate = settings->fdEnabled ? settings->dataBitrate : settings->nominalBitrate;
    if ((dataBitrate < settings->nominalBitrate) || (dataBitrate > DATA_MAX_BITRATE)) {
        return HAL_CAN_ERR_PARAM;
    }
    if (!Stm32g4FdcanTiming(STM32G4_FDCAN_KERNEL_HZ, settings->nominalBitrate, NOMINAL_SP_PERMILLE,
                            &nominalLimits, &nominal) ||
        !Stm32g4FdcanTiming(STM32G4_FDCAN_KERNEL_HZ, dataBitrate, DATA_SP_PERMILLE, &dataLimits,
                            &data)) {
        return HAL_CAN_ERR_PARAM; /* not exactly reachable from 85 MHz */
    }
    if (!Stm32g4ClockIsExact()) {
        return HAL_CAN_ERR_IO; /* running on HSI16: bit timing would be off by ~1 % */
    }
    dbtp = ((data.prescaler - 1u) << STM32G4_FDCAN_DBTP_DBRP_POS) |
           ((data.tseg1 - 1u) << STM32G4_FDCAN_DBTP_DTSEG1_POS) |
           ((data.tseg2 - 1u) << STM32G4_FDCAN_DBTP_DTSEG2_POS) |
           ((data.sjw - 1u) << STM32G4_FDCAN_DBTP_DSJW_POS);
    if (settings->fdEnabled && (dataBitrate >= TDC_MIN_DATA_BITRATE)) {
        if (data.prescaler > 2u) {
            return HAL_CAN_ERR_PARAM; /* TDC needs a data prescaler of 1 or 2 */
        }
        dbtp |= STM32G4_FDCAN_DBTP_TDC;
        tdcr = (data.prescaler * (1u + data.tseg1)) << STM32G4_FDCAN_TDCR_TDCO_POS;
    }

    STM32G4_RCC_AHB2ENR |= STM32G4_RCC_AHB2ENR_GPIOAEN;
    STM32G4_RCC_APB1ENR1 |= STM32G4_RCC_APB1ENR1_FDCANEN;
    (void)STM32G4_RCC_APB1ENR1;
    PinAlternate(PIN_RX);
    PinAlternate(PIN_TX);
    TimestampTimerStart();

    if (!EnterInitialise()) {
        return HAL_CAN_ERR_IO;
    }
    for (i = 0u; i < STM32G4_FDCAN_RAM_WORDS; ++i) {
        *RamWord(i) = 0u;
    }
    STM32G4_FDCAN_CCCR(CAN_BASE) =
        STM32G4_FDCAN_CCCR_INIT | STM32G4_FDCAN_CCCR_CCE |
        (settings->fdEnabled ? (STM32G4_FDCAN_CCCR_FDOE | STM32G4_FDCAN_CCCR_BRSE) : 0u);
    STM32G4_FDCAN_NBTP(CAN_BASE) = ((nominal.sjw - 1u) << STM32G4_FDCAN_NBTP_NSJW_POS) |
                                   ((nominal.prescaler - 1u) << STM32G4_FDCAN_NBTP_NBRP_POS) |
                                   ((nominal.tseg1 - 1u) << STM32G4_FDCAN_NBTP_NTSEG1_POS) |
                                   ((nominal.tseg2 - 1u) << STM32G4_FDCAN_NBTP_NTSEG2_POS);
    STM32G4_FDCAN_DBTP(CAN_BASE) = dbtp;
    STM32G4_FDCAN_TDCR(CAN_BASE) = tdcr;
    STM32G4_FDCAN_TSCC(CAN_BASE) = STM32G4_FDCAN_TSCC_TSS_EXTERNAL;
    STM32G4_FDCAN_RXGFC(CAN_BASE) = STM32G4_FDCAN_RXGFC_RRFE | STM32G4_FDCAN_RXGFC_RRFS;
    STM32G4_FDCAN_XIDAM(CAN_BASE) = HAL_CAN_EXT_ID_MAX;
    STM32G4_FDCAN_TXBC(CAN_BASE) = 0u; /* Tx FIFO mode */
    STM32G4_FDCAN_IE(CAN_BASE) = 0u;   /* polled: no interrupt lines */
    STM32G4_FDCAN_ILE(CAN_BASE) = 0u;
    STM32G4_FDCAN_IR(CAN_BASE) = STM32G4_FDCAN_IR_ALL;
    if (!LeaveInitialise()) {
        return HAL_CAN_ERR_IO;
    }
    (void)STM32G4_FDCAN_PSR(CAN_BASE); /* reset LEC */
    (void)STM32G4_FDCAN_ECR(CAN_BASE); /* reset CEL */

    can.status.state = HAL_CAN_BUS_ERROR_ACTIVE;
    can.status.txErrorCounter = 0u;
    can.status.rxErrorCounter = 0u;
    can.status.rxOverflowDrops = 0u;
    can.status.errorReports = 0u;
    can.status.busOffEvents = 0u;
    can.status.busOffRecoveries = 0u;
    can.status.ignoredErrorFrames = 0u; /* the FDCAN reports only its own errors */
    can.status.txFrames = 0u;
    can.status.txBusy = 0u;
    can.status.rxFrames = 0u;
    can.fdEnabled = settings->fdEnabled;
    can.countErrors = settings->receiveErrorFrames;
    can.open = true;
    return HAL_CAN_OK;
}

HalCanStatus HalCanClose(uint8_t channel)
{
    HalCanStatus status = CheckChannel(channel);
    bool stopped;

    if (status != HAL_CAN_OK) {
        return status;
    }
    stopped = EnterInitialise(); /* off the bus */
    can.open = false;
    return stopped ? HAL_CAN_OK : HAL_CAN_ERR_IO;
}

HalCanStatus HalCanSetFilters(uint8_t channel, const HalCanFilter *filters, uint8_t count)
{
    HalCanStatus status;
    uint32_t standard = 0u;
    uint32_t extended = 0u;
    uint32_t i;

    if (filters == NULL) {
        return HAL_CAN_ERR_NULL_POINTER;
    }
    status = CheckChannel(channel);
    if (status != HAL_CAN_OK) {
        return status;
    }
    if ((count == 0u) || (count > HAL_CAN_MAX_FILTERS)) {
        return HAL_CAN_ERR_TOO_MANY_FILTERS;
    }
    for (i = 0u; i < count; ++i) {
        const HalCanFilter *f = &filters[i];
        bool wantStd = !f->matchExtended || !f->extended;
        bool wantExt = !f->matchExtended || f->extended;
        if (wantStd && ((f->id & f->mask & ~HAL_CAN_STD_ID_MAX) == 0u)) {
            standard++;
        }
        if (wantExt && ((f->id & f->mask & ~HAL_CAN_EXT_ID_MAX) == 0u)) {
            extended++;
        }
    }
    if ((standard > STM32G4_FDCAN_STD_FILTER_COUNT) ||
        (extended > STM32G4_FDCAN_EXT_FILTER_COUNT)) {
        return HAL_CAN_ERR_TOO_MANY_FILTERS;
    }

    if (!EnterInitialise()) {
        (void)LeaveInitialise();
        return HAL_CAN_ERR_IO;
    }
    standard = 0u;
    extended = 0u;
    for (i = 0u; i < count; ++i) {
        const HalCanFilter *f = &filters[i];
        bool wantStd = !f->matchExtended || !f->extended;
        bool wantExt = !f->matchExtended || f->extended;
        if (wantStd && ((f->id & f->mask & ~HAL_CAN_STD_ID_MAX) == 0u)) {
            *RamWord(STM32G4_FDCAN_RAM_STD_FILTERS + standard) =
                FILTER_CLASSIC | FILTER_STD_TO_FIFO0 | ((f->id & HAL_CAN_STD_ID_MAX) << 16) |
                (f->mask & HAL_CAN_STD_ID_MAX);
            standard++;
        }
        if (wantExt && ((f->id & f->mask & ~HAL_CAN_EXT_ID_MAX) == 0u)) {
            *RamWord(STM32G4_FDCAN_RAM_EXT_FILTERS + 2u * extended) =
                FILTER_EXT_TO_FIFO0 | (f->id & HAL_CAN_EXT_ID_MAX);
            *RamWord(STM32G4_FDCAN_RAM_EXT_FILTERS + 2u * extended + 1u) =
                FILTER_CLASSIC | (f->mask & HAL_CAN_EXT_ID_MAX);
            extended++;
        }
    }
    STM32G4_FDCAN_RXGFC(CAN_BASE) =
        STM32G4_FDCAN_RXGFC_RRFE | STM32G4_FDCAN_RXGFC_RRFS | STM32G4_FDCAN_RXGFC_ANFE_REJECT |
        STM32G4_FDCAN_RXGFC_ANFS_REJECT | (standard << STM32G4_FDCAN_RXGFC_LSS_POS) |
        (extended << STM32G4_FDCAN_RXGFC_LSE_POS);
    return LeaveInitialise() ? HAL_CAN_OK : HAL_CAN_ERR_IO;
}

HalCanStatus HalCanSend(uint8_t channel, const HalCanFrame *frame)
{
    HalCanStatus status;
    bool isFd;
    bool isExt;
    uint32_t dlc = 0u;
    uint32_t txfqs;
    uint32_t put;
    uint32_t element;
    uint32_t words;
    uint32_t w;

    if (frame == NULL) {
        return HAL_CAN_ERR_NULL_POINTER;
    }
    status = CheckChannel(channel);
    if (status != HAL_CAN_OK) {
        return status;
    }
    isFd = (frame->flags & HAL_CAN_FLAG_FD) != 0u;
    isExt = (frame->flags & HAL_CAN_FLAG_EXTENDED) != 0u;
    if (((frame->flags & (uint8_t)~KNOWN_SEND_FLAGS) != 0u) || (isFd && !can.fdEnabled) ||
        (!isFd && ((frame->flags & HAL_CAN_FLAG_BRS) != 0u)) ||
        !Stm32g4FdcanLengthToDlc(frame->length, isFd, &dlc) ||
        (frame->id > (isExt ? HAL_CAN_EXT_ID_MAX : HAL_CAN_STD_ID_MAX))) {
        return HAL_CAN_ERR_PARAM;
    }
    ServiceBus();
    if (can.status.state == HAL_CAN_BUS_OFF) {
        return HAL_CAN_ERR_BUS_OFF;
    }
    txfqs = STM32G4_FDCAN_TXFQS(CAN_BASE);
    if ((txfqs & STM32G4_FDCAN_TXFQS_TFQF) != 0u) {
        AddCounter(&can.status.txBusy, 1u);
        return HAL_CAN_BUSY;
    }
    put = (txfqs >> STM32G4_FDCAN_TXFQS_TFQPI_POS) & STM32G4_FDCAN_TXFQS_TFQPI_MASK;
    if (put >= STM32G4_FDCAN_TX_FIFO_COUNT) {
        return HAL_CAN_ERR_IO;
    }
    element = STM32G4_FDCAN_RAM_TX_BUFFERS + put * STM32G4_FDCAN_RAM_ELEMENT_WORDS;
    *RamWord(element) = isExt ? (ELEMENT_XTD | frame->id) : (frame->id << ID_STD_SHIFT);
    *RamWord(element + 1u) = (isFd ? ELEMENT_FDF : 0u) |
                             (((frame->flags & HAL_CAN_FLAG_BRS) != 0u) ? ELEMENT_BRS : 0u) |
                             (dlc << ELEMENT_DLC_POS); /* EFC = 0, MM = 0 */
    words = ((uint32_t)frame->length + 3u) / 4u;
    for (w = 0u; w < words; ++w) {
        uint32_t value = 0u;
        uint32_t b;
        for (b = 0u; b < 4u; ++b) {
            uint32_t index = 4u * w + b;
            if (index < frame->length) {
                value |= (uint32_t)frame->data[index] << (8u * b);
            }
        }
        *RamWord(element + 2u + w) = value;
    }
    STM32G4_FDCAN_TXBAR(CAN_BASE) = 1u << put;
    AddCounter(&can.status.txFrames, 1u);
    return HAL_CAN_OK;
}

HalCanStatus HalCanWaitTx(uint8_t channel, uint32_t timeoutMs)
{
    Stm32g4Timeout timeout;
    HalCanStatus status = CheckChannel(channel);

    if (status != HAL_CAN_OK) {
        return status;
    }
    Stm32g4TimeoutStart(&timeout, (uint64_t)timeoutMs * 1000u);
    for (;;) {
        ServiceBus();
        if ((STM32G4_FDCAN_TXFQS(CAN_BASE) & STM32G4_FDCAN_TXFQS_TFQF) == 0u) {
            return HAL_CAN_OK;
        }
        if (Stm32g4TimeoutExpired(&timeout)) {
            return HAL_CAN_TIMEOUT;
        }
    }
}

/* Copies Rx FIFO 0 element `get` into *frame. False for a remote frame (dropped). */
static bool ReadRxElement(uint32_t get, HalCanFrame *frame)
{
    uint32_t element = STM32G4_FDCAN_RAM_RX_FIFO0 + get * STM32G4_FDCAN_RAM_ELEMENT_WORDS;
    uint32_t r0 = *RamWord(element);
    uint32_t r1 = *RamWord(element + 1u);
    uint32_t dlc = (r1 >> ELEMENT_DLC_POS) & 0xFu;
    bool fd = (r1 & ELEMENT_FDF) != 0u;
    uint32_t length = fd ? stm32g4FdcanDlcToLength[dlc] : ((dlc > 8u) ? 8u : dlc);
    uint32_t words = (length + 3u) / 4u;
    uint32_t w;
    uint32_t stampNow;
    uint32_t age;
    uint64_t nowUs;

    if ((r0 & ELEMENT_RTR) != 0u) {
        return false;
    }
    stampNow = STM32G4_TIM_CNT(STM32G4_TIM3_BASE) & 0xFFFFu;
    if ((r0 & ELEMENT_XTD) != 0u) {
        frame->id = r0 & HAL_CAN_EXT_ID_MAX;
        frame->flags = HAL_CAN_FLAG_EXTENDED;
    } else {
        frame->id = (r0 >> ID_STD_SHIFT) & HAL_CAN_STD_ID_MAX;
        frame->flags = 0u;
    }
    if (fd) {
        frame->flags |= HAL_CAN_FLAG_FD;
    }
    if ((r1 & ELEMENT_BRS) != 0u) {
        frame->flags |= HAL_CAN_FLAG_BRS;
    }
    if ((r0 & ELEMENT_ESI) != 0u) {
        frame->flags |= HAL_CAN_FLAG_ESI;
    }
    frame->length = (uint8_t)length;
    for (w = 0u; w < words; ++w) {
        uint32_t value = *RamWord(element + 2u + w);
        uint32_t b;
        for (b = 0u; b < 4u; ++b) {
            uint32_t index = 4u * w + b;
            if (index < length) {
                frame->data[index] = (uint8_t)((value >> (8u * b)) & 0xFFu);
            }
        }
    }
    for (w = length; w < HAL_CAN_MAX_DATA; ++w) {
        frame->data[w] = 0u;
    }
    age = (stampNow - (r1 & 0xFFFFu)) & 0xFFFFu; /* µs since start of frame */
    if ((HalClockNowUs(&nowUs) == HAL_CLOCK_OK) && (nowUs >= age)) {
        frame->timestampUs = nowUs - age;
    } else {
        frame->timestampUs = 0u;
    }
    return true;
}

HalCanStatus HalCanReceive(uint8_t channel, HalCanFrame *frame, uint32_t timeoutMs)
{
    Stm32g4Timeout timeout;
    HalCanStatus status;

    if (frame == NULL) {
        return HAL_CAN_ERR_NULL_POINTER;
    }
    status = CheckChannel(channel);
    if (status != HAL_CAN_OK) {
        return status;
    }
    Stm32g4TimeoutStart(&timeout, (uint64_t)timeoutMs * 1000u);
    for (;;) {
        uint32_t rxf0s;
        ServiceBus();
        rxf0s = STM32G4_FDCAN_RXF0S(CAN_BASE);
        if ((rxf0s & STM32G4_FDCAN_RXF0S_F0FL_MASK) != 0u) {
            uint32_t get = (rxf0s >> STM32G4_FDCAN_RXF0S_F0GI_POS) & STM32G4_FDCAN_RXF0S_F0GI_MASK;
            bool dataFrame = false;
            if (get < STM32G4_FDCAN_RX_FIFO_COUNT) {
                dataFrame = ReadRxElement(get, frame);
            }
            STM32G4_FDCAN_RXF0A(CAN_BASE) = get; /* frees the element */
            if (dataFrame) {
                AddCounter(&can.status.rxFrames, 1u);
                return HAL_CAN_OK;
            }
        }
        if ((timeoutMs == 0u) || Stm32g4TimeoutExpired(&timeout)) {
            return HAL_CAN_NO_DATA;
        }
    }
}

HalCanStatus HalCanGetBusStatus(uint8_t channel, HalCanBusStatus *status)
{
    HalCanStatus result;

    if (status == NULL) {
        return HAL_CAN_ERR_NULL_POINTER;
    }
    result = CheckChannel(channel);
    if (result != HAL_CAN_OK) {
        return result;
    }
    ServiceBus();
    *status = can.status;
    return HAL_CAN_OK;
}
