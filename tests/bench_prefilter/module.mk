# tests/bench_prefilter: `make bench` rows for the measurement pre-processing (coneatt_prefilter.h):
# M4F instructions per ConeattPrefilterUpdate_f32 on QEMU mps2-an386 under -icount shift=0 (the
# method of tests/bench, see bench_prefilter_target.c) and the state sizes.
PFBENCH_ELF := $(BUILD)/bench/m4f/prefilter-bench.elf
PFBENCH_OBJ := $(M4FDIR)/obj/tests/bench_prefilter/bench_prefilter_target.o
$(eval $(call M4F_ELF_template,$(PFBENCH_ELF),$(PFBENCH_OBJ) $(CONEATT_M4F_LIB)))

.PHONY: bench-prefilter
BENCH_DEPS += bench-prefilter
bench-prefilter: $(PFBENCH_ELF)                      ## make bench rows: prefilter M4F instructions per sample
	@echo "== prefilter (coneatt_prefilter.h), mps2-an386 Cortex-M4F, qemu -icount shift=0"
	@timeout $(QEMU_TIMEOUT_S) $(QEMU_ARM) $(QEMU_M4F_FLAGS) -icount shift=0 -kernel $(PFBENCH_ELF) \
	    | tee $(BUILD)/bench/prefilter.txt | grep -q '^PREFILTER ok' \
	    && cat $(BUILD)/bench/prefilter.txt \
	    || { cat $(BUILD)/bench/prefilter.txt; echo "bench-prefilter: the image failed" >&2; exit 1; }
