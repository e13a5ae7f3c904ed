/*
 * lvec_a1.c - closed-form motion of l under the a0 + a1 cos(eps) torque.
 *
 * Method (derivation in docs/a1.md). Work in zeta = z - z0 about the anchor,
 * where the quartic is built from the anchor itself (P(z0) = x0^2 exactly,
 * no cancellation through H):
 *     P = x0^2 + e1 zeta + e2 zeta^2 + e3 zeta^3 + e4 zeta^4,
 *     w0 = k0 + k1 z0, e1 = -2 (z0 + y0 w0), e2 = -(1 + w0^2 + k1 y0),
 *     e3 = -k1 w0, e4 = -k1^2 / 4.
 * Roots: the real roots of P''' , P'', P' in [-1 - z0, 1 - z0] are isolated
 * in turn by the roots of the next derivative and bracketed by bisection
 * (LVEC_A1_BISECT steps each, at most 1 + 2 + 3 + 2 brackets); P is then
 * monotone between the roots of P', and the libration interval
 * [za, zb] is the component of P >= 0 that holds zeta = 0. No division by the
 * leading coefficient anywhere, so k1 -> 0 (degree 4 -> 2) is continuous.
 *
 * Reduction. P = (zeta - za)(zb - zeta) Q(zeta), Q quadratic (exact
 * deflation), Q > 0 on [za, zb]. With A = sqrt Q(za), B = sqrt Q(zb), the
 * Moebius map
 *     zeta = (za B q + zb A p) / (A p + B q),   (p, q) = (1 - cn, 1 + cn)
 * of u = rho (nu - nu*) gives (dzeta/dnu)^2 = P with cn = cn(u | m),
 * rho = sqrt(AB). m < 0 exactly when Q has real roots (P has four): then the
 * imaginary-modulus transformation cn(u | m) = cd(v | m/(m-1)) is used, i.e.
 * (p, q) = (dn - cn, dn + cn) of the native parameter. Both cases, with
 * Qt = Q's polar form at (za, zb), Delta = disc(Q), S = AB + Qt:
 *     two roots (Delta <= 0):  m = -(zb-za)^2 Delta / (8 AB S), m1 = S / (2AB)
 *     four roots (Delta > 0):  m = (zb-za)^2 Delta / (4 S^2),   m1 = 2AB / S,
 *                              rho = sqrt(S / 2)
 * (S formed without cancellation from Qt^2 - AB^2 = (zb-za)^2 Delta / 4.)
 * x = dzeta/dnu = 2 AB (zb - za) rho g / (A p + B q)^2, g = sn dn or m1 sn.
 * The small one of p, q comes from p q = mc sn^2 (mc = 1 or m1), so every
 * quantity keeps its relative accuracy at the turning points and near the
 * separatrix. y = y0 + zeta (w0 + k1 zeta / 2); then l is renormalised.
 *
 * Phase. theta = 2 pi t, t in turns: t = frac(dN f) + t0 + dnu_frac / P_nu,
 * where f (turns per orbit) is held as a 64-bit binary fraction, so dN f mod 1
 * is exact integer arithmetic for any dN.
 *
 * Errors measured (test/test_a1.c, against long-double Gauss-Legendre
 * integration of the ODE in the inertial frame; table in docs/a1.md):
 *   binary64, 100 orbits: <= 2.2e-12 away from separatrices (typically 1e-13),
 *     <= 3.1e-9 within dH = 1e-5 of one (the problem's own eps-conditioning
 *     there is 2e-9); |l| - 1 <= 2.2e-16.
 *   binary32, 10 orbits: <= 1.7e-5 typical, 1.6e-4 on an orbit grazing a
 *     saddle (eps-conditioning 2e-5).
 * Constants: 2^32 = 0x1p32, 2^-32 = 0x1p-32, 2^-64 = 0x1p-64.
 */
#include "lvec_a1.h"
#include "lvec_math.h"

