/*
 * test_attitude.c - the body's attitude (lvec_*_predict_attitude), the
 * illumination statistics (lvec_*_illum) and the re-anchoring of the
 * attitude (lvec_*_reanchor_attitude), through the public API, against the
 * host's full dynamics (sim_host/full_model.c, DOP853: Euler's equations
 * with the tensor J and the torque about k_B, the quaternion kinematics,
 * the orbit), which shares no code with fsw/ (docs/attitude.md):
 *   1. torque-free (a0 = a1 = 0) over 1000 spin periods: the six orderings of
 *      the moments in both regimes, axisymmetric bodies, pure spins, a
 *      sphere, a spin in a plane of equal moments, m = 0.99, flat and needle
 *      bodies, tensors in rotated axes with an oblique torque axis; the
 *      issue's 1e-9 rad in double, and in both precisions the rounding term
 *      of the error budget;
 *   2. near the separatrix: flagged (the attitude's flag, the validity class),
 *      finite and unit, D = I2 itself included;
 *   3. with the torque on scaled scenarios (sim_host/scenarios/validate): the
 *      error against horizon and eps (first order: it halves with eps),
 *      against the bare torque-free motion in the anchor's frame and against
 *      the torque's term of the error budget; the attitude's L along lvec's l;
 *   4. the illumination statistics against samples of the full motion:
 *      torque-free, and over windows with the torque;
 *   5. re-anchoring: bodies with moments off by 1e-3 against the inertia term
 *      of the error budget, before and after a re-anchor to the true attitude;
 *   6. statuses (no attitude, a1, NULL, non-finite, non-unit, range, time,
 *      every single-byte corruption: the caller's objects byte-identical), and
 *      the attitude through reanchor_epoch, reanchor_l, a checkpoint and
 *      restore (bit for bit) and lvec_*_est_state.
 * Deterministic (no random input). Measured figures are printed ("measured
 * ..."); the "tf", "tq", "illum" and "reanchor" lines are the rows of the
 * tables of docs/attitude.md. ATT_STUDY=1 runs group 3 on every a0 scenario
 * over its whole run at eps, eps/2 and eps/4 and prints the error curves
 * (make attitude-report).
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dop853.h"
#include "full_model.h"
#include "full_run.h"
#include "lvec_test.h"
#include "module_init.h"
#include "scenario.h"
#include "test_geom.h"

#define PI_D 3.14159265358979323846

static void check_le(const char *what, double value, double bound)
{
    printf("    measured %-60s %.3e (bound %.1e)\n", what, value, bound);
    assert_true(value <= bound);
}

/* the angle [rad] of the rotation between two quaternions (either sign) */
static double qangle(const double a[4], const double b[4])
{
    const double c0 = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
    const double c1 = a[0] * b[1] - a[1] * b[0] - a[2] * b[3] + a[3] * b[2];
    const double c2 = a[0] * b[2] + a[1] * b[3] - a[2] * b[0] - a[3] * b[1];
    const double c3 = a[0] * b[3] - a[1] * b[2] + a[2] * b[1] - a[3] * b[0];
    return 2.0 * atan2(sqrt(c1 * c1 + c2 * c2 + c3 * c3), fabs(c0));
}

/* The angle [rad] between the attitude's L, q_BO (J omega_B), and lvec's l
 * at t (J diagonal: the moments I): the two predictions of one direction. */
static double att_l_gap(const lvec_att *a, const lvec_out *o, const double I[3])
{
    const double L_B[3] = {I[0] * (double)a->omega_B[0], I[1] * (double)a->omega_B[1], I[2] * (double)a->omega_B[2]};
    const double q[4] = {(double)a->q_BO[0], (double)a->q_BO[1], (double)a->q_BO[2], (double)a->q_BO[3]};
    const double l[3] = {(double)o->l_O[0], (double)o->l_O[1], (double)o->l_O[2]};
    double L_O[3];
    full_quat_rotate(q, L_B, L_O);
    return tg_angle(L_O, l);
}

/* ---- a body and its configuration ----------------------------------------- */

typedef struct {
    double J[6]; /* xx yy zz xy xz yz */
    double k[3]; /* torque axis, 0: body z */
    double w[3]; /* body rate [rad/s] */
    double q[4]; /* q_BO */
} body_t;

/* a torque-free configuration: an orbit (needed by the state) and no torque */
static lvec_cfg cfg_free(const body_t *b)
{
    lvec_cfg c;
    lvec_real *const dst[3] = {c.inertia_B, c.inertia_off_B, c.k_B};
    const double *const src[3] = {&b->J[0], &b->J[3], b->k};
    lvec_cfg_defaults(&c);
    for (int f = 0; f < 9; f++) dst[f / 3][f % 3] = (lvec_real)src[f / 3][f % 3];
    c.r0 = LVEC_R(1.0e7);
    c.mu = LVEC_R(7.6e14);
    c.p = LVEC_R(1.0e7);
    c.e = LVEC_R(0.1);
    return c;
}

/* The body's inputs as the module sees them (rounded to its precision). */
static void rounded(const body_t *b, body_t *r)
{
    for (int i = 0; i < 6; i++) r->J[i] = (double)(lvec_real)b->J[i];
    for (int i = 0; i < 3; i++) {
        r->k[i] = (double)(lvec_real)b->k[i];
        r->w[i] = (double)(lvec_real)b->w[i];
    }
    double n = 0.0;
    for (int i = 0; i < 4; i++) n += (double)(lvec_real)b->q[i] * (double)(lvec_real)b->q[i];
    for (int i = 0; i < 4; i++) r->q[i] = (double)(lvec_real)b->q[i] / sqrt(n);
}

static lvec_status init_body(lvec_state *st, const lvec_cfg *c, const body_t *b, lvec_time_t t0)
{
    lvec_real w[3], q[4];
    for (int i = 0; i < 3; i++) w[i] = (lvec_real)b->w[i];
    for (int i = 0; i < 4; i++) q[i] = (lvec_real)b->q[i];
    return lvec_init_omega(st, c, w, q, t0);
}

static scenario_t scenario_of(const body_t *b, const lvec_cfg *c)
{
    scenario_t sc;
    memset(&sc, 0, sizeof sc);
    for (int i = 0; i < 6; i++) sc.J_B[i] = b->J[i];
    for (int i = 0; i < 3; i++) {
        sc.inertia_B[i] = b->J[i];
        sc.omega_B[i] = b->w[i];
        sc.k_B[i] = b->k[i];
    }
    for (int i = 0; i < 4; i++) sc.q_BO[i] = b->q[i];
    sc.a0 = (double)c->a0;
    sc.a1 = (double)c->a1;
    sc.r0 = (double)c->r0;
    sc.mu = (double)c->mu;
    sc.p = (double)c->p;
    sc.e = (double)c->e;
    sc.t_peri = (double)c->t_peri * 1e-3;
    return sc;
}

static double wnorm(const double w[3]) { return sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]); }

/* DOP853 options of the reference runs: rtol = atol = tol, largest step
 * hmax [s], q_BO renormalised after every step */
static dop853_opts ref_opts(double tol, double hmax)
{
    dop853_opts o = dop853_default_opts();
    o.rtol = tol;
    o.atol = tol;
    o.hmax = hmax;
    o.proj = full_model_project;
    return o;
}

/* ---- the torque-free motion against DOP853 -------------------------------- */

typedef struct {
    full_model_t m; /* first: the DOP853 context is shared with full_model_rhs */
    const lvec_state *st;
    double emax, wmax; /* largest attitude error [rad], body-rate error / |omega| */
    int bad;
} tf_ctx;

static int tf_out(double t, const double *y, void *ctx)
{
    tf_ctx *c = (tf_ctx *)ctx;
    lvec_att a;
    double qp[4], wt[3], Lb[3], wn = 0.0, dw = 0.0;
    if (lvec_predict_attitude(c->st, (lvec_time_t)llround(t * 1000.0), &a) != LVEC_OK) {
        c->bad = 1;
        return 1;
    }
    for (int i = 0; i < 4; i++) qp[i] = (double)a.q_BO[i];
    const double e = qangle(qp, y + 3);
    c->emax = fmax(c->emax, e);
    for (int i = 0; i < 3; i++) Lb[i] = c->m.l_scale * y[i];
    for (int i = 0; i < 3; i++) {
        /* omega = J^-1 L_B */
        wt[i] = c->m.diag ? Lb[i] / c->m.inertia_B[i]
                          : c->m.Jinv[i][0] * Lb[0] + c->m.Jinv[i][1] * Lb[1] + c->m.Jinv[i][2] * Lb[2];
        wn += wt[i] * wt[i];
        dw += ((double)a.omega_B[i] - wt[i]) * ((double)a.omega_B[i] - wt[i]);
    }
    c->wmax = fmax(c->wmax, sqrt(dw / wn));
    return 0;
}

/* The rounding term of the error budget (docs/attitude.md): the two phase
 * rates carry the rounding of the build's precision, u = LVEC_EPS / 2, so
 * after dt [s] the phases are off by up to about 8 u (|omega_x| + |Omega_psi|) dt
 * (away from the separatrix, where the rates' conditioning adds to it). */
static double round_estimate(const lvec_diagnostics *d, double dt)
{
    return 4.0 * (double)LVEC_EPS * (fabs((double)d->omega_x) + fabs((double)d->omega_psi)) * dt;
}

/* Torque-free run of body b over n_per spin periods (2 pi / |omega|),
 * compared at n_out points in whole ms. Returns the largest attitude error;
 * *rnd (may be NULL) the rounding term of the budget at the run's end. */
