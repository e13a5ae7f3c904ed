/*
 * test_api.c - the flight module's public API against independent truth:
 * a long-double RK4 integration of the averaged ODE and an explicit-matrix
 * closed form (test/support/ref_avg.c), analytic special cases, the first
 * integral, invariance under relabelling of the body axes, and the two
 * prediction paths against each other. Runs in the f32 and f64 builds with
 * bars per precision.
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

#if LVEC_DOUBLE
#define BAR(d, f) (d)
#else
#define BAR(d, f) (f)
#endif

#define AU 1.495978707e11
#define MU_SUN 1.32712440018e20
#define YEAR_MS 31557600000LL /* Julian year [ms] */

static void cfg_std(lvec_cfg *c, double I0, double I1, double I2, double a0, double e)
{
    assert_int_equal(lvec_cfg_defaults(c), LVEC_OK);
    c->inertia_B[0] = (lvec_real)I0;
    c->inertia_B[1] = (lvec_real)I1;
    c->inertia_B[2] = (lvec_real)I2;
    c->a0 = (lvec_real)a0;
    c->r0 = (lvec_real)AU;
    c->mu = (lvec_real)MU_SUN;
    c->p = (lvec_real)(AU * (1.0 - e * e));
    c->e = (lvec_real)e;
    c->t_peri = -20 * YEAR_MS;
    /* the period from ground, in ns (exact mean motion in the float build) */
    c->period_ns = (uint64_t)llroundl(2.0L * 3.141592653589793238L /
                                      (sqrtl((long double)MU_SUN / powl((long double)AU * (1.0L - (long double)e * e), 3.0L)) *
                                       powl(1.0L - (long double)e * e, 1.5L)) * 1e9L);
}

/* v_O = q v_B q*, long double */
static void qrot(const double q[4], const double vB[3], long double vO[3])
{
    long double w = q[0], x = q[1], y = q[2], z = q[3];
    vO[0] = (1 - 2 * (y * y + z * z)) * vB[0] + 2 * (x * y - w * z) * vB[1] + 2 * (x * z + w * y) * vB[2];
    vO[1] = 2 * (x * y + w * z) * vB[0] + (1 - 2 * (x * x + z * z)) * vB[1] + 2 * (y * z - w * x) * vB[2];
    vO[2] = 2 * (x * z - w * y) * vB[0] + 2 * (y * z + w * x) * vB[1] + (1 - 2 * (x * x + y * y)) * vB[2];
}

static void qnorm(double q[4])
{
    double n = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    int i;
    for (i = 0; i < 4; i++) {
        q[i] /= n;
    }
}

static void to_real(const double *a, lvec_real *b, int n)
{
    int i;
    for (i = 0; i < n; i++) {
        b[i] = (lvec_real)a[i];
    }
}

static double angle_out(const lvec_out *o, const long double r[3])
{
    double a[3] = {(double)o->l_O[0], (double)o->l_O[1], (double)o->l_O[2]};
    double b[3] = {(double)r[0], (double)r[1], (double)r[2]};
    return ref_angle(a, b);
}

/* Axisymmetric body (x, y equal): F = cos(theta0) exactly, so kappa0 is known
 * independently of the polhode code. */
typedef struct {
    lvec_cfg cfg;
    lvec_state st;
    double q[4], w[3];
    long double l0[3], kappa0, L;
    lvec_time_t t0;
} axi_case;

static void axi_setup(axi_case *c, double a0, double e)
{
    double I[3] = {1500.0, 1500.0, 2000.0};
    double LB[3];
    lvec_real wr[3], qr[4];
    long double LO[3];
    int i;
    cfg_std(&c->cfg, I[0], I[1], I[2], a0, e);
    c->w[0] = 0.06;
    c->w[1] = -0.03;
    c->w[2] = 0.45;
    c->q[0] = 0.8;
    c->q[1] = -0.2;
    c->q[2] = 0.5;
    c->q[3] = 0.25;
    qnorm(c->q);
    for (i = 0; i < 3; i++) {
        LB[i] = I[i] * c->w[i];
    }
    qrot(c->q, LB, LO);
    c->L = sqrtl(LO[0] * LO[0] + LO[1] * LO[1] + LO[2] * LO[2]);
    for (i = 0; i < 3; i++) {
        c->l0[i] = LO[i] / c->L;
    }
    /* kappa0 = a0 F r0^2 / (|L| sqrt(mu p)), F = L_z / |L| */
    c->kappa0 = (long double)a0 * ((long double)LB[2] / c->L) * (long double)AU * (long double)AU /
                (c->L * sqrtl((long double)MU_SUN * (long double)AU * (1.0L - (long double)(e * e))));
    c->t0 = 3 * YEAR_MS + 12345;
    to_real(c->w, wr, 3);
    to_real(c->q, qr, 4);
    assert_int_equal(lvec_init_omega(&c->st, &c->cfg, wr, qr, c->t0), LVEC_OK);
}

