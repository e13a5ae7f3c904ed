/*
 * test_a1_api.c - the a1 (cos eps) torque term through the public API,
 * against a long-double RK4 of dl/dnu = [kappa0 + kappa1 (l.e_r)] e_r x l in
 * OXYZ (test/support/ref_avg.c). The body is axisymmetric about z, so l.k is
 * constant over the torque-free motion and F = cos(theta0), G = P2(cos(theta0))
 * exactly: kappa0 and kappa1 are formed here independently of fsw/.
 * Bars: double <= 1e-9 rad over 100 orbits; float <= 1e-4 rad over 10 orbits.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "lvec_test.h"
#include "ref_avg.h"

#define AU 1.495978707e11
#define MU_SUN 1.32712440018e20
#define YEAR_MS 31557600000LL

#if LVEC_DOUBLE
#define ORBITS 100
#define BAR 1e-9
#else
#define ORBITS 10
#define BAR 1e-4
#endif

typedef struct {
    double a0, a1, e;
    double q[4];
} a1_case;

static double run_case(const a1_case *k, uint32_t *flags_out, double *k0_out, double *k1_out)
{
    double I[3] = {1500.0, 1500.0, 2000.0}, w[3] = {0.06, -0.03, 0.45}, LB[3], qn = 0.0;
    double p = AU * (1.0 - k->e * k->e), worst = 0.0;
    long double LO[3], L = 0.0L, l[3], cth, k0, k1, nu_prev, n;
    lvec_cfg cfg;
    lvec_state st;
    lvec_real wr[3], qr[4];
    lvec_time_t t0 = 2 * YEAR_MS + 777, tper;
    int i, j;
    for (i = 0; i < 4; i++) qn += k->q[i] * k->q[i];
    for (i = 0; i < 4; i++) qr[i] = (lvec_real)(k->q[i] / sqrt(qn));
    for (i = 0; i < 3; i++) {
        LB[i] = I[i] * w[i];
        wr[i] = (lvec_real)w[i];
        L += (long double)LB[i] * LB[i];
    }
    L = sqrtl(L);
    {
        long double qw = (long double)qr[0], qx = (long double)qr[1], qy = (long double)qr[2], qz = (long double)qr[3];
        long double nq = sqrtl(qw * qw + qx * qx + qy * qy + qz * qz);
        qw /= nq; qx /= nq; qy /= nq; qz /= nq;
        LO[0] = (1 - 2 * (qy * qy + qz * qz)) * LB[0] + 2 * (qx * qy - qw * qz) * LB[1] + 2 * (qx * qz + qw * qy) * LB[2];
        LO[1] = 2 * (qx * qy + qw * qz) * LB[0] + (1 - 2 * (qx * qx + qz * qz)) * LB[1] + 2 * (qy * qz - qw * qx) * LB[2];
        LO[2] = 2 * (qx * qz - qw * qy) * LB[0] + 2 * (qy * qz + qw * qx) * LB[1] + (1 - 2 * (qx * qx + qy * qy)) * LB[2];
    }
    for (i = 0; i < 3; i++) l[i] = LO[i] / L;
    cth = (long double)LB[2] / L;
    n = (long double)AU * (long double)AU / (L * sqrtl((long double)MU_SUN * (long double)p));
    k0 = (long double)k->a0 * cth * n;
    k1 = (long double)k->a1 * (1.5L * cth * cth - 0.5L) * n;
    lvec_cfg_defaults(&cfg);
    for (i = 0; i < 3; i++) cfg.inertia_B[i] = (lvec_real)I[i];
    cfg.a0 = (lvec_real)k->a0;
    cfg.a1 = (lvec_real)k->a1;
    cfg.r0 = (lvec_real)AU;
    cfg.mu = (lvec_real)MU_SUN;
    cfg.p = (lvec_real)p;
    cfg.e = (lvec_real)k->e;
    cfg.t_peri = -5 * YEAR_MS;
    cfg.period_ns = (uint64_t)llroundl(2.0L * 3.14159265358979323846L /
                                       (sqrtl((long double)MU_SUN / ((long double)p * p * p)) *
                                        powl(1.0L - (long double)k->e * k->e, 1.5L)) * 1e9L);
    assert_int_equal(lvec_init_omega(&st, &cfg, wr, qr, t0), LVEC_OK);
    assert_true((lvec_test_diag(&st).flags & LVEC_FLAG_A1) != 0u || k->a1 == 0.0);
    tper = (lvec_time_t)(cfg.period_ns / 1000000u);
    nu_prev = ref_nu_at(t0, cfg.t_peri, MU_SUN, p, k->e);
    for (j = 1; j <= 8 * ORBITS; j++) {
        lvec_time_t t = t0 + (lvec_time_t)j * tper / 8 + 3331 * j;
        long double nu = ref_nu_at(t, cfg.t_peri, MU_SUN, p, k->e);
        lvec_out o;
        double a[3], b[3];
        ref_rk4_a1(l, nu_prev, nu, k0, k1, 1e-3L / (1.0L + fabsl(k0) + fabsl(k1)), l);
        nu_prev = nu;
        assert_int_equal(lvec_predict(&st, t, &o), LVEC_OK);
        for (i = 0; i < 3; i++) {
            a[i] = (double)o.l_O[i];
            b[i] = (double)l[i];
        }
        worst = fmax(worst, ref_angle(a, b));
        assert_true(fabs(a[0] * a[0] + a[1] * a[1] + a[2] * a[2] - 1.0) < 10.0 * (double)LVEC_EPS);
    }
    *flags_out = lvec_test_diag(&st).flags;
    *k0_out = (double)k0;
    *k1_out = (double)k1;
    return worst;
}

static void test_a1_cases(void **unused)
{
    static const a1_case cases[] = {
        {2.3e-5, 4.6e-5, 0.0167, {0.8, -0.2, 0.5, 0.25}},
        {0.0, 1.0e-4, 0.3, {0.8, -0.2, 0.5, 0.25}},
        {5.0e-5, -2.0e-4, 0.9, {0.3, 0.6, -0.2, 0.7}},
        {-3.0e-5, 1.5e-4, 0.3, {0.9, 0.1, 0.1, -0.4}},
        {2.0e-5, -8.0e-5, 0.0, {0.5, 0.5, 0.5, 0.5}},
        /* four real roots (found by a scan of attitudes) */
        {-3.0e-5, -4.0e-4, 0.3, {0.738469, -0.577790, 0.059080, 0.342539}},
        {-3.0e-5, -4.0e-4, 0.3, {-0.275590, 0.938769, -0.193649, -0.072538}},
    };
    size_t c;
    (void)unused;
    for (c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        uint32_t fl;
        double k0, k1, err = run_case(&cases[c], &fl, &k0, &k1);
        printf("    kappa0 %+.3f kappa1 %+.3f e %.4f: %s roots%s%s, worst %.3g rad over %d orbits\n", k0,
               k1, cases[c].e, (fl & LVEC_FLAG_A1_ROOTS4) ? "4" : "2",
               (fl & LVEC_FLAG_A1_EQUILIBRIUM) ? ", equilibrium" : "",
               (fl & LVEC_FLAG_A1_NEAR_SEP) ? ", near separatrix" : "", err, ORBITS);
        assert_true(err < BAR);
        if (c >= 5) {
            assert_true((fl & LVEC_FLAG_A1_ROOTS4) != 0u);
        }
    }
}

