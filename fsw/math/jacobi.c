/*
 * math/jacobi.c - Jacobi sn, cn, dn by the descending Landen transformation.
 *
 * Method. With k'_0 = sqrt(m1), k_0 = sqrt(m), the descending Landen moduli
 *     k_{n+1} = (1 - k'_n) / (1 + k'_n) = (k_n / (1 + k'_n))^2,
 *     k'_{n+1} = 2 sqrt(k'_n) / (1 + k'_n),
 * (the first form of k_{n+1} while k'_n < 1/2, the second beyond, so neither
 * cancels nor compounds relative error, whichever of m, m1 is small) shrink the
 * parameter quadratically; K(m) = (pi/2) prod (1 + k_{n+1}) (= pi / (2 AGM),
 * taken from lvec_ellip_agm, which rounds less). After
 * LVEC_JACOBI_ITER steps the parameter is below eps/16, so at the bottom
 * sn = sin theta, cn = cos theta, dn = 1 with theta = pi u / (2K). Going back
 * up, with s, c, d at level n+1 and k = k_{n+1} (Gauss / Landen):
 *     sn_n = (1 + k) s / (1 + k s^2)
 *     cn_n = c d / (1 + k s^2)
 *     dn_n = (1 - k s^2) / (1 + k s^2)
 * where dn_n is formed as 1 - 2 k s^2 / (1 + k s^2) while k s^2 < 1/2 (exact
 * 1 at s = 0) and as ((1 - k) + k c^2) / (1 + k s^2) beyond. Every step is products and sums of positive terms, so each of sn, cn, dn
 * keeps its relative accuracy (cn near u = K included, which matters near the
 * separatrix, m -> 1). One lvec_sincos and at most LVEC_JACOBI_ITER divisions per
 * point; no trigonometry inside the loop.
 *
 * Inverse (setup only). The amplitude obeys phi_{n+1} = 2 phi_n - eps_n with
 *     tan eps_n = (1 - k'_n) s c / (c^2 + k'_n s^2),   |eps_n| < pi/2,
 *     (s, c)_{n+1} = ((1 + k'_n) s c, c^2 - k'_n s^2) / sqrt(c^2 + k'_n^2 s^2),
 * and theta = lim phi_n / 2^n = phi_0 - sum eps_n / 2^(n+1): one lvec_atan2 per
 * step, no branch tracking (the doubling is carried by the 2^-n weights).
 *
 * Error (measured against mpmath, test/test_jacobi.c, 182 points, |u| <= 4K,
 * 1e-30 <= m1 <= 1; absolute, per unit of 1 + |u| since the argument's own
 * rounding moves the functions by eps u):
 *   binary64: sn, cn, dn <= 3.6e-16 (1 + |u|); K <= 2.0e-16 relative;
 *             inverse theta <= 8.9e-16 rad; cn keeps its relative accuracy
 *             near u = K (<= 2.1e-13 at 0.1 % from K).
 *   binary32: sn, cn, dn <= 1.4e-7 (1 + |u|); K <= 1.0e-7; inverse <= 3.1e-7.
 * Constants: pi/2 = 0x1.921fb54442d18p+0 (1.5707963267948966).
 */

#if LVEC_WITH_A1
/** Landen moduli of one parameter m; filled by lvec_jacobi_init. */
typedef struct {
    lvec_real kc[LVEC_JACOBI_ITER];  /* [-] k'_n, complementary modulus at step n */
    lvec_real k[LVEC_JACOBI_ITER];   /* [-] k_{n+1} = (1 - k'_n) / (1 + k'_n) */
    lvec_real k1m[LVEC_JACOBI_ITER]; /* [-] 1 - k_{n+1} = 2 k'_n / (1 + k'_n) */
    lvec_real K;                     /* [-] quarter period K(m) */
    lvec_real th_per_u;              /* [-] pi / (2 K) */
} lvec_jacobi_prep;
#endif

/* The descending Landen moduli of m (complement m1 >= LVEC_REAL_MIN, m + m1
 * = 1 to rounding, both in [0, 1]; the caller checks): k'_n into kc (may be
 * NULL), k_{n+1} into k, 1 - k_{n+1} into k1m. Cannot fail. */
static void lvec_landen(lvec_real m, lvec_real m1, lvec_real *kc_out, lvec_real *k, lvec_real *k1m)
{
    lvec_real kk = lvec_sqrt(m);
    lvec_real kc = lvec_sqrt(m1);
    int n;
    for (n = 0; n < LVEC_JACOBI_ITER; n++) { /* bound: LVEC_JACOBI_ITER */
        /* k_{n+1}: from k'_n while k'_n < 1/2 (a squaring would double the
         * relative error of k_n ~ 1 at every step), else from k_n */
        const lvec_real t = kk / (LVEC_R(1.0) + kc);
        kk = (kc < LVEC_R(0.5)) ? (LVEC_R(1.0) - kc) / (LVEC_R(1.0) + kc) : t * t;
        if (kc_out != NULL) {
            kc_out[n] = kc;
        }
        k[n] = kk;
        k1m[n] = LVEC_R(2.0) * kc / (LVEC_R(1.0) + kc);
        kc = LVEC_R(2.0) * lvec_sqrt(kc) / (LVEC_R(1.0) + kc);
    }
}

