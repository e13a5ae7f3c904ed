/*
 * clock.c - instruction counter of the Cortex-M4F QEMU port, from SysTick.
 *
 * Counting: QEMU runs with -icount shift=0, so virtual time advances
 * exactly 1 ns per executed instruction (2^0 ns). SysTick runs from the
 * processor clock (CLKSOURCE = 1), which the mps2-an386 board sets to
 * 25 MHz: one SysTick tick = 40 ns of virtual time = 40 instructions. So
 * instructions = ticks * 40, with a resolution of 40 instructions. (DWT
 * CYCCNT reads 0 in QEMU and cannot be used.)
 *
 * Wrap: the 24-bit counter counts down RELOAD = 2^24 - 1, ..., 1, 0 and
 * then reloads: one period is 2^24 ticks (671 M instructions, 0.67 s
 * virtual). The SysTick exception is pended in the same tick the counter
 * reaches 0, so a period is taken to start at CVR = 0: ticks =
 * wraps * 2^24 + ((2^24 - CVR) mod 2^24). SysTick_Handler counts the wraps
 * in a 32-bit word (good for 2^56 ticks). A reader masks interrupts and
 * takes (wraps, CVR); if the exception is then pending (ICSR.PENDSTSET) the
 * counter has reached 0 but the wrap is not counted yet, so it re-reads CVR
 * (now certainly in the new period) and adds one wrap. The reset value of
 * CVR is written to 0, so the count starts at 0 in m4f_clock_init().
 */
#include <stdint.h>

#include "m4f.h"
#include "tgt.h"

#define SYST_CSR (*(volatile uint32_t *)0xE000E010u)
#define SYST_RVR (*(volatile uint32_t *)0xE000E014u)
#define SYST_CVR (*(volatile uint32_t *)0xE000E018u)
#define SCB_ICSR (*(volatile uint32_t *)0xE000ED04u)
#define ICSR_PENDSTSET (1u << 26)
#define SYST_RELOAD 0x00FFFFFFu
#define SYST_CSR_RUN 0x7u /* ENABLE | TICKINT | CLKSOURCE=processor */

#define NS_PER_TICK 40u /* 1e9 / M4F_CLOCK_HZ */

static volatile uint32_t systick_wraps;

void SysTick_Handler(void)
{
    systick_wraps++;
}

void m4f_clock_init(void)
{
    SYST_CSR = 0u;
    SYST_RVR = SYST_RELOAD;
    SYST_CVR = 0u; /* any write clears the counter; it reloads on the next tick */
    systick_wraps = 0u;
    SYST_CSR = SYST_CSR_RUN;
}

/** SysTick ticks since m4f_clock_init(). */
uint64_t m4f_ticks(void)
{
    uint32_t primask, wraps, cvr;
    __asm__ volatile("mrs %0, primask\n\tcpsid i" : "=r"(primask)::"memory");
    wraps = systick_wraps;
    cvr = SYST_CVR;
    if ((SCB_ICSR & ICSR_PENDSTSET) != 0u) {
        cvr = SYST_CVR;
        wraps++;
    }
    __asm__ volatile("msr primask, %0" ::"r"(primask) : "memory");
    return ((uint64_t)wraps << 24) + (uint64_t)((SYST_RELOAD + 1u - cvr) & SYST_RELOAD);
}

uint64_t tgt_icount(void)
{
    return m4f_ticks() * NS_PER_TICK;
}