static long double nu_ref(const axi_case *c, lvec_time_t t)
{
    return ref_nu_at(t, c->cfg.t_peri, (long double)MU_SUN,
                     (long double)AU * (1.0L - (long double)c->cfg.e * (long double)c->cfg.e),
                     (long double)c->cfg.e);
}

/* R = a (1 - e cos E) [m], a = p / (1 - e^2) of the configuration, E from the
 * reference's Kepler solve at t (the orbit of nu_ref: its mean motion is the one
 * of period_ns) - not from nu: R = p / (1 + e cos nu) is the module's formula. */
static long double R_ref(const axi_case *c, lvec_time_t t)
{
    const long double e = (long double)c->cfg.e;
    long double rev;
    const long double E = ref_E_at(t, c->cfg.t_peri, (long double)MU_SUN,
                                   (long double)AU * (1.0L - e * e), e, &rev);
    return (long double)c->cfg.p / (1.0L - e * e) * (1.0L - e * cosl(E));
}

static void test_axisymmetric_F(void **unused)
{
    axi_case c;
    (void)unused;
    axi_setup(&c, 2.3e-5, 0.0167);
    {
        const lvec_diagnostics d = lvec_test_diag(&c.st);
        assert_true(fabs((double)d.F - 0.45 * 2000.0 / (double)c.L) < BAR(1e-14, 1e-6));
        assert_true(fabs((double)d.kappa0 - (double)c.kappa0) < BAR(1e-14, 1e-6) * fabs((double)c.kappa0));
        assert_int_equal(d.regime, LVEC_REGIME_AXIS_MAX);
        assert_true((d.flags & LVEC_FLAG_EQUAL_MOMENTS) != 0u);
    }
}

/* closed form vs RK4 of the averaged ODE over 100 orbits, e = 0.3, and vs the
 * explicit-matrix closed form; two torque levels. */
static void run_vs_rk(double a0, double e, double bar_rk, double bar_cf)
{
    axi_case c;
    long double nu0, l[3], nu_prev;
    double worst_rk = 0.0, worst_cf = 0.0;
    int k;
    axi_setup(&c, a0, e);
    nu0 = nu_ref(&c, c.t0);
    nu_prev = nu0;
    memcpy(l, c.l0, sizeof l);
    for (k = 1; k <= 40; k++) {
        lvec_time_t t = c.t0 + (lvec_time_t)k * (100 * YEAR_MS / 40) + 777 * k;
        long double nu = nu_ref(&c, t), lc[3];
        lvec_out o;
        assert_int_equal(lvec_predict(&c.st, t, &o), LVEC_OK);
        ref_rk4(l, nu_prev, nu, c.kappa0, 1e-3L / (1.0L + fabsl(c.kappa0)), l);
        nu_prev = nu;
        ref_closed(c.l0, nu0, nu, c.kappa0, lc);
        worst_rk = fmax(worst_rk, angle_out(&o, l));
        worst_cf = fmax(worst_cf, angle_out(&o, lc));
    }
    printf("    a0=%g e=%g: worst vs RK4 %.3g rad, vs matrix closed form %.3g rad\n", a0, e,
           worst_rk, worst_cf);
    assert_true(worst_rk < bar_rk);
    assert_true(worst_cf < bar_cf);
}

static void test_closed_vs_rk(void **unused)
{
    (void)unused;
    /* kappa0 = 0.125, 2.2, -1.26. In float the rotation phase after N orbits
     * carries 2 pi N (kappa0^2/|Omega|) d, d ~ 2e-7 the relative rounding of
     * kappa0 (docs/accuracy.md): ~6e-4 rad at kappa0 = 2.2 over 100 orbits. */
    run_vs_rk(2.3e-5, 0.3, BAR(1e-10, 1e-4), BAR(1e-10, 1e-4));
    run_vs_rk(4.0e-4, 0.0167, BAR(1e-10, 2e-3), BAR(1e-10, 2e-3));
    run_vs_rk(-1.0e-4, 0.9, BAR(1e-10, 5e-4), BAR(1e-10, 5e-4));
}

