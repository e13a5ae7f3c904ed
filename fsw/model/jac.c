/*
 * model/jac.c - the solution with its derivatives: c1 = l after
 * Delta nu = 2 pi dN + d from c0, both in the frame turning with the Sun
 * line (tau, n, e_r), and J_j = d c1 / d x_j for x = (d1, d2, kappa0,
 * kappa1), d1, d2 [rad] on the tangent plane of c0 along
 * lvec_tangent_basis(c0). lvec_*_predict_jac (api/jac.c) runs it from a
 * state's anchor, the estimator (est/est.c) from its epoch. Derivation and
 * checks: docs/estimation.md.
 *
 * Closed form (kappa1 = 0). l turns rigidly: c1 = R c0, R the rotation about
 * w_hat = (0, -1, kappa0)/W by phi = W Delta nu, W = |Omega| =
 * sqrt(1 + kappa0^2), its phase reduced over whole orbits exactly as the
 * prediction's (model/rotation.c, orbit/phase.c). With K = [w_hat]x,
 * s = sin phi, C = 1 - cos phi (formed without cancellation at small phi):
 *   J_1 = R b1, J_2 = R b2;
 *   J_3 = D c0, D = phi' (cos phi K + s K^2) + s [u]x + C (u w_hat^T + w_hat u^T),
 *         u = d w_hat / d kappa0 = (0, kappa0, 1)/W^3, phi' = kappa0 Delta nu / W
 *         with the whole Delta nu: the column grows secularly, which is what
 *         makes kappa0 observable;
 *   J_4 = R g / W, g = int_0^Phi (q.c0) (q x c0) dpsi, Phi = W Delta nu,
 *         q(psi) = R(-psi) e_z = qA + qB cos psi - qC sin psi (qA = w_hat (w_hat.e_z),
 *         qB = e_z - qA, qC = w_hat x e_z): the variational equation of kappa1
 *         at kappa1 = 0, z' = Omega x z + c_z (e_z x c), solved in the frame
 *         that turns with R; the integrand is a trigonometric polynomial of
 *         degree 2 in psi, so g has six terms.
 * Splitting (kappa1 != 0, LVEC_WITH_A1). Omega x c = Omega0 x c + kappa1 c_z
 * (e_z x c), both parts exact rotations: A(h) the one above, B(h) about e_z by
 * alpha = kappa1 h c_z (c_z is constant under B). Strang: S(h) =
 * A(h/2) B(h) A(h/2), n substeps h = Delta nu / n, the two half steps that
 * meet between substeps taken as one A(h) (its sine and cosine from the
 * half step's); exact for kappa1 = 0, second order, |c| kept to rounding.
 * Its derivatives are those of the discrete map (the chain rule through
 * every factor), so the estimator linearises exactly the propagation it
 * uses:
 *   A: J_j <- R J_j, J_3 <- R J_3 + D c (c before the rotation);
 *   B: J_j <- Rz(alpha) J_j + dalpha_j (e_z x B c),
 *      dalpha_j = kappa1 h (J_j)_z (+ h c_z for J_4).
 * Local error below 0.1 |kappa1| (1 + kappa0^2 + kappa1^2) h^3, largest
 * with kappa0 and kappa1 near 0 (test/test_jac.c measures the ratio on
 * random cases over |kappa| <= 1000); n is the smallest count with
 * 0.1 |kappa1| (1 + kappa0^2 + kappa1^2) h^3 <= 6e-8 (half an ulp of 1 in
 * float), |kappa1| h <= pi/4 and, with the kappa1 column, W1 h <= 0.04, W1 =
 * 1 + |kappa0| + |kappa1| (that column's relative error ~0.06 (W1 h)^2 <=
 * 1e-4), at most LVEC_SPLIT_NMAX (LVEC_JAC_F_COARSE beyond).
 * Loop bounds: LVEC_SPLIT_NMAX substeps (and as many tries of the count),
 * 4 columns, 3 components.
 */

/* Modes of lvec_jac_prop. */
#define LVEC_PROP_SPLIT 0x1u /* the splitting (needed when kappa1 != 0) */
#define LVEC_PROP_K1 0x2u    /* the kappa1 column */

/** Largest substep count of the splitting, and its largest |Delta nu| [rad]. */
#define LVEC_SPLIT_NMAX 64u
#define LVEC_SPLIT_HMAX LVEC_R(64.0)
/* the substep rule (see the top) */
#define LVEC_SPLIT_TOL LVEC_R(6.0e-8)
#define LVEC_SPLIT_C LVEC_R(0.1)
#define LVEC_SPLIT_HVAR LVEC_R(0.04)
/* largest W |Delta nu| / 2 of a splitting propagation: the half step's
 * phase stays well inside lvec_sincos's domain */
