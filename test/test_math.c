/*
 * test_math.c - the in-house math kernels (fsw/math/sincos.c, atan2.c and
 * the angle wrap of fsw/lvec_internal.h) against host libm.
 *
 * Truth: glibc's long double functions (sinl, cosl, atan2l), which are
 * independent of the kernels and far more precise than either build; for
 * the wrap, exact long double arithmetic. Every sweep asserts the error bound
 * documented in the kernel's file header and docs/math.md, and prints the
 * measured maximum. Run in the f32 and the f64 build. The kernels are static
 * in the module's translation unit: this test includes it.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <float.h>
#include <math.h>
#include <stdio.h>

#include "lvec_module.c"

#if LVEC_DOUBLE
#define MANT_BITS 53
#define TRUE_MIN 0x1p-1074 /* smallest subnormal (C99 has no DBL_TRUE_MIN) */
/* Documented bounds (ulp of the correctly rounded result; absolute) */
#define SINCOS_ULP_SMALL 0.8  /* |x| <= pi/4 */
#define SINCOS_ULP 1.0        /* |x| <= XMAX, plus SINCOS_ABS */
#define SINCOS_ABS 1e-26L
#define ATAN2_ULP 2.0
#else
#define MANT_BITS 24
#define TRUE_MIN 0x1p-149f
#define SINCOS_ULP_SMALL 0.8
#define SINCOS_ULP 1.0
#define SINCOS_ABS 3e-11L
#define ATAN2_ULP 2.0
#endif

/* 2 pi in two long double parts (40 + 64 bits), for references at large x. */
static const long double TWOPI_1L = 0x1.921fb54442p+2L;
static const long double TWOPI_2L = 0xd18469898cc51702p-102L;

/* Error of got against the exact ref in units of the last place of ref in the build's precision. */
static long double ulp_err(lvec_real got, long double ref)
{
    int e;
    (void)frexpl(ref, &e);
    long double ulp = ldexpl(1.0L, e - MANT_BITS);
    if (ref == 0.0L || ulp < (long double)TRUE_MIN) {
        ulp = (long double)TRUE_MIN;
    }
    return fabsl((long double)got - ref) / ulp;
}

/* Deterministic uniform numbers in [0, 1) (xorshift64*). */
static uint64_t rng_state = 0x9E3779B97F4A7C15ull;
static long double urand(void)
{
    rng_state ^= rng_state >> 12;
    rng_state ^= rng_state << 25;
    rng_state ^= rng_state >> 27;
    return (long double)((rng_state * 0x2545F4914F6CDD1Dull) >> 11) * 0x1p-53L;
}

static lvec_real to_real(long double v) { return (lvec_real)v; }

/* ---- sin / cos ------------------------------------------------------------ */

typedef struct {
    long double ulp_small; /* max ulp error, |x| <= pi/4 */
    long double ulp_big;   /* max ulp error where |result| >= 2^-8 */
    long double abs_max;   /* max absolute error */
    long double excess;    /* max of (absolute error - 1 ulp of the result) */
    long double bound;     /* max of error / documented bound */
    lvec_real worst;       /* where */
} sc_stats;

