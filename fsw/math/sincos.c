/*
 * math/sincos.c - sin(x) and cos(x) together.
 *
 * Method
 *   1. k = nearest integer to x * 2/pi, by adding and subtracting 1.5 * 2^p
 *      (p = 23 float, 52 double): exact round-to-nearest for |x * 2/pi| < 2^(p-1).
 *   2. Cody-Waite with pi/2 = SC_C1 + SC_C2 + SC_C3 + tail. SC_C1 has 11 (float) / 33
 *      (double) significant bits and SC_C2 11 / 20 bits, with its last bit at
 *      2^-22 / 2^-53, so for |k| < 2^13 / 2^20 (|x| <= LVEC_SINCOS_XMAX)
 *      k SC_C1 and k SC_C2 are exact, and so are r1 = x - k SC_C1 (Sterbenz) and
 *      r2 = r1 - k SC_C2 (it lies on the grid of SC_C2's last bit and is small).
 *      Only the last step rounds: r = r2 - k SC_C3, and its error is carried as
 *      rl = (r2 - r) - k SC_C3, so r + rl is x mod pi/2 to about 2^-36 / 2^-87
 *      absolute. |r| <= pi/4 (plus rounding).
 *   3. On [-pi/4, pi/4]: sin r = r + r^3 S(r^2), cos r = 1 - r^2/2 + r^4 C(r^2),
 *      S and C minimax for relative error (tools/gen_minimax.py,
 *      output in tools/minimax_coeffs.txt): float S, C of degree 2 (sin deg 7,
 *      cos deg 8), double degree 5 (sin deg 13, cos deg 14). The rounding
 *      error of 1 - r^2/2 is carried (fdlibm's trick) into the sum, and rl
 *      enters to first order: sin += rl (1 - r^2/2), cos -= rl r.
 *   4. Quadrant k mod 4 swaps and negates. No loops, no tables.
 *   Steps 3 and 4 are lvec_sincos_red; a phase held as a Q0.64 fraction of
 *   a turn (the attitude's) reduces exactly in integers instead
 *   (lvec_sincos_turn, orbit/phase.c) and enters at step 3 without rl.
 *
 * Error (measured by test/test_math.c against host libm in long double,
 * sweep of |x| <= LVEC_SINCOS_XMAX): see docs/math.md. In short: at most
 * 1 ulp of the result plus a tiny absolute part from the finite pi/2 split,
 * which only shows near the zeros of sin/cos at large |x|. sin(-0) = +0.
 *
 * Domain: finite |x| <= LVEC_SINCOS_XMAX, which every caller guarantees
 * (the conversion of kf to int32 needs it).
 */

/* Documented accuracy for |x| <= LVEC_SINCOS_XMAX. */
#if LVEC_DOUBLE
#define LVEC_SINCOS_XMAX LVEC_R(1.0e6)
#else
#define LVEC_SINCOS_XMAX LVEC_R(1.0e4)
#endif

#if LVEC_DOUBLE
/* pi/2 split 33 + 20 + 53 bits; tail 1.5e-33 */
#define SC_PIO2_1 0x1.921fb544p+0         /* 1.57079632673412561e+00 */
#define SC_PIO2_2 0x1.0b462p-34           /* 6.07710548550244312e-11 */
#define SC_PIO2_3 -0x1.cb3b399d747f2p-55  /* -4.97899625051479937e-17 */
#define SC_TWO_OVER_PI 0x1.45f306dc9c883p-1 /* 6.36619772367581382e-01 */
#define SC_RND_MAGIC 0x1.8p52            /* 6755399441055744 */
/* sin: r + r^3 (SC_S0 + z SC_S1 + ... + z^5 SC_S5), fit rel err 3.6e-18 */
#define SC_S0 -0x1.5555555555548p-3  /* -1.66666666666666297e-01 */
#define SC_S1 0x1.111111110f7dp-7    /* 8.33333333332211823e-03 */
#define SC_S2 -0x1.a01a019bfdf01p-13 /* -1.98412698295895334e-04 */
#define SC_S3 0x1.71de3567d476dp-19  /* 2.75573136213844180e-06 */
#define SC_S4 -0x1.ae5e5a92849bdp-26 /* -2.50507477626768591e-08 */
#define SC_S5 0x1.5d8fd1f966964p-33  /* 1.58962301476256466e-10 */
/* cos: 1 - z/2 + z^2 (SC_C0 + z SC_C1 + ... + z^5 SC_C5), fit rel err 5.6e-20 */
#define SC_C0 0x1.555555555554bp-5   /* 4.16666666666665950e-02 */
#define SC_C1 -0x1.6c16c16c14f91p-10 /* -1.38888888888730557e-03 */
#define SC_C2 0x1.a01a019c844f5p-16  /* 2.48015872888517038e-05 */
#define SC_C3 -0x1.27e4f7eac4bc9p-22 /* -2.75573141792967559e-07 */
#define SC_C4 0x1.1ee9d7b4e3fabp-29  /* 2.08757008419754167e-09 */
#define SC_C5 -0x1.8fa49a0856ee2p-37 /* -1.13585365213166594e-11 */
#define SC_SPOLY(z) (SC_S0 + (z) * (SC_S1 + (z) * (SC_S2 + (z) * (SC_S3 + (z) * (SC_S4 + (z) * SC_S5)))))
#define SC_CPOLY(z) (SC_C0 + (z) * (SC_C1 + (z) * (SC_C2 + (z) * (SC_C3 + (z) * (SC_C4 + (z) * SC_C5)))))
#else
/* pi/2 split 11 + 11 + 24 bits; tail 1.7e-15 */
#define SC_PIO2_1 0x1.92p+0f         /* 1.570312500e+00 */
#define SC_PIO2_2 0x1.fb4p-12f       /* 4.837512970e-04 */
#define SC_PIO2_3 0x1.4442d2p-24f    /* 7.549790126e-08 */
#define SC_TWO_OVER_PI 0x1.45f306p-1f /* 6.366197467e-01 */
#define SC_RND_MAGIC 0x1.8p23f       /* 12582912 */
/* sin: r + r^3 (SC_S0 + z SC_S1 + z^2 SC_S2), fit rel err 3.8e-09 */
#define SC_S0 -0x1.555546p-3f  /* -1.666665524e-01 */
#define SC_S1 0x1.11073ap-7f   /* 8.332160302e-03 */
#define SC_S2 -0x1.9943ep-13f  /* -1.951528247e-04 */
/* cos: 1 - z/2 + z^2 (SC_C0 + z SC_C1 + z^2 SC_C2), fit rel err 1.2e-10 */
#define SC_C0 0x1.55554ap-5f   /* 4.166664556e-02 */
#define SC_C1 -0x1.6c0c34p-10f /* -1.388731645e-03 */
#define SC_C2 0x1.99eb9cp-16f  /* 2.443315680e-05 */
#define SC_SPOLY(z) (SC_S0 + (z) * (SC_S1 + (z) * SC_S2))
#define SC_CPOLY(z) (SC_C0 + (z) * (SC_C1 + (z) * SC_C2))
#endif

