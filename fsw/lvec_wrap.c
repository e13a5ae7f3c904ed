/*
 * lvec_wrap.c - an angle wrapped to [-pi, pi).
 *
 * Method: k = nearest integer to x / (2 pi) (add and subtract 1.5 * 2^p, exact
 * for |x / (2 pi)| < 2^(p-1)), r = (x - k T1) - k T2 with 2 pi = T1 + T2 + tail.
 * T1 has 13 (float) / 35 (double) significant bits, so k T1 is exact for
 * |k| < 2^11 / 2^18, i.e. |x| <= LVEC_SINCOS_XMAX; x - k T1 is then exact too.
 * Fix-up steps (no loop) move the rounding-edge cases r < -LVEC_PI and
 * r >= LVEC_PI into range: the result is in [-LVEC_PI, LVEC_PI), where LVEC_PI
 * is pi rounded to the build's precision (above pi in float, below in double,
 * where an angle within an ulp of -pi is returned as -LVEC_PI).
 * Error: absolute, at most about 2e-9 (float) / 1e-17 (double) plus the
 * rounding of r at |x| = LVEC_SINCOS_XMAX (measured: docs/math.md).
 * Outside |x| <= LVEC_SINCOS_XMAX the result is that of +-LVEC_SINCOS_XMAX;
 * NaN gives NaN.
 */
#include "lvec_math.h"

#if LVEC_DOUBLE
#define TWOPI_1 0x1.921fb5444p+2           /* 6.28318530716933310e+00 */
#define TWOPI_2 0x1.68c234c4c6629p-37      /* 1.02533766063780756e-11 */
#define INV_TWOPI 0x1.45f306dc9c883p-3     /* 1.59154943091895346e-01 */
#define RND_MAGIC 0x1.8p52                 /* 6755399441055744 */
#else
#define TWOPI_1 0x1.922p+2f                /* 6.283203125e+00 */
#define TWOPI_2 -0x1.2aeef4p-16f           /* -1.781781975e-05 */
#define INV_TWOPI 0x1.45f306p-3f           /* 1.591549367e-01 */
#define RND_MAGIC 0x1.8p23f                /* 12582912 */
#endif

lvec_real lvec_wrap_pi(lvec_real x)
{
    if (x != x) { /* NaN, by a quiet comparison: no FP exception */
        return x;
    }
    if (!(lvec_abs(x) <= LVEC_SINCOS_XMAX)) {
        x = (x > LVEC_R(0.0)) ? LVEC_SINCOS_XMAX : -LVEC_SINCOS_XMAX;
    }
    const lvec_real kf = (x * INV_TWOPI + RND_MAGIC) - RND_MAGIC;
    lvec_real r = (x - kf * TWOPI_1) - kf * TWOPI_2;
    if (r < -LVEC_PI) {
        r = (r + TWOPI_1) + TWOPI_2;
    }
    if (r >= LVEC_PI) {
        r = (r - TWOPI_1) - TWOPI_2;
        if (r < -LVEC_PI) { /* angle within rounding of -pi (double: pi rounds down) */
            r = -LVEC_PI;
        }
    }
    return r;
}
