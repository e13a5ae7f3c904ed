/*
 * test_app.c - the application step through the host HAL: simulated clock
 * and sun sensor (port/host), against direct calls of the module.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "lvec_app.h"
#include "lvec_test.h"
#include "lvec_hal_host.h"
#include "ref_avg.h"

#if LVEC_DOUBLE
#define BAR(d, f) (d)
#else
#define BAR(d, f) (f)
#endif

static void setup_app(lvec_app *app, lvec_cfg *cfg)
{
    lvec_real w[3] = {LVEC_R(0.05), LVEC_R(0.04), LVEC_R(0.95)};
    lvec_real q[4] = {LVEC_R(1.0), LVEC_R(0.0), LVEC_R(0.0), LVEC_R(0.0)};
    memset(app, 0, sizeof *app);
    lvec_cfg_defaults(cfg);
    cfg->inertia_B[0] = LVEC_R(2000.0);
    cfg->inertia_B[1] = LVEC_R(2000.0);
    cfg->inertia_B[2] = LVEC_R(1000.0);
    cfg->a0 = LVEC_R(2.3e-5);
    cfg->r0 = LVEC_R(1.495978707e11);
    cfg->mu = LVEC_R(1.32712440018e20);
    cfg->p = LVEC_R(1.4e11);
    cfg->e = LVEC_R(0.2);
    cfg->t_peri = 1000;
    assert_int_equal(lvec_init_omega(&app->st, cfg, w, q, 0), LVEC_OK);
}

static void test_step_uses_sun(void **unused)
{
    lvec_app app;
    lvec_cfg cfg;
    int k;
    (void)unused;
    setup_app(&app, &cfg);
    lvec_hal_host_orbit(1.32712440018e20, 1.4e11, 0.2, 1000);
    lvec_hal_host_sun_error(0.0);
    for (k = 0; k < 100; k++) {
        lvec_out o;
        lvec_time_t t = (lvec_time_t)k * 86400000LL * 11;
        double a[3], b[3];
        int i;
        lvec_hal_host_set_time(t);
        assert_int_equal(lvec_app_step(&app), LVEC_OK);
        assert_true(app.from_sun);
        assert_int_equal(lvec_predict(&app.st, t, &o), LVEC_OK);
        for (i = 0; i < 3; i++) {
            a[i] = (double)o.l_O[i];
            b[i] = (double)app.out.l_O[i];
        }
        assert_true(ref_angle(a, b) < BAR(1e-12, 2e-5));
        assert_int_equal(app.out.rev, o.rev);
    }
    assert_int_equal(app.steps, 100);
    assert_int_equal(app.sun_used, 100);
}

static void test_step_rejects_bad_sun(void **unused)
{
    lvec_app app;
    lvec_cfg cfg;
    (void)unused;
    setup_app(&app, &cfg);
    lvec_hal_host_orbit(1.32712440018e20, 1.4e11, 0.2, 1000);
    lvec_hal_host_sun_error(0.1); /* 0.1 rad > default 0.01 */
    lvec_hal_host_set_time(5000000);
    assert_int_equal(lvec_app_step(&app), LVEC_OK);
    assert_false(app.from_sun);
    assert_int_equal(app.sun_rejected, 1);
    assert_true(fabs((double)app.chk.dnu - 0.1) < BAR(1e-9, 1e-4));
    lvec_hal_host_orbit(0.0, 0.0, 0.0, 0); /* sensor off */
    assert_int_equal(lvec_app_step(&app), LVEC_OK);
    assert_false(app.from_sun);
    assert_int_equal(app.steps, 2);
    /* an uninitialised state is refused */
    memset(&app.st, 0, sizeof app.st);
    assert_int_equal(lvec_app_step(&app), LVEC_E_STATE);
    assert_int_equal(lvec_app_step(NULL), LVEC_E_NULL);
    assert_int_equal(app.steps, 2);
    lvec_hal_host_sun_error(0.0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_step_uses_sun),
        cmocka_unit_test(test_step_rejects_bad_sun),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
