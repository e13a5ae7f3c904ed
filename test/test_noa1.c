/*
 * test_noa1.c - the module built with LVEC_WITH_A1 0 (the a1 solution, its
 * Jacobi kernels and the splitting left out), in this test's own translation
 * unit: a configuration with a1 != 0 and an estimator asked to estimate a1
 * (or given an a priori a1) are refused with LVEC_E_UNSUPPORTED, the
 * estimator's objects untouched; a0 alone is estimated and predicted as in
 * the full build, the derivatives' kappa1 column in closed form included.
 * Only this file's calls are used: the library linked next to it is the
 * default build, whose state and estimator sizes differ.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#define LVEC_WITH_A1 0
#include "lvec_module.c"

#include "bench/bench_case.h"

#define DAY_MS 86400000LL

static void setup(lvec_cfg *cfg, lvec_state *st)
{
    const lvec_real L_O[3] = {LVEC_R(300.0), LVEC_R(-500.0), LVEC_R(700.0)};
    bench_cfg(cfg, BENCH_E, 0u); /* the benches' nominal case: 1 au, a0 = 2.3e-5 N m */
    assert_int_equal(lvec_init_lt(st, cfg, L_O, LVEC_R(380.0), LVEC_R(0.9), 0), LVEC_OK);
}

static void test_refused(void **state)
{
    lvec_cfg cfg;
    lvec_state st, s2, snap;
    lvec_est e, es;
    lvec_est_cfg ec;
    (void)state;
    setup(&cfg, &st);
    cfg.a1 = LVEC_R(1e-5);
    s2 = st;
    snap = s2;
    assert_int_equal(lvec_init_omega(&s2, &cfg, (const lvec_real[3]){LVEC_R(0.01), LVEC_R(0.0), LVEC_R(0.3)},
                                     (const lvec_real[4]){LVEC_R(1.0), LVEC_R(0.0), LVEC_R(0.0), LVEC_R(0.0)}, 0),
                     LVEC_E_UNSUPPORTED);
    assert_memory_equal(&s2, &snap, sizeof s2);
    assert_int_equal(lvec_est_cfg_defaults(&ec), LVEC_OK);
    ec.a0 = LVEC_R(2.3e-5);
    ec.sigma_a0 = LVEC_R(7e-6);
    memset(&e, 0x5A, sizeof e);
    es = e;
    ec.estimate_a1 = 1u;
    assert_int_equal(lvec_est_init(&e, &st, &ec), LVEC_E_UNSUPPORTED);
    assert_memory_equal(&e, &es, sizeof e);
    ec.estimate_a1 = 0u;
    ec.a1 = LVEC_R(1e-5);
    assert_int_equal(lvec_est_init(&e, &st, &ec), LVEC_E_UNSUPPORTED);
    assert_memory_equal(&e, &es, sizeof e);
}

static void test_a0_alone(void **state)
{
    /* measurements on the prediction of a0 = 2.3e-5; a priori 3.0e-5 */
    lvec_cfg cfg;
    lvec_state st, st2;
    lvec_est e;
    lvec_est_cfg ec;
    lvec_est_out o;
    lvec_out p;
    lvec_jac j;
    int k;
    (void)state;
    setup(&cfg, &st);
    assert_int_equal(lvec_est_cfg_defaults(&ec), LVEC_OK);
    ec.a0 = LVEC_R(3.0e-5);
    ec.sigma_a0 = LVEC_R(7e-6);
    ec.sigma_l0 = LVEC_R(1e-4);
    assert_int_equal(lvec_est_init(&e, &st, &ec), LVEC_OK);
    for (k = 1; k <= 200; k++) {
        assert_int_equal(lvec_predict(&st, k * DAY_MS, &p), LVEC_OK);
        assert_int_equal(lvec_est_update(&e, k * DAY_MS, p.l_O, LVEC_R(1e-4)), LVEC_OK);
    }
    assert_int_equal(lvec_est_get(&e, &o), LVEC_OK);
    assert_true(fabs((double)o.a0 - 2.3e-5) < 3.0 * (double)o.sigma_a0 + 1e-9);
    assert_true((double)o.sigma_a0 < 1e-8);
    assert_int_equal(lvec_est_state(&e, &st, &st2), LVEC_OK);
    assert_int_equal(lvec_predict_jac(&st2, 400 * DAY_MS, &p, &j), LVEC_OK);
    assert_true(j.nsub == 0u && j.flags == 0u);
    assert_true(sqrt((double)(j.dl_dk1[0] * j.dl_dk1[0] + j.dl_dk1[1] * j.dl_dk1[1] + j.dl_dk1[2] * j.dl_dk1[2])) > 0.1);
    print_message("LVEC_WITH_A1 0: a0 %.6e (truth 2.3e-05, sigma %.1e) from 200 days; sizes: state %u B, "
                  "estimator %u B\n",
                  (double)o.a0, (double)o.sigma_a0, (unsigned)sizeof(lvec_state), (unsigned)sizeof(lvec_est));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_refused),
        cmocka_unit_test(test_a0_alone),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