static double tf_run(const body_t *b0, double n_per, long n_out, double *wmax, uint32_t *att_flags, double *rnd)
{
    lvec_diagnostics dg;
    static tf_ctx c;
    lvec_state st;
    lvec_cfg cfg;
    body_t b;
    rounded(b0, &b);
    cfg = cfg_free(&b);
    assert_int_equal(init_body(&st, &cfg, &b, 0), LVEC_OK);
    {
        const lvec_diagnostics d = lvec_test_diag(&st);
        assert_int_equal(d.att_status, LVEC_OK);
        if (att_flags != NULL) *att_flags = d.att_flags;
        dg = d;
    }
    scenario_t sc = scenario_of(&b, &cfg);
    double Lb[3];
    scenario_L_B(&sc, Lb);
    memset(&c, 0, sizeof c);
    full_model_init(&c.m, &sc, wnorm(Lb));
    c.st = &st;
    double y[FULL_N];
    full_model_state(&c.m, b.w, b.q, 0.0, y);
    const double P = 2.0 * PI_D / wnorm(b.w);
    const double dt = floor(n_per * P / (double)n_out * 1000.0) / 1000.0; /* whole ms */
    dop853_grid g = {NULL, dt, dt, n_out};
    dop853_opts opt = ref_opts(1e-14, P / 100.0);
    assert_int_equal(dop853_run(full_model_rhs, &c, FULL_N, 0.0, y, &g, &opt, tf_out, NULL), DOP853_OK);
    assert_false(c.bad);
    if (wmax != NULL) *wmax = c.wmax;
    if (rnd != NULL) *rnd = round_estimate(&dg, dt * (double)n_out);
    return c.emax;
}

static void print_tf(const char *group, const char *name, uint32_t fl, double e, double w)
{
    printf("    tf %s | %-40s | flags 0x%02x | attitude %.2e rad | rate %.2e\n", group, name, (unsigned)fl, e,
           w);
}

static const double Q0[4] = {0.72, -0.31, 0.45, 0.42};

static body_t body(double Ix, double Iy, double Iz, double wx, double wy, double wz)
{
    body_t b;
    memset(&b, 0, sizeof b);
    b.J[0] = Ix;
    b.J[1] = Iy;
    b.J[2] = Iz;
    b.w[0] = wx;
    b.w[1] = wy;
    b.w[2] = wz;
    double n = 0.0;
    for (int i = 0; i < 4; i++) n += Q0[i] * Q0[i];
    for (int i = 0; i < 4; i++) b.q[i] = Q0[i] / sqrt(n);
    return b;
}

#if LVEC_DOUBLE
#define TOL_TF 1e-9   /* the bar, binary64 */
#define TOL_TF_W 1e-10
#define TOL_TF_SEP 1e-8
#else
/* binary32: the phase rates carry their float rounding (~6e-8 relative),
 * which over 1000 periods (~6e3 rad of phase) is ~4e-4 rad */
#define TOL_TF 3e-3
#define TOL_TF_W 3e-3
#define TOL_TF_SEP 5e-2
#endif

static void test_torque_free_orderings(void **unused)
{
    static const int perm[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    static const double Is[3] = {1.0, 1.6, 2.2};
    static const double wmax_[3] = {0.09, 0.12, 0.30}; /* about the largest */
    static const double wmin_[3] = {0.40, 0.10, 0.07}; /* about the smallest */
    double worst = 0.0, worstw = 0.0, worst_r = 0.0;
    (void)unused;
    for (int p = 0; p < 6; p++) {
        for (int r = 0; r < 2; r++) {
            double I[3], w[3], wm;
            uint32_t fl;
            for (int i = 0; i < 3; i++) {
                I[perm[p][i]] = Is[i];
                w[perm[p][i]] = (r == 0 ? wmax_ : wmin_)[i] * (i == 1 ? -1.0 : 1.0);
            }
            body_t b = body(I[0], I[1], I[2], w[0], w[1], w[2]);
            double rnd;
            const double e = tf_run(&b, 1000.0, 400, &wm, &fl, &rnd);
            worst_r = fmax(worst_r, e / (rnd + 1e-9));
            char name[64];
            snprintf(name, sizeof name, "(%.1f %.1f %.1f) about %s", I[0], I[1], I[2], r == 0 ? "Imax" : "Imin");
            print_tf("orderings", name, fl, e, wm);
            assert_int_equal((fl & LVEC_ATT_F_CMIN) != 0u, r == 1);
            worst = fmax(worst, e);
            worstw = fmax(worstw, wm);
        }
    }
    check_le("torque-free, 6 orderings x 2 regimes, 1000 periods: attitude [rad]", worst, TOL_TF);
    check_le("torque-free, same: error / (rounding term + 1e-9), largest", worst_r, 1.0);
    check_le("torque-free, 6 orderings x 2 regimes: body rate (relative)", worstw, TOL_TF_W);
}

#if LVEC_DOUBLE
#define TOL_TQ 3e-2     /* with torque, eps, half the run */
#define TOL_IL_OUT 1e-6 /* a torque-free sample outside the predicted band (rounding) */
#define TOL_RA_AT 1e-12 /* the prediction at a consistent anchor's epoch against its attitude */
#define TOL_LGAP 1e-12  /* the attitude's L against lvec's l */
#define TOL_TURN 1e-9
#define TOL_EST 1e-12
#else
#define TOL_TQ 3e-2
#define TOL_IL_OUT 1e-4
#define TOL_RA_AT 1e-6
#define TOL_LGAP 2e-6
#define TOL_TURN 1e-5
#define TOL_EST 1e-5
#endif

/* ---- torque-free special cases ------------------------------------------- */

/* A torque-free body and motion of the special-case list. */
typedef struct {
    const char *name;
    body_t b;
    uint32_t want; /* LVEC_ATT_F_* bits the attitude must carry */
    int sep;       /* 1: m = 0.99, its own (looser) bound */
} tf_case;

/* omega with l = (l1, 0, l3) on I = (1, 1.6, 2.2) whose polhode has
 * parameter mm, about the largest (amax) or the smallest moment, |L| = 0.5 */
static void omega_of_m(double mm, int amax, double w[3])
{
    const double I1 = 1.0, I2 = 1.6, I3 = 2.2;
    const double D = amax ? ((I2 - I1) * I3 + mm * (I3 - I2) * I1) / (mm * (I3 - I2) + (I2 - I1))
                          : ((I3 - I2) * I1 + mm * (I2 - I1) * I3) / (mm * (I2 - I1) + (I3 - I2));
    const double l3s = (1.0 / D - 1.0 / I1) / (1.0 / I3 - 1.0 / I1);
    w[0] = 0.5 * sqrt(1.0 - l3s) / I1;
    w[1] = 0.0;
    w[2] = 0.5 * sqrt(l3s) / I3;
}

/* b's tensor, rate and torque axis turned into body axes rotated by qr:
 * J = R diag R^T, omega = R omega, k = R k (the same motion, described in
 * other body axes; q_BO keeps the principal frame's attitude) */
static void rotate_body(body_t *b, const double qr[4], const double k_P[3])
{
    double R[3][3], J[3][3] = {{0}}, w[3], qc[4], q[4];
    tg_quat_mat(qr, R);
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++) {
            for (int n = 0; n < 3; n++) J[i][j] += R[i][n] * b->J[n] * R[j][n];
        }
    }
    for (int i = 0; i < 3; i++) {
        w[i] = R[i][0] * b->w[0] + R[i][1] * b->w[1] + R[i][2] * b->w[2];
        b->k[i] = R[i][0] * k_P[0] + R[i][1] * k_P[1] + R[i][2] * k_P[2];
    }
    for (int i = 0; i < 3; i++) {
        b->J[i] = J[i][i];
        b->w[i] = w[i];
    }
    b->J[3] = J[0][1];
    b->J[4] = J[0][2];
    b->J[5] = J[1][2];
    /* q_BO' = q_BO (x) qr* : a body vector v' = R v maps to the same v_O */
    qc[0] = qr[0];
    qc[1] = -qr[1];
    qc[2] = -qr[2];
    qc[3] = -qr[3];
    tg_qmul(b->q, qc, q);
    memcpy(b->q, q, sizeof q);
}


/* special bodies and motions, each over 1000 spin periods */
static void test_torque_free_special(void **unused)
{
    static const double qr[4] = {0.8, 0.3, -0.4, 0.3348};
    static const double k_obl[3] = {0.36, -0.48, 0.8};
    tf_case cs[20];
    int n = 0;
    double worst = 0.0, worstw = 0.0, wsep = 0.0, wsepw = 0.0, worst_r = 0.0;
    (void)unused;
#define ADD(nm, Ix, Iy, Iz, wx, wy, wz, fl)                                                                 \
    do {                                                                                               \
        cs[n].name = (nm);                                                                             \
        cs[n].b = body(Ix, Iy, Iz, wx, wy, wz);                                                        \
        cs[n].want = (fl);                                                                             \
        cs[n].sep = 0;                                                                                 \
        n++;                                                                                           \
    } while (0)
    ADD("oblate, z symmetric (1 1 1.6)", 1.0, 1.0, 1.6, 0.1, -0.05, 0.3, LVEC_ATT_F_AXISYM);
    ADD("prolate, z symmetric (1.5 1.5 1)", 1.5, 1.5, 1.0, 0.08, 0.05, 0.3, LVEC_ATT_F_AXISYM);
    ADD("oblate, x symmetric (1.6 1 1)", 1.6, 1.0, 1.0, 0.3, 0.07, -0.1, LVEC_ATT_F_AXISYM);
    ADD("prolate, y symmetric (1 0.6 1)", 1.0, 0.6, 1.0, 0.05, 0.3, 0.08, LVEC_ATT_F_AXISYM);
    ADD("pure spin about Imax", 1.0, 1.6, 2.2, 0.0, 0.0, 0.3, LVEC_ATT_F_PURE_SPIN);
    ADD("pure spin about Imin", 1.0, 1.6, 2.2, 0.3, 0.0, 0.0, LVEC_ATT_F_PURE_SPIN | LVEC_ATT_F_CMIN);
    ADD("near pure spin (1e-4 rad)", 1.0, 1.6, 2.2, 3e-5, -3e-5, 0.3, 0u);
    ADD("axisymmetric pure spin (1 1 1.6)", 1.0, 1.0, 1.6, 0.0, 0.0, -0.3,
        LVEC_ATT_F_AXISYM | LVEC_ATT_F_PURE_SPIN);
    ADD("sphere", 1.2, 1.2, 1.2, 0.1, -0.2, 0.15, LVEC_ATT_F_RIGID);
    ADD("spin in the equal pair (1.5 1.5 1)", 1.5, 1.5, 1.0, 0.2, 0.1, 0.0, LVEC_ATT_F_RIGID);
    ADD("near axisymmetric (1 1+1e-9 1.6)", 1.0, 1.000000001, 1.6, 0.1, -0.05, 0.3, 0u);
    ADD("flat body (1 2 2.999)", 1.0, 2.0, 2.999, 0.1, 0.1, 0.3, 0u);
    ADD("needle (0.01 1 1.01)", 0.01, 1.0, 1.01, 0.5, 0.05, 0.02, LVEC_ATT_F_CMIN);
    ADD("tensor in rotated axes, oblique k_B", 1.0, 1.6, 2.2, 0.09, -0.12, 0.30, 0u);
    rotate_body(&cs[n - 1].b, qr, k_obl);
    /* the eigen-solver's two equal moments differ in their last bits: the
     * general path, with q ~ m/16 tiny, not the elementary one */
    ADD("axisymmetric tensor, rotated axes", 1.2, 1.2, 2.0, 0.1, -0.05, 0.3, 0u);
    rotate_body(&cs[n - 1].b, qr, k_obl);
    ADD("m = 0.99 about Imax", 1.0, 1.6, 2.2, 0.0, 0.0, 0.0, 0u);
    omega_of_m(0.99, 1, cs[n - 1].b.w);
    cs[n - 1].sep = 1;
    ADD("m = 0.99 about Imin", 1.0, 1.6, 2.2, 0.0, 0.0, 0.0, LVEC_ATT_F_CMIN);
    omega_of_m(0.99, 0, cs[n - 1].b.w);
    cs[n - 1].sep = 1;
#undef ADD
    for (int k = 0; k < n; k++) {
        double wm, rnd;
        uint32_t fl;
        const double e = tf_run(&cs[k].b, 1000.0, 400, &wm, &fl, &rnd);
        print_tf("special", cs[k].name, fl, e, wm);
#if !LVEC_DOUBLE
        /* 1 + 1e-9 is 1 in float: the body is axisymmetric there */
        if (cs[k].b.J[1] == 1.000000001) cs[k].want |= LVEC_ATT_F_AXISYM;
#endif
        assert_int_equal(fl & cs[k].want, cs[k].want);
        if (cs[k].sep) {
            wsep = fmax(wsep, e);
            wsepw = fmax(wsepw, wm);
        } else {
            worst = fmax(worst, e);
            worstw = fmax(worstw, wm);
            worst_r = fmax(worst_r, e / (rnd + 1e-9));
        }
    }
    check_le("torque-free, special bodies and motions, 1000 periods [rad]", worst, TOL_TF);
    check_le("torque-free, same: error / (rounding term + 1e-9), largest", worst_r, 1.0);
    check_le("torque-free, same: body rate (relative)", worstw, TOL_TF_W);
    check_le("torque-free, m = 0.99, 1000 periods [rad]", wsep, TOL_TF_SEP);
    check_le("torque-free, m = 0.99: body rate (relative)", wsepw, TOL_TF_SEP);
}

