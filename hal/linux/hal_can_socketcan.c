/*
 * hal_can_socketcan.c — hal_can.h on Linux SocketCAN (the only file that includes <linux/can.h>).
 *
 * One CAN_RAW socket per channel, bound to its interface, non-blocking (waits use poll):
 *   - CAN_RAW_FD_FRAMES when settings.fdEnabled (the interface MTU must be CANFD_MTU = 72);
 *   - CAN_RAW_FILTER for the acceptance filters (standard/extended told apart by CAN_EFF_FLAG in the
 *     mask, RTR frames excluded);
 *   - CAN_RAW_ERR_FILTER = CAN_ERR_MASK when settings.receiveErrorFrames: error frames update the
 *     bus state (CAN_ERR_CRTL warning/passive/active, CAN_ERR_BUSOFF, CAN_ERR_RESTARTED) and the
 *     error counters (CAN_ERR_CNT: data[6] = TEC, data[7] = REC) and are not returned. Only the
 *     controller's own reports count: an error frame that a process wrote to the interface (any
 *     program may; the kernel marks such looped-back frames MSG_DONTROUTE) is counted in
 *     ignoredErrorFrames and changes nothing, so one spoofed CAN_ERR_BUSOFF cannot silence us;
 *   - bus-off recovery (restart policy): in bus-off, sends are refused (HAL_CAN_ERR_BUS_OFF) for
 *     HAL_CAN_LINUX_BUS_OFF_RESTART_MS; after that the next send is tried on the controller: if
 *     it is taken the channel is error-active again (busOffRecoveries + 1), else the hold-off
 *     starts over. A CAN_ERR_RESTARTED report (the kernel's restart-ms) also ends bus-off;
 *   - SO_RCVBUF(FORCE) when settings.rxQueueBytes > 0;
 *   - SO_RXQ_OVFL: every received frame carries the socket's cumulative drop count in a cmsg.
 * Sends: EAGAIN/ENOBUFS (socket buffer or qdisc full) -> HAL_CAN_BUSY; HalCanWaitTx polls POLLOUT.
 * Receive timestamps come from hal_clock (HalClockNowUs) when it is initialised.
 */
#define _DEFAULT_SOURCE

#include "hal_can.h"
#include "hal_clock.h"
#include "hal_linux.h"

#include <errno.h>
#include <fcntl.h>
#include <net/if.h>
#include <poll.h>
#include <string.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <sys/uio.h>
#include <time.h>
#include <unistd.h>

#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>

#ifndef SO_RXQ_OVFL
#define SO_RXQ_OVFL 40
#endif

#define RECEIVE_MAX_ITERATIONS 64u /* frames (incl. error frames) examined per receive call */
/* Bus-off hold-off before a send is tried again (ms). ISO 11898-1 recovery takes 128 x 11
 * recessive bits (1.4 ms at 1 Mbit/s); the driver does it, this only spaces the attempts. */
#define HAL_CAN_LINUX_BUS_OFF_RESTART_MS 100u

typedef struct {
    bool open;
    int fd;
    bool fdEnabled;
    HalCanBusStatus status;       /* rxOverflowDrops filled in by HalCanGetBusStatus */
    uint32_t socketDrops;         /* SO_RXQ_OVFL: cumulative drops of this socket */
    uint32_t controllerOverflows; /* CAN_ERR_CRTL_RX_OVERFLOW reports */
    uint64_t busOffAtMs;          /* when bus-off began or the last restart attempt failed */
} Channel;

static Channel channels[HAL_CAN_MAX_CHANNELS];

/* The interface each channel opens (hal_linux.h); "" = HAL_LINUX_DEFAULT_INTERFACE. Kept apart from
 * channels[], which HalCanClose clears. */
static char interfaces[HAL_CAN_MAX_CHANNELS][HAL_LINUX_MAX_INTERFACE_NAME];
/* (HAL_LINUX_MAX_INTERFACE_NAME is the kernel's IFNAMSIZ, 16: a stored name fits ifr_name) */