static void sc_check(lvec_real x, sc_stats *st)
{
    lvec_real s, c;
    lvec_sincos(x, &s, &c);
    const long double rs = sinl((long double)x);
    const long double rc = cosl((long double)x);
    const long double es = ulp_err(s, rs);
    const long double ec = ulp_err(c, rc);
    const long double as = fabsl((long double)s - rs);
    const long double ac = fabsl((long double)c - rc);
    if (fabsl((long double)x) <= 0.7853981633974483L) {
        if (es > st->ulp_small) st->ulp_small = es;
        if (ec > st->ulp_small) st->ulp_small = ec;
    }
    if (fabsl(rs) >= 0x1p-8L && es > st->ulp_big) st->ulp_big = es;
    if (fabsl(rc) >= 0x1p-8L && ec > st->ulp_big) st->ulp_big = ec;
    if (as - as / (es > 0 ? es : 1) > st->excess) st->excess = as - as / (es > 0 ? es : 1);
    if (ac - ac / (ec > 0 ? ec : 1) > st->excess) st->excess = ac - ac / (ec > 0 ? ec : 1);
    if (as > st->abs_max) st->abs_max = as;
    if (ac > st->abs_max) st->abs_max = ac;
    /* the documented bound: SINCOS_ULP ulp + SINCOS_ABS, as a multiple of itself */
    const long double bs = as / (SINCOS_ULP * (as / (es > 0 ? es : 1)) + SINCOS_ABS);
    const long double bc = ac / (SINCOS_ULP * (ac / (ec > 0 ? ec : 1)) + SINCOS_ABS);
    if (bs > st->bound) { st->bound = bs; st->worst = x; }
    if (bc > st->bound) { st->bound = bc; st->worst = x; }
}

static void test_sincos_sweep(void **state)
{
    (void)state;
    sc_stats st = {0, 0, 0, 0, 0, 0};
    const long double xmax = (long double)LVEC_SINCOS_XMAX;
    /* dense uniform sweep of the core interval and of the whole range */
    for (int i = -200000; i <= 200000; i++) {
        sc_check(to_real(0.8L * (long double)i / 200000.0L), &st);
    }
    for (int i = -400000; i <= 400000; i++) {
        sc_check(to_real(xmax * (long double)i / 400000.0L), &st);
    }
    /* log-spaced magnitudes, both signs */
    for (int i = 0; i < 200000; i++) {
        const long double m = powl(10.0L, -30.0L + 30.0L * urand()) * xmax;
        sc_check(to_real(m), &st);
        sc_check(to_real(-m), &st);
    }
    /* the floats nearest to multiples of pi/2 (worst case for the reduction) */
    const long double step = TWOPI_1L / 4.0L;
    for (long k = 1; (long double)k * step <= xmax; k += (k < 2000) ? 1 : 97) {
        const lvec_real x = to_real((long double)k * step + (long double)k * (TWOPI_2L / 4.0L));
        sc_check(x, &st);
#if LVEC_DOUBLE
        sc_check(nextafter(x, 0.0), &st);
        sc_check(nextafter(x, 2e6), &st);
#else
        sc_check(nextafterf(x, 0.0f), &st);
        sc_check(nextafterf(x, 2e6f), &st);
#endif
    }
    print_message("sincos: max %.3Lf ulp (|x|<=pi/4), %.3Lf ulp (|result|>=2^-8, |x|<=%g), "
                  "max abs err %.3Le\n",
                  st.ulp_small, st.ulp_big, (double)LVEC_SINCOS_XMAX, st.abs_max);
    print_message("sincos: max (abs err - 1 ulp): %.3Le\n", st.excess);
    print_message("sincos: worst error / documented bound = %.3Lf at x = %.17Lg\n", st.bound,
                  (long double)st.worst);
    assert_true(st.ulp_small <= SINCOS_ULP_SMALL);
    assert_true(st.bound <= 1.0L);
}

