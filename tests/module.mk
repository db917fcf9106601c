# tests/module.mk — the runner self-check and the Cortex-M4F target test (tests/run_tests.sh runs
# both as part of `make test`; `make target-test` runs the target test alone).

# ---- runner self-check: Unity binaries with known outcomes, built only into build/host/selfcheck/
SELFCHECK_DIR   := $(HOSTDIR)/selfcheck
SELFCHECK_TESTS := test_must_pass test_must_fail test_must_crash
$(foreach t,$(SELFCHECK_TESTS),$(eval \
    $(call UNITY_TEST_template,$(t),tests/selfcheck/$(t).c,$(SELFCHECK_DIR)/$(t))))
SELFCHECK_BINS  := $(addprefix $(SELFCHECK_DIR)/,$(SELFCHECK_TESTS))
# An mps2-an386 image that prints nothing: the target comparison must fail on it.
SELFCHECK_TARGET_ELF := $(M4FDIR)/selfcheck/target_silent.elf
$(eval $(call M4F_ELF_template,$(SELFCHECK_TARGET_ELF),$(M4FDIR)/obj/tests/selfcheck/target_silent.o))

# ---- target test: one source, built for the host and for mps2-an386 ----------------------------
TARGET_TEST_SRC  := tests/target/target_test.c
TARGET_TEST_HOST := $(HOSTDIR)/target/target_test
TARGET_TEST_ELF  := $(M4FDIR)/target/target_test.elf

$(TARGET_TEST_HOST): $(HOSTDIR)/obj/tests/target/target_test.o $(CONEATT_HOST_LIB)
	@mkdir -p $(@D)
	$(HOST_CC) -o $@ $^ $(HOST_LDLIBS)
$(eval $(call M4F_ELF_template,$(TARGET_TEST_ELF),$(M4FDIR)/obj/tests/target/target_test.o $(CONEATT_M4F_LIB)))

# ---- the authenticated commands' AES-128-CMAC (Mbed TLS) on the target: the same comparison --
AUTH_TARGET_HOST := $(HOSTDIR)/target/auth_target
AUTH_TARGET_ELF  := $(M4FDIR)/target/auth_target.elf
$(AUTH_TARGET_HOST): $(HOSTDIR)/obj/tests/target/auth_target.o $(HOSTDIR)/obj/firmware/app_auth.o
	@mkdir -p $(@D)
	$(HOST_CC) -o $@ $^ $(HOST_LDLIBS)
$(eval $(call M4F_ELF_template,$(AUTH_TARGET_ELF),$(M4FDIR)/obj/tests/target/auth_target.o \
    $(M4FDIR)/obj/firmware/app_auth.o $(MBEDTLS_M4F_OBJS)))

# ---- the layers (mk/layers.mk): tests/py/test_layers.py on build/compile_commands.json ----------
# (part of `make test` through tests/py; this target runs it alone, after a host + M4F build)
.PHONY: layers-check
layers-check: _firmware-build all                   ## prove no #include runs back up a layer (probe compiles on the real commands)
	@$(PYTHON) -m pytest -q tests/py/test_layers.py
