/*
 * test_validate.c - the averaged model against the full dynamics, and the
 * full model against an independent integration (docs/validation.md):
 *   1. a scaled scenario (spin 0.3 rad/s, an orbit of two hours): the flight
 *      module (this build's precision, through its public API) stays within
 *      C eps of the full model (DOP853) over two orbits, C = VAL_C, and halving
 *      eps (spin and a0 doubled: kappa0 fixed) halves the error (to 1 %);
 *   2. full_run at rtol 1e-12 (what lvec-sim --model full uses) agrees with
 *      the long-double RK4 of test/support/ref_full_ld.h to 1e-7 rad, the
 *      reference's own error being bounded by |ref(h) - ref(2h)|;
 *   3. the track figure's axis fit recovers the axis of points on a circle.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "full_run.h"
#include "lvec_test.h"
#include "ref_full_ld.h"
#include "scenario.h"
#include "track_plot.h"
#include "test_geom.h"

/* Bar: max angle <= VAL_C eps. Measured 0.4576 eps at eps and 0.4567 eps at
 * eps/2, in f32 and f64 alike: the first-order error constant of the averaging
 * in this scenario. The bar is 9 % above it (a bar of 1.0 eps = 5.6e-3 rad let
 * a flight-module error of 3e-3 rad through). */
#define VAL_C 0.5
/* Bar on err(eps) / err(eps/2), 2 for an error of first order: measured 2.004
 * (the second-order term); the bar is 2 +- RATIO_TOL, 5 x that deviation. An
 * error delta of the flight module that does not scale with eps moves the
 * ratio by about delta / err(eps/2) (1.27e-3 rad): delta above ~2.5e-5 rad
 * fails here. */
#define RATIO_TOL 0.02
#define ROWS_MAX TG_ROWS_MAX

static void check_le(const char *what, double value, double bound)
{
    printf("    measured %-52s %.3e (bound %.1e)\n", what, value, bound);
    assert_true(value <= bound);
}

#define angle tg_angle

/* Body z = axis of least moment, circulating (F ~ 0.96), kappa0 ~ 0.49, e = 0.
 * eps_orbit = 5.6e-3, eps_torque = 2.9e-3. Times in whole ms. */
static scenario_t base(double e, double t_end, double dt)
{
    scenario_t sc;
    const double q[4] = {0.9, 0.3, 0.2, 0.1};
    double qn = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    memset(&sc, 0, sizeof sc);
    sc.inertia_B[0] = 2.0;
    sc.inertia_B[1] = 1.6;
    sc.inertia_B[2] = 1.0;
    sc.omega_B[0] = 0.03;
    sc.omega_B[1] = 0.04;
    sc.omega_B[2] = 0.3;
    for (int i = 0; i < 4; i++) sc.q_BO[i] = q[i] / qn;
    sc.a0 = 1.4e-4;
    sc.r0 = 1.0e7;
    sc.p = 1.0e7;
    sc.mu = 7.6e14;
    sc.e = e;
    sc.t_peri = 1000.0;
    sc.t_start = 0.0;
    sc.t_end = t_end;
    sc.dt = dt;
    return sc;
}

typedef tg_rows rows_t;
#define keep_full tg_keep_row

static void keep_ref(long k, double t, const double l[3], void *ctx)
{
    rows_t *r = ctx;
    (void)t;
    if (k < ROWS_MAX) {
        memcpy(r->l[k], l, sizeof r->l[0]);
        r->k = k + 1;
    }
}

/* The flight module over the grid, in this build's precision. */
static void averaged(const scenario_t *sc, rows_t *out)
{
    lvec_cfg cfg;
    lvec_state st;
    lvec_out o;
    lvec_real w[3], q[4];
    long n = scenario_rows(sc);
    lvec_cfg_defaults(&cfg);
    for (int i = 0; i < 3; i++) {
        cfg.inertia_B[i] = (lvec_real)sc->inertia_B[i];
        w[i] = (lvec_real)sc->omega_B[i];
    }
    for (int i = 0; i < 4; i++) q[i] = (lvec_real)sc->q_BO[i];
    cfg.a0 = (lvec_real)sc->a0;
    cfg.r0 = (lvec_real)sc->r0;
    cfg.mu = (lvec_real)sc->mu;
    cfg.p = (lvec_real)sc->p;
    cfg.e = (lvec_real)sc->e;
    cfg.t_peri = (lvec_time_t)llround(sc->t_peri * 1000.0);
    assert_int_equal(lvec_init_omega(&st, &cfg, w, q, (lvec_time_t)llround(sc->t_start * 1000.0)), LVEC_OK);
    assert_true(n <= ROWS_MAX);
    for (long k = 0; k < n; k++) {
        double t = sc->t_start + (double)k * sc->dt;
        assert_int_equal(lvec_predict(&st, (lvec_time_t)llround(t * 1000.0), &o), LVEC_OK);
        for (int i = 0; i < 3; i++) out->l[k][i] = (double)o.l_O[i];
    }
    out->k = n;
}

