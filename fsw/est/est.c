/*
 * est/est.c - the estimator's filter: error-state (multiplicative) extended
 * Kalman filter on the direction of l and kappa0 (and kappa1), over the
 * propagation with derivatives of model/jac.c. Derivation and validation:
 * docs/estimation.md; the calls: api/est.c.
 *
 * State at the epoch t (the last accepted measurement): unit c = l in the
 * turning frame at nu, kappa0, kappa1. Error state dx = (d1, d2, dkappa0,
 * dkappa1), c_true = normalise(c + d1 b1 + d2 b2), (b1, b2) =
 * lvec_tangent_basis(c); covariance P, upper triangle. kappa1's row and
 * column stay zero unless a1 is estimated (LVEC_EST_F_A1), kappa0's when
 * F = 0 (LVEC_EST_F_A0_UNOBS) or sigma_a0 = 0.
 * Propagation to the measurement's anomaly: c- = f(c, kappa; Delta nu),
 * p = lvec_tangent_basis(c-), Phi = [[p_i . J_j]; [0, I]] (in the closed form
 * p is the epoch's basis rotated, J_1 and J_2, so Phi's direction block is I),
 * P- = Phi P Phi^T + |Delta nu| diag(q_l, q_l, q_k0, q_k1).
 * Measurement y (unit, OXYZ) turned into the frame at the measurement's
 * anomaly, y_c: gnomonic residual r_i = (p_i . y_c) / (c- . y_c), H = [I2 0],
 * S = P-_ll + sigma^2 I2 (for y = normalise(l + sigma (g1 u1 + g2 u2)), g
 * Gaussian, the gnomonic coordinates of y at the true l are sigma g).
 * Gate: refused when c- . y_c <= 1/2 or d^2 = r^T S^-1 r > gate.
 * Update: K = P- H^T S^-1, dx = K r, P+ = P- - K H P- (upper triangle),
 * c+ = normalise(c- + dx1 p1 + dx2 p2), kappa+ = kappa + dx_kappa.
 * Reset: the direction block is carried from p (at c-) to c+ along the
 * shortest arc, t_i = p_i - (c+ . p_i)/(1 + c- . c+) (c- + c+), and expressed
 * in q = lvec_tangent_basis(c+): M = [q_a . t_b], P_ll <- M P_ll M^T,
 * P_lk <- M P_lk (the basis rule switches axes where the smallest component
 * of c changes; this keeps P meaning the same thing).
 * Loop bounds: 4 states, 10 covariance entries, 3 components.
 */

#if LVEC_DOUBLE
#define LVEC_EST_PUBLIC_SIZE LVEC_F64_EST_SIZE
#else
#define LVEC_EST_PUBLIC_SIZE LVEC_F32_EST_SIZE
#endif
LVEC_STATIC_ASSERT(est_size, sizeof(lvec_est_impl) == LVEC_EST_PUBLIC_SIZE);
LVEC_STATIC_ASSERT(est_storage, sizeof(lvec_est_impl) == sizeof(lvec_est));
LVEC_STATIC_ASSERT(est_no_pad, sizeof(lvec_est_impl) == 0u LVEC_EST_LAYOUT_FIELDS(LVEC_FIELD_BYTES, lvec_real));
LVEC_STATIC_ASSERT(est_words, (sizeof(lvec_est_impl) % 8u) == 0u);
LVEC_STATIC_ASSERT(est_hdr, offsetof(lvec_est_impl, id) == 0u && offsetof(lvec_est_impl, check) == 4u);

/** Largest |revolutions| between the epoch and a measurement. */
#define LVEC_EST_DREV_MAX 1000
/** A measurement further than 60 deg from the prediction is refused outright. */
#define LVEC_EST_COS_MIN LVEC_R(0.5)
/** Refusals in a row that set LVEC_EST_F_REJ_RUN. */
#define LVEC_EST_REJ_RUN 8u
/** Below this d kappa / d a [1/(N m)] a torque coefficient is taken as not
 *  acting (LVEC_EST_F_A0_UNOBS, _A1_UNOBS): its kappa is below 1e-9 over
 *  the whole torque domain, and the conversions to N m (a = kappa / kf,
 *  cov / kf^2, api/est.c) stay far inside the float range. */
#define LVEC_EST_KF_MIN LVEC_R(1.0e-12)
/** Largest variance of a direction [rad^2] and of a kappa that a commit
 *  accepts (LVEC_E_NUMERIC beyond): the bounds behind those conversions. */
