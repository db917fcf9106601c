# host_sim/programs: the host-only programs that run the firmware or its frame codec on Linux:
#   build/host/coneatt-fw         the firmware on the Linux HAL (SocketCAN): main_linux.c
#   build/host/coneatt-frametool  frame encode/decode over stdin (DBC cross-checks in tests/py)
# and status_text.c (text for HAL and protocol status codes, for the programs' messages; also
# used by coneatt-gyrosim, host_sim/module.mk). They sit on top: they may use every layer.
HOST_PROG_DIR      := host_sim/programs
STATUS_TEXT_OBJ    := $(HOSTDIR)/obj/$(HOST_PROG_DIR)/status_text.o
CONEATT_FW         := $(HOSTDIR)/coneatt-fw
CONEATT_FRAMETOOL  := $(HOSTDIR)/coneatt-frametool

# The authenticated commands' key, provisioned at build time: this host build uses the committed
# TEST key (tests/keys/README.md); tools/auth-key-c turns the key file into a C definition.
AUTH_HOST_KEY_FILE ?= tests/keys/auth_test.key
AUTH_KEY_HOST_C    := $(HOSTDIR)/gen/auth_key.c
AUTH_KEY_HOST_OBJ  := $(HOSTDIR)/gen/auth_key.o
$(AUTH_KEY_HOST_C): $(AUTH_HOST_KEY_FILE) tools/auth-key-c
	@tools/auth-key-c $< $@
$(AUTH_KEY_HOST_OBJ): $(AUTH_KEY_HOST_C) firmware/auth_key.h firmware/app_auth.h $(HOST_FLAGS_FILE)
	$(HOST_CC) $(HOST_ALL_CFLAGS) $(HOST_CPPFLAGS) $(INC_FIRMWARE) -c $< -o $@

$(CONEATT_FW): $(HOSTDIR)/obj/$(HOST_PROG_DIR)/main_linux.o $(FW_APP_OBJS) $(STATUS_TEXT_OBJ) \
               $(HAL_LINUX_OBJS) $(AUTH_KEY_HOST_OBJ) $(CONEATT_HOST_LIB)
	@mkdir -p $(@D)
	$(HOST_CC) -o $@ $(filter %.o %.a,$^) $(HOST_LDLIBS)

$(CONEATT_FRAMETOOL): $(HOSTDIR)/obj/$(HOST_PROG_DIR)/frametool_main.o $(CONEATT_CAN_OBJS)
	@mkdir -p $(@D)
	$(HOST_CC) -o $@ $(filter %.o %.a,$^) $(HOST_LDLIBS)

HOST_BINS += $(CONEATT_FW) $(CONEATT_FRAMETOOL)