/* cos(rho) - kappa0 sin(rho) cos(chi) is conserved */
static void test_first_integral(void **unused)
{
    axi_case c;
    double h0 = 0.0, worst = 0.0;
    int k;
    (void)unused;
    axi_setup(&c, 3.0e-4, 0.2);
    for (k = 0; k <= 500; k++) {
        lvec_out o;
        lvec_angles a;
        double h;
        assert_int_equal(lvec_predict_angles(&c.st, c.t0 + (lvec_time_t)k * 86400000LL * 7, &o, &a), LVEC_OK);
        h = cos((double)a.rho) - (double)lvec_test_diag(&c.st).kappa0 * sin((double)a.rho) * cos((double)a.chi);
        if (k == 0) {
            h0 = h;
        }
        worst = fmax(worst, fabs(h - h0));
        /* chi = sigma - nu, and the angles agree with l_O */
        assert_true(fabs(cos((double)a.rho) - (double)o.l_O[1]) < BAR(1e-14, 1e-6));
        assert_true(fabs(sin((double)a.rho) * sin((double)a.sigma) - (double)o.l_O[0]) < BAR(1e-14, 1e-6));
        assert_true(fabs(sin((double)a.rho) * cos((double)a.chi) - cos((double)a.eps_L)) < BAR(1e-14, 1e-6));
    }
    printf("    first integral drift %.3g over 500 weeks\n", worst);
    assert_true(worst < BAR(1e-13, 2e-6));
}

/* z is not the circulation axis: F = 0, L is fixed in OXYZ */
static void test_F_zero_fixed(void **unused)
{
    lvec_cfg cfg;
    lvec_state st;
    double LB[3] = {2.5266177582000635, -1.1560370391268822, -1.2348162404059642};
    double I[3] = {3.0, 2.0, 1.5};
    lvec_real w[3], q[4] = {LVEC_R(0.6), LVEC_R(0.0), LVEC_R(0.8), LVEC_R(0.0)};
    lvec_out o0, o;
    double worst = 0.0;
    int i, k;
    (void)unused;
    cfg_std(&cfg, I[0], I[1], I[2], 1e-3, 0.5);
    for (i = 0; i < 3; i++) {
        w[i] = (lvec_real)(LB[i] / I[i]);
    }
    assert_int_equal(lvec_init_omega(&st, &cfg, w, q, 0), LVEC_OK);
    assert_true(lvec_test_diag(&st).F == LVEC_R(0.0));
    assert_int_equal(lvec_test_diag(&st).regime, LVEC_REGIME_AXIS_MAX);
    assert_int_equal(lvec_predict(&st, 0, &o0), LVEC_OK);
    for (k = 1; k < 200; k++) {
        double a[3], b[3];
        assert_int_equal(lvec_predict(&st, (lvec_time_t)k * 15 * 86400000LL * 7, &o), LVEC_OK);
        for (i = 0; i < 3; i++) {
            a[i] = (double)o.l_O[i];
            b[i] = (double)o0.l_O[i];
        }
        worst = fmax(worst, ref_angle(a, b));
    }
    printf("    F = 0: l drift %.3g rad over 57 years\n", worst);
    assert_true(worst < BAR(1e-13, 2e-6));
}