#define LVEC_SPLIT_PHI_MAX LVEC_R(1000.0)
#define LVEC_PI_4 LVEC_R(0.785398163397448309616)

/* The tangent basis of the error state at a unit c: b1 from the axis of the
 * smallest |c_i| (the first on ties) made orthogonal to c, b2 = c x b1.
 * 1 - c_m^2 >= 2/3: the normalisation divides by at least 0.8. */
static void lvec_tangent_basis(const lvec_real c[3], lvec_real b1[3], lvec_real b2[3])
{
    /* on locals: the outputs cannot be read back through c (the callers
     * pass three distinct vectors) */
    const lvec_real cx = c[0], cy = c[1], cz = c[2];
    int m = 0;
    lvec_real cm = cx, x, y, z, inv;
    if (lvec_abs(cy) < lvec_abs(cx)) {
        m = 1;
        cm = cy;
    }
    if (lvec_abs(cz) < lvec_abs(cm)) {
        m = 2;
        cm = cz;
    }
    x = -cm * cx;
    y = -cm * cy;
    z = -cm * cz;
    if (m == 0) {
        x += LVEC_R(1.0);
    } else if (m == 1) {
        y += LVEC_R(1.0);
    } else {
        z += LVEC_R(1.0);
    }
    inv = LVEC_R(1.0) / lvec_sqrt(x * x + y * y + z * z);
    x *= inv;
    y *= inv;
    z *= inv;
    b1[0] = x;
    b1[1] = y;
    b1[2] = z;
    b2[0] = cy * z - cz * y;
    b2[1] = cz * x - cx * z;
    b2[2] = cx * y - cy * x;
}

/* 1 - cos x from s = sin x, c = cos x: s^2 / (1 + c) where c > 0 (no
 * cancellation at small x), 1 - c otherwise. */
static lvec_real lvec_one_minus_cos(lvec_real s, lvec_real c)
{
    return (c > LVEC_R(0.0)) ? s * s / (LVEC_R(1.0) + c) : LVEC_R(1.0) - c;
}

/* The rotation about w_hat = (0, wy, wz) by phi, R = I + s K + C K^2, and its
 * kappa0-derivative D (see the top), as the eight scalars they are made of
 * (w_hat and u have no tau component). */
typedef struct {
    lvec_real s, C;   /* [-] sin phi, 1 - cos phi */
    lvec_real wy, wz; /* [-] w_hat */
    lvec_real uy, uz; /* [-] d w_hat / d kappa0 */
    lvec_real dc, ds; /* [-] phi' cos phi, phi' sin phi */
} lvec_jrot;

/* W = sqrt(1 + k0^2); |phi| within lvec_sincos's domain (the callers). */
static void lvec_jrot_build(lvec_real k0, lvec_real W, lvec_real phi, lvec_real dphi, lvec_jrot *r)
{
    const lvec_real iW = LVEC_R(1.0) / W;
    lvec_real c;
    lvec_sincos(phi, &r->s, &c);
    r->C = lvec_one_minus_cos(r->s, c);
    r->wy = -iW;
    r->wz = k0 * iW;
    r->uz = iW * iW * iW;
    r->uy = k0 * r->uz;
    r->dc = dphi * c;
    r->ds = dphi * r->s;
}

#if LVEC_WITH_A1
/* r, the rotation by phi with phi' = dphi, made the one by 2 phi (the
 * splitting's A(h) = A(h/2)^2, whose D(h) = D R + R D is the derivative of
 * the rotation by 2 phi): sin 2phi = 2 s cos phi, 1 - cos 2phi = 2 s^2 (no
 * cancellation), phi' doubled; the axis and u stay. */
static void lvec_jrot_double(lvec_jrot *r, lvec_real dphi)
{
    const lvec_real d2 = LVEC_R(2.0) * dphi, s = r->s;
    r->s = LVEC_R(2.0) * s * (LVEC_R(1.0) - r->C);
    r->C = LVEC_R(2.0) * s * s;
    r->dc = d2 * (LVEC_R(1.0) - r->C);
    r->ds = d2 * r->s;
}
#endif