HalCanStatus HalCanLinuxSetInterface(uint8_t channel, const char *name)
{
    size_t nameLen;
    if (name == NULL) {
        return HAL_CAN_ERR_NULL_POINTER;
    }
    nameLen = strnlen(name, HAL_LINUX_MAX_INTERFACE_NAME);
    if ((channel >= HAL_CAN_MAX_CHANNELS) || (nameLen == 0u) ||
        (nameLen >= HAL_LINUX_MAX_INTERFACE_NAME)) {
        return HAL_CAN_ERR_PARAM;
    }
    (void)memset(interfaces[channel], 0, sizeof(interfaces[channel]));
    (void)memcpy(interfaces[channel], name, nameLen);
    return HAL_CAN_OK;
}

static uint64_t MonotonicMs(void);

static HalCanStatus MapErrno(int err)
{
    switch (err) {
    case EAFNOSUPPORT:
    case EPROTONOSUPPORT: return HAL_CAN_ERR_NO_KERNEL_SUPPORT;
    case ENODEV:
    case ENXIO: return HAL_CAN_ERR_NO_SUCH_INTERFACE;
    case ENETDOWN: return HAL_CAN_ERR_INTERFACE_DOWN;
    case EPERM:
    case EACCES: return HAL_CAN_ERR_PERMISSION;
    case EAGAIN:
    case ENOBUFS: return HAL_CAN_BUSY;
    default: return HAL_CAN_ERR_IO;
    }
}

/* Receive side: "busy" makes no sense there. */
static HalCanStatus RxErrno(int err)
{
    HalCanStatus status = MapErrno(err);
    return (status == HAL_CAN_BUSY) ? HAL_CAN_ERR_IO : status;
}

static Channel *OpenChannel(uint8_t channel)
{
    if ((channel >= HAL_CAN_MAX_CHANNELS) || !channels[channel].open) {
        return NULL;
    }
    return &channels[channel];
}

static void CloseFd(int fd)
{
    int saved = errno;
    (void)close(fd); /* nothing useful to do if close fails on an error path */
    errno = saved;
}

static HalCanStatus Fail(int fd, int err)
{
    CloseFd(fd);
    return MapErrno(err);
}