/* ---- near the separatrix: flagged, finite, unit -------------------------- */

/* every output of a prediction at t finite, q unit; the status OK */
static void check_finite_unit(const lvec_state *st, lvec_time_t t)
{
    lvec_att a;
    double n2 = 0.0;
    assert_int_equal(lvec_predict_attitude(st, t, &a), LVEC_OK);
    for (int i = 0; i < 4; i++) {
        assert_true(isfinite((double)a.q_BO[i]));
        n2 += (double)a.q_BO[i] * (double)a.q_BO[i];
    }
    for (int i = 0; i < 3; i++) assert_true(isfinite((double)a.omega_B[i]));
    assert_true(isfinite((double)a.phase));
    assert_true(fabs(n2 - 1.0) < 1e-5);
}

/*
 * I = (1, 1.6, 2.2), omega_mid = 0 at the anchor, D = I2 (1 + dd): the
 * attitude and the validity class flag it (with a torque, so that the
 * torque's excursion of D reaches the separatrix), every prediction is
 * finite and unit out to 1e12 ms; torque-free, the accuracy over 100
 * periods. D = I2 exactly: init_lt with that T, then the attitude by
 * lvec_*_reanchor_attitude (which keeps D).
 */
static void test_separatrix(void **unused)
{
    static const double dds[] = {1e-4, 1e-7, -1e-7, 0.0};
    double worst = 0.0;
    (void)unused;
    for (int k = 0; k < 4; k++) {
        const double I1 = 1.0, I2 = 1.6, I3 = 2.2, D = I2 * (1.0 + dds[k]);
        const double l3s = (1.0 / D - 1.0 / I1) / (1.0 / I3 - 1.0 / I1);
        body_t b = body(I1, I2, I3, 0.5 * sqrt(1.0 - l3s) / I1, 0.0, 0.5 * sqrt(l3s) / I3);
        body_t r;
        lvec_state st;
        lvec_cfg c;
        rounded(&b, &r);
        c = cfg_free(&r);
        c.a0 = LVEC_R(1.0e-5);
        if (dds[k] != 0.0) {
            assert_int_equal(init_body(&st, &c, &b, 0), LVEC_OK);
        } else {
            const lvec_real L_O[3] = {LVEC_R(0.3), LVEC_R(-0.4), LVEC_R(0.0)}; /* |L| = 0.5 */
            lvec_real w[3], q[4];
            for (int i = 0; i < 3; i++) w[i] = (lvec_real)b.w[i];
            for (int i = 0; i < 4; i++) q[i] = (lvec_real)b.q[i];
            assert_int_equal(lvec_init_lt(&st, &c, L_O, (lvec_real)(0.125 / I2), LVEC_R(0.5), 0), LVEC_OK);
            {
                lvec_att none;
                assert_int_equal(lvec_predict_attitude(&st, 0, &none), LVEC_E_NO_ATTITUDE);
            }
            assert_int_equal(lvec_reanchor_attitude(&st, 0, q, w), LVEC_OK);
        }
        const lvec_diagnostics d = lvec_test_diag(&st);
        assert_int_equal(d.att_status, LVEC_OK);
        printf("    D = I2 (1 %+.0e): att_flags 0x%02x  flags 0x%02x  class %u  reasons 0x%03x  sep %.1e\n",
               dds[k], (unsigned)d.att_flags, (unsigned)d.flags, (unsigned)d.validity, (unsigned)d.reasons,
               (double)d.sep);
        if (dds[k] != 0.0) assert_true((d.att_flags & LVEC_ATT_F_NEAR_SEP) != 0u);
        assert_true((d.flags & LVEC_FLAG_NEAR_SEPARATRIX) != 0u);
        assert_true(d.validity != (uint32_t)LVEC_VALID);
        assert_true((d.reasons & LVEC_VAL_R_SEPARATRIX) != 0u);
        if (dds[k] == 0.0) {
            assert_int_equal(d.regime, LVEC_REGIME_SEPARATRIX);
            assert_int_equal(d.validity, LVEC_INVALID);
        }
        for (int j = 0; j < 200; j++) {
            check_finite_unit(&st, (lvec_time_t)j * 50000 + (j == 199 ? (lvec_time_t)1000000000000 : 0));
        }
        if (dds[k] != 0.0) {
            /* torque-free, the same body: accuracy over 100 periods */
            double e;
            uint32_t fl;
            e = tf_run(&b, 100.0, 200, NULL, &fl, NULL);
            assert_true((fl & LVEC_ATT_F_NEAR_SEP) != 0u);
            printf("    tf sep | D = I2 (1 %+.0e), 100 periods | flags 0x%02x | attitude %.2e rad\n", dds[k],
                   (unsigned)fl, e);
            if (fabs(dds[k]) > 1e-6) worst = fmax(worst, e);
        }
    }
    check_le("torque-free, D = I2 (1 + 1e-4), 100 periods [rad]", worst, TOL_TF_SEP);
    {
        /* where the theta series' tail passes 4 eps (LVEC_ATT_F_TRUNC): D = I2 (1 + 10^-j),
         * |L| = 0.5, as init_lt gives it (T from D), the attitude by reanchor_attitude;
         * once set, the flag stays set closer to the separatrix */
        int set = 0, first = 0;
        for (int j = 3; j <= 15; j++) {
            const double D = 1.6 * (1.0 + pow(10.0, -(double)j));
            const lvec_real L_O[3] = {LVEC_R(0.3), LVEC_R(-0.4), LVEC_R(0.0)};
            const double l3s = (1.0 / D - 1.0) / (1.0 / 2.2 - 1.0);
            const lvec_real w[3] = {(lvec_real)(0.5 * sqrt(1.0 - l3s)), LVEC_R(0.0), (lvec_real)(0.5 * sqrt(l3s) / 2.2)};
            lvec_real q[4];
            body_t b = body(1.0, 1.6, 2.2, 0.0, 0.0, 0.3);
            lvec_cfg c = cfg_free(&b);
            lvec_state st;
            for (int i = 0; i < 4; i++) q[i] = (lvec_real)b.q[i];
            assert_int_equal(lvec_init_lt(&st, &c, L_O, (lvec_real)(0.125 / D), LVEC_R(0.5), 0), LVEC_OK);
            assert_int_equal(lvec_reanchor_attitude(&st, 0, q, w), LVEC_OK);
            const lvec_diagnostics d = lvec_test_diag(&st);
            const int tr = (d.att_flags & LVEC_ATT_F_TRUNC) != 0u;
            printf("    sep scan | D = I2 (1 + 1e-%02d) | sep %.2e | att_flags 0x%02x\n", j, (double)d.sep,
                   (unsigned)d.att_flags);
            check_finite_unit(&st, 1000000);
            if (tr && !set) first = j;
            assert_true(tr || !set);
            set |= tr;
        }
        printf("    measured theta tail beyond 4 eps (LVEC_ATT_F_TRUNC) from D = I2 (1 + 1e-%02d) on\n", first);
        assert_true(set);
    }
}

/* ---- with the SRP torque: scaled scenarios --------------------------------- */

#if LVEC_DOUBLE
#define MODULE_INIT module_init_f64
#else
#define MODULE_INIT module_init_f32
#endif

static int study(void) { return getenv("ATT_STUDY") != NULL; }

#define NBIN 4   /* horizon bins: (0, 1/8], (1/8, 1/4], (1/4, 1/2], (1/2, 1] of the run */
#define NCURVE 48 /* the error against horizon: its largest value in 48 equal slots of the run */

