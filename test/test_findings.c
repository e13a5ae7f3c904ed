/*
 * test_findings.c - the reproducers of the second robustness campaign
 * (docs/robustness.md, "Findings"), each rebuilt as a test that failed on the
 * module before its fix:
 *   - the whole-orbit phase of the float build was a rounded product, so l
 *     jumped at aphelion far from the anchor (0.043 rad in 1 ms at the
 *     aphelion of revolution 1e5, kappa0 = 4.44), and a re-anchored chain
 *     drifted from direct propagation;
 *   - an anchor next to a saddle of the a1 motion (a subnormal component, or
 *     one below sqrt(eps)) was refused in double and predicted 3 rad off in
 *     float: a prediction at the anchor must return the anchor;
 *   - angles and anomalies at +pi, outside the documented [-pi, pi);
 *   - the equal-moment snap depended on the precision.
 * And the continuity test: predictions at t and t + 1 ms differ by no more
 * than the motion allows, across perihelia and aphelia, up to the largest
 * revolution count a prediction accepts (1e6 from the anchor).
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

#define AU 1.495978707e11
#define MU_SUN 1.32712440018e20
#define YEAR_NS 31558149764000000ull /* ~ the period of a 1 au circular orbit [ns] */

static double angle3(const lvec_real a[3], const lvec_real b[3])
{
    const double x = (double)a[1] * (double)b[2] - (double)a[2] * (double)b[1];
    const double y = (double)a[2] * (double)b[0] - (double)a[0] * (double)b[2];
    const double z = (double)a[0] * (double)b[1] - (double)a[1] * (double)b[0];
    return atan2(sqrt(x * x + y * y + z * z),
                 (double)a[0] * (double)b[0] + (double)a[1] * (double)b[1] + (double)a[2] * (double)b[2]);
}

/* the period of (mu, p, e) in ns, from long double */
static uint64_t period_ns_of(double p, double e)
{
    const long double a = (long double)p / (1.0L - (long double)e * e);
    return (uint64_t)llroundl(2.0L * 3.141592653589793238L * sqrtl(a * a * a / (long double)MU_SUN) * 1e9L);
}

/* A sphere (F = cos_lk = 1 exactly) with kappa0 = k0 on a 1 au orbit of eccentricity e. */
static void sphere_state(lvec_state *st, double k0, double e, lvec_time_t t0)
{
    lvec_cfg cfg;
    const double p = AU * (1.0 - e * e);
    const double kscale = (AU / sqrt(p)) * (AU / sqrt(MU_SUN));
    lvec_real L[3] = {LVEC_R(600.0), LVEC_R(0.0), LVEC_R(800.0)};
    assert_int_equal(lvec_cfg_defaults(&cfg), LVEC_OK);
    cfg.inertia_B[0] = cfg.inertia_B[1] = cfg.inertia_B[2] = LVEC_R(1000.0);
    cfg.a0 = (lvec_real)(k0 * 1000.0 / kscale);
    cfg.r0 = (lvec_real)AU;
    cfg.mu = (lvec_real)MU_SUN;
    cfg.p = (lvec_real)p;
    cfg.e = (lvec_real)e;
    cfg.t_peri = 0;
    cfg.period_ns = period_ns_of(p, e);
    assert_int_equal(lvec_init_lt(st, &cfg, L, LVEC_R(500.0), LVEC_R(1.0), t0), LVEC_OK);
}

/* Largest angular rate of l [rad/ms] the averaged motion allows: l turns in
 * the frame of the Sun line at |Omega| <= sqrt(1 + kappa0^2) + |kappa1| per
 * radian of nu, and that frame turns at dnu/dt <= n (1 + e)^2 / (1 - e^2)^1.5. */
static double rate_bound(const lvec_state *st, double e, uint64_t period_ns)
{
    const lvec_diagnostics d = lvec_test_diag(st);
    const double n_ms = 2.0 * M_PI / ((double)period_ns * 1e-6);
    const double nudot = n_ms * (1.0 + e) * (1.0 + e) / pow(1.0 - e * e, 1.5);
    return (1.0 + sqrt(1.0 + (double)d.kappa0 * (double)d.kappa0) + fabs((double)d.kappa1)) * nudot;
}

