/*
 * math/atan2.c - atan2(y, x), the angle of the point (x, y), in [-pi, pi],
 * and its half-plane variant lvec_atan2_hp(y >= 0, x), in [0, pi].
 *
 * Method
 *   1. Octant: mx = max(|x|, |y|), mn = min(|x|, |y|), t = mn / mx in [0, 1].
 *      mx > 0 unless x = y = 0, which returns before the division.
 *   2. Half octant: for t > tan(pi/8), atan t = pi/4 + atan((t - 1)/(t + 1)),
 *      the new argument in (-tan(pi/8), 0]. (t + 1 >= 1: no division by 0.)
 *      So the polynomial only sees |t| <= tan(pi/8) = 0.414.
 *   3. atan t = t + t^3 P(t^2), P minimax for relative error
 *      (tools/gen_minimax.py): degree 4 float (atan deg 11), degree 10 double
 *      (atan deg 23).
 *   4. Undo the octant: pi/2 - a if |y| > |x|, pi - a if x < 0, -a if y < 0.
 *      pi/4, pi/2 and pi are split hi + lo.
 * Both divisions have a denominator >= the numerator's magnitude and >= 1 or
 * > 0. In lvec_atan2 the second fraction is formed from the inputs halved
 * when mx > 1, so huge, tiny, subnormal and zero inputs of either sign give
 * a finite result: no overflow, no 0/0, no NaN for finite inputs.
 * lvec_atan2_hp skips the sign of y and the halving: its domain is y >= 0
 * and |x|, y <= LVEC_ATAN2_HP_MAX (mn + mx stays finite).
 *
 * Signed zeros (documented difference to C's atan2): -0 is treated as +0.
 *   atan2(+-0, +-0) = +0 (never +-pi);
 *   atan2(+-0, x < 0) = +pi (rounded pi of the build, LVEC_PI);
 *   atan2(y, +-0) = +-pi/2 for y != 0.
 *
 * Error (measured by test/test_math.c against host atan2l): see docs/math.md.
 */

/* Domain of lvec_atan2_hp: |x|, y <= LVEC_ATAN2_HP_MAX, so mn + mx stays finite. */
#define LVEC_ATAN2_HP_MAX (LVEC_REAL_MAX * LVEC_R(0.25))

#if LVEC_DOUBLE
#define AT_PI_HI 0x1.921fb54442d18p+1     /* 3.14159265358979312e+00 */
#define AT_PI_LO 0x1.1a62633145c07p-53    /* 1.22464679914735321e-16 */
#define AT_PIO2_HI 0x1.921fb54442d18p+0   /* 1.57079632679489656e+00 */
#define AT_PIO2_LO 0x1.1a62633145c07p-54  /* 6.12323399573676604e-17 */
#define AT_PIO4_HI 0x1.921fb54442d18p-1   /* 7.85398163397448279e-01 */
#define AT_PIO4_LO 0x1.1a62633145c07p-55  /* 3.06161699786838302e-17 */
#define AT_TAN_PI_8 0x1.a827999fcef32p-2  /* 4.14213562373095034e-01 */
/* atan t = t + t^3 (AT_A0 + z AT_A1 + ... + z^10 AT_A10), fit rel err 1.3e-18 */
#define AT_A0 -0x1.555555555553dp-2  /* -3.33333333333331983e-01 */
#define AT_A1 0x1.99999999957cdp-3   /* 1.99999999999532468e-01 */
#define AT_A2 -0x1.24924922aa4e5p-3  /* -1.42857142801665976e-01 */
#define AT_A3 0x1.c71c70e50e294p-4   /* 1.11111107821566357e-01 */
#define AT_A4 -0x1.745cf8c36d7cbp-4  /* -9.09089772529504819e-02 */
#define AT_A5 0x1.3b11179489e1p-4    /* 7.69205971815767331e-02 */
#define AT_A6 -0x1.10eba8c0a99cap-4  /* -6.66309921167346497e-02 */
#define AT_A7 0x1.df0e7fb5e35f4p-5   /* 5.84785932870594272e-02 */
#define AT_A8 -0x1.9ccf7ce4eecc2p-5  /* -5.03919066754519168e-02 */
#define AT_A9 0x1.37ce1af62bc07p-5   /* 3.80621458619927952e-02 */
#define AT_A10 -0x1.255b349bee141p-6 /* -1.79050458679921344e-02 */
#define AT_APOLY(z)                                                                             \
    (AT_A0 + (z) * (AT_A1 + (z) * (AT_A2 + (z) * (AT_A3 + (z) * (AT_A4 + (z) * (AT_A5 + (z) * (AT_A6 + (z) *     \
     (AT_A7 + (z) * (AT_A8 + (z) * (AT_A9 + (z) * AT_A10))))))))))