/* v <- R v = v + s (w_hat x v) + C (w_hat (w_hat . v) - v) */
static LVEC_HOT void lvec_jrot_apply(const lvec_jrot *r, lvec_real v[3])
{
    const lvec_real s = r->s, C = r->C, wy = r->wy, wz = r->wz;
    const lvec_real x = v[0], y = v[1], z = v[2];
    const lvec_real a = wy * y + wz * z;
    v[0] = x + (s * (wy * z - wz * y) - C * x);
    v[1] = y + (s * (wz * x) + C * (wy * a - y));
    v[2] = z + (C * (wz * a - z) - s * (wy * x));
}

/* out = D v */
static LVEC_HOT void lvec_jrot_dk(const lvec_jrot *r, const lvec_real v[3], lvec_real out[3])
{
    const lvec_real s = r->s, C = r->C, wy = r->wy, wz = r->wz, uy = r->uy, uz = r->uz;
    const lvec_real dc = r->dc, ds = r->ds;
    const lvec_real x = v[0], y = v[1], z = v[2];
    const lvec_real a = wy * y + wz * z, b = uy * y + uz * z;
    out[0] = dc * (wy * z - wz * y) - ds * x + s * (uy * z - uz * y);
    out[1] = (dc * wz + s * uz) * x + ds * (wy * a - y) + C * (uy * a + wy * b);
    out[2] = ds * (wz * a - z) + C * (uz * a + wz * b) - (dc * wy + s * uy) * x;
}

/* The kappa1 column at kappa1 = 0 before the rotation: g / W (see the top),
 * for the rotation r by Phi (its s, C) and the whole Phi = W Delta nu. A
 * frame of its own: its locals do not add to the splitting's path. */
static LVEC_COLD void lvec_jac_k1_closed(const lvec_jrot *r, lvec_real W, lvec_real Phi, const lvec_real c0[3],
                               lvec_real g[3])
{
    const lvec_real wy = r->wy, wz = r->wz, s = r->s;
    const lvec_real cphi = LVEC_R(1.0) - r->C;
    /* q.c0 = a + b cos psi - cc sin psi */
    const lvec_real a = wz * (wy * c0[1] + wz * c0[2]);
    const lvec_real b = c0[2] - a;
    const lvec_real cc = wy * c0[0];
    /* the integrals of 1, cos, sin, cos^2, cos sin, sin^2 over [0, Phi] */
    const lvec_real i1 = Phi, ic = s, is = r->C;
    const lvec_real icc = LVEC_R(0.5) * (Phi + s * cphi), iss = LVEC_R(0.5) * (Phi - s * cphi);
    const lvec_real ics = LVEC_R(0.5) * s * s;
    /* q x c0 = X + Y cos psi - Z sin psi: X = qA x c0 = wz (w_hat x c0),
     * Y = e_z x c0 - X, Z = qC x c0 = wy (e_x x c0) */
    const lvec_real X[3] = {wz * (wy * c0[2] - wz * c0[1]), wz * (wz * c0[0]), -wz * (wy * c0[0])};
    const lvec_real ez[3] = {-c0[1], c0[0], LVEC_R(0.0)};
    const lvec_real Z[3] = {LVEC_R(0.0), -wy * c0[2], wy * c0[1]};
    const lvec_real iW = LVEC_R(1.0) / W;
    int i;
    for (i = 0; i < 3; i++) { /* bound: 3 */
        const lvec_real Y = ez[i] - X[i];
        g[i] = iW * (a * X[i] * i1 + (a * Y + b * X[i]) * ic - (a * Z[i] + cc * X[i]) * is +
                     b * Y * icc - (b * Z[i] + cc * Y) * ics + cc * Z[i] * iss);
    }
}

/** What lvec_jac_prop gives. */
typedef struct {
    lvec_real c[3];    /* [-] c1: l at the end in (tau, n, e_r) */
    lvec_real J[4][3]; /* [-] d c1 / d (d1, d2, kappa0, kappa1), same frame */
    uint32_t nsub;     /* substeps of the splitting (0: closed form) */
    uint32_t flags;    /* LVEC_JAC_F_* */
} lvec_jprop;

#if LVEC_WITH_A1
/* Step A(h/2) or A(h) (r) of the splitting on c and its columns (o->c,
 * o->J); the kappa0 column takes D c with c before the rotation. first: the
 * first half step, where the kappa columns are still zero. */
