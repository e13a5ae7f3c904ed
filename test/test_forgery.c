/*
 * test_forgery.c - forged checkpoints (issue 14): checkpoints of valid
 * states (a0 only, a1 only, both; the build's precision) are changed and
 * resealed with a correct CRC-32, and each is restored. The rule
 * (test/support/ckpt_rule.h): every result is a refusal (LVEC_E_CORRUPT or
 * LVEC_E_STATE) with the state untouched, exactly when the header is not
 * this build's or lvec_build refuses the decoded configuration and anchor;
 * otherwise LVEC_OK with the state lvec_build writes from the decoded values,
 * byte for byte, that predicts finite, unit l over a spread of times.
 *
 * Campaigns, per base checkpoint:
 *   bytes   every byte (header, payload, CRC) set to every other value
 *           (header and payload bytes resealed, a changed CRC byte not), and
 *           2 to 4 payload bytes at once at random values;
 *   fields  every element of every field (from the tables: LVEC_CFG_*_FIELDS,
 *           LVEC_PRIM_*_FIELDS) at boundary values: each end of its range,
 *           the neighbours on both sides, 0, -0, subnormals, the smallest
 *           normal, +-max, +-Inf, quiet and signalling NaN, huge; integers
 *           at their ends, 0, +-1 and the period's limits; a vector field
 *           (inertia_B, l_in) also as a whole: all elements at a value, or
 *           one at it and the others 0;
 *   random  every element at random values (raw bits, uniform and log-uniform
 *           in its range, near the original), and forgeries of 1 to 4
 *           elements at once, from a fixed seed.
 * The counts are printed. LVEC_TEST_LONG=1 (make fuzz) runs the long mode:
 * ten times the random forgeries, a hundred times the multi-byte ones.
 * No UB (the -san variants), no floating-point exception (the -fpe variants).
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lvec_module.c"

#include "ckpt_rule.h"


static int g_long; /* LVEC_TEST_LONG set */
static ck_layout g_lay;

/* ---- the base states (ckpt_rule.h) ----------------------------------------- */

/* A reference state of each kind and its checkpoint. */
static void make_base(int kind, lvec_state *st, uint8_t buf[LVEC_CKPT_SIZE])
{
    lvec_diagnostics d;
    size_t used = 0;
    assert_int_equal(ck_base_state(kind, st), LVEC_OK);
    assert_int_equal(lvec_diag(st, &d), LVEC_OK);
    assert_true(((d.flags & LVEC_FLAG_A1) != 0u) == (kind != CK_BASE_A0));
    assert_int_equal(lvec_checkpoint(st, buf, LVEC_CKPT_SIZE, &used), LVEC_OK);
    assert_int_equal(used, LVEC_CKPT_SIZE);
}

/* ---- a fixed-seed generator -------------------------------------------- */

static uint64_t g_rng = UINT64_C(0x14C0FFEE20261215);
static uint64_t rnd(void) /* splitmix64 */
{
    uint64_t z = (g_rng += UINT64_C(0x9E3779B97F4A7C15));
    z = (z ^ (z >> 30)) * UINT64_C(0xBF58476D1CE4E5B9);
    z = (z ^ (z >> 27)) * UINT64_C(0x94D049BB133111EB);
    return z ^ (z >> 31);
}
static double rnd_u(void) { return (double)(rnd() >> 11) * 0x1p-53; } /* [0, 1) */

/* ---- one forgery -------------------------------------------------------- */

typedef struct {
    ck_tally t;
    unsigned long bad;
} campaign;

/* Restore buf (resealed when asked) and judge it; a broken rule fails the
 * test at the end, after the first few are printed with what was forged. */
static void forge_try(campaign *c, const uint8_t *buf, int reseal, const char *what, size_t off,
                      uint64_t val)
{
    uint8_t b[LVEC_CKPT_SIZE];
    const char *why;
    memcpy(b, buf, sizeof b);
    if (reseal) {
        ck_reseal(b);
    }
    why = ck_try(&g_lay, b, sizeof b, &c->t);
    if (why != NULL) {
        if (c->bad < 10u) {
            printf("    RULE BROKEN (%s at offset %u = 0x%llx): %s\n", what, (unsigned)off,
                   (unsigned long long)val, why);
        }
        c->bad++;
    }
}

static void report(const char *base, const char *name, const campaign *c)
{
    printf("    %-10s %-7s tried %7lu refused %7lu accepted %6lu  (%lu predictions, worst "
           "| |l|-1 | %.2f eps)\n",
           base, name, c->t.tried, c->t.refused, c->t.accepted, c->t.preds, c->t.worst_unit);
}

/* ---- campaign: bytes ---------------------------------------------------- */

