/*
 * test_validity.c - the validity indicators, class and error bound of the
 * flight module (fsw/model/validity.c, docs/validity.md), through the public
 * API, against the study's independent double reference
 * (sim_host/validity_ref.c) and the full dynamics:
 *   1. the reference's <1/(1 + Q sn^2)> against a trapezoid rule over sn(u|m),
 *      and its omega_p against the line spectrum of the torque-free motion
 *      (sim_host/fastspec.c);
 *   2. the module against the reference on random bodies (principal body
 *      axes, k = body z, every ordering of the moments, a0 and a1, e up to
 *      0.9): every indicator, c0, c1, the class and the reasons (double: to
 *      1e-9 relative and the same class; float: to 1e-3 on 95 % of the
 *      bodies, the class on 95 %);
 *   3. k on body x or y is k = z of the permuted body; k off the principal
 *      axes is LVEC_DEGRADED with LVEC_VAL_R_DOMAIN and the trivial bound;
 *      the exact separatrix is LVEC_INVALID, and so is a spin in the plane of an
 *      equal pair that holds k (LVEC_VAL_R_SLOWNUT); a torque or an orbit fast against
 *      the spin is LVEC_INVALID with its reason; extreme inputs of the domain
 *      saturate without a floating-point trap (the -fpe variants);
 *   4. err_bound of every prediction (predict, predict_angles, predict_sun) is
 *      c0 + c1 |nu - nu_anchor|, grows with the horizon, is reset by a
 *      re-anchor and survives a checkpoint and restore bit for bit;
 *   5. coverage and recall on a fixed set: samples 0..SET_N-1 of the
 *      calibration distribution, seed 2 (sim_host/montecarlo.c), the flight
 *      module of this build's precision against the full dynamics. The bars
 *      on the large set are checked by `make montecarlo`; here: recall 100 %
 *      with at least 3 samples that must be flagged, coverage >= 95 % over at
 *      least 10 VALID samples.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "euler_poinsot.h"
#include "fastspec.h"
#include "lvec_test.h"
#include "montecarlo.h"
#include "validity_ref.h"

#if defined(__SANITIZE_ADDRESS__)
#define SET_N 18
#else
#define SET_N 36
#endif

static uint64_t rng = 0x9E3779B97F4A7C15ull;
static double urand(void)
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return (double)(rng >> 11) * 0x1p-53;
}

static void check_le(const char *what, double value, double bound)
{
    printf("    measured %-60s %.3e (bound %.1e)\n", what, value, bound);
    assert_true(value <= bound);
}

static double rel(double a, double b)
{
    double m = fmax(fabs(a), fabs(b));
    return m > 0.0 ? fabs(a - b) / m : 0.0;
}

/* ---- 1. the reference's own checks ------------------------------------------------------- */

static double mean_inv_quad(double Q, double m1)
{
    const int n = 4096;
    double m = 1.0 - m1, K = ep_ellip_k(m), s = 0.0;
    int i;
    for (i = 0; i < n; i++) {
        double sn;
        ep_jacobi(2.0 * K * (double)i / (double)n, m, &sn, NULL, NULL);
        s += 1.0 / (1.0 + Q * sn * sn);
    }
    return s / (double)n;
}

