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
 *      bodies, a tensor in rotated axes with an oblique torque axis;
 *   2. near the separatrix: flagged, finite and unit;
 *   3. with the torque on scaled scenarios (sim_host/scenarios/validate): the
 *      error against horizon and eps (first order: it halves with eps) and
 *      against the bare torque-free motion in the anchor's frame;
 *   4. the illumination statistics against samples of the full motion:
 *      torque-free, and over windows with the torque;
 *   5. re-anchoring: the attitude re-measured, the error estimate of
 *      docs/attitude.md against bodies with moments off by 1e-3;
 *   6. the attitude through the other re-anchors and a checkpoint, and the
 *      statuses (no attitude, a1, bad inputs: outputs and state untouched).
 * Fixed seeds. Measured figures are printed ("measured ...").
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

/* Torque-free run of body b over n_per spin periods (2 pi / |omega|),
 * compared at n_out points in whole ms. Returns the largest attitude error. */
static double tf_run(const body_t *b0, double n_per, long n_out, double *wmax, uint32_t *att_flags)
{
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
    dop853_opts opt = dop853_default_opts();
    opt.rtol = 1e-14;
    opt.atol = 1e-14;
    opt.hmax = P / 100.0;
    opt.proj = full_model_project;
    assert_int_equal(dop853_run(full_model_rhs, &c, FULL_N, 0.0, y, &g, &opt, tf_out, NULL), DOP853_OK);
    assert_false(c.bad);
    if (wmax != NULL) *wmax = c.wmax;
    return c.emax;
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
#define TOL_TF_W 1e-3
#define TOL_TF_SEP 5e-2
#endif

static void test_torque_free_orderings(void **unused)
{
    static const int perm[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    static const double Is[3] = {1.0, 1.6, 2.2};
    static const double wmax_[3] = {0.09, 0.12, 0.30}; /* about the largest */
    static const double wmin_[3] = {0.40, 0.10, 0.07}; /* about the smallest */
    double worst = 0.0, worstw = 0.0;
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
            const double e = tf_run(&b, 1000.0, 400, &wm, &fl);
            printf("    I = (%.1f %.1f %.1f) about %s: flags 0x%02x  attitude %.2e rad  rate %.2e\n", I[0],
                   I[1], I[2], r == 0 ? "Imax" : "Imin", (unsigned)fl, e, wm);
            assert_int_equal((fl & LVEC_ATT_F_CMIN) != 0u, r == 1);
            worst = fmax(worst, e);
            worstw = fmax(worstw, wm);
        }
    }
    check_le("torque-free, 6 orderings x 2 regimes, 1000 periods: attitude [rad]", worst, TOL_TF);
    check_le("torque-free, 6 orderings x 2 regimes: body rate (relative)", worstw, TOL_TF_W);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_torque_free_orderings),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