static void campaign_bytes(const uint8_t *good, campaign *c)
{
    const unsigned multi = g_long ? 300000u : 3000u;
    size_t i;
    unsigned k;
    /* every byte at every other value */
    for (i = 0; i < LVEC_CKPT_SIZE; i++) {
        uint8_t b[LVEC_CKPT_SIZE];
        unsigned v;
        memcpy(b, good, sizeof b);
        for (v = 0; v < 256u; v++) {
            if (v != good[i]) {
                b[i] = (uint8_t)v;
                forge_try(c, b, i < LVEC_CKPT_SIZE - 4u, "byte", i, v);
            }
        }
    }
    /* 2 to 4 payload bytes at random values */
    for (k = 0; k < multi; k++) {
        uint8_t b[LVEC_CKPT_SIZE];
        const unsigned n = 2u + (unsigned)(rnd() % 3u);
        unsigned j;
        memcpy(b, good, sizeof b);
        for (j = 0; j < n; j++) {
            const size_t at = 12u + (size_t)(rnd() % (LVEC_CKPT_SIZE - 16u));
            b[at] = (uint8_t)rnd();
        }
        forge_try(c, b, 1, "bytes", 0, k);
    }
}

/* ---- campaign: fields at boundary values ---------------------------------- */

static void forge_real(campaign *c, const uint8_t *good, const ck_elem *e, lvec_real v)
{
    uint8_t b[LVEC_CKPT_SIZE];
    memcpy(b, good, sizeof b);
    ck_set_real(b, e, v);
    forge_try(c, b, 1, e->name, e->off, (uint64_t)ck_bits_of(v));
}

static void forge_int(campaign *c, const uint8_t *good, const ck_elem *e, uint64_t v)
{
    uint8_t b[LVEC_CKPT_SIZE];
    memcpy(b, good, sizeof b);
    ck_set_int(b, e, v);
    forge_try(c, b, 1, e->name, e->off, v);
}

/* The period of the base's orbit [ns] (from its decoded configuration). */
static double base_period_ns(const uint8_t *good)
{
    lvec_cfg cfg;
    lvec_prim pr;
    ck_decode(&g_lay, good, &cfg, &pr);
    return ck_period_ms(&cfg) * 1e6;
}

/* The boundary values of a real element (its range from the tables, the
 * special patterns, and values about the original o); returns how many. */
#define NB_REAL 33
static size_t boundary_values(const ck_elem *e, lvec_real o, lvec_real v[NB_REAL])
{
    const lvec_real lo = (lvec_real)e->lo, hi = (lvec_real)e->hi;
    const lvec_real vals[NB_REAL] = {
        lo, hi, ck_next(lo, 0), ck_next(lo, 1), ck_next(hi, 0), ck_next(hi, 1),
        (lvec_real)(0.5 * (e->lo + e->hi)), LVEC_R(0.0), ck_real(CK_SIGN),
        ck_real(1u), ck_real(CK_SIGN | 1u),                               /* +-smallest subnormal */
        ck_real((ck_bits)(ck_bits_of(LVEC_REAL_MIN) - 1u)),              /* largest subnormal */
        LVEC_REAL_MIN, -LVEC_REAL_MIN, LVEC_REAL_MAX, -LVEC_REAL_MAX,
        ck_real(CK_EXP), ck_real(CK_SIGN | CK_EXP),                       /* +-Inf */
        ck_real(CK_QNAN), ck_real(CK_SIGN | CK_QNAN), ck_real(CK_EXP | 1u), /* NaN, -NaN, sNaN */
        ck_real((ck_bits)(CK_EXP | 0x12345u)),                            /* sNaN with a payload */
        ck_real((ck_bits)(CK_EXP - (CK_EXP >> 3))),                       /* huge (2^96 / 2^768) */
        ck_real((ck_bits)(CK_SIGN | (CK_EXP - (CK_EXP >> 3)))),
        LVEC_R(1.0), LVEC_R(-1.0), -o, ck_next(o, 0), ck_next(o, 1),
        o * LVEC_R(2.0), o * LVEC_R(0.5), o * LVEC_R(1.0e3), o * LVEC_R(1.0e-3)};
    memcpy(v, vals, sizeof vals);
    return NB_REAL;
}

static void boundary_reals(campaign *c, const uint8_t *good, const ck_elem *e)
{
    lvec_real v[NB_REAL];
    const size_t n = boundary_values(e, ck_get_real(good, e), v);
    size_t k;
    for (k = 0; k < n; k++) {
        forge_real(c, good, e, v[k]);
    }
}

