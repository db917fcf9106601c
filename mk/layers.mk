# mk/layers.mk — the layers of the tree as include paths (README, "Layers").
#
# Lowest first; an object is compiled with the include folders of its own layer and of the layers
# below it, nothing else, so an #include that runs back up does not compile
# (tests/py/test_layers.py proves it on the real compile commands of build/compile_commands.json):
#   lib/coneatt      the algorithm                         sees lib/coneatt/include
#   lib/coneatt_can  frame codec, E2E Profile 5, the DBC   sees its include/ + hal/include
#   hal/<port>       HAL ports (hal/include interfaces),   sees hal/include, lib/*, its own folder
#                    hal/common (the settings defaults)
#   firmware         the loop (flight and host mains)      sees the above + firmware
#   everything else  host programs (host_sim/, host_sim/programs/), tests, benches: all of it
# LAYER_INC is set per object folder with pattern-specific variables (the most specific pattern
# wins); the compile rules of mk/rules.mk (and the fuzz tree) put it on the command line.

INC_LIB_CONEATT := -Ilib/coneatt/include
INC_LIB_CAN     := -Ilib/coneatt_can/include -Ihal/include
INC_PORTS       := -Ihal/include -Ilib/coneatt/include -Ilib/coneatt_can/include
INC_FIRMWARE    := $(INC_PORTS) -Ifirmware
INC_TOP         := $(INC_FIRMWARE) -Ihal/linux -Ihost_sim -Ihost_sim/programs
# the Cortex-M4F test images (target test, benches, self-check) also see the QEMU board support
INC_TOP_M4F     := $(INC_TOP) -Ihal/mps2_an386

# $(call LAYER_INC_template,<object root>,<include set of the top layer>)
define LAYER_INC_template
$(1)/%.o: LAYER_INC = $(2)
$(1)/lib/coneatt/%.o: LAYER_INC = $$(INC_LIB_CONEATT)
$(1)/lib/coneatt_can/%.o: LAYER_INC = $$(INC_LIB_CAN)
$(1)/hal/%.o: LAYER_INC = $$(INC_PORTS)
$(1)/hal/linux/%.o: LAYER_INC = $$(INC_PORTS) -Ihal/linux
$(1)/hal/stm32g4/%.o: LAYER_INC = $$(INC_PORTS) -Ihal/stm32g4
$(1)/hal/mps2_an386/%.o: LAYER_INC = $$(INC_PORTS) -Ihal/mps2_an386
$(1)/firmware/%.o: LAYER_INC = $$(INC_FIRMWARE)
endef
$(eval $(call LAYER_INC_template,$(HOSTDIR)/obj,$$(INC_TOP)))
$(eval $(call LAYER_INC_template,$(M4FDIR)/obj,$$(INC_TOP_M4F)))

# Text of every include set, for the flags files (a change of layers rebuilds).
LAYERS_FLAGS_TEXT = $(INC_LIB_CONEATT) | $(INC_LIB_CAN) | $(INC_PORTS) | $(INC_FIRMWARE) | $(INC_TOP_M4F)

# ---- build/compile_commands.json ----------------------------------------------------------------
# Every compile rule records its command next to the object ($(call CCDB_RECORD,<command>) in the
# recipe writes <object>.ccj, one JSON entry); `make all`, `make firmware` and `make test` gather
# the entries of everything built so far into $(CCDB) (written atomically, temp + rename).
CCDB := $(BUILD)/compile_commands.json
ccdb_esc = $(subst ",\",$(subst \,\\,$(strip $(1))))
define CCDB_RECORD
$(shell mkdir -p $(@D))$(file >$(@:.o=.ccj),{"directory": "$(CURDIR)", "file": "$(call ccdb_esc,$<)", "output": "$(call ccdb_esc,$@)", "command": "$(call ccdb_esc,$(1))"},)
endef
CCDB_WRITE = @mkdir -p $(BUILD) && { echo '['; find $(BUILD) -name '*.ccj' -type f 2>/dev/null | \
    LC_ALL=C sort | xargs -r cat | sed '$$ s/,$$//'; echo ']'; } >$(CCDB).tmp.$$$$ && mv -f $(CCDB).tmp.$$$$ $(CCDB)