HalCanStatus HalCanOpen(uint8_t channel, const HalCanSettings *settings)
{
    struct ifreq ifr;
    struct sockaddr_can addr;
    size_t nameLen;
    int fd;
    int on = 1;
    int flags;
    can_err_mask_t errMask;

    if (settings == NULL) {
        return HAL_CAN_ERR_NULL_POINTER;
    }
    if (channel >= HAL_CAN_MAX_CHANNELS) {
        return HAL_CAN_ERR_PARAM;
    }
    if (channels[channel].open) {
        return HAL_CAN_ERR_ALREADY_OPEN;
    }
    if (interfaces[channel][0] == '\0') {
        (void)memcpy(interfaces[channel], HAL_LINUX_DEFAULT_INTERFACE,
                     sizeof(HAL_LINUX_DEFAULT_INTERFACE));
    }
    nameLen = strnlen(interfaces[channel], sizeof(interfaces[channel]));

    fd = socket(PF_CAN, SOCK_RAW, CAN_RAW);
    if (fd < 0) {
        return MapErrno(errno);
    }
    (void)memset(&ifr, 0, sizeof(ifr));
    (void)memcpy(ifr.ifr_name, interfaces[channel], nameLen);
    if (ioctl(fd, SIOCGIFINDEX, &ifr) != 0) {
        return Fail(fd, errno);
    }
    (void)memset(&addr, 0, sizeof(addr));
    addr.can_family = AF_CAN;
    addr.can_ifindex = ifr.ifr_ifindex;

    if (ioctl(fd, SIOCGIFFLAGS, &ifr) != 0) {
        return Fail(fd, errno);
    }
    if ((ifr.ifr_flags & IFF_UP) == 0) {
        CloseFd(fd);
        return HAL_CAN_ERR_INTERFACE_DOWN;
    }
    if (settings->fdEnabled) {
        if (ioctl(fd, SIOCGIFMTU, &ifr) != 0) {
            return Fail(fd, errno);
        }
        if (ifr.ifr_mtu != (int)CANFD_MTU) {
            CloseFd(fd);
            return HAL_CAN_ERR_FD_NOT_SUPPORTED;
        }
        if (setsockopt(fd, SOL_CAN_RAW, CAN_RAW_FD_FRAMES, &on, sizeof(on)) != 0) {
            CloseFd(fd);
            return HAL_CAN_ERR_FD_NOT_SUPPORTED;
        }
    }
    errMask = settings->receiveErrorFrames ? (can_err_mask_t)CAN_ERR_MASK : 0u;
    if (setsockopt(fd, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &errMask, sizeof(errMask)) != 0) {
        return Fail(fd, errno);
    }
    if (setsockopt(fd, SOL_SOCKET, SO_RXQ_OVFL, &on, sizeof(on)) != 0) {
        return Fail(fd, errno);
    }
    if (settings->rxQueueBytes > 0u) {
        int bytes =
            (settings->rxQueueBytes > 0x3FFFFFFFu) ? 0x3FFFFFFF : (int)settings->rxQueueBytes;
        /* SO_RCVBUFFORCE (root) may exceed net.core.rmem_max; else SO_RCVBUF (clamped by it) */
        if ((setsockopt(fd, SOL_SOCKET, SO_RCVBUFFORCE, &bytes, sizeof(bytes)) != 0) &&
            (setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &bytes, sizeof(bytes)) != 0)) {
            return Fail(fd, errno);
        }
    }
    flags = fcntl(fd, F_GETFL, 0);
    if ((flags < 0) || (fcntl(fd, F_SETFL, flags | O_NONBLOCK) != 0)) {
        return Fail(fd, errno);
    }
    if (bind(fd, (struct sockaddr *)&addr, sizeof(addr)) != 0) {
        return Fail(fd, errno);
    }

    (void)memset(&channels[channel], 0, sizeof(channels[channel]));
    channels[channel].open = true;
    channels[channel].fd = fd;
    channels[channel].fdEnabled = settings->fdEnabled;
    channels[channel].status.state = HAL_CAN_BUS_ERROR_ACTIVE;
    return HAL_CAN_OK;
}

HalCanStatus HalCanClose(uint8_t channel)
{
    Channel *ch = OpenChannel(channel);
    int rc;
    if (ch == NULL) {
        return HAL_CAN_ERR_NOT_OPEN;
    }
    rc = close(ch->fd);
    ch->open = false;
    ch->fd = -1;
    return (rc == 0) ? HAL_CAN_OK : HAL_CAN_ERR_IO;
}

HalCanStatus HalCanSetFilters(uint8_t channel, const HalCanFilter *filters, uint8_t count)
{
    struct can_filter list[HAL_CAN_MAX_FILTERS];
    Channel *ch = OpenChannel(channel);
    uint32_t i;

    if (filters == NULL) {
        return HAL_CAN_ERR_NULL_POINTER;
    }
    if (ch == NULL) {
        return HAL_CAN_ERR_NOT_OPEN;
    }
    if ((count == 0u) || (count > HAL_CAN_MAX_FILTERS)) {
        return HAL_CAN_ERR_TOO_MANY_FILTERS;
    }
    for (i = 0u; i < count; ++i) {
        uint32_t idMax = filters[i].extended ? HAL_CAN_EXT_ID_MAX : HAL_CAN_STD_ID_MAX;
        canid_t id = (canid_t)(filters[i].id & idMax);
        canid_t mask = (canid_t)(filters[i].mask & idMax) | CAN_RTR_FLAG;
        if (filters[i].extended) {
            id |= CAN_EFF_FLAG;
        }
        if (filters[i].matchExtended) {
            mask |= CAN_EFF_FLAG;
        }
        list[i].can_id = id;
        list[i].can_mask = mask;
    }
    if (setsockopt(ch->fd, SOL_CAN_RAW, CAN_RAW_FILTER, list,
                   (socklen_t)(sizeof(list[0]) * count)) != 0) {
        return MapErrno(errno);
    }
    return HAL_CAN_OK;
}

