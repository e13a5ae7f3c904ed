/*
 * test_est_paths.c - the estimator's rare paths, driven from inside: this
 * test includes the module (fsw/lvec_module.c) to write estimator blocks
 * that no sequence of public calls reaches in a test's time, seals them
 * (lvec_est_seal) and calls the public functions on them:
 *   - a covariance that is not positive, and one beyond its bound:
 *     LVEC_E_NUMERIC, the estimator byte-identical;
 *   - the saturating counters (2^32 - 1 updates, 65535 refusals in a row);
 *   - an estimated a0 beyond the torque domain: lvec_*_est_state refuses it;
 *   - the kernel's range: the splitting beyond 64 rad, beyond its phase
 *     bound, more substeps than allowed, a kick angle beyond pi/4;
 * and, through the public calls, the torque that does not act (d kappa / d a
 * below 1e-12 per N m: a0 and a1 not estimated), kscale / |L| beyond the
 * float range (LVEC_E_RANGE in float, accepted in double), an a priori a1
 * held fixed (kappa1 != 0 not estimated: the splitting without its kappa1
 * column), a measurement more than 60 deg off.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "lvec_module.c"

#include "bench/bench_case.h"

#define DAY_MS 86400000LL

/* The benches' nominal state (1 au, a0 = 2.3e-5 N m) and its estimator. */
static void setup(lvec_state *st, lvec_est *e, double a1, unsigned est_a1)
{
    lvec_cfg cfg;
    lvec_est_cfg ec;
    bench_cfg(&cfg, BENCH_E, 0u);
    cfg.a1 = (lvec_real)a1;
    assert_int_equal(lvec_init_omega(st, &cfg, bench_w, bench_q, 0), LVEC_OK);
    assert_int_equal(lvec_est_cfg_defaults(&ec), LVEC_OK);
    ec.a0 = LVEC_R(3.0e-5);
    ec.sigma_a0 = LVEC_R(7.0e-6);
    ec.a1 = (lvec_real)a1;
    ec.sigma_a1 = LVEC_R(1e-5);
    ec.estimate_a1 = est_a1;
    ec.sigma_l0 = LVEC_R(1e-3);
    assert_int_equal(lvec_est_init(e, st, &ec), LVEC_OK);
}

/* The prediction of st at t as the measurement. */
static void meas(const lvec_state *st, lvec_time_t t, lvec_real y[3])
{
    lvec_out o;
    assert_int_equal(lvec_predict(st, t, &o), LVEC_OK);
    memcpy(y, o.l_O, sizeof o.l_O);
}

static void test_numeric(void **state)
{
    lvec_state st;
    lvec_est e, snap;
    lvec_real y[3];
    (void)state;
    /* measurements at the epoch itself: no propagation, the crafted P as it is */
    setup(&st, &e, 0.0, 0u);
    meas(&st, 0, y);
    /* a direction variance below zero: the innovation's covariance is not positive */
    lvec_est_of(&e)->P[0] = LVEC_R(-1.0);
    lvec_est_seal(lvec_est_of(&e));
    snap = e;
    assert_int_equal(lvec_est_update(&e, 0, y, LVEC_R(1e-3)), LVEC_E_NUMERIC);
    assert_memory_equal(&e, &snap, sizeof e);
    /* a kappa0 variance beyond its bound (1e6), which a measurement at the
     * epoch cannot reduce: the posterior is refused */
    setup(&st, &e, 0.0, 0u);
    lvec_est_of(&e)->P[7] = LVEC_R(1.0e7);
    lvec_est_seal(lvec_est_of(&e));
    snap = e;
    assert_int_equal(lvec_est_update(&e, 0, y, LVEC_R(1e-3)), LVEC_E_NUMERIC);
    assert_memory_equal(&e, &snap, sizeof e);
}

