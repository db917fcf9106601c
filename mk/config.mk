# Toolchains and flags shared by every module fragment (included by the top-level Makefile).

BUILD    := build
HOSTDIR  := $(BUILD)/host
M4FDIR   := $(BUILD)/m4f

# ---- host ----
HOST_CC      ?= cc
# -Wconversion and -Wshadow are on: float32 code must not silently promote or truncate.
# -Wdouble-promotion catches float->double promotion, which is slow on single-precision FPUs.
WARN_FLAGS   := -Wall -Wextra -Werror -pedantic -Wshadow -Wconversion -Wdouble-promotion \
                -Wstrict-prototypes -Wmissing-prototypes
STD_FLAGS    := -std=c99 -ffp-contract=off
HOST_CFLAGS  ?= -O2 -g
HOST_ALL_CFLAGS = $(STD_FLAGS) $(WARN_FLAGS) $(HOST_CFLAGS) -MMD -MP
# Mbed TLS (AES-128-CMAC of the authenticated commands, firmware/app_auth.c): Debian's
# libmbedtls-dev on the host (tools/deps.sh pins it); the target builds its source (mk/mbedtls.mk).
MBEDTLS_HOST_LDLIBS := -lmbedcrypto
HOST_LDLIBS  := -lm $(MBEDTLS_HOST_LDLIBS)

# ---- Cortex-M4F (arm-none-eabi, hard float) ----
ARM_PREFIX   ?= arm-none-eabi-
ARM_CC       := $(ARM_PREFIX)gcc
ARM_AR       := $(ARM_PREFIX)ar
ARM_SIZE     := $(ARM_PREFIX)size
ARM_OBJCOPY  := $(ARM_PREFIX)objcopy
M4F_ARCH     := -mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard
M4F_CFLAGS   ?= -O2 -g -ffunction-sections -fdata-sections
M4F_ALL_CFLAGS = $(STD_FLAGS) $(WARN_FLAGS) $(M4F_ARCH) $(M4F_CFLAGS) -MMD -MP
# Linking (see M4F_ELF_template in mk/rules.mk): newlib-nano with our own startup code and
# semihosting syscalls (hal/mps2_an386), so no crt0 (-nostartfiles) and no rdimon/nosys specs.
# -u _printf_float: nano's printf formats %g/%f only when asked to.
M4F_LDFLAGS  ?= $(M4F_ARCH) --specs=nano.specs -nostartfiles -Wl,--gc-sections -u _printf_float
M4F_LDLIBS   ?= -lm -lc -lgcc

# ---- QEMU (Cortex-M4F board model) ----
QEMU_ARM         ?= qemu-system-arm
QEMU_M4F_MACHINE := mps2-an386
QEMU_M4F_FLAGS   := -M $(QEMU_M4F_MACHINE) -nographic -semihosting-config enable=on,target=native
QEMU_TIMEOUT_S   ?= 120

# ---- Unity / CMock (Debian trixie package `cmock`, installed by tools/deps.sh) ----
CMOCK_DIR    ?= /usr/share/cmock
UNITY_DIR    ?= $(CMOCK_DIR)/vendor/unity
RUBY         ?= ruby

# Python: the project venv made by tools/deps.sh
VENV         := .venv
PYTHON       := $(VENV)/bin/python
