/*
 * test_batch.c - lvec_*_predict_batch against lvec_*_predict: the same l_O
 * bit for bit at every time (a0 and a1 states, low and high eccentricity,
 * spread and edge times), the same status for every time at the edges of the
 * module's range (the +-1e6 revolutions from the anchor, int32 revolution
 * numbers, int64 time differences), and on every refusal the output and the
 * state untouched. Runs in the f32 and f64 builds (no timing here: make bench).
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <string.h>

#include "lvec_test.h"

#define AU 1.495978707e11
#define YEAR_MS 31557600000LL /* Julian year [ms] */
#define NT 1200

static const lvec_real w_B[3] = {LVEC_R(0.05), LVEC_R(0.02), LVEC_R(0.3)};
static const lvec_real q_BO[4] = {LVEC_R(0.9238795), LVEC_R(0.0), LVEC_R(0.3826834), LVEC_R(0.0)};

/* A heliocentric body; a1 and e as given. */
static void make_state(lvec_state *st, double a1, double e, lvec_time_t t0)
{
    lvec_cfg c;
    assert_int_equal(lvec_cfg_defaults(&c), LVEC_OK);
    c.inertia_B[0] = LVEC_R(2000.0);
    c.inertia_B[1] = LVEC_R(1500.0);
    c.inertia_B[2] = LVEC_R(1000.0);
    c.a0 = LVEC_R(2.3e-5);
    c.a1 = (lvec_real)a1;
    c.r0 = (lvec_real)AU;
    c.mu = LVEC_R(1.32712440018e20);
    c.p = (lvec_real)(AU * (1.0 - e * e));
    c.e = (lvec_real)e;
    c.t_peri = -3 * YEAR_MS;
    assert_int_equal(lvec_init_omega(st, &c, w_B, q_BO, t0), LVEC_OK);
}

/* A fast orbit (p = 1e6 m, mu = 1e25, e = 0.3: a period of FAST_P_MS), anchored at t0. */
#define FAST_P_MS 2.28887 /* 2 pi sqrt(p^3 / mu) / (1 - e^2)^1.5 [ms] */
static void make_fast(lvec_state *st, lvec_time_t t0)
{
    lvec_cfg c;
    assert_int_equal(lvec_cfg_defaults(&c), LVEC_OK);
    c.inertia_B[0] = LVEC_R(2000.0);
    c.inertia_B[1] = LVEC_R(1500.0);
    c.inertia_B[2] = LVEC_R(1000.0);
    c.a0 = LVEC_R(0.0);
    c.r0 = LVEC_R(1.0e6);
    c.mu = LVEC_R(1.0e25);
    c.p = LVEC_R(1.0e6);
    c.e = LVEC_R(0.3);
    c.t_peri = 0;
    assert_int_equal(lvec_init_omega(st, &c, w_B, q_BO, t0), LVEC_OK);
}

static uint64_t lcg(uint64_t *s)
{
    *s = *s * 6364136223846793005ULL + 1442695040888963407ULL;
    return *s >> 11;
}

/* Times within +-span_ms of t0: pseudo-random, with t0 itself and its neighbours. */
static void spread_times(lvec_time_t *t, size_t n, lvec_time_t t0, int64_t span_ms, uint64_t seed)
{
    size_t i;
    for (i = 0; i < n; i++) {
        t[i] = t0 + (int64_t)(lcg(&seed) % (uint64_t)(2 * span_ms + 1)) - span_ms;
    }
    t[0] = t0;
    t[1] = t0 + 1;
    t[2] = t0 - 1;
}

/* Each l_O[i] is bit for bit lvec_predict's, for the n times and for the first
 * n - 5 (a last block of 8 cut short); nothing past them is written. */
static void expect_same(const lvec_state *st, const lvec_time_t *t, size_t n)
{
    static lvec_real l[NT][3];
    size_t i, ok = 0, k;
    assert_true(n <= NT && n > 5u);
    for (k = 0; k < 2; k++) {
        const size_t m = (k == 0) ? n : n - 5u;
        memset(l, 0xA5, sizeof l);
        assert_int_equal(lvec_predict_batch(st, t, m, l), LVEC_OK);
        for (i = 0; i < m; i++) {
            lvec_out o;
            assert_int_equal(lvec_predict(st, t[i], &o), LVEC_OK);
            assert_memory_equal(l[i], o.l_O, sizeof l[i]);
            ok += (l[i][0] * l[i][0] + l[i][1] * l[i][1] + l[i][2] * l[i][2] > LVEC_R(0.5));
        }
        for (; i < NT; i++) {
            const uint8_t *b = (const uint8_t *)(const void *)l[i];
            assert_true(b[0] == 0xA5u && b[sizeof l[i] - 1u] == 0xA5u);
        }
    }
    assert_int_equal(ok, 2u * n - 5u);
}