static void test_saturation(void **state)
{
    lvec_state st;
    lvec_est e;
    lvec_est_out o;
    lvec_real y[3];
    (void)state;
    setup(&st, &e, 0.0, 0u);
    lvec_est_of(&e)->n_used = UINT32_MAX;
    lvec_est_seal(lvec_est_of(&e));
    meas(&st, DAY_MS, y);
    assert_int_equal(lvec_est_update(&e, DAY_MS, y, LVEC_R(1e-3)), LVEC_OK);
    assert_int_equal(lvec_est_get(&e, &o), LVEC_OK);
    assert_true(o.n_used == UINT32_MAX);
    lvec_est_of(&e)->n_rejected = UINT32_MAX;
    lvec_est_of(&e)->rej_run = UINT16_MAX;
    lvec_est_seal(lvec_est_of(&e));
    y[0] = -y[0]; /* far off */
    y[1] = -y[1];
    y[2] = -y[2];
    assert_int_equal(lvec_est_update(&e, 2 * DAY_MS, y, LVEC_R(1e-3)), LVEC_REJECTED);
    assert_int_equal(lvec_est_get(&e, &o), LVEC_OK);
    assert_true(o.n_rejected == UINT32_MAX && o.rej_run == UINT16_MAX && (o.flags & LVEC_EST_F_REJ_RUN) != 0u);
}

static void test_state_range(void **state)
{
    /* |L| = 1e9: d kappa0 / d a0 = 5e-3 per N m, so kappa0 = 10 is a0 = 2e3 N m */
    lvec_cfg cfg;
    lvec_state st, st2, snap;
    lvec_est e;
    lvec_est_cfg ec;
    const lvec_real L_O[3] = {LVEC_R(6.0e8), LVEC_R(0.0), LVEC_R(8.0e8)};
    (void)state;
    bench_cfg(&cfg, BENCH_E, 0u);
    cfg.inertia_B[0] = LVEC_R(2.0e8);
    cfg.inertia_B[1] = LVEC_R(1.5e8);
    cfg.inertia_B[2] = LVEC_R(1.0e8);
    assert_int_equal(lvec_init_lt(&st, &cfg, L_O, LVEC_R(4.5e9), LVEC_R(0.9), 0), LVEC_OK);
    assert_int_equal(lvec_est_cfg_defaults(&ec), LVEC_OK);
    ec.a0 = LVEC_R(2.3e-5);
    ec.sigma_a0 = LVEC_R(1e-5);
    assert_int_equal(lvec_est_init(&e, &st, &ec), LVEC_OK);
    assert_int_equal(lvec_est_state(&e, &st, &st2), LVEC_OK);
    lvec_est_of(&e)->kappa[0] = LVEC_R(10.0);
    lvec_est_seal(lvec_est_of(&e));
    snap = st2;
    assert_int_equal(lvec_est_state(&e, &st, &st2), LVEC_E_RANGE);
    assert_memory_equal(&st2, &snap, sizeof st2);
}

