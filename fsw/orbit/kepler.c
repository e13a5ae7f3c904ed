/*
 * orbit/kepler.c - true anomaly from mean anomaly: E - e sin E = M, then nu.
 *
 * Method
 *   By symmetry solve for m = |M| in [0, pi] (E in [0, pi]) and restore the
 *   sign at the end. All work is on the half angle x = E/2 in [0, pi/2] with
 *   s = sin x, c = cos x:
 *     sin E = 2 s c,   1 - e cos E = (1 - e) + 2 e s^2   (no cancellation).
 *   Starter: Mikkola's (1987) cubic. With a = (1 - e)/(4e + 1/2) and
 *   b = m/(2 (4e + 1/2)), z = cbrt(b + sqrt(b^2 + a^3)) and
 *     s0 = z - a/z = 2 b z^2/(z^4 + a z^2 + a^2)
 *   (the second form has no cancellation when b << a^(3/2), small m),
 *   s0 -= 0.078 s0^5/(1 + e), E0 = min(m + e s0 (3 - 4 s0^2), pi).
 *   Its relative error in E is below 1.6e-3 for every e < 1 and m.
 *   The cube root: the exponent divided by 3 on the bit pattern (musl's
 *   cbrtf/cbrt constants: |error| < 3.4 %), then one Halley step
 *   (error < 5e-5 relative; enough, the starter's own error is larger).
 *   Iteration (fixed count LVEC_KEPLER_ITER, no convergence test): with
 *   f = E - e sin E - m, f1 = 1 - e cos E, u = f/f1, a2 = e sin E / f1,
 *   a3 = e cos E / f1, the quartic (Danby-order) correction from the series
 *   reversion of the cubic Taylor model of f, with one division:
 *     dE = -u - (a2/2) u^2 + (a3/6 - a2^2/2) u^3.
 *   From the starter's 1.6e-3 one correction leaves about 1e-11 relative
 *   (float: its rounding floor; double needs a second one).
 *   sin x, cos x: no argument reduction (x in [0, pi/2 + 1e-6]), odd and
 *   even minimax polynomials on [0, 1.5708] (tools/gen_minimax.py, kernels
 *   sin_h, cos_h): sin x = x + x^3 S(x^2), relative error of the fit 6.1e-9
 *   (float, S deg 3) / 2.8e-19 (double, deg 7); cos x = 1 - x^2/2 +
 *   x^4 C(x^2), absolute error 3.9e-10 / 9.0e-21 (deg 3 / 7), the rounding
 *   of 1 - x^2/2 carried.
 *   The last correction is applied to (s, c) by a small-angle rotation
 *   (h = dE/2: sin h ~ h (1 - h^2/6), cos h ~ 1 - h^2/2), so there is one
 *   sin/cos evaluation per iteration and none after.
 *   True anomaly: X = sqrt(1-e) c, Y = sqrt(1+e) s (tan(nu/2) = Y/X),
 *     cos nu = (X^2 - Y^2)/(X^2 + Y^2), sin nu = 2 X Y/(X^2 + Y^2),
 *     nu = 2 atan2(Y, X), X, Y >= 0 (lvec_atan2_hp).
 *   X^2 + Y^2 >= 1 - e > 0: no division by zero.
 *
 * Accuracy (measured by test/test_kepler.c, dense sweep e in [0, 0.99],
 * M in [-pi, pi), residual and nu in long double): see docs/math.md and
 * LVEC_KEPLER_ITER in lvec_config.h.
 */


