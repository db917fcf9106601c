# lib/coneatt_can: the coneatt CAN frame codec (include/protocol.h, src/protocol.c), AUTOSAR E2E
# Profile 5 (include/e2e_p05.h, src/e2e_p05.c) and the DBC that describes every frame
# (coneatt.dbc; tools/coneatt.dbc is a link to it). Pure C99, no I/O; it depends on
# hal/include/hal_can.h (the frame type) and nothing else (include set: mk/layers.mk).
# Used by the firmware, the host ports (hal/linux/hal_gyro_bus.c), the host programs and tests.
CONEATT_CAN_SRCS     := lib/coneatt_can/src/protocol.c lib/coneatt_can/src/protocol_telemetry.c \
                        lib/coneatt_can/src/protocol_command.c lib/coneatt_can/src/protocol_classic.c \
                        lib/coneatt_can/src/protocol_units.c lib/coneatt_can/src/protocol_robust.c \
                        lib/coneatt_can/src/e2e_p05.c
CONEATT_CAN_OBJS     := $(patsubst %.c,$(HOSTDIR)/obj/%.o,$(CONEATT_CAN_SRCS))
CONEATT_CAN_M4F_OBJS := $(patsubst %.c,$(M4FDIR)/obj/%.o,$(CONEATT_CAN_SRCS))
CONEATT_CAN_DBC      := lib/coneatt_can/coneatt.dbc
# the host archive, for `make install` (lib/coneatt/dist.mk) and consumers
CONEATT_CAN_HOST_LIB := $(HOSTDIR)/lib/libconeatt_can.a
$(CONEATT_CAN_HOST_LIB): $(CONEATT_CAN_OBJS)
	@mkdir -p $(@D)
	rm -f $@ && ar rcs $@ $^

# Unity tests (sources in tests/unit)
UNIT_TESTS += test_protocol test_protocol_e2e test_protocol_edges
test_protocol_OBJS     := $(CONEATT_CAN_OBJS)
test_protocol_edges_OBJS := $(CONEATT_CAN_OBJS)
test_protocol_e2e_OBJS := $(HOSTDIR)/obj/lib/coneatt_can/src/e2e_p05.o
