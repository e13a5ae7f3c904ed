/*
 * test_kepler.c - lvec_kepler_nu against a long double reference.
 *
 * Truth: Kepler's equation solved by Newton's method in long double (started
 * at E = pi, where it converges monotonically since f'' = e sin E >= 0 on
 * [0, pi]) for the same rounded (M, e), and nu from tan(nu/2) =
 * sqrt((1+e)/(1-e)) tan(E/2) with libm's atan2l. The residual
 * |E - e sin E - M| is evaluated in long double with E recovered from the
 * returned cos nu, sin nu (tan(E/2) = sqrt((1-e)/(1+e)) tan(nu/2), with
 * tan(nu/2) = sin nu/(1 + cos nu) or (1 - cos nu)/sin nu, whichever is
 * well conditioned): the M for which the returned pair is exact.
 * The bounds of e <= 0.99 are those stated in docs/math.md; those of
 * 0.99 <= e <= 0.999 are this test's own (docs/math.md gives that range "for
 * information", from a sweep without the small |M|). The measured maxima are
 * printed. Run in the f32 and the f64 build; the solver is static in the
 * module's translation unit, which this test includes.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>

#include "lvec_module.c"

#define PI_L 3.14159265358979323846264338327950288L

#if LVEC_DOUBLE
#define RESID_MAX 1.5e-15L  /* |E - e sin E - M|, e <= 0.99 (measured 7.8e-16) */
#define NU_MAX 1.5e-14L     /* |nu - nu_ref| [rad], e <= 0.99 (9.7e-15) */
#define NU_MAX_E09 3.0e-15L /* e <= 0.9 (1.4e-15) */
#define CS_MAX 1.2e-14L     /* |cos_nu - cos nu_ref|, |sin_nu - sin nu_ref| (7.5e-15) */
#define NU_MAX_HIGH_E 1.2e-13L /* 0.99 <= e <= 0.999 (7.0e-14) */
#define CS_MAX_HIGH_E 1.0e-13L /* (5.3e-14) */
#else
#define RESID_MAX 6.0e-7L   /* measured 4.9e-7 */
#define NU_MAX 1.0e-5L      /* 5.9e-6 */
#define NU_MAX_E09 1.5e-6L  /* 8.2e-7 */
#define CS_MAX 1.0e-5L      /* 5.6e-6 */
#define NU_MAX_HIGH_E 1.2e-4L  /* 0.99 <= e <= 0.999 (6.9e-5) */
#define CS_MAX_HIGH_E 1.2e-4L  /* (6.6e-5) */
#endif

static long double kepler_E_ref(long double M, long double e)
{
    const long double m = fabsl(M);
    long double E = PI_L;
    for (int i = 0; i < 200; i++) { /* monotone Newton from the right */
        const long double d = (E - e * sinl(E) - m) / (1.0L - e * cosl(E));
        E -= d;
        if (fabsl(d) <= 1e-19L * (E > 1e-300L ? E : 1e-300L)) {
            break;
        }
    }
    return (M < 0) ? -E : E;
}

static long double nu_of_E(long double E, long double e)
{
    return 2.0L * atan2l(sqrtl(1.0L + e) * sinl(0.5L * E), sqrtl(1.0L - e) * cosl(0.5L * E));
}

typedef struct {
    long double resid, nu, nu_e09, cs;
    long double w_M, w_e;
} kstats;

static void k_check(lvec_real M, lvec_real e, kstats *st, long double *nu_out)
{
    lvec_real cn = LVEC_R(2.0), sn = LVEC_R(2.0);
    const lvec_real nu = lvec_kepler_nu(M, e, &cn, &sn);
    assert_true(lvec_finite(nu) && lvec_finite(cn) && lvec_finite(sn));
    assert_true(nu >= -LVEC_PI && nu <= LVEC_PI);
    const long double Ml = (long double)M, el = (long double)e;
    const long double nu_ref = nu_of_E(kepler_E_ref(Ml, el), el);
    /* E from the returned cos nu, sin nu, then the residual of Kepler's equation */
    const long double nul = (long double)nu, cl = (long double)cn, sl = (long double)sn;
    const long double k = sqrtl((1.0L - el) / (1.0L + el));
    const long double E = (cl >= 0.0L) ? 2.0L * atan2l(k * sl, 1.0L + cl)
                                       : 2.0L * atan2l(k * (1.0L - cl) * (sl < 0 ? -1.0L : 1.0L),
                                                       fabsl(sl));
    const long double res = fabsl(remainderl(E - el * sinl(E) - Ml, 2.0L * PI_L)); /* E = +-pi alike */
    const long double dnu = fabsl(nul - nu_ref);
    const long double dcs = fmaxl(fabsl((long double)cn - cosl(nu_ref)),
                                  fabsl((long double)sn - sinl(nu_ref)));
    if (res > st->resid) st->resid = res;
    if (dnu > st->nu) {
        st->nu = dnu;
        st->w_M = Ml;
        st->w_e = el;
    }
    if (el <= 0.9L && dnu > st->nu_e09) st->nu_e09 = dnu;
    if (dcs > st->cs) st->cs = dcs;
    if (nu_out) *nu_out = nul;
}