#if LVEC_WITH_A1
/* The Landen moduli of m (as lvec_landen) and K = pi / (2 agm), agm the AGM
 * of 1 and sqrt(m1) (lvec_ellip_agm: K from it rounds less than
 * prod (1 + k_n)). Written into *jp directly; cannot fail. */
static void lvec_jacobi_init(lvec_real m, lvec_real m1, lvec_real agm, lvec_jacobi_prep *jp)
{
    lvec_landen(m, m1, jp->kc, jp->k, jp->k1m);
    jp->th_per_u = agm;
    jp->K = LVEC_PI_2 / agm;
}
#endif

/* sn, cn, dn at theta = pi u / (2K) from s = sin theta, c = cos theta: the
 * ascending Landen steps over the first nk (0..LVEC_JACOBI_ITER) moduli k,
 * k1m of lvec_landen. A step whose k is below eps/16 leaves s, c and d = 1
 * exactly as they are (1 + k and 1 + k s^2 round to 1, and 1 - 2 k s^2 to
 * 1), and the k_n decrease with n, so the steps past the last k_n >= eps/16
 * may be left out (nk) with the same result bit for bit. */
static LVEC_HOT void lvec_jacobi_up(const lvec_real *kl, const lvec_real *k1m, int nk, lvec_real s,
                                    lvec_real c, lvec_real *sn, lvec_real *cn, lvec_real *dn)
{
    lvec_real d = LVEC_R(1.0);
    int n;
    for (n = nk - 1; n >= 0; n--) { /* bound: LVEC_JACOBI_ITER (nk) */
        lvec_real k = kl[n];
        lvec_real ks2 = k * s * s;
        lvec_real inv = LVEC_R(1.0) / (LVEC_R(1.0) + ks2);
        lvec_real cd = c * d;
        /* dn = (1 - k s^2)/(1 + k s^2): the form without cancellation */
        d = (ks2 < LVEC_R(0.5)) ? LVEC_R(1.0) - LVEC_R(2.0) * ks2 * inv
                                : (k1m[n] + k * c * c) * inv;
        s = (LVEC_R(1.0) + k) * s * inv;
        c = cd * inv;
    }
    *sn = s;
    *cn = c;
    *dn = d;
}

/* The ascending Landen steps that act over the moduli kl: 1 + the last n with
 * k_n >= eps/16 (0 if none). The steps past it change nothing, bit for bit
 * (lvec_jacobi_up), so that many are all lvec_jacobi_up needs. */
static int lvec_jacobi_steps(const lvec_real *kl)
{
    int nk = LVEC_JACOBI_ITER;
    while (nk > 0 && kl[nk - 1] < LVEC_EPS / LVEC_R(16.0)) { /* bound: LVEC_JACOBI_ITER */
        nk--;
    }
    return nk;
}

#if LVEC_WITH_A1
static void lvec_jacobi_theta(const lvec_jacobi_prep *jp, lvec_real theta, lvec_real *sn,
                       lvec_real *cn, lvec_real *dn)
{
    lvec_real s, c;
    lvec_sincos(theta, &s, &c);
    lvec_jacobi_up(jp->k, jp->k1m, lvec_jacobi_steps(jp->k), s, c, sn, cn, dn);
}
#endif

/* theta in [-pi, pi] with (sn, cn)(theta) along (s, c), over the moduli
 * kc (k'_n) and k of lvec_landen (setup only). */
static lvec_real lvec_jacobi_inv(const lvec_real *kcs, const lvec_real *ks, lvec_real s, lvec_real c)
{
    lvec_real r, theta, w = LVEC_R(1.0);
    int n;
    /* only the direction of (s, c) matters: bring huge values (near a
     * separatrix s ~ 1/sqrt(m1) reaches 1e23) into range so that s*s + c*c
     * cannot overflow; values below 1e18 are left exactly as they were */
    const lvec_real mx = (lvec_abs(s) > lvec_abs(c)) ? lvec_abs(s) : lvec_abs(c);
    if (mx > LVEC_R(1.0e18)) {
        s /= mx;
        c /= mx;
    }
    r = lvec_sqrt(s * s + c * c);

    if (!(r > LVEC_R(0.0))) {
        return LVEC_R(0.0);
    }
    s /= r;
    c /= r;
    theta = lvec_atan2(s, c);
    for (n = 0; n < LVEC_JACOBI_ITER; n++) { /* bound: LVEC_JACOBI_ITER */
        lvec_real kc = kcs[n];
        lvec_real omk = ks[n] * (LVEC_R(1.0) + kc); /* 1 - k'_n, no cancellation */
        lvec_real sc = s * c;
        lvec_real dn = lvec_sqrt(c * c + kc * kc * s * s);
        w *= LVEC_R(0.5);
        theta -= w * lvec_atan2(omk * sc, c * c + kc * s * s);
        lvec_real c_next = (c * c - kc * s * s) / dn;
        s = (LVEC_R(1.0) + kc) * sc / dn;
        c = c_next;
    }
    return theta;
}

#if LVEC_WITH_A1
static lvec_real lvec_jacobi_theta_inv(const lvec_jacobi_prep *jp, lvec_real s, lvec_real c)
{
    return lvec_jacobi_inv(jp->kc, jp->k, s, c);
}
#endif