/* A vector field (count 3) as a whole: every element at the same boundary
 * value, and one element at it with the others 0 (l_in = 0, tiny or huge
 * |l_in|, a degenerate inertia). e is the field's first element. */
static void boundary_vector(campaign *c, const uint8_t *good, const ck_elem *e)
{
    lvec_real v[NB_REAL];
    const size_t n = boundary_values(e, ck_get_real(good, e), v);
    size_t k;
    unsigned j, m;
    for (k = 0; k < n; k++) {
        for (m = 0; m <= e->count; m++) { /* m == count: all at v; else only element m */
            uint8_t b[LVEC_CKPT_SIZE];
            memcpy(b, good, sizeof b);
            for (j = 0; j < e->count; j++) {
                ck_set_real(b, e + j, (m == e->count || m == j) ? v[k] : LVEC_R(0.0));
            }
            forge_try(c, b, 1, e->name, e->off, (uint64_t)ck_bits_of(v[k]));
        }
    }
}

static void boundary_ints(campaign *c, const uint8_t *good, const ck_elem *e)
{
    const uint64_t o = ck_get_int(good, e);
    const uint64_t P = (uint64_t)base_period_ns(good);
    const uint64_t vals[] = {0u, 1u, UINT64_MAX, (uint64_t)INT64_MIN, (uint64_t)INT64_MAX,
                             (uint64_t)INT64_MIN + 1u, (uint64_t)INT64_MAX - 1u, o + 1u, o - 1u,
                             o + 1000u, o - (uint64_t)CK_DAY, o + (UINT64_C(1) << 32), o ^ (UINT64_C(1) << 63),
                             ~o, o * 2u,
                             /* the period's limits: (1 ms, 2^62 ns], and agreement with mu, p, e */
                             1000000u, 1000001u, UINT64_C(1) << 62, (UINT64_C(1) << 62) + 1u, P,
                             (uint64_t)((double)P * (1.0 + 0.9e-3)), (uint64_t)((double)P * (1.0 - 0.9e-3)),
                             (uint64_t)((double)P * (1.0 + 1.1e-3)), (uint64_t)((double)P * (1.0 - 1.1e-3)),
                             /* epochs half an orbit and many orbits away (in ms) */
                             o + P / 2000000u, o - (P / 1000000u) * 1000u};
    size_t k;
    for (k = 0; k < sizeof vals / sizeof vals[0]; k++) {
        forge_int(c, good, e, vals[k]);
    }
}

static void campaign_fields(const uint8_t *good, campaign *c)
{
    unsigned i;
    for (i = 0; i < g_lay.n; i++) {
        const ck_elem *e = &g_lay.e[i];
        if (e->kind == CK_REAL) {
            boundary_reals(c, good, e);
            if (e->count > 1u && e->elem == 0u) {
                boundary_vector(c, good, e);
            }
        } else {
            boundary_ints(c, good, e);
        }
    }
}

/* ---- campaign: random values ----------------------------------------------- */

/* A random real for element e, near or in its range (mode 1..3) or any bits (0). */
static lvec_real random_real(const ck_elem *e, lvec_real o, unsigned mode)
{
    double v;
    switch (mode & 3u) {
    case 0:
        return ck_real((ck_bits)rnd());
    case 1: /* uniform in the range */
        v = e->lo + rnd_u() * (e->hi - e->lo);
        break;
    case 2: { /* log-uniform magnitude up to the range's largest, sign as the range allows */
        const double top = (e->hi > -e->lo) ? e->hi : -e->lo;
        const double bot = (e->lo > 0.0) ? e->lo : top * 1e-30;
        v = bot * __builtin_exp(rnd_u() * __builtin_log(top / bot));
        if (e->lo < 0.0 && (rnd() & 1u) != 0u) {
            v = -v;
        }
        break;
    }
    default: { /* the original, relatively perturbed by 2^-k, k in 0..47 */
        const double u = 2.0 * rnd_u() - 1.0;
        v = (double)o * (1.0 + u * __builtin_ldexp(1.0, -(int)(rnd() % 48u)));
        break;
    }
    }
    return (lvec_real)v;
}

static uint64_t random_int(uint64_t o, double P, unsigned mode)
{
    const uint64_t r = rnd(); /* one draw per value: no order of evaluation to depend on */
    const double u = (double)(r >> 11) * 0x1p-53;
    switch (mode % 3u) {
    case 0:
        return r;
    case 1: /* +- 2^k, k in 0..62 */
        return o + (((r & 64u) != 0u) ? 1u : UINT64_MAX) * (UINT64_C(1) << (r % 63u));
    default: /* a random fraction of up to 100 periods (P in ns), as ns or ms */
        return o + (uint64_t)(int64_t)((2.0 * u - 1.0) * 100.0 * P * (((r & 1u) != 0u) ? 1.0 : 1e-6));
    }
}

