/*
 * tgt_stack.c - stack high-water measurement by painting.
 *
 * tgt_stack_measure() fills every word from __stack_limit up to its own
 * stack pointer with TGT_STACK_PAINT, calls fn(ctx), then scans up
 * from __stack_limit for the first word that no longer holds the pattern.
 * The distance from that word to the stack pointer at the call is the peak
 * use of fn and everything it called. A word that fn wrote with a value
 * equal to the pattern would be missed only at the very bottom of its
 * frame, so the figure can be low by at most a few words, never high.
 *
 * The painting loop stores through a volatile pointer and the port library
 * is compiled with -fno-tree-loop-distribute-patterns, so no memset call
 * (whose own frame would lie in the painted area) is made. Interrupts that
 * arrive during fn push their frames on the same stack and are counted;
 * the m4f SysTick wrap interrupt comes once per 2^24 ticks (671 M
 * instructions), so it is not seen in practice.
 */
#include "tgt.h"

__attribute__((noinline)) size_t tgt_stack_measure(void (*fn)(void *ctx), void *ctx)
{
    uintptr_t sp = tgt_sp() & ~(uintptr_t)3u;
    volatile uint32_t *lo = __stack_limit;
    volatile uint32_t *p;
    volatile uint32_t *hi = (volatile uint32_t *)sp; /* no red zone on either ABI */

    for (p = lo; p < hi; p++) {
        *p = TGT_STACK_PAINT;
    }
    fn(ctx);
    if (*lo != TGT_STACK_PAINT) {
        return SIZE_MAX;
    }
    for (p = lo; p < hi && *p == TGT_STACK_PAINT; p++) {
    }
    return (size_t)(sp - (uintptr_t)p);
}
