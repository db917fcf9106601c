# coneatt — top-level Makefile (GNU make >= 4.2). Every output goes under build/ (and the Python
# venv under .venv/). `make help` lists the targets.
#
# Conventions for module fragments (lib/*/module.mk, hal/module.mk, hal/*/module.mk,
# firmware/module.mk, host_sim/module.mk, host_sim/*/module.mk, tests/module.mk, tests/*/module.mk,
# tools/*/module.mk, included in that order: a fragment may use what the fragments of the layers
# below define).
# Each fragment builds what its folder is (an image is linked by the fragment of its main) and
# registers the tests of its folder. Include paths are per layer (mk/layers.mk), not per fragment.
#   HOST_BINS  += <host outputs>           built by `make all`
#   M4F_ELFS   += <build/m4f/....elf>      built by `make firmware`, sized by `make size`;
#                                          link with $(eval $(call M4F_ELF_template,<elf>,<objs>))
#   UNIT_TESTS += test_x (+ test_x_OBJS/_MOCKS/_CPPFLAGS, see mk/rules.mk): run by `make test`
#   TEST_DEPS  += <target>                 also built before `make test` runs (e.g. the Python package)
#   SIM_DEPS   += <target>  /  PAPER_DEPS += <target>  /  BENCH_DEPS += <target>
#       `make sim`, `make paper` and `make bench` first run the fast dependency check
#       (tools/deps.sh --quick), then build every target listed in their variable. A fragment gives
#       each listed target its own recipe, usually a phony one, e.g.
#           .PHONY: sim-hostsim
#           SIM_DEPS += sim-hostsim
#           sim-hostsim: $(HOSTSIM_BIN) ; $(PYTHON) host_sim/run.py ...
#       With nothing registered the three targets say so and succeed.
# `make test`: tools/deps.sh --quick, then one (parallel-safe) sub-make builds the host build, the
# unit tests, the M4F library and images, the target test (host + mps2-an386 builds) and the runner
# self-check, then tests/run_tests.sh runs them all and prints the closing line `N passed, N failed`.
.DEFAULT_GOAL := all
SHELL := /bin/bash
MAKEFLAGS += --no-builtin-rules
.SUFFIXES:
.DELETE_ON_ERROR:

include mk/config.mk
include mk/layers.mk
include mk/rules.mk
include mk/mbedtls.mk

# Module fragments add to these lists.
HOST_BINS     :=
M4F_ELFS      :=
FW_EXTRA_ELFS :=
UNIT_TESTS    :=
SIM_DEPS      :=
PAPER_DEPS    :=
BENCH_DEPS    :=
TEST_DEPS     :=

