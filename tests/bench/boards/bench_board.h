/*
 * bench_board.h — what the Cortex-M benchmark images need from their board: a console and the
 * SysTick exception. Two implementations:
 *   - mps2-an386 (M4F): an386_console.c on top of the project's hal/mps2_an386 (startup, semihosting,
 *     linker script; linked with M4F_ELF_template);
 *   - mps2-an385 (M3) and mps2-an500 (M7): mps2_bench_startup.c + mps2_bench.ld in this folder.
 * All three QEMU machines put 4 MiB of ZBT SSRAM1 at 0x00000000 (the reset address, VTOR = 0) and
 * 4 MiB of ZBT SSRAM2&3 at 0x20000000 (checked with QEMU 7.2's `info mtree -f` on each machine).
 * Images return from main(); the board ends the emulation with main's value as QEMU's exit status.
 */
#ifndef BENCH_BOARD_H
#define BENCH_BOARD_H

#include <stdint.h>

/* Writes a NUL-terminated string to the host's stdout (semihosting). */
void BenchBoardPuts(const char *text);

/* Defined by the benchmark image (counts SysTick wraps). */
void SysTick_Handler(void);

int main(void);

/* Armv7-M system registers (same addresses on M3, M4 and M7). */
#define BENCH_SYST_CSR       (*(volatile uint32_t *)0xE000E010u)
#define BENCH_SYST_RVR       (*(volatile uint32_t *)0xE000E014u)
#define BENCH_SYST_CVR       (*(volatile uint32_t *)0xE000E018u)
#define BENCH_SCB_ICSR       (*(volatile uint32_t *)0xE000ED04u)
#define BENCH_SCB_VTOR       (*(volatile uint32_t *)0xE000ED08u)
#define BENCH_SCB_CPACR      (*(volatile uint32_t *)0xE000ED88u)
#define BENCH_ICSR_PENDSTSET (1u << 26)

#endif /* BENCH_BOARD_H */
