# Zephyr module manifest: lib/coneatt is the module root. In a west manifest, point a project at
# this folder (or add it with ZEPHYR_EXTRA_MODULES=<path>/lib/coneatt) and set CONFIG_CONEATT=y.
name: coneatt
build:
  cmake: zephyr
  kconfig: zephyr/Kconfig