#if LVEC_DOUBLE
/* sin x = x + x^3 (KP_S0 + z KP_S1 + ... + z^7 KP_S7), x in [0, 1.5708], fit rel err 2.8e-19 */
#define KP_S0 -0x1.5555555555555p-3  /* -1.66666666666666657e-01 */
#define KP_S1 0x1.11111111110c1p-7   /* 8.33333333333319444e-03 */
#define KP_S2 -0x1.a01a01a0148bcp-13 /* -1.98412698412092181e-04 */
#define KP_S3 0x1.71de3a5287c31p-19  /* 2.75573192111369999e-06 */
#define KP_S4 -0x1.ae6454cb55456p-26 /* -2.50521068727759319e-08 */
#define KP_S5 0x1.6123cb287cf48p-33  /* 1.60589397045195642e-10 */
#define KP_S6 -0x1.ae431d748eecep-41 /* -7.64299145221334787e-13 */
#define KP_S7 0x1.88299f127bb97p-49  /* 2.72117455998277085e-15 */
/* cos x = 1 - z/2 + z^2 (KP_C0 + z KP_C1 + ... + z^7 KP_C7), fit abs err 9.0e-21 */
#define KP_C0 0x1.5555555555555p-5   /* 4.16666666666666644e-02 */
#define KP_C1 -0x1.6c16c16c16bc6p-10 /* -1.38888888888887138e-03 */
#define KP_C2 0x1.a01a01a015b3ap-16  /* 2.48015873015275620e-05 */
#define KP_C3 -0x1.27e4fb75a4854p-22 /* -2.75573192134595981e-07 */
#define KP_C4 0x1.1eed8e07c6f4ep-29  /* 2.08767559133122681e-09 */
#define KP_C5 -0x1.9396b252db5cfp-37 /* -1.14706795813818995e-11 */
#define KP_C6 0x1.ae47ad4b484e3p-45  /* 4.77706749721574884e-14 */
#define KP_C7 -0x1.5d07e159d11fep-53 /* -1.51367972987052833e-16 */
#define KP_SPOLY(z) (KP_S0 + (z) * (KP_S1 + (z) * (KP_S2 + (z) * (KP_S3 + (z) * (KP_S4 + (z) * (KP_S5 + (z) * (KP_S6 + (z) * KP_S7)))))))
#define KP_CPOLY(z) (KP_C0 + (z) * (KP_C1 + (z) * (KP_C2 + (z) * (KP_C3 + (z) * (KP_C4 + (z) * (KP_C5 + (z) * (KP_C6 + (z) * KP_C7)))))))
/* smallest b + sqrt(b^2 + a^3) used (reached only at e = 1, m = 0) */
#define KP_W_MIN LVEC_R(1e-60)
#else
/* sin x = x + x^3 (KP_S0 + z KP_S1 + z^2 KP_S2 + z^3 KP_S3), x in [0, 1.5708], fit rel err 6.1e-9 */
#define KP_S0 -0x1.55554cp-3f  /* -1.666665971e-01 */
#define KP_S1 0x1.110ed4p-7f   /* 8.333066478e-03 */
#define KP_S2 -0x1.9f6ffep-13f /* -1.980960224e-04 */
#define KP_S3 0x1.5dbdeap-19f  /* 2.605779855e-06 */
/* cos x = 1 - z/2 + z^2 (KP_C0 + z KP_C1 + z^2 KP_C2 + z^3 KP_C3), fit abs err 3.9e-10 */
#define KP_C0 0x1.55555p-5f    /* 4.166665673e-02 */
#define KP_C1 -0x1.6c149cp-10f /* -1.388856908e-03 */
#define KP_C2 0x1.9f8f5ap-16f  /* 2.476930422e-05 */
#define KP_C3 -0x1.1940fep-22f /* -2.619380837e-07 */
#define KP_SPOLY(z) (KP_S0 + (z) * (KP_S1 + (z) * (KP_S2 + (z) * KP_S3)))
#define KP_CPOLY(z) (KP_C0 + (z) * (KP_C1 + (z) * (KP_C2 + (z) * KP_C3)))
#define KP_W_MIN LVEC_R(1e-20)
#endif

/* Cube root of w >= KP_W_MIN (normal, positive). */
static inline lvec_real cbrt_pos(lvec_real w)
{
    union {
        lvec_real r;
#if LVEC_DOUBLE
        uint64_t u;
#else
        uint32_t u;
#endif
    } b;
    b.r = w;
#if LVEC_DOUBLE
    /* high word / 3 + 715094163 = (1023 - 1023/3 - 0.03306235651) 2^20 */
    b.u = (uint64_t)((uint32_t)(b.u >> 32) / 3u + 715094163u) << 32;
#else
    /* bits / 3 + 709958130 = (127 - 127/3 - 0.03306235651) 2^23 */
    b.u = b.u / 3u + 709958130u;
#endif
    const lvec_real y = b.r;
    const lvec_real y3 = y * y * y;
    return y * (y3 + (w + w)) / ((y3 + y3) + w); /* Halley */
}

/* M in [-pi, pi] [rad], 0 <= e < 1: the true anomaly nu in [-pi, pi], with
 * cos nu and sin nu. */