typedef struct {
    full_model_t m;          /* first: the DOP853 context is shared with full_model_rhs */
    lvec_state st, bare;     /* the module; its torque-free twin (a0 = 0: the anchor's frame) */
    double t0, t_end;        /* [s] */
    double err[NBIN];        /* largest attitude error [rad] */
    double bare_err[NBIN];   /* ... of the bare torque-free motion in the anchor's frame */
    double lerr[NBIN];       /* largest angle between lvec's l and the true l [rad] */
    double est[NBIN];        /* the estimate of docs/attitude.md at the bin's end [rad] */
    double curve[NCURVE], lcurve[NCURVE], ecurve[NCURVE]; /* attitude, l, the estimate */
    double eps_t, c0, c1;    /* the state's eps_torque and err_bound constants */
    lvec_diagnostics dg;     /* the state's telemetry */
    double I[3], lgap;       /* the moments; the largest angle of the attitude's L from lvec's l */
    double nu0;
    int bad;
} tq_ctx;

static double vangle(const double a[3], const double b[3]) { return tg_angle(a, b); }

/* the estimate of the attitude error the torque's model leaves (docs/
 * attitude.md, "Re-anchoring and the error budget"), dnu [rad] of true
 * anomaly from the anchor: twice the module's own bound on l, err_bound =
 * c0 + c1 |dnu|, and a phase drift of 16 eps_torque per orbit */
static double att_estimate(const tq_ctx *c, double dnu, double dt)
{
    return 2.0 * (c->c0 + c->c1 * fabs(dnu)) + 16.0 * c->eps_t * fabs(dnu) / (2.0 * PI_D) +
           round_estimate(&c->dg, dt);
}

static int tq_out(double t, const double *y, void *ctx)
{
    tq_ctx *c = (tq_ctx *)ctx;
    const lvec_time_t tm = (lvec_time_t)llround(t * 1000.0);
    lvec_att a, a0;
    lvec_out lo;
    double LO[3], lp[3], qp[4], qb[4];
    if (lvec_predict(&c->st, tm, &lo) != LVEC_OK || lvec_predict_attitude(&c->st, tm, &a) != LVEC_OK ||
        lvec_predict_attitude(&c->bare, tm, &a0) != LVEC_OK) {
        c->bad = 1;
        return 1;
    }
    if (t <= c->t0) return 0;
    const double f = (t - c->t0) / (c->t_end - c->t0);
    const int b = f <= 0.125 ? 0 : (f <= 0.25 ? 1 : (f <= 0.5 ? 2 : 3));
    int slot = (int)(f * NCURVE - 1e-9);
    slot = slot < 0 ? 0 : (slot >= NCURVE ? NCURVE - 1 : slot);
    full_model_L_O(&c->m, y, LO);
    for (int i = 0; i < 3; i++) lp[i] = (double)lo.l_O[i];
    for (int i = 0; i < 4; i++) {
        qp[i] = (double)a.q_BO[i];
        qb[i] = (double)a0.q_BO[i];
    }
    const double e = qangle(qp, y + 3), le = vangle(LO, lp);
    c->lgap = fmax(c->lgap, att_l_gap(&a, &lo, c->I));
    c->err[b] = fmax(c->err[b], e);
    c->bare_err[b] = fmax(c->bare_err[b], qangle(qb, y + 3));
    c->lerr[b] = fmax(c->lerr[b], le);
    c->est[b] = fmax(c->est[b], att_estimate(c, y[7] - c->nu0, t - c->t0));
    c->curve[slot] = fmax(c->curve[slot], e);
    c->ecurve[slot] = fmax(c->ecurve[slot], att_estimate(c, y[7] - c->nu0, t - c->t0));
    c->lcurve[slot] = fmax(c->lcurve[slot], le);
    return 0;
}

/*
 * The full dynamics of scenario `name` with omega and a0 times k (eps / k,
 * kappa0 unchanged) over the fraction tfrac of its run, against the module
 * (initialised as ground would: sim_host/module_init.c) and its torque-free
 * twin. sc receives the scaled scenario.
 */
static void torque_run(const char *name, double k, double tfrac, tq_ctx *c, scenario_t *sc)
{
    char path[128], err[256];
    lvec_cfg cfg;
    snprintf(path, sizeof path, "sim_host/scenarios/validate/%s.scn", name);
    assert_int_equal(scenario_load(path, sc, err, sizeof err), 0);
    for (int i = 0; i < 3; i++) sc->omega_B[i] *= k;
    sc->a0 *= k;
    sc->a1 *= k;
    sc->t_end = sc->t_start + tfrac * (sc->t_end - sc->t_start);
    memset(c, 0, sizeof *c);
    assert_int_equal(MODULE_INIT(sc, &cfg, &c->st), LVEC_OK);
    for (int i = 0; i < 3; i++) c->I[i] = (double)cfg.inertia_B[i];
    {
        const lvec_diagnostics d = lvec_test_diag(&c->st);
        lvec_real w[3], q[4];
        assert_int_equal(d.att_status, LVEC_OK);
        c->eps_t = (double)d.eps_torque;
        c->c0 = (double)d.c0;
        c->c1 = (double)d.c1;
        c->dg = d;
        cfg.a0 = LVEC_R(0.0);
        for (int i = 0; i < 3; i++) w[i] = (lvec_real)sc->omega_B[i];
        for (int i = 0; i < 4; i++) q[i] = (lvec_real)sc->q_BO[i];
        assert_int_equal(lvec_init_omega(&c->bare, &cfg, w, q, llround(sc->t_start * 1000.0)), LVEC_OK);
    }
    double Lb[3];
    scenario_L_B(sc, Lb);
    full_model_init(&c->m, sc, wnorm(Lb));
    c->nu0 = full_kepler_nu(sc->mu, sc->p, sc->e, sc->t_start - sc->t_peri);
    double y[FULL_N];
    full_model_state(&c->m, sc->omega_B, sc->q_BO, c->nu0, y);
    c->t0 = sc->t_start;
    c->t_end = sc->t_end;
    dop853_grid g = {NULL, sc->t_start, sc->dt, scenario_rows(sc)};
    dop853_opts opt = ref_opts(1e-12, 2.0 * PI_D / wnorm(sc->omega_B) / 50.0);
    assert_int_equal(dop853_run(full_model_rhs, c, FULL_N, sc->t_start, y, &g, &opt, tq_out, NULL), DOP853_OK);
    assert_false(c->bad);
}

static void print_torque(const char *name, double k, const tq_ctx *c, double orbits)
{
    printf("    tq %-14s | eps/%g | eps_torque %.2e | orbits %.2f | attitude %.2e %.2e %.2e %.2e | bare %.2e %.2e "
           "%.2e %.2e | l %.2e %.2e %.2e %.2e | estimate %.2e %.2e %.2e %.2e\n",
           name, k, c->eps_t, orbits, c->err[0], c->err[1], c->err[2], c->err[3], c->bare_err[0], c->bare_err[1],
           c->bare_err[2], c->bare_err[3], c->lerr[0], c->lerr[1], c->lerr[2], c->lerr[3], c->est[0], c->est[1],
           c->est[2], c->est[3]);
    if (study()) {
        printf("    curve %s %g %.4f", name, k, orbits);
        for (int i = 0; i < NCURVE; i++) printf(" %.3e", c->curve[i]);
        printf("\n    lcurve %s %g %.4f", name, k, orbits);
        for (int i = 0; i < NCURVE; i++) printf(" %.3e", c->lcurve[i]);
        printf("\n    ecurve %s %g %.4f", name, k, orbits);
        for (int i = 0; i < NCURVE; i++) printf(" %.3e", c->ecurve[i]);
        printf("\n");
    }
}

/* orbits [revolutions of nu] of the scenario's run */
static double run_orbits(const scenario_t *sc)
{
    const double nu1 = full_kepler_nu(sc->mu, sc->p, sc->e, sc->t_end - sc->t_peri);
    const double nu0 = full_kepler_nu(sc->mu, sc->p, sc->e, sc->t_start - sc->t_peri);
    return (nu1 - nu0) / (2.0 * PI_D);
}

/*
 * make test: zmin_e0 and zmax_e0_neg over half their run at eps and eps/2:
 * the error of the module must halve with eps, beat the bare torque-free
 * motion in the anchor's frame by 20, and stay within the estimate of
 * docs/attitude.md. ATT_STUDY=1: every a0 scenario, the whole run, eps,
 * eps/2, eps/4 and the curves (make attitude-report).
 */
static void test_torque_scenarios(void **unused)
{
    static const char *const names[] = {"zmin_e0", "zmax_e0_neg", "axisym_e0", "zmin_e03_neg",
                                        "zmax_e09", "axisym_e09_neg", "zmid_e03"};
    const int ns = study() ? 7 : 2, nk = study() ? 3 : 2;
    double ratio_max = 0.0, worst = 0.0, vs_bare = 0.0, lgap = 0.0, floor_half[7] = {0};
    (void)unused;
    printf("    largest attitude error [rad] over the run's (0,1/8] (1/8,1/4] (1/4,1/2] (1/2,1]\n");
    for (int i = 0; i < ns; i++) {
        double last[3] = {0.0, 0.0, 0.0};
        for (int j = 0; j < nk; j++) {
            static tq_ctx c;
            scenario_t sc;
            const double k = (double)(1 << j);
            torque_run(names[i], k, study() ? 1.0 : 0.5, &c, &sc);
            print_torque(names[i], k, &c, run_orbits(&sc));
            last[j] = c.err[NBIN - 1];
            lgap = fmax(lgap, c.lgap);
            if (j == 1) floor_half[i] = round_estimate(&c.dg, sc.t_end - sc.t_start);
            for (int b = 0; b < NBIN; b++) ratio_max = fmax(ratio_max, c.err[b] / c.est[b]);
            if (j == 0 && strcmp(names[i], "zmid_e03") != 0) {
                /* (zmid_e03: F = 0, l does not move; the bare motion is the model) */
                worst = fmax(worst, c.err[NBIN - 1]);
                vs_bare = fmax(vs_bare, c.err[NBIN - 1] / c.bare_err[NBIN - 1]);
            }
        }
        {
            /* where the rounding term of eps/2's run exceeds twice its error (float, the long
             * runs at e = 0.9), the error is the rates' rounding, not the model's */
            const double r = last[1] / last[0];
            const int floor_ok = floor_half[i] < 2.0 * last[1];
            printf("    measured %-14s error(eps/2) / error(eps), last bin: %.3f%s\n", names[i], r,
                   floor_ok ? "" : " (not checked: the rounding term is larger)");
            if (floor_ok) assert_true(r >= 0.35 && r <= 0.65);
        }
    }
    if (!study()) check_le("with torque, eps, half the run: largest error over its second half [rad]", worst, TOL_TQ);
    check_le("  ... relative to the bare torque-free motion in the anchor's frame", vs_bare, 0.05);
    check_le("  ... error / the estimate of docs/attitude.md, largest", ratio_max, 1.0);
    check_le("the attitude's L, q_BO (J omega_B), against lvec's l, every row [rad]", lgap, TOL_LGAP);
}