static void lvec_split_half(const lvec_jrot *r, lvec_jprop *o, bool k1col, bool first)
{
    lvec_real d[3];
    lvec_jrot_dk(r, o->c, d);
    if (first) {
        o->J[2][0] = d[0];
        o->J[2][1] = d[1];
        o->J[2][2] = d[2];
    } else {
        lvec_jrot_apply(r, o->J[2]);
        o->J[2][0] += d[0];
        o->J[2][1] += d[1];
        o->J[2][2] += d[2];
        if (k1col) {
            lvec_jrot_apply(r, o->J[3]);
        }
    }
    lvec_jrot_apply(r, o->c);
    lvec_jrot_apply(r, o->J[0]);
    lvec_jrot_apply(r, o->J[1]);
}

/* Column v through the kick: v <- Rz(alpha) v + da (e_z x B c), (cx, cy) =
 * B c, C = 1 - cos alpha, s = sin alpha. */
static LVEC_HOT void lvec_kick_col(lvec_real v[3], lvec_real s, lvec_real C, lvec_real da, lvec_real cx,
                                   lvec_real cy)
{
    const lvec_real jx = v[0], jy = v[1];
    v[0] = jx - (C * jx + s * jy) - da * cy;
    v[1] = jy + (s * jx - C * jy) + da * cx;
}

/* Kick B(h): the rotation about e_z by alpha = k1 h c_z, |alpha| <= pi/4
 * (plus rounding: lvec_sincos beyond LVEC_SINCOS_SMALL). A frame of its
 * own: inlined twice, its locals made lvec_jac_prop's frame the deepest
 * part of the estimator's stack. */
static LVEC_COLD void lvec_split_kick(lvec_real k1, lvec_real h, lvec_jprop *o, bool k1col)
{
    const lvec_real kh = k1 * h;
    const lvec_real al = kh * o->c[2];
    lvec_real *c = o->c;
    lvec_real s, co, C, cx, cy;
    if (lvec_abs(al) <= LVEC_SINCOS_SMALL) {
        lvec_sincos_small(al, &s, &co);
    } else {
        lvec_sincos_call(al, &s, &co);
    }
    C = lvec_one_minus_cos(s, co);
    cx = c[0] - (C * c[0] + s * c[1]);
    cy = c[1] + (s * c[0] - C * c[1]);
    c[0] = cx;
    c[1] = cy;
    lvec_kick_col(o->J[0], s, C, kh * o->J[0][2], cx, cy);
    lvec_kick_col(o->J[1], s, C, kh * o->J[1][2], cx, cy);
    lvec_kick_col(o->J[2], s, C, kh * o->J[2][2], cx, cy);
    if (k1col) {
        lvec_kick_col(o->J[3], s, C, kh * o->J[3][2] + h * c[2], cx, cy);
    }
}

/* The substep count of the splitting over |Delta nu| = a (see the top);
 * *coarse when it was capped at LVEC_SPLIT_NMAX. (The kick's own bound,
 * |kappa1| h <= pi/4, follows from the first rule, 1 + kappa0^2 + kappa1^2
 * >= kappa1^2: the caller checks it for a count it is given or capped.) */
static uint32_t lvec_split_count(lvec_real k0, lvec_real k1, lvec_real a, bool k1col, bool *coarse)
{
    const lvec_real ak1 = lvec_abs(k1);
    const lvec_real W1 = LVEC_R(1.0) + lvec_abs(k0) + ak1;
    const lvec_real X = LVEC_SPLIT_C * ak1 * (LVEC_R(1.0) + k0 * k0 + k1 * k1) * a * a * a;
    const lvec_real Y = k1col ? W1 * a : LVEC_R(0.0);
    uint32_t n;
    lvec_real rn = LVEC_R(1.0);
    for (n = 1u; n < LVEC_SPLIT_NMAX; n++) { /* bound: LVEC_SPLIT_NMAX */
        rn = (lvec_real)n;
        if (rn * rn * rn * LVEC_SPLIT_TOL >= X && rn * LVEC_SPLIT_HVAR >= Y) {
            return n;
        }
    }
    rn = (lvec_real)n;
    *coarse = !(rn * rn * rn * LVEC_SPLIT_TOL >= X) || !(rn * LVEC_SPLIT_HVAR >= Y);
    return n;
}
#endif

