# firmware: the coneatt loop (app step function: gyro -> coneatt -> CAN, commands) and the images
# it is the main of:
#   build/m4f/coneatt-fw.elf        the flight image: firmware/main_stm32g4.c on hal/stm32g4
#                                   (+ .map, .hex); built and checked (`make stm32g4-check`), not run
#   build/host/coneatt-fw-blank     the firmware on hal/blank (link check / target-main template)
#   build/m4f/coneatt-fw-blank.elf  the same for Cortex-M4F (QEMU mps2-an386)
#   build/m0p/coneatt-fw-g0.elf     the FPU-less image: firmware/main_stm32g0.c on hal/stm32g0 with
#                                   the q31 twin (a minimal loop, see the file); `make stm32g0-check`
# The host programs (coneatt-fw on SocketCAN, the frame tool) are host_sim/programs/module.mk's.
# The frame codec is lib/coneatt_can. Include paths per layer: mk/layers.mk.
FW_APP_SRCS        := firmware/app.c firmware/app_publish.c firmware/app_commands.c \
                      firmware/app_auth.c firmware/sample_sequencer.c
FW_APP_OBJS        := $(patsubst %.c,$(HOSTDIR)/obj/%.o,$(FW_APP_SRCS)) $(CONEATT_CAN_OBJS)
FW_APP_M4F_OBJS    := $(patsubst %.c,$(M4FDIR)/obj/%.o,$(FW_APP_SRCS)) $(CONEATT_CAN_M4F_OBJS) \
                      $(MBEDTLS_M4F_OBJS)

CONEATT_FW_BLANK     := $(HOSTDIR)/coneatt-fw-blank
CONEATT_FW_BLANK_ELF := $(M4FDIR)/coneatt-fw-blank.elf

$(CONEATT_FW_BLANK): $(HOSTDIR)/obj/firmware/main_blank.o $(FW_APP_OBJS) $(HAL_BLANK_OBJS) \
                     $(CONEATT_HOST_LIB)
	@mkdir -p $(@D)
	$(HOST_CC) -o $@ $(filter %.o %.a,$^) $(HOST_LDLIBS)

HOST_BINS += $(CONEATT_FW_BLANK)

$(eval $(call M4F_ELF_template,$(CONEATT_FW_BLANK_ELF),$(M4FDIR)/obj/firmware/main_blank.o \
    $(FW_APP_M4F_OBJS) $(HAL_BLANK_M4F_OBJS) $(CONEATT_M4F_LIB)))
M4F_ELFS += $(CONEATT_FW_BLANK_ELF)

# ---- the flight image: STM32G474RE (hal/stm32g4/module.mk gives the port, its script and flags) --
STM32G4_ELF      := $(M4FDIR)/coneatt-fw.elf
STM32G4_MAIN_OBJ := $(M4FDIR)/obj/firmware/main_stm32g4.o
# the flight main configures its port: it sees that port's headers (same layer)
$(STM32G4_MAIN_OBJ): LAYER_INC = $(INC_FIRMWARE) -I$(STM32G4_DIR)

# The flight image's AuthCommand key, provisioned at build time: AUTH_KEY_FILE (32 hex digits on
# one line). Its default, build/keys/auth_flight.key, is generated from /dev/urandom by the first
# build (tools/auth-key-c --generate) and never committed: keep a copy for the ground station
# (`make clean` removes it; give AUTH_KEY_FILE for a real flight). No flight key is in the tree.
AUTH_KEY_FILE    ?= $(BUILD)/keys/auth_flight.key
AUTH_KEY_M4F_C   := $(M4FDIR)/gen/auth_key.c
AUTH_KEY_M4F_OBJ := $(M4FDIR)/gen/auth_key.o
$(BUILD)/keys/auth_flight.key:
	@tools/auth-key-c --generate $@
$(AUTH_KEY_M4F_C): $(AUTH_KEY_FILE) tools/auth-key-c
	@tools/auth-key-c $< $@
$(AUTH_KEY_M4F_OBJ): $(AUTH_KEY_M4F_C) firmware/auth_key.h firmware/app_auth.h $(M4F_FLAGS_FILE)
	$(ARM_CC) $(M4F_ALL_CFLAGS) $(INC_FIRMWARE) -c $< -o $@