/* ---- illumination statistics ---------------------------------------------- */

/* statistics of cos eps over samples of the full motion, and of the
 * module's predictions at the same times */
typedef struct {
    full_model_t m;      /* first: the DOP853 context */
    const lvec_state *st;
    double tw0, tw1;     /* [s] the window */
    double sum, sum2, mn, mx;    /* samples: cos eps = e_r . k_O */
    double psum, psum2, pmn, pmx; /* predictions: means, least min, largest max */
    double out;          /* largest excursion of a sample outside the band predicted at its time */
    long n;
    int bad;
} il_ctx;

static void il_reset(il_ctx *c, double tw0, double tw1)
{
    c->tw0 = tw0;
    c->tw1 = tw1;
    c->sum = c->sum2 = c->psum = c->psum2 = 0.0;
    c->mn = c->pmn = 2.0;
    c->mx = c->pmx = -2.0;
    c->out = -2.0;
    c->n = 0;
}

static int il_out(double t, const double *y, void *ctx)
{
    il_ctx *c = (il_ctx *)ctx;
    lvec_illum_stat s;
    double k[3];
    if (t < c->tw0 || t > c->tw1) return 0;
    if (lvec_illum(c->st, (lvec_time_t)llround(t * 1000.0), &s) != LVEC_OK) {
        c->bad = 1;
        return 1;
    }
    full_quat_rotate(y + 3, c->m.k_B, k);
    const double ce = sin(y[7]) * k[0] + cos(y[7]) * k[2];
    c->sum += ce;
    c->sum2 += ce * ce;
    c->mn = fmin(c->mn, ce);
    c->mx = fmax(c->mx, ce);
    c->psum += (double)s.cos_eps_mean;
    c->psum2 += (double)s.cos2_eps_mean;
    c->pmn = fmin(c->pmn, (double)s.cos_eps_min);
    c->pmx = fmax(c->pmx, (double)s.cos_eps_max);
    c->out = fmax(c->out, fmax(ce - (double)s.cos_eps_max, (double)s.cos_eps_min - ce));
    c->n++;
    return 0;
}

/* the window's figures: |mean - predicted|, |mean of cos^2 - predicted|,
 * how far the sampled extremes stay inside the predicted band (coverage) */
static void il_figures(const il_ctx *c, double *d1, double *d2, double *din)
{
    const double nn = (double)c->n;
    *d1 = fabs(c->sum / nn - c->psum / nn);
    *d2 = fabs(c->sum2 / nn - c->psum2 / nn);
    *din = fmax(c->mn - c->pmn, c->pmx - c->mx);
}

/* the unit quaternion of the least rotation taking unit a onto unit b (not antipodal) */
static void quat_between(const double a[3], const double b[3], double q[4])
{
    double n;
    q[0] = 1.0 + a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    q[1] = a[1] * b[2] - a[2] * b[1];
    q[2] = a[2] * b[0] - a[0] * b[2];
    q[3] = a[0] * b[1] - a[1] * b[0];
    n = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    for (int i = 0; i < 4; i++) q[i] /= n;
}

/*
 * Torque-free, on a slow orbit (the Sun line turns by 0.02 rad over the
 * 1000 spin periods): bodies with the torque axis circulating (both
 * regimes), on the cn and the sn axis, axisymmetric, a sphere, an oblique
 * k_B on a tensor in rotated axes; l at 14, 53 and 107 degrees from e_r.
 * Sampled at P/40.
 */
static void test_illum_torque_free(void **unused)
{
    static const double qr[4] = {0.8, 0.3, -0.4, 0.3348};
    static const double k_obl[3] = {0.36, -0.48, 0.8};
    static const double zs[3] = {0.97, 0.6, -0.3};
    static const char *const names[7] = {"k circulates (about Imax)", "k circulates (about Imin)", "k on the cn axis",
                                         "k on the sn axis", "axisymmetric, k symmetric", "sphere",
                                         "tensor, oblique k_B"};
    body_t bs[7];
    double emean = 0.0, emean2 = 0.0, ein = 0.0, eout = -2.0;
    (void)unused;
    bs[0] = body(1.0, 1.6, 2.2, 0.09, -0.12, 0.30);
    bs[1] = body(2.2, 1.6, 1.0, 0.07, -0.10, 0.40);
    bs[2] = body(1.0, 1.6, 2.2, 0.40, -0.10, 0.07);
    bs[3] = body(1.0, 2.2, 1.6, 0.09, 0.30, -0.12);
    bs[4] = body(1.0, 1.0, 1.6, 0.1, -0.05, 0.3);
    bs[5] = body(1.2, 1.2, 1.2, 0.1, -0.2, 0.15);
    bs[6] = body(1.0, 1.6, 2.2, 0.09, -0.12, 0.30);
    rotate_body(&bs[6], qr, k_obl);
    for (int k = 0; k < 7; k++) {
        for (int iz = 0; iz < 3; iz++) {
            static il_ctx c;
            body_t b;
            lvec_state st;
            lvec_cfg cfg;
            scenario_t sc;
            double Lb[3], lB[3], lO[3], y[FULL_N], d1, d2, din;
            /* l_O at acos(zs) from e_r(nu = 0) = Z, in the XZ plane */
            const double ex = sqrt(1.0 - zs[iz] * zs[iz]);
            rounded(&bs[k], &b);
            cfg = cfg_free(&b);
            cfg.mu = LVEC_R(7.6e8);
            sc = scenario_of(&b, &cfg);
            scenario_L_B(&sc, Lb);
            for (int i = 0; i < 3; i++) lB[i] = Lb[i] / wnorm(Lb);
            lO[0] = ex;
            lO[1] = 0.0;
            lO[2] = zs[iz];
            quat_between(lB, lO, b.q);
            rounded(&b, &b);
            sc = scenario_of(&b, &cfg);
            assert_int_equal(init_body(&st, &cfg, &b, 0), LVEC_OK);
            memset(&c, 0, sizeof c);
            full_model_init(&c.m, &sc, wnorm(Lb));
            c.st = &st;
            full_model_state(&c.m, b.w, b.q, 0.0, y);
            const double P = 2.0 * PI_D / wnorm(b.w), h = floor(P / 40.0 * 1000.0) / 1000.0;
            il_reset(&c, 0.0, 1e30);
            dop853_grid g = {NULL, 0.0, h, 40001};
            dop853_opts opt = ref_opts(1e-11, P / 50.0);
            assert_int_equal(dop853_run(full_model_rhs, &c, FULL_N, 0.0, y, &g, &opt, il_out, NULL), DOP853_OK);
            assert_false(c.bad);
            il_figures(&c, &d1, &d2, &din);
            printf("    illum %-26s z %+.2f | mean %+.4f / %+.4f | mean2 %.4f / %.4f | min %+.4f / %+.4f | max "
                   "%+.4f / %+.4f | outside %.1e\n",
                   names[k], zs[iz], c.sum / (double)c.n, c.psum / (double)c.n, c.sum2 / (double)c.n,
                   c.psum2 / (double)c.n, c.mn, c.pmn, c.mx, c.pmx, c.out);
            emean = fmax(emean, d1);
            emean2 = fmax(emean2, d2);
            ein = fmax(ein, din);
            eout = fmax(eout, c.out);
        }
    }
    check_le("illum, torque-free, 1000 periods: |mean of cos eps - predicted|", emean, 2e-3);
    check_le("illum, torque-free: |mean of cos^2 eps - predicted|", emean2, 2e-3);
    check_le("illum, torque-free: sampled min/max inside the predicted band by", ein, 1e-2);
    check_le("illum, torque-free: samples outside the predicted band by", eout, TOL_IL_OUT);
}

/*
 * With the torque (zmin_e0, and zmax_e0_neg), four windows of 40 spin
 * periods each: the Sun line turns by ~0.7 rad within a window of these
 * scaled orbits, so the prediction is taken at every sample (l and e_r
 * at that time) and averaged alike.
 */
static void test_illum_torque(void **unused)
{
    static const char *const names[2] = {"zmin_e0", "zmax_e0_neg"};
    double emean = 0.0, emean2 = 0.0, eout = -2.0, ein = 0.0;
    (void)unused;
    for (int s = 0; s < 2; s++) {
        static il_ctx c;
        char path[128], err[256];
        scenario_t sc;
        lvec_state st;
        lvec_cfg cfg;
        double Lb[3], y[FULL_N], t;
        snprintf(path, sizeof path, "sim_host/scenarios/validate/%s.scn", names[s]);
        assert_int_equal(scenario_load(path, &sc, err, sizeof err), 0);
        assert_int_equal(MODULE_INIT(&sc, &cfg, &st), LVEC_OK);
        scenario_L_B(&sc, Lb);
        memset(&c, 0, sizeof c);
        full_model_init(&c.m, &sc, wnorm(Lb));
        c.st = &st;
        full_model_state(&c.m, sc.omega_B, sc.q_BO, full_kepler_nu(sc.mu, sc.p, sc.e, sc.t_start - sc.t_peri), y);
        const double P = 2.0 * PI_D / wnorm(sc.omega_B), h = floor(P / 40.0 * 1000.0) / 1000.0;
        t = sc.t_start;
        for (int w = 0; w < 4; w++) {
            const double tc = sc.t_start + (0.1 + 0.25 * w) * (sc.t_end - sc.t_start);
            double d1, d2, din;
            il_reset(&c, tc - 20.0 * P, tc + 20.0 * P);
            const long n = (long)((c.tw1 - t) / h) + 1;
            dop853_grid g = {NULL, t, h, n};
            dop853_opts opt = ref_opts(1e-11, P / 50.0);
            assert_int_equal(dop853_run(full_model_rhs, &c, FULL_N, t, y, &g, &opt, il_out, NULL), DOP853_OK);
            assert_false(c.bad);
            t += (double)(n - 1) * h;
            il_figures(&c, &d1, &d2, &din);
            printf("    illum %-12s window %5.0f s +- 20 periods | mean %+.4f / %+.4f | mean2 %.4f / %.4f | min "
                   "%+.4f / %+.4f | max %+.4f / %+.4f | outside %.1e\n",
                   names[s], tc, c.sum / (double)c.n, c.psum / (double)c.n, c.sum2 / (double)c.n,
                   c.psum2 / (double)c.n, c.mn, c.pmn, c.mx, c.pmx, c.out);
            emean = fmax(emean, d1);
            emean2 = fmax(emean2, d2);
            eout = fmax(eout, c.out);
            ein = fmax(ein, din);
        }
    }
    check_le("illum with torque, 40-period windows: |mean of cos eps - predicted|", emean, 1e-2);
    check_le("illum with torque: |mean of cos^2 eps - predicted|", emean2, 1e-2);
    check_le("illum with torque: samples outside the predicted band by", eout, 1e-2);
    check_le("illum with torque: window extremes inside the band by (coverage)", ein, 1e-1);
}

