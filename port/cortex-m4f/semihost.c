/*
 * semihost.c - Cortex-M4F console and exit: ARM semihosting, the call is
 * "bkpt 0xAB" with the operation in r0 and the argument block in r1.
 */
#include "semihost.h"
#include "tgt.h"

uintptr_t semihost_call(uintptr_t op, const void *arg)
{
    register uintptr_t r0 __asm__("r0") = op;
    register const void *r1 __asm__("r1") = arg;
    __asm__ volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}

void tgt_write(const char *s, size_t n)
{
    semihost_write(s, n);
}

void tgt_exit(int code)
{
    semihost_exit(code);
}