static void sweep(long double e_lo, long double e_hi, int ne, int nm, kstats *st)
{
    for (int ie = 0; ie <= ne; ie++) {
        const lvec_real e = (lvec_real)(e_lo + (e_hi - e_lo) * (long double)ie / (long double)ne);
        long double prev = -10.0L;
        for (int im = 0; im < nm; im++) {
            const lvec_real M = (lvec_real)(-PI_L + 2.0L * PI_L * (long double)im / (long double)nm);
            if ((long double)M >= PI_L) continue;
            long double nu;
            k_check(M, e, st, &nu);
            assert_true(nu >= prev); /* monotone in M */
            prev = nu;
        }
        /* small |M| on a log scale, both signs */
        for (int k = 0; k < 400; k++) {
            const lvec_real M = (lvec_real)powl(10.0L, -30.0L + 30.0L * (long double)k / 400.0L);
            k_check(M, e, st, NULL);
            k_check(-M, e, st, NULL);
        }
    }
}

static void test_kepler_sweep(void **state)
{
    (void)state;
    kstats st = {0, 0, 0, 0, 0, 0};
    sweep(0.0L, 0.99L, 198, 4000, &st);
    print_message("kepler (ITER=%d), e <= 0.99: max residual %.3Le, max |nu err| %.3Le rad "
                  "(at M=%.9Lg e=%.4Lg), e <= 0.9: %.3Le rad, max cos/sin nu err %.3Le\n",
                  LVEC_KEPLER_ITER, st.resid, st.nu, st.w_M, st.w_e, st.nu_e09, st.cs);
    assert_true(st.resid <= RESID_MAX);
    assert_true(st.nu <= NU_MAX);
    assert_true(st.nu_e09 <= NU_MAX_E09);
    assert_true(st.cs <= CS_MAX);
}

/* 0.99 <= e <= 0.999, the same sweep (uniform and small |M|): the residual
 * keeps the bound of e <= 0.99; nu near perihelion is conditioned by
 * dnu/dM = sqrt((1+e)/(1-e)^3) (4.5e4 at e = 0.999), so nu and its cosine and
 * sine have bars of their own, about 1.7x the measured maxima. */
static void test_kepler_high_e(void **state)
{
    (void)state;
    kstats st = {0, 0, 0, 0, 0, 0};
    sweep(0.99L, 0.999L, 18, 4000, &st);
    print_message("kepler 0.99 <= e <= 0.999: max residual %.3Le, max |nu err| %.3Le rad "
                  "(at M=%.9Lg e=%.4Lg), max cos/sin nu err %.3Le\n",
                  st.resid, st.nu, st.w_M, st.w_e, st.cs);
    assert_true(st.resid <= RESID_MAX);
    assert_true(st.nu <= NU_MAX_HIGH_E);
    assert_true(st.cs <= CS_MAX_HIGH_E);
}

static void test_kepler_special(void **state)
{
    (void)state;
    lvec_real cn, sn;
    /* e = 0: nu = M */
    for (int i = -1000; i < 1000; i++) {
        const lvec_real M = (lvec_real)(PI_L * (long double)i / 1000.0L);
        const lvec_real nu = lvec_kepler_nu(M, LVEC_R(0.0), &cn, &sn);
        assert_true(fabsl((long double)nu - (long double)M) <= 4.0L * (long double)LVEC_EPS);
        assert_true(fabsl((long double)cn - cosl((long double)M)) <= 4.0L * (long double)LVEC_EPS);
        assert_true(fabsl((long double)sn - sinl((long double)M)) <= 4.0L * (long double)LVEC_EPS);
    }
    /* perihelion and aphelion */
    const lvec_real e = LVEC_R(0.7);
    assert_true(lvec_kepler_nu(LVEC_R(0.0), e, &cn, &sn) == LVEC_R(0.0));
    assert_true(cn == LVEC_R(1.0) && sn == LVEC_R(0.0));
    /* M = -LVEC_PI (in float slightly beyond -pi): nu = -pi to the sweep's accuracy */
    const lvec_real na = lvec_kepler_nu(-LVEC_PI, e, &cn, &sn);
    assert_true(fabsl((long double)na + PI_L) <= NU_MAX_E09);
    assert_true(fabsl((long double)cn + 1.0L) <= CS_MAX && fabsl((long double)sn) <= CS_MAX);
    /* odd in M */
    for (int i = 1; i < 100; i++) {
        const lvec_real M = (lvec_real)(3.0L * (long double)i / 100.0L);
        lvec_real c2, s2;
        const lvec_real a = lvec_kepler_nu(M, LVEC_R(0.95), &cn, &sn);
        const lvec_real b = lvec_kepler_nu(-M, LVEC_R(0.95), &c2, &s2);
        assert_true(a == -b && cn == c2 && sn == -s2);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_kepler_sweep),
        cmocka_unit_test(test_kepler_high_e),
        cmocka_unit_test(test_kepler_special),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
