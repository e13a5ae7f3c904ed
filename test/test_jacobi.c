/*
 * test_jacobi.c - sn, cn, dn by descending Landen (fsw/math/jacobi.c)
 * against an mpmath table (test/vectors/jacobi_vectors.h, 60 digits), the
 * inverse against the table's arguments, the algebraic identities on a
 * sweep, the trigonometric and hyperbolic limits (host libm), and m1 = 0.
 * The parameter is prepared as the module's caller (model/a1.c) does: m1
 * clamped to at least LVEC_REAL_MIN, the AGM of lvec_ellip_agm(1 - m1, m1);
 * a function of u is lvec_jacobi_theta at theta = u pi/(2K).
 * Built for f32 and f64; the kernels are static in the module's translation
 * unit, which this test includes.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>

#include "lvec_module.c"
#include "vectors/jacobi_vectors.h"

#define PI_D 3.14159265358979323846

/* Tolerances: about twice the measured maxima (printed by the tests). */
#if LVEC_DOUBLE
#define TOL_K 5e-16      /* relative */
#define TOL_F 8e-16      /* absolute / (1 + |u|), m1 >= 1e-8 */
#define TOL_F_SEP 4e-16  /* absolute / (1 + |u|), m1 < 1e-8 */
#define TOL_REL_CN 5e-13 /* relative cn at 0.1-1 % from K, m1 >= 1e-15 */
#define TOL_INV 2e-15    /* theta [rad] */
#define TOL_ID 2.5e-15
#else
#define TOL_K 2e-7
#define TOL_F 3e-7
#define TOL_F_SEP 3e-7
#define TOL_REL_CN 2.5e-4
#define TOL_INV 7e-7
#define TOL_ID 8e-7
#endif

static double wrap(double a)
{
    while (a > PI_D) a -= 2 * PI_D;
    while (a <= -PI_D) a += 2 * PI_D;
    return a;
}

/* The Landen moduli of m = 1 - m1, as the caller prepares them. */
static void prep(double m1, lvec_jacobi_prep *jp)
{
    lvec_real m1r = (lvec_real)m1, agm, s;
    if (m1r < LVEC_REAL_MIN) {
        m1r = LVEC_REAL_MIN; /* the caller's clamp */
    }
    lvec_ellip_agm(LVEC_R(1.0) - m1r, m1r, &agm, &s);
    lvec_jacobi_init((lvec_real)(1.0 - m1), m1r, agm, jp);
}

/* sn, cn, dn of u: theta = u pi/(2K) */
static void jac_u(const lvec_jacobi_prep *jp, lvec_real u, lvec_real *sn, lvec_real *cn,
                  lvec_real *dn)
{
    lvec_jacobi_theta(jp, u * jp->th_per_u, sn, cn, dn);
}

static void test_table(void **state)
{
    (void)state;
    double ek = 0, ef = 0, efs = 0, erc = 0, ei = 0;
    for (size_t i = 0; i < JACOBI_NVEC; i++) {
        const jacobi_vec *v = &jacobi_vectors[i];
        lvec_jacobi_prep jp;
        lvec_real sn, cn, dn;
        assert_true((lvec_real)v->m1 >= LVEC_REAL_MIN); /* every row without the clamp */
        prep(v->m1, &jp);
        double e = fabs((double)jp.K - v->K) / v->K;
        if (e > ek) ek = e;
        assert_true(e <= TOL_K);
        jac_u(&jp, (lvec_real)v->u, &sn, &cn, &dn);
        /* absolute error per unit of (1 + |u|): the argument's rounding, eps u,
         * moves the functions by up to eps u */
        e = fmax(fabs((double)sn - v->sn), fmax(fabs((double)cn - v->cn), fabs((double)dn - v->dn)));
        e /= 1.0 + fabs(v->u);
        if (v->m1 >= 1e-8) {
            if (e > ef) ef = e;
            if (e > TOL_F) {
                print_error("m1 %.3g u %.9g: sn %.17g/%.17g cn %.17g/%.17g dn %.17g/%.17g\n", v->m1,
                            v->u, (double)sn, v->sn, (double)cn, v->cn, (double)dn, v->dn);
                fail();
            }
        } else {
            if (e > efs) efs = e;
            assert_true(e <= TOL_F_SEP);
        }
        /* u within 0.1 to 1 % of K: cn is small there and must keep its relative
         * accuracy, up to the argument's own rounding (eps K / (K - u)) */
        double dk = fabs(fabs(v->u) / v->K - 1.0);
        if (dk < 0.011 && dk > 5e-4 && v->m1 >= 1e-15 && v->m1 < 1.0) {
            e = fabs((double)cn - v->cn) / fabs(v->cn);
            if (e > erc) erc = e;
            assert_true(e <= TOL_REL_CN);
        }
        /* inverse: theta of (sn, cn) vs pi u / (2K), modulo 2 pi */
        lvec_real th = lvec_jacobi_theta_inv(&jp, (lvec_real)v->sn, (lvec_real)v->cn);
        e = fabs(wrap((double)th - PI_D * v->u / (2.0 * v->K)));
        if (v->m1 >= 1e-8) {
            if (e > ei) ei = e;
            assert_true(e <= TOL_INV);
        }
        assert_true((double)th >= -PI_D - 1e-6 && (double)th <= PI_D + 1e-6);
    }
    print_message("jacobi table (%u rows): K rel %.2e, |f|/(1+|u|) %.2e (m1 >= 1e-8), %.2e (m1 < 1e-8), "
                  "cn rel at K %.2e, inverse %.2e rad\n",
                  (unsigned)JACOBI_NVEC, ek, ef, efs, erc, ei);
}