static bool FdLengthValid(uint8_t length)
{
    return (length <= 8u) || (length == 12u) || (length == 16u) || (length == 20u) ||
           (length == 24u) || (length == 32u) || (length == 48u) || (length == 64u);
}

HalCanStatus HalCanSend(uint8_t channel, const HalCanFrame *frame)
{
    struct canfd_frame out;
    Channel *ch = OpenChannel(channel);
    bool isFd;
    size_t size;
    ssize_t written;

    if (frame == NULL) {
        return HAL_CAN_ERR_NULL_POINTER;
    }
    if (ch == NULL) {
        return HAL_CAN_ERR_NOT_OPEN;
    }
    isFd = (frame->flags & HAL_CAN_FLAG_FD) != 0u;
    if ((isFd && (!ch->fdEnabled || !FdLengthValid(frame->length))) ||
        (!isFd && (frame->length > HAL_CAN_CLASSIC_MAX_DATA)) ||
        (!isFd && ((frame->flags & HAL_CAN_FLAG_BRS) != 0u))) {
        return HAL_CAN_ERR_PARAM;
    }
    if (((frame->flags & HAL_CAN_FLAG_EXTENDED) != 0u) ? (frame->id > HAL_CAN_EXT_ID_MAX)
                                                       : (frame->id > HAL_CAN_STD_ID_MAX)) {
        return HAL_CAN_ERR_PARAM;
    }
    if (ch->status.state == HAL_CAN_BUS_OFF) {
        const uint64_t nowMs = MonotonicMs();
        if ((nowMs - ch->busOffAtMs) < HAL_CAN_LINUX_BUS_OFF_RESTART_MS) {
            return HAL_CAN_ERR_BUS_OFF;
        }
        ch->busOffAtMs = nowMs; /* this send is the restart attempt; a failure holds off again */
    }
    (void)memset(&out, 0, sizeof(out));
    out.can_id = (canid_t)frame->id;
    if ((frame->flags & HAL_CAN_FLAG_EXTENDED) != 0u) {
        out.can_id |= CAN_EFF_FLAG;
    }
    out.len = frame->length;
    if (isFd) {
        out.flags = (uint8_t)(((frame->flags & HAL_CAN_FLAG_BRS) != 0u) ? CANFD_BRS : 0u);
        size = CANFD_MTU;
    } else {
        size = CAN_MTU;
    }
    (void)memcpy(out.data, frame->data, frame->length);
    written = write(ch->fd, &out, size);
    if (written < 0) {
        HalCanStatus status = MapErrno(errno);
        if (ch->status.state == HAL_CAN_BUS_OFF) {
            return HAL_CAN_ERR_BUS_OFF; /* restart attempt failed: still bus-off */
        }
        if (status == HAL_CAN_BUSY) {
            ch->status.txBusy++;
        }
        return status;
    }
    if ((size_t)written != size) {
        return HAL_CAN_ERR_IO;
    }
    if (ch->status.state == HAL_CAN_BUS_OFF) {
        ch->status.state = HAL_CAN_BUS_ERROR_ACTIVE; /* the controller took a frame again */
        ch->status.busOffRecoveries++;
    }
    ch->status.txFrames++;
    return HAL_CAN_OK;
}

static int PollTimeout(uint32_t timeoutMs)
{
    return (timeoutMs > 2000000000u) ? 2000000000 : (int)timeoutMs;
}