/* Horner, degree deg, coefficients lowest first. */
static lvec_real poly(const lvec_real *c, int deg, lvec_real t)
{
    lvec_real r = c[deg];
    int i;
    for (i = deg - 1; i >= 0; i--) { /* bound: deg <= 4 */
        r = r * t + c[i];
    }
    return r;
}

/*
 * Real roots of the degree-deg polynomial c on [lo, hi], given the sorted
 * roots crit[0..nc-1] of its derivative (so c is monotone between them).
 * A root is reported for every piece with a strict sign change (bisection)
 * or a zero at its left end. Returns the count (<= nc + 1), sorted.
 */
static int roots_in(const lvec_real *c, int deg, lvec_real lo, lvec_real hi,
                    const lvec_real *crit, int nc, lvec_real *out)
{
    int i, j, n = 0;
    for (i = 0; i <= nc; i++) { /* bound: nc <= 3 */
        lvec_real a = (i == 0) ? lo : crit[i - 1];
        lvec_real b = (i == nc) ? hi : crit[i];
        lvec_real fa = poly(c, deg, a);
        lvec_real fb = poly(c, deg, b);
        if (fa == LVEC_R(0.0)) {
            out[n++] = a;
        } else if (fb != LVEC_R(0.0) && ((fa < LVEC_R(0.0)) != (fb < LVEC_R(0.0)))) {
            for (j = 0; j < LVEC_A1_BISECT; j++) { /* bound: LVEC_A1_BISECT */
                lvec_real mid = LVEC_R(0.5) * (a + b);
                if ((poly(c, deg, mid) < LVEC_R(0.0)) == (fa < LVEC_R(0.0))) {
                    a = mid;
                } else {
                    b = mid;
                }
            }
            out[n++] = LVEC_R(0.5) * (a + b);
        }
    }
    return n;
}

/* Root of P between pin (P >= 0) and pout (P < 0); returns the P >= 0 end. */
static lvec_real edge(const lvec_real *e, lvec_real pin, lvec_real pout)
{
    int j;
    for (j = 0; j < LVEC_A1_BISECT; j++) { /* bound: LVEC_A1_BISECT */
        lvec_real mid = LVEC_R(0.5) * (pin + pout);
        if (poly(e, 4, mid) >= LVEC_R(0.0)) {
            pin = mid;
        } else {
            pout = mid;
        }
    }
    return pin;
}

/* Libration limits za <= 0 <= zb of P (P(0) >= 0) within [lo, hi]. */
static void limits(const lvec_real e[5], lvec_real lo, lvec_real hi, lvec_real *za,
                   lvec_real *zb)
{
    const lvec_real d3[2] = {LVEC_R(6.0) * e[3], LVEC_R(24.0) * e[4]};
    const lvec_real d2[3] = {LVEC_R(2.0) * e[2], LVEC_R(6.0) * e[3], LVEC_R(12.0) * e[4]};
    const lvec_real d1[4] = {e[1], LVEC_R(2.0) * e[2], LVEC_R(3.0) * e[3],
                             LVEC_R(4.0) * e[4]};
    lvec_real r3[1], r2[2], r1[3], t[6];
    int n3, n2, n1, nt = 0, i, i0;

    n3 = roots_in(d3, 1, lo, hi, NULL, 0, r3);
    n2 = roots_in(d2, 2, lo, hi, r3, n3, r2);
    n1 = roots_in(d1, 3, lo, hi, r2, n2, r1);
    /* breakpoints: lo, the roots of P' strictly inside, 0 in order, hi */
    t[nt++] = lo;
    i0 = -1;
    for (i = 0; i < n1; i++) { /* bound: n1 <= 3 */
        if (i0 < 0 && r1[i] >= LVEC_R(0.0)) {
            i0 = nt;
            t[nt++] = LVEC_R(0.0);
        }
        if (r1[i] > lo && r1[i] < hi && r1[i] != LVEC_R(0.0)) {
            t[nt++] = r1[i];
        }
    }
    if (i0 < 0) {
        i0 = nt;
        t[nt++] = LVEC_R(0.0);
    }
    t[nt++] = hi;

    *zb = hi;
    for (i = i0; i < nt - 1; i++) { /* bound: nt <= 6 */
        if (poly(e, 4, t[i + 1]) < LVEC_R(0.0)) {
            *zb = edge(e, t[i], t[i + 1]);
            break;
        }
    }
    *za = lo;
    for (i = i0; i > 0; i--) { /* bound: nt <= 6 */
        if (poly(e, 4, t[i - 1]) < LVEC_R(0.0)) {
            *za = edge(e, t[i], t[i - 1]);
            break;
        }
    }
}