/* ---- re-anchoring and the error estimate --------------------------------- */

/*
 * The error estimate of docs/attitude.md ("Re-anchoring and the error
 * budget") for the state st built from cfg, omega_B w and q at t0, with
 * relative inertia uncertainty sig_I on each moment and the anchor's own
 * attitude uncertainty sig_q [rad], dt [s] after the anchor:
 *   the rates' derivatives by central differences of the module's own rates
 *   (lvec_*_diag's omega_x, omega_psi) with one moment moved by +-h I_i and
 *   omega_B held (it is the measurement); a rate error (d omega_x, d Omega_psi)
 *   turns the attitude after dt by the rotation vector
 *     dt [(d omega_x / omega_x) (omega - Omega_psi l) + d Omega_psi l],
 *   whose size, with |omega - Omega_psi l|^2 = |omega|^2 - 2 Omega_psi |L|/D + Omega_psi^2
 *   at the polhode's largest |omega|, and (omega - Omega_psi l) . l = |L|/D - Omega_psi, is
 *     dt sqrt(a^2 W^2 + 2 a b (|L|/D - Omega_psi) + b^2),  a = d omega_x / omega_x, b = d Omega_psi;
 *   the moments' contributions and sig_q summed in quadrature.
 */
typedef struct {
    double g[3]; /* [rad/s] per unit relative sigma of moment i: the attitude's drift rate */
} ra_sens;

static void rates_of(const lvec_cfg *cfg, const lvec_real w[3], const lvec_real q[4], double *wx, double *wp,
                     double *L, double *D)
{
    lvec_state s;
    assert_int_equal(lvec_init_omega(&s, cfg, w, q, 0), LVEC_OK);
    const lvec_diagnostics d = lvec_test_diag(&s);
    *wx = (double)d.omega_x;
    *wp = (double)d.omega_psi;
    *L = (double)d.att_L;
    *D = (double)d.att_D;
}

static void estimate_sens(const lvec_cfg *cfg, const lvec_real w[3], const lvec_real q[4], ra_sens *s)
{
    double wx, wp, L, D, w2max = 0.0;
    rates_of(cfg, w, q, &wx, &wp, &L, &D);
    {
        /* the largest |omega|^2 over the polhode: at l_mid = 0 or at its largest (energy, |L|) */
        const double I[3] = {(double)cfg->inertia_B[0], (double)cfg->inertia_B[1], (double)cfg->inertia_B[2]};
        for (int m = 0; m < 3; m++) {
            /* l on the two axes other than m, from |l| = 1 and sum l_i^2 / I_i = 1/D */
            const int i = (m + 1) % 3, j = (m + 2) % 3;
            const double li2 = (1.0 / D - 1.0 / I[j]) / (1.0 / I[i] - 1.0 / I[j]);
            if (li2 >= 0.0 && li2 <= 1.0) {
                const double v = L * L * (li2 / (I[i] * I[i]) + (1.0 - li2) / (I[j] * I[j]));
                w2max = fmax(w2max, v);
            }
        }
    }
    const double W2 = w2max - 2.0 * wp * L / D + wp * wp, ul = L / D - wp;
    for (int i = 0; i < 3; i++) {
        const double h = 1e-4;
        lvec_cfg c = *cfg;
        double xp, pp, xm, pm, Lp, Dp;
        c.inertia_B[i] = (lvec_real)((double)cfg->inertia_B[i] * (1.0 + h));
        rates_of(&c, w, q, &xp, &pp, &Lp, &Dp);
        c.inertia_B[i] = (lvec_real)((double)cfg->inertia_B[i] * (1.0 - h));
        rates_of(&c, w, q, &xm, &pm, &Lp, &Dp);
        const double a = (xp - xm) / (2.0 * h) / wx, b = (pp - pm) / (2.0 * h);
        s->g[i] = sqrt(fmax(0.0, a * a * W2 + 2.0 * a * b * ul + b * b));
    }
}

static double estimate_at(const ra_sens *s, const double sig_I[3], double sig_q, double dt)
{
    double v = sig_q * sig_q;
    for (int i = 0; i < 3; i++) v += (sig_I[i] * s->g[i] * dt) * (sig_I[i] * s->g[i] * dt);
    return sqrt(v);
}

#define RA_NH 5
typedef struct {
    full_model_t m; /* first: the DOP853 context */
    lvec_state st;  /* predicts with the moments off */
    double t_re;    /* [s] re-anchoring time */
    double e_at;    /* the prediction at the re-anchor's epoch against the measurement [rad] */
    double g_at;    /* ... its L against lvec's l there [rad] */
    double Ip[3];   /* the module's moments */
    double err[2][RA_NH];
    int seg, ih, bad;
} ra_ctx;

static const double ra_h[RA_NH] = {3.0, 10.0, 30.0, 100.0, 300.0}; /* [periods] */

static int ra_out(double t, const double *y, void *ctx)
{
    ra_ctx *c = (ra_ctx *)ctx;
    const lvec_time_t tm = (lvec_time_t)llround(t * 1000.0);
    lvec_att a;
    double qp[4];
    if (c->seg == 0 && fabs(t - c->t_re) < 1e-6) {
        /* the measured attitude and rate: the truth's */
        lvec_real qm[4], wm[3];
        for (int i = 0; i < 4; i++) qm[i] = (lvec_real)y[3 + i];
        for (int i = 0; i < 3; i++) wm[i] = (lvec_real)(c->m.l_scale * y[i] / c->m.inertia_B[i]);
        lvec_out o;
        if (lvec_reanchor_attitude(&c->st, tm, qm, wm) != LVEC_OK || lvec_predict_attitude(&c->st, tm, &a) != LVEC_OK ||
            lvec_predict(&c->st, tm, &o) != LVEC_OK) {
            c->bad = 1;
            return 1;
        }
        c->g_at = att_l_gap(&a, &o, c->Ip);
        for (int i = 0; i < 4; i++) qp[i] = (double)a.q_BO[i];
        double qmd[4];
        for (int i = 0; i < 4; i++) qmd[i] = (double)qm[i];
        c->e_at = qangle(qp, qmd);
        c->seg = 1;
        c->ih = 0;
        return 0;
    }
    if (lvec_predict_attitude(&c->st, tm, &a) != LVEC_OK) {
        c->bad = 1;
        return 1;
    }
    for (int i = 0; i < 4; i++) qp[i] = (double)a.q_BO[i];
    if (c->ih < RA_NH) c->err[c->seg][c->ih++] = qangle(qp, y + 3);
    return 0;
}

/*
 * The body (1, 1.6, 2.2) is known with its moments off by 1e-3 (+, -, +);
 * the truth is the full integration with the true moments. The estimate for
 * sig_I = 1e-3 on each moment against the error at 3 .. 300 periods, from
 * the anchor and after re-anchoring to the true attitude and rate at 301
 * periods.
 */
