/*
 * model/a1.c - closed-form motion of l under the a0 + a1 cos(eps) torque.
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
 * is exact integer arithmetic for any dN (orbit/phase.c, lvec_turn_frac, the
 * helper the a0 rotation uses too).
 *
 * Setup is validate-then-write: lvec_a1_libration finds the libration
 * interval (the roots; it cannot fail), lvec_a1_plan_of the reduction, the
 * parameter and the anchor phase's inputs, and checks that every one is
 * representable (all that can fail); lvec_a1_write then fills the state's a1
 * block from the plan and cannot fail, so a refused init or re-anchor leaves
 * the caller's state as it was without a copy of it.
 *
 * Errors measured (test/test_a1.c, against long-double Gauss-Legendre
 * integration of the ODE in the inertial frame; table in docs/a1.md):
 *   binary64, 100 orbits: <= 2.2e-12 away from separatrices (typically 1e-13),
 *     <= 3.1e-9 within dH = 1e-5 of one (the problem's own eps-conditioning
 *     there is 2e-9); |l| - 1 <= 2.2e-16.
 *   binary32, 10 orbits: <= 1.7e-5 typical, 2.0e-4 on an orbit grazing a
 *     saddle (eps-conditioning 2e-5).
 * Constants: 2^32 = 0x1p32, 2^-32 = 0x1p-32, 2^-64 = 0x1p-64.
 */
/* (i + k)! / i!: coefficient i of the k-th derivative of P is e[i + k] times
 * this (k <= 3, i <= 4 - k). */
static const lvec_real lvec_a1_dfact[4][5] = {{LVEC_R(1.0), LVEC_R(1.0), LVEC_R(1.0), LVEC_R(1.0), LVEC_R(1.0)},
                                              {LVEC_R(1.0), LVEC_R(2.0), LVEC_R(3.0), LVEC_R(4.0), LVEC_R(0.0)},
                                              {LVEC_R(2.0), LVEC_R(6.0), LVEC_R(12.0), LVEC_R(0.0), LVEC_R(0.0)},
                                              {LVEC_R(6.0), LVEC_R(24.0), LVEC_R(0.0), LVEC_R(0.0), LVEC_R(0.0)}};

/* The k-th derivative of the quartic P = sum e[i] t^i at t (Horner, its
 * coefficients formed on the way: no arrays of them on the stack). */
static lvec_real lvec_a1_dpoly(const lvec_real e[5], int k, lvec_real t)
{
    const int deg = 4 - k;
    /* cppcheck-suppress ctuArrayIndex ; false positive: e has 5 elements, read up to e[4] */
    lvec_real r = e[4] * lvec_a1_dfact[k][deg];
    int i;
    for (i = deg - 1; i >= 0; i--) { /* bound: deg <= 4 */
        r = r * t + e[i + k] * lvec_a1_dfact[k][i];
    }
    return r;
}

/*
 * Real roots of P^(k), the k-th derivative of the quartic e, on [lo, hi],
 * given the sorted roots crit[0..nc-1] of P^(k+1) (so P^(k) is monotone
 * between them). A root is reported for every piece with a strict sign
 * change (bisection) or a zero at its left end. Returns the count
 * (<= nc + 1), sorted.
 */