static bool all_finite(const lvec_real *v, int n)
{
    int i;
    for (i = 0; i < n; i++) { /* bound: n */
        if (!lvec_finite(v[i])) {
            return false;
        }
    }
    return true;
}

/* num / den for num >= 0, den >= 0, or 2 when the quotient would be 2 or more
 * (also for den = 0 after underflow at S = REAL_MIN): no division by zero,
 * no overflow. Either value > 1 leads to the same outcome below (m > 1 gives
 * m1 < 0, LVEC_E_RANGE; m1 > 1 is replaced by 1 - m). */
static lvec_real ratio_cap2(lvec_real num, lvec_real den)
{
    return (num < LVEC_R(2.0) * den) ? num / den : LVEC_R(2.0);
}

lvec_status lvec_a1_setup(lvec_real k0, lvec_real k1, const lvec_real c0[3], lvec_a1 *sol)
{
    lvec_a1 s;
    lvec_real nrm, x0, y0, z0, w0, e[5], za, zb;
    lvec_real q0, q1, q2, A2, B2, AB, Qt, dl, ba, S, m, m1, rho, W, gam, X, s0, th0;
    lvec_real om, f, hi_r, rem;
    uint32_t hi_u, lo_u;
    bool clamped = false;
    lvec_status st;

    if (c0 == NULL || sol == NULL) {
        return LVEC_E_NULL;
    }
    if (!lvec_finite(k0) || !lvec_finite(k1) || !all_finite(c0, 3)) {
        return LVEC_E_NONFINITE;
    }
    if (lvec_abs(k0) > LVEC_A1_KMAX || lvec_abs(k1) > LVEC_A1_KMAX) {
        return LVEC_E_RANGE;
    }
    nrm = lvec_sqrt(c0[0] * c0[0] + c0[1] * c0[1] + c0[2] * c0[2]);
    if (!(lvec_abs(nrm - LVEC_R(1.0)) <= LVEC_A1_UNIT_TOL)) {
        return LVEC_E_RANGE;
    }
    x0 = c0[0] / nrm;
    y0 = c0[1] / nrm;
    z0 = c0[2] / nrm;

    s.magic = LVEC_A1_MAGIC ^ LVEC_PRECISION_ID;
    s.flags = (k1 == LVEC_R(0.0)) ? LVEC_A1_F_DEG2 : 0u;
    s.k0 = k0;
    s.k1 = k1;
    s.H = y0 - z0 * (k0 + LVEC_R(0.5) * k1 * z0);
    s.l0[0] = x0;
    s.l0[1] = y0;
    s.l0[2] = z0;
    w0 = k0 + k1 * z0;
    s.w0 = w0;

    e[0] = x0 * x0;
    e[1] = LVEC_R(-2.0) * (z0 + y0 * w0);
    e[2] = -(LVEC_R(1.0) + w0 * w0 + k1 * y0);
    e[3] = -k1 * w0;
    e[4] = LVEC_R(-0.25) * k1 * k1;
    limits(e, LVEC_R(-1.0) - z0, LVEC_R(1.0) - z0, &za, &zb);
    s.za = za;
    s.zb = zb;
    ba = zb - za;

    /* Q = P / ((zeta - za)(zb - zeta)), by division from the top */
    q2 = -e[4];
    q1 = (za + zb) * q2 - e[3];
    q0 = (za + zb) * q1 - za * zb * q2 - e[2];
    A2 = q0 + za * (q1 + za * q2);
    B2 = q0 + zb * (q1 + zb * q2);
    if (A2 < LVEC_REAL_MIN) {
        A2 = LVEC_REAL_MIN;
    }
    if (B2 < LVEC_REAL_MIN) {
        B2 = LVEC_REAL_MIN;
    }
    s.A = lvec_sqrt(A2);
    s.B = lvec_sqrt(B2);
    AB = s.A * s.B;
    Qt = q0 + LVEC_R(0.5) * (za + zb) * q1 + za * zb * q2;
    dl = q1 * q1 - LVEC_R(4.0) * q0 * q2;

    if ((x0 == LVEC_R(0.0) && e[1] == LVEC_R(0.0)) || !(ba > LVEC_EPS * LVEC_EPS)) {
        /* relative equilibrium: l stays where it is */
        s.flags |= LVEC_A1_F_FIXED;
        s.m = LVEC_R(0.0);
        s.m1 = LVEC_R(1.0);
        s.mc = LVEC_R(1.0);
        s.xscale = LVEC_R(0.0);
        s.period_nu = LVEC_R(0.0);
        s.t0 = LVEC_R(0.0);
        s.turn_per_nu = LVEC_R(0.0);
        s.frac_orbit = 0u;
        st = lvec_jacobi_init(LVEC_R(0.0), LVEC_R(1.0), &s.jp, NULL);
        if (st != LVEC_OK) {
            return st;
        }
        *sol = s;
        return LVEC_OK;
    }

    S = (Qt >= LVEC_R(0.0)) ? AB + Qt : -ba * ba * dl / (LVEC_R(4.0) * (AB - Qt));
    if (!(S >= LVEC_REAL_MIN)) {
        S = LVEC_REAL_MIN; /* on the separatrix (or rounding past it) */
    }
    if (dl <= LVEC_R(0.0)) {
        m1 = S / (LVEC_R(2.0) * AB);
        m = ratio_cap2(-ba * ba * dl, LVEC_R(8.0) * AB * S);
        rho = lvec_sqrt(AB);
    } else {
        s.flags |= LVEC_A1_F_ROOTS4;
        m1 = ratio_cap2(LVEC_R(2.0) * AB, S);
        m = ratio_cap2(ba * ba * dl, LVEC_R(4.0) * S * S);
        rho = lvec_sqrt(LVEC_R(0.5) * S);
    }
    /* the smaller one by its own formula, the other as its complement */
    if (m1 <= LVEC_R(0.5)) {
        m = LVEC_R(1.0) - m1;
    } else {
        m1 = LVEC_R(1.0) - m;
    }
    if (!(m >= LVEC_R(0.0)) || !(m1 >= LVEC_R(0.0))) {
        return LVEC_E_RANGE;
    }
    st = lvec_jacobi_init(m, m1, &s.jp, &clamped);
    if (st != LVEC_OK) {
        return st;
    }
    if (clamped) {
        s.flags |= LVEC_A1_F_M1_CLAMP;
        m1 = LVEC_REAL_MIN;
    }
    if (m1 < LVEC_A1_SEP_M1) {
        s.flags |= LVEC_A1_F_NEAR_SEP;
    }
    s.m = m;
    s.m1 = m1;
    s.mc = (s.flags & LVEC_A1_F_ROOTS4) ? m1 : LVEC_R(1.0);
    s.xscale = LVEC_R(2.0) * AB * ba * rho;

    /* anchor phase: (p, q) ~ (-za B, zb A) at zeta = 0 */
    W = zb * s.A - za * s.B;
    gam = (zb * s.A + za * s.B) / W;
    X = x0 * LVEC_R(2.0) * AB * ba / (rho * W * W);
    if (s.flags & LVEC_A1_F_ROOTS4) {
        lvec_real omg = LVEC_R(-4.0) * zb * za * AB / (W * W); /* 1 - gam^2 */
        s0 = X / lvec_sqrt(m1 * (m1 + m * omg));
    } else {
        s0 = X / lvec_sqrt(m1 + m * gam * gam);
    }
    th0 = lvec_jacobi_theta_inv(&s.jp, s0, gam);
    s.t0 = th0 / LVEC_2PI;

    s.period_nu = LVEC_R(4.0) * s.jp.K / rho;
    s.turn_per_nu = rho / (LVEC_R(4.0) * s.jp.K);
    om = LVEC_2PI * s.turn_per_nu; /* turns per orbit */
    if (!lvec_finite(s.period_nu) || !(om < LVEC_R(2147483648.0))) {
        return LVEC_E_RANGE;
    }
    f = om - (lvec_real)(int32_t)om; /* exact */
    hi_r = f * LVEC_R(0x1p32);
    hi_u = (uint32_t)hi_r;
    rem = (hi_r - (lvec_real)hi_u) * LVEC_R(0x1p32);
    lo_u = (uint32_t)rem;
    s.frac_orbit = ((uint64_t)hi_u << 32) | (uint64_t)lo_u;

    {
        const lvec_real chk[8] = {s.A, s.B, s.xscale, s.t0, s.turn_per_nu, za, zb, s.jp.K};
        if (!all_finite(chk, 8)) {
            return LVEC_E_RANGE;
        }
    }
    *sol = s;
    return LVEC_OK;
}