static lvec_real lvec_kepler_nu(lvec_real M, lvec_real e, lvec_real *cos_nu, lvec_real *sin_nu)
{
    const lvec_real m = lvec_abs(M);
    const lvec_real ome = LVEC_R(1.0) - e;
    const lvec_real sq1pe = lvec_sqrt(LVEC_R(1.0) + e); /* one instruction each (VSQRT) */
    const lvec_real sq1me = lvec_sqrt(ome);

    /* ---- Mikkola's starter ---- */
    const lvec_real id = LVEC_R(1.0) / (LVEC_R(4.0) * e + LVEC_R(0.5));
    const lvec_real a = ome * id;
    const lvec_real b = LVEC_R(0.5) * m * id;
    lvec_real w = b + lvec_sqrt(b * b + a * a * a);
    w = (w > KP_W_MIN) ? w : KP_W_MIN;
    const lvec_real zc = cbrt_pos(w);
    const lvec_real z2 = zc * zc;
    lvec_real s0 = (LVEC_R(2.0) * b * z2) / (z2 * (z2 + a) + a * a);
    lvec_real q = s0 * s0;
    s0 -= LVEC_R(0.078) * s0 * q * q / (LVEC_R(1.0) + e);
    q = s0 * s0;
    lvec_real E0 = m + e * s0 * (LVEC_R(3.0) - LVEC_R(4.0) * q);
    E0 = (LVEC_PI < E0) ? LVEC_PI : E0;

    /* ---- fixed number of quartic corrections on the half angle ---- */
    lvec_real x = LVEC_R(0.5) * E0;
    lvec_real s = LVEC_R(0.0), c = LVEC_R(1.0), h = LVEC_R(0.0);
    for (int i = 0; i < LVEC_KEPLER_ITER; i++) { /* bound: LVEC_KEPLER_ITER */
        x += h;
        {
            const lvec_real z = x * x;
            const lvec_real hz = LVEC_R(0.5) * z;
            const lvec_real cw = LVEC_R(1.0) - hz;
            s = x + x * z * KP_SPOLY(z);
            c = cw + (((LVEC_R(1.0) - cw) - hz) + z * z * KP_CPOLY(z));
        }
        const lvec_real es2 = LVEC_R(2.0) * e * s;
        const lvec_real esinE = es2 * c;            /* e sin E */
        const lvec_real es2s = es2 * s;             /* 2 e s^2 = e (1 - cos E) */
        const lvec_real f = (LVEC_R(2.0) * x - m) - esinE;
        const lvec_real inv = LVEC_R(1.0) / (ome + es2s);
        const lvec_real u = f * inv;
        const lvec_real a2 = esinE * inv;
        const lvec_real a3 = (e - es2s) * inv;        /* e cos E / f1 */
        const lvec_real dE = -u * (LVEC_R(1.0) + u * (LVEC_R(0.5) * a2 -
                                   u * (a3 * LVEC_R(0.16666666666666667) - LVEC_R(0.5) * a2 * a2)));
        h = LVEC_R(0.5) * dE;
    }

    /* ---- last correction by rotation of (s, c) through h ---- */
    const lvec_real h2 = h * h;
    const lvec_real sh = h * (LVEC_R(1.0) - h2 * LVEC_R(0.16666666666666667));
    const lvec_real ch = LVEC_R(1.0) - LVEC_R(0.5) * h2;
    lvec_real s1 = s * ch + c * sh;
    lvec_real c1 = c * ch - s * sh;
    s1 = (s1 > LVEC_R(0.0)) ? s1 : LVEC_R(0.0); /* x in [0, pi/2] */
    c1 = (c1 > LVEC_R(0.0)) ? c1 : LVEC_R(0.0);

    /* ---- true anomaly from the half-angle components ---- */
    const lvec_real X = sq1me * c1;
    const lvec_real Y = sq1pe * s1;
    const lvec_real X2 = X * X, Y2 = Y * Y;
    const lvec_real invD = LVEC_R(1.0) / (X2 + Y2);
    const lvec_real snu = LVEC_R(2.0) * X * Y * invD;
    *cos_nu = (X2 - Y2) * invD;
    lvec_real nu = LVEC_R(2.0) * lvec_atan2_hp(Y, X);
    if (M < LVEC_R(0.0)) {
        nu = -nu;
        *sin_nu = -snu;
    } else {
        *sin_nu = snu;
    }
    return nu;
}
