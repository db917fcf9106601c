# tools/python: the coneatt Python package (cffi API-mode binding of lib/coneatt, host_sim's
# sample stream, replay and Monte Carlo helpers), installed into the project venv by `make python`.
# The package tree is copied to build/python/pkg and pip-installed from there (no build
# isolation, no index: cffi and setuptools come pinned from tools/requirements.txt), so every
# build output stays under build/. The C sources come from the make fragments:
PY_PKG_DIR      := tools/python
PY_BUILD_DIR    := $(BUILD)/python
PY_STAMP        := $(PY_BUILD_DIR)/installed.stamp
# every source of the host library (f32, f64, q31 and whatever joins them) and of host_sim's
# simulation library, named by their fragments
# + the firmware's sample sequencer (the gap policy the binding's loop drives: one source)
PY_C_SOURCES    := $(sort $(patsubst $(HOSTDIR)/obj/%.o,%.c,$(CONEATT_HOST_OBJS))) $(SIM_LIB_SRCS) \
                   firmware/sample_sequencer.c
# the library's own extra flags (e.g. -fno-math-errno), on every source of the extension
PY_C_FLAGS      := $(CONEATT_CFLAGS)
PY_C_INCLUDES   := lib/coneatt/include host_sim firmware
PY_PKG_FILES    := $(shell find $(PY_PKG_DIR) -type f \( -name '*.py' -o -name '*.c' -o -name '*.h' \
                     -o -name '*.inc' -o -name '*.toml' \) -not -path '*/__pycache__/*')
PY_C_DEPS       := $(PY_C_SOURCES) $(wildcard lib/coneatt/include/* lib/coneatt/src/* host_sim/*.h) \
                   firmware/sample_sequencer.h

TEST_DEPS += $(PY_STAMP)

.PHONY: python
python: $(PY_STAMP)                                 ## build + install the coneatt Python package (cffi binding) into .venv

$(PY_STAMP): $(PY_PKG_FILES) $(PY_C_DEPS) $(PY_PKG_DIR)/module.mk
	@$(DEPS_QUICK)
	@rm -rf $(PY_BUILD_DIR)/pkg && mkdir -p $(PY_BUILD_DIR)
	@cp -r $(PY_PKG_DIR) $(PY_BUILD_DIR)/pkg && rm -f $(PY_BUILD_DIR)/pkg/module.mk
	@mkdir -p $(PY_BUILD_DIR)/pkg/cdeps && \
	    cp -r --parents $(sort $(patsubst %/,%,$(dir $(PY_C_SOURCES))) $(PY_C_INCLUDES)) $(PY_BUILD_DIR)/pkg/cdeps/
	CONEATT_PY_SOURCES="$(PY_C_SOURCES)" CONEATT_PY_INCLUDES="$(PY_C_INCLUDES)" \
	    CONEATT_PY_CFLAGS="$(PY_C_FLAGS)" \
	    $(PYTHON) -m pip install -q --disable-pip-version-check --no-build-isolation --no-deps \
	    --no-index --force-reinstall $(PY_BUILD_DIR)/pkg
	@$(PYTHON) -c 'import coneatt, sys; sys.stdout.write("coneatt %s from %s\n" % (coneatt.__version__, coneatt.__file__))'
	@touch $@

# ---- benchmarks (make bench): binding overhead, campaign throughput 1 vs 2 workers ---------------
# BENCH_PY_NICE= (empty) measures un-niced: on a shared machine a niced campaign gets what the
# others leave (measure at a quiet moment, the load average is printed beside the figures)
BENCH_PY_NICE ?= nice
.PHONY: bench-python _bench-python-after
bench-python: $(PY_STAMP) $(CONEATT_SIM)            ## Python rows of make bench: binding overhead, Dask campaign scaling (BENCH_PY_NICE= un-niced)
	$(BENCH_PY_NICE) $(PYTHON) tools/python/bench_python.py --sim $(CONEATT_SIM) --out $(BUILD)/bench/python.json
# in `make bench`: after the other benchmarks, so the timings do not overlap
BENCH_DEPS += _bench-python-after
_bench-python-after: $(PY_STAMP) $(CONEATT_SIM) $(filter-out _bench-python-after,$(BENCH_DEPS))
	$(BENCH_PY_NICE) $(PYTHON) tools/python/bench_python.py --sim $(CONEATT_SIM) --out $(BUILD)/bench/python.json

# ---- make montecarlo: the default campaign -------------------------------------------------------
MC_SPEC ?= tools/campaigns/default.toml
MC_RUNS ?=
MC_OUT  ?= $(BUILD)/montecarlo/$(basename $(notdir $(MC_SPEC))).csv
.PHONY: montecarlo
montecarlo: $(PY_STAMP) $(CONEATT_SIM)              ## Monte Carlo campaign on Dask (MC_SPEC=, MC_RUNS=, MC_OUT=; resumes if interrupted)
	@mkdir -p $(dir $(MC_OUT))
	$(PYTHON) tools/montecarlo $(MC_SPEC) --output $(MC_OUT) --sim $(CONEATT_SIM) --force \
	    $(if $(MC_RUNS),--runs $(MC_RUNS)) $(MC_ARGS)
