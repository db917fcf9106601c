# tests/bench: `make bench` — figures, never pass/fail on timing (project issue #6).
#
# Registers `bench-run` in BENCH_DEPS (the top-level `bench` target builds every BENCH_DEPS entry
# after tools/deps.sh --quick). bench-run builds
#   host:  build/bench/host/coneatt-bench-host      wall clock + callgrind instruction counts
#          build/bench/host/coneatt-bench-accuracy  f32 vs f64, 300 rev/s, baseline roll error
#   M4F:   build/bench/m4f/coneatt-bench.elf        mps2-an386, hal/mps2_an386 board support
#          build/bench/m4f/footprint-{lib,empty}.elf
#   M7:    build/bench/m7/coneatt-bench.elf         mps2-an500, tests/bench/boards
#   M3:    build/bench/m3/coneatt-bench.elf         mps2-an385, tests/bench/boards
# and runs tests/bench/run_bench.py, which prints the table and writes build/bench/bench.json.
# Only a failure to build or to run something fails the target; slow machines never do.

BENCH_DIR       := $(BUILD)/bench
BENCH_PY        := $(if $(wildcard $(PYTHON)),$(PYTHON),python3)
BENCH_INC       := -Itests/bench -Itests/bench/boards
BENCH_COMMON    := tests/bench/bench_input.c tests/bench/bench_loops.c tests/bench/baseline_quat.c

# ---- host ----------------------------------------------------------------------------------------
BENCH_HOST_BIN  := $(BENCH_DIR)/host/coneatt-bench-host
BENCH_ACC_BIN   := $(BENCH_DIR)/host/coneatt-bench-accuracy
BENCH_HOST_OBJS := $(patsubst %.c,$(HOSTDIR)/obj/%.o,tests/bench/bench_host.c $(BENCH_COMMON))
BENCH_ACC_OBJS  := $(patsubst %.c,$(HOSTDIR)/obj/%.o,tests/bench/bench_accuracy.c \
                     tests/bench/bench_input.c tests/bench/baseline_quat.c)

# The accuracy driver reads the paper's scenarios and the gyro stream from host_sim when that module
# is in the tree (same samples as coneatt-sim); otherwise it uses its own eq. (2) stream.
ifneq ($(and $(SIM_LIB_OBJS),$(wildcard host_sim/scenario.h)),)
BENCH_ACC_SIM_OBJS := $(SIM_LIB_OBJS)
BENCH_ACC_DEFS     := -DBENCH_HAVE_HOSTSIM -Ihost_sim
else
BENCH_ACC_SIM_OBJS :=
BENCH_ACC_DEFS     :=
endif

$(sort $(BENCH_HOST_OBJS) $(BENCH_ACC_OBJS)): HOST_CPPFLAGS += $(BENCH_INC)
$(HOSTDIR)/obj/tests/bench/bench_accuracy.o: HOST_CPPFLAGS += $(BENCH_ACC_DEFS)
$(sort $(BENCH_HOST_OBJS) $(BENCH_ACC_OBJS)): tests/bench/module.mk

$(BENCH_HOST_BIN): $(BENCH_HOST_OBJS) $(CONEATT_HOST_OBJS)
	@mkdir -p $(@D)
	$(HOST_CC) -o $@ $^ $(HOST_LDLIBS)
$(BENCH_ACC_BIN): $(BENCH_ACC_OBJS) $(BENCH_ACC_SIM_OBJS) $(CONEATT_HOST_OBJS)
	@mkdir -p $(@D)
	$(HOST_CC) -o $@ $^ $(HOST_LDLIBS)

# ---- Cortex-M4F (mps2-an386): the project's board support and link helper -----------------------
BENCH_M4F_ELF      := $(BENCH_DIR)/m4f/coneatt-bench.elf
BENCH_M4F_FP_LIB   := $(BENCH_DIR)/m4f/footprint-lib.elf
BENCH_M4F_FP_EMPTY := $(BENCH_DIR)/m4f/footprint-empty.elf
BENCH_M4F_OBJS     := $(patsubst %.c,$(M4FDIR)/obj/%.o,tests/bench/bench_target.c $(BENCH_COMMON) \
                        tests/bench/boards/an386_console.c)
BENCH_M4F_FP_OBJS  := $(patsubst %.c,$(M4FDIR)/obj/%.o,tests/bench/footprint_lib.c \
                        tests/bench/footprint_empty.c)

$(sort $(BENCH_M4F_OBJS) $(BENCH_M4F_FP_OBJS)): M4F_CPPFLAGS += $(BENCH_INC) -DBENCH_MACHINE=\"mps2-an386\"
$(BENCH_M4F_OBJS) $(BENCH_M4F_FP_OBJS): tests/bench/module.mk

$(eval $(call M4F_ELF_template,$(BENCH_M4F_ELF),$(BENCH_M4F_OBJS) $(CONEATT_M4F_OBJS)))
$(eval $(call M4F_ELF_template,$(BENCH_M4F_FP_LIB),$(M4FDIR)/obj/tests/bench/footprint_lib.o \
    $(CONEATT_M4F_OBJS)))
$(eval $(call M4F_ELF_template,$(BENCH_M4F_FP_EMPTY),$(M4FDIR)/obj/tests/bench/footprint_empty.o))

