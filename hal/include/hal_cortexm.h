/*
 * hal_cortexm.h — the Cortex-M (ARMv7-M) core exceptions a port's vector table names, with the
 * CMSIS handler names. Declared once for the ports that build a vector table (hal/stm32g4,
 * hal/mps2_an386); each port defines them (or aliases them to its default handler). Not mocked:
 * no function here is called by the firmware.
 */
#ifndef HAL_CORTEXM_H
#define HAL_CORTEXM_H

void NMI_Handler(void);
void HardFault_Handler(void);
void MemManage_Handler(void);
void BusFault_Handler(void);
void UsageFault_Handler(void);
void SVC_Handler(void);
void DebugMon_Handler(void);
void PendSV_Handler(void);
void SysTick_Handler(void);

#endif /* HAL_CORTEXM_H */