static void set_random(uint8_t *b, const ck_elem *e, double P, int in_range)
{
    const unsigned mode = (unsigned)rnd();
    if (e->kind == CK_REAL) {
        ck_set_real(b, e, random_real(e, ck_get_real(b, e), in_range ? 1u + mode % 3u : mode));
    } else {
        ck_set_int(b, e, random_int(ck_get_int(b, e), P, in_range ? 1u + mode % 2u : mode));
    }
}

static void campaign_random(const uint8_t *good, campaign *c)
{
    const double P = base_period_ns(good);
    const unsigned per_elem = g_long ? 10000u : 1000u, multi = g_long ? 300000u : 30000u;
    unsigned i, k;
    for (i = 0; i < g_lay.n; i++) {
        for (k = 0; k < per_elem; k++) {
            uint8_t b[LVEC_CKPT_SIZE];
            memcpy(b, good, sizeof b);
            set_random(b, &g_lay.e[i], P, 0);
            forge_try(c, b, 1, g_lay.e[i].name, g_lay.e[i].off, k);
        }
    }
    for (k = 0; k < multi; k++) {
        uint8_t b[LVEC_CKPT_SIZE];
        unsigned j, n = 1u + (unsigned)(rnd() % 4u);
        memcpy(b, good, sizeof b);
        for (j = 0; j < n; j++) {
            const unsigned which = (unsigned)(rnd() % g_lay.n);
            const int in_range = (rnd() % 4u) != 0u;
            set_random(b, &g_lay.e[which], P, in_range);
        }
        forge_try(c, b, 1, "several fields", 0, k);
    }
}

/* ---- the tests -------------------------------------------------------------- */

static int setup(void **unused)
{
    (void)unused;
    g_long = getenv("LVEC_TEST_LONG") != NULL && strcmp(getenv("LVEC_TEST_LONG"), "0") != 0;
    ck_layout_of(&g_lay);
    return ck_host_le() ? 0 : -1;
}

/* The layout the campaign enumerates is the checkpoint's: the elements end
 * where the CRC begins, and the unforged checkpoints follow the rule. */
static void test_layout_and_bases(void **unused)
{
    int k;
    (void)unused;
    assert_int_equal(g_lay.end, LVEC_CKPT_SIZE - 4u);
    assert_int_equal(g_lay.n, 2u + 19u + 1u + 6u + 6u); /* + the anchor's attitude */
    for (k = 0; k < CK_NBASE; k++) {
        lvec_state st, back;
        uint8_t buf[LVEC_CKPT_SIZE];
        ck_tally t = {0, 0, 0, 0, 0.0};
        make_base(k, &st, buf);
        assert_null(ck_try(&g_lay, buf, sizeof buf, &t));
        assert_int_equal(t.accepted, 1);
        assert_int_equal(lvec_restore(&back, buf, sizeof buf), LVEC_OK);
        assert_memory_equal(&back, &st, sizeof st);
    }
}

typedef void (*campaign_fn)(const uint8_t *good, campaign *c);

static void run(const char *name, campaign_fn fn)
{
    unsigned long tried = 0, refused = 0, accepted = 0, bad = 0;
    int k;
    for (k = 0; k < CK_NBASE; k++) {
        lvec_state st;
        uint8_t buf[LVEC_CKPT_SIZE];
        campaign c;
        memset(&c, 0, sizeof c);
        make_base(k, &st, buf);
        fn(buf, &c);
        report(ck_base_name[k], name, &c);
        tried += c.t.tried;
        refused += c.t.refused;
        accepted += c.t.accepted;
        bad += c.bad;
        assert_true(c.t.refused > 0u); /* the campaign reaches both outcomes */
        assert_true(c.t.accepted > 0u);
    }
    printf("    %s, %s, %s mode: %lu forgeries, %lu refused, %lu accepted, %lu broke the rule\n",
           name, LVEC_DOUBLE ? "double" : "float", g_long ? "long" : "short", tried, refused,
           accepted, bad);
    assert_int_equal(bad, 0);
}

static void test_forge_bytes(void **unused)
{
    (void)unused;
    run("bytes", campaign_bytes);
}

static void test_forge_fields(void **unused)
{
    (void)unused;
    run("fields", campaign_fields);
}

static void test_forge_random(void **unused)
{
    (void)unused;
    run("random", campaign_random);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_layout_and_bases),
        cmocka_unit_test(test_forge_bytes),
        cmocka_unit_test(test_forge_fields),
        cmocka_unit_test(test_forge_random),
    };
    return cmocka_run_group_tests(tests, setup, NULL);
}
