/*
 * test_phase.c - the fixed-point orbital phase (fsw/lvec_phase.c) against
 * long-double arithmetic, and the integer-time helpers at the int64 edges.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>

#include "lvec_phase.h"

/* the phase as a long double number of revolutions */
static long double phase_rev(uint64_t hi, uint64_t lo, int64_t dt)
{
    uint64_t frac;
    int64_t rev;
    long double f;
    (void)lo;
    lvec_phase_at(hi, lo, dt, &rev, &frac);
    f = (long double)frac / 18446744073709551616.0L;
    if (f >= 0.5L) {
        f -= 1.0L;
    }
    return (long double)rev + f;
}

static void test_rate_from_period(void **unused)
{
    /* 1 year [ns]; the rate must be 1e6/P to 2^-128 */
    static const uint64_t periods[] = {31558149764000000ull, 1000001ull, 86164090530000ull,
                                       (uint64_t)1 << 62, 3000000000ull};
    size_t i;
    (void)unused;
    for (i = 0; i < sizeof periods / sizeof periods[0]; i++) {
        uint64_t hi, lo;
        long double exact = 1.0e6L / (long double)periods[i];
        long double got;
        assert_true(lvec_phase_rate_period(periods[i], &hi, &lo));
        got = ((long double)hi + (long double)lo / 18446744073709551616.0L) / 18446744073709551616.0L;
        assert_true(fabsl(got / exact - 1.0L) < 1e-18L);
        /* after exactly one period of ms (when an integer), the phase is one revolution */
        if (periods[i] % 1000000u == 0u) {
            long double ph = phase_rev(hi, lo, (int64_t)(periods[i] / 1000000u));
            assert_true(fabsl(ph - 1.0L) < 1e-15L);
        }
    }
    {
        uint64_t hi = 7, lo = 7;
        assert_false(lvec_phase_rate_period(1000000u, &hi, &lo));
        assert_false(lvec_phase_rate_period(((uint64_t)1 << 62) + 1u, &hi, &lo));
        assert_false(lvec_phase_rate_period(0u, &hi, &lo));
        assert_true(hi == 7 && lo == 7);
    }
}

/* floor(1e6 2^128 / P) bit by bit (restoring division): the reference */
static void rate_bitwise(uint64_t period_ns, uint64_t *hi, uint64_t *lo)
{
    uint64_t r = 1000000u;
    int i;
    *hi = *lo = 0u;
    for (i = 0; i < 128; i++) {
        uint64_t bit;
        r <<= 1;
        bit = (r >= period_ns) ? 1u : 0u;
        if (bit != 0u) {
            r -= period_ns;
        }
        *hi = (*hi << 1) | (*lo >> 63);
        *lo = (*lo << 1) | bit;
    }
}

static void test_rate_period_exact(void **unused)
{
    /* the fast division must give exactly the 128-bit floor: edge periods
     * (every normalisation shift, digits near 2^32 multiples, the limits)
     * and 200000 random ones of every magnitude */
    static const uint64_t edge[] = {1000001ull, 1000002ull, 1999999ull, 2000000ull,
                                    4294967295ull, 4294967296ull, 4294967297ull,
                                    0xffffffff00000000ull >> 2, 0x3fffffffffffffffull,
                                    (uint64_t)1 << 62, 0x2000000080000001ull,
                                    0x20000000ffffffffull, 31558149764000000ull};
    uint64_t x = 0x9E3779B97F4A7C15ull;
    size_t i;
    int k;
    (void)unused;
    for (i = 0; i < sizeof edge / sizeof edge[0]; i++) {
        uint64_t hi, lo, rh, rl;
        assert_true(lvec_phase_rate_period(edge[i], &hi, &lo));
        rate_bitwise(edge[i], &rh, &rl);
        assert_true(hi == rh && lo == rl);
    }
    for (k = 0; k < 200000; k++) {
        uint64_t p, hi, lo, rh, rl;
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        p = x >> (1 + (k % 43)); /* 2^21 .. 2^63 */
        if (p <= 1000000u || p > ((uint64_t)1 << 62)) {
            continue;
        }
        assert_true(lvec_phase_rate_period(p, &hi, &lo));
        rate_bitwise(p, &rh, &rl);
        assert_true(hi == rh && lo == rl);
    }
}

static void test_phase_vs_long_double(void **unused)
{
    uint64_t hi, lo;
    lvec_real n = (lvec_real)(1.0 / 31558149764.0); /* [rev/ms] */
    long double rate;
    int64_t dt;
    int k;
    (void)unused;
    assert_true(lvec_phase_rate(n, &hi, &lo));
    rate = ((long double)hi + (long double)lo / 18446744073709551616.0L) / 18446744073709551616.0L;
    /* the fixed-point rate is the real rate to its own precision */
    assert_true(fabsl(rate / (long double)n - 1.0L) < 1e-18L);
    for (k = -2000; k <= 2000; k++) {
        long double want, got, d;
        dt = (int64_t)k * 473387237LL + (k % 7) * 1000003LL; /* +-30 years, odd offsets */
        want = rate * (long double)dt;
        got = phase_rev(hi, lo, dt);
        d = fabsl(got - want);
        assert_true(d < 1e-15L);
        /* the fraction is centred: |frac| <= 1/2 */
        assert_true(fabsl(got - roundl(got)) <= 0.5L);
    }
}

static void test_phase_angle(void **unused)
{
    static const double fr[] = {0.0, 0.25, -0.25, 0.4999999, -0.5, 1e-9, -1e-9, 0.125};
    size_t i;
    (void)unused;
    for (i = 0; i < sizeof fr / sizeof fr[0]; i++) {
        long double f = fr[i];
        uint64_t q = (uint64_t)(int64_t)llroundl(f * 18446744073709551616.0L);
        double a = (double)lvec_phase_angle(q);
        long double fq = (long double)(int64_t)q / 18446744073709551616.0L; /* f as stored */
        double want = (double)(fq * 6.283185307179586476925L);
        assert_true(fabs(a - want) <= 4.0 * (double)LVEC_EPS * fmax(fabs(want), 1e-300) + 1e-300);
        assert_true(a >= -3.1415926535897932 - 1e-6 && a < 3.1415926535897932 + 1e-6);
    }
}

static void test_time_diff_edges(void **unused)
{
    int64_t d = 42;
    (void)unused;
    assert_true(lvec_time_diff(INT64_MAX, 0, &d) && d == INT64_MAX);
    assert_false(lvec_time_diff(INT64_MAX, -1, &d));
    assert_false(lvec_time_diff(INT64_MIN, 1, &d));
    assert_false(lvec_time_diff(INT64_MIN, 0, &d)); /* INT64_MIN itself is refused */
    assert_true(lvec_time_diff(INT64_MIN + 1, 0, &d) && d == INT64_MIN + 1);
    assert_true(lvec_time_diff(-5, 7, &d) && d == -12);
    d = 42;
    assert_false(lvec_time_diff(0, INT64_MIN, &d));
    assert_true(d == 42);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_rate_from_period),
        cmocka_unit_test(test_rate_period_exact),
        cmocka_unit_test(test_phase_vs_long_double),
        cmocka_unit_test(test_phase_angle),
        cmocka_unit_test(test_time_diff_edges),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