static void test_reference(void **state)
{
    static const double Qs[] = {0.0, 0.3, 3.0, 50.0}, m1s[] = {1.0, 0.5, 1e-2, 1e-5};
    static const double bodies[][6] = {{2, 1.6, 1, 0.03, 0.04, 0.3}, {1, 2, 3, 0.2, 0.1, 0.05}, {3, 2, 1, 0.05, 0.2, 0.1},
                                       {1.2, 2.5, 2.4, 0.1, 0.05, 0.08}, {1.5, 2.5, 2, 0.1, 0.1, 0.1}, {2, 2, 1, 0.1, 0.02, 0.2}};
    double worst = 0.0, wp = 0.0;
    int i, j, itmax = 0;
    (void)state;
    for (i = 0; i < 4; i++) {
        for (j = 0; j < 4; j++) {
            int it;
            double r = vr_mean_inv(Qs[i], m1s[j], &it), q = mean_inv_quad(Qs[i], m1s[j]);
            worst = fmax(worst, fabs(r - q));
            if (it > itmax) itmax = it;
        }
    }
    check_le("|vr_mean_inv - trapezoid| (16 pairs Q, 1 - k^2 >= 1e-5)", worst, 1e-12);
    check_le("vr_mean_inv iterations", (double)itmax, 10.0);
    for (i = 0; i < 6; i++) {
        fastspec_t s;
        vr_in vi;
        vr_out vo;
        double L2 = 0.0, T2 = 0.0;
        memset(&vi, 0, sizeof vi);
        for (j = 0; j < 3; j++) {
            vi.I[j] = bodies[i][j];
            L2 += bodies[i][j] * bodies[i][j] * bodies[i][3 + j] * bodies[i][3 + j];
            T2 += bodies[i][j] * bodies[i][3 + j] * bodies[i][3 + j];
        }
        vi.L = sqrt(L2);
        vi.D = L2 / T2;
        vi.t_nut = 100.0;
        vi.a0 = 1e-4;
        vi.r0 = vi.p = 1e7;
        vi.mu = 1e14;
        vi.u = 0x1p-53;
        assert_int_equal(fastspec(bodies[i], bodies[i] + 3, &s), 0);
        assert_int_equal(vr_eval(&vi, &vo), 0);
        wp = fmax(wp, fabs(vo.omega_p - s.omega_p) / s.omega_p);
    }
    check_le("relative |omega_p - spectral omega_p| (6 bodies)", wp, 1e-9);
}

/* ---- the module on one body ---------------------------------------------------------------- */

typedef struct {
    double I[3], w[3], k[3], a0, a1, e;
} vbody;

static lvec_status vinit(const vbody *b, lvec_state *st, lvec_cfg *cfg)
{
    const lvec_real q[4] = {LVEC_R(1.0), LVEC_R(0.0), LVEC_R(0.0), LVEC_R(0.0)};
    lvec_real w[3];
    int j;
    lvec_cfg_defaults(cfg);
    for (j = 0; j < 3; j++) {
        cfg->inertia_B[j] = (lvec_real)b->I[j];
        cfg->k_B[j] = (lvec_real)b->k[j];
        w[j] = (lvec_real)b->w[j];
    }
    cfg->a0 = (lvec_real)b->a0;
    cfg->a1 = (lvec_real)b->a1;
    cfg->r0 = LVEC_R(1.0e7);
    cfg->p = LVEC_R(1.0e7);
    cfg->mu = LVEC_R(4.0e9);
    cfg->e = (lvec_real)b->e;
    return lvec_init_omega(st, cfg, w, q, 0);
}

/* The reference's inputs from what the module reports (the moments as configured). */
static void vref(const lvec_cfg *cfg, const lvec_diagnostics *d, vr_out *vo)
{
    vr_in vi;
    int j;
    memset(&vi, 0, sizeof vi);
    for (j = 0; j < 3; j++) vi.I[j] = (double)cfg->inertia_B[j];
    vi.L = (double)d->L;
    vi.D = (double)d->D;
    vi.t_nut = (double)d->t_nut;
    vi.F = (double)d->F;
    vi.a0 = (double)cfg->a0;
    vi.a1 = (double)cfg->a1;
    vi.r0 = (double)cfg->r0;
    vi.mu = (double)cfg->mu;
    vi.p = (double)cfg->p;
    vi.e = (double)cfg->e;
    vi.kappa0 = (double)d->kappa0;
    vi.kappa1 = (double)d->kappa1;
    vi.u = (double)LVEC_EPS / 2.0;
    assert_int_equal(vr_eval(&vi, vo), 0);
}

static void rand_body(vbody *b)
{
    int j;
    memset(b, 0, sizeof *b);
    do {
        for (j = 0; j < 3; j++) b->I[j] = 1.0 + 2.0 * urand();
    } while (b->I[0] + b->I[1] < b->I[2] || b->I[1] + b->I[2] < b->I[0] || b->I[0] + b->I[2] < b->I[1]);
    for (j = 0; j < 3; j++) b->w[j] = 0.3 * (2.0 * urand() - 1.0);
    b->a0 = (urand() < 0.8 ? 1.0 : 0.0) * 1e-6 * (0.1 + 3.0 * urand());
    b->a1 = (urand() < 0.5 ? 1.0 : 0.0) * 1e-6 * (0.1 + 3.0 * urand());
    b->e = 0.9 * urand();
}

/* ---- 2. the module against the reference --------------------------------------------------- */

