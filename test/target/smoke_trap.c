/*
 * smoke_trap.c - executes an undefined instruction. `make target-smoke`
 * requires the port's fault handler to report it and exit with
 * TGT_EXIT_FAULT (126).
 */
#include "tgt.h"

int main(void)
{
    tgt_puts("smoke_trap: executing an undefined instruction\n");
#if defined(__arm__)
    __asm__ volatile("udf #0");
#else
    __asm__ volatile("unimp");
#endif
    tgt_puts("smoke_trap: still running\n");
    return 0;
}