include $(sort $(wildcard lib/*/module.mk)) $(wildcard hal/module.mk) \
        $(sort $(wildcard hal/*/module.mk)) $(wildcard firmware/module.mk) \
        $(wildcard host_sim/module.mk) $(sort $(wildcard host_sim/*/module.mk)) \
        $(wildcard tests/module.mk) \
        $(sort $(wildcard tests/*/module.mk)) $(sort $(wildcard tools/*/module.mk))

$(foreach t,$(UNIT_TESTS),$(eval $(call UNIT_TEST_template,$(t))))
UNIT_TEST_BINS := $(addprefix $(TESTBINDIR)/,$(UNIT_TESTS))

# ---- flags files (see mk/rules.mk): rewritten only when the compile command line changes --------
HOST_FLAGS_TEXT = $(HOST_CC) $(HOST_ALL_CFLAGS) $(HOST_CPPFLAGS) | $(TEST_EXT_CFLAGS) $(TEST_CPPFLAGS) \
                  | $(HOST_LDLIBS) | $(LAYERS_FLAGS_TEXT)
M4F_FLAGS_TEXT  = $(ARM_CC) $(M4F_ALL_CFLAGS) $(M4F_CPPFLAGS) | $(M4F_LDFLAGS) $(M4F_LDLIBS) \
                  | $(LAYERS_FLAGS_TEXT)
ifneq ($(filter-out clean help deps,$(or $(MAKECMDGOALS),all)),)
ifneq ($(file <$(HOST_FLAGS_FILE)),$(strip $(HOST_FLAGS_TEXT)))
$(shell mkdir -p $(dir $(HOST_FLAGS_FILE)))$(file >$(HOST_FLAGS_FILE),$(strip $(HOST_FLAGS_TEXT)))
endif
ifneq ($(file <$(M4F_FLAGS_FILE)),$(strip $(M4F_FLAGS_TEXT)))
$(shell mkdir -p $(dir $(M4F_FLAGS_FILE)))$(file >$(M4F_FLAGS_FILE),$(strip $(M4F_FLAGS_TEXT)))
endif
endif
# Recreated if removed while make runs (e.g. `make clean all`).
$(HOST_FLAGS_FILE):
	$(shell mkdir -p $(@D))$(file >$@,$(strip $(HOST_FLAGS_TEXT)))
$(M4F_FLAGS_FILE):
	$(shell mkdir -p $(@D))$(file >$@,$(strip $(M4F_FLAGS_TEXT)))

# What the runner gets from the fragments (tests/module.mk defines the target-test and self-check).
TEST_BUILD_PREREQS := $(HOST_BINS) $(UNIT_TEST_BINS) $(CONEATT_M4F_LIB) $(M4F_ELFS) \
                      $(TARGET_TEST_HOST) $(TARGET_TEST_ELF) $(SELFCHECK_BINS) $(SELFCHECK_TARGET_ELF) \
                      $(Q31_TEST_PREREQS) $(TEST_DEPS)
RUN_TESTS_ENV := PYTHON=$(PYTHON) QEMU_M4F_CMD="$(QEMU_ARM) $(QEMU_M4F_FLAGS)" \
                 QEMU_TIMEOUT_S=$(QEMU_TIMEOUT_S) TEST_WORKDIR=$(BUILD)/test
RUN_TESTS_ARGS := --pytest tests/py \
                  --target $(TARGET_TEST_HOST) $(TARGET_TEST_ELF) \
                  --selfcheck $(SELFCHECK_DIR) $(SELFCHECK_TARGET_ELF) \
                  $(UNIT_TEST_BINS)
DEPS_QUICK := tools/deps.sh --quick
# `make test` builds with -k and runs the tests even when part of the build failed: the runner then
# counts the build as one failure (and every missing test binary as another), so the closing
# `N passed, N failed` line still comes, with a non-zero exit.
TEST_BUILD_FAILED := $(BUILD)/test/build-failed

.PHONY: format format-check all help deps test sim paper bench firmware size target-test clean unit-tests \
        _test-build _firmware-build _target-test-build _sim _paper _bench

all: $(HOST_BINS)                                   ## host build: library (f32 + f64 twin), simulators, tools; build/compile_commands.json
	$(CCDB_WRITE)

unit-tests: $(UNIT_TEST_BINS)                       ## build every Unity test binary (no run)

test:                                               ## deps check, build everything, run unit tests + pytest + target test + runner self-check
	@$(DEPS_QUICK)
	@mkdir -p $(BUILD)/test && rm -f $(TEST_BUILD_FAILED)
	+@$(MAKE) --no-print-directory -k _test-build || touch $(TEST_BUILD_FAILED)
	@$(RUN_TESTS_ENV) tests/run_tests.sh --build-failed-marker $(TEST_BUILD_FAILED) $(RUN_TESTS_ARGS)
_test-build: $(TEST_BUILD_PREREQS)
	$(CCDB_WRITE)

target-test:                                        ## lib/coneatt on mps2-an386 under QEMU vs the same source on the host; the q31 twin on microbit (M0) and mps2-an385 (M3)
	@$(DEPS_QUICK)
	+@$(MAKE) --no-print-directory _target-test-build
	@$(PYTHON) tests/target/compare.py --host $(TARGET_TEST_HOST) --elf $(TARGET_TEST_ELF) \
	    --qemu-cmd "$(QEMU_ARM) $(QEMU_M4F_FLAGS)" --timeout $(QEMU_TIMEOUT_S)
	@$(PYTHON) tests/target/compare.py --host $(AUTH_TARGET_HOST) --elf $(AUTH_TARGET_ELF) \
	    --qemu-cmd "$(QEMU_ARM) $(QEMU_M4F_FLAGS)" --timeout $(QEMU_TIMEOUT_S)
	+@$(MAKE) --no-print-directory q31-target-test
_target-test-build: $(TARGET_TEST_HOST) $(TARGET_TEST_ELF) $(AUTH_TARGET_HOST) $(AUTH_TARGET_ELF) ; @:

firmware:                                           ## Cortex-M4F build: library + every image in M4F_ELFS (+ the Cortex-M0+ q31 image), with sizes
	@$(DEPS_QUICK)
	+@$(MAKE) --no-print-directory _firmware-build
	@$(ARM_SIZE) -t $(CONEATT_M4F_LIB) $(M4F_ELFS) $(FW_EXTRA_ELFS)
_firmware-build: $(CONEATT_M4F_LIB) $(M4F_ELFS) $(FW_EXTRA_ELFS)
	$(CCDB_WRITE)

size: _firmware-build                               ## arm-none-eabi-size of the M4F library objects and ELF images
	@echo "== M4F library objects ($(CONEATT_M4F_LIB))"
	@$(ARM_SIZE) -t $(CONEATT_M4F_OBJS)
	@echo "== M4F images"
	@$(if $(strip $(M4F_ELFS) $(wildcard $(TARGET_TEST_ELF))),$(ARM_SIZE) $(M4F_ELFS) $(wildcard $(TARGET_TEST_ELF)),echo "(none built: M4F_ELFS is empty)")

sim:                                                ## simulations registered by fragments in SIM_DEPS
	@$(DEPS_QUICK)
	+@$(MAKE) --no-print-directory _sim
_sim: $(SIM_DEPS)
	@$(if $(strip $(SIM_DEPS)),:,echo "make sim: nothing registered in SIM_DEPS yet")

paper:                                              ## paper figures/tables registered by fragments in PAPER_DEPS
	@$(DEPS_QUICK)
	+@$(MAKE) --no-print-directory _paper
_paper: $(PAPER_DEPS)
	@$(if $(strip $(PAPER_DEPS)),:,echo "make paper: nothing registered in PAPER_DEPS yet")

bench:                                              ## benchmarks registered by fragments in BENCH_DEPS
	@$(DEPS_QUICK)
	+@$(MAKE) --no-print-directory _bench
_bench: $(BENCH_DEPS)
	@$(if $(strip $(BENCH_DEPS)),:,echo "make bench: nothing registered in BENCH_DEPS yet")

# The C sources follow .clang-format (clang-format 14, Debian's clang-format, installed by deps.sh).
FORMAT_FILES = git ls-files -z '*.c' '*.h' '*.inc'
format:                                             ## reformat every tracked C source in place with .clang-format
	@$(FORMAT_FILES) | xargs -0 clang-format -i --style=file

format-check:                                       ## fail (listing the files) if a tracked C source differs from .clang-format
	@$(FORMAT_FILES) | xargs -0 clang-format --dry-run -Werror --style=file

deps:                                               ## install what is missing: apt packages, Unity+CMock, .venv, vcan VM
	tools/deps.sh

help:                                               ## this list
	@grep -hE '^[a-z][a-zA-Z0-9_-]*:.*## ' $(MAKEFILE_LIST) | sed -E 's/:.*## /\t/' | sort | \
	    awk -F'\t' '{printf "  make %-14s %s\n", $$1, $$2}'

clean:                                              ## remove build/ (keeps .venv)
	rm -rf $(BUILD)

-include $(shell find $(HOSTDIR) $(M4FDIR) -name '*.d' 2>/dev/null)
