/*
 * test_phase.c - the fixed-point orbital phase (fsw/orbit/phase.c) against
 * long-double arithmetic, the whole-orbit turns (lvec_turn_q64,
 * lvec_turn_frac) against exact 128-bit integer arithmetic, and the
 * integer-time helpers at the int64 edges, and the attitude's phase helpers
 * (lvec_phase_frac, lvec_sincos_turn). The functions are static in the
 * module's translation unit, which this test includes.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>

#include "lvec_module.c"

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
        uint64_t hi = 0u, lo = 0u; /* written on success only */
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
        uint64_t hi = 0u, lo = 0u, rh, rl;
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

/* ---- whole-orbit turns ------------------------------------------------------ */

/* Exact truth: 128-bit integers (a GCC extension; __extension__ keeps
 * -Wpedantic quiet). A fraction of a turn phi in [0, 1) whose bits all lie at
 * or above 2^-128 is held exactly as A = phi 2^128. */
__extension__ typedef unsigned __int128 u128;

#define TWO64L 18446744073709551616.0L

/* Q0.128 turns, taken as signed, in [-1/2, 1/2) as long double (rounds at 2^-64 relative). */
static long double q128_turns(u128 p)
{
    const u128 half = (u128)1 << 127;
    if (p >= half) {
        const u128 m = (u128)0 - p;
        return -((long double)(uint64_t)(m >> 64) + (long double)(uint64_t)m / TWO64L) / TWO64L;
    }
    return ((long double)(uint64_t)(p >> 64) + (long double)(uint64_t)p / TWO64L) / TWO64L;
}

/* |a - b| taken modulo whole turns */
static long double turn_dist(long double a, long double b)
{
    long double d = a - b;
    d -= roundl(d);
    return fabsl(d);
}

/*
 * lvec_turn_q64(f) is frac(f) truncated to Q0.64, exactly; lvec_turn_frac(dN, q)
 * is frac(dN f) in [-1/2, 1/2] from the exact product dN q mod 2^64. Its error
 * against the exact frac(dN f) is then |dN| times the truncation of f (zero
 * for every float f here and for the double f with no bits below 2^-64; below
 * 2^-64 otherwise) plus the rounding of the result to a real, which keeps
 * full relative precision near 0 in double: EPS |t| + 2^-56, and in float
 * the truncation to the high word as well (OUT_TRUNC, 2^-32 turn). Asserted per point, and the excess over the result's own
 * rounding: below 2^-32 turn (float) and 2^-60 (double) where f is exact in
 * Q0.64, below 1e6 2^-64 = 2^-44 for the double f that are not. (A fixed
 * absolute bar of 2^-32 / 2^-60 on the result itself would lie below the
 * precision's resolution of a result near 1/2: ulp 2^-24 / 2^-53.)
 * Between dN and dN + 1 the result steps by frac(f) as held, up to the two
 * roundings, and exactly (as every result) where f has few bits.
 */
/* The float build forms its result from the high word of dN f mod 2^64
 * only (a 2^-32 turn truncation, 3.0e-4 arcsec, far below float's own
 * rounding of the angle); the double build uses all 64 bits. */