#define LVEC_EST_PL_MAX LVEC_R(1.0)
#define LVEC_EST_PK_MAX (LVEC_KAPPA_MAX * LVEC_KAPPA_MAX)

/* The estimator behind the caller's storage (docs/misra-deviations.md, 11.3). */
static lvec_est_impl *lvec_est_of(lvec_est *e) { return (lvec_est_impl *)(void *)e; }
static const lvec_est_impl *lvec_cest_of(const lvec_est *e)
{
    return (const lvec_est_impl *)(const void *)e;
}

/* Identity and integrity (state/state.c's block check). */
static LVEC_HOT lvec_status lvec_est_check(const lvec_est_impl *e)
{
    return lvec_block_check(e, sizeof *e, LVEC_EST_ID);
}
static void lvec_est_seal(lvec_est_impl *e) { lvec_block_seal_inline(e, sizeof *e, LVEC_EST_ID); }

/* Index of (i, j) in the packed upper triangle of a symmetric 4 x 4 matrix. */
static const uint8_t lvec_est_pk[4][4] = {{0u, 1u, 2u, 3u}, {1u, 4u, 5u, 6u}, {2u, 5u, 7u, 8u}, {3u, 6u, 8u, 9u}};
#define LVEC_PK(i, j) lvec_est_pk[(i)][(j)]

/* The estimated dimension: 4 with kappa1, else 3 (kappa1's row and column 0). */
static int lvec_est_dim(const lvec_est_impl *e) { return ((e->flags & LVEC_EST_F_A1) != 0u) ? 4 : 3; }

/* The larger eigenvalue of [[a, b], [b, d]]. */
static lvec_real lvec_eig_max2(lvec_real a, lvec_real b, lvec_real d)
{
    const lvec_real h = LVEC_R(0.5) * (a - d);
    return LVEC_R(0.5) * (a + d) + lvec_sqrt(h * h + b * b);
}

/* Sum of |v_i|: finite exactly when every v_i is, for values far below
 * overflow as every quantity here is. */
static LVEC_HOT lvec_real lvec_abs_sum(const lvec_real *v, int n)
{
    lvec_real a = LVEC_R(0.0);
    int i;
#ifndef __OPTIMIZE_SIZE__
#pragma GCC unroll 10
#endif
    for (i = 0; i < n; i++) { /* bound: n <= 10 */
        a += lvec_abs(v[i]);
    }
    return a;
}

/** The state propagated to a measurement's anomaly. */
typedef struct {
    lvec_real c[3];    /* [-] c- */
    lvec_real p[2][3]; /* [-] lvec_tangent_basis(c-) */
    lvec_real P[10];   /* covariance P- in p, packed */
    uint32_t flags;    /* LVEC_EST_F_COARSE */
} lvec_est_prior;

/* Entry j of the row f of Phi times P (its first nx rows), summed from 0
 * in the order of m. */
static LVEC_HOT lvec_real lvec_est_rowP(const lvec_real f[4], const lvec_real P[10], int j, int nx)
{
    lvec_real acc = ((LVEC_R(0.0) + f[0] * P[LVEC_PK(0, j)]) + f[1] * P[LVEC_PK(1, j)]) + f[2] * P[LVEC_PK(2, j)];
    if (nx == 4) {
        acc += f[3] * P[LVEC_PK(3, j)];
    }
    return acc;
}

/* P- = Phi P Phi^T (Phi = [[Phi]; [0, I]]) from P into Pn, nx 3 or 4 (a
 * constant where it is inlined: every sum written out, no index table at
 * run time); the kappa block is unchanged. */
static LVEC_HOT void lvec_est_cov_prop(lvec_real Phi[2][4], const lvec_real P[10], int nx, lvec_real Pn[10])
{
    int i;
    for (i = 0; i < 2; i++) { /* bound: 2 */
        /* row i of Phi P */
        const lvec_real T0 = lvec_est_rowP(Phi[i], P, 0, nx), T1 = lvec_est_rowP(Phi[i], P, 1, nx);
        const lvec_real T2 = lvec_est_rowP(Phi[i], P, 2, nx);
        const lvec_real T3 = (nx == 4) ? lvec_est_rowP(Phi[i], P, 3, nx) : LVEC_R(0.0);
        if (i == 0) {
            Pn[0] = T0 * Phi[0][0] + T1 * Phi[0][1] + T2 * Phi[0][2] + T3 * Phi[0][3];
        }
        Pn[LVEC_PK(i, 1)] = T0 * Phi[1][0] + T1 * Phi[1][1] + T2 * Phi[1][2] + T3 * Phi[1][3];
        Pn[LVEC_PK(i, 2)] = T2;
        Pn[LVEC_PK(i, 3)] = T3;
    }
    Pn[7] = P[7];
    Pn[8] = P[8];
    Pn[9] = P[9];
}