/* Relabelling body x, y (rotations about z) must not change the prediction. */
static void test_relabel(void **unused)
{
    double I[3] = {2000.0, 1500.0, 1000.0}, w[3] = {0.05, 0.04, 0.95}, q[4] = {0.9, 0.3, 0.2, 0.1};
    /* x' = y, y' = -x: q' = q (x) (cos 45, 0, 0, sin 45);  x' = -x, y' = -y: q' = q (x) (0,0,0,1) */
    double s = sqrt(0.5);
    double qa[4], qb[4];
    lvec_real wr[3], qr[4];
    lvec_cfg c0, ca, cb;
    lvec_state s0, sa, sb;
    int k;
    (void)unused;
    qnorm(q);
    qa[0] = s * (q[0] - q[3]); qa[1] = s * (q[1] + q[2]); qa[2] = s * (q[2] - q[1]); qa[3] = s * (q[3] + q[0]);
    qb[0] = -q[3]; qb[1] = q[2]; qb[2] = -q[1]; qb[3] = q[0];
    cfg_std(&c0, I[0], I[1], I[2], 5e-5, 0.1);
    cfg_std(&ca, I[1], I[0], I[2], 5e-5, 0.1);
    cfg_std(&cb, I[0], I[1], I[2], 5e-5, 0.1);
    to_real(w, wr, 3);
    to_real(q, qr, 4);
    assert_int_equal(lvec_init_omega(&s0, &c0, wr, qr, 0), LVEC_OK);
    wr[0] = (lvec_real)w[1]; wr[1] = (lvec_real)-w[0];
    to_real(qa, qr, 4);
    assert_int_equal(lvec_init_omega(&sa, &ca, wr, qr, 0), LVEC_OK);
    wr[0] = (lvec_real)-w[0]; wr[1] = (lvec_real)-w[1];
    to_real(qb, qr, 4);
    assert_int_equal(lvec_init_omega(&sb, &cb, wr, qr, 0), LVEC_OK);
    assert_true(fabs((double)(lvec_test_diag(&s0).F - lvec_test_diag(&sa).F)) < BAR(1e-14, 1e-6));
    assert_true(fabs((double)(lvec_test_diag(&s0).G - lvec_test_diag(&sb).G)) < BAR(1e-14, 1e-6));
    for (k = 0; k < 50; k++) {
        lvec_out o0, oa, ob;
        long double r[3];
        lvec_time_t t = (lvec_time_t)k * 50 * 86400000LL;
        assert_int_equal(lvec_predict(&s0, t, &o0), LVEC_OK);
        assert_int_equal(lvec_predict(&sa, t, &oa), LVEC_OK);
        assert_int_equal(lvec_predict(&sb, t, &ob), LVEC_OK);
        r[0] = o0.l_O[0]; r[1] = o0.l_O[1]; r[2] = o0.l_O[2];
        assert_true(angle_out(&oa, r) < BAR(1e-12, 1e-5));
        assert_true(angle_out(&ob, r) < BAR(1e-12, 1e-5));
    }
}

/* Sun-vector path vs time path, and the consistency check. */
static void test_sun_path(void **unused)
{
    axi_case c;
    double worst = 0.0;
    int k;
    (void)unused;
    axi_setup(&c, 2.0e-4, 0.6);
    for (k = 0; k < 300; k++) {
        lvec_time_t t = c.t0 + (lvec_time_t)k * 86400000LL * 13 + 11;
        long double nu = nu_ref(&c, t);
        lvec_real s[3];
        lvec_out ot, os;
        lvec_sun_chk chk;
        long double r[3];
        s[0] = (lvec_real)-sinl(nu);
        s[1] = LVEC_R(0.0);
        s[2] = (lvec_real)-cosl(nu);
        assert_int_equal(lvec_predict(&c.st, t, &ot), LVEC_OK);
        assert_int_equal(lvec_predict_sun(&c.st, s, ot.rev, &os), LVEC_OK);
        r[0] = ot.l_O[0]; r[1] = ot.l_O[1]; r[2] = ot.l_O[2];
        worst = fmax(worst, angle_out(&os, r));
        assert_int_equal(lvec_sun_check(&c.st, s, t, &chk), LVEC_OK);
        assert_false(chk.mismatch);
        assert_int_equal(chk.rev, ot.rev);
        assert_true(fabs((double)chk.dnu) < BAR(1e-9, 1e-4));
        /* the time path's nu agrees with the long-double reference */
        assert_true(fabsl((long double)ot.nu - nu) < BAR(1e-9L, 1e-4L) * (1.0L + fabsl(nu)) );
        /* a sun vector 0.05 rad off is flagged, with the offset measured */
        s[0] = (lvec_real)-sinl(nu + 0.05L);
        s[2] = (lvec_real)-cosl(nu + 0.05L);
        assert_int_equal(lvec_sun_check(&c.st, s, t, &chk), LVEC_OK);
        assert_true(chk.mismatch);
        assert_true(fabs((double)chk.dnu - 0.05) < BAR(1e-9, 1e-4));
    }
    printf("    sun path vs time path: worst %.3g rad\n", worst);
    assert_true(worst < BAR(1e-12, 2e-5));
}

