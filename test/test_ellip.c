/*
 * test_ellip.c - lvec_ellip_agm (fsw/math/ellip.c) against independent
 * truth: the tabulated K, E (test/vectors, scipy/Cephes), Legendre's
 * relation, the Maclaurin series of s = (K - E)/(m K), and the logarithmic
 * asymptote of K as m -> 1 (host libm). K and E are formed from the kernel's
 * outputs as its users form them, in the build's precision:
 * K = pi/(2 agm), E = K (1 - m s). Built for f32 and f64; the kernel is
 * static in the module's translation unit, which this test includes.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>

#include "lvec_module.c"
#include "vectors/ellip_vectors.h"

#define PI_D 3.14159265358979323846

/* Tolerances, relative, per precision: about twice the measured maximum
 * (measured values are printed by each test and listed in docs/polhode.md). */
#if LVEC_DOUBLE
#define TOL_K 5e-16
#define TOL_E_LOW 5e-16  /* m <= 0.9 */
#define TOL_E 5e-15      /* E = K (1 - m s) loses ~log2 K bits as m -> 1 */
#define TOL_LEG 5e-15
#define TOL_S 3e-16
#define TOL_ASY 1e-15  /* the log reference itself carries ~2e-16 */
#else
#define TOL_K 2.5e-7
#define TOL_E_LOW 2.5e-7
#define TOL_E 4e-6       /* at m1 = 1e-12: K eps ~ 2e-6 (m rounds to 1) */
#define TOL_LEG 2e-6
#define TOL_S 1.5e-7
#define TOL_ASY 4e-7
#endif

static double rel(double x, double ref) { return fabs(x - ref) / fabs(ref); }

/* K and E of m (complement m1 > 0) from the AGM kernel, in the build's precision. */
static void ke_of(lvec_real m, lvec_real m1, lvec_real *K, lvec_real *E)
{
    lvec_real agm, s;
    assert_true(m1 > LVEC_R(0.0));
    lvec_ellip_agm(m, m1, &agm, &s);
    *K = LVEC_PI_2 / agm;
    *E = *K * (LVEC_R(1.0) - m * s);
    assert_true(lvec_finite(*K) && lvec_finite(*E));
}

static void test_table(void **state)
{
    (void)state;
    double emax_k = 0.0, emax_e = 0.0, emax_el = 0.0;
    for (size_t i = 0; i < ELLIP_NVEC; i++) {
        const ellip_vec *v = &ellip_vectors[i];
        lvec_real K = -1, E = -1;
        ke_of((lvec_real)v->m, (lvec_real)v->m1, &K, &E);
        double ek = rel((double)K, v->K), ee = rel((double)E, v->E);
        if (ek > emax_k) emax_k = ek;
        if (ee > emax_e) emax_e = ee;
        if (v->m <= 0.9 && ee > emax_el) emax_el = ee;
        if (ek > TOL_K || ee > TOL_E || (v->m <= 0.9 && ee > TOL_E_LOW)) {
            print_error("m = %.17g: K %.17g (ref %.17g, rel %.2e), E %.17g (ref %.17g, rel %.2e)\n",
                        v->m, (double)K, v->K, ek, (double)E, v->E, ee);
            fail();
        }
    }
    print_message("table (%u rows): max rel err K %.2e, E %.2e (E at m <= 0.9: %.2e)\n",
                  (unsigned)ELLIP_NVEC, emax_k, emax_e, emax_el);
}

static void test_named_values(void **state)
{
    (void)state;
    lvec_real K, E;
    ke_of(LVEC_R(0.5), LVEC_R(0.5), &K, &E);
    assert_true(rel((double)K, 1.8540746773013719) <= TOL_K);
    assert_true(rel((double)E, 1.3506438810476755) <= TOL_E_LOW);
}

/* Legendre: E K' + E' K - K K' = pi/2, K' = K(1 - m). m on a uniform grid and
 * 1 - m = 2^-j near 1 (exact in both precisions). */
static void test_legendre(void **state)
{
    (void)state;
    double emax = 0.0;
    for (int i = 0; i < 64 + 40; i++) {
        lvec_real m, m1;
        if (i < 64) {
            m = (lvec_real)(i + 1) / LVEC_R(65.0);
            m1 = (lvec_real)(64 - i) / LVEC_R(65.0);
        } else {
            int j = i - 64 + 1; /* 1 .. 40 */
#if !LVEC_DOUBLE
            if (j > 23) break;
#endif
            m1 = (lvec_real)ldexp(1.0, -j);
            m = LVEC_R(1.0) - m1;
        }
        lvec_real K, E, Kp, Ep;
        ke_of(m, m1, &K, &E);
        ke_of(m1, m, &Kp, &Ep);
        double lhs = (double)E * (double)Kp + (double)Ep * (double)K - (double)K * (double)Kp;
        double e = rel(lhs, PI_D / 2.0);
        if (e > emax) emax = e;
        if (e > TOL_LEG) {
            print_error("Legendre at m = %.17g: %.17g (rel %.2e)\n", (double)m, lhs, e);
            fail();
        }
    }
    print_message("Legendre relation: max rel err %.2e\n", emax);
}

