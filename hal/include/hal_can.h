/*
 * hal_can.h — classic CAN and CAN FD controller, by channel index.
 *
 * A channel is one controller (STM32G474: FDCAN1..3) or one Linux SocketCAN socket bound to an
 * interface (vcan0, can0). Several channels may be bound to the same Linux interface: each gets its
 * own copy of every frame, with its own filters (the host gyro HAL uses that).
 *
 * Ports: hal/linux (SocketCAN raw socket), hal/blank (does nothing), later hal/stm32g4 (FDCAN:
 * nominal/data bit timing from the settings, standard/extended filter elements, Tx FIFO, Rx FIFO 0
 * with its "message lost" flag for the overflow count, PSR.LEC/ACT/EP/BO and ECR.TEC/REC for the
 * bus status).
 *
 * CMock-friendly on purpose: plain C99 types, no function-like macros, no variadics, every function
 * returns a status, every parameter named.
 */
#ifndef HAL_CAN_H
#define HAL_CAN_H

#include <stdbool.h>
#include <stdint.h>

#define HAL_CAN_MAX_CHANNELS     4u  /* channel indices 0..3 */
#define HAL_CAN_MAX_DATA         64u /* bytes, CAN FD */
#define HAL_CAN_CLASSIC_MAX_DATA 8u  /* bytes, classic CAN */
#define HAL_CAN_MAX_FILTERS      16u /* acceptance filters per channel */

#define HAL_CAN_STD_ID_MAX 0x7FFu
#define HAL_CAN_EXT_ID_MAX 0x1FFFFFFFu

/* Frame flags (bit set in HalCanFrame.flags). */
#define HAL_CAN_FLAG_EXTENDED 0x01u /* 29-bit identifier */
#define HAL_CAN_FLAG_FD       0x02u /* CAN FD frame (FDF) */
#define HAL_CAN_FLAG_BRS      0x04u /* CAN FD bit-rate switch for the data phase */
#define HAL_CAN_FLAG_ESI      0x08u /* receive only: transmitter was error passive */

typedef enum {
    HAL_CAN_OK = 0,
    HAL_CAN_ERR_NULL_POINTER = 1,
    HAL_CAN_NO_DATA = 2,      /* receive: nothing arrived within the timeout */
    HAL_CAN_BUSY = 3,         /* send: transmit queue full (ENOBUFS/EAGAIN, Tx FIFO
                                          * full); nothing was sent, retry after HalCanWaitTx */
    HAL_CAN_TIMEOUT = 4,      /* HalCanWaitTx: still no room after the timeout */
    HAL_CAN_ERR_PARAM = 5,    /* bad channel, length, identifier, flags or settings */
    HAL_CAN_ERR_NOT_OPEN = 6, /* channel not open */
    HAL_CAN_ERR_ALREADY_OPEN = 7,
    HAL_CAN_ERR_NO_KERNEL_SUPPORT = 8, /* Linux: AF_CAN not supported (EAFNOSUPPORT): the kernel
                                          * has no CAN; run under tools/vcan-vm */
    HAL_CAN_ERR_NO_SUCH_INTERFACE = 9, /* Linux: the interface does not exist (ENODEV) */
    HAL_CAN_ERR_INTERFACE_DOWN = 10,   /* Linux: the interface exists but is down (ENETDOWN) */
    HAL_CAN_ERR_FD_NOT_SUPPORTED = 11, /* FD requested but the interface/controller cannot
                                          * (Linux: MTU 16, not 72) */
    HAL_CAN_ERR_PERMISSION = 12,       /* Linux: EPERM/EACCES */
    HAL_CAN_ERR_TOO_MANY_FILTERS = 13,
    HAL_CAN_ERR_BUS_OFF = 14, /* send refused: controller is bus-off */
    HAL_CAN_ERR_IO = 15       /* any other driver/OS error */
} HalCanStatus;

/* Human-readable name of a status (static string, never NULL; hal/common/hal_status.c). */
const char *HalCanStatusName(HalCanStatus status);

typedef enum {
    HAL_CAN_BUS_ERROR_ACTIVE = 0,  /* TEC and REC < 96 */
    HAL_CAN_BUS_ERROR_WARNING = 1, /* TEC or REC >= 96 */
    HAL_CAN_BUS_ERROR_PASSIVE = 2, /* TEC or REC >= 128 */
    HAL_CAN_BUS_OFF = 3            /* TEC > 255: no transmission until recovery */
} HalCanBusState;