/* Steps 3 and 4: sin and cos of q pi/2 + r + *rl for the reduced argument
 * r, |r| <= pi/4 (plus rounding), its error *rl (|rl| <= ulp(r); rl NULL:
 * none, the reduction was exact) and the quadrant q (any integer, used
 * mod 4). Inline, so that rl NULL leaves no trace of its terms
 * (lvec_sincos_turn). */
static inline void lvec_sincos_red(lvec_real r, const lvec_real *rl, int32_t q, lvec_real *s, lvec_real *c)
{
    const lvec_real z = r * r;
    const lvec_real hz = LVEC_R(0.5) * z;
    const lvec_real w = LVEC_R(1.0) - hz;
    const lvec_real sr = (rl != NULL) ? r + (r * z * SC_SPOLY(z) + *rl * w) : r + r * z * SC_SPOLY(z);
    const lvec_real cr =
        w + (((LVEC_R(1.0) - w) - hz) + ((rl != NULL) ? (z * z * SC_CPOLY(z) - r * *rl) : z * z * SC_CPOLY(z)));

    const lvec_real a = (q & 1) ? cr : sr; /* sin(x) up to sign */
    const lvec_real b = (q & 1) ? sr : cr; /* cos(x) up to sign */
    *s = (q & 2) ? -a : a;
    *c = ((q + 1) & 2) ? -b : b;
}

/* sin and cos of x, finite with |x| <= LVEC_SINCOS_XMAX: the callers
 * guarantee it (the rotation phase, |phi| <= 2 pi (1 + LVEC_KAPPA_MAX) + pi;
 * the Jacobi kernels' reduced argument, |theta| <= pi; the a1 and bench
 * callers likewise), so the kernel has no guards. */
static LVEC_HOT void lvec_sincos(lvec_real x, lvec_real *s, lvec_real *c)
{
    const lvec_real kf = (x * SC_TWO_OVER_PI + SC_RND_MAGIC) - SC_RND_MAGIC;
    const int32_t q = (int32_t)kf;
    const lvec_real r2 = (x - kf * SC_PIO2_1) - kf * SC_PIO2_2; /* exact */
    const lvec_real w3 = kf * SC_PIO2_3;
    const lvec_real r = r2 - w3;
    const lvec_real rl = (r2 - r) - w3;
    lvec_sincos_red(r, &rl, q, s, c);
}

#if LVEC_WITH_A1 && LVEC_WITH_EST
/* lvec_sincos for |x| <= LVEC_SINCOS_SMALL, where step 1 gives k = 0 (|x
 * 2/pi| < 1/2 with its rounding) and step 2 leaves r = x, rl = +0: the same
 * result bit for bit, without the reduction (the splitting's kick angle,
 * model/jac.c). */
#define LVEC_SINCOS_SMALL LVEC_R(0.78)
static LVEC_HOT void lvec_sincos_small(lvec_real x, lvec_real *s, lvec_real *c)
{
    const lvec_real rl = LVEC_R(0.0);
    lvec_sincos_red(x, &rl, 0, s, c);
}
#endif

#if LVEC_WITH_EST
/* lvec_sincos in a frame of its own: the one copy the estimator and the
 * derivatives call (model/jac.c, est/, api/jac.c, api/est.c), off the
 * prediction path, where the inline kernel would be copied at every site. */
static LVEC_COLD void lvec_sincos_call(lvec_real x, lvec_real *s, lvec_real *c)
{
    lvec_sincos(x, s, c);
}
#endif
