# hal: the portable HAL headers (hal/include: hal_can.h, hal_gyro.h, hal_clock.h, mocked by CMock
# in the unit tests) and the host ports:
#   hal/linux  SocketCAN CAN (the only code including <linux/can.h>), CLOCK_MONOTONIC clock and the
#              "bus gyro" (samples decoded from gyro frames with lib/coneatt_can); its own settings
#              (interface names) in hal/linux/hal_linux.h;
#   hal/blank  a port that compiles anywhere and does nothing (template for new ports).
# The Cortex-M4F ports have their own fragments (hal/stm32g4, hal/mps2_an386). Include paths per
# layer: mk/layers.mk.
# hal/common: what every port links (the defaults of the portable settings and the names of the
# status codes, defined once)
HAL_COMMON_SRCS    := hal/common/hal_settings.c hal/common/hal_status.c
HAL_COMMON_OBJS    := $(patsubst %.c,$(HOSTDIR)/obj/%.o,$(HAL_COMMON_SRCS))
HAL_COMMON_M4F_OBJS := $(patsubst %.c,$(M4FDIR)/obj/%.o,$(HAL_COMMON_SRCS))
HAL_LINUX_SRCS     := hal/linux/hal_can_socketcan.c hal/linux/hal_clock_linux.c hal/linux/hal_gyro_bus.c \
                      $(HAL_COMMON_SRCS)
HAL_BLANK_SRCS     := hal/blank/hal_can_blank.c hal/blank/hal_clock_blank.c hal/blank/hal_gyro_blank.c \
                      $(HAL_COMMON_SRCS)
HAL_LINUX_OBJS     := $(patsubst %.c,$(HOSTDIR)/obj/%.o,$(HAL_LINUX_SRCS))
HAL_BLANK_OBJS     := $(patsubst %.c,$(HOSTDIR)/obj/%.o,$(HAL_BLANK_SRCS))
HAL_BLANK_M4F_OBJS := $(patsubst %.c,$(M4FDIR)/obj/%.o,$(HAL_BLANK_SRCS))