static void same_a0(void **state)
{
    static lvec_time_t t[NT];
    lvec_state st;
    (void)state;
    make_state(&st, 0.0, 0.0167, 5 * YEAR_MS);
    spread_times(t, NT, 5 * YEAR_MS, 30 * YEAR_MS, 1u);
    expect_same(&st, t, NT);
    make_state(&st, 0.0, 0.9, -7 * YEAR_MS);
    spread_times(t, NT, -7 * YEAR_MS, 500 * YEAR_MS, 2u);
    expect_same(&st, t, NT);
    make_state(&st, 0.0, 0.0, 0);
    spread_times(t, NT, 0, 9000LL * YEAR_MS, 3u); /* close to the 1e6-revolution edge */
    expect_same(&st, t, NT);
}

static void same_a1(void **state)
{
    static lvec_time_t t[NT];
    lvec_state st;
    (void)state;
    make_state(&st, 4.6e-5, 0.0167, 2 * YEAR_MS);
    assert_true((lvec_test_diag(&st).flags & LVEC_FLAG_A1) != 0u);
    spread_times(t, NT, 2 * YEAR_MS, 40 * YEAR_MS, 4u);
    expect_same(&st, t, NT);
    make_state(&st, -3.0e-5, 0.6, 0);
    spread_times(t, NT, 0, 100 * YEAR_MS, 5u);
    expect_same(&st, t, NT);
}

/* Every time one ms apart across a perihelion and an aphelion (where Kepler may
 * give +pi, the next revolution's -pi). */
static void same_at_apsides(void **state)
{
    static lvec_time_t t[NT];
    lvec_state st;
    lvec_out o;
    size_t i;
    (void)state;
    make_fast(&st, 1000);
    assert_int_equal(lvec_predict(&st, 1000, &o), LVEC_OK);
    for (i = 0; i < NT; i++) {
        t[i] = 1000 + 40 + (lvec_time_t)i; /* about twenty orbits, ms steps */
    }
    expect_same(&st, t, NT);
}

/* The status of the batch of times t[0..n-1] and of each one alone agree with
 * lvec_predict's; on a refusal the output is untouched. Returns how many of
 * the times lvec_predict refused. */
static size_t expect_statuses(const lvec_state *st, const lvec_time_t *t, size_t n)
{
    static lvec_real l[NT][3], fill[NT][3];
    size_t i, bad = 0;
    lvec_status first = LVEC_OK;
    assert_true(n <= NT);
    memset(fill, 0xA5, sizeof fill);
    for (i = 0; i < n; i++) {
        lvec_out o;
        lvec_real one[1][3];
        const lvec_status rs = lvec_predict(st, t[i], &o);
        memset(one, 0xA5, sizeof one);
        assert_int_equal(lvec_predict_batch(st, &t[i], 1u, one), rs);
        if (rs == LVEC_OK) {
            assert_memory_equal(one[0], o.l_O, sizeof one[0]);
        } else {
            assert_memory_equal(one, fill, sizeof one);
            bad++;
            first = (first == LVEC_OK) ? rs : first;
        }
    }
    memcpy(l, fill, sizeof l);
    assert_int_equal(lvec_predict_batch(st, t, n, l), first);
    if (first != LVEC_OK) {
        assert_memory_equal(l, fill, sizeof l);
    }
    return bad;
}

/* Times of the revolutions at rev0 +- 1e6: every ms around the two aphelia that
 * bound the accepted range, and a spread over the revolutions either side. */
static void edge_drev(void **state)
{
    static lvec_time_t t[NT];
    lvec_state st;
    lvec_out o;
    const lvec_time_t t0 = 500;
    const double P = FAST_P_MS;
    size_t i, k, bad = 0;
    (void)state;
    make_fast(&st, t0);
    assert_int_equal(lvec_predict(&st, t0, &o), LVEC_OK);
    for (k = 0; k < 2; k++) {
        /* the first time refused beyond rev0 +- 1e6 (one ms resolution, bisection) */
        const int sgn = (k == 0) ? 1 : -1;
        lvec_time_t ok_t = t0, bad_t = t0 + sgn * (lvec_time_t)(1.1e6 * P);
        assert_int_not_equal(lvec_predict(&st, bad_t, &o), LVEC_OK);
        while (ok_t - bad_t > 1 || bad_t - ok_t > 1) {
            const lvec_time_t mid = ok_t + (bad_t - ok_t) / 2;
            if (lvec_predict(&st, mid, &o) == LVEC_OK) {
                ok_t = mid;
            } else {
                bad_t = mid;
            }
        }
        for (i = 0; i < NT; i++) { /* every ms around the edge, then whole revolutions either side */
            const lvec_time_t d = (lvec_time_t)i - NT / 4;
            t[i] = (i < NT / 2) ? bad_t + sgn * d
                                : bad_t + sgn * (lvec_time_t)(((double)(i - NT / 2) * 0.37 - 200.0) * P);
        }
        bad += expect_statuses(&st, t, NT);
        bad += expect_statuses(&st, t, NT / 5); /* the refusals near the end of the batch */
    }
    assert_true(bad > 0u);
}