HalCanStatus HalCanWaitTx(uint8_t channel, uint32_t timeoutMs)
{
    Channel *ch = OpenChannel(channel);
    struct pollfd pfd;
    int rc;
    uint32_t attempt;

    if (ch == NULL) {
        return HAL_CAN_ERR_NOT_OPEN;
    }
    pfd.fd = ch->fd;
    pfd.events = POLLOUT;
    for (attempt = 0u; attempt < 16u; ++attempt) {
        pfd.revents = 0;
        rc = poll(&pfd, 1u, PollTimeout(timeoutMs));
        if (rc > 0) {
            return ((pfd.revents & POLLOUT) != 0) ? HAL_CAN_OK : HAL_CAN_ERR_IO;
        }
        if (rc == 0) {
            return HAL_CAN_TIMEOUT;
        }
        if (errno != EINTR) {
            return MapErrno(errno);
        }
    }
    return HAL_CAN_TIMEOUT;
}

static uint64_t MonotonicMs(void)
{
    struct timespec ts;
    if (clock_gettime(CLOCK_MONOTONIC, &ts) != 0) {
        return 0u;
    }
    return (uint64_t)ts.tv_sec * 1000u + (uint64_t)ts.tv_nsec / 1000000u;
}

static void DecodeErrorFrame(Channel *ch, const struct canfd_frame *in)
{
    canid_t cls = in->can_id & CAN_ERR_MASK;
    HalCanBusState previous = ch->status.state;

    ch->status.errorReports++;
    if ((cls & CAN_ERR_CRTL) != 0u) {
        uint8_t ctrl = in->data[1];
        if ((ctrl & (CAN_ERR_CRTL_RX_PASSIVE | CAN_ERR_CRTL_TX_PASSIVE)) != 0u) {
            ch->status.state = HAL_CAN_BUS_ERROR_PASSIVE;
        } else if ((ctrl & (CAN_ERR_CRTL_RX_WARNING | CAN_ERR_CRTL_TX_WARNING)) != 0u) {
            ch->status.state = HAL_CAN_BUS_ERROR_WARNING;
        } else if ((ctrl & CAN_ERR_CRTL_ACTIVE) != 0u) {
            ch->status.state = HAL_CAN_BUS_ERROR_ACTIVE;
        }
        if ((ctrl & CAN_ERR_CRTL_RX_OVERFLOW) != 0u) {
            ch->controllerOverflows++;
        }
    }
    if ((cls & CAN_ERR_BUSOFF) != 0u) {
        ch->status.state = HAL_CAN_BUS_OFF;
        if (previous != HAL_CAN_BUS_OFF) {
            ch->status.busOffEvents++;
            ch->busOffAtMs = MonotonicMs();
        }
    }
    if ((cls & CAN_ERR_RESTARTED) != 0u) {
        if (ch->status.state == HAL_CAN_BUS_OFF) {
            ch->status.busOffRecoveries++;
        }
        ch->status.state = HAL_CAN_BUS_ERROR_ACTIVE;
    }
    if ((cls & CAN_ERR_CNT) != 0u) {
        ch->status.txErrorCounter = in->data[6];
        ch->status.rxErrorCounter = in->data[7];
    }
}