/* s = (K - E)/(m K) = 1/2 + m/16 + m^2/32 + 41 m^3/2048 + 59 m^4/4096 + O(m^5)
 * (coefficients from the hypergeometric series of K and E, exact rationals). */
static void test_s_series(void **state)
{
    (void)state;
    double emax = 0.0;
    lvec_real agm, s;
    lvec_ellip_agm(LVEC_R(0.0), LVEC_R(1.0), &agm, &s);
    assert_true(agm == LVEC_R(1.0) && s == LVEC_R(0.5)); /* exact at m = 0 */
    for (int j = 4; j <= 60; j++) {
        double md = ldexp(1.0, -j);
        lvec_real m = (lvec_real)md;
        lvec_real m1 = (lvec_real)(1.0 - md);
        lvec_ellip_agm(m, m1, &agm, &s);
        double ref = 0.5 + md * (1.0 / 16 + md * (1.0 / 32 + md * (41.0 / 2048 + md * 59.0 / 4096)));
        double trunc = md * md * md * md * md * 0.02; /* next term ~0.0111 m^5 */
        double e = fabs((double)s - ref);
        if (j >= 12 && e > emax) emax = e; /* truncation < 1e-20 there */
        if (e > TOL_S + trunc) {
            print_error("s at m = 2^-%d: %.17g, series %.17g\n", j, (double)s, ref);
            fail();
        }
    }
    print_message("s vs series, m = 2^-12 .. 2^-60: max abs err %.2e\n", emax);
}

/* m1 -> 0: K = L + m1 (L - 1)/4, E = 1 + m1 (L - 1/2)/2, L = ln(4/sqrt(m1)),
 * s = (K - E)/(m K). Checked down to the smallest normal: this also proves
 * that LVEC_AGM_ITER steps suffice there. */
static void test_near_one(void **state)
{
    (void)state;
    double emax_k = 0.0, emax_s = 0.0;
    int jmax = LVEC_DOUBLE ? 1022 : 126;
    for (int j = 30; j <= jmax + 1; j++) {
        lvec_real m1 = (j <= jmax) ? (lvec_real)ldexp(1.0, -j) : LVEC_REAL_MIN;
        double m1d = (double)m1;
        double Lg = log(4.0) - 0.5 * log(m1d);  /* ln(4/k'), A&S 17.3.26, 17.3.36 */
        double Kref = Lg + 0.25 * m1d * (Lg - 1.0); /* + O(m1^2 ln m1) */
        double Eref = 1.0 + 0.5 * m1d * (Lg - 0.5);
        double sref = (Kref - Eref) / ((1.0 - m1d) * Kref);
        lvec_real agm, s;
        lvec_ellip_agm(LVEC_R(1.0) - m1, m1, &agm, &s);
        double K = PI_D / 2.0 / (double)agm;
        double ek = rel(K, Kref), es = rel((double)s, sref);
        if (ek > emax_k) emax_k = ek;
        if (es > emax_s) emax_s = es;
        if (ek > TOL_ASY || es > TOL_ASY) {
            print_error("m1 = %g: K %.17g (asy %.17g), s %.17g (asy %.17g)\n", m1d, K, Kref,
                        (double)s, sref);
            fail();
        }
    }
    print_message("m1 = 2^-30 .. smallest normal: max rel err K %.2e, s %.2e\n", emax_k, emax_s);
}

static void test_m1_zero(void **state)
{
    (void)state;
    lvec_real agm = -1, s = -1;
    lvec_ellip_agm(LVEC_R(1.0), LVEC_R(0.0), &agm, &s);
    assert_true(agm == LVEC_R(0.0) && s == LVEC_R(1.0));
    /* m = 0 exactly: K = E = pi/2 (agm = 1, s = 1/2: test_s_series) */
    lvec_real K, E;
    ke_of(LVEC_R(0.0), LVEC_R(1.0), &K, &E);
    assert_true(rel((double)K, PI_D / 2) <= TOL_K && K == E);
}

/* s is a sum of positive terms: in (1/2, 1) and increasing in m. */
static void test_s_monotone(void **state)
{
    (void)state;
    lvec_real prev = LVEC_R(0.5);
    for (int i = 1; i < 1000; i++) {
        lvec_real m = (lvec_real)i / LVEC_R(1000.0);
        lvec_real agm, s;
        lvec_ellip_agm(m, (lvec_real)(1000 - i) / LVEC_R(1000.0), &agm, &s);
        assert_true(s >= prev && s < LVEC_R(1.0) && agm > LVEC_R(0.0) && agm < LVEC_R(1.0));
        prev = s;
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_table),      cmocka_unit_test(test_named_values),
        cmocka_unit_test(test_legendre),   cmocka_unit_test(test_s_series),
        cmocka_unit_test(test_near_one),   cmocka_unit_test(test_m1_zero),
        cmocka_unit_test(test_s_monotone),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
