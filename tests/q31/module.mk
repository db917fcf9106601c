# tests/q31: the fixed-point twin _q31 — its Unity test (with host_sim's stream for S1–S20), the
# nm check of the Cortex-M objects (`make q31-check`), the exhaustive primitive checks
# (`make q31-exhaustive`), and the target test on QEMU microbit (M0) and mps2-an385 (M3).

UNIT_TESTS += test_coneatt_q31
test_coneatt_q31_OBJS := $(CONEATT_HOST_OBJS) $(SIM_LIB_OBJS)
test_coneatt_q31_CPPFLAGS := -Ihost_sim
# bit-exact checks of the twin's integer helpers (the Armv6-M product form among them), expected
# values from 128-bit integers; sees the private header coneatt_q31_internal.h
UNIT_TESTS += test_coneatt_q31_exact
test_coneatt_q31_exact_OBJS := $(CONEATT_HOST_OBJS)
test_coneatt_q31_exact_CPPFLAGS := -Ilib/coneatt/src

# ---- the twin's objects per core, and the nm check ------------------------------------------------
# Optimisation per core: -Os on the Cortex-M0 (smaller *and* fewer instructions per step there:
# -O2's inlined 16-bit products spill registers), -O2 on the M3/M4F. Q31_OPT / Q31_M0_OPT /
# Q31_DIR give the other Pareto points in their own folder (e.g. make q31-bench Q31_OPT=-Os
# Q31_M0_OPT=-O2 Q31_DIR=build/q31-alt).
Q31_OPT       ?= -O2
Q31_M0_OPT    ?= -Os
Q31_DIR       ?= $(BUILD)/q31
Q31_M0_ARCH   := -mcpu=cortex-m0 -mthumb -mfloat-abi=soft $(Q31_M0_OPT)
Q31_M3_ARCH   := -mcpu=cortex-m3 -mthumb -mfloat-abi=soft
Q31_M4F_ARCH  := $(M4F_ARCH)
Q31_CFLAGS    := $(STD_FLAGS) $(WARN_FLAGS) $(Q31_OPT) -g -ffunction-sections -fdata-sections -MMD -MP \
                 $(CONEATT_INC) -Itests/bench/boards

# $(call Q31_CORE_template,<core>,<arch flags>)
define Q31_CORE_template
$(Q31_DIR)/$(1)/obj/%.o: %.c tests/q31/module.mk mk/config.mk
	@mkdir -p $$(@D)
	$$(ARM_CC) $$(Q31_CFLAGS) $(2) -c $$< -o $$@
Q31_$(1)_LIB_OBJ := $$(patsubst %.c,$(Q31_DIR)/$(1)/obj/%.o,$$(CONEATT_SRCS_Q31))
endef
$(eval $(call Q31_CORE_template,m0,$(Q31_M0_ARCH)))
$(eval $(call Q31_CORE_template,m3,$(Q31_M3_ARCH)))
$(eval $(call Q31_CORE_template,m4f,$(Q31_M4F_ARCH)))
Q31_CORE_OBJS := $(Q31_m0_LIB_OBJ) $(Q31_m3_LIB_OBJ) $(Q31_m4f_LIB_OBJ)

# ---- the target test: host vs microbit (M0) vs mps2-an385 (M3), bit-identical ---------------------
Q31_TARGET_HOST := $(HOSTDIR)/q31/q31_target
Q31_TARGET_M0   := $(Q31_DIR)/m0/q31_target.elf
Q31_TARGET_M3   := $(Q31_DIR)/m3/q31_target.elf
$(HOSTDIR)/obj/tests/q31/q31_target.o: HOST_CPPFLAGS += -DQ31_TARGET_HOST
Q31_HOST_LIB_OBJS := $(patsubst %.c,$(HOSTDIR)/obj/%.o,$(CONEATT_SRCS_Q31))
$(Q31_TARGET_HOST): $(HOSTDIR)/obj/tests/q31/q31_target.o $(Q31_HOST_LIB_OBJS)
	@mkdir -p $(@D)
	$(HOST_CC) -o $@ $^
Q31_LINK = $(ARM_CC) $(1) --specs=nano.specs -nostartfiles -Wl,--gc-sections -T$(2) \
    -Wl,-Map=$(basename $@).map -o $@ $(filter %.o,$^) -lc -lgcc
$(Q31_TARGET_M0): $(Q31_DIR)/m0/obj/tests/q31/q31_target.o $(Q31_m0_LIB_OBJ) \
        $(Q31_DIR)/m0/obj/tests/q31/microbit_startup.o tests/q31/microbit.ld
	$(call Q31_LINK,$(Q31_M0_ARCH),tests/q31/microbit.ld)
$(Q31_TARGET_M3): $(Q31_DIR)/m3/obj/tests/q31/q31_target.o $(Q31_m3_LIB_OBJ) \
        $(Q31_DIR)/m3/obj/tests/bench/boards/mps2_bench_startup.o tests/bench/boards/mps2_bench.ld
	$(call Q31_LINK,$(Q31_M3_ARCH),tests/bench/boards/mps2_bench.ld)
# the same image for mps2-an386 (Cortex-M4F): the q31 twin beside the f32 twin's figures there
Q31_TARGET_M4F  := $(Q31_DIR)/m4f/q31_target.elf
$(Q31_TARGET_M4F): $(Q31_DIR)/m4f/obj/tests/q31/q31_target.o $(Q31_m4f_LIB_OBJ) \
        $(Q31_DIR)/m4f/obj/tests/bench/boards/mps2_bench_startup.o tests/bench/boards/mps2_bench.ld
	$(call Q31_LINK,$(Q31_M4F_ARCH),tests/bench/boards/mps2_bench.ld)