static void test_reanchor_estimate(void **unused)
{
    static const double I[3] = {1.0, 1.6, 2.2}, w[3] = {0.09, -0.12, 0.30}, sg[3] = {1.0, -1.0, 1.0};
    static const double sig_I[3] = {1e-3, 1e-3, 1e-3};
    static ra_ctx c;
    lvec_cfg cfg;
    lvec_real wr[3], qr[4];
    ra_sens s;
    double rmin = 1e9, rmax = 0.0, ts[2 * RA_NH + 1], y[FULL_N];
    (void)unused;
    memset(&c, 0, sizeof c);
    body_t b = body(I[0], I[1], I[2], w[0], w[1], w[2]), bp = b;
    for (int i = 0; i < 3; i++) bp.J[i] = I[i] * (1.0 + 1e-3 * sg[i]);
    cfg = cfg_free(&bp);
    for (int i = 0; i < 3; i++) c.Ip[i] = (double)cfg.inertia_B[i];
    for (int i = 0; i < 3; i++) wr[i] = (lvec_real)w[i];
    for (int i = 0; i < 4; i++) qr[i] = (lvec_real)b.q[i];
    assert_int_equal(lvec_init_omega(&c.st, &cfg, wr, qr, 0), LVEC_OK);
    estimate_sens(&cfg, wr, qr, &s);
    {
        scenario_t sc = scenario_of(&b, &cfg);
        double Lb[3];
        scenario_L_B(&sc, Lb);
        full_model_init(&c.m, &sc, wnorm(Lb));
    }
    const double P = 2.0 * PI_D / wnorm(w);
    for (int i = 0; i < RA_NH; i++) ts[i] = floor(ra_h[i] * P * 1000.0) / 1000.0;
    c.t_re = ts[RA_NH - 1] + 1.0;
    ts[RA_NH] = c.t_re;
    for (int i = 0; i < RA_NH; i++) ts[RA_NH + 1 + i] = c.t_re + ts[i];
    full_model_state(&c.m, w, b.q, 0.0, y);
    dop853_grid g = {ts, 0.0, 0.0, 2 * RA_NH + 1};
    dop853_opts opt = ref_opts(1e-13, P / 100.0);
    assert_int_equal(dop853_run(full_model_rhs, &c, FULL_N, 0.0, y, &g, &opt, ra_out, NULL), DOP853_OK);
    assert_false(c.bad);
    printf("    moments off by 1e-3 (+ - +); the estimate for sig_I = 1e-3 on each, sig_q = 1e-3 rad:\n");
    for (int sgm = 0; sgm < 2; sgm++) {
        for (int i = 0; i < RA_NH; i++) {
            const double dt = ts[i], est = estimate_at(&s, sig_I, 1e-3, dt);
            printf("    reanchor %s | %5.0f periods | error %.3e rad | estimate %.3e rad\n",
                   sgm ? "after" : "from ", ra_h[i], c.err[sgm][i], est);
            if (c.err[sgm][i] < 0.3) {
                rmin = fmin(rmin, c.err[sgm][i] / est);
                rmax = fmax(rmax, c.err[sgm][i] / est);
            }
        }
    }
    /* the measured L (the module's tensor) is off the polhode of the kept D by
     * the tensor's error: the anchor's attitude is turned by as much onto it */
    check_le("re-anchor: the prediction at its epoch against the measurement [rad]", c.e_at, 1e-3);
    check_le("re-anchor: its L against lvec's l (the measured direction) [rad]", c.g_at, TOL_LGAP);
    check_le("re-anchor: error 3 periods after / 3 periods after the first anchor", c.err[1][0] / c.err[0][0], 2.0);
    check_le("re-anchor: error / estimate, largest (error < 0.3 rad)", rmax, 1.8);
    check_le("re-anchor: estimate / error, largest (error < 0.3 rad)", 1.0 / rmin, 5.0);
    {
        /* a rigid spin (sphere): re-anchored to an l on the other side, the
         * attitude at the new epoch is the measured one, its rate the measured rate */
        body_t sp = body(1.2, 1.2, 1.2, 0.1, 0.02, 0.3);
        const lvec_real w2[3] = {LVEC_R(-0.1), LVEC_R(0.02), LVEC_R(-0.3)};
        lvec_state st;
        lvec_cfg c2 = cfg_free(&sp);
        lvec_att a;
        double qo[4], qi[4];
        assert_int_equal(init_body(&st, &c2, &sp, 0), LVEC_OK);
        assert_int_equal(lvec_reanchor_attitude(&st, 5000, qr, w2), LVEC_OK);
        assert_int_equal(lvec_predict_attitude(&st, 5000, &a), LVEC_OK);
        for (int i = 0; i < 4; i++) {
            qo[i] = (double)a.q_BO[i];
            qi[i] = (double)qr[i];
        }
        check_le("rigid re-anchor to a reversed l: attitude at the epoch [rad]", qangle(qo, qi), TOL_RA_AT);
        check_le("  ... its body rate [rad/s]", fabs((double)a.omega_B[2] - (double)w2[2]), 1e-5);
    }
}

/* ---- statuses, and the attitude through the other calls ------------------- */

/* A state with the torque (the body of test_reanchor_estimate on the
 * scaled orbit of sim_host/scenarios/validate, a0 = 1.4e-4 N m). */
static void state_torque(lvec_state *st, lvec_cfg *cfg, lvec_real w[3], lvec_real q[4])
{
    body_t b = body(1.0, 1.6, 2.2, 0.09, -0.12, 0.30);
    *cfg = cfg_free(&b);
    cfg->a0 = LVEC_R(1.4e-4);
    cfg->e = LVEC_R(0.0);
    for (int i = 0; i < 3; i++) w[i] = (lvec_real)b.w[i];
    for (int i = 0; i < 4; i++) q[i] = (lvec_real)b.q[i];
    assert_int_equal(lvec_init_omega(st, cfg, w, q, 0), LVEC_OK);
}

static void qd(const lvec_att *a, double q[4])
{
    for (int i = 0; i < 4; i++) q[i] = (double)a->q_BO[i];
}

/* the largest angle between the attitudes of two states at n times in [t1, t2] */
static double att_diff(const lvec_state *a, const lvec_state *b, lvec_time_t t1, lvec_time_t t2, int n)
{
    double worst = 0.0;
    for (int j = 0; j < n; j++) {
        const lvec_time_t t = t1 + (t2 - t1) * j / (n - 1);
        lvec_att x, y;
        double qx[4], qy[4];
        assert_int_equal(lvec_predict_attitude(a, t, &x), LVEC_OK);
        assert_int_equal(lvec_predict_attitude(b, t, &y), LVEC_OK);
        qd(&x, qx);
        qd(&y, qy);
        worst = fmax(worst, qangle(qx, qy));
    }
    return worst;
}

#if LVEC_DOUBLE
#define TOL_CARRY 1e-12 /* a re-anchor's attitude against the original's prediction */
#else
#define TOL_CARRY 1e-5
#endif

/* a corrupt state's status: LVEC_E_STATE where the flip hits an identity
 * word, LVEC_E_CORRUPT elsewhere */
static int is_corrupt(lvec_status rc) { return rc == LVEC_E_CORRUPT || rc == LVEC_E_STATE; }

/* A call on a corrupt state: refused with its output as it was (snap; counted
 * in *n), or, for a byte the call does not read, the good state's output */
static void refused_or_same(lvec_status rc, const void *out, const void *good, const void *snap, size_t len, int *n)
{
    if (rc == LVEC_OK) {
        assert_memory_equal(out, good, len);
    } else {
        assert_true(is_corrupt(rc));
        assert_memory_equal(out, snap, len);
        (*n)++;
    }
}

/* NULL, non-finite, non-unit, out of range, time, a1, no attitude, a corrupt
 * state: the status, and the caller's objects byte-identical */
static void test_statuses(void **unused)
{
    lvec_state st, snap, s2;
    lvec_cfg cfg;
    lvec_real w[3], q[4], bad[4];
    lvec_att a, a_snap;
    lvec_illum_stat il, il_snap;
    const lvec_real nan = from_bits(BITS_NAN), inf = from_bits(BITS_INF);
    int rows = 0;
    (void)unused;
    state_torque(&st, &cfg, w, q);
    snap = st;
    memset(&a, 0xA5, sizeof a);
    a_snap = a;
    memset(&il, 0x5A, sizeof il);
    il_snap = il;
#define SAME()                                                                                     \
    do {                                                                                           \
        assert_memory_equal(&st, &snap, sizeof st);                                                \
        assert_memory_equal(&a, &a_snap, sizeof a);                                                \
        assert_memory_equal(&il, &il_snap, sizeof il);                                             \
        rows++;                                                                                    \
    } while (0)
#define ROW(call, want)                                                                            \
    do {                                                                                           \
        assert_int_equal((call), (want));                                                          \
        SAME();                                                                                    \
    } while (0)
    ROW(lvec_predict_attitude(NULL, 1000, &a), LVEC_E_NULL);
    ROW(lvec_predict_attitude(&st, 1000, NULL), LVEC_E_NULL);
    ROW(lvec_illum(NULL, 1000, &il), LVEC_E_NULL);
    ROW(lvec_illum(&st, 1000, NULL), LVEC_E_NULL);
    ROW(lvec_reanchor_attitude(NULL, 1000, q, w), LVEC_E_NULL);
    ROW(lvec_reanchor_attitude(&st, 1000, NULL, w), LVEC_E_NULL);
    ROW(lvec_reanchor_attitude(&st, 1000, q, NULL), LVEC_E_NULL);
    ROW(lvec_predict_attitude(&st, INT64_MAX, &a), LVEC_E_TIME);
    ROW(lvec_predict_attitude(&st, INT64_MIN, &a), LVEC_E_TIME);
    ROW(lvec_illum(&st, INT64_MAX, &il), LVEC_E_TIME);
    ROW(lvec_reanchor_attitude(&st, INT64_MAX, q, w), LVEC_E_TIME);
    for (int i = 0; i < 7; i++) {
        for (int v = 0; v < 3; v++) {
            const lvec_real x = (v == 0) ? nan : ((v == 1) ? inf : -inf);
            lvec_real wb[3] = {w[0], w[1], w[2]};
            memcpy(bad, q, sizeof bad);
            if (i < 4) bad[i] = x;
            else wb[i - 4] = x;
            ROW(lvec_reanchor_attitude(&st, 1000, bad, wb), LVEC_E_NONFINITE);
        }
    }
    for (int i = 0; i < 4; i++) bad[i] = q[i] * LVEC_R(1.01); /* |q| = 1.01 */
    ROW(lvec_reanchor_attitude(&st, 1000, bad, w), LVEC_E_QUAT);
    for (int i = 0; i < 4; i++) bad[i] = LVEC_R(0.0);
    ROW(lvec_reanchor_attitude(&st, 1000, bad, w), LVEC_E_QUAT);
    {
        const lvec_real big[3] = {LVEC_R(2e3), LVEC_R(0.0), LVEC_R(0.0)}, zero[3] = {0, 0, 0};
        ROW(lvec_reanchor_attitude(&st, 1000, q, big), LVEC_E_RANGE);
        ROW(lvec_reanchor_attitude(&st, 1000, q, zero), LVEC_E_L_ZERO);
    }
    /* corrupt states: every byte in turn flipped; predict_attitude and illum
     * refuse (the caller's objects untouched) or, for a byte they do not
     * read, give the good state's output bit for bit; reanchor_attitude
     * checks every block */
    {
        lvec_att a_good;
        lvec_illum_stat il_good;
        int n_att = 0, n_il = 0, n_re = 0;
        lvec_att a_re;
        assert_int_equal(lvec_predict_attitude(&snap, 1000, &a_good), LVEC_OK);
        assert_int_equal(lvec_illum(&snap, 1000, &il_good), LVEC_OK);
        {
            lvec_state re = snap;
            assert_int_equal(lvec_reanchor_attitude(&re, 1000, q, w), LVEC_OK);
            assert_int_equal(lvec_predict_attitude(&re, 5000, &a_re), LVEC_OK);
        }
        for (size_t byte = 0; byte < sizeof st; byte++) {
            lvec_state bad_st = snap, bad_snap;
            lvec_att x = a_snap;
            lvec_illum_stat y = il_snap;
            lvec_status rc;
            ((uint8_t *)&bad_st)[byte] ^= 0x10u;
            bad_snap = bad_st;
            refused_or_same(lvec_predict_attitude(&bad_st, 1000, &x), &x, &a_good, &a_snap, sizeof x, &n_att);
            refused_or_same(lvec_illum(&bad_st, 1000, &y), &y, &il_good, &il_snap, sizeof y, &n_il);
            rc = lvec_reanchor_attitude(&bad_st, 1000, q, w);
            if (rc == LVEC_OK) {
                /* a byte of a block not in use (the a1 block): the re-anchor's prediction as the good one's */
                assert_int_equal(lvec_predict_attitude(&bad_st, 5000, &x), LVEC_OK);
                assert_memory_equal(&x, &a_re, sizeof x);
            } else {
                assert_true(is_corrupt(rc));
                assert_memory_equal(&bad_st, &bad_snap, sizeof bad_st);
                n_re++;
            }
        }
        printf("    corrupt: of %zu single-byte flips, refused by predict_attitude %d, illum %d, "
               "reanchor_attitude %d\n",
               sizeof st, n_att, n_il, n_re);
        assert_true(n_att > 0 && n_il > 0 && n_re >= n_att && n_re >= n_il);
    }
    /* a1 != 0: no attitude; the illumination is there */
    {
        lvec_cfg c1 = cfg;
        c1.a1 = LVEC_R(5e-5);
        assert_int_equal(lvec_init_omega(&st, &c1, w, q, 0), LVEC_OK);
        snap = st;
        assert_int_equal(lvec_test_diag(&st).att_status, LVEC_E_ATT_A1);
        ROW(lvec_predict_attitude(&st, 1000, &a), LVEC_E_ATT_A1);
        ROW(lvec_reanchor_attitude(&st, 1000, q, w), LVEC_E_ATT_A1);
        assert_int_equal(lvec_illum(&st, 1000, &il), LVEC_OK);
        il = il_snap;
    }
    /* init_lt: no attitude until lvec_*_reanchor_attitude gives it one */
    {
        lvec_state lt;
        lvec_out o;
        lvec_att x;
        double qx[4], qq[4];
        state_torque(&s2, &cfg, w, q);
        assert_int_equal(lvec_predict(&s2, 0, &o), LVEC_OK);
        {
            const lvec_diagnostics d = lvec_test_diag(&s2);
            const lvec_real L_O[3] = {o.l_O[0] * d.L, o.l_O[1] * d.L, o.l_O[2] * d.L};
            assert_int_equal(lvec_init_lt(&lt, &cfg, L_O, LVEC_R(0.5) * d.L * (d.L / d.D), d.cos_lk, 0), LVEC_OK);
        }
        st = lt;
        snap = st;
        assert_int_equal(lvec_test_diag(&st).att_status, LVEC_E_NO_ATTITUDE);
        ROW(lvec_predict_attitude(&st, 1000, &a), LVEC_E_NO_ATTITUDE);
        assert_int_equal(lvec_illum(&lt, 1000, &il), LVEC_OK);
        il = il_snap;
        assert_int_equal(lvec_reanchor_attitude(&lt, 2000, q, w), LVEC_OK);
        assert_int_equal(lvec_predict_attitude(&lt, 2000, &x), LVEC_OK);
        qd(&x, qx);
        for (int i = 0; i < 4; i++) qq[i] = (double)q[i];
        /* with the torque the mean actions are off the measured ones by O(eps): the
         * anchor's attitude is turned by as much onto the measured L direction */
        check_le("init_lt, then reanchor_attitude (torque): the attitude at its epoch [rad]", qangle(qx, qq),
                 1e-2);
        {
            lvec_out o2;
            const double Ib[3] = {(double)cfg.inertia_B[0], (double)cfg.inertia_B[1], (double)cfg.inertia_B[2]};
            assert_int_equal(lvec_predict(&lt, 2000, &o2), LVEC_OK);
            check_le("  ... its L against lvec's l there [rad]", att_l_gap(&x, &o2, Ib), TOL_LGAP);
        }
    }
    printf("    measured status rows: %d, each with the caller's objects byte-identical\n", rows);
#undef ROW
#undef SAME
}