/* ---- continuity at 1 ms steps, up to 1e6 revolutions ---------------------- */
static void test_continuity(void **unused)
{
    static const double es[3] = {0.0, 0.5, 0.9};
    static const double k0s[2] = {0.3, 4.44};
    static const int32_t revs[6] = {0, 1, 1000, 100000, 370000, 999998};
    double worst = 0.0;
    long n = 0;
    (void)unused;
    for (int ie = 0; ie < 3; ie++) {
        for (int ik = 0; ik < 2; ik++) {
            lvec_state st;
            const double p = AU * (1.0 - es[ie] * es[ie]);
            const uint64_t P = period_ns_of(p, es[ie]);
            sphere_state(&st, k0s[ik], es[ie], 12345);
            {
                const double bound = rate_bound(&st, es[ie], P);
                for (int ir = 0; ir < 6; ir++) {
                    for (int half = 0; half < 2; half++) { /* perihelion, aphelion */
                        /* the event time to the ms, from the exact period */
                        const lvec_time_t te = (lvec_time_t)(((uint64_t)revs[ir] * P + (uint64_t)half * (P / 2u)) / 1000000u);
                        for (lvec_time_t k = -3; k <= 3; k++) {
                            lvec_out a, b;
                            double da;
                            assert_int_equal(lvec_predict(&st, te + k, &a), LVEC_OK);
                            assert_int_equal(lvec_predict(&st, te + k + 1, &b), LVEC_OK);
                            da = angle3(a.l_O, b.l_O);
                            /* allowed: the motion, plus the precision's rounding of a prediction */
                            if (da > bound + 8.0 * (double)LVEC_EPS) {
                                print_error("e %.1f kappa0 %.2f rev %d %s t %lld: |dl| %.3g > %.3g\n", es[ie],
                                            k0s[ik], revs[ir], half ? "aphelion" : "perihelion",
                                            (long long)(te + k), da, bound);
                            }
                            assert_true(da <= bound + 8.0 * (double)LVEC_EPS);
                            worst = fmax(worst, da / (bound + 8.0 * (double)LVEC_EPS));
                            n++;
                        }
                    }
                }
            }
        }
    }
    printf("    continuity: %ld pairs 1 ms apart, worst |dl| / allowed %.3f\n", n, worst);
}

/* The aphelion of revolution 1e5 at kappa0 = 4.44, e = 0: before the fix the
 * float build jumped 0.043 rad there in 1 ms. */
static void test_aphelion_jump(void **unused)
{
    lvec_state st;
    lvec_out a, b;
    const uint64_t P = period_ns_of(AU, 0.0);
    const lvec_time_t te = (lvec_time_t)((100000ull * P + P / 2u) / 1000000u);
    (void)unused;
    sphere_state(&st, 4.44, 0.0, 0);
    assert_int_equal(lvec_predict(&st, te, &a), LVEC_OK);
    assert_int_equal(lvec_predict(&st, te + 1, &b), LVEC_OK);
    printf("    aphelion of revolution 1e5, kappa0 4.44: |dl| in 1 ms %.3g rad (allowed %.3g)\n",
           angle3(a.l_O, b.l_O), rate_bound(&st, 0.0, P));
    assert_true(angle3(a.l_O, b.l_O) <= rate_bound(&st, 0.0, P) + 8.0 * (double)LVEC_EPS);
}

/* Re-anchored at revolution 3.7e5 - 1, then predicted: the same as directly
 * (the float build differed by 8.6e-3 rad before the fix, kappa0 = 0.75). */
static void test_reanchor_far(void **unused)
{
    lvec_state st, s2;
    const uint64_t P = period_ns_of(AU, 0.0);
    const lvec_time_t t1 = (lvec_time_t)((369999ull * P + P / 3u) / 1000000u);
    double worst = 0.0;
    (void)unused;
    sphere_state(&st, 0.75, 0.0, 0);
    s2 = st;
    assert_int_equal(lvec_reanchor_epoch(&s2, t1), LVEC_OK);
    for (int k = 0; k < 40; k++) {
        lvec_out a, b;
        const lvec_time_t t = t1 + (lvec_time_t)k * (lvec_time_t)(P / 7000000u);
        assert_int_equal(lvec_predict(&st, t, &a), LVEC_OK);
        assert_int_equal(lvec_predict(&s2, t, &b), LVEC_OK);
        worst = fmax(worst, angle3(a.l_O, b.l_O));
    }
    printf("    re-anchored at revolution 369999 vs direct: %.3g rad\n", worst);
    /* the re-anchor carries the prediction's rounding (a few eps) into its
     * anchor; the phase after it is exact in both */
    assert_true(worst < 64.0 * (double)LVEC_EPS);
}

