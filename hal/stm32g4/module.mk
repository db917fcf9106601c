# hal/stm32g4: register-level port for the STM32G474RE (Cortex-M4F, 170 MHz, FDCAN): its objects,
# its linker script hal/stm32g4/stm32g474re.ld, its startup code (not the mps2-an386 board
# support) and its link flags. The flight image that uses them, build/m4f/coneatt-fw.elf, is linked
# by firmware/module.mk (with firmware/main_stm32g4.c), which also runs `make stm32g4-check`
# (hal/stm32g4/check_image.sh).
STM32G4_DIR      := hal/stm32g4
STM32G4_SRCS     := $(STM32G4_DIR)/stm32g4_startup.c $(STM32G4_DIR)/stm32g4_timeout.c \
                    $(STM32G4_DIR)/stm32g4_clock.c $(STM32G4_DIR)/stm32g4_spi.c \
                    $(STM32G4_DIR)/bmi088_gyro.c $(STM32G4_DIR)/hal_clock_stm32g4.c \
                    $(STM32G4_DIR)/stm32g4_fdcan_timing.c $(STM32G4_DIR)/hal_can_stm32g4.c \
                    $(STM32G4_DIR)/hal_gyro_stm32g4.c \
                    $(HAL_COMMON_SRCS)
STM32G4_OBJS     := $(patsubst %.c,$(M4FDIR)/obj/%.o,$(STM32G4_SRCS))
STM32G4_LDSCRIPT := $(STM32G4_DIR)/stm32g474re.ld

# Own link line: no semihosting syscalls, no rdimon/nosys, no `-u _printf_float` (it would pull
# in malloc); newlib-nano only for memcpy/memset and libm. Linker warnings are errors.
STM32G4_LDFLAGS  := $(M4F_ARCH) --specs=nano.specs -nostartfiles -Wl,--gc-sections \
                    -Wl,--fatal-warnings -Wl,--print-memory-usage
STM32G4_LDLIBS   := -lm -lc -lgcc

# Unity test of the pure bit-timing/DLC part on the host
UNIT_TESTS += test_stm32g4_fdcan_timing
test_stm32g4_fdcan_timing_OBJS     := $(HOSTDIR)/obj/$(STM32G4_DIR)/stm32g4_fdcan_timing.o
test_stm32g4_fdcan_timing_CPPFLAGS := -I$(STM32G4_DIR)