lvec_status lvec_a1_eval(const lvec_a1 *sol, int32_t dN, lvec_real dnu_frac, lvec_real c[3])
{
    uint64_t ph;
    lvec_real t, sn, cn, dn, al, g, p, q, D, zeta, x, y, z, nrm;
    int32_t n;

    if (sol == NULL || c == NULL) {
        return LVEC_E_NULL;
    }
    if (sol->magic != (LVEC_A1_MAGIC ^ LVEC_PRECISION_ID)) {
        return LVEC_E_STATE;
    }
    if (!lvec_finite(dnu_frac)) {
        return LVEC_E_NONFINITE;
    }
    if (lvec_abs(dnu_frac) > LVEC_A1_DNU_MAX) {
        return LVEC_E_RANGE;
    }
    if (sol->flags & LVEC_A1_F_FIXED) {
        c[0] = sol->l0[0];
        c[1] = sol->l0[1];
        c[2] = sol->l0[2];
        return LVEC_OK;
    }

    /* phase in turns: whole orbits in exact fixed point, the rest in real */
    ph = (uint64_t)(int64_t)dN * sol->frac_orbit;
    t = (lvec_real)(uint32_t)(ph >> 32) * LVEC_R(0x1p-32);
#if LVEC_DOUBLE
    t += (lvec_real)(uint32_t)ph * LVEC_R(0x1p-64);
#endif
    t += sol->t0 + dnu_frac * sol->turn_per_nu;
    n = (int32_t)((t >= LVEC_R(0.0)) ? t + LVEC_R(0.5) : t - LVEC_R(0.5));
    t -= (lvec_real)n;

    lvec_jacobi_theta(&sol->jp, LVEC_2PI * t, &sn, &cn, &dn);
    if (sol->flags & LVEC_A1_F_ROOTS4) {
        al = dn;
        g = sol->mc * sn;
    } else {
        al = LVEC_R(1.0);
        g = sn * dn;
    }
    if (cn >= LVEC_R(0.0)) {
        q = al + cn;
        p = sol->mc * sn * sn / q;
    } else {
        p = al - cn;
        q = sol->mc * sn * sn / p;
    }
    D = sol->A * p + sol->B * q;
    zeta = (sol->za * sol->B * q + sol->zb * sol->A * p) / D;
    x = sol->xscale * g / (D * D);
    y = sol->l0[1] + zeta * (sol->w0 + LVEC_R(0.5) * sol->k1 * zeta);
    z = sol->l0[2] + zeta;
    nrm = LVEC_R(1.0) / lvec_sqrt(x * x + y * y + z * z);
    c[0] = x * nrm;
    c[1] = y * nrm;
    c[2] = z * nrm;
    return LVEC_OK;
}
