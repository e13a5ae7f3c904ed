/*
 * agm_iter.c - dev-time measurement of the AGM step count (not built by make).
 * Compiled once per candidate count by tools/agm_iter.sh against a copy of
 * fsw/ whose lvec_config.h sets LVEC_AGM_ITER_F32/_F64 to N (the module is
 * included whole: lvec_ellip_agm is static); prints agm and s as hex floats
 * for m1 = 2^-j,
 * j = 0 .. down to the smallest normal (plus m1 = smallest normal and
 * 0.75/0.9/0.99 scaled decades); the script finds the smallest N whose output
 * equals that of a generous N.
 */
#include <stdio.h>
#include "lvec_module.c"

static void one(lvec_real m1)
{
    lvec_real agm, s;
    lvec_ellip_agm(LVEC_R(1.0) - m1, m1, &agm, &s);
    printf("%a %a %a\n", (double)m1, (double)agm, (double)s);
}

int main(void)
{
    lvec_real m1 = LVEC_R(1.0);
    while (m1 >= LVEC_REAL_MIN) {
        one(m1);
        one(m1 * LVEC_R(0.75));
        one(m1 * LVEC_R(0.6));
        m1 *= LVEC_R(0.5);
    }
    one(LVEC_REAL_MIN);
    return 0;
}
