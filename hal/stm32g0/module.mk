# hal/stm32g0: start-up of the STM32G0B1RE (Cortex-M0+, 64 MHz max, no FPU, FDCAN1/2): vector
# table, Reset_Handler, SysTick (stm32g0_startup.c), its linker script stm32g0b1re.ld and its
# compile/link flags. The image that uses them, build/m0p/coneatt-fw-g0.elf, is linked by
# firmware/module.mk with firmware/main_stm32g0.c and the q31 twin, and checked by
# `make stm32g0-check` (hal/stm32g0/check_image.sh). No gyro or FDCAN driver yet (README).
STM32G0_DIR      := hal/stm32g0
M0PDIR           := $(BUILD)/m0p
STM32G0_ARCH     := -mcpu=cortex-m0plus -mthumb -mfloat-abi=soft
STM32G0_CFLAGS   := $(STD_FLAGS) $(WARN_FLAGS) $(STM32G0_ARCH) -O2 -g -ffunction-sections \
                    -fdata-sections -MMD -MP
# the q31 library objects of the image at -Os: on Armv6-M smaller and faster than -O2 (make q31-bench)
STM32G0_LIB_OPT  := -Os
STM32G0_SRCS     := $(STM32G0_DIR)/stm32g0_startup.c
STM32G0_OBJS     := $(patsubst %.c,$(M0PDIR)/obj/%.o,$(STM32G0_SRCS))
STM32G0_LDSCRIPT := $(STM32G0_DIR)/stm32g0b1re.ld
# no semihosting, no syscalls, newlib-nano only for memcpy/memset; linker warnings are errors
STM32G0_LDFLAGS  := $(STM32G0_ARCH) --specs=nano.specs -nostartfiles -Wl,--gc-sections \
                    -Wl,--fatal-warnings
STM32G0_LDLIBS   := -lc -lgcc

$(M0PDIR)/obj/hal/stm32g0/%.o: hal/stm32g0/%.c $(STM32G0_DIR)/module.mk
	@mkdir -p $(@D)
	$(ARM_CC) $(STM32G0_CFLAGS) -I$(STM32G0_DIR) -c $< -o $@