/* sn^2 + cn^2 = 1 and dn^2 + m sn^2 = 1 over a sweep of u and m */
static void test_identities(void **state)
{
    (void)state;
    static const double m1s[] = {1.0, 0.9, 0.3, 0.01, 1e-5, 1e-12, 1e-30};
    double emax = 0;
    for (size_t j = 0; j < sizeof m1s / sizeof m1s[0]; j++) {
        lvec_jacobi_prep jp;
        prep(m1s[j], &jp);
        for (int i = -400; i <= 400; i++) {
            lvec_real sn, cn, dn;
            lvec_jacobi_theta(&jp, (lvec_real)(i * (PI_D / 400.0)), &sn, &cn, &dn);
            double s = sn, c = cn, d = dn;
            double e1 = fabs(s * s + c * c - 1.0);
            double e2 = fabs(d * d + (1.0 - m1s[j]) * s * s - 1.0);
            emax = fmax(emax, fmax(e1, e2));
        }
    }
    print_message("identities: max %.2e\n", emax);
    assert_true(emax <= TOL_ID);
}

/* m = 0: sin, cos, 1; m1 -> 0: tanh, sech (libm), for |u| small against K */
static void test_limits(void **state)
{
    (void)state;
    lvec_jacobi_prep jp;
    double e0 = 0, e1 = 0;
    prep(1.0, &jp);
    assert_true(fabs((double)jp.K - PI_D / 2) <= TOL_K);
    for (int i = -50; i <= 50; i++) {
        double u = 0.07 * i;
        lvec_real sn, cn, dn;
        jac_u(&jp, (lvec_real)u, &sn, &cn, &dn);
        e0 = fmax(e0, fmax(fabs((double)sn - sin(u)), fmax(fabs((double)cn - cos(u)), fabs((double)dn - 1.0))));
    }
    prep(1e-30, &jp); /* K = 35.9; sn - tanh = O(m1 sinh^2 u) there */
    for (int i = -50; i <= 50; i++) {
        double u = 0.05 * i;
        lvec_real sn, cn, dn;
        jac_u(&jp, (lvec_real)u, &sn, &cn, &dn);
        e1 = fmax(e1, fmax(fabs((double)sn - tanh(u)),
                            fmax(fabs((double)cn - 1 / cosh(u)), fabs((double)dn - 1 / cosh(u)))));
    }
    print_message("limits: m = 0 %.2e, m1 = 1e-30 %.2e\n", e0, e1);
    assert_true(e0 <= TOL_F);
    assert_true(e1 <= TOL_F);
}

/* m1 = 0 (on a separatrix): clamped by the caller to LVEC_REAL_MIN, K finite
 * (the largest the build holds: ln(4/sqrt(REAL_MIN)), 45.1 / 355.6), and for
 * |u| << K the functions are tanh and sech. */
static void test_m1_zero(void **state)
{
    (void)state;
    lvec_jacobi_prep jp;
    lvec_real sn, cn, dn;
    prep(0.0, &jp);
    const double Kasy = log(4.0) - 0.5 * log((double)LVEC_REAL_MIN);
    print_message("m1 = 0 -> REAL_MIN: K %.17g (asymptote %.17g)\n", (double)jp.K, Kasy);
    assert_true(isfinite((double)jp.K) && fabs((double)jp.K - Kasy) <= TOL_K * Kasy);
    for (int i = -20; i <= 20; i++) {
        const double u = 0.1 * i;
        jac_u(&jp, (lvec_real)u, &sn, &cn, &dn);
        assert_true(fabs((double)sn - tanh(u)) <= TOL_F * (1.0 + fabs(u)));
        assert_true(fabs((double)cn - 1.0 / cosh(u)) <= TOL_F * (1.0 + fabs(u)));
        assert_true(fabs((double)dn - 1.0 / cosh(u)) <= TOL_F * (1.0 + fabs(u)));
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_table),
        cmocka_unit_test(test_identities),
        cmocka_unit_test(test_limits),
        cmocka_unit_test(test_m1_zero),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