-include $(shell find $(Q31_DIR) -name '*.d' 2>/dev/null)

# ---- make targets ---------------------------------------------------------------------------------
Q31_PY := $(if $(wildcard $(PYTHON)),$(PYTHON),python3)
Q31_TEST_PREREQS := $(Q31_CORE_OBJS) $(Q31_TARGET_HOST) $(Q31_TARGET_M0) $(Q31_TARGET_M3) $(Q31_TARGET_M4F)

.PHONY: q31-check q31-target-test q31-exhaustive
q31-check: $(Q31_CORE_OBJS)                          ## the q31 twin's M0/M3/M4F objects: no soft-float, libm or FPU use (nm, objdump)
	@$(Q31_PY) tests/q31/q31_check.py --nm $(ARM_PREFIX)nm --objdump $(ARM_PREFIX)objdump $^

q31-target-test: $(Q31_TARGET_HOST) $(Q31_TARGET_M0) $(Q31_TARGET_M3) $(Q31_TARGET_M4F)   ## the q31 twin on QEMU microbit (M0), mps2-an385 (M3), mps2-an386 (M4F), bit-identical to the host
	@$(Q31_PY) tests/q31/compare.py --host $(Q31_TARGET_HOST) --m0 $(Q31_TARGET_M0) \
	    --m3 $(Q31_TARGET_M3) --m4f $(Q31_TARGET_M4F) --qemu $(QEMU_ARM) --timeout $(QEMU_TIMEOUT_S) \
	    --json $(Q31_DIR)/target.json

# `make bench` rows: the same run, written to build/bench/q31.json, plus the twin's code size per core
.PHONY: q31-bench
BENCH_DEPS += q31-bench
q31-bench: $(Q31_TARGET_HOST) $(Q31_TARGET_M0) $(Q31_TARGET_M3) $(Q31_TARGET_M4F) $(Q31_CORE_OBJS)
	@echo "== q31 twin (tests/q31): instructions per RK4 step counted by the images (QEMU -icount shift=0)"
	@$(Q31_PY) tests/q31/compare.py --host $(Q31_TARGET_HOST) --m0 $(Q31_TARGET_M0) \
	    --m3 $(Q31_TARGET_M3) --m4f $(Q31_TARGET_M4F) --qemu $(QEMU_ARM) --timeout $(QEMU_TIMEOUT_S) \
	    --json $(BUILD)/bench/q31.json
	@echo "== q31 twin: code + tables (text of the coneatt_q31*.o objects; M0 $(Q31_M0_OPT), M3/M4F $(Q31_OPT)) per core"
	@$(ARM_SIZE) $(Q31_CORE_OBJS)

Q31_EXHAUSTIVE := $(HOSTDIR)/q31/q31_exhaustive
$(Q31_EXHAUSTIVE): $(HOSTDIR)/obj/tests/q31/q31_exhaustive.o $(Q31_HOST_LIB_OBJS)
	@mkdir -p $(@D)
	$(HOST_CC) -o $@ $^ -lm
q31-exhaustive: $(Q31_EXHAUSTIVE)                   ## q31 sin/cos over all 2^32 angles, reciprocal over all 2^31 inputs (minutes)
	nice $(Q31_EXHAUSTIVE)

# ---- fuzz harness: Unity replay in make test (+ make check), libFuzzer in make q31-fuzz -------------
UNIT_TESTS += test_q31_fuzz
test_q31_fuzz_SRC      := tests/q31/test_q31_fuzz.c
test_q31_fuzz_OBJS     := $(HOSTDIR)/obj/tests/q31/fuzz_q31.o $(CONEATT_HOST_OBJS)
test_q31_fuzz_CPPFLAGS := -Itests/q31

Q31_FUZZ_DIR     := $(Q31_DIR)/fuzz
Q31_FUZZ_BIN     := $(Q31_FUZZ_DIR)/fuzz_q31
Q31_FUZZ_SECONDS ?= 60
Q31_FUZZ_CC      ?= clang
Q31_FUZZ_SAN     := -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
$(Q31_FUZZ_BIN): tests/q31/fuzz_q31.c tests/q31/fuzz_q31_entry.c $(CONEATT_SRCS_Q31) \
        lib/coneatt/src/coneatt_q31_internal.h \
        lib/coneatt/src/coneatt_common.c tests/q31/fuzz_q31.h lib/coneatt/include/coneatt_q31.h
	@mkdir -p $(@D)
	$(Q31_FUZZ_CC) $(STD_FLAGS) $(WARN_FLAGS) -O1 -g $(Q31_FUZZ_SAN) -fsanitize=fuzzer \
	    $(CONEATT_INC) -Itests/q31 -o $@ $(filter %.c,$^)
q31-fuzz: $(Q31_FUZZ_BIN)                          ## libFuzzer (ASan+UBSan) on the q31 twin for Q31_FUZZ_SECONDS (60) s; crashes in build/q31/fuzz/
	@mkdir -p $(Q31_FUZZ_DIR)/corpus
	cd $(Q31_FUZZ_DIR) && ./fuzz_q31 -max_total_time=$(Q31_FUZZ_SECONDS) -max_len=4096 corpus

# ---- `make paper` column: S1-S20 and F1 with the three twins (tests/q31/q31_paper.py) -------------
.PHONY: q31-paper
PAPER_DEPS += q31-paper
q31-paper: $(CONEATT_SIM)                          ## S1-S20 + F1 with coneatt-sim --precision f32/f64/q31 side by side
	@$(Q31_PY) tests/q31/q31_paper.py --sim $(CONEATT_SIM) --out $(BUILD)/paper/q31