/* ---- the a1 saddle: a prediction at the anchor returns the anchor --------- */
static void saddle(double x0_rel, double kappa1, int absolute)
{
    lvec_cfg cfg;
    lvec_state st;
    lvec_out o;
    const double kscale = (AU / sqrt(1.4915e11)) * (AU / sqrt(MU_SUN));
    const double Ly = 3.58e-6;
    const double Lx = absolute ? x0_rel : x0_rel * Ly;
    lvec_real L[3];
    lvec_real want[3];
    double n;
    assert_int_equal(lvec_cfg_defaults(&cfg), LVEC_OK);
    cfg.inertia_B[0] = cfg.inertia_B[1] = cfg.inertia_B[2] = LVEC_R(1000.0);
    cfg.a1 = (lvec_real)(kappa1 * Ly / kscale); /* G = 1 for cos_lk = 1 */
    cfg.r0 = (lvec_real)AU;
    cfg.mu = (lvec_real)MU_SUN;
    cfg.p = (lvec_real)1.4915e11;
    cfg.e = (lvec_real)0.0167;
    L[0] = (lvec_real)Lx;
    L[1] = (lvec_real)Ly;
    L[2] = LVEC_R(0.0);
    assert_int_equal(lvec_init_lt(&st, &cfg, L, (lvec_real)((Ly * Ly + Lx * Lx) / 2000.0), LVEC_R(1.0), 0),
                     LVEC_OK);
    assert_int_equal(lvec_predict(&st, 0, &o), LVEC_OK);
    n = sqrt((double)L[0] * (double)L[0] + (double)L[1] * (double)L[1]);
    want[0] = (lvec_real)((double)L[0] / n);
    want[1] = (lvec_real)((double)L[1] / n);
    want[2] = LVEC_R(0.0);
    if (!(angle3(o.l_O, want) <= 16.0 * (double)LVEC_EPS)) {
        print_error("x0 %g kappa1 %g: at the anchor %.9g %.9g %.9g\n", x0_rel, kappa1, (double)o.l_O[0],
                    (double)o.l_O[1], (double)o.l_O[2]);
    }
    assert_true(angle3(o.l_O, want) <= 16.0 * (double)LVEC_EPS);
}

static void test_a1_saddle(void **unused)
{
    static const double xs[] = {1e-300, 1e-40, 1e-15, 1e-12, 1e-9, 1e-6, 1e-3};
    (void)unused;
    saddle(4.9e-324, -260.5, 1); /* the campaign's double case (a subnormal L_x) */
    saddle(1.4e-45, -20.2, 1);   /* its float case */
    for (size_t i = 0; i < sizeof xs / sizeof xs[0]; i++) {
        saddle(xs[i], -1.055, 0); /* refused in double before (E_RANGE), 3 rad off in float */
        saddle(xs[i], -260.5, 0);
    }
}

/* ---- angles and anomalies in [-pi, pi) ------------------------------------ */
static void test_pi_edges(void **unused)
{
    const lvec_real pi_b = (lvec_real)3.14159265358979323846;
    lvec_cfg cfg;
    lvec_state st;
    lvec_out o;
    lvec_angles an;
    lvec_sun_chk chk;
    const lvec_real L[3] = {LVEC_R(0.0), LVEC_R(0.0), LVEC_R(-1000.0)};
    const lvec_real s[3] = {LVEC_R(0.0), LVEC_R(0.0), LVEC_R(1.0)};
    (void)unused;
    assert_int_equal(lvec_cfg_defaults(&cfg), LVEC_OK);
    cfg.inertia_B[0] = LVEC_R(2000.0);
    cfg.inertia_B[1] = LVEC_R(1500.0);
    cfg.inertia_B[2] = LVEC_R(1000.0);
    cfg.r0 = (lvec_real)AU;
    cfg.mu = (lvec_real)MU_SUN;
    cfg.p = (lvec_real)1.4915e11;
    cfg.e = (lvec_real)0.0167;
    cfg.t_peri = 0;
    /* L = (0, 0, -1000), a0 = 0, at the perihelion: chi was +pi */
    assert_int_equal(lvec_init_lt(&st, &cfg, L, LVEC_R(500.0), LVEC_R(-1.0), 0), LVEC_OK);
    assert_int_equal(lvec_predict_angles(&st, 0, &o, &an), LVEC_OK);
    assert_true(an.chi >= -pi_b && an.chi < pi_b);
    assert_true(an.sigma >= -pi_b && an.sigma < pi_b);
    /* s = (0, 0, 1): nu_sun and predict_sun's nu_frac were +pi */
    assert_int_equal(lvec_sun_check(&st, s, 0, &chk), LVEC_OK);
    assert_true(chk.nu_sun >= -pi_b && chk.nu_sun < pi_b);
    assert_true(chk.dnu >= -pi_b && chk.dnu < pi_b);
    assert_int_equal(lvec_predict_sun(&st, s, 0, &o), LVEC_OK);
    assert_true(o.nu_frac >= -pi_b && o.nu_frac < pi_b);
    /* the float build's nu_frac at t = 15714865262 ms on the demo orbit was +pi */
    cfg.inertia_B[2] = LVEC_R(1000.0);
    assert_int_equal(lvec_init_lt(&st, &cfg, L, LVEC_R(500.0), LVEC_R(-1.0), 0), LVEC_OK);
    for (lvec_time_t t = 15714865262LL - 50; t <= 15714865262LL + 50; t++) {
        assert_int_equal(lvec_predict(&st, t, &o), LVEC_OK);
        assert_true(o.nu_frac >= -pi_b && o.nu_frac < pi_b);
    }
}

