# tests/q31: the fixed-point twin _q31 — its Unity test (with host_sim's stream for S1–S20), the
# nm check of the Cortex-M objects (`make q31-check`), the exhaustive primitive checks
# (`make q31-exhaustive`), and the target test on QEMU microbit (M0) and mps2-an385 (M3).

UNIT_TESTS += test_coneatt_q31
test_coneatt_q31_OBJS := $(CONEATT_HOST_OBJS) $(SIM_LIB_OBJS)
test_coneatt_q31_CPPFLAGS := -Ihost_sim
