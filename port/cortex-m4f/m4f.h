/* m4f.h - internal interfaces of the Cortex-M4F QEMU port (mps2-an386). */
#ifndef M4F_H
#define M4F_H

#include <stdint.h>

#define M4F_CLOCK_HZ 25000000u /* mps2-an386 SYSCLK, also SysTick's clock */

void SysTick_Handler(void);
/** Start SysTick free-running (reload 2^24 - 1, wrap interrupt on). */
void m4f_clock_init(void);
/** SysTick ticks (1/M4F_CLOCK_HZ s) since m4f_clock_init(). */
uint64_t m4f_ticks(void);

#endif