/* The propagation of e to the anomaly an of a time not before the epoch
 * (so dN >= 0; LVEC_E_TIME beyond LVEC_EST_DREV_MAX orbits, LVEC_E_RANGE
 * beyond the splitting's range).
 * A frame of its own: its locals do not add to the update's. */
static LVEC_COLD lvec_status lvec_est_prop(const lvec_est_impl *e, const lvec_anomaly *an,
                                           lvec_est_prior *pr)
{
    lvec_real Phi[2][4], adnu;
    const int nx = lvec_est_dim(e);
    const int64_t dN = (int64_t)an->rev - (int64_t)e->rev;
    const uint32_t mode = ((e->flags & LVEC_EST_F_A1) != 0u) ? (LVEC_PROP_SPLIT | LVEC_PROP_K1) : 0u;
    int i, j;
    if (dN > LVEC_EST_DREV_MAX) {
        return LVEC_E_TIME;
    }
    {
        lvec_jprop jp;
        const lvec_status rc = lvec_jac_prop(e->kappa[0], e->kappa[1], mode, 0u, e->c, (int32_t)dN,
                                             an->nu - e->nu, NULL, &jp);
        if (rc != LVEC_OK) {
            return rc;
        }
        for (i = 0; i < 3; i++) { /* bound: 3 */
            pr->c[i] = jp.c[i];
        }
        if (jp.nsub == 0u) {
            /* the rotation carries the epoch's basis to an orthonormal tangent
             * basis at c-: take it as p, so that Phi's direction block is I */
            for (i = 0; i < 3; i++) { /* bound: 3 */
                pr->p[0][i] = jp.J[0][i];
                pr->p[1][i] = jp.J[1][i];
            }
            for (i = 0; i < 2; i++) { /* bound: 2 */
                Phi[i][0] = (i == 0) ? LVEC_R(1.0) : LVEC_R(0.0);
                Phi[i][1] = (i == 1) ? LVEC_R(1.0) : LVEC_R(0.0);
                Phi[i][2] = lvec_dot3(pr->p[i], jp.J[2]);
                Phi[i][3] = lvec_dot3(pr->p[i], jp.J[3]);
            }
        } else {
            /* the splitting's map is not a rotation: a basis of its own at c- */
            lvec_tangent_basis(pr->c, pr->p[0], pr->p[1]);
            for (i = 0; i < 2; i++) { /* bound: 2 */
                for (j = 0; j < 4; j++) { /* bound: 4 */
                    Phi[i][j] = lvec_dot3(pr->p[i], jp.J[j]);
                }
            }
        }
        pr->flags = ((jp.flags & LVEC_JAC_F_COARSE) != 0u) ? LVEC_EST_F_COARSE : 0u;
    }
    if (nx == 4) {
        lvec_est_cov_prop(Phi, e->P, 4, pr->P);
    } else {
        lvec_est_cov_prop(Phi, e->P, 3, pr->P);
    }
    adnu = lvec_abs(LVEC_2PI * (lvec_real)dN + (an->nu - e->nu));
    pr->P[0] += e->q[0] * adnu;
    pr->P[4] += e->q[0] * adnu;
    pr->P[7] += e->q[1] * adnu;
    pr->P[9] += e->q[2] * adnu;
    return LVEC_OK;
}

/* The direction block of P, carried from the basis pr->p at pr->c to the
 * basis of cn along the shortest arc (see the top); P_lk likewise. */
