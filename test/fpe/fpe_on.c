/*
 * fpe_on.c - linked into the f32-fpe and f64-fpe test variants only
 * (mk/robust.mk): before main, enable the floating-point traps for
 * division by zero, invalid operations (NaN made from numbers) and
 * overflow (glibc feenableexcept), so any such operation anywhere in the
 * module, the tests or the references stops the test with SIGFPE.
 * Tests that feed NaN or Inf make them from bit patterns (no operation),
 * and the module must check an input before computing with it.
 */
#define _GNU_SOURCE
#include <fenv.h>
#include <stdio.h>
#include <stdlib.h>

__attribute__((constructor)) static void lvec_fpe_on(void)
{
    if (feenableexcept(FE_DIVBYZERO | FE_INVALID | FE_OVERFLOW) == -1) {
        fputs("fpe_on: feenableexcept failed\n", stderr);
        exit(1);
    }
}