static void test_against_reference(void **state)
{
    const int n = 400;
    int i, close = 0, same = 0, valid = 0, flagged = 0;
    double worst = 0.0;
    (void)state;
    for (i = 0; i < n; i++) {
        vbody b;
        lvec_cfg cfg;
        lvec_state st;
        lvec_diagnostics d;
        vr_out vo;
        double r;
        rand_body(&b);
        if (vinit(&b, &st, &cfg) != LVEC_OK) {
            continue; /* a kappa outside the module's range */
        }
        assert_int_equal(lvec_diag(&st, &d), LVEC_OK);
        vref(&cfg, &d, &vo);
        r = fmax(fmax(rel(d.c0, vo.c0), rel(d.c1, vo.c1)), fmax(rel(d.eps_torque, vo.eps_torque), rel(d.eps_orbit, vo.eps_orbit)));
        r = fmax(r, fmax(rel(d.eps_nut, vo.eps_nut), rel(d.eps_res, vo.eps_res)));
        r = fmax(r, fmax(rel(d.res, vo.res), rel(d.sep_margin, fmin(vo.sep_margin, 1e30))));
        r = fmax(r, fmax(rel(d.W, vo.W), rel(d.S, vo.S)));
        worst = fmax(worst, r);
        close += r <= (LVEC_DOUBLE ? 1e-9 : 1e-3);
        same += d.validity == (unsigned)vo.cls && d.reasons == vo.reasons;
        valid += d.validity == LVEC_VALID;
        flagged += d.validity != LVEC_VALID;
        if (LVEC_DOUBLE && (r > 1e-9 || d.validity != (unsigned)vo.cls || d.reasons != vo.reasons)) {
            printf("    body %d: rel %.3e class %u/%d reasons 0x%x/0x%x\n", i, r, d.validity, vo.cls, d.reasons, vo.reasons);
        }
    }
    printf("    %d bodies: VALID %d, flagged %d; within tolerance %d, same class and reasons %d; worst rel %.3e\n",
           close > 0 ? n : 0, valid, flagged, close, same, worst);
    assert_true(valid >= 20 && flagged >= 20);
    if (LVEC_DOUBLE) {
        assert_int_equal(close, valid + flagged);
        assert_int_equal(same, valid + flagged);
    } else {
        assert_true(close >= (95 * (valid + flagged)) / 100);
        assert_true(same >= (95 * (valid + flagged)) / 100);
    }
}

/* ---- 3. the axis, the domain, the edges ---------------------------------------------------- */