#else
#define AT_PI_HI 0x1.921fb6p+1f     /* 3.141592741e+00 */
#define AT_PI_LO -0x1.777a5cp-24f   /* -8.742277657e-08 */
#define AT_PIO2_HI 0x1.921fb6p+0f   /* 1.570796371e+00 */
#define AT_PIO2_LO -0x1.777a5cp-25f /* -4.371138829e-08 */
#define AT_PIO4_HI 0x1.921fb6p-1f   /* 7.853981853e-01 */
#define AT_PIO4_LO -0x1.777a5cp-26f /* -2.185569414e-08 */
#define AT_TAN_PI_8 0x1.a8279ap-2f  /* 4.142135680e-01 */
/* atan t = t + t^3 (AT_A0 + z AT_A1 + ... + z^4 AT_A4), fit rel err 6.7e-10 */
#define AT_A0 -0x1.55554ap-2f /* -3.333331645e-01 */
#define AT_A1 0x1.999196p-3f  /* 1.999847144e-01 */
#define AT_A2 -0x1.23b522p-3f /* -1.424353272e-01 */
#define AT_A3 0x1.b1ec3p-4f   /* 1.059381366e-01 */
#define AT_A4 -0x1.f1ed8ep-5f /* -6.078222021e-02 */
#define AT_APOLY(z) (AT_A0 + (z) * (AT_A1 + (z) * (AT_A2 + (z) * (AT_A3 + (z) * AT_A4))))
#endif

/* atan2(ay, x) for ay >= 0; halve: form the half-octant fraction from
   halved inputs when they exceed 1 (needed only near LVEC_REAL_MAX). */
static inline lvec_real atan2_upper(lvec_real ay, lvec_real x, bool halve)
{
    const lvec_real ax = lvec_abs(x);
    const bool steep = ay > ax;
    const lvec_real mx = steep ? ay : ax;
    const lvec_real mn = steep ? ax : ay;
    if (mx == LVEC_R(0.0)) {
        return LVEC_R(0.0); /* atan2(+-0, +-0) */
    }
    lvec_real t = mn / mx;
    lvec_real a;
    if (t > AT_TAN_PI_8) {
        /* (t - 1)/(t + 1) from the inputs, not from the rounded t */
        if (halve && mx > LVEC_R(1.0)) { /* exact: mn > 0.41 mx > 0.41 */
            t = (LVEC_R(0.5) * mn - LVEC_R(0.5) * mx) / (LVEC_R(0.5) * mn + LVEC_R(0.5) * mx);
        } else {
            t = (mn - mx) / (mn + mx);
        }
        const lvec_real z = t * t;
        a = AT_PIO4_HI + (t + (t * z * AT_APOLY(z) + AT_PIO4_LO));
    } else {
        const lvec_real z = t * t;
        a = t + t * z * AT_APOLY(z);
    }
    if (steep) {
        a = AT_PIO2_HI - (a - AT_PIO2_LO);
    }
    if (x < LVEC_R(0.0)) {
        a = AT_PI_HI - (a - AT_PI_LO);
    }
    return a;
}

static lvec_real lvec_atan2(lvec_real y, lvec_real x)
{
    const lvec_real a = atan2_upper(lvec_abs(y), x, true);
    return (y < LVEC_R(0.0)) ? -a : a;
}

static lvec_real lvec_atan2_hp(lvec_real y, lvec_real x) { return atan2_upper(y, x, false); }