/* Init from (L, T) equals init from (omega, q). */
static void test_init_paths(void **unused)
{
    axi_case c;
    lvec_state s2;
    lvec_real LO[3];
    double T;
    int i, k;
    (void)unused;
    axi_setup(&c, 2.3e-5, 0.0167);
    for (i = 0; i < 3; i++) {
        LO[i] = (lvec_real)(c.l0[i] * c.L);
    }
    T = 0.5 * (1500.0 * 0.06 * 0.06 + 1500.0 * 0.03 * 0.03 + 2000.0 * 0.45 * 0.45);
    assert_int_equal(lvec_init_lt(&s2, &c.cfg, LO, (lvec_real)T, (lvec_real)(900.0 / (double)c.L), c.t0), LVEC_OK);
    for (k = 0; k < 30; k++) {
        lvec_out a, b;
        long double r[3];
        lvec_time_t t = c.t0 + (lvec_time_t)k * 86400000LL * 100;
        assert_int_equal(lvec_predict(&c.st, t, &a), LVEC_OK);
        assert_int_equal(lvec_predict(&s2, t, &b), LVEC_OK);
        r[0] = a.l_O[0]; r[1] = a.l_O[1]; r[2] = a.l_O[2];
        assert_true(angle_out(&b, r) < BAR(1e-13, 2e-6));
    }
}

/* Re-anchoring keeps the prediction; a new |L| rescales kappa0. */
static void test_reanchor(void **unused)
{
    axi_case c, c2;
    lvec_state s;
    lvec_real LO[3];
    int i, k;
    (void)unused;
    axi_setup(&c, 2.0e-4, 0.3);
    s = c.st;
    assert_int_equal(lvec_reanchor_epoch(&s, c.t0 + 7 * YEAR_MS + 5), LVEC_OK);
    assert_true(lvec_test_diag(&s).t0 == c.t0 + 7 * YEAR_MS + 5);
    for (k = 0; k < 40; k++) {
        lvec_out a, b;
        long double r[3];
        lvec_time_t t = c.t0 + (lvec_time_t)k * YEAR_MS / 3;
        assert_int_equal(lvec_predict(&c.st, t, &a), LVEC_OK);
        assert_int_equal(lvec_predict(&s, t, &b), LVEC_OK);
        r[0] = a.l_O[0]; r[1] = a.l_O[1]; r[2] = a.l_O[2];
        assert_true(angle_out(&b, r) < BAR(1e-12, 2e-5));
    }
    /* twice the rate, same attitude: a fresh init with omega doubled */
    axi_setup(&c2, 2.0e-4, 0.3);
    {
        lvec_real w2[3], q2[4];
        for (i = 0; i < 3; i++) {
            w2[i] = (lvec_real)(2.0 * c.w[i]);
            LO[i] = (lvec_real)(2.0L * c.l0[i] * c.L);
        }
        to_real(c.q, q2, 4);
        assert_int_equal(lvec_init_omega(&c2.st, &c.cfg, w2, q2, c.t0), LVEC_OK);
    }
    s = c.st;
    assert_int_equal(lvec_reanchor_l(&s, LO, c.t0), LVEC_OK);
    assert_true(fabs((double)(lvec_test_diag(&s).kappa0 - lvec_test_diag(&c.st).kappa0 / LVEC_R(2.0))) <
                BAR(1e-15, 1e-7));
    for (k = 0; k < 40; k++) {
        lvec_out a, b;
        long double r[3];
        lvec_time_t t = c.t0 + (lvec_time_t)k * YEAR_MS / 3;
        assert_int_equal(lvec_predict(&c2.st, t, &a), LVEC_OK);
        assert_int_equal(lvec_predict(&s, t, &b), LVEC_OK);
        r[0] = a.l_O[0]; r[1] = a.l_O[1]; r[2] = a.l_O[2];
        assert_true(angle_out(&b, r) < BAR(1e-12, 2e-5));
    }
}

/* nu, rev and R against a long-double Kepler solution (test/support/ref_avg.c):
 * rev is the revolution of the nearest perihelion, nu_frac in [-pi, pi),
 * nu continuous, R = a (1 - e cos E) from the reference's own E (not from nu).
 * Times are daily over 11 years at e = 0.9, and a sweep across aphelion at 1 s steps. */
#define NU_BAR BAR(1e-12, 2e-5) /* [rad] the module's nu against the reference */

/* Allowed |R - R_ref| / R_ref at anomaly nu: cos nu rounded to a few eps, which
 * 1 + e cos nu amplifies by e / (1 + e cos nu), and the nu error NU_BAR times
 * |dR/dnu| / R = e |sin nu| / (1 + e cos nu). */