/* kappa1 -> 0: the a1 solution goes continuously into the a0 closed form. */
static void test_a1_continuity(void **unused)
{
    lvec_cfg cfg;
    lvec_state s0, s1;
    lvec_real w[3] = {LVEC_R(0.06), LVEC_R(-0.03), LVEC_R(0.45)};
    lvec_real q[4] = {LVEC_R(0.8), LVEC_R(-0.2), LVEC_R(0.5), LVEC_R(0.25)};
    int i, k;
    (void)unused;
    for (i = 0; i < 4; i++) q[i] /= LVEC_R(0.99624294225);
    lvec_cfg_defaults(&cfg);
    cfg.inertia_B[0] = LVEC_R(1500.0);
    cfg.inertia_B[1] = LVEC_R(1500.0);
    cfg.inertia_B[2] = LVEC_R(2000.0);
    cfg.a0 = LVEC_R(2.3e-5);
    cfg.r0 = LVEC_R(1.495978707e11);
    cfg.mu = LVEC_R(1.32712440018e20);
    cfg.p = LVEC_R(1.495978707e11);
    cfg.e = LVEC_R(0.1);
    assert_int_equal(lvec_init_omega(&s0, &cfg, w, q, 0), LVEC_OK);
    assert_true((lvec_test_diag(&s0).flags & LVEC_FLAG_A1) == 0u);
    cfg.a1 = LVEC_R(2.3e-19); /* kappa1 ~ 1e-15: physically invisible over 60 rad of nu */
    assert_int_equal(lvec_init_omega(&s1, &cfg, w, q, 0), LVEC_OK);
    assert_true((lvec_test_diag(&s1).flags & LVEC_FLAG_A1) != 0u);
    for (k = 0; k < 60; k++) {
        lvec_out a, b;
        double x[3], y[3];
        lvec_time_t t = (lvec_time_t)k * YEAR_MS / 6 + 17;
        assert_int_equal(lvec_predict(&s0, t, &a), LVEC_OK);
        assert_int_equal(lvec_predict(&s1, t, &b), LVEC_OK);
        for (i = 0; i < 3; i++) {
            x[i] = (double)a.l_O[i];
            y[i] = (double)b.l_O[i];
        }
        if (!(ref_angle(x, y) < (double)LVEC_EPS * 2000.0)) printf("    continuity k=%d: %.3g\n", k, ref_angle(x, y));
        assert_true(ref_angle(x, y) < (double)LVEC_EPS * 2000.0);
    }
    /* a reanchor keeps the a1 prediction */
    {
        lvec_state s2 = s1;
        lvec_out a, b;
        double x[3], y[3];
        assert_int_equal(lvec_reanchor_epoch(&s2, 3 * YEAR_MS), LVEC_OK);
        assert_int_equal(lvec_predict(&s1, 5 * YEAR_MS, &a), LVEC_OK);
        assert_int_equal(lvec_predict(&s2, 5 * YEAR_MS, &b), LVEC_OK);
        for (i = 0; i < 3; i++) {
            x[i] = (double)a.l_O[i];
            y[i] = (double)b.l_O[i];
        }
        if (!(ref_angle(x, y) < (double)LVEC_EPS * 2000.0)) printf("    continuity k=%d: %.3g\n", k, ref_angle(x, y));
        assert_true(ref_angle(x, y) < (double)LVEC_EPS * 2000.0);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_a1_cases),
        cmocka_unit_test(test_a1_continuity),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
