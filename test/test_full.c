/*
 * test_full.c - the host full-dynamics reference (sim_host/dop853, full_model,
 * full_run, euler_poinsot) against independent truth: known ODE solutions,
 * tabulated elliptic-function values (mpmath, 20 digits), conservation laws,
 * the analytic Euler-Poinsot solution, Kepler's equation inverted by hand, and
 * the averaged closed form for an axisymmetric spinning body under a0 torque
 * derived here from the turning-frame equation dl/dnu = (kappa0 e_r - n) x l.
 * Double precision only (built in both variants, independent of lvec_real).
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "dop853.h"
#include "euler_poinsot.h"
#include "full_model.h"
#include "full_run.h"

#define PI 3.14159265358979323846

/* Print a measured figure and check it against its bound. */
static void check_le(const char *what, double value, double bound)
{
    printf("    measured %-52s %.3e (bound %.1e)\n", what, value, bound);
    assert_true(value <= bound);
}

static double norm3(const double v[3]) { return sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }
static double dist3(const double a[3], const double b[3])
{
    const double d[3] = {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
    return norm3(d);
}
static double dot3(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
static void cross3(const double a[3], const double b[3], double r[3])
{
    r[0] = a[1] * b[2] - a[2] * b[1];
    r[1] = a[2] * b[0] - a[0] * b[2];
    r[2] = a[0] * b[1] - a[1] * b[0];
}

/* ---- DOP853 ------------------------------------------------------------------ */

/* y' = 1 + y^2, y(0) = 0: y = tan t (nonlinear, so every order condition is exercised). */
static void rhs_tan(double t, const double *y, double *dy, void *ctx)
{
    (void)t;
    (void)ctx;
    dy[0] = 1.0 + y[0] * y[0];
}

/* y' = -2 t y^2 (non-autonomous), y(0) = 1: y = 1/(1 + t^2); second component y' = cos t. */
static void rhs_nonaut(double t, const double *y, double *dy, void *ctx)
{
    (void)ctx;
    dy[0] = -2.0 * t * y[0] * y[0];
    dy[1] = cos(t);
}

static void test_dop853_order(void **state)
{
    (void)state;
    double e[3];
    for (int j = 0; j < 3; j++) {
        double y = 0.0;
        assert_int_equal(dop853_fixed(rhs_tan, NULL, 1, 0.0, &y, 1.2, 12L << j), DOP853_OK);
        e[j] = fabs(y - tan(1.2));
    }
    double p1 = log2(e[0] / e[1]), p2 = log2(e[1] / e[2]);
    printf("    measured fixed-step errors tan: %.3e %.3e %.3e, order %.2f %.2f\n", e[0], e[1], e[2], p1, p2);
    assert_true(p1 > 7.5 && p1 < 8.7);
    assert_true(p2 > 7.5 && p2 < 8.7);

    for (int j = 0; j < 3; j++) {
        double y[2] = {1.0, 0.0};
        assert_int_equal(dop853_fixed(rhs_nonaut, NULL, 2, 0.0, y, 3.0, 10L << j), DOP853_OK);
        e[j] = fmax(fabs(y[0] - 0.1), fabs(y[1] - sin(3.0)));
    }
    p1 = log2(e[0] / e[1]);
    p2 = log2(e[1] / e[2]);
    printf("    measured fixed-step errors 1/(1+t^2): %.3e %.3e %.3e, order %.2f %.2f\n", e[0], e[1], e[2], p1, p2);
    assert_true(p1 > 7.5 && p1 < 8.7);
    assert_true(p2 > 7.5 && p2 < 8.7);
}

typedef struct {
    long calls;
    double t_seen[8];
    double y_seen[8];
} out_log;

static int log_out(double t, const double *y, void *ctx)
{
    out_log *o = (out_log *)ctx;
    if (o->calls < 8) {
        o->t_seen[o->calls] = t;
        o->y_seen[o->calls] = y[0];
    }
    o->calls++;
    return 0;
}

/* rhs_tan through a context that is also the output log */
static void rhs_tan_ctx(double t, const double *y, double *dy, void *ctx)
{
    rhs_tan(t, y, dy, ctx);
}

static void test_dop853_adaptive(void **state)
{
    (void)state;
    const double grid_t[5] = {0.0, 0.25, 0.5, 1.0, 1.5};
    double prev = 1.0;
    for (int j = 0; j < 3; j++) {
        double tol = pow(10.0, -8.0 - 2.0 * j), y = 0.0, err = 0.0;
        out_log lg;
        memset(&lg, 0, sizeof lg);
        dop853_opts o = dop853_default_opts();
        o.rtol = tol;
        o.atol = tol;
        dop853_grid g = {grid_t, 0.0, 0.0, 5};
        dop853_stats st;
        assert_int_equal(dop853_run(rhs_tan_ctx, &lg, 1, 0.0, &y, &g, &o, log_out, &st), DOP853_OK);
        assert_int_equal(lg.calls, 5);
        for (int k = 0; k < 5; k++) {
            assert_true(lg.t_seen[k] == grid_t[k]); /* lands exactly on the grid */
            err = fmax(err, fabs(lg.y_seen[k] - tan(grid_t[k])) / (1.0 + tan(grid_t[k])));
        }
        printf("    measured adaptive tol %.0e: rel error %.2e, %ld steps, %ld rejected\n", tol, err,
               st.n_accept, st.n_reject);
        assert_true(err <= 100.0 * tol);
        assert_true(err < prev);
        prev = err;
    }
}

static void test_dop853_limits(void **state)
{
    (void)state;
    double y = 0.0;
    dop853_opts o = dop853_default_opts();
    o.max_steps = 5;
    dop853_grid g = {NULL, 1.5, 0.0, 1};
    assert_int_equal(dop853_run(rhs_tan, NULL, 1, 0.0, &y, &g, &o, NULL, NULL), DOP853_E_STEPS);
    o = dop853_default_opts();
    y = 0.0;
    dop853_grid bad = {NULL, -1.0, 0.0, 1}; /* output before t0 */
    assert_int_equal(dop853_run(rhs_tan, NULL, 1, 0.0, &y, &bad, &o, NULL, NULL), DOP853_E_ARG);
    dop853_grid g2 = {NULL, 0.0, 1.0, 3}; /* tan blows up at pi/2 < 2 */
    assert_int_not_equal(dop853_run(rhs_tan, NULL, 1, 0.0, &y, &g2, &o, NULL, NULL), DOP853_OK);
    assert_int_equal(dop853_run(rhs_tan, NULL, 17, 0.0, &y, &g, &o, NULL, NULL), DOP853_E_ARG);
    o.rtol = 0.0;
    assert_int_equal(dop853_run(rhs_tan, NULL, 1, 0.0, &y, &g, &o, NULL, NULL), DOP853_E_ARG);
}

/* ---- elliptic functions -------------------------------------------------------- */

static void test_jacobi_values(void **state)
{
    (void)state;
    /* u, m, sn, cn, dn from mpmath.ellipfun at 30 digits */
    static const double tab[][5] = {
        {0.3, 0.1, 0.29509812430436883313, 0.95546695234950082526, 0.99563633406139027243},
        {1.7, 0.5, 0.99404770074086052889, 0.10894571424250056254, 0.71129078746030747039},
        {2.9, 0.9, 0.99466078320636952955, -0.10319848037297620622, 0.33103615167555699726},
        {5.0, 0.99, 0.9855728082896610148, -0.16925200016552565537, 0.19585652188382901571},
        {-3.3, 0.7, -0.7098828613801290812, -0.70431975914264995114, 0.80451626843907409576},
        {40.0, 0.3, -0.88065369794056439944, 0.47376055587565450977, 0.87597643763464480316},
    };
    double worst = 0.0, ident = 0.0;
    for (size_t i = 0; i < sizeof tab / sizeof tab[0]; i++) {
        double sn, cn, dn;
        ep_jacobi(tab[i][0], tab[i][1], &sn, &cn, &dn);
        worst = fmax(worst, fmax(fabs(sn - tab[i][2]), fmax(fabs(cn - tab[i][3]), fabs(dn - tab[i][4]))));
    }
    check_le("sn/cn/dn vs mpmath, |error|", worst, 2e-15);
    for (int i = 0; i < 200; i++) {
        double m = 0.995 * i / 199.0, u = -7.0 + 0.07 * i, sn, cn, dn;
        ep_jacobi(u, m, &sn, &cn, &dn);
        ident = fmax(ident, fmax(fabs(sn * sn + cn * cn - 1.0), fabs(dn * dn + m * sn * sn - 1.0)));
    }
    check_le("sn^2+cn^2-1, dn^2+m sn^2-1", ident, 1e-15);
    /* m = 0: circular functions; u = K: sn = 1, cn = 0, dn = sqrt(1-m) */
    double sn, cn, dn;
    ep_jacobi(0.8, 0.0, &sn, &cn, &dn);
    assert_true(fabs(sn - sin(0.8)) < 1e-16 && fabs(cn - cos(0.8)) < 1e-16 && dn == 1.0);
    ep_jacobi(ep_ellip_k(0.6), 0.6, &sn, &cn, &dn);
    assert_true(fabs(sn - 1.0) < 1e-15 && fabs(cn) < 1e-15 && fabs(dn - sqrt(0.4)) < 1e-15);

    static const double ktab[][2] = {{0.0, 1.5707963267948966192}, {0.3, 1.7138894481787910555},
                                     {0.9, 2.5780921133481732927}, {0.999, 4.841132560550296587}};
    static const double ftab[][3] = {{0.7, 0.4, 0.72250536386696848378},
                                     {2.5, 0.8, 3.8351756768915441093},
                                     {-4.0, 0.2, -4.1968994241992473202}};
    worst = 0.0;
    for (int i = 0; i < 4; i++) worst = fmax(worst, fabs(ep_ellip_k(ktab[i][0]) - ktab[i][1]) / ktab[i][1]);
    for (int i = 0; i < 3; i++)
        worst = fmax(worst, fabs(ep_ellip_f(ftab[i][0], ftab[i][1]) - ftab[i][2]) / fabs(ftab[i][2]));
    check_le("K(m), F(phi|m) vs mpmath, rel error", worst, 4e-16);
}

/* ---- model pieces ----------------------------------------------------------------- */

static scenario_t base_scenario(void)
{
    scenario_t sc;
    memset(&sc, 0, sizeof sc);
    sc.inertia_B[0] = 3.0;
    sc.inertia_B[1] = 2.0;
    sc.inertia_B[2] = 1.0;
    sc.omega_B[2] = 1.0;
    sc.q_BO[0] = 1.0;
    sc.r0 = 1.0;
    sc.mu = 1.0;
    sc.p = 1.0;
    sc.dt = 1.0;
    sc.t_end = 1.0;
    return sc;
}

static void test_torque_direction(void **state)
{
    (void)state;
    scenario_t sc = base_scenario();
    sc.a0 = 0.7;
    sc.a1 = -0.4;
    sc.e = 0.3;
    sc.r0 = 0.9;
    full_model_t m;
    full_model_init(&m, &sc, 1.0);
    /* arbitrary attitude: 1.1 rad about (1, 2, -0.5)/|.| */
    double ax[3] = {1.0, 2.0, -0.5}, an = norm3(ax);
    double y[FULL_N] = {0.2, -0.1, 0.9, cos(0.55), sin(0.55) * ax[0] / an, sin(0.55) * ax[1] / an,
                        sin(0.55) * ax[2] / an, 2.2};
    double M_B[3], M_O[3], k_O[3];
    const double z_B[3] = {0.0, 0.0, 1.0};
    full_model_torque_B(&m, y, M_B);
    full_quat_rotate(y + 3, M_B, M_O);
    full_quat_rotate(y + 3, z_B, k_O);
    /* in OXYZ directly: M = (a0 + a1 e_r.k) (r0/R)^2 e_r x k */
    const double e_O[3] = {sin(y[7]), 0.0, cos(y[7])};
    double R = sc.p / (1.0 + sc.e * cos(y[7])), c[3];
    cross3(e_O, k_O, c);
    double s = (sc.a0 + sc.a1 * dot3(e_O, k_O)) * (sc.r0 / R) * (sc.r0 / R), want[3] = {s * c[0], s * c[1], s * c[2]};
    check_le("torque body vs OXYZ formula", dist3(M_O, want), 1e-15);
    /* a quaternion rotating body z onto X (90 deg about Y): at nu = 0 the torque is a0 Z x X = a0 Y */
    double y2[FULL_N] = {0, 0, 1, sqrt(0.5), 0, sqrt(0.5), 0, 0.0};
    full_model_torque_B(&m, y2, M_B);
    full_quat_rotate(y2 + 3, M_B, M_O);
    double rr = sc.r0 * (1.0 + sc.e) / sc.p;
    const double wantY[3] = {0.0, sc.a0 * rr * rr, 0.0};
    check_le("torque, k = X, e_r = Z", dist3(M_O, wantY), 1e-15);
}

static void test_kepler(void **state)
{
    (void)state;
    /* circular: nu = n (t - t_peri) */
    double n = sqrt(2.0 / 8.0);
    assert_true(fabs(full_kepler_nu(2.0, 2.0, 0.0, 100.0) - n * 100.0) < 1e-12);
    /* eccentric: invert by hand, nu -> E -> M -> t, and back */
    double worst = 0.0;
    const double mu = 1.32712440018e20, p = 1.2e11;
    for (int ie = 0; ie < 3; ie++) {
        double e = (double[3]){0.1, 0.6, 0.95}[ie];
        /* mean motion in long double, so the test's own rounding stays below the allowance */
        long double a = (long double)p / ((1.0L - (long double)e) * (1.0L + (long double)e));
        long double nn = sqrtl((long double)mu / (a * a * a));
        for (int k = -20; k <= 20; k++) {
            double nu = 0.157 * k; /* within (-pi, pi) */
            double E = 2.0 * atan(sqrt((1.0 - e) / (1.0 + e)) * tan(0.5 * nu));
            double M = E - e * sin(E);
            for (int rev = -2; rev <= 3; rev += 5) {
                double t = (double)(((long double)M + 2.0L * (long double)PI * rev) / nn);
                double got = full_kepler_nu(mu, p, e, t);
                /* allowed: 1e-14 rad of mean anomaly (the rounding of t is ~|M| ulp), mapped
                 * through dnu/dM = (1 + e cos nu)^2 / (1 - e^2)^1.5, plus 4 ulp of the result */
                double g = 1.0 + e * cos(nu), dnudM = g * g / pow(1.0 - e * e, 1.5);
                double want = nu + 2.0 * PI * rev;
                double allow = 1e-14 * dnudM + 4.0 * DBL_EPSILON * fabs(want);
                worst = fmax(worst, fabs(got - want) / allow);
            }
        }
    }
    check_le("Kepler round trip, error / allowance, e = 0.1..0.95", worst, 1.0);
}

/* ---- torque-free motion --------------------------------------------------------- */

typedef struct {
    full_model_t m;
    ep_solution_t ep;
    double t0;
    double worst;   /* max |L_B - L_B,EP| / |L| */
} ep_cmp;

static int cmp_out(double t, const double *y, void *ctx)
{
    ep_cmp *c = (ep_cmp *)ctx;
    double L_ep[3];
    const double L[3] = {c->m.l_scale * y[0], c->m.l_scale * y[1], c->m.l_scale * y[2]};
    ep_eval(&c->ep, t - c->t0, L_ep);
    c->worst = fmax(c->worst, dist3(L, L_ep) / c->m.l_scale);
    return 0;
}

static void cmp_rhs(double t, const double *y, double *dy, void *ctx)
{
    full_model_rhs(t, y, dy, &((ep_cmp *)ctx)->m);
}

static void cmp_proj(double t, double *y, void *ctx)
{
    full_model_project(t, y, ctx);
}

/* Set up a torque-free body and its analytic solution; returns |omega| [rad/s]. */
static double setup_free(ep_cmp *c, const double I[3], const double w[3], double y[FULL_N])
{
    scenario_t sc = base_scenario();
    double L_B[3];
    for (int i = 0; i < 3; i++) {
        sc.inertia_B[i] = I[i];
        sc.omega_B[i] = w[i];
        L_B[i] = I[i] * w[i];
    }
    sc.q_BO[0] = 0.9;
    sc.q_BO[1] = 0.3;
    sc.q_BO[2] = -0.2;
    sc.q_BO[3] = 0.25;
    full_model_init(&c->m, &sc, norm3(L_B));
    full_model_state(&c->m, w, sc.q_BO, 0.0, y);
    assert_int_equal(ep_init(&c->ep, I, L_B), 0);
    c->t0 = 0.0;
    c->worst = 0.0;
    return norm3(w);
}

/* 1e4 spin periods; under AddressSanitizer (a memory check, ~4x slower) 1e3. */
#if defined(__SANITIZE_ADDRESS__)
#define FREE_PERIODS 1e3
#else
#define FREE_PERIODS 1e4
#endif

static void test_torque_free_conservation(void **state)
{
    (void)state;
    /* D < I_mid (about I_min = body z) and D > I_mid (about I_max = body x) */
    static const double I[3] = {3.0, 2.0, 1.0};
    static const double W[2][3] = {{0.3, 0.05, 1.0}, {0.5, 0.3, 0.2}};
    static const int regime[2] = {EP_ABOUT_IMIN, EP_ABOUT_IMAX};
    for (int r = 0; r < 2; r++) {
        ep_cmp c;
        double y[FULL_N], L0[3], L1[3];
        double wn = setup_free(&c, I, W[r], y);
        assert_int_equal(c.ep.regime, regime[r]);
        double P = 2.0 * PI / wn, T0 = full_model_energy(&c.m, y);
        full_model_L_O(&c.m, y, L0);
        dop853_opts o = dop853_default_opts();
        o.rtol = 1e-14;
        o.atol = 1e-14;
        o.hmax = P / 100.0; /* near the roundoff floor: the truncation drift is then ~1e-13 */
        o.proj = cmp_proj;
        dop853_grid g = {NULL, FREE_PERIODS * P, 0.0, 1};
        dop853_stats st;
        assert_int_equal(dop853_run(cmp_rhs, &c, FULL_N, 0.0, y, &g, &o, cmp_out, &st), DOP853_OK);
        full_model_L_O(&c.m, y, L1);
        double dT = fabs(full_model_energy(&c.m, y) - T0) / T0, dL = dist3(L1, L0) / norm3(L0);
        printf("    regime %d, %.0f periods: %ld steps, |dL_O|/|L| %.2e, |dT|/T %.2e, |L_B - EP|/|L| %.2e\n",
               regime[r], FREE_PERIODS, st.n_accept, dL, dT, c.worst);
        check_le("L_O drift over the run", dL, 1e-12);
        check_le("T drift over the run", dT, 1e-12);
        check_le("L_B vs Euler-Poinsot at the end", c.worst, 1e-8);
    }
}

static void test_euler_poinsot_agreement(void **state)
{
    (void)state;
    /* moments in several orders (even and odd sorting permutations), both regimes */
    static const double I[4][3] = {{3.0, 2.0, 1.0}, {1.0, 2.5, 4.0}, {2.0, 5.0, 1.5}, {7.0, 3.0, 5.0}};
    static const double W[3][3] = {{0.3, 0.05, 1.0}, {0.5, 0.3, 0.2}, {-0.4, 0.6, -0.35}};
    int seen[4] = {0, 0, 0, 0};
    double worst = 0.0, worst1 = 0.0;
    for (int i = 0; i < 4; i++)
        for (int w = 0; w < 3; w++) {
            ep_cmp c;
            double y[FULL_N];
            double wn = setup_free(&c, I[i], W[w], y);
            seen[c.ep.regime]++;
            double P = 2.0 * PI / wn;
            /* one period at the tightest tolerance: checks the analytic solution itself */
            double y1[FULL_N];
            memcpy(y1, y, sizeof y1);
            dop853_opts o1 = dop853_default_opts();
            o1.rtol = 1e-14;
            o1.atol = 1e-14;
            o1.hmax = P / 100.0;
            o1.proj = cmp_proj;
            dop853_grid g1 = {NULL, 0.0, P / 20.0, 21};
            assert_int_equal(dop853_run(cmp_rhs, &c, FULL_N, 0.0, y1, &g1, &o1, cmp_out, NULL), DOP853_OK);
            worst1 = fmax(worst1, c.worst);
            c.worst = 0.0;
            dop853_opts o = dop853_default_opts();
            o.rtol = 1e-13;
            o.atol = 1e-13;
            o.proj = cmp_proj;
            dop853_grid g = {NULL, 0.0, P / 7.0, 7 * 200 + 1}; /* 200 periods */
            assert_int_equal(dop853_run(cmp_rhs, &c, FULL_N, 0.0, y, &g, &o, cmp_out, NULL), DOP853_OK);
            printf("    body %d rate %d: regime %d, m = %.3f, max |L_B - EP|/|L| %.2e\n", i, w, c.ep.regime,
                   c.ep.m, c.worst);
            worst = fmax(worst, c.worst);
        }
    assert_true(seen[EP_ABOUT_IMIN] >= 3 && seen[EP_ABOUT_IMAX] >= 3);
    check_le("L_B vs Euler-Poinsot, 12 bodies x 1 period (rtol 1e-14)", worst1, 2e-14);
    check_le("L_B vs Euler-Poinsot, 12 bodies x 200 periods (rtol 1e-13)", worst, 3e-9);
}

/* ---- averaged closed form with torque ------------------------------------------------ */

typedef struct {
    double kappa0;
    double c0[3];   /* l at nu = 0 in the turning basis (tau, n, e_r) */
    double worst;   /* max angle [rad] between full and averaged l */
    long rows;
    double nu_err;  /* max |nu_row - nu_Kepler| */
    const scenario_t *sc;
} avg_cmp;

/* Averaged prediction for a0 torque, F = 1: in the turning basis the components of l
 * rotate rigidly about Omega = (0, -1, kappa0) at rate |Omega| per radian of nu. */
static void averaged_l(const avg_cmp *a, double nu, double l_O[3])
{
    const double W[3] = {0.0, -1.0, a->kappa0};
    double w = norm3(W), u[3] = {W[0] / w, W[1] / w, W[2] / w}, ang = w * nu;
    double ux[3], c[3];
    cross3(u, a->c0, ux);
    double ud = dot3(u, a->c0), cs = cos(ang), sn = sin(ang);
    for (int i = 0; i < 3; i++) c[i] = a->c0[i] * cs + ux[i] * sn + u[i] * ud * (1.0 - cs); /* Rodrigues */
    const double tau[3] = {cos(nu), 0.0, -sin(nu)}, er[3] = {sin(nu), 0.0, cos(nu)};
    for (int i = 0; i < 3; i++) l_O[i] = c[0] * tau[i] + c[2] * er[i];
    l_O[1] += c[1];
}

static void avg_row(double t, double nu, const double l_O[3], void *ctx)
{
    avg_cmp *a = (avg_cmp *)ctx;
    double l_avg[3], x[3];
    averaged_l(a, nu, l_avg);
    cross3(l_avg, l_O, x);
    a->worst = fmax(a->worst, atan2(norm3(x), dot3(l_avg, l_O)));
    a->nu_err = fmax(a->nu_err, fabs(nu - full_kepler_nu(a->sc->mu, a->sc->p, a->sc->e, t - a->sc->t_peri)));
    assert_true(fabs(norm3(l_O) - 1.0) < 1e-14);
    a->rows++;
}

/* Axisymmetric body (Ix = Iy = 2, Iz = 1) spinning about z at 1 rad/s, l0 generic,
 * a0 torque only, orbit rate n = eps (mean motion), kappa0 = 0.6 fixed, one orbit. */
static double run_avg_case(double eps, double e, double *nu_err)
{
    scenario_t sc = base_scenario();
    const double rho = 1.0, sig = 0.4;
    const double l0[3] = {sin(rho) * sin(sig), cos(rho), sin(rho) * cos(sig)};
    sc.inertia_B[0] = 2.0;
    sc.inertia_B[1] = 2.0;
    sc.inertia_B[2] = 1.0;
    sc.omega_B[0] = 0.0;
    sc.omega_B[1] = 0.0;
    sc.omega_B[2] = 1.0;
    /* q_BO: rotate body z onto l0, about z x l0 */
    double ang = acos(l0[2]), ax = -l0[1], ay = l0[0], an = sqrt(ax * ax + ay * ay);
    sc.q_BO[0] = cos(0.5 * ang);
    sc.q_BO[1] = sin(0.5 * ang) * ax / an;
    sc.q_BO[2] = sin(0.5 * ang) * ay / an;
    sc.q_BO[3] = 0.0;
    sc.e = e;
    sc.p = 1.0;
    sc.r0 = 1.0;
    sc.mu = eps * eps * pow(sc.p, 3.0) / pow(1.0 - e * e, 3.0); /* mean motion = eps */
    const double kappa0 = 0.6, L = 1.0;
    sc.a0 = kappa0 * L * sqrt(sc.mu * sc.p) / (sc.r0 * sc.r0);
    sc.a1 = 0.0;
    sc.t_peri = 0.0;
    sc.t_start = 0.0;
    sc.t_end = 2.0 * PI / eps;
    sc.dt = sc.t_end / 64.0;

    avg_cmp a;
    memset(&a, 0, sizeof a);
    a.kappa0 = kappa0;
    a.sc = &sc;
    const double tau0[3] = {1.0, 0.0, 0.0}, n[3] = {0.0, 1.0, 0.0}, er0[3] = {0.0, 0.0, 1.0};
    a.c0[0] = dot3(l0, tau0);
    a.c0[1] = dot3(l0, n);
    a.c0[2] = dot3(l0, er0);
    char err[160] = "";
    int rc = full_run(&sc, 1e-11, avg_row, &a, err, sizeof err);
    if (rc != 0) printf("    full_run: %s\n", err);
    assert_int_equal(rc, 0);
    assert_int_equal(a.rows, 65);
    *nu_err = a.nu_err;
    printf("    eps_torque %.2e eps_orbit %.2e e %.1f: max angle full vs averaged %.3e rad\n",
           full_eps_torque(&sc, 0.0), full_eps_orbit(&sc, 0.0), e, a.worst);
    return a.worst;
}

static void test_averaged_axisymmetric(void **state)
{
    (void)state;
    for (int ie = 0; ie < 2; ie++) {
        double e = ie == 0 ? 0.0 : 0.4, err[3], nu_err = 0.0, nu_e;
        for (int j = 0; j < 3; j++) {
            err[j] = run_avg_case(2e-3 / (double)(1 << j), e, &nu_e);
            nu_err = fmax(nu_err, nu_e);
        }
        double r1 = err[0] / err[1], r2 = err[1] / err[2];
        printf("    measured error ratio per halving of eps (e = %.1f): %.3f %.3f\n", e, r1, r2);
        assert_true(err[0] < 2e-2);          /* O(eps) with eps = 2e-3 */
        assert_true(r1 > 1.7 && r1 < 2.3);   /* halving eps halves the error */
        assert_true(r2 > 1.7 && r2 < 2.3);
        check_le("integrated nu vs Kepler solve [rad]", nu_err, 1e-8);
    }
}

/* ---- full_run interface ------------------------------------------------------------------ */

static void count_row(double t, double nu, const double l_O[3], void *ctx)
{
    (void)t;
    (void)nu;
    (void)l_O;
    (*(long *)ctx)++;
}

static void test_full_run_api(void **state)
{
    (void)state;
    scenario_t sc = base_scenario();
    sc.omega_B[0] = 0.1;
    sc.t_start = 10.0;
    sc.t_end = 20.0;
    sc.dt = 2.5;
    sc.a0 = 1e-3;
    sc.a1 = 2e-4;
    sc.mu = 1e-6;
    long rows = 0;
    char err[160];
    assert_int_equal(full_run_rows(&sc), 5);
    assert_int_equal(full_run(&sc, 1e-10, count_row, &rows, err, sizeof err), 0);
    assert_int_equal(rows, 5);
    sc.t_end = 19.999; /* last point 17.5 */
    assert_int_equal(full_run_rows(&sc), 4);

    /* eps helpers: circular orbit, n = 1e-3, |L| = sqrt(0.3^2 + 1), I_max = 3 */
    double L = sqrt(0.09 + 1.0);
    assert_true(fabs(full_eps_orbit(&sc, 12.0) - 1e-3 * 3.0 / L) < 1e-15);
    assert_true(fabs(full_eps_torque(&sc, 12.0) - 1.2e-3 * 3.0 / (L * L)) < 1e-15);

    scenario_t bad = sc;
    bad.e = 1.0;
    assert_int_equal(full_run(&bad, 1e-10, NULL, NULL, err, sizeof err), 2);
    assert_true(strncmp(err, "e:", 2) == 0);
    bad = sc;
    bad.dt = 0.0;
    assert_int_equal(full_run(&bad, 1e-10, NULL, NULL, err, sizeof err), 2);
    bad = sc;
    bad.inertia_B[1] = -1.0;
    assert_int_equal(full_run(&bad, 1e-10, NULL, NULL, err, sizeof err), 2);
    bad = sc;
    bad.omega_B[0] = bad.omega_B[1] = bad.omega_B[2] = 0.0;
    assert_int_equal(full_run(&bad, 1e-10, NULL, NULL, err, sizeof err), 2);
    assert_int_equal(full_run(&sc, 0.0, NULL, NULL, err, sizeof err), 2);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_dop853_order),
        cmocka_unit_test(test_dop853_adaptive),
        cmocka_unit_test(test_dop853_limits),
        cmocka_unit_test(test_jacobi_values),
        cmocka_unit_test(test_torque_direction),
        cmocka_unit_test(test_kepler),
        cmocka_unit_test(test_torque_free_conservation),
        cmocka_unit_test(test_euler_poinsot_agreement),
        cmocka_unit_test(test_averaged_axisymmetric),
        cmocka_unit_test(test_full_run_api),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