/* the attitude through reanchor_epoch, reanchor_l, a checkpoint and restore,
 * and lvec_*_est_state */
static void test_carry(void **unused)
{
    lvec_state st, s2;
    lvec_cfg cfg;
    lvec_real w[3], q[4];
    const lvec_time_t t1 = 3600000, t2 = 14400000;
    (void)unused;
    for (int tq = 0; tq < 2; tq++) {
        const char *what = tq ? "with torque" : "torque-free";
        char line[160];
        state_torque(&st, &cfg, w, q);
        if (!tq) {
            cfg.a0 = LVEC_R(0.0);
            assert_int_equal(lvec_init_omega(&st, &cfg, w, q, 0), LVEC_OK);
        }
        /* reanchor_epoch */
        s2 = st;
        assert_int_equal(lvec_reanchor_epoch(&s2, t1), LVEC_OK);
        assert_int_equal(lvec_test_diag(&s2).att_status, LVEC_OK);
        snprintf(line, sizeof line, "%s: reanchor_epoch at 1 h, attitude to 4 h against the original [rad]", what);
        check_le(line, att_diff(&st, &s2, t1, t2, 64), TOL_CARRY);
        /* reanchor_l with the predicted L, and with an L turned by 1e-3 rad */
        {
            lvec_out o;
            lvec_att x, y;
            double qx[4], qy[4];
            const lvec_diagnostics d = lvec_test_diag(&st);
            assert_int_equal(lvec_predict(&st, t1, &o), LVEC_OK);
            lvec_real L_O[3] = {o.l_O[0] * d.L, o.l_O[1] * d.L, o.l_O[2] * d.L};
            s2 = st;
            assert_int_equal(lvec_reanchor_l(&s2, L_O, t1), LVEC_OK);
            snprintf(line, sizeof line, "%s: reanchor_l with the predicted L, attitude to 4 h [rad]", what);
            check_le(line, att_diff(&st, &s2, t1, t2, 64), TOL_CARRY);
            /* turned about Y by 1e-3 rad: the attitude at t1 is turned by as much */
            {
                const double c = cos(1e-3), s = sin(1e-3);
                const double lx = (double)L_O[0], lz = (double)L_O[2];
                L_O[0] = (lvec_real)(c * lx + s * lz);
                L_O[2] = (lvec_real)(-s * lx + c * lz);
            }
            s2 = st;
            assert_int_equal(lvec_reanchor_l(&s2, L_O, t1), LVEC_OK);
            assert_int_equal(lvec_predict_attitude(&st, t1, &x), LVEC_OK);
            assert_int_equal(lvec_predict_attitude(&s2, t1, &y), LVEC_OK);
            qd(&x, qx);
            qd(&y, qy);
            {
                /* the least rotation from the predicted l onto the measured one */
                const double lp[3] = {(double)o.l_O[0], (double)o.l_O[1], (double)o.l_O[2]};
                const double lm[3] = {(double)L_O[0], (double)L_O[1], (double)L_O[2]};
                snprintf(line, sizeof line, "%s: reanchor_l with L turned about Y by 1e-3 rad: attitude turn [rad]",
                         what);
                check_le(line, fabs(qangle(qx, qy) - tg_angle(lp, lm)), TOL_TURN);
            }
        }
        /* checkpoint and restore: predictions bit for bit */
        {
            uint8_t buf[LVEC_CKPT_SIZE];
            size_t used;
            lvec_state r;
            assert_int_equal(lvec_reanchor_epoch(&st, t1), LVEC_OK);
            assert_int_equal(lvec_checkpoint(&st, buf, sizeof buf, &used), LVEC_OK);
            memset(&r, 0, sizeof r);
            assert_int_equal(lvec_restore(&r, buf, used), LVEC_OK);
            for (int j = 0; j < 32; j++) {
                const lvec_time_t t = t1 + (lvec_time_t)j * 997003;
                lvec_att x, y;
                lvec_illum_stat u, v;
                memset(&x, 0, sizeof x);
                memset(&y, 0, sizeof y);
                assert_int_equal(lvec_predict_attitude(&st, t, &x), LVEC_OK);
                assert_int_equal(lvec_predict_attitude(&r, t, &y), LVEC_OK);
                assert_memory_equal(&x, &y, sizeof x);
                assert_int_equal(lvec_illum(&st, t, &u), LVEC_OK);
                assert_int_equal(lvec_illum(&r, t, &v), LVEC_OK);
                assert_memory_equal(&u, &v, sizeof u);
            }
            printf("    measured %s: checkpoint and restore: 32 attitudes and illuminations bit-identical\n", what);
        }
    }
    /* lvec_*_est_state: the estimator's state carries the attitude */
    {
        lvec_est e;
        lvec_est_cfg ec;
        lvec_state s3;
        state_torque(&st, &cfg, w, q);
        assert_int_equal(lvec_est_cfg_defaults(&ec), LVEC_OK);
        ec.a0 = cfg.a0;
        ec.sigma_a0 = cfg.a0 * LVEC_R(0.1);
        ec.sigma_l0 = LVEC_R(1e-3);
        assert_int_equal(lvec_est_init(&e, &st, &ec), LVEC_OK);
        for (int j = 1; j <= 8; j++) {
            lvec_out o;
            assert_int_equal(lvec_predict(&st, (lvec_time_t)j * 450000, &o), LVEC_OK);
            assert_int_equal(lvec_est_update(&e, (lvec_time_t)j * 450000, o.l_O, LVEC_R(1e-3)), LVEC_OK);
        }
        assert_int_equal(lvec_est_state(&e, &st, &s3), LVEC_OK);
        assert_int_equal(lvec_test_diag(&s3).att_status, LVEC_OK);
        check_le("est_state (8 updates on the state's own l): attitude to 4 h against the state's [rad]",
                 att_diff(&st, &s3, t1, t2, 64), TOL_EST);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_torque_free_orderings), cmocka_unit_test(test_torque_free_special),
        cmocka_unit_test(test_separatrix),            cmocka_unit_test(test_torque_scenarios),
        cmocka_unit_test(test_illum_torque_free),     cmocka_unit_test(test_illum_torque),
        cmocka_unit_test(test_reanchor_estimate),     cmocka_unit_test(test_statuses),
        cmocka_unit_test(test_carry),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
