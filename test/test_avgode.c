/*
 * test_avgode.c - the flight module against the averaged model integrated
 * numerically by sim_host/avg_ode.c, which shares no code with fsw/: its F and
 * G come from quadrature over the analytic Euler-Poinsot motion, its l from
 * DOP853 on dl/dnu = [kappa0 + kappa1 (l.e_r)] e_r x l, its nu from a
 * long-double Kepler solve. Triaxial bodies of every kind, a0 and a1, e up to
 * 0.9. Bars: double <= 1e-9 rad over 100 orbits; float <= 1e-4 over 10.
 * F and G are checked against the quadrature first; the propagation is then
 * checked with the ODE run on the module's F, G (its own kappa formula), so
 * that a motion that is sensitive to kappa1 (near the saddle of the a1 flow)
 * compares the propagation, not the last bit of G.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "avg_ode.h"
#include "lvec_test.h"
#include "ref_avg.h"

#define RTOL_REF 1e-13

#if LVEC_DOUBLE
#define ORBITS 100.0
#define BAR 1e-9
#define FG_TOL 1e-13
#else
#define ORBITS 10.0
#define BAR 1e-4
#define FG_TOL 2e-6
#endif

typedef struct {
    double l[3];
} lrow;
typedef struct {
    lrow *r;
    long n;
} rows;

static void keep(double t, double nu, const double l_O[3], void *ctx)
{
    rows *v = ctx;
    (void)t;
    (void)nu;
    memcpy(v->r[v->n++].l, l_O, sizeof v->r[0].l);
}

typedef struct {
    const char *name;
    double I[3], w[3], a0, a1, e;
} ocase;

static void run(const ocase *c)
{
    scenario_t sc;
    lvec_cfg cfg;
    lvec_diagnostics dg;
    lvec_state st;
    lvec_real wr[3], qr[4];
    rows ref;
    char err[200];
    double q[4] = {0.7, 0.1, -0.6, 0.38}, qn = 0.0, worst = 0.0, per, kap[4], fg[2];
    long k, n;
    int i;
    memset(&sc, 0, sizeof sc);
    for (i = 0; i < 4; i++) qn += q[i] * q[i];
    for (i = 0; i < 4; i++) sc.q_BO[i] = q[i] / sqrt(qn);
    for (i = 0; i < 3; i++) {
        sc.inertia_B[i] = c->I[i];
        sc.omega_B[i] = c->w[i];
    }
    sc.a0 = c->a0;
    sc.a1 = c->a1;
    sc.r0 = 1.495978707e11;
    sc.mu = 1.32712440018e20;
    sc.e = c->e;
    sc.p = 1.495978707e11 * (1.0 - c->e * c->e);
    sc.t_peri = -1.0e7;
    per = 2.0 * M_PI / (sqrt(sc.mu / (sc.p * sc.p * sc.p)) * pow(1.0 - c->e * c->e, 1.5));
    sc.t_start = 12345.0;
    sc.t_end = sc.t_start + ORBITS * per;
    sc.dt = round(per / 37.0 * 1000.0) / 1000.0; /* whole ms: the module's time is integer ms */
    n = scenario_rows(&sc);
    ref.r = malloc((size_t)n * sizeof *ref.r);
    ref.n = 0;
    assert_non_null(ref.r);
    {
        double F, G;
        assert_int_equal(avgode_FG(&sc, &F, &G), 0);
        fg[0] = F;
        fg[1] = G;
    }
    lvec_cfg_defaults(&cfg);
    for (i = 0; i < 3; i++) {
        cfg.inertia_B[i] = (lvec_real)sc.inertia_B[i];
        wr[i] = (lvec_real)sc.omega_B[i];
    }
    for (i = 0; i < 4; i++) qr[i] = (lvec_real)sc.q_BO[i];
    cfg.a0 = (lvec_real)sc.a0;
    cfg.a1 = (lvec_real)sc.a1;
    cfg.r0 = (lvec_real)sc.r0;
    cfg.mu = (lvec_real)sc.mu;
    cfg.p = (lvec_real)sc.p;
    cfg.e = (lvec_real)sc.e;
    cfg.t_peri = (lvec_time_t)llround(sc.t_peri * 1000.0);
    cfg.period_ns = (uint64_t)llround(per * 1e9);
    assert_int_equal(lvec_init_omega(&st, &cfg, wr, qr, (lvec_time_t)llround(sc.t_start * 1000.0)), LVEC_OK);
    dg = lvec_test_diag(&st);
    assert_true(fabs((double)dg.F - fg[0]) < FG_TOL && fabs((double)dg.G - fg[1]) < FG_TOL);
    fg[0] = (double)dg.F;
    fg[1] = (double)dg.G;
    assert_int_equal(avgode_run(&sc, RTOL_REF, fg, keep, &ref, kap, err, sizeof err), 0);
    assert_int_equal(ref.n, n);
    for (k = 0; k < n; k++) {
        lvec_out o;
        double a[3];
        assert_int_equal(lvec_predict(&st, (lvec_time_t)llround((sc.t_start + (double)k * sc.dt) * 1000.0), &o), LVEC_OK);
        for (i = 0; i < 3; i++) a[i] = (double)o.l_O[i];
        worst = fmax(worst, ref_angle(a, ref.r[k].l));
    }
    printf("    %-22s F %+.6f (ode %+.6f) G %+.6f (ode %+.6f) kappa0 %+.3f kappa1 %+.3f flags 0x%x: %.3g rad over %.0f orbits\n",
           c->name, (double)dg.F, kap[0], (double)dg.G, kap[1], kap[2], kap[3], (unsigned)dg.flags, worst, ORBITS);
    free(ref.r);
    assert_true(worst < BAR);
}

static void test_bodies(void **unused)
{
    static const ocase cases[] = {
        /* |L| ~ 3-10 kg m^2/s: a0 ~ 1e-6 N m gives kappa0 ~ 0.1-0.5 at 1 au */
        {"z = min, circulates", {3.0, 2.0, 1.5}, {-0.68, 0.31, -3.26}, 1.0e-6, 0.0, 0.3},
        {"z = max, circulates", {2.0, 1.5, 3.0}, {2.8, -1.4, 2.2}, -1.5e-6, 0.0, 0.0167},
        {"z = max, a1", {2.0, 1.5, 3.0}, {2.8, -1.4, 2.2}, 5.0e-7, 2.0e-6, 0.3},
        {"z = min, a1 only", {3.0, 2.0, 1.5}, {-0.68, 0.31, -3.26}, 0.0, -2.5e-6, 0.9},
        {"z = mid (F = 0), a1", {3.0, 1.5, 2.0}, {-0.9, -1.4, -1.2}, 1.0e-6, 2.0e-6, 0.3},
        {"sphere", {2.0, 2.0, 2.0}, {0.5, -0.3, 1.9}, 5.0e-7, 1.0e-6, 0.3},
        {"axisymmetric, a1", {1500, 1500, 2000}, {0.06, -0.03, 0.45}, 4.0e-5, -1.0e-4, 0.5},
    };
    size_t i;
    (void)unused;
    for (i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        run(&cases[i]);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_bodies)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
