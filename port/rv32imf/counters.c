/*
 * counters.c - instruction and cycle counters of the RV32IMF QEMU port.
 *
 * minstret/minstreth: instructions retired. With QEMU -icount shift=0 it is
 * exact and the same from run to run; mcycle then equals it (QEMU derives
 * both from the instruction count). The 64-bit pair is read high, low,
 * high again, and re-read if the high half changed in between (the low
 * half wrapped), so no wrap is lost.
 * CLINT mtime (0x0200BFF8, 10 MHz) is the board's timebase: virtual time,
 * so under -icount shift=0 one tick = 100 instructions.
 */
#include <stdint.h>

#include "rv32.h"
#include "tgt.h"

#define CLINT_MTIME_LO (*(volatile uint32_t *)0x0200BFF8u)
#define CLINT_MTIME_HI (*(volatile uint32_t *)0x0200BFFCu)

uint64_t rv32_minstret(void)
{
    uint32_t hi, lo, hi2;
    do {
        __asm__ volatile("csrr %0, minstreth" : "=r"(hi));
        __asm__ volatile("csrr %0, minstret" : "=r"(lo));
        __asm__ volatile("csrr %0, minstreth" : "=r"(hi2));
    } while (hi != hi2);
    return ((uint64_t)hi << 32) | lo;
}

uint64_t rv32_mcycle(void)
{
    uint32_t hi, lo, hi2;
    do {
        __asm__ volatile("csrr %0, mcycleh" : "=r"(hi));
        __asm__ volatile("csrr %0, mcycle" : "=r"(lo));
        __asm__ volatile("csrr %0, mcycleh" : "=r"(hi2));
    } while (hi != hi2);
    return ((uint64_t)hi << 32) | lo;
}

uint64_t rv32_mtime(void)
{
    uint32_t hi, lo, hi2;
    do {
        hi = CLINT_MTIME_HI;
        lo = CLINT_MTIME_LO;
        hi2 = CLINT_MTIME_HI;
    } while (hi != hi2);
    return ((uint64_t)hi << 32) | lo;
}

uint64_t tgt_icount(void)
{
    return rv32_minstret();
}