static void test_kernel_range(void **state)
{
    /* the splitting's range (lvec_jac_prop directly) */
    const lvec_real c0[3] = {LVEC_R(0.6), LVEC_R(0.0), LVEC_R(0.8)};
    lvec_jprop o;
    (void)state;
    /* more than 64 rad of nu */
    assert_int_equal(lvec_jac_prop(LVEC_R(0.1), LVEC_R(0.1), LVEC_PROP_SPLIT, 0u, c0, 11, LVEC_R(0.0), NULL, &o),
                     LVEC_E_RANGE);
    /* W |Delta nu| beyond the half step's phase bound */
    assert_int_equal(lvec_jac_prop(LVEC_R(100.0), LVEC_R(0.1), LVEC_PROP_SPLIT, 0u, c0, 5, LVEC_R(0.0), NULL, &o),
                     LVEC_E_RANGE);
    /* more substeps than allowed */
    assert_int_equal(lvec_jac_prop(LVEC_R(0.1), LVEC_R(0.1), LVEC_PROP_SPLIT, LVEC_SPLIT_NMAX + 1u, c0, 0,
                                   LVEC_R(1.0), NULL, &o),
                     LVEC_E_RANGE);
    /* a kick angle beyond pi/4: kappa1 = 1 over 2 rad in one substep, and
     * over 60 rad at the cap (coarse, still beyond) */
    assert_int_equal(lvec_jac_prop(LVEC_R(0.1), LVEC_R(1.0), LVEC_PROP_SPLIT, 1u, c0, 0, LVEC_R(2.0), NULL, &o),
                     LVEC_E_RANGE);
    assert_int_equal(lvec_jac_prop(LVEC_R(0.1), LVEC_R(1.0), LVEC_PROP_SPLIT, 0u, c0, 9, LVEC_R(3.0), NULL, &o),
                     LVEC_E_RANGE);
    /* kappa1 != 0 without the splitting asked for: the splitting all the same */
    assert_int_equal(lvec_jac_prop(LVEC_R(0.1), LVEC_R(0.05), 0u, 0u, c0, 0, LVEC_R(0.5), NULL, &o), LVEC_OK);
    assert_true((o.flags & LVEC_JAC_F_SPLIT) != 0u && o.nsub >= 1u);
    /* the cap without the kappa1 column, coarse */
    assert_int_equal(lvec_jac_prop(LVEC_R(0.1), LVEC_R(0.1), LVEC_PROP_SPLIT, 0u, c0, 9, LVEC_R(0.0), NULL, &o),
                     LVEC_OK);
    assert_true((o.flags & LVEC_JAC_F_COARSE) != 0u && o.nsub == LVEC_SPLIT_NMAX);
}

static void test_weak_torque(void **state)
{
    /* r0 = 1 m: kscale = 1 / sqrt(mu p) ~ 2e-16 s, d kappa / d a ~ 1e-18 per N m:
     * neither a0 nor a1 acts, neither is estimated */
    lvec_cfg cfg;
    lvec_state st, st2;
    lvec_est e;
    lvec_est_cfg ec;
    lvec_est_out o;
    lvec_jac j;
    lvec_out p;
    lvec_real y[3];
    (void)state;
    bench_cfg(&cfg, BENCH_E, 0u);
    cfg.r0 = LVEC_R(1.0);
    cfg.a0 = LVEC_R(1.0);
    assert_int_equal(lvec_init_omega(&st, &cfg, bench_w, bench_q, 0), LVEC_OK);
    assert_int_equal(lvec_est_cfg_defaults(&ec), LVEC_OK);
    ec.a0 = LVEC_R(1.0);
    ec.sigma_a0 = LVEC_R(0.5);
    ec.sigma_a1 = LVEC_R(0.5);
    ec.estimate_a1 = 1u;
    assert_int_equal(lvec_est_init(&e, &st, &ec), LVEC_OK);
    meas(&st, DAY_MS, y);
    assert_int_equal(lvec_est_update(&e, DAY_MS, y, LVEC_R(1e-3)), LVEC_OK);
    assert_int_equal(lvec_est_get(&e, &o), LVEC_OK);
    assert_true((o.flags & LVEC_EST_F_A0_UNOBS) != 0u && (o.flags & LVEC_EST_F_A1_UNOBS) != 0u &&
                (o.flags & LVEC_EST_F_A1) == 0u);
    assert_true(o.a0 == LVEC_R(0.0) && o.a1 == LVEC_R(0.0) && o.sigma_a0 == LVEC_R(0.0));
    /* the state keeps its own a0 and a1 */
    assert_int_equal(lvec_est_state(&e, &st, &st2), LVEC_OK);
    assert_true(lvec_cimpl(&st2)->model.cfg.a0 == LVEC_R(1.0));
    /* and its derivatives say how little the torque does */
    assert_int_equal(lvec_predict_jac(&st2, 10 * DAY_MS, &p, &j), LVEC_OK);
    assert_true(j.dk0_da0 < LVEC_R(1e-12) && j.dk0_da0 > LVEC_R(0.0));
}