/* Portable settings only: what a port needs beyond them (the Linux port's interface name) is in
 * that port's own header (hal/linux/hal_linux.h). */
typedef struct {
    bool fdEnabled;          /* accept and send CAN FD frames */
    uint32_t nominalBitrate; /* bit/s, arbitration phase (ignored on Linux: set with
                                          * `ip link`) */
    uint32_t dataBitrate;    /* bit/s, CAN FD data phase with BRS (ignored on Linux) */
    bool receiveErrorFrames; /* decode controller error reports into the bus status */
    uint32_t rxQueueBytes;   /* Linux: socket receive buffer (bytes), 0 = OS default;
                                          * microcontroller ports ignore it */
} HalCanSettings;

/* Defaults (hal/common/hal_settings.c, one definition for every port): FD on, 1 Mbit/s nominal,
 * 5 Mbit/s data, error reports on, OS default receive queue. */
extern const HalCanSettings halCanSettingsDefault;

typedef struct {
    uint32_t id;    /* identifier (11 or 29 bits, see HAL_CAN_FLAG_EXTENDED) */
    uint8_t flags;  /* HAL_CAN_FLAG_* */
    uint8_t length; /* data bytes: 0..8 classic; FD: 0..8, 12, 16, 20, 24, 32,
                                          * 48, 64 */
    uint8_t data[HAL_CAN_MAX_DATA];
    uint64_t timestampUs; /* receive: arrival time on the HAL clock (µs), 0 if the
                                          * port cannot tell; send: ignored */
} HalCanFrame;

/* Acceptance filter: a frame passes when (frame.id & mask) == (id & mask) and, if matchExtended,
 * its extended flag equals `extended`. A channel with no filter set accepts every frame. */
typedef struct {
    uint32_t id;
    uint32_t mask;
    bool extended;
    bool matchExtended;
} HalCanFilter;

typedef struct {
    HalCanBusState state;
    uint8_t txErrorCounter;      /* TEC as last reported by the controller (0..255) */
    uint8_t rxErrorCounter;      /* REC as last reported (0..127, 128 = passive) */
    uint32_t rxOverflowDrops;    /* frames lost because the receive queue was full, since
                                          * open (Linux: SO_RXQ_OVFL; FDCAN: RF0L) */
    uint32_t errorReports;       /* error frames / controller error events seen */
    uint32_t busOffEvents;       /* transitions into bus-off */
    uint32_t busOffRecoveries;   /* returns from bus-off to error-active (the port's own
                                          * restart policy, or the controller's restart) */
    uint32_t ignoredErrorFrames; /* error reports not from this node's controller (Linux:
                                          * error frames written by a process; any program on the
                                          * host can send one), not taken as the bus state */
    uint32_t txFrames;           /* frames accepted for transmission */
    uint32_t txBusy;             /* sends that returned HAL_CAN_BUSY */
    uint32_t rxFrames;           /* data frames delivered to the caller */
} HalCanBusStatus;

/* Opens channel `channel` (0..HAL_CAN_MAX_CHANNELS-1). No filters: every frame accepted. */
HalCanStatus HalCanOpen(uint8_t channel, const HalCanSettings *settings);

/* Closes the channel (idempotent on a closed channel: returns HAL_CAN_ERR_NOT_OPEN). */
HalCanStatus HalCanClose(uint8_t channel);

/* Replaces the acceptance filter list (count 1..HAL_CAN_MAX_FILTERS). */
HalCanStatus HalCanSetFilters(uint8_t channel, const HalCanFilter *filters, uint8_t count);

/* Queues one frame; never blocks. HAL_CAN_BUSY: queue full, nothing sent. */
HalCanStatus HalCanSend(uint8_t channel, const HalCanFrame *frame);

/* Waits up to timeoutMs (ms) until a send could be accepted. HAL_CAN_OK or HAL_CAN_TIMEOUT. */
HalCanStatus HalCanWaitTx(uint8_t channel, uint32_t timeoutMs);

/* Receives one data frame, waiting up to timeoutMs (ms; 0 = do not wait). HAL_CAN_NO_DATA when
 * none arrived. Error reports arriving meanwhile update the bus status and are not returned. */
HalCanStatus HalCanReceive(uint8_t channel, HalCanFrame *frame, uint32_t timeoutMs);

/* Bus state and counters of the channel. */
HalCanStatus HalCanGetBusStatus(uint8_t channel, HalCanBusStatus *status);

#endif /* HAL_CAN_H */
