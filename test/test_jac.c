/*
 * test_jac.c - the derivatives of the prediction (fsw/model/jac.c and
 * lvec_*_predict_jac, api/jac.c) with respect to l0 on its tangent plane,
 * kappa0 and kappa1, in the build's precision:
 *   - the closed form (kappa1 = 0, every column, horizons from a day to 1000
 *     orbits, kappa0 of both signs) against the variational equations
 *     integrated by DOP853 in OXYZ (sim_host/avg_var.c, no code shared with
 *     fsw/) and against central differences of lvec_predict itself, the
 *     kappa1 column against differences of the module's exact a1 solution
 *     about a1 = 0;
 *   - the splitting (kappa1 != 0): second-order convergence to the
 *     variational equations, its derivatives against differences of its own
 *     map, one day with the automatic substeps, its error constant behind
 *     the substep rule (1800 random cases, seed 77), its kappa1 column at
 *     kappa1 = 0 against the closed form;
 *   - lvec_predict_jac on a state with a1 in use against differences of
 *     lvec_predict and against DOP853;
 *   - the bad inputs of lvec_predict_jac (each status, outputs untouched).
 * The kernels are static in the module's translation unit, which this test
 * includes.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "lvec_module.c"

#include "avg_var.h"
#include "ref_avg.h"

static const double PI_D = 3.14159265358979323846;

static double nrm3(const double a[3]) { return sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }

static void to_d3(const lvec_real v[3], double r[3])
{
    r[0] = (double)v[0];
    r[1] = (double)v[1];
    r[2] = (double)v[2];
}

/* |a - b| / |b| */
static double rel3(const double a[3], const double b[3])
{
    double d[3] = {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
    return nrm3(d) / nrm3(b);
}

/* A continuous anomaly as (revolution, nu in [-pi, pi)), cos and sin in the build's precision. */
typedef struct {
    int32_t rev;
    lvec_real nu, c, s;
} anom;

static void anom_of(double nu, anom *a)
{
    const double r = floor(nu / (2.0 * PI_D) + 0.5), f = nu - 2.0 * PI_D * r;
    a->rev = (int32_t)r;
    a->nu = (lvec_real)f;
    a->c = (lvec_real)cos((double)a->nu);
    a->s = (lvec_real)sin((double)a->nu);
}

static double anom_total(const anom *a) { return 2.0 * PI_D * a->rev + (double)a->nu; }

/* ---- the kernel in OXYZ ----------------------------------------------------- */

typedef struct {
    double k0, k1;
    uint32_t mode, nreq;
    double nu0, dnu;
    double l0[3];
} jcase;

/* The kernel on a case: l0 (rounded, unit), the anomalies, l1 and the
 * columns in OXYZ, the basis of d1, d2 at l0 in OXYZ. */
static lvec_status kern(const jcase *c, double k0, double k1, const lvec_real l0r[3], anom *a0, anom *a1,
                        lvec_real l1[3], lvec_real J[4][3], lvec_real b[2][3], lvec_jprop *jp)
{
    lvec_real c0[3], bt[2][3];
    lvec_status rc;
    int j;
    anom_of(c->nu0, a0);
    anom_of(c->nu0 + c->dnu, a1);
    lvec_to_turning(l0r, a0->c, a0->s, c0);
    rc = lvec_jac_prop((lvec_real)k0, (lvec_real)k1, c->mode, c->nreq, c0, a1->rev - a0->rev, a1->nu - a0->nu,
                       bt, jp);
    if (rc != LVEC_OK) {
        return rc;
    }
    lvec_from_turning(jp->c, a1->c, a1->s, l1);
    for (j = 0; j < 4; j++) {
        lvec_from_turning(jp->J[j], a1->c, a1->s, J[j]);
    }
    lvec_from_turning(bt[0], a0->c, a0->s, b[0]);
    lvec_from_turning(bt[1], a0->c, a0->s, b[1]);
    return LVEC_OK;
}

static void unit_r(const double v[3], lvec_real r[3])
{
    const double n = nrm3(v);
    r[0] = (lvec_real)(v[0] / n);
    r[1] = (lvec_real)(v[1] / n);
    r[2] = (lvec_real)(v[2] / n);
}

/* Relative column errors against DOP853 (ej) and the error of l (el). */
static void kern_vs_var(const jcase *c, double *el, double ej[4])
{
    anom a0, a1;
    lvec_real l0r[3], l1[3], J[4][3], b[2][3];
    lvec_jprop jp;
    double l0[3], u[2][3], L1[3], JR[4][3], Jd[3], ld[3];
    int i, j;
    unit_r(c->l0, l0r);
    assert_int_equal(kern(c, c->k0, c->k1, l0r, &a0, &a1, l1, J, b, &jp), LVEC_OK);
    to_d3(l0r, l0);
    to_d3(b[0], u[0]);
    to_d3(b[1], u[1]);
    assert_int_equal(avgvar_run((double)(lvec_real)c->k0, (double)(lvec_real)c->k1, l0, u[0], u[1],
                                anom_total(&a0), anom_total(&a1), 1e-13, L1, JR),
                     0);
    to_d3(l1, ld);
    *el = 0.0;
    for (i = 0; i < 3; i++) {
        *el = fmax(*el, fabs(ld[i] - L1[i]));
    }
    for (j = 0; j < 4; j++) {
        to_d3(J[j], Jd);
        ej[j] = ((c->mode & LVEC_PROP_K1) == 0u && j == 3) ? 0.0 : rel3(Jd, JR[j]);
    }
}

/* The same against central differences of the kernel's own c1. */
static void kern_vs_fd(const jcase *c, double ej[4])
{
    const double h = LVEC_DOUBLE ? 1e-6 : 2e-3;
    anom a0, a1;
    lvec_real l0r[3], l1[3], J[4][3], b[2][3];
    lvec_jprop jp;
    int i, j;
    unit_r(c->l0, l0r);
    assert_int_equal(kern(c, c->k0, c->k1, l0r, &a0, &a1, l1, J, b, &jp), LVEC_OK);
    for (j = 0; j < 4; j++) {
        lvec_real lp[3], lm[3], Jx[4][3], bx[2][3], l0p[3], l0m[3];
        double kp[2] = {c->k0, c->k1}, km[2] = {c->k0, c->k1}, fd[3], Jd[3];
        memcpy(l0p, l0r, sizeof l0p);
        memcpy(l0m, l0r, sizeof l0m);
        if (j == 3 && (c->mode & LVEC_PROP_SPLIT) == 0u) {
            /* differences in kappa1 leave the closed form (test_api_closed
             * differences the module's a1 solution instead) */
            ej[3] = 0.0;
            continue;
        }
        if (j < 2) {
            double vp[3], vm[3];
            for (i = 0; i < 3; i++) {
                vp[i] = (double)l0r[i] + h * (double)b[j][i];
                vm[i] = (double)l0r[i] - h * (double)b[j][i];
            }
            unit_r(vp, l0p);
            unit_r(vm, l0m);
        } else {
            kp[j - 2] += h;
            km[j - 2] -= h;
        }
        assert_int_equal(kern(c, kp[0], kp[1], l0p, &a0, &a1, lp, Jx, bx, &jp), LVEC_OK);
        assert_int_equal(kern(c, km[0], km[1], l0m, &a0, &a1, lm, Jx, bx, &jp), LVEC_OK);
        for (i = 0; i < 3; i++) {
            fd[i] = ((double)lp[i] - (double)lm[i]) / (2.0 * h);
        }
        to_d3(J[j], Jd);
        ej[j] = rel3(Jd, fd);
    }
}

static void test_closed_form(void **state)
{
    /* kappa1 = 0: every column in closed form, a day to 1000 orbits */
    const jcase cs[] = {
        {0.12, 0.0, LVEC_PROP_K1, 0u, 0.3, 0.0172, {0.3, -0.5, 0.8}},
        {0.12, 0.0, LVEC_PROP_K1, 0u, 0.3, 0.5, {0.3, -0.5, 0.8}},
        {0.12, 0.0, LVEC_PROP_K1, 0u, -2.0, 6.2832, {-0.7, 0.1, 0.2}},
        {0.12, 0.0, LVEC_PROP_K1, 0u, 1.0, 62.832, {0.1, 0.9, -0.3}},
        {-1.5, 0.0, LVEC_PROP_K1, 0u, 0.3, 14.0, {0.3, -0.5, 0.8}},
        {3.0, 0.0, LVEC_PROP_K1, 0u, 2.5, 20.0, {0.5, 0.5, 0.5}},
        {0.0, 0.0, LVEC_PROP_K1, 0u, 0.0, 3.0, {0.2, 0.3, 0.9}},
        {0.05, 0.0, LVEC_PROP_K1, 0u, -3.0, 2.0 * PI_D * 1000.0 + 0.4, {0.6, 0.6, -0.5}},
    };
    double wl = 0.0, wv[4] = {0.0}, wf[4] = {0.0};
    const double bar_l = LVEC_DOUBLE ? 1e-12 : 3e-5, bar_v = LVEC_DOUBLE ? 1e-11 : 3e-5;
    const double bar_f = LVEC_DOUBLE ? 1e-7 : 5e-3;
    size_t k;
    int j;
    (void)state;
    for (k = 0; k < sizeof cs / sizeof cs[0]; k++) {
        double el, ev[4], ef[4];
        kern_vs_var(&cs[k], &el, ev);
        kern_vs_fd(&cs[k], ef);
        wl = fmax(wl, el);
        for (j = 0; j < 4; j++) {
            if (j == 2 && cs[k].k0 == 0.0 && cs[k].dnu < 1.0) {
                continue;
            }
            wv[j] = fmax(wv[j], ev[j]);
            if (!(j == 2 && !LVEC_DOUBLE && cs[k].dnu > 100.0)) {
                /* float: a step of 2e-3 in kappa0 over 1000 orbits moves the
                 * phase by 0.6 rad, beyond a difference's linear range */
                wf[j] = fmax(wf[j], ef[j]);
            }
        }
    }
    print_message("closed form, 8 cases from a day to 1000 orbits: |l - DOP853| %.2e; columns vs "
                  "variational eqs (rel) d1 %.2e d2 %.2e kappa0 %.2e kappa1 %.2e; vs central differences "
                  "of the kernel %.2e %.2e %.2e\n",
                  wl, wv[0], wv[1], wv[2], wv[3], wf[0], wf[1], wf[2]);
    assert_true(wl <= bar_l);
    for (j = 0; j < 4; j++) {
        assert_true(wv[j] <= bar_v);
        assert_true(wf[j] <= bar_f);
    }
}

static void test_split(void **state)
{
    /* kappa1 != 0: second-order convergence to the variational equations,
     * derivatives of the splitting's own map */
    const jcase base = {0.12, 0.1, LVEC_PROP_SPLIT | LVEC_PROP_K1, 1u, 0.3, 0.5, {0.3, -0.5, 0.8}};
    const jcase day[] = {
        {0.12, 0.05, LVEC_PROP_SPLIT | LVEC_PROP_K1, 0u, 0.3, 0.0172, {0.3, -0.5, 0.8}},
        {0.12, 0.5, LVEC_PROP_SPLIT | LVEC_PROP_K1, 0u, -1.0, 0.0172, {-0.6, 0.2, 0.7}},
        {-0.8, -1.0, LVEC_PROP_SPLIT | LVEC_PROP_K1, 0u, 2.0, 0.0172, {0.1, 0.9, 0.4}},
        {0.12, 0.0, LVEC_PROP_SPLIT | LVEC_PROP_K1, 0u, 0.3, 0.0172, {0.3, -0.5, 0.8}},
        {0.12, 0.1, LVEC_PROP_SPLIT, 0u, 0.3, 0.0172, {0.3, -0.5, 0.8}},
    };
    double prev = 0.0, el, ev[4], ef[4], wf = 0.0, wl = 0.0, w3 = 0.0, w2 = 0.0;
    uint32_t n;
    size_t k;
    int j;
    (void)state;
    for (n = 1u; n <= 16u; n *= 2u) {
        jcase c = base;
        c.nreq = n;
        kern_vs_var(&c, &el, ev);
        kern_vs_fd(&c, ef);
        for (j = 0; j < 4; j++) {
            wf = fmax(wf, ef[j]);
        }
        print_message("splitting, dnu = 0.5, %2u substeps: |l - DOP853| %.2e, columns (rel) %.2e %.2e "
                      "%.2e %.2e, vs central differences <= %.1e\n",
                      (unsigned)n, el, ev[0], ev[1], ev[2], ev[3], fmax(fmax(ef[0], ef[1]), fmax(ef[2], ef[3])));
        if (n > 1u && LVEC_DOUBLE) {
            assert_true(prev / el > 3.6 && prev / el < 4.4); /* halving h: error / 4 */
        }
        prev = el;
    }
    assert_true(wf <= (LVEC_DOUBLE ? 2e-8 : 5e-3));
    for (k = 0; k < sizeof day / sizeof day[0]; k++) {
        kern_vs_var(&day[k], &el, ev);
        wl = fmax(wl, el);
        w2 = fmax(w2, fmax(ev[0], ev[1]));
        if ((day[k].mode & LVEC_PROP_K1) != 0u) {
            w3 = fmax(w3, ev[3]);
        }
    }
    print_message("splitting, one day (dnu = 0.0172), automatic substeps, |kappa1| <= 1: |l - DOP853| "
                  "%.2e, d1/d2 columns %.2e, kappa1 column (rel) %.2e\n",
                  wl, w2, w3);
    assert_true(wl <= (LVEC_DOUBLE ? 1e-7 : 3e-7));
    assert_true(w2 <= 5e-7);
    assert_true(w3 <= 1e-4);
}

static void test_split_vs_closed(void **state)
{
    /* at kappa1 = 0 the splitting's kappa1 column tends to the closed form
     * (second order in h) */
    const jcase c = {0.3, 0.0, LVEC_PROP_K1, 0u, 0.7, 3.0, {0.4, -0.2, 0.9}};
    anom a0, a1;
    lvec_real l0r[3], l1[3], J[4][3], Js[4][3], b[2][3];
    lvec_jprop jp;
    double e8 = 0.0, e16 = 0.0, d[3], s[3];
    uint32_t n;
    (void)state;
    unit_r(c.l0, l0r);
    assert_int_equal(kern(&c, c.k0, c.k1, l0r, &a0, &a1, l1, J, b, &jp), LVEC_OK);
    assert_int_equal(jp.nsub, 0u);
    to_d3(J[3], d);
    for (n = 8u; n <= 16u; n *= 2u) {
        jcase cs = c;
        cs.mode |= LVEC_PROP_SPLIT;
        cs.nreq = n;
        assert_int_equal(kern(&cs, cs.k0, cs.k1, l0r, &a0, &a1, l1, Js, b, &jp), LVEC_OK);
        assert_int_equal(jp.nsub, n);
        to_d3(Js[3], s);
        *(n == 8u ? &e8 : &e16) = rel3(s, d);
    }
    print_message("kappa1 column at kappa1 = 0, dnu = 3: splitting vs closed form (rel) %.2e (8 substeps), "
                  "%.2e (16)\n",
                  e8, e16);
    assert_true(e8 < 1e-2 && e16 < 1e-2);
    if (LVEC_DOUBLE) {
        assert_true(e8 / e16 > 3.6 && e8 / e16 < 4.4);
    }
}

/* A random unit vector, and a uniform (0, 1) from splitmix64. */
static uint64_t rng_s;
static double urand(void)
{
    uint64_t z = (rng_s += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    z ^= z >> 31;
    return ((double)(z >> 11) + 0.5) * 0x1p-53;
}

static void test_split_constant(void **state)
{
    /* one splitting step's error <= 0.1 |kappa1| (1 + kappa0^2 + kappa1^2) h^3
     * (the substep rule; the measured worst is 1/12, with kappa0 and kappa1
     * near 0), over random directions and three sets of 600 cases (seed 77;
     * truth: long-double RK4, 400 steps): kappa0, kappa1 in [-3, 3] and h in
     * [0.002, 0.052]; |kappa0| <= 0.25, |kappa1| in [1e-3, 0.1] (log-uniform),
     * the same h; |kappa0|, |kappa1| in [1e-3, 1000] (log-uniform) and
     * W1 h <= 0.04 (the kappa1 column's rule), where the bound is at least
     * 1e-11 (above the double build's rounding) */
    double worst = 0.0;
    int i, j, n = 0;
    (void)state;
    rng_s = 77u;
    for (i = 0; i < 1800; i++) {
        const int set = i / 600;
        const double sg0 = (urand() < 0.5) ? -1.0 : 1.0, sg1 = (urand() < 0.5) ? -1.0 : 1.0;
        const double u0 = urand(), u1 = urand(), uh = urand(), nu0 = 6.0 * urand() - 3.0;
        const double k0 = (set == 0) ? 6.0 * u0 - 3.0 : (set == 1) ? 0.5 * u0 - 0.25 : sg0 * 1e-3 * pow(1e6, u0);
        const double k1 = (set == 0) ? 6.0 * u1 - 3.0 : (set == 1) ? sg1 * 1e-3 * pow(100.0, u1) : sg1 * 1e-3 * pow(1e6, u1);
        const double W1 = 1.0 + fabs(k0) + fabs(k1);
        const double h = (set < 2) ? 0.002 + 0.05 * uh : (1e-4 + 0.04 * uh) / W1;
        const double M = fabs(k1) * (1.0 + k0 * k0 + k1 * k1) * h * h * h;
        jcase c = {k0, k1, LVEC_PROP_SPLIT, 1u, nu0, h, {urand() - 0.5, urand() - 0.5, urand() - 0.5}};
        anom a0, a1;
        lvec_real l0r[3], lr[3], J[4][3], b[2][3];
        lvec_jprop jp;
        long double L0[3], L1[3];
        double d[3];
        if (set == 2 && M < 1e-11) {
            continue;
        }
        n++;
        unit_r(c.l0, l0r);
        assert_int_equal(kern(&c, k0, k1, l0r, &a0, &a1, lr, J, b, &jp), LVEC_OK);
        for (j = 0; j < 3; j++) {
            L0[j] = (long double)l0r[j];
        }
        ref_rk4_a1(L0, (long double)anom_total(&a0), (long double)anom_total(&a1), (long double)(lvec_real)k0,
                   (long double)(lvec_real)k1, (long double)(anom_total(&a1) - anom_total(&a0)) / 400.0L, L1);
        for (j = 0; j < 3; j++) {
            d[j] = (double)lr[j] - (double)L1[j];
        }
        /* less the build's rounding (a few ulp of 1 over the step) */
        worst = fmax(worst, (nrm3(d) - (LVEC_DOUBLE ? 0.0 : 4e-7)) / M);
    }
    print_message("splitting step error / (|kappa1| (1 + kappa0^2 + kappa1^2) h^3): at most %.4f over %d random "
                  "cases (seed 77; the substep rule assumes 0.1%s)\n",
                  worst, n, LVEC_DOUBLE ? "" : "; float: less 4e-7 of rounding");
    assert_true(worst <= 0.1);
}

/* ---- lvec_predict_jac on states ------------------------------------------------ */

#define DAY_MS 86400000LL

static lvec_diagnostics diag_of(const lvec_state *st)
{
    lvec_diagnostics d;
    assert_int_equal(lvec_diag(st, &d), LVEC_OK);
    return d;
}

/* The demo-like configuration (1 au, e = 0.0167) with a0, a1. */
static void cfg_of(lvec_cfg *cfg, double a0, double a1)
{
    assert_int_equal(lvec_cfg_defaults(cfg), LVEC_OK);
    cfg->inertia_B[0] = LVEC_R(2000.0);
    cfg->inertia_B[1] = LVEC_R(1500.0);
    cfg->inertia_B[2] = LVEC_R(1000.0);
    cfg->a0 = (lvec_real)a0;
    cfg->a1 = (lvec_real)a1;
    cfg->r0 = LVEC_R(1.495978707e11);
    cfg->mu = LVEC_R(1.32712440018e20);
    cfg->p = LVEC_R(1.4915e11);
    cfg->e = LVEC_R(0.0167);
    cfg->t_peri = -40 * DAY_MS;
}

/* A state of that configuration with |L| = 957, l0 along ldir (OXYZ). */
static void state_of(double a0, double a1, const double ldir[3], lvec_state *st)
{
    lvec_cfg cfg;
    lvec_real L_O[3];
    const double L = 957.0, n = nrm3(ldir);
    int i;
    cfg_of(&cfg, a0, a1);
    for (i = 0; i < 3; i++) {
        L_O[i] = (lvec_real)(L * ldir[i] / n);
    }
    /* D = 1100: circulation about body z (the axis of smallest moment) */
    assert_int_equal(lvec_init_lt(st, &cfg, L_O, (lvec_real)(L * L / 2200.0), LVEC_R(0.9), 5 * DAY_MS), LVEC_OK);
}

static void pred(double a0, double a1, const double ldir[3], lvec_time_t t, double l[3])
{
    lvec_state st;
    lvec_out o;
    state_of(a0, a1, ldir, &st);
    assert_int_equal(lvec_predict(&st, t, &o), LVEC_OK);
    to_d3(o.l_O, l);
}

/* Central differences of lvec_predict: columns d1, d2 (along the jac's
 * basis), kappa0 (through a0), kappa1 (through a1), relative to the jac's. */
static void api_vs_fd(double a0, double a1, const double ldir[3], lvec_time_t t, double ef[4], lvec_jac *jo)
{
    /* float: relative steps large enough that the change of l over a short
     * horizon stands above the rounding of l */
    const double hl = LVEC_DOUBLE ? 1e-6 : 3e-3;
    const double ha = LVEC_DOUBLE ? 1e-6 : (t < 30 * DAY_MS) ? 0.1 : 3e-3;
    lvec_state st;
    lvec_out o;
    lvec_jac jac;
    lvec_diagnostics dg;
    double l0[3], b[2][3], lp[3], lm[3], fd[3], Jd[3];
    int i, j;
    state_of(a0, a1, ldir, &st);
    assert_int_equal(lvec_predict_jac(&st, t, &o, &jac), LVEC_OK);
    *jo = jac;
    dg = diag_of(&st);
    to_d3(dg.l0_O, l0);
    to_d3(jac.b1_O, b[0]);
    to_d3(jac.b2_O, b[1]);
    for (j = 0; j < 4; j++) {
        double dk;
        if (j < 2) {
            double vp[3], vm[3];
            for (i = 0; i < 3; i++) {
                vp[i] = l0[i] + hl * b[j][i];
                vm[i] = l0[i] - hl * b[j][i];
            }
            pred(a0, a1, vp, t, lp);
            pred(a0, a1, vm, t, lm);
            dk = 2.0 * hl;
        } else {
            /* kappa from the states themselves: the difference of the diag's kappa */
            const double da = ha * ((j == 2) ? fabs(a0) : 2.3e-5);
            lvec_state sp, sm;
            lvec_diagnostics dp, dm;
            state_of(a0 + (j == 2 ? da : 0.0), a1 + (j == 3 ? da : 0.0), l0, &sp);
            state_of(a0 - (j == 2 ? da : 0.0), a1 - (j == 3 ? da : 0.0), l0, &sm);
            dp = diag_of(&sp);
            dm = diag_of(&sm);
            dk = (j == 2) ? (double)dp.kappa0 - (double)dm.kappa0 : (double)dp.kappa1 - (double)dm.kappa1;
            pred(a0 + (j == 2 ? da : 0.0), a1 + (j == 3 ? da : 0.0), l0, t, lp);
            pred(a0 - (j == 2 ? da : 0.0), a1 - (j == 3 ? da : 0.0), l0, t, lm);
        }
        for (i = 0; i < 3; i++) {
            fd[i] = (lp[i] - lm[i]) / dk;
        }
        to_d3((j == 0) ? jac.dl_d1 : (j == 1) ? jac.dl_d2 : (j == 2) ? jac.dl_dk0 : jac.dl_dk1, Jd);
        ef[j] = rel3(Jd, fd);
    }
}

static void test_api_closed(void **state)
{
    /* a0 states: lvec_predict_jac against differences of lvec_predict, kappa1
     * through the module's exact a1 solution about a1 = 0 */
    static const double dirs[3][3] = {{0.3, -0.5, 0.8}, {-0.7, 0.1, 0.2}, {0.1, 0.9, -0.3}};
    static const lvec_time_t dt[4] = {DAY_MS, 30 * DAY_MS, 365 * DAY_MS, 3650 * DAY_MS};
    double w[4] = {0.0};
    lvec_jac jac;
    int i, k, j;
    (void)state;
    for (i = 0; i < 3; i++) {
        for (k = 0; k < 4; k++) {
            double ef[4];
            api_vs_fd((i == 1) ? -2.3e-5 : 2.3e-5, 0.0, dirs[i], 5 * DAY_MS + dt[k], ef, &jac);
            assert_int_equal(jac.nsub, 0u);
            assert_int_equal(jac.flags, 0u);
            for (j = 0; j < 4; j++) {
                w[j] = fmax(w[j], ef[j]);
            }
        }
    }
    print_message("lvec_predict_jac, a1 = 0, 3 directions x 1 day .. 10 years: vs central differences of "
                  "lvec_predict (rel) d1 %.2e d2 %.2e kappa0 %.2e kappa1 %.2e (the last through the "
                  "module's a1 solution)\n",
                  w[0], w[1], w[2], w[3]);
    for (j = 0; j < 4; j++) {
        assert_true(w[j] <= (LVEC_DOUBLE ? 1e-6 : 2e-2));
    }
}

static void test_api_a1(void **state)
{
    /* a state with a1 in use: the splitting's derivatives against
     * differences of lvec_predict (the exact elliptic solution) and DOP853 */
    const double dir[3] = {0.3, -0.5, 0.8};
    double ef[4], w = 0.0;
    lvec_jac jac;
    lvec_state st;
    lvec_out o;
    lvec_diagnostics dg;
    double l0[3], u[2][3], L1[3], JR[4][3], Jd[3], nu0, nu1, ev[4];
    int j;
    (void)state;
    api_vs_fd(2.3e-5, 1.0e-5, dir, 5 * DAY_MS + 30 * DAY_MS, ef, &jac);
    assert_true((jac.flags & LVEC_JAC_F_SPLIT) != 0u && jac.nsub >= 1u);
    for (j = 0; j < 4; j++) {
        w = fmax(w, ef[j]);
    }
    state_of(2.3e-5, 1.0e-5, dir, &st);
    assert_int_equal(lvec_predict_jac(&st, 5 * DAY_MS + 30 * DAY_MS, &o, &jac), LVEC_OK);
    dg = diag_of(&st);
    to_d3(dg.l0_O, l0);
    to_d3(jac.b1_O, u[0]);
    to_d3(jac.b2_O, u[1]);
    nu0 = 2.0 * PI_D * dg.rev0 + (double)dg.nu0;
    nu1 = 2.0 * PI_D * o.rev + (double)o.nu_frac;
    assert_int_equal(avgvar_run((double)dg.kappa0, (double)dg.kappa1, l0, u[0], u[1], nu0, nu1, 1e-13, L1, JR), 0);
    for (j = 0; j < 4; j++) {
        to_d3((j == 0) ? jac.dl_d1 : (j == 1) ? jac.dl_d2 : (j == 2) ? jac.dl_dk0 : jac.dl_dk1, Jd);
        ev[j] = rel3(Jd, JR[j]);
    }
    print_message("lvec_predict_jac, a1 in use (kappa1 %.4f, 30 days, %u substeps): vs differences of "
                  "lvec_predict <= %.2e (rel); vs DOP853 d1 %.2e d2 %.2e kappa0 %.2e kappa1 %.2e\n",
                  (double)dg.kappa1, (unsigned)jac.nsub, w, ev[0], ev[1], ev[2], ev[3]);
    assert_true(w <= (LVEC_DOUBLE ? 2e-4 : 2e-2));
    for (j = 0; j < 4; j++) {
        /* the kappa1 column of the splitting: ~1e-4 relative by the substep rule */
        assert_true(ev[j] <= ((j == 3) ? 2e-4 : LVEC_DOUBLE ? 1e-5 : 2e-5));
    }
}

static void test_api_bad(void **state)
{
    const double dir[3] = {0.3, -0.5, 0.8};
    lvec_state st, snap;
    lvec_out o, os;
    lvec_jac j, js;
    (void)state;
    state_of(2.3e-5, 0.0, dir, &st);
    memset(&o, 0x5A, sizeof o);
    memset(&j, 0xA5, sizeof j);
    os = o;
    js = j;
    snap = st;
#define SAME()                                                                                     \
    do {                                                                                           \
        assert_memory_equal(&o, &os, sizeof o);                                                    \
        assert_memory_equal(&j, &js, sizeof j);                                                    \
        assert_memory_equal(&st, &snap, sizeof st);                                                \
    } while (0)
    assert_int_equal(lvec_predict_jac(NULL, 0, &o, &j), LVEC_E_NULL);
    SAME();
    assert_int_equal(lvec_predict_jac(&st, 0, NULL, &j), LVEC_E_NULL);
    SAME();
    assert_int_equal(lvec_predict_jac(&st, 0, &o, NULL), LVEC_E_NULL);
    SAME();
    assert_int_equal(lvec_predict_jac(&st, INT64_MAX, &o, &j), LVEC_E_TIME);
    SAME();
    assert_int_equal(lvec_predict_jac(&st, (lvec_time_t)4e13 * 1000, &o, &j), LVEC_E_TIME); /* > 1e6 orbits */
    SAME();
    {
        lvec_state bad = st;
        uint8_t *p = (uint8_t *)&bad;
        p[sizeof bad - 20u] ^= 1u; /* the model block */
        assert_int_equal(lvec_predict_jac(&bad, 0, &o, &j), LVEC_E_CORRUPT);
        SAME();
        memset(&bad, 0, sizeof bad);
        assert_int_equal(lvec_predict_jac(&bad, 0, &o, &j), LVEC_E_STATE);
        SAME();
    }
    /* a1 in use: the splitting's range is 64 rad of nu (about 10 orbits) */
    state_of(2.3e-5, 1.0e-5, dir, &st);
    snap = st;
    assert_int_equal(lvec_predict_jac(&st, 5 * DAY_MS + 365 * 11 * DAY_MS, &o, &j), LVEC_E_RANGE);
    SAME();
    assert_int_equal(lvec_predict_jac(&st, 5 * DAY_MS + 365 * 9 * DAY_MS, &o, &j), LVEC_OK);
    assert_true((j.flags & LVEC_JAC_F_COARSE) != 0u && j.nsub == LVEC_SPLIT_NMAX);
#undef SAME
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_closed_form),   cmocka_unit_test(test_split),
        cmocka_unit_test(test_split_vs_closed), cmocka_unit_test(test_split_constant),
        cmocka_unit_test(test_api_closed),    cmocka_unit_test(test_api_a1),
        cmocka_unit_test(test_api_bad),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
