# tests/consumer: a consumer project of lib/coneatt (not part of the library). Its reference build
# is made here with the project's own rules; tests/py/test_consumer.py builds the same main.c with
# CMake (host and Cortex-M4F), pkg-config and find_package and compares each run with this one.
CONSUMER_REF := $(HOSTDIR)/consumer/consumer_ref
$(CONSUMER_REF): $(HOSTDIR)/obj/tests/consumer/main.o $(CONEATT_CAN_OBJS) $(CONEATT_HOST_LIB)
	@mkdir -p $(@D)
	$(HOST_CC) -o $@ $^ $(HOST_LDLIBS)
HOST_BINS += $(CONSUMER_REF)

# The q31 consumer (tests/consumer/main_q31.c): its host reference, integer-only, so the Cortex-M0+
# run must be bit-identical to it.
CONSUMER_Q31_REF := $(HOSTDIR)/consumer/consumer_q31_ref
# (no libm: the tree's link flags less -lm, so a sanitized tree, make check, links its runtimes)
$(CONSUMER_Q31_REF): $(HOSTDIR)/obj/tests/consumer/main_q31.o \
        $(patsubst %.c,$(HOSTDIR)/obj/%.o,$(CONEATT_SRCS_Q31))
	@mkdir -p $(@D)
	$(HOST_CC) -o $@ $^ $(filter-out -lm,$(HOST_LDLIBS))
HOST_BINS += $(CONSUMER_Q31_REF)
