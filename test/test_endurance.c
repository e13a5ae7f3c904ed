/*
 * test_endurance.c - long chains of re-anchors (issue 14, item 3), public API.
 *   - 1e5 (LVEC_TEST_LONG: 1e6) chained lvec_*_reanchor_epoch calls with
 *     daily steps on the demo orbit (sim_host/scenarios/demo.scn), and with
 *     weekly steps with a0 scaled to kappa0 = 28.6;
 *   - as many lvec_*_reanchor_l calls with daily steps, L measured with
 *     1e-3 relative noise (fixed seed) about a double-precision truth.
 * At every anchor | |l| - 1 | <= 4 eps, read through lvec_*_diag's l0_O and
 * through a prediction at the anchor. Every 1000th anchor (and the last) the
 * checkpoint restores to a byte-identical state, and is byte for byte the
 * checkpoint this test writes from the documented layout, the configuration
 * and the anchor (t, the l or L given, |L|, D, cos_lk): a chained state keeps
 * nothing else. At the end the chain's prediction agrees with direct
 * propagation (from the first anchor for an epoch chain; from a fresh init at
 * the last measured L for an L chain) to the precision's floor, and in the
 * float build with the same chain in double, fed the same (float) inputs.
 * The floor (chain_floor) is a model of the rounding, checked against the
 * measurements (printed: up to 1.2 times the model); the bars are 4 times
 * the model.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lvec_short.h"

#define DAY 86400000LL
#if LVEC_DOUBLE
#define EPS DBL_EPSILON
#else
#define EPS FLT_EPSILON
#endif

typedef struct {
    double I[3], w[3], q[4], a0, r0, mu, p, e;
    int64_t t_peri, t0, step;
    long n;
    int noisy;    /* reanchor_l with measured L instead of reanchor_epoch */
    double noise; /* relative noise of a measured L */
    uint64_t seed;
} chain_spec;

typedef struct {
    const char *why;    /* the call that failed, or NULL */
    double dev_diag;    /* largest | |l0_O| - 1 | of diag [eps] */
    double dev_pred;    /* largest | |l| - 1 | of a prediction at an anchor [eps] */
    double angle;       /* [rad] final chain vs direct */
    double l[3], l_direct[3];
    double kappa0;
    long anchors, restores;
    int32_t revs;
} chain_res;

static int g_long;

/* | |(x, y, z)| - 1 | in units of eps (in long double: exact enough for binary64) */
static double ch_dev(double x, double y, double z, double eps)
{
    const long double n2 = (long double)x * x + (long double)y * y + (long double)z * z;
    return (double)(fabsl(sqrtl(n2) - 1.0L) / (long double)eps);
}

/* angle between two unit-ish vectors, in long double */
static double ch_angle(const double a[3], const double b[3])
{
    const long double cx = (long double)a[1] * b[2] - (long double)a[2] * b[1];
    const long double cy = (long double)a[2] * b[0] - (long double)a[0] * b[2];
    const long double cz = (long double)a[0] * b[1] - (long double)a[1] * b[0];
    const long double dt = (long double)a[0] * b[0] + (long double)a[1] * b[1] + (long double)a[2] * b[2];
    return (double)atan2l(sqrtl(cx * cx + cy * cy + cz * cz), dt);
}

/* The truth the L measurements are taken about: the double module from the
 * spec's first anchor (the same in both builds). */
static lvec_f64_state g_truth;
static double g_truth_L;

static uint64_t mix(uint64_t z) /* splitmix64 finaliser */
{
    z = (z ^ (z >> 30)) * UINT64_C(0xBF58476D1CE4E5B9);
    z = (z ^ (z >> 27)) * UINT64_C(0x94D049BB133111EB);
    return z ^ (z >> 31);
}

/* L measured at t: the truth's l |L| (1 + noise u0) + |L| noise (u1, u2, u3),
 * u uniform in [-1, 1) from the seed and t; in the float build rounded to
 * float, so that both chains get the same inputs. */