static int lvec_a1_roots_in(const lvec_real e[5], int k, lvec_real lo, lvec_real hi,
                    const lvec_real *crit, int nc, lvec_real *out)
{
    int i, j, n = 0;
    for (i = 0; i <= nc; i++) { /* bound: nc <= 2 (the roots of a cubic's derivative) */
        lvec_real a = (i == 0) ? lo : crit[i - 1];
        lvec_real b = (i == nc) ? hi : crit[i];
        lvec_real fa = lvec_a1_dpoly(e, k, a);
        lvec_real fb = lvec_a1_dpoly(e, k, b);
        if (fa == LVEC_R(0.0)) {
            out[n++] = a;
        } else if (fb != LVEC_R(0.0) && ((fa < LVEC_R(0.0)) != (fb < LVEC_R(0.0)))) {
            for (j = 0; j < LVEC_A1_BISECT; j++) { /* bound: LVEC_A1_BISECT */
                lvec_real mid = LVEC_R(0.5) * (a + b);
                if ((lvec_a1_dpoly(e, k, mid) < LVEC_R(0.0)) == (fa < LVEC_R(0.0))) {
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
static lvec_real lvec_a1_edge(const lvec_real *e, lvec_real pin, lvec_real pout)
{
    int j;
    for (j = 0; j < LVEC_A1_BISECT; j++) { /* bound: LVEC_A1_BISECT */
        lvec_real mid = LVEC_R(0.5) * (pin + pout);
        if (lvec_a1_dpoly(e, 0, mid) >= LVEC_R(0.0)) {
            pin = mid;
        } else {
            pout = mid;
        }
    }
    return pin;
}

/* Libration limits za <= 0 <= zb of P (P(0) >= 0) within [lo, hi]. */
static void lvec_a1_limits(const lvec_real e[5], lvec_real lo, lvec_real hi, lvec_real *za,
                   lvec_real *zb)
{
    /* t: the breakpoints below; before them, the roots of the third
     * derivative (t[0]) and of the second (t[1..2]), which only the search
     * for the roots of the first reads */
    lvec_real r1[3], t[6];
    int n3, n2, n1, nt = 0, i, i0;

    n3 = lvec_a1_roots_in(e, 3, lo, hi, NULL, 0, &t[0]);
    n2 = lvec_a1_roots_in(e, 2, lo, hi, &t[0], n3, &t[1]);
    n1 = lvec_a1_roots_in(e, 1, lo, hi, &t[1], n2, r1);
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
        if (lvec_a1_dpoly(e, 0, t[i + 1]) < LVEC_R(0.0)) {
            *zb = lvec_a1_edge(e, t[i], t[i + 1]);
            break;
        }
    }
    *za = lo;
    for (i = i0; i > 0; i--) { /* bound: nt <= 6 */
        if (lvec_a1_dpoly(e, 0, t[i - 1]) < LVEC_R(0.0)) {
            *za = lvec_a1_edge(e, t[i], t[i - 1]);
            break;
        }
    }
}


/* num / den for num >= 0, den >= 0, or 2 when the quotient would be 2 or more
 * (also for den = 0 after underflow at S = REAL_MIN): no division by zero,
 * no overflow. Either value > 1 leads to the same outcome below (m > 1 gives
 * m1 < 0, LVEC_E_RANGE; m1 > 1 is replaced by 1 - m). */
static lvec_real lvec_a1_ratio_cap2(lvec_real num, lvec_real den)
{
    return (num < LVEC_R(2.0) * den) ? num / den : LVEC_R(2.0);
}

/** Native m1 below which LVEC_A1_F_NEAR_SEP is set (K > 3.7: the motion's
 *  sensitivity to the anchor grows like 1/m1; exactly on a separatrix the
 *  anchor's rounding alone leaves m1 ~ 1e-3 in binary64). */
#define LVEC_A1_SEP_M1 LVEC_R(1.0e-2)

/* Flag bits of the a1 block */
#define LVEC_A1_F_ROOTS4 0x01u   /**< P has four real roots (else two, or degree 2) */
#define LVEC_A1_F_FIXED 0x04u    /**< relative equilibrium: l is constant */
#define LVEC_A1_F_NEAR_SEP 0x08u /**< native m1 < LVEC_A1_SEP_M1: near a separatrix */

/** What lvec_a1_plan_of finds: every input of the a1 block, checked. */
typedef struct {
    lvec_real l0[3];           /* [-] anchor l in (tau, n, e_r), normalised */
    lvec_real k1, w0, za, zb;  /* [-] */
    lvec_real A, B, m, m1, mc; /* [-] */
    lvec_real xscale, rho;     /* [-] */
    lvec_real s0, gam;         /* [-] inputs of the anchor phase (theta_inv) */
    lvec_real agm;             /* [-] pi / (2 K(m)) */
    lvec_real K;               /* [-] K(m) */
    lvec_real turns;           /* [turn/orbit] 2 pi / period */
    uint32_t flags;            /* LVEC_A1_F_* */
} lvec_a1_plan;

/* The quartic P(zeta) = sum e[i] zeta^i about the anchor, and the anchor
 * normalised (l0) with w0 = k0 + k1 z0. */
static void lvec_a1_quartic(lvec_real k0, lvec_real k1, const lvec_real c0[3], lvec_real l0[3],
                            lvec_real *w0, lvec_real e[5])
{
    const lvec_real nrm = lvec_sqrt(lvec_dot3(c0, c0));
    const lvec_real y0 = c0[1] / nrm, z0 = c0[2] / nrm;
    /* an x0 whose square underflows is no motion the quartic can see (P(0) =
     * x0^2 = 0): it is taken as 0, so that the anchor, which may then sit at
     * a relative equilibrium, is the prediction at the anchor */
    const lvec_real xr = c0[0] / nrm;
    const lvec_real x0 = (xr * xr == LVEC_R(0.0)) ? LVEC_R(0.0) : xr;
    const lvec_real w = k0 + k1 * z0;
    l0[0] = x0;
    l0[1] = y0;
    l0[2] = z0;
    *w0 = w;
    e[0] = x0 * x0;
    e[1] = LVEC_R(-2.0) * (z0 + y0 * w);
    e[2] = -(LVEC_R(1.0) + w * w + k1 * y0);
    e[3] = -k1 * w;
    e[4] = LVEC_R(-0.25) * k1 * k1;
}

/*
 * The libration interval [zab[0], zab[1]] = [za, zb] of the solution through
 * c0 (the first step of a plan, the deep one: three root searches). Its own
 * call, so that its stack is not held while the plan is (state/build.c).
 */
static LVEC_COLD void lvec_a1_libration(lvec_real k0, lvec_real k1, const lvec_real c0[3],
                                        lvec_real zab[2])
{
    lvec_real l0[3], w0, e[5];
    lvec_a1_quartic(k0, k1, c0, l0, &w0, e);
    lvec_a1_limits(e, LVEC_R(-1.0) - l0[2], LVEC_R(1.0) - l0[2], &zab[0], &zab[1]);
}

/* A relative equilibrium: l stays where it is. */
static void lvec_a1_plan_fixed(lvec_a1_plan *p)
{
    p->flags |= LVEC_A1_F_FIXED;
    p->m = LVEC_R(0.0);
    p->m1 = LVEC_R(1.0);
    p->mc = LVEC_R(1.0);
    p->xscale = LVEC_R(0.0);
    p->rho = LVEC_R(0.0);
    p->s0 = LVEC_R(0.0);
    p->gam = LVEC_R(1.0);
    {
        lvec_real s_unused;
        lvec_ellip_agm(LVEC_R(0.0), LVEC_R(1.0), &p->agm, &s_unused);
    }
    p->K = LVEC_PI_2 / p->agm;
    p->turns = LVEC_R(0.0);
}

/* The parameter m, m1 and rho from Q's values at the ends (LVEC_E_RANGE if
 * m or m1 is not in [0, 1]). */
static LVEC_COLD lvec_status lvec_a1_param(lvec_a1_plan *p, lvec_real AB, lvec_real Qt, lvec_real dl)
{
    const lvec_real ba = p->zb - p->za;
    lvec_real S, m, m1;
    /* Q > 0 at both ends of [za, zb] and q2 = k1^2/4 > 0: real roots of Q lie
     * on one side of the interval, where Qt > 0. dl > 0 with Qt < 0 is
     * rounding on the separatrix: there Q has no real roots. */
    const lvec_real dlq = (dl > LVEC_R(0.0) && Qt < LVEC_R(0.0)) ? LVEC_R(0.0) : dl;
    S = (Qt >= LVEC_R(0.0)) ? AB + Qt : -ba * ba * dlq / (LVEC_R(4.0) * (AB - Qt));
    if (!(S >= LVEC_REAL_MIN)) {
        S = LVEC_REAL_MIN; /* on the separatrix (or rounding past it) */
    }
    if (dlq <= LVEC_R(0.0)) {
        m1 = S / (LVEC_R(2.0) * AB);
        m = lvec_a1_ratio_cap2(-ba * ba * dlq, LVEC_R(8.0) * AB * S);
        p->rho = lvec_sqrt(AB);
    } else {
        p->flags |= LVEC_A1_F_ROOTS4;
        m1 = lvec_a1_ratio_cap2(LVEC_R(2.0) * AB, S);
        m = lvec_a1_ratio_cap2(ba * ba * dlq, LVEC_R(4.0) * S * S);
        p->rho = lvec_sqrt(LVEC_R(0.5) * S);
    }
    /* the smaller one by its own formula, the other as its complement */
    if (m1 <= LVEC_R(0.5)) {
        m = LVEC_R(1.0) - m1;
    } else {
        m1 = LVEC_R(1.0) - m;
    }
    if (!(m >= LVEC_R(0.0)) || !(m1 >= LVEC_R(0.0)) || !(m <= LVEC_R(1.0))) {
        return LVEC_E_RANGE;
    }
    if (m1 < LVEC_REAL_MIN) {
        m1 = LVEC_REAL_MIN; /* on the separatrix: K finite, the largest the build holds */
    }
    if (m1 < LVEC_A1_SEP_M1) {
        p->flags |= LVEC_A1_F_NEAR_SEP;
    }
    p->m = m;
    p->m1 = m1;
    p->mc = ((p->flags & LVEC_A1_F_ROOTS4) != 0u) ? m1 : LVEC_R(1.0);
    p->xscale = LVEC_R(2.0) * AB * ba * p->rho;
    return LVEC_OK;
}

/* The inputs of the anchor phase and the period (LVEC_E_RANGE if any is not
 * representable). */
static LVEC_COLD lvec_status lvec_a1_phase(lvec_a1_plan *p)
{
    const lvec_real AB = p->A * p->B;
    const lvec_real ba = p->zb - p->za;
    const lvec_real W = p->zb * p->A - p->za * p->B; /* > 0: za <= 0 <= zb, ba > 0 */
    lvec_real X, s;
    p->gam = (p->zb * p->A + p->za * p->B) / W;
    X = p->l0[0] * LVEC_R(2.0) * AB * ba / (p->rho * W * W);
    if ((p->flags & LVEC_A1_F_ROOTS4) != 0u) {
        const lvec_real omg = LVEC_R(-4.0) * p->zb * p->za * AB / (W * W); /* 1 - gam^2 */
        p->s0 = X / lvec_sqrt(p->m1 * (p->m1 + p->m * omg));
    } else {
        p->s0 = X / lvec_sqrt(p->m1 + p->m * p->gam * p->gam);
    }
    lvec_ellip_agm(LVEC_R(1.0) - p->m1, p->m1, &p->agm, &s);
    p->K = LVEC_PI_2 / p->agm;
    p->turns = LVEC_2PI * (p->rho / (LVEC_R(4.0) * p->K)); /* turns per orbit */
    {
        const lvec_real chk[9] = {p->A, p->B, p->xscale, p->s0, p->gam, p->za, p->zb, p->K,
                                  p->turns};
        if (!lvec_all_finite(chk, 9) ||
            !(p->turns < LVEC_R(2147483648.0)) || !(LVEC_R(4.0) * p->K / p->rho <= LVEC_REAL_MAX)) {
            return LVEC_E_RANGE;
        }
    }
    return LVEC_OK;
}

/*
 * Plan the solution through c0 = l at the anchor in (tau, n, e_r) (|c0| = 1
 * to rounding), |k0|, |k1| <= LVEC_KAPPA_MAX, given its libration interval
 * zab from lvec_a1_libration on the same arguments. LVEC_OK or LVEC_E_RANGE (an
 * internal quantity not representable). Fixed cost: one AGM (the root
 * brackets, at most 8 of LVEC_A1_BISECT steps, are lvec_a1_libration's).
 */
static LVEC_COLD lvec_status lvec_a1_plan_of(lvec_real k0, lvec_real k1, const lvec_real c0[3],
                                             const lvec_real zab[2], lvec_a1_plan *p)
{
    lvec_real e[5], q0, q1, q2, A2, B2, AB, Qt, dl, ba;
    lvec_status rc;
    p->flags = 0u;
    p->k1 = k1;
    p->za = zab[0];
    p->zb = zab[1];
    lvec_a1_quartic(k0, k1, c0, p->l0, &p->w0, e);
    ba = p->zb - p->za;
    /* Q = P / ((zeta - za)(zb - zeta)), by division from the top */
    q2 = -e[4];
    q1 = (p->za + p->zb) * q2 - e[3];
    q0 = (p->za + p->zb) * q1 - p->za * p->zb * q2 - e[2];
    /* The deflated q0 cancels when x0^2 is small against its terms (an
     * anchor next to a saddle of the averaged motion), and its sign then
     * decides the branch below. Q(0) = P(0) / (-za zb) = x0^2 / (-za zb) is
     * exact but for the rounding of za and zb (a few eps absolute, so a
     * relative eps/|za| + eps/|zb|); the deflation's is eps times its terms
     * over |q0|. The smaller one is taken. */
    if (p->za < LVEC_R(0.0) && p->zb > LVEC_R(0.0) &&
        lvec_abs(q0) * (p->zb - p->za) <
            (-p->za * p->zb) * (lvec_abs(p->za * p->zb * q2) + lvec_abs(e[2]) + lvec_abs((p->za + p->zb) * q1))) {
        q0 = e[0] / (-p->za * p->zb);
    }
    A2 = q0 + p->za * (q1 + p->za * q2);
    B2 = q0 + p->zb * (q1 + p->zb * q2);
    p->A = lvec_sqrt((A2 < LVEC_REAL_MIN) ? LVEC_REAL_MIN : A2);
    p->B = lvec_sqrt((B2 < LVEC_REAL_MIN) ? LVEC_REAL_MIN : B2);
    AB = p->A * p->B;
    Qt = q0 + LVEC_R(0.5) * (p->za + p->zb) * q1 + p->za * p->zb * q2;
    dl = q1 * q1 - LVEC_R(4.0) * q0 * q2;
    if ((p->l0[0] == LVEC_R(0.0) && e[1] == LVEC_R(0.0)) || !(ba > LVEC_EPS * LVEC_EPS)) {
        lvec_a1_plan_fixed(p);
        return LVEC_OK;
    }
    rc = lvec_a1_param(p, AB, Qt, dl);
    if (rc != LVEC_OK) {
        return rc;
    }
    return lvec_a1_phase(p);
}

/* The a1 block from a plan (cannot fail). */
static LVEC_COLD void lvec_a1_write(const lvec_a1_plan *p, lvec_a1blk *b)
{
    b->flags = p->flags;
    b->spare = 0u;
    b->l0[0] = p->l0[0];
    b->l0[1] = p->l0[1];
    b->l0[2] = p->l0[2];
    b->k1 = p->k1;
    b->w0 = p->w0;
    b->za = p->za;
    b->zb = p->zb;
    b->A = p->A;
    b->B = p->B;
    b->mc = p->mc;
    b->xscale = p->xscale;
    b->m1 = p->m1;
    lvec_jacobi_init(p->m, p->m1, p->agm, &b->jp);
    if ((p->flags & LVEC_A1_F_FIXED) != 0u) {
        b->t0 = LVEC_R(0.0);
        b->turn_per_nu = LVEC_R(0.0);
        b->frac_orbit = 0u;
    } else {
        b->t0 = lvec_jacobi_theta_inv(&b->jp, p->s0, p->gam) / LVEC_2PI;
        b->turn_per_nu = p->rho / (LVEC_R(4.0) * p->K);
        b->frac_orbit = lvec_turn_q64(p->turns);
    }
}

/* The period of l(nu) of a plan [rad]; 0 for a relative equilibrium. */
static lvec_real lvec_a1_period(const lvec_a1_plan *p)
{
    return ((p->flags & LVEC_A1_F_FIXED) != 0u) ? LVEC_R(0.0) : LVEC_R(4.0) * p->K / p->rho;
}

/*
 * l in (tau, n, e_r) after Delta nu = 2 pi dN + d from the anchor, |d| < 2 pi.
 * Fixed cost, any dN. c is unit to rounding.
 */
static void lvec_a1_eval(const lvec_a1blk *sol, int32_t dN, lvec_real d, lvec_real c[3])
{
    lvec_real t, sn, cn, dn, al, g, p, q, D, zeta, x, y, z, nrm;
    int32_t n;
    if ((sol->flags & LVEC_A1_F_FIXED) != 0u) {
        c[0] = sol->l0[0];
        c[1] = sol->l0[1];
        c[2] = sol->l0[2];
        return;
    }
    /* phase in turns: whole orbits in exact fixed point, the rest in real */
    t = lvec_turn_frac(dN, sol->frac_orbit) + (sol->t0 + d * sol->turn_per_nu);
    n = (int32_t)((t >= LVEC_R(0.0)) ? t + LVEC_R(0.5) : t - LVEC_R(0.5));
    t -= (lvec_real)n;

    lvec_jacobi_theta(&sol->jp, LVEC_2PI * t, &sn, &cn, &dn);
    if ((sol->flags & LVEC_A1_F_ROOTS4) != 0u) {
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
}