/* The revolution number near INT32_MAX (an anchor 2^31 fast revolutions on),
 * and time differences that overflow int64. */
static void edge_int(void **state)
{
    static lvec_time_t t[NT];
    lvec_state st;
    lvec_out o;
    const lvec_time_t t0 = 4914500000LL; /* ms: 354e3 revolutions short of INT32_MAX */
    lvec_time_t ok_t = t0, bad_t = t0 + 100000000LL;
    size_t i, bad;
    lvec_diagnostics d;
    (void)state;
    make_fast(&st, t0);
    d = lvec_test_diag(&st);
    assert_true(d.rev0 > INT32_MAX - 1000000);
    assert_int_not_equal(lvec_predict(&st, bad_t, &o), LVEC_OK);
    while (bad_t - ok_t > 1) {
        const lvec_time_t mid = ok_t + (bad_t - ok_t) / 2;
        if (lvec_predict(&st, mid, &o) == LVEC_OK) {
            ok_t = mid;
        } else {
            bad_t = mid;
        }
    }
    for (i = 0; i < NT; i++) {
        t[i] = bad_t - NT / 2 + (lvec_time_t)i;
    }
    bad = expect_statuses(&st, t, NT);
    assert_true(bad > 0u && bad < NT);
    /* int64 overflow of t - t_peri, for a perihelion epoch far from zero */
    make_state(&st, 0.0, 0.0167, 0);
    t[0] = 0;
    t[1] = INT64_MIN;
    t[2] = INT64_MAX;
    t[3] = INT64_MIN + 1;
    assert_int_equal(expect_statuses(&st, t, 4u), 3u);
}

static void refusals(void **state)
{
    lvec_state st, st0, zero;
    lvec_time_t t[3] = {0, 1000, 2000};
    lvec_real l[3][3], fill[3][3];
    (void)state;
    make_state(&st, 0.0, 0.0167, 0);
    memcpy(&st0, &st, sizeof st);
    memset(fill, 0xA5, sizeof fill);
    memcpy(l, fill, sizeof l);
    assert_int_equal(lvec_predict_batch(NULL, t, 3u, l), LVEC_E_NULL);
    assert_int_equal(lvec_predict_batch(&st, NULL, 3u, l), LVEC_E_NULL);
    assert_int_equal(lvec_predict_batch(&st, t, 3u, NULL), LVEC_E_NULL);
    assert_int_equal(lvec_predict_batch(&st, NULL, 0u, l), LVEC_E_NULL);
    assert_memory_equal(l, fill, sizeof l);
    /* storage never initialised, and a state whose core is corrupt */
    memset(&zero, 0, sizeof zero);
    assert_int_equal(lvec_predict_batch(&zero, t, 3u, l), LVEC_E_STATE);
    assert_int_equal(lvec_predict_batch(&zero, t, 0u, l), LVEC_E_STATE);
    ((uint8_t *)(void *)&st)[40] ^= 0x10u;
    assert_int_equal(lvec_predict_batch(&st, t, 3u, l), LVEC_E_CORRUPT);
    assert_int_equal(lvec_predict_batch(&st, t, 0u, l), LVEC_E_CORRUPT);
    assert_memory_equal(l, fill, sizeof l);
    ((uint8_t *)(void *)&st)[40] ^= 0x10u;
    /* n = 0 on a good state: LVEC_OK, nothing written; the state is never written */
    assert_int_equal(lvec_predict_batch(&st, t, 0u, l), LVEC_OK);
    assert_memory_equal(l, fill, sizeof l);
    assert_int_equal(lvec_predict_batch(&st, t, 3u, l), LVEC_OK);
    assert_memory_equal(&st, &st0, sizeof st);
    /* a refused time anywhere in the batch: nothing written */
    t[2] = 2000000LL * YEAR_MS;
    memcpy(l, fill, sizeof l);
    assert_int_equal(lvec_predict_batch(&st, t, 3u, l), LVEC_E_TIME);
    assert_memory_equal(l, fill, sizeof l);
    t[2] = 2000;
    t[0] = INT64_MIN;
    assert_int_equal(lvec_predict_batch(&st, t, 3u, l), LVEC_E_TIME);
    assert_memory_equal(l, fill, sizeof l);
    assert_int_equal(lvec_predict_batch(&st, &t[1], 2u, l), LVEC_OK);
    assert_memory_equal(&st, &st0, sizeof st);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(same_a0),     cmocka_unit_test(same_a1),  cmocka_unit_test(same_at_apsides),
        cmocka_unit_test(edge_drev),   cmocka_unit_test(edge_int), cmocka_unit_test(refusals),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