static void ch_meas(const chain_spec *sp, int64_t t, double L[3])
{
    lvec_f64_out o;
    double u[4];
    int i;
    assert_int_equal(lvec_f64_predict(&g_truth, t, &o), LVEC_OK);
    for (i = 0; i < 4; i++) {
        u[i] = (double)(mix(sp->seed + (uint64_t)t * 4u + (uint64_t)i) >> 11) * 0x1p-52 - 1.0;
    }
    for (i = 0; i < 3; i++) {
        L[i] = g_truth_L * (o.l_O[i] * (1.0 + sp->noise * u[0]) + sp->noise * u[1 + i]);
        L[i] = (double)(lvec_real)L[i];
    }
}

/* the chain in each precision (test/support/chain_tmpl.h) */
#define CH_P(name) lvec_f64_##name
#define CH_REAL double
#define CH_EPS DBL_EPSILON
#define CH_FN(name) name##_f64
#include "chain_tmpl.h"
#undef CH_P
#undef CH_REAL
#undef CH_EPS
#undef CH_FN
#if !LVEC_DOUBLE
#define CH_P(name) lvec_f32_##name
#define CH_REAL float
#define CH_EPS FLT_EPSILON
#define CH_FN(name) name##_f32
#include "chain_tmpl.h"
#undef CH_P
#undef CH_REAL
#undef CH_EPS
#undef CH_FN
#define run_chain_prec run_chain_f32
#else
#define run_chain_prec run_chain_f64
#endif

/* The demo of sim_host/scenarios/demo.scn, every input a value of the build's
 * precision (so that the double chain of the float build has the same ones). */
static void demo_spec(chain_spec *sp)
{
    static const double q[4] = {0.9, 0.3, 0.2, 0.1};
    const double qn = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    int i;
    memset(sp, 0, sizeof *sp);
    sp->I[0] = 2000.0;
    sp->I[1] = 1500.0;
    sp->I[2] = 1000.0;
    sp->w[0] = (double)(lvec_real)0.05;
    sp->w[1] = (double)(lvec_real)0.04;
    sp->w[2] = (double)(lvec_real)0.95;
    for (i = 0; i < 4; i++) {
        sp->q[i] = (double)(lvec_real)(q[i] / qn);
    }
    sp->a0 = (double)(lvec_real)2.3e-5;
    sp->r0 = (double)(lvec_real)1.495978707e11;
    sp->mu = (double)(lvec_real)1.32712440018e20;
    sp->p = (double)(lvec_real)1.4915e11;
    sp->e = (double)(lvec_real)0.0167;
    sp->t_peri = 0;
    sp->t0 = 0;
    sp->step = DAY;
    sp->n = g_long ? 1000000L : 100000L;
    sp->seed = UINT64_C(0x5EED14);
    assert_true(ch_init_f64(sp, &g_truth));
    {
        lvec_f64_diagnostics d;
        assert_int_equal(lvec_f64_diag(&g_truth, &d), LVEC_OK);
        g_truth_L = d.L;
    }
}

/* a0 scaled so that kappa0 = k (kappa0 is proportional to a0) */
static void scale_kappa0(chain_spec *sp, double k)
{
    lvec_f64_diagnostics d;
    assert_true(ch_init_f64(sp, &g_truth));
    assert_int_equal(lvec_f64_diag(&g_truth, &d), LVEC_OK);
    sp->a0 = (double)(lvec_real)(sp->a0 * k / d.kappa0);
    assert_true(ch_init_f64(sp, &g_truth));
}

/*
 * The floor of a chain, measured and modelled. With a constant step every
 * anchor turns l by nearly the same angle phi = |Omega| dnu, so the rounding
 * of that rotation (eps relative, the same sign each time) adds up linearly:
 * over the chain, eps times the whole angle turned, |Omega| 2 pi revs; the
 * anomaly's own rounding telescopes (each nu is the next anchor's nu0) and
 * what is left of it walks at random, ~ eps pi sqrt(N). With
 * |Omega| = sqrt(1 + kappa0^2) <= 1 + |kappa0|:
 *   floor = (1 + |kappa0|) eps pi (revs + sqrt(N)).
 * The same model bounds the float chain against the double one (float's rate
 * rounded to eps over the horizon), with eps the float's. An L chain keeps
 * nothing of its past but the polhode: N = 1 and revs = 0 (only the last
 * anchor counts; measured against a fresh init there: bit-identical).
 * Measured ratios of the angle to the floor, 1e4 to 1e6 anchors, both
 * precisions: 0.0 to 1.2 (printed); the bar is 4.
 */