#if LVEC_DOUBLE
/* ---- the equal-moment snap takes the same branch in both builds --------------
 * Inertia (1000, 2000, 1000), omega = (0.01, w_y, 0.01): D is within 1e-8 ..
 * 2.5e-7 (relative) of the equal pair, below the float build's resolution of
 * D. Before the fix float snapped (F = 0.707) and double did not (F = 0). Both
 * builds are linked into this test (explicit names). */
static void test_snap_precisions(void **unused)
{
    static const double wys[] = {1e-6, 2e-6, 3e-6, 5e-6, 1e-4};
    (void)unused;
    for (size_t i = 0; i < sizeof wys / sizeof wys[0]; i++) {
        lvec_f32_cfg c32;
        lvec_f64_cfg c64;
        lvec_f32_state s32;
        lvec_f64_state s64;
        lvec_f32_diagnostics d32;
        lvec_f64_diagnostics d64;
        const float w32[3] = {0.01f, (float)wys[i], 0.01f}, q32[4] = {1.0f, 0.0f, 0.0f, 0.0f};
        const double w64[3] = {0.01, wys[i], 0.01}, q64[4] = {1.0, 0.0, 0.0, 0.0};
        assert_int_equal(lvec_f32_cfg_defaults(&c32), LVEC_OK);
        assert_int_equal(lvec_f64_cfg_defaults(&c64), LVEC_OK);
        c32.inertia_B[0] = 1000.0f, c32.inertia_B[1] = 2000.0f, c32.inertia_B[2] = 1000.0f;
        c64.inertia_B[0] = 1000.0, c64.inertia_B[1] = 2000.0, c64.inertia_B[2] = 1000.0;
        c32.a0 = 2.3e-8f, c64.a0 = 2.3e-8;
        c32.r0 = (float)AU, c64.r0 = AU;
        c32.mu = (float)MU_SUN, c64.mu = MU_SUN;
        c32.p = 1.4915e11f, c64.p = 1.4915e11;
        c32.e = 0.0167f, c64.e = 0.0167;
        assert_int_equal(lvec_f32_init_omega(&s32, &c32, w32, q32, 0), LVEC_OK);
        assert_int_equal(lvec_f64_init_omega(&s64, &c64, w64, q64, 0), LVEC_OK);
        assert_int_equal(lvec_f32_diag(&s32, &d32), LVEC_OK);
        assert_int_equal(lvec_f64_diag(&s64, &d64), LVEC_OK);
        printf("    w_y %.0e: F f32 %.6f f64 %.6f, pure spin %d %d\n", wys[i], (double)d32.F, d64.F,
               (d32.flags & LVEC_FLAG_PURE_SPIN) != 0u, (d64.flags & LVEC_FLAG_PURE_SPIN) != 0u);
        assert_int_equal(d32.flags & LVEC_FLAG_PURE_SPIN, d64.flags & LVEC_FLAG_PURE_SPIN);
        assert_true(fabs((double)d32.F - d64.F) < 1e-5);
        assert_true(fabs((double)d32.kappa0 - d64.kappa0) < 1e-5 * (1.0 + fabs(d64.kappa0)));
    }
}
#endif

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_continuity), cmocka_unit_test(test_aphelion_jump),
        cmocka_unit_test(test_reanchor_far), cmocka_unit_test(test_a1_saddle),
        cmocka_unit_test(test_pi_edges),
#if LVEC_DOUBLE
        cmocka_unit_test(test_snap_precisions),
#endif
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