static double max_err(const scenario_t *sc, double *eps)
{
    static rows_t a, f;
    char err[256];
    double w = 0.0;
    averaged(sc, &a);
    f.k = 0;
    assert_int_equal(full_run(sc, 1e-11, keep_full, &f, err, sizeof err), 0);
    assert_int_equal(f.k, a.k);
    for (long k = 0; k < a.k; k++) w = fmax(w, angle(a.l[k], f.l[k]));
    *eps = fmax(full_eps_torque(sc, sc->t_peri), full_eps_orbit(sc, sc->t_peri));
    return w;
}

static void test_first_order(void **state)
{
    (void)state;
    scenario_t s1 = base(0.0, 14400.0, 7.2), s2 = s1;
    double e1, e2, err1, err2;
    for (int i = 0; i < 3; i++) s2.omega_B[i] *= 2.0;
    s2.a0 *= 2.0;
    err1 = max_err(&s1, &e1);
    err2 = max_err(&s2, &e2);
    printf("    eps %.3e: max angle %.3e rad; eps %.3e: %.3e rad\n", e1, err1, e2, err2);
    assert_true(fabs(e1 / e2 - 2.0) < 1e-9); /* the scaling halves eps exactly */
    check_le("max angle / eps at eps", err1 / e1, VAL_C);
    check_le("max angle / eps at eps/2", err2 / e2, VAL_C);
    printf("    measured %-52s %.4f (bar 2 +- %.2f)\n", "error ratio eps : eps/2", err1 / err2, RATIO_TOL);
    assert_true(fabs(err1 / err2 - 2.0) <= RATIO_TOL);
    /* the error is the model's, not rounding: far above the float build's ~1e-6 */
    assert_true(err2 > 1e-4);
}

static void test_full_vs_reference(void **state)
{
    (void)state;
    static rows_t a, b, f;
    /* e = 0.3, so the Kepler solve matters; 20 minutes (~60 spin periods) */
    scenario_t sc = base(0.3, 1200.0, 12.0);
    char err[256];
    double self = 0.0, dev = 0.0, dev_loose = 0.0;
    long k;
    sc.mu = 1.0e15;
    assert_true(ref_full_ld_run(&sc, 2e-2, keep_ref, &a) > 0);
    assert_true(ref_full_ld_run(&sc, 4e-2, keep_ref, &b) > 0);
    assert_int_equal(full_run(&sc, 1e-12, keep_full, &f, err, sizeof err), 0);
    assert_int_equal(a.k, scenario_rows(&sc));
    assert_int_equal(f.k, a.k);
    for (k = 0; k < a.k; k++) {
        self = fmax(self, angle(a.l[k], b.l[k]));
        dev = fmax(dev, angle(a.l[k], f.l[k]));
    }
    check_le("reference |ref(h) - ref(2h)| (RK4, h = 0.02 s)", self, 1e-8);
    check_le("full_run rtol 1e-12 vs reference", dev, 1e-7);
    /* the comparison can see an error: a loose tolerance is visibly worse */
    f.k = 0;
    assert_int_equal(full_run(&sc, 1e-5, keep_full, &f, err, sizeof err), 0);
    for (k = 0; k < a.k; k++) dev_loose = fmax(dev_loose, angle(a.l[k], f.l[k]));
    printf("    measured %-52s %.3e\n", "full_run rtol 1e-5 vs reference", dev_loose);
    assert_true(dev_loose > 10.0 * dev);
}

static void test_axis_fit(void **state)
{
    (void)state;
    /* an arc of 100 degrees of a cone of half-angle 0.7 rad about a known axis */
    const double w[3] = {0.48, -0.6, 0.64}; /* unit */
    double u[3] = {0.8, 0.64, 0.0}, v[3], pts[3 * 50], fit[3], d;
    d = u[0] * w[0] + u[1] * w[1] + u[2] * w[2];
    for (int i = 0; i < 3; i++) u[i] -= d * w[i];
    d = sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    for (int i = 0; i < 3; i++) u[i] /= d;
    v[0] = w[1] * u[2] - w[2] * u[1];
    v[1] = w[2] * u[0] - w[0] * u[2];
    v[2] = w[0] * u[1] - w[1] * u[0];
    for (int k = 0; k < 50; k++) {
        double ph = 1.745 * k / 49.0;
        for (int i = 0; i < 3; i++) pts[3 * k + i] = cos(0.7) * w[i] + sin(0.7) * (cos(ph) * u[i] + sin(ph) * v[i]);
    }
    track_fit_axis(pts, 50, fit);
    check_le("axis fit: angle to the true axis [rad]", angle(fit, w), 1e-12);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_first_order),
        cmocka_unit_test(test_full_vs_reference),
        cmocka_unit_test(test_axis_fit),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
