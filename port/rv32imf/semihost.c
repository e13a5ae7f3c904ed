/*
 * semihost.c - RV32IMF semihosting: the call is the uncompressed,
 * 4-byte-aligned sequence "slli x0,x0,0x1f; ebreak; srai x0,x0,7" with the
 * operation in a0 and the argument block in a1 (RISC-V semihosting spec).
 */
#include "semihost.h"

uintptr_t semihost_call(uintptr_t op, const void *arg)
{
    register uintptr_t a0 __asm__("a0") = op;
    register const void *a1 __asm__("a1") = arg;
    __asm__ volatile(".option push\n\t.option norvc\n\t.balign 4\n\t"
                     "slli x0, x0, 0x1f\n\tebreak\n\tsrai x0, x0, 7\n\t.option pop"
                     : "+r"(a0)
                     : "r"(a1)
                     : "memory");
    return a0;
}