static void test_sincos_special(void **state)
{
    (void)state;
    lvec_real s, c;
    lvec_sincos(LVEC_R(0.0), &s, &c);
    assert_true(s == LVEC_R(0.0) && c == LVEC_R(1.0));
    lvec_sincos(-LVEC_R(0.0), &s, &c);
    assert_true(s == LVEC_R(0.0) && c == LVEC_R(1.0)); /* documented: sin(-0) = +0 */
    /* tiny: sin x = x, cos x = 1 exactly after rounding */
    lvec_sincos(LVEC_R(1e-20), &s, &c);
    assert_true(s == LVEC_R(1e-20) && c == LVEC_R(1.0));
    lvec_sincos(to_real(TRUE_MIN), &s, &c);
    assert_true(s == to_real(TRUE_MIN) && c == LVEC_R(1.0));
    /* pi/2 boundaries: cos(pi/2 rounded) = pi/2 - rounded(pi/2) */
    lvec_sincos(LVEC_PI_2, &s, &c);
    assert_true(s == LVEC_R(1.0));
    assert_true(ulp_err(c, cosl((long double)LVEC_PI_2)) <= 1.0L);
    lvec_sincos(-LVEC_PI, &s, &c);
    assert_true(c == LVEC_R(-1.0));
    assert_true(ulp_err(s, sinl(-(long double)LVEC_PI)) <= 1.0L);
    /* octant boundaries pi/4 +- 1 ulp */
    const lvec_real q = LVEC_PI / LVEC_R(4.0);
    const lvec_real qs[3] = {q, q * (LVEC_R(1.0) + LVEC_EPS), q * (LVEC_R(1.0) - LVEC_EPS)};
    for (int i = 0; i < 3; i++) {
        lvec_sincos(qs[i], &s, &c);
        assert_true(ulp_err(s, sinl((long double)qs[i])) <= 1.0L);
        assert_true(ulp_err(c, cosl((long double)qs[i])) <= 1.0L);
    }
    /* large within range */
    lvec_sincos(LVEC_SINCOS_XMAX, &s, &c);
    assert_true(ulp_err(s, sinl((long double)LVEC_SINCOS_XMAX)) <= 1.0L);
    assert_true(ulp_err(c, cosl((long double)LVEC_SINCOS_XMAX)) <= 1.0L);
    /* |x| > LVEC_SINCOS_XMAX, Inf and NaN are outside the kernel's domain:
     * every caller passes an argument reduced to a few turns, which the
     * module's own tests and the fuzzers (UBSan on the int32 conversion)
     * exercise. */
}

/* ---- atan2 ---------------------------------------------------------------- */

static long double atan2_max;
static lvec_real atan2_wy, atan2_wx;

/* a = atan2(y, x) from a kernel: finite, its error recorded */
static void at_record(lvec_real y, lvec_real x, lvec_real a)
{
    assert_true(lvec_finite(a));
    const long double e = ulp_err(a, atan2l((long double)y, (long double)x));
    if (e > atan2_max) {
        atan2_max = e;
        atan2_wy = y;
        atan2_wx = x;
    }
}

static void at_check(lvec_real y, lvec_real x)
{
    const lvec_real a = lvec_atan2(y, x);
    at_record(y, x, a);
    assert_true(lvec_abs(a) <= LVEC_PI);
}

static void test_atan2_sweep(void **state)
{
    (void)state;
    atan2_max = 0;
    /* all directions on circles of radius 1 and the whole exponent range */
    const long double lg_max = log10l((long double)LVEC_REAL_MAX) - 0.5L;
    for (int i = 0; i < 600000; i++) {
        const long double th = -3.14159265358979323846L + 6.28318530717958647693L * urand();
        const long double rho = (i < 200000) ? 1.0L : powl(10.0L, lg_max * (2.0L * urand() - 1.0L));
        at_check(to_real(rho * sinl(th)), to_real(rho * cosl(th)));
    }
    /* dense sweep of the ratio near the half-octant switch tan(pi/8) and near 1 */
    for (int i = -50000; i <= 50000; i++) {
        const long double t = 0.41421356237309504880L * (1.0L + 1e-3L * (long double)i / 50000.0L);
        at_check(to_real(t), LVEC_R(1.0));
        at_check(LVEC_R(1.0), to_real(t));
        const long double u = 1.0L + 1e-3L * (long double)i / 50000.0L;
        at_check(to_real(u), LVEC_R(-1.0));
    }
    /* huge and tiny ratios, independent exponents of y and x */
    for (int i = 0; i < 200000; i++) {
        const long double ey = lg_max * (2.0L * urand() - 1.0L);
        const long double ex = lg_max * (2.0L * urand() - 1.0L);
        const long double sy = (urand() < 0.5L) ? -1.0L : 1.0L;
        const long double sx = (urand() < 0.5L) ? -1.0L : 1.0L;
        at_check(to_real(sy * powl(10.0L, ey)), to_real(sx * powl(10.0L, ex)));
    }
    print_message("atan2: max %.3Lf ulp at (y, x) = (%.17Lg, %.17Lg)\n", atan2_max,
                  (long double)atan2_wy, (long double)atan2_wx);
    assert_true(atan2_max <= ATAN2_ULP);
}

