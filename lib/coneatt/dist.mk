# `make install PREFIX=DIR` (default /usr/local): the host library for consumers — headers,
# static archives, pkg-config files and the CMake package config (find_package(coneatt)) — under
# DIR only (tools/install-coneatt writes every file atomically and lists what it wrote).
# Cross builds: consumers compile the sources with lib/coneatt/CMakeLists.txt and the toolchain
# file lib/coneatt/cmake/arm-none-eabi.cmake instead.
PREFIX ?= /usr/local
# (this fragment is read before lib/coneatt_can/module.mk: the archive's name is spelt out here)
INSTALL_LIBS    := coneatt=$(CONEATT_HOST_LIB) coneatt_can=$(HOSTDIR)/lib/libconeatt_can.a
# the frame codec's headers need the HAL's frame type: hal_can.h goes along
INSTALL_HEADERS := lib/coneatt/include lib/coneatt_can/include
INSTALL_EXTRA_HEADERS := hal/include/hal_can.h

.PHONY: install
install: $(CONEATT_HOST_LIB) $(HOSTDIR)/lib/libconeatt_can.a                      ## install headers, static libs, coneatt.pc, CMake config under PREFIX
	tools/install-coneatt --prefix "$(PREFIX)" --lib $(INSTALL_LIBS) --headers $(INSTALL_HEADERS) --header-files $(INSTALL_EXTRA_HEADERS)

# The library's source lists, for the consumer tests (the CMake, Zephyr and PlatformIO files must
# name the same sources).
.PHONY: coneatt-sources
coneatt-sources:
	@echo "f32: $(CONEATT_SRCS_F32)"
	@echo "f64: $(CONEATT_SRCS_F64)"
	@echo "q31: $(CONEATT_SRCS_Q31) $(CONEATT_SRCS_Q31_SI)"
	@echo "can: $(CONEATT_CAN_SRCS)"

# `make docs`: the API reference with Doxygen (Debian's 1.9.4, pinned by tools/deps.sh); warnings
# are errors (lib/coneatt/Doxyfile). Output: build/docs/html/index.html.
CONEATT_VERSION_TEXT = $(shell sed -n 's/^\#define CONEATT_VERSION_\(MAJOR\|MINOR\|PATCH\) \([0-9]*\)$$/\2/p' \
                         lib/coneatt/include/coneatt_version.h | paste -sd.)
.PHONY: docs
docs:                                               ## API reference (Doxygen, warnings are errors) -> build/docs/html
	@$(DEPS_QUICK)
	@mkdir -p $(BUILD)/docs
	@( cat lib/coneatt/Doxyfile; echo "PROJECT_NUMBER = $(CONEATT_VERSION_TEXT)" ) | doxygen - \
	    || { echo "make docs: doxygen reported warnings (see above): document every public declaration" >&2; exit 1; }
	@echo "make docs: build/docs/html/index.html (coneatt $(CONEATT_VERSION_TEXT))"