static void test_axis_and_domain(void **state)
{
    vbody b = {{1.0, 2.0, 2.6}, {0.05, 0.1, 0.25}, {0.0, 0.0, 1.0}, 1e-6, 5e-7, 0.3};
    vbody bx = {{2.6, 1.0, 2.0}, {0.25, 0.05, 0.1}, {1.0, 0.0, 0.0}, 1e-6, 5e-7, 0.3};
    lvec_cfg cfg;
    lvec_state st;
    lvec_diagnostics dz, dx, dd;
    lvec_out out;
    (void)state;
    assert_int_equal(vinit(&b, &st, &cfg), LVEC_OK);
    assert_int_equal(lvec_diag(&st, &dz), LVEC_OK);
    assert_int_equal(vinit(&bx, &st, &cfg), LVEC_OK);
    assert_int_equal(lvec_diag(&st, &dx), LVEC_OK);
    /* k = body x of the permuted body: the same indicators */
    assert_int_equal(dz.reasons & LVEC_VAL_R_DOMAIN, 0u);
    assert_int_equal(dx.validity, dz.validity);
    assert_int_equal(dx.reasons, dz.reasons);
    assert_true(rel(dx.c0, dz.c0) <= 1e3 * (double)LVEC_EPS && rel(dx.c1, dz.c1) <= 1e3 * (double)LVEC_EPS);
    assert_true(rel(dx.eps_nut, dz.eps_nut) <= 1e3 * (double)LVEC_EPS);
    /* k reversed: the same class and bound */
    b.k[2] = -1.0;
    assert_int_equal(vinit(&b, &st, &cfg), LVEC_OK);
    assert_int_equal(lvec_diag(&st, &dd), LVEC_OK);
    assert_int_equal(dd.validity, dz.validity);
    assert_true(rel(dd.c0, dz.c0) <= 1e3 * (double)LVEC_EPS && rel(dd.c1, dz.c1) <= 1e3 * (double)LVEC_EPS);
    /* k off the principal axes: outside the calibrated domain, the trivial bound */
    b.k[0] = 0.0;
    b.k[1] = 0.6;
    b.k[2] = 0.8;
    assert_int_equal(vinit(&b, &st, &cfg), LVEC_OK);
    assert_int_equal(lvec_diag(&st, &dd), LVEC_OK);
    assert_true((dd.reasons & LVEC_VAL_R_DOMAIN) != 0u);
    assert_true(dd.validity == LVEC_DEGRADED || dd.validity == LVEC_INVALID);
    assert_true(dd.c0 == LVEC_R(3.14159265358979323846) && dd.c1 == LVEC_R(0.0));
    assert_int_equal(lvec_predict(&st, 86400000, &out), LVEC_OK);
    assert_true(out.err_bound == dd.c0);
    /* a tilt within the rounding allowance is on the axis */
    b.k[0] = 0.0;
    b.k[1] = 5e-5;
    b.k[2] = 1.0;
    assert_int_equal(vinit(&b, &st, &cfg), LVEC_OK);
    assert_int_equal(lvec_diag(&st, &dd), LVEC_OK);
    assert_int_equal(dd.reasons & LVEC_VAL_R_DOMAIN, 0u);
    /* a tensor with products of inertia, k on a principal axis: in the domain */
    {
        lvec_cfg c2;
        vbody bt = {{2.0, 2.0, 2.6}, {0.1, 0.05, 0.25}, {0.0, 0.0, 1.0}, 1e-6, 0.0, 0.3};
        const lvec_real q[4] = {LVEC_R(1.0), LVEC_R(0.0), LVEC_R(0.0), LVEC_R(0.0)};
        lvec_real w[3] = {LVEC_R(0.1), LVEC_R(0.05), LVEC_R(0.25)};
        assert_int_equal(vinit(&bt, &st, &c2), LVEC_OK);
        c2.inertia_B[0] = LVEC_R(1.5);
        c2.inertia_B[1] = LVEC_R(2.5);
        c2.inertia_off_B[0] = LVEC_R(0.4); /* xy: principal axes in the x-y plane, z still principal */
        assert_int_equal(lvec_init_omega(&st, &c2, w, q, 0), LVEC_OK);
        assert_int_equal(lvec_diag(&st, &dd), LVEC_OK);
        assert_int_equal(dd.reasons & LVEC_VAL_R_DOMAIN, 0u);
        /* the same tensor, k tilted in the x-z plane: outside */
        c2.k_B[0] = LVEC_R(0.6);
        c2.k_B[2] = LVEC_R(0.8);
        assert_int_equal(lvec_init_omega(&st, &c2, w, q, 0), LVEC_OK);
        assert_int_equal(lvec_diag(&st, &dd), LVEC_OK);
        assert_true((dd.reasons & LVEC_VAL_R_DOMAIN) != 0u);
    }
}

