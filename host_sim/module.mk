# host_sim: the host simulator coneatt-sim (truth motion, gyro model, scenario presets, run loop),
# the gyro source coneatt-gyrosim (the same truth and gyro model, as frames on SocketCAN), their
# unit tests, the paper reproduction (`make paper`) and the flight envelope (`make envelope`).
# The other host programs: host_sim/programs.
SIM_LIB_SRCS  := host_sim/rng.c host_sim/attitude.c host_sim/truth.c host_sim/gyro_model.c \
                 host_sim/presets.c host_sim/sim_config.c host_sim/flags.c host_sim/stream.c \
                 host_sim/run.c
SIM_LIB_OBJS  := $(patsubst %.c,$(HOSTDIR)/obj/%.o,$(SIM_LIB_SRCS))
SIM_MAIN_OBJ  := $(HOSTDIR)/obj/host_sim/sim_main.o $(HOSTDIR)/obj/host_sim/sim_output.o
CONEATT_SIM   := $(HOSTDIR)/coneatt-sim

CONEATT_GYROSIM := $(HOSTDIR)/coneatt-gyrosim

HOST_BINS += $(CONEATT_SIM) $(CONEATT_GYROSIM)

$(CONEATT_SIM): $(SIM_MAIN_OBJ) $(SIM_LIB_OBJS) $(CONEATT_HOST_LIB)
	@mkdir -p $(@D)
	$(HOST_CC) -o $@ $(SIM_MAIN_OBJ) $(SIM_LIB_OBJS) $(CONEATT_HOST_LIB) $(HOST_LDLIBS)

# coneatt-gyrosim: host_sim's truth + gyro model, frames by lib/coneatt_can, SocketCAN by hal/linux;
# status_text.o is host_sim/programs' (that fragment is read after this one: named here by path).
$(CONEATT_GYROSIM): $(HOSTDIR)/obj/host_sim/gyrosim_main.o $(HOSTDIR)/obj/host_sim/gyrosim_stream.o \
                    $(SIM_LIB_OBJS) $(CONEATT_CAN_OBJS) \
                    $(HOSTDIR)/obj/host_sim/programs/status_text.o \
                    $(HOSTDIR)/obj/hal/linux/hal_can_socketcan.o \
                    $(HOSTDIR)/obj/hal/linux/hal_clock_linux.o $(HAL_COMMON_OBJS) $(CONEATT_HOST_LIB)
	@mkdir -p $(@D)
	$(HOST_CC) -o $@ $(filter %.o %.a,$^) $(HOST_LDLIBS)

# Unity tests (tests/unit/test_*.c). rng needs nothing else; truth, gyro and scenario use the library.
UNIT_TESTS += test_rng test_truth test_gyro_model test_scenario test_attitude test_truth_check \
              test_scenario_envelope test_sim_status
test_rng_OBJS        := $(HOSTDIR)/obj/host_sim/rng.o
test_truth_OBJS      := $(HOSTDIR)/obj/host_sim/truth.o $(HOSTDIR)/obj/host_sim/attitude.o $(CONEATT_HOST_OBJS)
test_gyro_model_OBJS := $(HOSTDIR)/obj/host_sim/gyro_model.o $(HOSTDIR)/obj/host_sim/rng.o \
                        $(CONEATT_HOST_OBJS)
test_scenario_OBJS   := $(SIM_LIB_OBJS) $(CONEATT_HOST_OBJS)
test_attitude_OBJS   := $(HOSTDIR)/obj/host_sim/attitude.o $(CONEATT_HOST_OBJS)
test_truth_check_OBJS := $(SIM_LIB_OBJS) $(CONEATT_HOST_OBJS)
test_scenario_envelope_OBJS := $(SIM_LIB_OBJS) $(CONEATT_HOST_OBJS)
test_sim_status_OBJS := $(SIM_LIB_OBJS) $(CONEATT_HOST_OBJS)

# ---- paper reproduction: S1-S20 (+ S5K-S8K, Table 4 as a k-sweep), JSON + CSV per run, tables
# and figures by tools/paper_report.py (formatting and plotting only; the model is the C program).
PAPER_DIR       ?= $(BUILD)/paper
PAPER_PRECISION ?= f32
PAPER_READING   ?= fraction
PAPER_SCENARIOS := S1 S2 S3 S4 S5 S6 S7 S8 S9 S10 S11 S12 S13 S14 S15 S16 S17 S18 S19 S20 \
                   S5K S6K S7K S8K

.PHONY: paper-run
paper-run: $(CONEATT_SIM)                           ## run S1-S20 into build/paper/ (JSON, CSV)
	@mkdir -p $(PAPER_DIR)
	@set -e; for s in $(PAPER_SCENARIOS); do \
	    $(CONEATT_SIM) --scenario $$s --precision $(PAPER_PRECISION) \
	        --paper-reading $(PAPER_READING) \
	        --json $(PAPER_DIR)/$$s.json --csv $(PAPER_DIR)/$$s.csv --force yes >/dev/null; \
	done

.PHONY: paper-report sim-coneatt
PAPER_DEPS += paper-report
paper-report: paper-run                             ## paper Tables 2, 4, 6-8 (ours vs paper) + Figs 4-8 PNGs
	$(PYTHON) tools/paper_report.py $(PAPER_DIR)

# `make sim`: one run of S9 (uncorrected, k = 1e-3 at 1440 deg/s) as a smoke run.
sim-coneatt: $(CONEATT_SIM)
	@mkdir -p $(BUILD)/sim
	$(CONEATT_SIM) --scenario S9 --json $(BUILD)/sim/S9.json --csv $(BUILD)/sim/S9.csv --force yes

# ---- the flight envelope: F1-F9 x every correction mode (from coneatt-sim --help) x seeds 1-3,
# f32, two runs at a time; table on stdout, build/envelope/envelope.json and envelope.png.
ENVELOPE_DIR  ?= $(BUILD)/envelope
ENVELOPE_ARGS ?=

.PHONY: envelope
envelope: $(CONEATT_SIM)                            ## F1-F9 x correction modes x 3 seeds: table, JSON, PNG
	$(PYTHON) tools/envelope --sim $(CONEATT_SIM) --out $(ENVELOPE_DIR) $(ENVELOPE_ARGS)
