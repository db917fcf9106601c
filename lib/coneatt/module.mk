# lib/coneatt: the float32 library (host and Cortex-M4F) and its float64 twin (host only).
CONEATT_INC        := $(INC_LIB_CONEATT)
CONEATT_SRCS_F32   := lib/coneatt/src/coneatt_f32.c lib/coneatt/src/coneatt_common.c
CONEATT_SRCS_F64   := lib/coneatt/src/coneatt_f64.c

# (include paths: mk/layers.mk) Host builds have the float64 twin.
HOST_CPPFLAGS      += -DCONEATT_ENABLE_F64

# Host objects: f32 + f64 twin. Target objects: f32 only.
CONEATT_HOST_OBJS  := $(patsubst %.c,$(HOSTDIR)/obj/%.o,$(CONEATT_SRCS_F32) $(CONEATT_SRCS_F64))
CONEATT_M4F_OBJS   := $(patsubst %.c,$(M4FDIR)/obj/%.o,$(CONEATT_SRCS_F32))
CONEATT_HOST_LIB   := $(HOSTDIR)/lib/libconeatt.a
CONEATT_M4F_LIB    := $(M4FDIR)/lib/libconeatt.a

$(CONEATT_HOST_LIB): $(CONEATT_HOST_OBJS)
	@mkdir -p $(@D)
	rm -f $@ && ar rcs $@ $^
$(CONEATT_M4F_LIB): $(CONEATT_M4F_OBJS)
	@mkdir -p $(@D)
	rm -f $@ && $(ARM_PREFIX)ar rcs $@ $^

HOST_BINS += $(CONEATT_HOST_LIB)

# The library calls no libm function whose errno it reads: without errno, sqrt is one instruction
# (vsqrt.f32) with no error branch. Every build of the library objects uses CONEATT_CFLAGS.
CONEATT_CFLAGS     := -fno-math-errno
$(CONEATT_HOST_OBJS): HOST_ALL_CFLAGS += $(CONEATT_CFLAGS)
$(CONEATT_M4F_OBJS): M4F_ALL_CFLAGS += $(CONEATT_CFLAGS)
$(CONEATT_HOST_OBJS) $(CONEATT_M4F_OBJS): lib/coneatt/module.mk

# Unity tests of the library (sources in tests/unit; the bodies of the bad-input and branch-coverage
# tests are written once for both twins in tests/reliability/coneatt_*_twin.inc)
UNIT_TESTS += test_coneatt test_coneatt_coverage test_coneatt_robust test_coneatt_correction
test_coneatt_OBJS          := $(CONEATT_HOST_OBJS)
test_coneatt_correction_OBJS := $(CONEATT_HOST_OBJS)
test_coneatt_coverage_OBJS := $(CONEATT_HOST_OBJS)
test_coneatt_robust_OBJS   := $(CONEATT_HOST_OBJS)
test_coneatt_coverage_CPPFLAGS := -Itests/reliability
test_coneatt_robust_CPPFLAGS   := -Itests/reliability

# Unity test of the own float32 math primitives (coneatt_math.inc, compiled into the test itself)
UNIT_TESTS += test_coneatt_math
test_coneatt_math_CPPFLAGS := -Ilib/coneatt/src

.PHONY: math-exhaustive
math-exhaustive: $(TESTBINDIR)/test_coneatt_math  ## the own math primitives' errors over every float (about a minute)
	CONEATT_MATH_EXHAUSTIVE=1 $(TESTBINDIR)/test_coneatt_math

# ---- the fixed-point twin _q31 (integer only) ---------------------------------------------------
# coneatt_q31.c, coneatt_q31_eq.c and coneatt_q31_prim.c are the twin (host and every Cortex-M
# build: update & checks, the equations, the primitives); coneatt_q31_si.c, the SI conversions, is
# host only (it uses double). All are part of the host library and CONEATT_HOST_OBJS.
CONEATT_SRCS_Q31    := lib/coneatt/src/coneatt_q31.c lib/coneatt/src/coneatt_q31_eq.c \
                       lib/coneatt/src/coneatt_q31_prim.c
CONEATT_SRCS_Q31_SI := lib/coneatt/src/coneatt_q31_si.c
CONEATT_Q31_HOST_OBJS := $(patsubst %.c,$(HOSTDIR)/obj/%.o,$(CONEATT_SRCS_Q31) $(CONEATT_SRCS_Q31_SI))
CONEATT_HOST_OBJS   += $(CONEATT_Q31_HOST_OBJS)
$(CONEATT_HOST_LIB): $(CONEATT_Q31_HOST_OBJS)

UNIT_TESTS += test_coneatt_prefilter test_coneatt_prefilter_rest
test_coneatt_prefilter_OBJS := $(CONEATT_HOST_OBJS)
test_coneatt_prefilter_rest_OBJS := $(CONEATT_HOST_OBJS)
# the pre-processing's branches nothing else takes (both twins; body in coneatt_prefilter_branches_twin.inc)
UNIT_TESTS += test_coneatt_prefilter_branches
test_coneatt_prefilter_branches_OBJS := $(CONEATT_HOST_OBJS)
# the update's angle arithmetic on large steps (both twins; body in coneatt_angles_twin.inc)
UNIT_TESTS += test_coneatt_angles
test_coneatt_angles_OBJS := $(CONEATT_HOST_OBJS)
include lib/coneatt/dist.mk

# Unity test of the edges of the settings' ranges (written for mutants tools/mutate found
# surviving; docs/MUTATION.md)
UNIT_TESTS += test_coneatt_limits
test_coneatt_limits_OBJS := $(CONEATT_HOST_OBJS)

# Unity tests of the robust correction (gate, rollback, fallback, bad input)
UNIT_TESTS += test_coneatt_robustmode
test_coneatt_robustmode_OBJS := $(CONEATT_HOST_OBJS)