static void test_atan2_special(void **state)
{
    (void)state;
    const lvec_real z = LVEC_R(0.0);
    /* zeros (documented: -0 acts as +0) */
    assert_true(lvec_atan2(z, z) == z && !signbit(lvec_atan2(z, z)));
    assert_true(lvec_atan2(z, -z) == z);
    assert_true(lvec_atan2(-z, z) == z);
    assert_true(lvec_atan2(-z, -z) == z);
    assert_true(lvec_atan2(z, LVEC_R(-1.0)) == LVEC_PI);
    assert_true(lvec_atan2(-z, LVEC_R(-1.0)) == LVEC_PI);
    assert_true(lvec_atan2(z, LVEC_R(1.0)) == z);
    assert_true(lvec_atan2(-z, LVEC_R(2.0)) == z);
    /* axes */
    assert_true(lvec_atan2(LVEC_R(1.0), z) == LVEC_PI_2);
    assert_true(lvec_atan2(LVEC_R(1.0), -z) == LVEC_PI_2);
    assert_true(lvec_atan2(LVEC_R(-3.0), z) == -LVEC_PI_2);
    assert_true(lvec_atan2(LVEC_R(-3.0), -z) == -LVEC_PI_2);
    /* all quadrants on the diagonals */
    const lvec_real q = LVEC_PI / LVEC_R(4.0);
    assert_true(ulp_err(lvec_atan2(LVEC_R(1.0), LVEC_R(1.0)), atan2l(1.0L, 1.0L)) <= 0.5L);
    assert_true(lvec_abs(lvec_atan2(LVEC_R(1.0), LVEC_R(1.0)) - q) <= LVEC_EPS);
    assert_true(ulp_err(lvec_atan2(LVEC_R(2.0), LVEC_R(-2.0)), atan2l(2.0L, -2.0L)) <= 0.5L);
    assert_true(ulp_err(lvec_atan2(LVEC_R(-5.0), LVEC_R(-5.0)), atan2l(-5.0L, -5.0L)) <= 0.5L);
    assert_true(ulp_err(lvec_atan2(LVEC_R(-7.0), LVEC_R(7.0)), atan2l(-7.0L, 7.0L)) <= 0.5L);
    /* extremes: no overflow, no NaN */
    const lvec_real big = LVEC_REAL_MAX, tiny = to_real(TRUE_MIN);
    const lvec_real ex[6] = {big, -big, tiny, -tiny, LVEC_REAL_MIN, -LVEC_REAL_MIN};
    atan2_max = 0;
    for (int i = 0; i < 6; i++) {
        for (int j = 0; j < 6; j++) {
            at_check(ex[i], ex[j]);
        }
        at_check(ex[i], z);
        at_check(z, ex[i]);
        at_check(ex[i], LVEC_R(1.0));
        at_check(LVEC_R(1.0), ex[i]);
    }
    assert_true(atan2_max <= ATAN2_ULP);
}

/* ---- atan2, upper half plane ---------------------------------------------- */

/* The domain of lvec_atan2_hp (fsw/math/atan2.c, docs/math.md): y >= 0 and
 * |x|, y up to a quarter of the largest finite number. */
#define HP_MAX (LVEC_REAL_MAX / LVEC_R(4.0))

static void hp_check(lvec_real y, lvec_real x)
{
    const lvec_real a = lvec_atan2_hp(y, x);
    at_record(y, x, a);
    assert_true(a >= LVEC_R(0.0) && a <= LVEC_PI);
}