HalCanStatus HalCanReceive(uint8_t channel, HalCanFrame *frame, uint32_t timeoutMs)
{
    Channel *ch = OpenChannel(channel);
    struct canfd_frame in;
    struct iovec iov;
    struct msghdr msg;
    union {
        struct cmsghdr align;
        char buffer[CMSG_SPACE(sizeof(uint32_t)) + 64];
    } control;
    uint64_t deadlineMs;
    uint32_t iteration;

    if (frame == NULL) {
        return HAL_CAN_ERR_NULL_POINTER;
    }
    if (ch == NULL) {
        return HAL_CAN_ERR_NOT_OPEN;
    }
    deadlineMs = MonotonicMs() + timeoutMs;
    for (iteration = 0u; iteration < RECEIVE_MAX_ITERATIONS; ++iteration) {
        struct cmsghdr *cmsg;
        ssize_t n;

        iov.iov_base = &in;
        iov.iov_len = sizeof(in);
        (void)memset(&msg, 0, sizeof(msg));
        msg.msg_iov = &iov;
        msg.msg_iovlen = 1;
        msg.msg_control = control.buffer;
        msg.msg_controllen = sizeof(control.buffer);

        n = recvmsg(ch->fd, &msg, MSG_DONTWAIT);
        if (n < 0) {
            struct pollfd pfd;
            uint64_t nowMs;
            int rc;
            if ((errno != EAGAIN) && (errno != EWOULDBLOCK) && (errno != EINTR)) {
                return RxErrno(errno);
            }
            nowMs = MonotonicMs();
            if (nowMs >= deadlineMs) {
                return HAL_CAN_NO_DATA;
            }
            pfd.fd = ch->fd;
            pfd.events = POLLIN;
            pfd.revents = 0;
            rc = poll(&pfd, 1u, PollTimeout((uint32_t)(deadlineMs - nowMs)));
            if (rc == 0) {
                return HAL_CAN_NO_DATA;
            }
            if ((rc < 0) && (errno != EINTR)) {
                return RxErrno(errno);
            }
            continue;
        }
        for (cmsg = CMSG_FIRSTHDR(&msg); cmsg != NULL; cmsg = CMSG_NXTHDR(&msg, cmsg)) {
            if ((cmsg->cmsg_level == SOL_SOCKET) && (cmsg->cmsg_type == SO_RXQ_OVFL) &&
                (cmsg->cmsg_len >= CMSG_LEN(sizeof(uint32_t)))) {
                (void)memcpy(&ch->socketDrops, CMSG_DATA(cmsg), sizeof(ch->socketDrops));
            }
        }
        if ((n != (ssize_t)CAN_MTU) && (n != (ssize_t)CANFD_MTU)) {
            return HAL_CAN_ERR_IO;
        }
        if ((in.can_id & CAN_ERR_FLAG) != 0u) {
            if ((msg.msg_flags & MSG_DONTROUTE) != 0) {
                ch->status.ignoredErrorFrames++; /* written by a process, not our controller */
            } else {
                DecodeErrorFrame(ch, &in);
            }
            continue;
        }
        (void)memset(frame, 0, sizeof(*frame));
        if ((in.can_id & CAN_EFF_FLAG) != 0u) {
            frame->id = in.can_id & CAN_EFF_MASK;
            frame->flags = HAL_CAN_FLAG_EXTENDED;
        } else {
            frame->id = in.can_id & CAN_SFF_MASK;
        }
        if (n == (ssize_t)CANFD_MTU) {
            frame->flags = (uint8_t)(frame->flags | HAL_CAN_FLAG_FD);
            if ((in.flags & CANFD_BRS) != 0u) {
                frame->flags = (uint8_t)(frame->flags | HAL_CAN_FLAG_BRS);
            }
            if ((in.flags & CANFD_ESI) != 0u) {
                frame->flags = (uint8_t)(frame->flags | HAL_CAN_FLAG_ESI);
            }
        }
        /* an RTR frame is delivered with length 0: the protocol rejects it (and counts it) */
        frame->length = ((in.can_id & CAN_RTR_FLAG) != 0u)
                            ? 0u
                            : (uint8_t)((in.len > HAL_CAN_MAX_DATA) ? HAL_CAN_MAX_DATA : in.len);
        (void)memcpy(frame->data, in.data, frame->length);
        {
            uint64_t now = 0u;
            frame->timestampUs = (HalClockNowUs(&now) == HAL_CLOCK_OK) ? now : 0u;
        }
        ch->status.rxFrames++;
        return HAL_CAN_OK;
    }
    return HAL_CAN_NO_DATA;
}

HalCanStatus HalCanGetBusStatus(uint8_t channel, HalCanBusStatus *status)
{
    Channel *ch = OpenChannel(channel);
    if (status == NULL) {
        return HAL_CAN_ERR_NULL_POINTER;
    }
    if (ch == NULL) {
        return HAL_CAN_ERR_NOT_OPEN;
    }
    *status = ch->status;
    status->rxOverflowDrops = ch->socketDrops + ch->controllerOverflows;
    return HAL_CAN_OK;
}