#define OUT_TRUNC (LVEC_DOUBLE ? 0.0L : 0x1p-32L)
static void test_turn_frac(void **unused)
{
    static const double fs[] = {1e-10, 3e-12, 1.2345678e-3, 0.4999999, 0.5123456789,
                                0.9999999, 1000.123456789, 1999.87654321,
                                /* dyadic, few bits: every result exact */
                                1000.375, 0.25, 0.5, 0x1p-30, 0.5 + 0x1p-20};
    const int n_exact = 5;
    const int n_f = (int)(sizeof fs / sizeof fs[0]);
    int32_t dns[64];
    int n_dn = 0;
    long double worst_ratio = 0.0L, worst_abs = 0.0L;
    long double excess_exact = 0.0L, excess_trunc = 0.0L; /* over the result's rounding */
    uint32_t x = 2463534242u;
    (void)unused;
    {
        static const int32_t fixed[] = {0, 1, 2, 3, 10, 1000, 4097, 65536, 123457, 999999, 1000000};
        for (size_t i = 0; i < sizeof fixed / sizeof fixed[0]; i++) {
            dns[n_dn++] = fixed[i];
            if (fixed[i] != 0) dns[n_dn++] = -fixed[i];
        }
        while (n_dn < 64) { /* and some pseudo-random ones in [-1e6, 1e6] */
            x ^= x << 13;
            x ^= x >> 17;
            x ^= x << 5;
            dns[n_dn++] = (int32_t)(x % 2000001u) - 1000000;
        }
    }
    for (int i = 0; i < n_f; i++) {
        const lvec_real f = (lvec_real)fs[i];
        const bool exact = i >= n_f - n_exact;
        /* phi = frac(f) exactly in long double, then A = phi 2^128 (all bits above 2^-128) */
        const long double fl = (long double)f;
        const long double phi = fl - floorl(fl);
        const long double a_ld = ldexpl(phi, 128);
        assert_true(floorl(a_ld) == a_ld);
        const u128 A = (u128)a_ld;
        const uint64_t q = lvec_turn_q64(f);
        /* the Q0.64 of f is frac(f) truncated, to the bit */
        assert_true(q == (uint64_t)(A >> 64));
        const long double trunc = (long double)(uint64_t)A / TWO64L / TWO64L; /* phi - q 2^-64 */
        const long double qc = q128_turns((u128)q << 64); /* frac(f) as held, centred */
        if (exact) {
            assert_true(trunc == 0.0L);
        }
        for (int j = 0; j < n_dn; j++) {
            const int32_t dN = dns[j];
            const long double t_ex = q128_turns((u128)(__extension__(__int128)dN) * A);
            const lvec_real t = lvec_turn_frac(dN, q);
            const long double err = turn_dist((long double)t, t_ex);
            const long double fix = fabsl((long double)dN) * trunc; /* the fixed-point part */
            const long double bound = fix + (long double)LVEC_EPS * fabsl(t_ex) + 0x1p-56L + OUT_TRUNC;
            assert_true(t >= LVEC_R(-0.5) && t <= LVEC_R(0.5));
            if (err > bound) {
                print_error("f %.17g dN %d: frac %.21Lg, exact %.21Lg (err %.3Le > %.3Le)\n",
                            (double)f, (int)dN, (long double)t, t_ex, err, bound);
                fail();
            }
            if (err / bound > worst_ratio) worst_ratio = err / bound;
            if (err > worst_abs) worst_abs = err;
            {
                const long double ex = fmaxl(err - (long double)LVEC_EPS * fabsl(t_ex) - OUT_TRUNC, 0.0L);
                if (trunc == 0.0L) {
                    excess_exact = fmaxl(excess_exact, ex);
                } else {
                    excess_trunc = fmaxl(excess_trunc, ex);
                }
            }
            /* the step to dN + 1 is frac(f) as held, up to the two roundings */
            const lvec_real t1 = lvec_turn_frac(dN + 1, q);
            const long double step = turn_dist((long double)t1 - (long double)t, qc);
            assert_true(step <= (long double)LVEC_EPS * (fabsl((long double)t) + fabsl((long double)t1)) +
                                    0x1p-55L + 2.0L * OUT_TRUNC);
            if (exact) { /* few bits: no rounding anywhere */
                assert_true((long double)t == t_ex || turn_dist((long double)t, t_ex) == 0.0L);
                assert_true(step == 0.0L);
            }
        }
    }
    print_message("turns: %d reals x %d dN (|dN| <= 1e6): max error %.3Le turn, max error / bound %.3Lf; "
                  "beyond the result's rounding: %.3Le (f exact in Q0.64), %.3Le (f truncated)\n",
                  n_f, n_dn, worst_abs, worst_ratio, excess_exact, excess_trunc);
    assert_true(excess_exact <= (LVEC_DOUBLE ? 0x1p-60L : 0x1p-32L));
    assert_true(excess_trunc <= 0x1p-44L);
#if !LVEC_DOUBLE
    /* tiny f: below the 2^-32 turn resolution of the float result, which
     * truncates toward -inf (so +dN gives 0 and -dN gives -2^-32) */
    assert_true(lvec_turn_frac(1, lvec_turn_q64(1e-10f)) == 0.0f);
    assert_true(lvec_turn_frac(-1, lvec_turn_q64(1e-10f)) == -0x1p-32f);
#endif
}

/* The attitude's phase helpers: lvec_phase_frac gives lvec_phase_at's
 * fraction bit for bit (rates with and without a low word, both signs of
 * dt), and lvec_sincos_turn the sine and cosine of the turn fraction to the
 * kernel's error plus, in float, the 2^-32 turn it keeps. */
static void test_phase_frac_sincos_turn(void **unused)
{
    static const uint64_t his[] = {0x0000000123456789ull, 0x00ABCDEF01234567ull, 0x7FFFFFFFFFFFFFFFull, 1ull};
    static const uint64_t los[] = {0u, 0x8000000000000001ull, 0xFFFFFFFFFFFFFFFFull};
    static const int64_t dts[] = {0, 1, -1, 86400000, -86400000, 1099511627776ll, -3155760000000ll,
                                  INT64_MAX, INT64_MIN + 1};
    static const uint64_t fs[] = {0u, 1u, (uint64_t)1 << 61, ((uint64_t)1 << 61) - 1u, (uint64_t)1 << 62,
                                  (uint64_t)1 << 63, 3ull << 62, (7ull << 61) + 5u, UINT64_MAX,
                                  0x123456789ABCDEF0ull, 0xFEDCBA9876543210ull};
    const long double tol = LVEC_DOUBLE ? 4e-16L : 2.5e-7L;
    long double worst = 0.0L;
    size_t i, j, k;
    (void)unused;
    for (i = 0; i < sizeof his / sizeof his[0]; i++) {
        for (j = 0; j < sizeof los / sizeof los[0]; j++) {
            for (k = 0; k < sizeof dts / sizeof dts[0]; k++) {
                uint64_t frac;
                int64_t rev;
                lvec_phase_at(his[i], los[j], dts[k], &rev, &frac);
                assert_true(lvec_phase_frac(his[i], los[j], dts[k]) == frac);
            }
        }
    }
    for (i = 0; i < sizeof fs / sizeof fs[0] + 200u; i++) {
        /* the listed edges, then a deterministic sweep of the circle */
        const uint64_t f = (i < sizeof fs / sizeof fs[0]) ? fs[i] : (uint64_t)i * 0x9E3779B97F4A7C15ull;
        const long double a = 6.28318530717958647692528676655900577L * ((long double)f / 18446744073709551616.0L);
        lvec_real s, c;
        lvec_sincos_turn(f, &s, &c);
        worst = fmaxl(worst, fmaxl(fabsl((long double)s - sinl(a)), fabsl((long double)c - cosl(a))));
    }
    print_message("sincos_turn: largest error %.3Le (bound %.1Le)\n", worst, tol);
    assert_true(worst <= tol);
    {
        lvec_real s, c;
        lvec_sincos_turn(0u, &s, &c);
        assert_true(s == LVEC_R(0.0) && c == LVEC_R(1.0));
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
        cmocka_unit_test(test_turn_frac),
        cmocka_unit_test(test_phase_frac_sincos_turn),
        cmocka_unit_test(test_time_diff_edges),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