static void test_atan2_hp(void **state)
{
    (void)state;
    atan2_max = 0;
    const long double lg_max = log10l((long double)HP_MAX);
    /* every direction of the upper half plane, radius 1 and the exponent range */
    for (int i = 0; i < 300000; i++) {
        const long double th = 3.14159265358979323846L * urand();
        const long double rho = (i < 100000) ? 1.0L : powl(10.0L, lg_max * (2.0L * urand() - 1.0L));
        hp_check(to_real(rho * sinl(th)), to_real(rho * cosl(th)));
    }
    /* the half-octant switch and the diagonals */
    for (int i = -20000; i <= 20000; i++) {
        const long double t = 0.41421356237309504880L * (1.0L + 1e-3L * (long double)i / 20000.0L);
        hp_check(to_real(t), LVEC_R(1.0));
        hp_check(LVEC_R(1.0), to_real(-t));
        hp_check(to_real(1.0L + 1e-3L * (long double)i / 20000.0L), LVEC_R(-1.0));
    }
    /* independent exponents */
    for (int i = 0; i < 100000; i++) {
        const long double ey = lg_max * (2.0L * urand() - 1.0L);
        const long double ex = lg_max * (2.0L * urand() - 1.0L);
        const long double sx = (urand() < 0.5L) ? -1.0L : 1.0L;
        hp_check(to_real(powl(10.0L, ey)), to_real(sx * powl(10.0L, ex)));
    }
    /* the ends of the domain */
    const lvec_real ex[5] = {HP_MAX, to_real(TRUE_MIN), LVEC_REAL_MIN, LVEC_R(1.0), LVEC_R(0.0)};
    for (int i = 0; i < 5; i++) {
        for (int j = 0; j < 5; j++) {
            if (ex[i] != LVEC_R(0.0) || ex[j] != LVEC_R(0.0)) {
                hp_check(ex[i], ex[j]);
                hp_check(ex[i], -ex[j]);
            }
        }
    }
    print_message("atan2_hp: max %.3Lf ulp at (y, x) = (%.17Lg, %.17Lg)\n", atan2_max,
                  (long double)atan2_wy, (long double)atan2_wx);
    assert_true(atan2_max <= ATAN2_ULP);
    /* zeros and axes as lvec_atan2 (-0 acts as +0) */
    assert_true(lvec_atan2_hp(LVEC_R(0.0), LVEC_R(0.0)) == LVEC_R(0.0));
    assert_true(lvec_atan2_hp(LVEC_R(0.0), LVEC_R(-2.0)) == LVEC_PI);
    assert_true(lvec_atan2_hp(-LVEC_R(0.0), LVEC_R(-2.0)) == LVEC_PI);
    assert_true(lvec_atan2_hp(LVEC_R(3.0), LVEC_R(0.0)) == LVEC_PI_2);
    assert_true(lvec_atan2_hp(LVEC_R(3.0), -LVEC_R(0.0)) == LVEC_PI_2);
}

/* ---- wrap ----------------------------------------------------------------- */

/* The real next to x towards +-inf (dir > 0 or < 0). */
static lvec_real step_real(lvec_real x, int dir)
{
#if LVEC_DOUBLE
    return nextafter(x, dir > 0 ? INFINITY : -INFINITY);
#else
    return nextafterf(x, dir > 0 ? INFINITY : -INFINITY);
#endif
}

/* lvec_wrap_pi (fsw/lvec_internal.h) maps [-3 pi, 3 pi) to [-pi, pi) with at
 * most one add of +-LVEC_2PI. That add is exact (|x| and 2 pi lie within a
 * factor 2 of each other), so the contract is: r is x, x - LVEC_2PI or
 * x + LVEC_2PI exactly (compared in long double, where these sums are exact)
 * and lies in [-LVEC_PI, LVEC_PI); only one of the three can. Against the
 * true 2 pi the result is then off by LVEC_2PI's own rounding, per turn. */
static long double wrap_max;
static long wrap_turns[3]; /* results with k = -1, 0, 1 turns removed */

