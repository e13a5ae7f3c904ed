/*
 * TEMPORARY host stand-ins (libm) for the kernels of fsw/lvec_math.h that the
 * a1 branch uses (lvec_sincos, lvec_atan2) while the real kernels are being
 * written on another branch. DELETE THIS FILE once fsw/lvec_sincos.c and
 * fsw/lvec_atan2.c (or whatever files define them) land in main: it then
 * clashes with them at link time, which is the point.
 */
#include <math.h>

#include "lvec_math.h"

#if LVEC_DOUBLE
void lvec_sincos(lvec_real x, lvec_real *s, lvec_real *c)
{
    *s = sin(x);
    *c = cos(x);
}
lvec_real lvec_atan2(lvec_real y, lvec_real x) { return atan2(y, x); }
#else
void lvec_sincos(lvec_real x, lvec_real *s, lvec_real *c)
{
    *s = sinf(x);
    *c = cosf(x);
}
lvec_real lvec_atan2(lvec_real y, lvec_real x) { return atan2f(y, x); }
#endif
