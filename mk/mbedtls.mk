# mk/mbedtls.mk — Mbed TLS's AES-128 + CMAC cross-built for Cortex-M4F, for the authenticated
# commands (firmware/app_auth.c). The source is Debian's source package of the same version as the
# host's libmbedtls-dev (tools/deps.sh fetches it with apt-get source and checks its SHA-256 into
# build/deps/mbedtls/); the configuration firmware/mbedtls/coneatt_mbedtls_config.h enables AES,
# cipher, CMAC and the static-pool allocator only. Third-party code: compiled without our warning
# set (as Unity and CMock are).
MBEDTLS_SRC_DIR      := $(BUILD)/deps/mbedtls/mbedtls-2.28.3
MBEDTLS_CONFIG       := firmware/mbedtls/coneatt_mbedtls_config.h
MBEDTLS_M4F_DIR      := $(M4FDIR)/mbedtls
MBEDTLS_LIB_NAMES    := aes cipher cipher_wrap cmac platform platform_util memory_buffer_alloc
MBEDTLS_M4F_OBJS     := $(patsubst %,$(MBEDTLS_M4F_DIR)/%.o,$(MBEDTLS_LIB_NAMES))
MBEDTLS_M4F_CPPFLAGS := -I$(MBEDTLS_SRC_DIR)/include -Ifirmware/mbedtls \
                        -DMBEDTLS_CONFIG_FILE='"coneatt_mbedtls_config.h"'

$(MBEDTLS_SRC_DIR)/library/%.c:
	@echo "mbedtls: $@ is missing: run tools/deps.sh (it fetches Debian's mbedtls source)" >&2
	@exit 1

$(MBEDTLS_M4F_DIR)/%.o: $(MBEDTLS_SRC_DIR)/library/%.c $(MBEDTLS_CONFIG) mk/mbedtls.mk \
                        $(M4F_FLAGS_FILE)
	@mkdir -p $(@D)
	$(ARM_CC) -std=c99 $(M4F_ARCH) $(M4F_CFLAGS) $(MBEDTLS_M4F_CPPFLAGS) -c $< -o $@

# the firmware's user of it sees its headers and configuration
$(M4FDIR)/obj/firmware/app_auth.o: M4F_CPPFLAGS += $(MBEDTLS_M4F_CPPFLAGS)
$(M4FDIR)/obj/firmware/app_auth.o: $(MBEDTLS_CONFIG) | $(MBEDTLS_SRC_DIR)/library/cmac.c