static void lvec_est_reset(const lvec_est_prior *pr, const lvec_real cn[3], int nx, lvec_real P[10])
{
    const lvec_real *c1 = pr->c;
    const lvec_real g = LVEC_R(1.0) / (LVEC_R(1.0) + lvec_dot3(c1, cn));
    lvec_real tb[2][3], q[2][3], M[2][2], A[2][2];
    int i, j;
    for (i = 0; i < 2; i++) { /* bound: 2 */
        const lvec_real f = g * lvec_dot3(cn, pr->p[i]);
        for (j = 0; j < 3; j++) { /* bound: 3 */
            tb[i][j] = pr->p[i][j] - f * (c1[j] + cn[j]);
        }
    }
    lvec_tangent_basis(cn, q[0], q[1]);
    for (i = 0; i < 2; i++) { /* bound: 2 */
        for (j = 0; j < 2; j++) { /* bound: 2 */
            M[i][j] = lvec_dot3(q[i], tb[j]);
        }
    }
    for (i = 0; i < 2; i++) { /* bound: 2; A = M P_ll */
        A[i][0] = M[i][0] * P[0] + M[i][1] * P[1];
        A[i][1] = M[i][0] * P[1] + M[i][1] * P[4];
    }
#ifndef __OPTIMIZE_SIZE__
#pragma GCC unroll 2
#endif
    for (j = 2; j < nx; j++) { /* bound: 4; P_lk <- M P_lk */
        const lvec_real u = P[LVEC_PK(0, j)], v = P[LVEC_PK(1, j)];
        P[LVEC_PK(0, j)] = M[0][0] * u + M[0][1] * v;
        P[LVEC_PK(1, j)] = M[1][0] * u + M[1][1] * v;
    }
    P[0] = A[0][0] * M[0][0] + A[0][1] * M[0][1];
    P[1] = A[0][0] * M[1][0] + A[0][1] * M[1][1];
    P[4] = A[1][0] * M[1][0] + A[1][1] * M[1][1];
}

/* Row i of the gain, K = P- H^T S^-1 (g = S00, S01, S11, 1/det, r0, r1; h0,
 * h1 rows 0 and 1 of P-): dx_i = K_i r, and row i of P+ = P- - K H P- in
 * place, its entries j >= i below nx. */
static LVEC_HOT void lvec_est_gain_row(lvec_real P[10], const lvec_real h0[4], const lvec_real h1[4],
                                       const lvec_real g[6], int i, int nx, lvec_real dx[4])
{
    const lvec_real K0 = (h0[i] * g[2] - h1[i] * g[1]) * g[3];
    const lvec_real K1 = (h1[i] * g[0] - h0[i] * g[1]) * g[3];
    dx[i] = K0 * g[4] + K1 * g[5];
    if (i == 0) {
        P[0] -= K0 * h0[0] + K1 * h1[0];
    }
    if (i <= 1) {
        P[LVEC_PK(i, 1)] -= K0 * h0[1] + K1 * h1[1];
    }
    if (i <= 2) {
        P[LVEC_PK(i, 2)] -= K0 * h0[2] + K1 * h1[2];
    }
    if (nx == 4) {
        P[LVEC_PK(i, 3)] -= K0 * h0[3] + K1 * h1[3];
    }
}

/* The gain's rows 0 .. nx - 1 (lvec_est_gain_row), nx 3 or 4: a constant
 * where it is inlined, every sum written out. */
static LVEC_HOT void lvec_est_gain(lvec_real P[10], const lvec_real h0[4], const lvec_real h1[4],
                                   const lvec_real g[6], int nx, lvec_real dx[4])
{
    lvec_est_gain_row(P, h0, h1, g, 0, nx, dx);
    lvec_est_gain_row(P, h0, h1, g, 1, nx, dx);
    lvec_est_gain_row(P, h0, h1, g, 2, nx, dx);
    if (nx == 4) {
        lvec_est_gain_row(P, h0, h1, g, 3, nx, dx);
    }
}

/*
 * The measurement step on the propagated state pr at the anomaly an of time
 * t, y_c the measurement in the turning frame at an: residual, gate, gain,
 * correction and, accepted, the commit into *e (not sealed: the caller
 * seals). LVEC_OK, LVEC_REJECTED or LVEC_E_NUMERIC (e untouched by both).
 * pr->P is worked on in place. A frame of its own, like the propagation's.
 */
