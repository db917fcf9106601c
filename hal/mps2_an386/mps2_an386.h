/*
 * mps2_an386.h — board support for QEMU's `mps2-an386` (Arm MPS2 with the AN386 FPGA image:
 * Cortex-M4F, 25 MHz). Memory (checked against QEMU 7.2's `info mtree`):
 *   0x00000000..0x003FFFFF  ZBT SSRAM1, 4 MiB: vector table (reset address 0), code, constants
 *   0x20000000..0x203FFFFF  ZBT SSRAM2&3, 4 MiB: .data, .bss, heap, stack
 * Startup (startup.c): vector table at 0, Reset_Handler enables the FPU, copies .data, zeroes .bss,
 * runs the init arrays, calls main() and exits through semihosting with main's return value.
 */
#ifndef MPS2_AN386_H
#define MPS2_AN386_H

#include <stdint.h>

#include "hal_cortexm.h" /* the core exception handlers */

/* Exception entry points. Every handler except Reset_Handler is a weak alias of
 * Mps2DefaultHandler (which reports the exception number and exits with status 128 + number);
 * define a function of the same name to override one. */
void Reset_Handler(void) __attribute__((noreturn));
void Mps2DefaultHandler(void);

/* The application's entry point, called by Reset_Handler. */
int main(void);

/* Number of external interrupt lines QEMU models on this machine. */
#define MPS2_AN386_IRQ_COUNT 32u

/* System control registers used by the startup code and by firmware. */
#define MPS2_SCB_VTOR  (*(volatile uint32_t *)0xE000ED08u)
#define MPS2_SCB_CPACR (*(volatile uint32_t *)0xE000ED88u)

/* SysTick (counts down at the core clock; under `qemu -icount shift=N` it advances with executed
 * instructions). */
#define MPS2_SYST_CSR      (*(volatile uint32_t *)0xE000E010u)
#define MPS2_SYST_RVR      (*(volatile uint32_t *)0xE000E014u)
#define MPS2_SYST_CVR      (*(volatile uint32_t *)0xE000E018u)
#define MPS2_CORE_CLOCK_HZ 25000000u

#endif /* MPS2_AN386_H */