/*
 * c1 and J (turning frame at the end) from the unit c0 over Delta nu =
 * 2 pi dN + d (|d| < 2 pi), |k0| <= LVEC_KAPPA_MAX, in the mode's way: the
 * closed form when kappa1 = 0 and LVEC_PROP_SPLIT is not asked for, else the
 * splitting with nreq substeps (0: the rule above); the kappa1 column with
 * LVEC_PROP_K1 (else 0). The tangent basis of c0 into b (unless NULL).
 * LVEC_OK, or LVEC_E_RANGE (the splitting beyond its range, or kappa1 != 0
 * in a build without it); *o is complete on LVEC_OK only.
 */
static lvec_status lvec_jac_prop(lvec_real k0, lvec_real k1, uint32_t mode, uint32_t nreq,
                                 const lvec_real c0[3], int32_t dN, lvec_real d, lvec_real (*b)[3],
                                 lvec_jprop *o)
{
    const lvec_real W = lvec_sqrt(LVEC_R(1.0) + k0 * k0);
    const lvec_real dnu = LVEC_2PI * (lvec_real)dN + d;
    const bool k1col = (mode & LVEC_PROP_K1) != 0u;
    lvec_real phi, dphi;
    lvec_jrot r;
    uint32_t n = 0u;
    int i;
#if LVEC_WITH_A1
    lvec_real h = LVEC_R(0.0);
#endif
    o->flags = 0u;
    if ((mode & LVEC_PROP_SPLIT) == 0u && k1 == LVEC_R(0.0)) {
        /* the whole rotation, its phase reduced over whole orbits */
        const lvec_real w_m1 = k0 * k0 / (LVEC_R(1.0) + W);
        phi = d + (w_m1 * d + LVEC_2PI * lvec_turn_frac(dN, lvec_turn_q64(w_m1)));
        dphi = k0 * dnu / W;
    } else {
#if LVEC_WITH_A1
        const lvec_real a = lvec_abs(dnu);
        bool coarse = false;
        if (!(a <= LVEC_SPLIT_HMAX) || !(W * a <= LVEC_R(2.0) * LVEC_SPLIT_PHI_MAX) ||
            nreq > LVEC_SPLIT_NMAX) {
            return LVEC_E_RANGE;
        }
        n = (nreq != 0u) ? nreq : lvec_split_count(k0, k1, a, k1col, &coarse);
        if (!((lvec_real)n * LVEC_PI_4 >= lvec_abs(k1) * a)) {
            return LVEC_E_RANGE; /* the kick angle would leave its range */
        }
        o->flags = LVEC_JAC_F_SPLIT | (coarse ? LVEC_JAC_F_COARSE : 0u);
        h = dnu / (lvec_real)n;
        phi = LVEC_R(0.5) * W * h; /* the half step A(h/2) */
        dphi = LVEC_R(0.5) * k0 * h / W;
#else
        (void)nreq;
        return LVEC_E_RANGE;
#endif
    }
    lvec_jrot_build(k0, W, phi, dphi, &r);
    lvec_tangent_basis(c0, o->J[0], o->J[1]);
    for (i = 0; i < 3; i++) { /* bound: 3 */
        if (b != NULL) {
            b[0][i] = o->J[0][i];
            b[1][i] = o->J[1][i];
        }
        o->c[i] = c0[i];
        o->J[3][i] = LVEC_R(0.0);
    }
#if LVEC_WITH_A1
    if (n != 0u) {
        /* A(h/2) B(h) [A(h) B(h)]^(n-1) A(h/2): the half steps that meet
         * between substeps taken as one */
        lvec_split_half(&r, o, k1col, true);
        lvec_split_kick(k1, h, o, k1col);
        if (n > 1u) {
            /* r made A(h) for the inner steps, A(h/2) again after them */
            const lvec_real s = r.s, C = r.C, dc = r.dc, ds = r.ds;
            lvec_jrot_double(&r, dphi);
            for (i = 1; i < (int)n; i++) { /* bound: LVEC_SPLIT_NMAX */
                lvec_split_half(&r, o, k1col, false);
                lvec_split_kick(k1, h, o, k1col);
            }
            r.s = s;
            r.C = C;
            r.dc = dc;
            r.ds = ds;
        }
        lvec_split_half(&r, o, k1col, false);
    } else
#endif
    {
        lvec_jrot_dk(&r, c0, o->J[2]);
        if (k1col) {
            lvec_jac_k1_closed(&r, W, W * dnu, c0, o->J[3]);
            lvec_jrot_apply(&r, o->J[3]);
        }
        lvec_jrot_apply(&r, o->c);
        lvec_jrot_apply(&r, o->J[0]);
        lvec_jrot_apply(&r, o->J[1]);
    }
    o->nsub = n;
    return LVEC_OK;
}