# ---- Cortex-M7 (mps2-an500) and Cortex-M3 (mps2-an385): tests/bench/boards ----------------------
# The library, the bench sources and the board files compiled per core into build/bench/<core>/obj.
BENCH_M7_ARCH := -mcpu=cortex-m7 -mthumb -mfpu=fpv5-d16 -mfloat-abi=hard
BENCH_M3_ARCH := -mcpu=cortex-m3 -mthumb -mfloat-abi=soft
BENCH_BOARD_LD := tests/bench/boards/mps2_bench.ld
BENCH_TGT_SRCS := tests/bench/bench_target.c $(BENCH_COMMON) tests/bench/boards/mps2_bench_startup.c \
                  $(CONEATT_SRCS_F32)
BENCH_FP_SRCS  := tests/bench/footprint_lib.c tests/bench/footprint_empty.c

# $(call BENCH_CORE_template,<core>,<arch flags>,<machine>)
define BENCH_CORE_template
BENCH_$(1)_OBJS := $$(patsubst %.c,$(BENCH_DIR)/$(1)/obj/%.o,$$(BENCH_TGT_SRCS))
BENCH_$(1)_ELF  := $(BENCH_DIR)/$(1)/coneatt-bench.elf
BENCH_$(1)_FP_LIB   := $(BENCH_DIR)/$(1)/footprint-lib.elf
BENCH_$(1)_FP_EMPTY := $(BENCH_DIR)/$(1)/footprint-empty.elf
BENCH_$(1)_LIB_OBJS := $$(patsubst %.c,$(BENCH_DIR)/$(1)/obj/%.o,$$(CONEATT_SRCS_F32))
BENCH_$(1)_START    := $(BENCH_DIR)/$(1)/obj/tests/bench/boards/mps2_bench_startup.o

$(BENCH_DIR)/$(1)/obj/%.o: %.c tests/bench/module.mk mk/config.mk
	@mkdir -p $$(@D)
	$$(ARM_CC) $$(STD_FLAGS) $$(WARN_FLAGS) $(2) $$(M4F_CFLAGS) -MMD -MP $$(CONEATT_INC) \
	    $$(BENCH_INC) -DBENCH_MACHINE=\"$(3)\" -c $$< -o $$@

$$(BENCH_$(1)_LIB_OBJS): M4F_CFLAGS += $$(CONEATT_CFLAGS)

# newlib-nano's libc and libm for the core; no syscalls are needed (no stdio, no heap).
BENCH_$(1)_LINK = $$(ARM_CC) $(2) --specs=nano.specs -nostartfiles -Wl,--gc-sections \
    -T$$(BENCH_BOARD_LD) -Wl,-Map=$$(basename $$@).map -o $$@ $$(filter %.o,$$^) -lm -lc -lgcc

$$(BENCH_$(1)_ELF): $$(BENCH_$(1)_OBJS) $$(BENCH_BOARD_LD)
	$$(BENCH_$(1)_LINK)
$$(BENCH_$(1)_FP_LIB): $(BENCH_DIR)/$(1)/obj/tests/bench/footprint_lib.o $$(BENCH_$(1)_LIB_OBJS) \
        $$(BENCH_$(1)_START) $$(BENCH_BOARD_LD)
	$$(BENCH_$(1)_LINK)
$$(BENCH_$(1)_FP_EMPTY): $(BENCH_DIR)/$(1)/obj/tests/bench/footprint_empty.o $$(BENCH_$(1)_START) \
        $$(BENCH_BOARD_LD)
	$$(BENCH_$(1)_LINK)
endef
$(eval $(call BENCH_CORE_template,m7,$(BENCH_M7_ARCH),mps2-an500))
$(eval $(call BENCH_CORE_template,m3,$(BENCH_M3_ARCH),mps2-an385))

-include $(shell find $(BENCH_DIR) -name '*.d' 2>/dev/null)

# ---- the run ------------------------------------------------------------------------------------
BENCH_BUILT := $(BENCH_HOST_BIN) $(BENCH_ACC_BIN) $(BENCH_M4F_ELF) $(BENCH_M4F_FP_LIB) \
               $(BENCH_M4F_FP_EMPTY) $(BENCH_m7_ELF) $(BENCH_m3_ELF) $(BENCH_m7_FP_LIB) \
               $(BENCH_m7_FP_EMPTY) $(BENCH_m3_FP_LIB) $(BENCH_m3_FP_EMPTY) $(CONEATT_M4F_LIB)

# Optional inputs: the firmware images (sized), coneatt-sim (accuracy cross-check), coneatt-fw and
# coneatt-gyrosim (end to end over vcan). They belong to other modules: built here on a best-effort
# basis (a leading '-': a failure there leaves the figure "not built"/"not measured" and does not
# fail the benchmark).
BENCH_OPTIONAL := $(strip $(M4F_ELFS) $(CONEATT_SIM) $(CONEATT_FW) $(CONEATT_GYROSIM))

.PHONY: bench-run bench-build
BENCH_DEPS += bench-run
bench-build: $(BENCH_BUILT)                          ## build every benchmark binary and image (no run)
bench-run: $(BENCH_BUILT)
	$(if $(BENCH_OPTIONAL),-$(MAKE) --no-print-directory $(BENCH_OPTIONAL))
	$(BENCH_PY) tests/bench/run_bench.py --build $(BUILD) --out $(BENCH_DIR) \
	    --qemu $(QEMU_ARM) --timeout $(QEMU_TIMEOUT_S) --arm-prefix $(ARM_PREFIX) \
	    --m4f-lib-objs "$(CONEATT_M4F_OBJS)" --m4f-elfs "$(M4F_ELFS)"