#define FLOOR_BAR 4.0

static double chain_floor(const chain_spec *sp, const chain_res *r, double eps)
{
    const double revs = sp->noisy ? 0.0 : fabs((double)r->revs);
    const double nn = sp->noisy ? 1.0 : (double)sp->n;
    return (1.0 + fabs(r->kappa0)) * eps * M_PI * (revs + sqrt(nn));
}

static void run_and_check(const char *name, const chain_spec *sp)
{
    chain_res r;
    double floor_chain, ratio;
    const int ok = run_chain_prec(sp, &r);
    if (!ok) {
        printf("    %s: failed at %s\n", name, r.why);
    }
    assert_true(ok);
    floor_chain = chain_floor(sp, &r, (double)EPS);
    ratio = r.angle / floor_chain;
    printf("    %s, %s, %ld anchors (%d orbits, kappa0 %.4g): max | |l|-1 | %.2f eps (diag l0_O), "
           "%.2f eps (prediction); %ld restores byte-identical; final vs %s %.3g rad = %.2f x floor "
           "%.3g\n",
           name, LVEC_DOUBLE ? "double" : "float", r.anchors, (int)r.revs, r.kappa0, r.dev_diag,
           r.dev_pred, r.restores, sp->noisy ? "fresh init at the last L" : "direct", r.angle, ratio,
           floor_chain);
    assert_int_equal(r.anchors, sp->n);
    assert_int_equal(r.restores, sp->n / 1000 + (sp->n % 1000 != 0));
    assert_true(r.dev_diag <= 4.0);
    assert_true(r.dev_pred <= 4.0);
    assert_true(ratio <= FLOOR_BAR);
#if !LVEC_DOUBLE
    {
        chain_res rd;
        const double floor_float = chain_floor(sp, &r, (double)FLT_EPSILON);
        double a;
        assert_true(run_chain_f64(sp, &rd));
        a = ch_angle(r.l, rd.l);
        printf("    %s, float chain vs the same chain in double: %.3g rad = %.2f x floor %.3g (the "
               "double chain: %.2f eps, %.2f eps; vs %s %.3g rad)\n",
               name, a, a / floor_float, floor_float, rd.dev_diag, rd.dev_pred,
               sp->noisy ? "fresh init" : "direct", rd.angle);
        assert_true(rd.dev_diag <= 4.0 && rd.dev_pred <= 4.0);
        assert_true(a <= FLOOR_BAR * floor_float);
    }
#endif
}

static int setup(void **unused)
{
    (void)unused;
    g_long = getenv("LVEC_TEST_LONG") != NULL && strcmp(getenv("LVEC_TEST_LONG"), "0") != 0;
    return 0;
}

static void test_epoch_demo(void **unused)
{
    chain_spec sp;
    (void)unused;
    demo_spec(&sp);
    run_and_check("reanchor_epoch daily, demo", &sp);
}

static void test_epoch_kappa_28_6(void **unused)
{
    chain_spec sp;
    (void)unused;
    demo_spec(&sp);
    sp.step = 7 * DAY;
    scale_kappa0(&sp, 28.6);
    run_and_check("reanchor_epoch weekly, kappa0 28.6", &sp);
}

static void test_l_noisy(void **unused)
{
    chain_spec sp;
    (void)unused;
    demo_spec(&sp);
    sp.noisy = 1;
    sp.noise = 1e-3;
    run_and_check("reanchor_l daily, noisy L", &sp);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_epoch_demo),
        cmocka_unit_test(test_epoch_kappa_28_6),
        cmocka_unit_test(test_l_noisy),
    };
    return cmocka_run_group_tests(tests, setup, NULL);
}
