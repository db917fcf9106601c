"""The parts of tools/vcan-vm: common (pins, cache, log), image (--setup), guest (the run)."""
