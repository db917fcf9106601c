# hal/mps2_an386: board support for QEMU mps2-an386 (Cortex-M4F): startup, newlib syscalls over
# semihosting, linker script. A fragment links an image for this board with
#     $(eval $(call M4F_ELF_template,build/m4f/<name>.elf,<objects>))
# (mk/rules.mk), which adds these objects and the linker script.
MPS2_AN386_SRCS     := hal/mps2_an386/startup.c hal/mps2_an386/syscalls.c hal/mps2_an386/semihost.c
MPS2_AN386_OBJS     := $(patsubst %.c,$(M4FDIR)/obj/%.o,$(MPS2_AN386_SRCS))
MPS2_AN386_LDSCRIPT := hal/mps2_an386/mps2_an386.ld
# (its include folder: mk/layers.mk)