static void wrap_check(lvec_real x)
{
    const long double two_pi = TWOPI_1L + TWOPI_2L;
    const lvec_real r = lvec_wrap_pi(x);
    const long double xl = (long double)x, rl = (long double)r, tp = (long double)LVEC_2PI;
    int k;
    assert_true(r >= -LVEC_PI && r < LVEC_PI);
    if (rl == xl) {
        k = 0;
    } else if (rl == xl - tp) {
        k = 1;
    } else {
        assert_true(rl == xl + tp);
        k = -1;
    }
    wrap_turns[k + 1]++;
    const long double e = fabsl(rl - (xl - (long double)k * two_pi));
    if (e > wrap_max) wrap_max = e;
}

static void test_wrap(void **state)
{
    (void)state;
    const long double pi3 = 3.0L * (long double)LVEC_PI; /* the domain's ends, exact */
    /* the smallest real >= -3 pi and the largest below 3 pi */
    lvec_real lo = to_real(-pi3), hi = to_real(pi3);
    if ((long double)lo < -pi3) lo = step_real(lo, 1);
    if ((long double)hi >= pi3) hi = step_real(hi, -1);
    wrap_max = 0;
    wrap_turns[0] = wrap_turns[1] = wrap_turns[2] = 0;
    for (int i = 0; i < 1000000; i++) {
        wrap_check(to_real(pi3 * (2.0L * urand() - 1.0L)));
    }
    /* tiny magnitudes, both signs */
    for (int i = 0; i < 10000; i++) {
        const lvec_real x = to_real(powl(10.0L, -30.0L * urand()));
        wrap_check(x);
        wrap_check(-x);
    }
    /* 2000 reals on either side of every edge: +-LVEC_PI, +-3 pi, 0, +-LVEC_2PI */
    const lvec_real edge[7] = {LVEC_PI, -LVEC_PI, lo, hi, LVEC_R(0.0), LVEC_2PI, -LVEC_2PI};
    for (int j = 0; j < 7; j++) {
        for (int dir = -1; dir <= 1; dir += 2) {
            lvec_real x = edge[j];
            for (int i = 0; i < 2000 && x >= lo && x <= hi; i++) {
                wrap_check(x);
                x = step_real(x, dir);
            }
        }
    }
    const long double bound = fabsl((long double)LVEC_2PI - (TWOPI_1L + TWOPI_2L)) + 1e-18L;
    print_message("wrap_pi on [-3 pi, 3 pi): %ld/%ld/%ld results with -1/0/+1 turns, "
                  "max err vs the true 2 pi %.3Le (LVEC_2PI's rounding %.3Le)\n",
                  wrap_turns[0], wrap_turns[1], wrap_turns[2], wrap_max, bound - 1e-18L);
    assert_true(wrap_turns[0] > 0 && wrap_turns[1] > 0 && wrap_turns[2] > 0);
    assert_true(wrap_max <= bound);
    /* named values */
    assert_true(lvec_wrap_pi(LVEC_R(0.0)) == LVEC_R(0.0));
    assert_true(lvec_wrap_pi(LVEC_R(1.0)) == LVEC_R(1.0));
    assert_true(lvec_wrap_pi(LVEC_PI) == -LVEC_PI);
    assert_true(lvec_wrap_pi(-LVEC_PI) == -LVEC_PI);
    assert_true(lvec_wrap_pi(LVEC_2PI) == LVEC_R(0.0));
    assert_true(lvec_wrap_pi(-LVEC_2PI) == LVEC_R(0.0));
    assert_true(lvec_wrap_pi(lo) >= -LVEC_PI && lvec_wrap_pi(hi) < LVEC_PI);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_sincos_sweep), cmocka_unit_test(test_sincos_special),
        cmocka_unit_test(test_atan2_sweep),  cmocka_unit_test(test_atan2_special),
        cmocka_unit_test(test_atan2_hp),     cmocka_unit_test(test_wrap),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