static void test_edges(void **state)
{
    lvec_cfg cfg;
    lvec_state st;
    lvec_diagnostics d;
    (void)state;
    /* exactly on the separatrix: a spin about the middle axis */
    {
        vbody b = {{1.0, 2.0, 2.5}, {0.0, 0.2, 0.0}, {0.0, 0.0, 1.0}, 1e-6, 0.0, 0.2};
        const lvec_real L_O[3] = {LVEC_R(0.0), LVEC_R(2.0), LVEC_R(0.0)};
        assert_int_equal(vinit(&b, &st, &cfg), LVEC_OK);
        /* |L| = 2, T = 1: D = |L|^2 / (2 T) = 2 = I2 exactly */
        assert_int_equal(lvec_init_lt(&st, &cfg, L_O, LVEC_R(1.0), LVEC_R(0.0), 0), LVEC_OK);
        assert_int_equal(lvec_diag(&st, &d), LVEC_OK);
        assert_int_equal(d.regime, LVEC_REGIME_SEPARATRIX);
        assert_int_equal(d.validity, LVEC_INVALID);
        assert_true((d.reasons & LVEC_VAL_R_SEPARATRIX) != 0u);
        assert_true(d.c0 == LVEC_R(3.14159265358979323846) && d.c1 == LVEC_R(0.0));
    }
    /* a sphere, a pure spin, an axisymmetric body: no separatrix to be near */
    {
        vbody s = {{2.0, 2.0, 2.0}, {0.1, 0.05, 0.2}, {0.0, 0.0, 1.0}, 1e-6, 1e-6, 0.1};
        vbody p = {{1.0, 2.0, 2.5}, {0.0, 0.0, 0.2}, {0.0, 0.0, 1.0}, 1e-6, 0.0, 0.1};
        vbody a = {{2.0, 2.0, 1.0}, {0.1, 0.05, 0.2}, {0.0, 0.0, 1.0}, 1e-6, 0.0, 0.1};
        assert_int_equal(vinit(&s, &st, &cfg), LVEC_OK);
        assert_int_equal(lvec_diag(&st, &d), LVEC_OK);
        assert_true(d.sep_margin >= LVEC_R(1e29) && d.eps_nut == LVEC_R(0.0));
        assert_int_equal(vinit(&p, &st, &cfg), LVEC_OK);
        assert_int_equal(lvec_diag(&st, &d), LVEC_OK);
        assert_true(d.sep_margin >= LVEC_R(1e29));
        assert_int_equal(vinit(&a, &st, &cfg), LVEC_OK);
        assert_int_equal(lvec_diag(&st, &d), LVEC_OK);
        assert_int_equal(d.reasons & LVEC_VAL_R_SEPARATRIX, 0u);
    }
    /* a spin in the plane of an equal pair (D snapped onto the pair, l fixed in the body): with k
     * one of the pair the torque starts a nutation about the odd axis that sweeps l.k through
     * +-1 (omega_n -> 0, docs/validity.md): INVALID with SLOWNUT and no bound, as the reference;
     * with k the odd axis, a sphere, or no torque the fixed l holds and nothing is flagged */
    {
        static const double Is[][3] = {{2.0, 0.7, 2.0}, {3.0, 4.5, 3.0}, {2.0, 0.7, 2.0}, {2.0, 2.0, 0.7}, {2.0, 2.0, 2.0},
                                       {2.0, 0.7, 2.0}};
        static const double ws[][3] = {{0.0, 0.0, 0.2}, {0.2, 0.0, 1e-4}, {0.12, 0.0, 0.16}, {0.2, 0.0, 0.0}, {0.0, 0.0, 0.2},
                                       {0.0, 0.0, 0.2}};
        static const int flag[] = {1, 1, 1, 0, 0, 0};
        int i, j;
        for (i = 0; i < 6; i++) {
            vbody b = {{0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, {0.0, 0.0, 1.0}, i == 5 ? 0.0 : 1e-6, i == 5 ? 0.0 : 5e-7, 0.3};
            vr_out vo;
            for (j = 0; j < 3; j++) {
                b.I[j] = Is[i][j];
                b.w[j] = ws[i][j];
            }
            assert_int_equal(vinit(&b, &st, &cfg), LVEC_OK);
            assert_int_equal(lvec_diag(&st, &d), LVEC_OK);
            vref(&cfg, &d, &vo);
            printf("    pair case %d: t_nut %g, F %.3f, class %u reasons 0x%03x (reference %d 0x%03x)\n", i, (double)d.t_nut,
                   (double)d.F, d.validity, d.reasons, vo.cls, vo.reasons);
            assert_true(d.t_nut == LVEC_R(0.0));
            assert_int_equal(d.validity, (unsigned)vo.cls);
            assert_int_equal(d.reasons, vo.reasons);
            if (flag[i]) {
                assert_int_equal(d.validity, LVEC_INVALID);
                assert_int_equal(d.reasons, LVEC_VAL_R_SLOWNUT);
                assert_true(d.c0 == LVEC_R(3.14159265358979323846) && d.c1 == LVEC_R(0.0));
            } else {
                assert_int_equal(d.reasons & LVEC_VAL_R_SLOWNUT, 0u);
                assert_true(d.c0 < LVEC_R(0.01));
            }
        }
    }
    /* a larger torque gives a larger bound and, far enough, INVALID */
    {
        vbody b = {{1.0, 2.0, 2.6}, {0.05, 0.1, 0.25}, {0.0, 0.0, 1.0}, 1e-7, 0.0, 0.3};
        lvec_diagnostics d2;
        assert_int_equal(vinit(&b, &st, &cfg), LVEC_OK);
        assert_int_equal(lvec_diag(&st, &d), LVEC_OK);
        b.a0 *= 2.0;
        assert_int_equal(vinit(&b, &st, &cfg), LVEC_OK);
        assert_int_equal(lvec_diag(&st, &d2), LVEC_OK);
        assert_true(d2.c0 > d.c0 && d2.c1 > d.c1);
        b.a0 = 1e-2; /* eps_torque ~ 0.1; k on the middle axis: F = 0, kappa0 = 0 in range */
        b.k[1] = 1.0;
        b.k[2] = 0.0;
        assert_int_equal(vinit(&b, &st, &cfg), LVEC_OK);
        assert_int_equal(lvec_diag(&st, &d2), LVEC_OK);
        assert_int_equal(d2.validity, LVEC_INVALID);
        assert_true(d2.reasons != 0u);
    }
}

/* Each assumption failing outright: a torque and an orbit fast against the spin. */
static void test_invalid_reasons(void **state)
{
    const lvec_real q[4] = {LVEC_R(1.0), LVEC_R(0.0), LVEC_R(0.0), LVEC_R(0.0)};
    const lvec_real w[3] = {LVEC_R(0.05), LVEC_R(0.1), LVEC_R(0.25)};
    vbody b = {{1.0, 2.0, 2.6}, {0.05, 0.1, 0.25}, {0.0, 1.0, 0.0}, 1e-1, 0.0, 0.3};
    lvec_cfg cfg;
    lvec_state st;
    lvec_diagnostics d;
    (void)state;
    /* k on the middle axis: F = 0, kappa0 = 0, so a large torque is in the module's range */
    assert_int_equal(vinit(&b, &st, &cfg), LVEC_OK);
    assert_int_equal(lvec_diag(&st, &d), LVEC_OK);
    printf("    a0 = 0.1 N m: eps_torque %.3g, W %.3g, class %u, reasons 0x%03x\n", (double)d.eps_torque, (double)d.W,
           d.validity, d.reasons);
    assert_true(d.eps_torque > LVEC_R(0.1));
    assert_int_equal(d.validity, LVEC_INVALID);
    assert_true((d.reasons & LVEC_VAL_R_TORQUE) != 0u);
    /* an orbit fast against the spin: marginal at eps_orbit ~ 0.05, INVALID above 0.1 */
    b.a0 = 1e-9;
    assert_int_equal(vinit(&b, &st, &cfg), LVEC_OK);
    cfg.mu = LVEC_R(6.0e16);
    assert_int_equal(lvec_init_omega(&st, &cfg, w, q, 0), LVEC_OK);
    assert_int_equal(lvec_diag(&st, &d), LVEC_OK);
    printf("    mu = 6e16: eps_orbit %.3g, class %u, reasons 0x%03x\n", (double)d.eps_orbit, d.validity, d.reasons);
    assert_true(d.eps_orbit > LVEC_R(0.02) && d.eps_orbit <= LVEC_R(0.1));
    assert_true((d.reasons & LVEC_VAL_R_ORBIT) != 0u);
    cfg.mu = LVEC_R(4.0e19);
    assert_int_equal(lvec_init_omega(&st, &cfg, w, q, 0), LVEC_OK);
    assert_int_equal(lvec_diag(&st, &d), LVEC_OK);
    assert_true(d.eps_orbit > LVEC_R(0.1));
    assert_int_equal(d.validity, LVEC_INVALID);
    assert_true((d.reasons & LVEC_VAL_R_ORBIT) != 0u);
    /* and off the principal axes as well: INVALID stays INVALID, with the domain bit */
    cfg.k_B[0] = LVEC_R(0.6);
    cfg.k_B[1] = LVEC_R(0.8);
    assert_int_equal(lvec_init_omega(&st, &cfg, w, q, 0), LVEC_OK);
    assert_int_equal(lvec_diag(&st, &d), LVEC_OK);
    assert_int_equal(d.validity, LVEC_INVALID);
    assert_true((d.reasons & (LVEC_VAL_R_DOMAIN | LVEC_VAL_R_ORBIT)) == (LVEC_VAL_R_DOMAIN | LVEC_VAL_R_ORBIT));
}

/* The ends of the input domain: every ratio saturates, no trap (the -fpe variants trap). */
static void test_extremes(void **state)
{
    static const double Is[][3] = {{1e-6, 1e9, 1e9}, {1e9, 1e9, 1e-6}, {1e-6, 1e-6, 1.5e-6}, {1e9, 5e8, 6e8}};
    static const double ws[][3] = {{1e3, 1e-3, 1e-6}, {1e-6, 1e-3, 1e3}, {1e-9, 1e-9, 1e-9}, {1e-3, 0.0, 1e-3}};
    static const double orb[][4] = {/* r0, p, mu, a0 */ {1e15, 1.0, 1e25, 1e3}, {1.0, 1e15, 1e-6, 1e-30},
                                    {1e15, 1e15, 1e-6, 1e3}, {1.0, 1.0, 1e25, 1e-3}};
    int i, j, o, ok = 0;
    (void)state;
    for (i = 0; i < 4; i++) {
        for (j = 0; j < 4; j++) {
            for (o = 0; o < 4; o++) {
                const lvec_real q[4] = {LVEC_R(1.0), LVEC_R(0.0), LVEC_R(0.0), LVEC_R(0.0)};
                lvec_real w[3];
                lvec_cfg cfg;
                lvec_state st;
                lvec_diagnostics d;
                lvec_out out;
                int k;
                lvec_cfg_defaults(&cfg);
                for (k = 0; k < 3; k++) {
                    cfg.inertia_B[k] = (lvec_real)Is[i][k];
                    w[k] = (lvec_real)ws[j][k];
                }
                cfg.k_B[0] = LVEC_R(1.0); /* F = 0 for most: no kappa limit */
                cfg.r0 = (lvec_real)orb[o][0];
                cfg.p = (lvec_real)orb[o][1];
                cfg.mu = (lvec_real)orb[o][2];
                cfg.a0 = (lvec_real)orb[o][3];
                cfg.a1 = (lvec_real)orb[o][3];
                cfg.e = LVEC_R(0.9);
                if (lvec_init_omega(&st, &cfg, w, q, 0) != LVEC_OK) {
                    continue;
                }
                ok++;
                assert_int_equal(lvec_diag(&st, &d), LVEC_OK);
                assert_true(d.validity <= LVEC_INVALID);
                assert_true(d.c0 >= LVEC_R(0.0) && d.c0 <= LVEC_R(1e30) && d.c1 >= LVEC_R(0.0) && d.c1 <= LVEC_R(1e30));
                if (!(isfinite((double)d.W) && isfinite((double)d.S) && isfinite((double)d.eps_res))) printf("    %d %d %d: W %g S %g eps_res %g eps_torque %g eps_nut %g sep %g c0 %g c1 %g\n", i, j, o, (double)d.W, (double)d.S, (double)d.eps_res, (double)d.eps_torque, (double)d.eps_nut, (double)d.sep_margin, (double)d.c0, (double)d.c1);
                assert_true(isfinite((double)d.W) && isfinite((double)d.S) && isfinite((double)d.eps_res));
                assert_int_equal(lvec_predict(&st, 1000, &out), LVEC_OK);
                assert_true(isfinite((double)out.err_bound));
            }
        }
    }
    printf("    %d of 64 extreme configurations initialised, every indicator finite\n", ok);
    assert_true(ok >= 12);
}

/* ---- 4. err_bound of the predictions ------------------------------------------------------- */

static void test_err_bound(void **state)
{
    vbody b = {{1.0, 2.0, 2.6}, {0.05, 0.1, 0.25}, {0.0, 0.0, 1.0}, 1e-6, 5e-7, 0.3};
    lvec_cfg cfg;
    lvec_state st, st2;
    lvec_diagnostics d, d2;
    lvec_out out, o2;
    lvec_angles ang;
    double nua, prev = 0.0;
    uint8_t ck[LVEC_CKPT_SIZE];
    size_t used;
    int64_t t;
    (void)state;
    assert_int_equal(vinit(&b, &st, &cfg), LVEC_OK);
    assert_int_equal(lvec_diag(&st, &d), LVEC_OK);
    assert_true(d.c1 > LVEC_R(0.0));
    nua = 2.0 * M_PI * (double)d.rev0 + (double)d.nu0;
    for (t = 0; t <= 40LL * 86400000LL; t += 86400000LL / 4) {
        double expect;
        assert_int_equal(lvec_predict(&st, t, &out), LVEC_OK);
        expect = (double)d.c0 + (double)d.c1 * fabs((double)out.nu - nua);
        assert_true(fabs((double)out.err_bound - expect) <= 64.0 * (double)LVEC_EPS * (expect + 1.0));
        assert_true((double)out.err_bound >= prev * (1.0 - 64.0 * (double)LVEC_EPS) || t == 0);
        prev = (double)out.err_bound;
        assert_int_equal(lvec_predict_angles(&st, t, &o2, &ang), LVEC_OK);
        assert_true(o2.err_bound == out.err_bound);
    }
    assert_true(prev > 2.0 * (double)d.c0);
    /* the sun-vector prediction: the same bound at the same anomaly */
    {
        const lvec_real s_O[3] = {LVEC_R(0.0), LVEC_R(0.0), LVEC_R(1.0)};
        lvec_out os;
        assert_int_equal(lvec_predict_sun(&st, s_O, 3, &os), LVEC_OK);
        assert_true(fabs((double)os.err_bound - ((double)d.c0 + (double)d.c1 * fabs((double)os.nu - nua))) <=
                    64.0 * (double)LVEC_EPS * ((double)os.err_bound + 1.0));
    }
    /* a re-anchor resets the bound to c0 at the new anchor */
    t = 30LL * 86400000LL;
    st2 = st;
    assert_int_equal(lvec_reanchor_epoch(&st2, t), LVEC_OK);
    assert_int_equal(lvec_diag(&st2, &d2), LVEC_OK);
    assert_int_equal(lvec_predict(&st2, t, &o2), LVEC_OK);
    assert_true(fabs((double)o2.err_bound - (double)d2.c0) <= 1e-6 * (double)d2.c1 + 64.0 * (double)LVEC_EPS * (double)d2.c0);
    assert_int_equal(lvec_predict(&st, t, &out), LVEC_OK);
    assert_true(o2.err_bound < out.err_bound);
    /* checkpoint and restore: the same bound, bit for bit */
    assert_int_equal(lvec_checkpoint(&st2, ck, sizeof ck, &used), LVEC_OK);
    memset(&st, 0xA5, sizeof st);
    assert_int_equal(lvec_restore(&st, ck, sizeof ck), LVEC_OK);
    assert_int_equal(lvec_predict(&st, t + 86400000LL, &out), LVEC_OK);
    assert_int_equal(lvec_predict(&st2, t + 86400000LL, &o2), LVEC_OK);
    assert_memory_equal(&out.err_bound, &o2.err_bound, sizeof out.err_bound);
}

/* ---- 5. coverage and recall on a fixed seed ------------------------------------------------ */

static void test_coverage_recall(void **state)
{
    static mc_vsample s[SET_N];
    mc_vstats st;
    long i;
    (void)state;
    assert_int_equal(mc_validity(MC_DIST_CALIB, 2ull, SET_N, NULL, 2, s), 0);
    mc_vstats_of(s, SET_N, NULL, &st);
    for (i = 0; i < SET_N; i++) {
        printf("    sample %2ld: class %d reasons 0x%03x  err %.2e rad = %6.1f eps  max err/bound %.2f%s\n", i, s[i].cls,
               s[i].reasons, s[i].err_max, s[i].err_max / s[i].eps, s[i].worst, mc_big(&s[i]) ? "  must be flagged" : "");
    }
    assert_int_equal(st.failed, 0);
    printf("    VALID %ld, DEGRADED %ld, INVALID %ld; must be flagged %ld, flagged among them %ld\n", st.ncls[0], st.ncls[1],
           st.ncls[2], st.big, st.big_flagged);
    assert_true(st.big >= (SET_N >= 36 ? 3 : 2));
    assert_int_equal(st.big_flagged, st.big);
    assert_true(st.ncls[LVEC_VALID] >= (SET_N >= 36 ? 10 : 5));
    check_le("1 - coverage over the VALID samples", 1.0 - st.coverage, 0.05);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_reference),
        cmocka_unit_test(test_against_reference),
        cmocka_unit_test(test_axis_and_domain),
        cmocka_unit_test(test_edges),
        cmocka_unit_test(test_invalid_reasons),
        cmocka_unit_test(test_extremes),
        cmocka_unit_test(test_err_bound),
        cmocka_unit_test(test_coverage_recall),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
