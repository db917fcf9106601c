# tests/e2e: `make sim` over CAN (project issue #5) and the end-to-end tests' guest scripts.
#
# `make sim` runs tools/sim_over_can: the in-process coneatt-sim run, then coneatt-fw, the gyro
# source (tools/inject --scenario -> coneatt-gyrosim) and the logger (tools/log) on one CAN FD
# vcan0 (tools/vcan-vm: on the host if its kernel has vcan, else in a throwaway QEMU guest),
# then tools/score and tools/plot. Writes build/sim/<SCENARIO>.log, .json, .png, .sim*.json and
# prints a summary with the in-process run of the same samples without correction beside it.
# Make variables:
#   SCENARIO=F2  CORRECTION= (none|paper|robust; empty: robust for F1-F9, the preset's own
#   otherwise, so SCENARIO=S20 is the paper's run with its correction)  RATE= (Hz; empty: the
#   scenario's)  DURATION= (s of simulated time; empty: 10 for F1-F9 (20 kHz over the emulated
#   bus), the scenario's own otherwise)  REALTIME=1 (pace the gyro frames at the sample rate;
#   default: as fast as the bus allows)  OUTPUT_RATE=100 (attitude frames/s, 0 = every update)
# The e2e tests themselves are pytest files tests/py/test_e2e_*.py (run by `make test`); their
# guest-side scripts live here (tests/e2e/*_guest.py).

SCENARIO    ?= F2
CORRECTION  ?=
RATE        ?=
DURATION    ?= $(if $(filter F1 F2 F3 F4 F5 F6 F7 F8 F9,$(SCENARIO)),10)
REALTIME    ?=
OUTPUT_RATE ?= 100
SIM_CAN_PY  := $(if $(wildcard $(PYTHON)),$(PYTHON),python3)

.PHONY: sim-can
SIM_DEPS += sim-can
# The values are checked by tools/sim_over_can before any run starts (and REALTIME here), so a
# bad one costs seconds, not a guest boot. build/sim is make's own output: --force replaces the
# previous results, only once the new run has succeeded.
sim-can: $(CONEATT_FW) $(CONEATT_GYROSIM) $(CONEATT_SIM)   ## make sim: SCENARIO over CAN (vcan), scored and plotted
	$(if $(filter-out 0 1 yes no true false,$(REALTIME)),$(error REALTIME=$(REALTIME): give 1/yes/true or 0/no/false))
	$(SIM_CAN_PY) tools/sim_over_can --scenario '$(SCENARIO)' \
	    $(if $(strip $(CORRECTION)),--correction '$(CORRECTION)') \
	    $(if $(strip $(RATE)),--rate-hz '$(RATE)') \
	    $(if $(strip $(DURATION)),--duration-s '$(DURATION)') \
	    --output-rate '$(OUTPUT_RATE)' --out $(BUILD)/sim --force \
	    $(if $(filter 1 yes true,$(REALTIME)),--realtime)
