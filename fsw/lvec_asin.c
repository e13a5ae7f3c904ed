/*
 * lvec_asin.c - inverse sine and inverse cosine (one concept, one polynomial).
 *
 * Method (fdlibm's reduction, own polynomial)
 *   |x| <= 1/2:  asin x = x + x^3 P(x^2),  acos x = pi/2 - asin x.
 *   |x| >  1/2:  half-angle form, accurate up to |x| = 1:
 *                z = (1 - |x|)/2 (exact), s = sqrt(z) (correctly rounded),
 *                asin s = s + s z P(z) with s <= 1/2 again, and
 *                asin |x| = pi/2 - 2 asin s,  acos x = 2 asin s (x > 0),
 *                acos x = pi - 2 asin s (x < 0); the rounding error of s
 *                is recovered exactly (Veltkamp split, see two_asin_half).
 *   P: minimax for relative error of asin on [0, 1/2] (tools/gen_minimax.py),
 *   degree 4 float (asin deg 11), degree 12 double (asin deg 27).
 *   pi/2 and pi are split hi + lo.
 * x outside [-1, 1] is clamped to +-1; NaN gives NaN. asin(-0) = -0.
 *
 * Error (measured by test/test_math.c against host asinl/acosl): see docs/math.md.
 */
#include "lvec_math.h"

#if LVEC_DOUBLE
#define PI_HI 0x1.921fb54442d18p+1    /* 3.14159265358979312e+00 */
#define PI_LO 0x1.1a62633145c07p-53   /* 1.22464679914735321e-16 */
#define PIO2_HI 0x1.921fb54442d18p+0  /* 1.57079632679489656e+00 */
#define PIO2_LO 0x1.1a62633145c07p-54 /* 6.12323399573676604e-17 */
#define SPLIT 0x1.0000002p+27         /* 2^27 + 1, Veltkamp split constant */
/* asin x = x + x^3 (P0 + z P1 + ... + z^12 P12), fit rel err 9.5e-19 */
#define P0 0x1.5555555555577p-3   /* 1.66666666666667601e-01 */
#define P1 0x1.333333332e101p-4   /* 7.49999999997079808e-02 */
#define P2 0x1.6db6db72142fap-5   /* 4.46428571746135400e-02 */
#define P3 0x1.f1c71a9463e5ep-6   /* 3.03819427077186496e-02 */
#define P4 0x1.6e8bdeede95dbp-6   /* 2.23722149891239890e-02 */
#define P5 0x1.1c49ef82957efp-6   /* 1.73516119924314559e-02 */
#define P6 0x1.ca1f9ff2864c6p-7   /* 1.39808207505204389e-02 */
#define P7 0x1.7584feb381134p-7   /* 1.13989108713289169e-02 */
#define P8 0x1.613f5e634c0dep-7   /* 1.07802592161480547e-02 */
#define P9 0x1.e5cdb8558797fp-9   /* 3.70638728305933097e-03 */
#define P10 0x1.63a7d4ff2548fp-6  /* 2.17074947400602257e-02 */
#define P11 -0x1.580cb75702f49p-6 /* -2.09991255215265273e-02 */
#define P12 0x1.0b4b4319d867ap-5  /* 3.26286612096397671e-02 */
#define PPOLY(z)                                                                             \
    (P0 + (z) * (P1 + (z) * (P2 + (z) * (P3 + (z) * (P4 + (z) * (P5 + (z) * (P6 + (z) *     \
     (P7 + (z) * (P8 + (z) * (P9 + (z) * (P10 + (z) * (P11 + (z) * P12))))))))))))
#else
#define PI_HI 0x1.921fb6p+1f     /* 3.141592741e+00 */
#define PI_LO -0x1.777a5cp-24f   /* -8.742277657e-08 */
#define PIO2_HI 0x1.921fb6p+0f   /* 1.570796371e+00 */
#define PIO2_LO -0x1.777a5cp-25f /* -4.371138829e-08 */
#define SPLIT 0x1.001p+12f       /* 2^12 + 1 = 4097, Veltkamp split constant */
/* asin x = x + x^3 (P0 + z P1 + ... + z^4 P4), fit rel err 4.8e-09 */
#define P0 0x1.5555c8p-3f /* 1.666675210e-01 */
#define P1 0x1.3301e4p-4f /* 7.495297492e-02 */
#define P2 0x1.747e4ap-5f /* 4.547037557e-02 */
#define P3 0x1.8c283ep-6f /* 2.417951636e-02 */
#define P4 0x1.596d26p-5f /* 4.216630384e-02 */
#define PPOLY(z) (P0 + (z) * (P1 + (z) * (P2 + (z) * (P3 + (z) * P4))))
#endif

/* asin(s) - s for |s| <= 1/2, z = s * s. */
static inline lvec_real asin_tail(lvec_real s, lvec_real z) { return s * z * PPOLY(z); }

/*
 * 2 asin(s) = 2 (s + s z P(z)) with s = sqrt(z), z = (1 - |x|)/2 in [0, 1/4],
 * returned as hi + lo: s = sh + c with sh = s cut to half the mantissa
 * (Veltkamp split: sh^2 is exact) and c = (z - sh^2)/(s + sh) the
 * rounding error of the square root (fdlibm's trick), so that pi/2 - 2 asin s
 * and 2 asin s keep the precision lost in s.
 */
static inline lvec_real two_asin_half(lvec_real ax, lvec_real *lo)
{
    const lvec_real z = (LVEC_R(1.0) - ax) * LVEC_R(0.5);
    const lvec_real s = lvec_sqrt(z);
    const lvec_real g = s * SPLIT;
    const lvec_real sh = g - (g - s);
    /* + REAL_MIN: z = 0 (|x| = 1) gives 0 / REAL_MIN = 0, not 0 / 0; for z > 0
       s >= 2^-12.5 (float) and the addition changes nothing. */
    const lvec_real c = (z - sh * sh) / ((s + sh) + LVEC_REAL_MIN);
    *lo = LVEC_R(2.0) * (asin_tail(s, z) + c);
    return LVEC_R(2.0) * sh;
}

lvec_real lvec_asin(lvec_real x)
{
    if (x != x) { /* NaN, by a quiet comparison: no FP exception */
        return x;
    }
    lvec_real ax = lvec_abs(x);
    if (ax <= LVEC_R(0.5)) {
        return x + asin_tail(x, x * x);
    }
    if (ax > LVEC_R(1.0)) {
        ax = LVEC_R(1.0);
    }
    lvec_real lo;
    const lvec_real hi = two_asin_half(ax, &lo);
    /* pi/2 - hi - lo; pio2_hi - hi is exact where it cancels (hi > pi/4) */
    const lvec_real a = (PIO2_HI - hi) + (PIO2_LO - lo);
    return (x < LVEC_R(0.0)) ? -a : a;
}

lvec_real lvec_acos(lvec_real x)
{
    if (x != x) { /* NaN, by a quiet comparison: no FP exception */
        return x;
    }
    const lvec_real ax = lvec_abs(x);
    if (ax <= LVEC_R(0.5)) {
        return PIO2_HI - (x - (PIO2_LO - asin_tail(x, x * x)));
    }
    lvec_real lo;
    const lvec_real hi = two_asin_half((ax > LVEC_R(1.0)) ? LVEC_R(1.0) : ax, &lo);
    if (x > LVEC_R(0.0)) {
        return hi + lo;
    }
    return PI_HI - ((hi - PI_LO) + lo); /* x < 0 */
}