$(STM32G4_ELF): $(STM32G4_OBJS) $(FW_APP_M4F_OBJS) $(STM32G4_MAIN_OBJ) $(CONEATT_M4F_OBJS) \
                $(AUTH_KEY_M4F_OBJ) \
                $(STM32G4_LDSCRIPT) $(STM32G4_DIR)/module.mk firmware/module.mk $(M4F_FLAGS_FILE)
	@mkdir -p $(@D)
	$(ARM_CC) $(STM32G4_LDFLAGS) -T$(STM32G4_LDSCRIPT) -Wl,-Map=$(basename $@).map \
	    -o $@ $(filter %.o,$^) $(STM32G4_LDLIBS)
	$(ARM_OBJCOPY) -O ihex $@ $(basename $@).hex

M4F_ELFS += $(STM32G4_ELF)

.PHONY: stm32g4-check
stm32g4-check: $(STM32G4_ELF)                       ## static checks of the STM32G474 image (not run: no board)
	@$(STM32G4_DIR)/check_image.sh $(STM32G4_ELF) $(ARM_PREFIX)

# ---- Unity tests: the sequence policy alone (no mocks), the app with the HAL mocked ------------
UNIT_TESTS += test_fw_sequencer test_fw_app test_fw_app_gaps test_fw_commands test_fw_edges \
              test_fw_robust test_fw_auth
test_fw_sequencer_OBJS := $(HOSTDIR)/obj/firmware/sample_sequencer.o
test_fw_auth_OBJS      := $(HOSTDIR)/obj/firmware/app_auth.o
test_fw_app_OBJS       := $(FW_APP_OBJS) $(CONEATT_HOST_OBJS)
test_fw_app_MOCKS      := hal_can hal_gyro
test_fw_app_gaps_OBJS  := $(FW_APP_OBJS) $(CONEATT_HOST_OBJS)
test_fw_app_gaps_MOCKS := hal_can hal_gyro
test_fw_commands_OBJS  := $(FW_APP_OBJS) $(CONEATT_HOST_OBJS)
test_fw_commands_MOCKS := hal_can hal_gyro
test_fw_edges_OBJS     := $(FW_APP_OBJS) $(CONEATT_HOST_OBJS)
test_fw_edges_MOCKS    := hal_can hal_gyro
test_fw_robust_OBJS    := $(FW_APP_OBJS) $(CONEATT_HOST_OBJS)
test_fw_robust_MOCKS   := hal_can hal_gyro

# ---- the FPU-less image: STM32G0B1RE (Cortex-M0+) with the q31 twin (hal/stm32g0/module.mk) -----
# A minimal application (firmware/main_stm32g0.c): app.c runs the float32 twin and there is no G0
# gyro/FDCAN port yet. Built by `make firmware` and `make test` (TEST_DEPS), checked by
# `make stm32g0-check` (also tests/py/test_stm32g0.py in `make test`).
STM32G0_ELF      := $(M0PDIR)/coneatt-fw-g0.elf
STM32G0_Q31_OBJS := $(patsubst %.c,$(M0PDIR)/obj/%.o,$(CONEATT_SRCS_Q31))
STM32G0_MAIN_OBJ := $(M0PDIR)/obj/firmware/main_stm32g0.o
$(M0PDIR)/obj/lib/coneatt/src/%.o: lib/coneatt/src/%.c $(STM32G0_DIR)/module.mk
	@mkdir -p $(@D)
	$(ARM_CC) $(STM32G0_CFLAGS) $(STM32G0_LIB_OPT) -Ilib/coneatt/include -c $< -o $@
$(STM32G0_MAIN_OBJ): firmware/main_stm32g0.c $(STM32G0_DIR)/module.mk
	@mkdir -p $(@D)
	$(ARM_CC) $(STM32G0_CFLAGS) -Ilib/coneatt/include -I$(STM32G0_DIR) -c $< -o $@
$(STM32G0_ELF): $(STM32G0_OBJS) $(STM32G0_MAIN_OBJ) $(STM32G0_Q31_OBJS) $(STM32G0_LDSCRIPT) \
                firmware/module.mk
	@mkdir -p $(@D)
	$(ARM_CC) $(STM32G0_LDFLAGS) -T$(STM32G0_LDSCRIPT) -Wl,-Map=$(basename $@).map \
	    -o $@ $(filter %.o,$^) $(STM32G0_LDLIBS)
	$(ARM_OBJCOPY) -O ihex $@ $(basename $@).hex
TEST_DEPS += $(STM32G0_ELF)
FW_EXTRA_ELFS += $(STM32G0_ELF)
-include $(shell find $(M0PDIR) -name '*.d' 2>/dev/null)

.PHONY: stm32g0-check
stm32g0-check: $(STM32G0_ELF)                       ## static checks of the STM32G0B1 (Cortex-M0+, q31) image: vectors, SP, Thumb, no float/libm, size
	@$(STM32G0_DIR)/check_image.sh $(STM32G0_ELF) $(ARM_PREFIX)
