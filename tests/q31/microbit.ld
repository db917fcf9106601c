/*
 * microbit.ld — q31 test images for QEMU `microbit` (nRF51822, Cortex-M0): 256 KiB flash at
 * 0x00000000 (the core reads the initial SP and the reset vector from address 0), 16 KiB RAM at
 * 0x20000000. No heap. The stack grows down from the top of RAM.
 */
MEMORY
{
    FLASH (rx) : ORIGIN = 0x00000000, LENGTH = 256K
    RAM (rwx)  : ORIGIN = 0x20000000, LENGTH = 16K
}

ENTRY(Q31ResetHandler)
Q31_STACK_SIZE = 0x1000;

SECTIONS
{
    .vectors 0x00000000 :
    {
        KEEP(*(.q31_vectors))
    } > FLASH
    ASSERT(ADDR(.vectors) == 0, "the vector table must sit at the reset address 0")

    .text :
    {
        *(.text .text.*)
        *(.rodata .rodata.*)
        . = ALIGN(4);
    } > FLASH

    .ARM.exidx : { *(.ARM.exidx* .gnu.linkonce.armexidx.*) } > FLASH

    .data :
    {
        . = ALIGN(4);
        __q31_data_start = .;
        *(.data .data.*)
        . = ALIGN(4);
        __q31_data_end = .;
    } > RAM AT > FLASH
    __q31_data_load = LOADADDR(.data);

    .bss (NOLOAD) :
    {
        . = ALIGN(4);
        __q31_bss_start = .;
        *(.bss .bss.*)
        *(COMMON)
        . = ALIGN(4);
        __q31_bss_end = .;
    } > RAM

    __q31_stack_top = ORIGIN(RAM) + LENGTH(RAM);
    ASSERT(__q31_bss_end + Q31_STACK_SIZE <= __q31_stack_top, "RAM overflow")
}