static LVEC_COLD lvec_status lvec_est_meas(lvec_est_impl *e, lvec_time_t t, const lvec_anomaly *an,
                                           lvec_est_prior *pr, const lvec_real yc[3], lvec_real sigma)
{
    lvec_real h0[4], h1[4], dx[4], cn[3], kn[2], r0, r1, cy, S00, S01, S11, det, d2, idet;
    lvec_real *P = pr->P;
    const int nx = lvec_est_dim(e);
    int i, j;
    cy = lvec_dot3(pr->c, yc);
    S00 = P[0] + sigma * sigma;
    S01 = P[1];
    S11 = P[4] + sigma * sigma;
    det = S00 * S11 - S01 * S01;
    if (!lvec_finite(det) || !(det > LVEC_R(0.0))) {
        return LVEC_E_NUMERIC;
    }
    if (!(cy > LVEC_EST_COS_MIN)) {
        return LVEC_REJECTED;
    }
    r0 = lvec_dot3(pr->p[0], yc) / cy;
    r1 = lvec_dot3(pr->p[1], yc) / cy;
    d2 = (S11 * r0 * r0 - LVEC_R(2.0) * S01 * r0 * r1 + S00 * r1 * r1) / det;
    if (!(d2 <= e->gate)) {
        return LVEC_REJECTED;
    }
    idet = LVEC_R(1.0) / det;
    /* K = P- H^T S^-1 row by row, P+ = P- - K H P- in place (H P- = rows 0
     * and 1 of P-) */
#ifndef __OPTIMIZE_SIZE__
#pragma GCC unroll 4
#endif
    for (j = 0; j < 4; j++) { /* bound: 4 */
        h0[j] = P[LVEC_PK(0, j)];
        h1[j] = P[LVEC_PK(1, j)];
    }
    dx[3] = LVEC_R(0.0);
    {
        const lvec_real g[6] = {S00, S01, S11, idet, r0, r1};
        if (nx == 4) {
            lvec_est_gain(P, h0, h1, g, 4, dx);
        } else {
            lvec_est_gain(P, h0, h1, g, 3, dx);
        }
    }
#ifndef __OPTIMIZE_SIZE__
#pragma GCC unroll 3
#endif
    for (i = 0; i < 3; i++) { /* bound: 3 */
        cn[i] = pr->c[i] + dx[0] * pr->p[0][i] + dx[1] * pr->p[1][i];
    }
    {
        const lvec_real inv = LVEC_R(1.0) / lvec_sqrt(lvec_dot3(cn, cn));
        cn[0] *= inv;
        cn[1] *= inv;
        cn[2] *= inv;
    }
    kn[0] = e->kappa[0] + dx[2];
    kn[1] = e->kappa[1] + dx[3];
    lvec_est_reset(pr, cn, nx, P);
    /* the posterior's bounds, one decision (test_est_paths drives it from a
     * non-positive and from a too large variance; its conditions are not
     * enumerated one by one) */
    /* LCOV_EXCL_BR_START */
    if (!lvec_finite(lvec_abs_sum(P, 10) + lvec_abs_sum(cn, 3)) || !(P[0] > LVEC_R(0.0)) ||
        !(P[4] > LVEC_R(0.0)) || !(P[7] >= LVEC_R(0.0)) || !(P[9] >= LVEC_R(0.0)) ||
        !(P[0] <= LVEC_EST_PL_MAX) || !(P[4] <= LVEC_EST_PL_MAX) || !(P[7] <= LVEC_EST_PK_MAX) ||
        !(P[9] <= LVEC_EST_PK_MAX) || !(lvec_abs(kn[0]) <= LVEC_KAPPA_MAX) ||
        !(lvec_abs(kn[1]) <= LVEC_KAPPA1_MAX)) {
        /* LCOV_EXCL_BR_STOP */
        return LVEC_E_NUMERIC; /* (a NaN kappa fails its range test) */
    }
    e->t = t;
    e->rev = an->rev;
    e->nu = an->nu;
    for (i = 0; i < 3; i++) { /* bound: 3 */
        e->c[i] = cn[i];
    }
    e->kappa[0] = kn[0];
    e->kappa[1] = kn[1];
#ifndef __OPTIMIZE_SIZE__
#pragma GCC unroll 10
#endif
    for (i = 0; i < 10; i++) { /* bound: 10 */
        e->P[i] = P[i];
    }
    if (e->n_used < UINT32_MAX) {
        e->n_used++;
    }
    e->rej_run = 0u;
    e->flags = (uint16_t)((e->flags & ~(LVEC_EST_F_COARSE | LVEC_EST_F_REJ_RUN)) | pr->flags);
    return LVEC_OK;
}

/* A refusal, counted (not sealed: the caller seals). */
static void lvec_est_refused(lvec_est_impl *e)
{
    if (e->n_rejected < UINT32_MAX) {
        e->n_rejected++;
    }
    if (e->rej_run < UINT16_MAX) {
        e->rej_run++;
    }
    if (e->rej_run >= LVEC_EST_REJ_RUN) {
        e->flags = (uint16_t)(e->flags | LVEC_EST_F_REJ_RUN);
    }
}
