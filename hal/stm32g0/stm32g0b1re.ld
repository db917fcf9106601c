/*
 * stm32g0b1re.ld — linker script of the STM32G0B1RE image (build/m0p/coneatt-fw-g0.elf).
 *
 * Memory (RM0444 §2.2 memory map; STM32G0B1RE: 512 KB flash, 144 KB SRAM):
 *   FLASH  0x08000000  512 KB   vector table first (the core boots from it: main flash is
 *                               aliased at 0 with the default boot configuration; VTOR is set
 *                               to 0x08000000)
 *   SRAM   0x20000000  144 KB   .data, .bss, .noinit, then free, then the main stack at the top
 *
 * Stack: STACK_SIZE = 4 KB of main stack growing down from the top of SRAM, 0x20024000 (one q31
 * update needs under 1 KB on a Cortex-M0, `make q31-bench`). The link fails if .data + .bss +
 * .noinit leave less than that.
 * Heap: none. No `end` symbol and no _sbrk are provided, so any use of malloc (or of stdio,
 * which allocates) fails the link.
 */
MEMORY
{
    FLASH (rx)  : ORIGIN = 0x08000000, LENGTH = 512K
    SRAM  (rwx) : ORIGIN = 0x20000000, LENGTH = 144K
}

ENTRY(Reset_Handler)
STACK_SIZE = 0x1000;

SECTIONS
{
    .isr_vector 0x08000000 :
    {
        KEEP(*(.isr_vector))
    } > FLASH
    ASSERT(ADDR(.isr_vector) == 0x08000000, "the vector table must be at the start of flash")
    ASSERT(SIZEOF(.isr_vector) == 4 * (16 + 32), "vector table: 16 core + 32 STM32G0B1 vectors")

    .text :
    {
        . = ALIGN(4);
        *(.text .text.*)
        *(.rodata .rodata.*)
        . = ALIGN(4);
    } > FLASH

    .ARM.exidx :
    {
        *(.ARM.exidx* .gnu.linkonce.armexidx.*)
    } > FLASH

    .data :
    {
        . = ALIGN(4);
        __data_start = .;
        *(.data .data.*)
        . = ALIGN(4);
        __data_end = .;
    } > SRAM AT > FLASH
    __data_load = LOADADDR(.data);

    .bss (NOLOAD) :
    {
        . = ALIGN(4);
        __bss_start = .;
        *(.bss .bss.*)
        *(COMMON)
        . = ALIGN(4);
        __bss_end = .;
    } > SRAM

    .noinit (NOLOAD) :
    {
        . = ALIGN(4);
        *(.noinit .noinit.*)
        . = ALIGN(8);
        __noinit_end = .;
    } > SRAM

    __stack_top = ORIGIN(SRAM) + LENGTH(SRAM);
    __stack_limit = __stack_top - STACK_SIZE;
    ASSERT(__noinit_end <= __stack_limit,
           "SRAM overflow: .data + .bss + .noinit leave less than STACK_SIZE for the stack")
    ASSERT(__stack_top == 0x20024000, "initial SP must be the top of SRAM")

    .ARM.attributes 0 : { KEEP(*(.ARM.attributes)) }
}