static double R_bar(long double nu, long double e)
{
    const long double q = 1.0L + e * cosl(nu);
    return (double)(8.0L * (long double)LVEC_EPS * (1.0L + e / q) + e * fabsl(sinl(nu)) / q * NU_BAR);
}

static void check_anomaly(const axi_case *c, lvec_time_t t, double *worst_nu, double *worst_R)
{
    const long double PI_L = 3.141592653589793238462643383279503L;
    const long double nu = nu_ref(c, t);
    const long double rev = floorl((nu + PI_L) / (2.0L * PI_L));
    const long double frac = nu - 2.0L * PI_L * rev;
    const long double e = (long double)c->cfg.e;
    const long double R = R_ref(c, t);
    lvec_out o;
    assert_int_equal(lvec_predict(&c->st, t, &o), LVEC_OK);
    {
        const lvec_real pi_build = (lvec_real)3.14159265358979323846; /* [-pi, pi) of the build's pi */
        assert_true(o.nu_frac >= -pi_build && o.nu_frac < pi_build);
    }
    if (fabsl(fabsl(frac) - PI_L) > 1e-4L) { /* the revolution is unambiguous off aphelion */
        assert_int_equal(o.rev, (int32_t)rev);
        *worst_nu = fmax(*worst_nu, (double)fabsl((long double)o.nu_frac - frac));
    }
    *worst_nu = fmax(*worst_nu, (double)(fabsl((long double)o.nu - nu) / (1.0L + fabsl(nu))));
    *worst_R = fmax(*worst_R, (double)(fabsl((long double)o.R - R) / R) / R_bar(frac, e));
}

static void test_anomaly_truth(void **unused)
{
    axi_case c;
    double wnu = 0.0, wR = 0.0;
    lvec_time_t t_aph;
    int k;
    (void)unused;
    axi_setup(&c, 2.0e-5, 0.9);
    for (k = 0; k < 4000; k++) {
        check_anomaly(&c, c.t0 + (lvec_time_t)k * 86400000LL, &wnu, &wR);
    }
    /* the aphelion after t0: half a period after a perihelion of the ref */
    t_aph = c.cfg.t_peri + (lvec_time_t)(c.cfg.period_ns / 2000000u) * 9;
    for (k = -200; k <= 200; k++) {
        check_anomaly(&c, t_aph + (lvec_time_t)k * 1000, &wnu, &wR);
    }
    printf("    nu vs long-double Kepler %.3g rad, R vs a (1 - e cos E) %.3g of its bar (e = 0.9)\n",
           wnu, wR);
    assert_true(wnu < NU_BAR);
    assert_true(wR <= 1.0);
}

/* R at the apsides and on a circle, where it is known without Kepler:
 * p / (1 + e) at a perihelion passage (nu = 0 exactly: the phase is 0 there),
 * p / (1 - e) at aphelion (R is stationary in nu: the anomaly's error enters
 * squared), p at every time for e = 0 (exact: 1 + 0 cos nu = 1). */
static void test_R_apsides(void **unused)
{
    axi_case c;
    lvec_out o;
    long double p, e, Rp, Ra;
    lvec_time_t P_ms;
    int k;
    (void)unused;
    axi_setup(&c, 2.0e-5, 0.9);
    p = (long double)c.cfg.p;
    e = (long double)c.cfg.e;
    Rp = p / (1.0L + e);
    Ra = p / (1.0L - e);
    P_ms = (lvec_time_t)(c.cfg.period_ns / 1000000u);
    assert_int_equal(lvec_predict(&c.st, c.cfg.t_peri, &o), LVEC_OK);
    assert_true(o.nu_frac == LVEC_R(0.0) && o.rev == 0);
    assert_true(fabsl((long double)o.R - Rp) <= 2.0L * (long double)LVEC_EPS * Rp);
    for (k = 20; k <= 24; k++) {
        /* the aphelia around t0 (within 1 ms of the exact time: M = pi +- 3e-10) */
        const lvec_time_t t = c.cfg.t_peri + (lvec_time_t)(((uint64_t)(2 * k + 1) * c.cfg.period_ns / 2u +
                                                            500000u) / 1000000u);
        assert_int_equal(lvec_predict(&c.st, t, &o), LVEC_OK);
        assert_true(fabsl((long double)o.R - Ra) <= R_bar(3.141592653589793238L, e) * Ra);
        assert_true(o.rev == k || o.rev == k + 1); /* the aphelion between perihelia k and k + 1 */
    }
    /* a circle */
    axi_setup(&c, 2.0e-5, 0.0);
    for (k = 0; k < 100; k++) {
        assert_int_equal(lvec_predict(&c.st, c.t0 + (lvec_time_t)k * (P_ms / 7 + 13), &o), LVEC_OK);
        assert_true(o.R == c.cfg.p);
    }
}