static void test_kscale_range(void **state)
{
    /* r0 = 1e15 m, p = 1 m, mu = 1: kscale = 1e30 s; |L| = 1.2e-9: kscale / |L|
     * ~ 8e38, beyond float (refused there), fine in double */
    lvec_cfg cfg;
    lvec_state st;
    lvec_est e, snap;
    lvec_est_cfg ec;
    lvec_jac j, js;
    lvec_out p, ps;
    const lvec_real L_O[3] = {LVEC_R(7.2e-10), LVEC_R(0.0), LVEC_R(9.6e-10)};
    const lvec_status want = LVEC_DOUBLE ? LVEC_OK : LVEC_E_RANGE;
    (void)state;
    assert_int_equal(lvec_cfg_defaults(&cfg), LVEC_OK);
    cfg.inertia_B[0] = LVEC_R(2e-6);
    cfg.inertia_B[1] = LVEC_R(1.5e-6);
    cfg.inertia_B[2] = LVEC_R(1e-6);
    cfg.r0 = LVEC_R(1e15);
    cfg.p = LVEC_R(1.0);
    cfg.mu = LVEC_R(1.0);
    cfg.e = LVEC_R(0.1);
    assert_int_equal(lvec_init_lt(&st, &cfg, L_O, LVEC_R(4.8e-13), LVEC_R(0.9), 0), LVEC_OK); /* D = 1.5e-6 */
    assert_int_equal(lvec_est_cfg_defaults(&ec), LVEC_OK);
    memset(&e, 0x5A, sizeof e);
    snap = e;
    assert_int_equal(lvec_est_init(&e, &st, &ec), want);
    if (want != LVEC_OK) {
        assert_memory_equal(&e, &snap, sizeof e);
    }
    memset(&j, 0x5A, sizeof j);
    memset(&p, 0x5A, sizeof p);
    js = j;
    ps = p;
    assert_int_equal(lvec_predict_jac(&st, 1000, &p, &j), want);
    if (want != LVEC_OK) {
        assert_memory_equal(&j, &js, sizeof j);
        assert_memory_equal(&p, &ps, sizeof p);
    }
}

static void test_fixed_a1_and_far(void **state)
{
    /* a1 known, not estimated: kappa1 != 0 held fixed, the splitting without
     * its kappa1 column; a measurement 70 deg off is refused */
    lvec_state st;
    lvec_est e;
    lvec_est_out o;
    lvec_real y[3];
    int k;
    (void)state;
    setup(&st, &e, 1.0e-5, 0u);
    for (k = 1; k <= 20; k++) {
        meas(&st, k * DAY_MS, y);
        assert_int_equal(lvec_est_update(&e, k * DAY_MS, y, LVEC_R(1e-3)), LVEC_OK);
    }
    assert_int_equal(lvec_est_get(&e, &o), LVEC_OK);
    assert_true((o.flags & LVEC_EST_F_A1) == 0u && o.kappa1 != LVEC_R(0.0) && o.sigma_a1 == LVEC_R(0.0));
    assert_true(fabs((double)o.a1 - 1.0e-5) < 1e-10);
    meas(&st, 21 * DAY_MS, y);
    {
        /* turn y by 70 deg about an axis normal to it */
        const double c = cos(70.0 * M_PI / 180.0), s = sin(70.0 * M_PI / 180.0);
        double u[3] = {-(double)y[1], (double)y[0], 0.0}, n = sqrt(u[0] * u[0] + u[1] * u[1]);
        lvec_real z[3];
        int i;
        for (i = 0; i < 3; i++) {
            z[i] = (lvec_real)((double)y[i] * c + u[i] / n * s);
        }
        assert_int_equal(lvec_est_update(&e, 21 * DAY_MS, z, LVEC_R(0.1)), LVEC_REJECTED);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_numeric),      cmocka_unit_test(test_saturation),
        cmocka_unit_test(test_state_range),  cmocka_unit_test(test_kernel_range),
        cmocka_unit_test(test_weak_torque),  cmocka_unit_test(test_kscale_range),
        cmocka_unit_test(test_fixed_a1_and_far),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