/* ---- bad input: each gets its status, the state is left as it was -------- */
static void test_bad_input(void **unused)
{
    axi_case c;
    lvec_state before, s;
    lvec_cfg bad;
    lvec_out o;
    lvec_sun_chk chk;
    lvec_real w[3], q[4], L[3] = {LVEC_R(1.0), LVEC_R(2.0), LVEC_R(3.0)}, sun[3];
    const lvec_real nan = (lvec_real)NAN, inf = (lvec_real)INFINITY;
    (void)unused;
    axi_setup(&c, 2.3e-5, 0.0167);
    to_real(c.w, w, 3);
    to_real(c.q, q, 4);
    s = c.st;
    before = s;
#define UNCHANGED() assert_memory_equal(&s, &before, sizeof s)
#define BADCFG(field, val, code)                                                    \
    do {                                                                            \
        bad = c.cfg;                                                                \
        bad.field = (val);                                                          \
        assert_int_equal(lvec_init_omega(&s, &bad, w, q, c.t0), (code));           \
        assert_int_equal(lvec_init_lt(&s, &bad, L, LVEC_R(1e-2), LVEC_R(0.5), c.t0), (code)); \
        UNCHANGED();                                                                \
    } while (0)
    assert_int_equal(lvec_init_omega(NULL, &c.cfg, w, q, 0), LVEC_E_NULL);
    assert_int_equal(lvec_init_omega(&s, NULL, w, q, 0), LVEC_E_NULL);
    assert_int_equal(lvec_init_omega(&s, &c.cfg, NULL, q, 0), LVEC_E_NULL);
    assert_int_equal(lvec_init_omega(&s, &c.cfg, w, NULL, 0), LVEC_E_NULL);
    assert_int_equal(lvec_init_lt(&s, &c.cfg, NULL, LVEC_R(1.0), LVEC_R(0.5), 0), LVEC_E_NULL);
    assert_int_equal(lvec_predict(NULL, 0, &o), LVEC_E_NULL);
    assert_int_equal(lvec_predict(&s, 0, NULL), LVEC_E_NULL);
    assert_int_equal(lvec_cfg_defaults(NULL), LVEC_E_NULL);
    UNCHANGED();
    BADCFG(inertia_B[1], nan, LVEC_E_NONFINITE);
    BADCFG(a0, inf, LVEC_E_NONFINITE);
    BADCFG(mu, -inf, LVEC_E_NONFINITE);
    BADCFG(inertia_B[0], LVEC_R(0.0), LVEC_E_INERTIA);
    BADCFG(inertia_B[2], LVEC_R(-5.0), LVEC_E_INERTIA);
    BADCFG(inertia_B[2], LVEC_R(3001.0), LVEC_E_TRIANGLE);
    BADCFG(e, LVEC_R(-0.01), LVEC_E_ECC);
    BADCFG(e, LVEC_R(1.0), LVEC_E_ECC);
    BADCFG(p, LVEC_R(0.0), LVEC_E_P);
    BADCFG(mu, LVEC_R(-1.0), LVEC_E_MU);
    BADCFG(r0, LVEC_R(0.0), LVEC_E_R0);
    BADCFG(a1, nan, LVEC_E_NONFINITE);
    bad = c.cfg;
    bad.a1 = LVEC_R(1.0e30); /* |kappa1| > 1000 */
    assert_int_equal(lvec_init_omega(&s, &bad, w, q, c.t0), LVEC_E_RANGE);
    UNCHANGED();
    BADCFG(sep_tol, LVEC_R(-1.0), LVEC_E_TOL);
    BADCFG(sun_unit_tol, LVEC_R(0.7), LVEC_E_TOL);
    /* omega, q, L, T */
    w[1] = nan;
    assert_int_equal(lvec_init_omega(&s, &c.cfg, w, q, 0), LVEC_E_NONFINITE);
    w[0] = w[1] = w[2] = LVEC_R(0.0);
    assert_int_equal(lvec_init_omega(&s, &c.cfg, w, q, 0), LVEC_E_L_ZERO);
    to_real(c.w, w, 3);
    q[0] = q[1] = q[2] = q[3] = LVEC_R(0.0);
    assert_int_equal(lvec_init_omega(&s, &c.cfg, w, q, 0), LVEC_E_QUAT);
    q[0] = LVEC_R(2.0);
    assert_int_equal(lvec_init_omega(&s, &c.cfg, w, q, 0), LVEC_E_QUAT);
    to_real(c.q, q, 4);
    L[0] = L[1] = L[2] = LVEC_R(0.0);
    assert_int_equal(lvec_init_lt(&s, &c.cfg, L, LVEC_R(1.0), LVEC_R(0.5), 0), LVEC_E_L_ZERO);
    L[0] = LVEC_R(600.0); /* |L| = 600: T in [600^2/4000, 600^2/3000] = [90, 120] */
    assert_int_equal(lvec_init_lt(&s, &c.cfg, L, LVEC_R(89.0), LVEC_R(0.5), 0), LVEC_E_ENERGY);
    assert_int_equal(lvec_init_lt(&s, &c.cfg, L, LVEC_R(121.0), LVEC_R(0.5), 0), LVEC_E_ENERGY);
    assert_int_equal(lvec_init_lt(&s, &c.cfg, L, LVEC_R(-1.0), LVEC_R(0.5), 0), LVEC_E_ENERGY);
    assert_int_equal(lvec_init_lt(&s, &c.cfg, L, LVEC_R(100.0), LVEC_R(1.5), 0), LVEC_E_COS_LK);
    assert_int_equal(lvec_init_lt(&s, &c.cfg, L, LVEC_R(100.0), nan, 0), LVEC_E_NONFINITE);
    UNCHANGED();
    /* time arithmetic */
    assert_int_equal(lvec_predict(&s, INT64_MAX, &o), LVEC_E_TIME);
    assert_int_equal(lvec_predict(&s, INT64_MIN, &o), LVEC_E_TIME);
    assert_int_equal(lvec_reanchor_epoch(&s, INT64_MAX), LVEC_E_TIME);
    UNCHANGED();
    /* sun vectors */
    sun[0] = sun[1] = sun[2] = LVEC_R(0.0);
    assert_int_equal(lvec_predict_sun(&s, sun, 0, &o), LVEC_E_SUN);
    sun[0] = LVEC_R(0.6); sun[2] = LVEC_R(0.6);
    assert_int_equal(lvec_predict_sun(&s, sun, 0, &o), LVEC_E_SUN);
    sun[0] = LVEC_R(0.0); sun[1] = LVEC_R(1.0); sun[2] = LVEC_R(0.0);
    assert_int_equal(lvec_predict_sun(&s, sun, 0, &o), LVEC_E_SUN);
    sun[1] = nan;
    assert_int_equal(lvec_sun_check(&s, sun, 0, &chk), LVEC_E_NONFINITE);
    assert_int_equal(lvec_predict_sun(&s, NULL, 0, &o), LVEC_E_NULL);
    /* re-anchor to bad L */
    L[0] = L[1] = L[2] = LVEC_R(0.0);
    assert_int_equal(lvec_reanchor_l(&s, L, 0), LVEC_E_L_ZERO);
    L[0] = inf;
    assert_int_equal(lvec_reanchor_l(&s, L, 0), LVEC_E_NONFINITE);
    assert_int_equal(lvec_reanchor_l(&s, NULL, 0), LVEC_E_NULL);
    UNCHANGED();
    /* a state never initialised, or of the other precision */
    memset(&s, 0, sizeof s);
    assert_int_equal(lvec_predict(&s, 0, &o), LVEC_E_STATE);
    s = before;
    s.opaque[0] ^= (32u ^ 64u); /* the precision in the core's identity word (little-endian) */
    assert_int_equal(lvec_predict(&s, 0, &o), LVEC_E_STATE);
    assert_string_equal(lvec_status_name(LVEC_E_TIME), "LVEC_E_TIME");
    assert_string_equal(lvec_status_name((lvec_status)999), "LVEC_E_UNKNOWN");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_axisymmetric_F), cmocka_unit_test(test_closed_vs_rk),
        cmocka_unit_test(test_first_integral), cmocka_unit_test(test_F_zero_fixed),
        cmocka_unit_test(test_relabel),        cmocka_unit_test(test_sun_path),
        cmocka_unit_test(test_init_paths),     cmocka_unit_test(test_reanchor),
        cmocka_unit_test(test_anomaly_truth),  cmocka_unit_test(test_R_apsides),
        cmocka_unit_test(test_bad_input),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
