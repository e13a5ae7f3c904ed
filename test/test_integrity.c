/*
 * test_integrity.c - state integrity and checkpoint/restore.
 *   - every single-bit flip of a valid state, one at a time, is refused by
 *     every function that reads a state, and the state is left as it was;
 *   - the state has no padding: two inits with the same inputs into buffers
 *     pre-filled with different bytes are byte-identical;
 *   - checkpoint layout against the documented byte offsets, CRC-32 against
 *     an independent table CRC and the standard check value;
 *   - restore of a checkpoint is byte-identical and predicts bit-identically;
 *   - every truncation and every single-bit flip of a checkpoint is refused
 *     with the state untouched.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <stdio.h>
#include <string.h>

#include "lvec_internal.h"
#include "lvec_jacobi.h"

#define T_DAY 86400000LL

static lvec_real g_a1; /* a1 of the next make_state */

static void make_state(lvec_state *st, lvec_cfg *cfg)
{
    const lvec_real w[3] = {LVEC_R(0.02), LVEC_R(-0.01), LVEC_R(0.4)};
    const lvec_real q[4] = {LVEC_R(0.6), LVEC_R(0.0), LVEC_R(0.0), LVEC_R(0.8)};
    assert_int_equal(lvec_cfg_defaults(cfg), LVEC_OK);
    cfg->inertia_B[0] = LVEC_R(1200.0);
    cfg->inertia_B[1] = LVEC_R(1700.0);
    cfg->inertia_B[2] = LVEC_R(2100.0);
    cfg->a0 = LVEC_R(3.0e-4);
    cfg->a1 = g_a1;
    cfg->r0 = LVEC_R(1.495978707e11);
    cfg->mu = LVEC_R(1.32712440018e20);
    cfg->p = LVEC_R(1.3e11);
    cfg->e = LVEC_R(0.3);
    cfg->t_peri = 77 * T_DAY;
    assert_int_equal(lvec_init_omega(st, cfg, w, q, 3 * T_DAY), LVEC_OK);
}

static void test_no_padding(void **unused)
{
    lvec_state a, b;
    lvec_cfg cfg;
    (void)unused;
    memset(&a, 0x00, sizeof a);
    memset(&b, 0xFF, sizeof b);
    make_state(&a, &cfg);
    make_state(&b, &cfg);
    assert_memory_equal(&a, &b, sizeof a);
    assert_int_equal(a.magic, 0x4C564543u);
    assert_int_equal(a.version, LVEC_STATE_VERSION);
    assert_int_equal(a.precision, LVEC_PRECISION_ID);
    assert_int_equal(sizeof a, LVEC_DOUBLE ? 824u : 400u);
    /* re-anchoring writes a sealed state too */
    assert_int_equal(lvec_reanchor_epoch(&a, 900 * T_DAY), LVEC_OK);
    assert_int_equal(lvec_predict(&a, 1000 * T_DAY, &(lvec_out){0}), LVEC_OK);
}

/* Every single-bit flip, caught by every reader; the state stays as flipped. */
static void test_bit_flips(void **unused)
{
    lvec_state good, s, copy;
    lvec_cfg cfg;
    const lvec_real sun[3] = {LVEC_R(0.0), LVEC_R(0.0), LVEC_R(-1.0)};
    const lvec_real L[3] = {LVEC_R(100.0), LVEC_R(200.0), LVEC_R(700.0)};
    uint8_t buf[LVEC_CKPT_SIZE];
    size_t used = 0, bit, nbits = 8u * sizeof(lvec_state);
    unsigned missed[7] = {0}, corrupt = 0, state = 0;
    (void)unused;
    make_state(&good, &cfg);
    for (bit = 0; bit < nbits; bit++) {
        lvec_out o;
        lvec_sun_chk chk;
        lvec_status r[7];
        int k;
        s = good;
        ((uint8_t *)&s)[bit / 8u] ^= (uint8_t)(1u << (bit % 8u));
        copy = s;
        r[0] = lvec_predict(&s, 100 * T_DAY, &o);
        r[1] = lvec_predict_sun(&s, sun, 0, &o);
        r[2] = lvec_sun_check(&s, sun, 100 * T_DAY, &chk);
        r[3] = lvec_reanchor_epoch(&s, 100 * T_DAY);
        r[4] = lvec_reanchor_l(&s, L, 100 * T_DAY);
        r[5] = lvec_checkpoint(&s, buf, sizeof buf, &used);
        r[6] = lvec_state_check(&s);
        for (k = 0; k < 7; k++) {
            if (r[k] != LVEC_E_CORRUPT && r[k] != LVEC_E_STATE) {
                missed[k]++;
            }
        }
        corrupt += (r[0] == LVEC_E_CORRUPT);
        state += (r[0] == LVEC_E_STATE);
        assert_memory_equal(&s, &copy, sizeof s);
    }
    printf("    %u bit flips: predict %u LVEC_E_CORRUPT + %u LVEC_E_STATE (header); missed by "
           "predict/predict_sun/sun_check/reanchor_epoch/reanchor_l/checkpoint/state_check: "
           "%u/%u/%u/%u/%u/%u/%u\n",
           (unsigned)nbits, corrupt, state, missed[0], missed[1], missed[2], missed[3], missed[4],
           missed[5], missed[6]);
    assert_int_equal(corrupt + state, nbits);
    for (bit = 0; bit < 7; bit++) {
        assert_int_equal(missed[bit], 0);
    }
    assert_int_equal(used, 0);
}

/* independent CRC-32 (table made from the polynomial here) */
static uint32_t crc32_ref(const uint8_t *p, size_t n)
{
    uint32_t tab[256], c = 0xFFFFFFFFu;
    size_t i;
    for (i = 0; i < 256; i++) {
        uint32_t r = (uint32_t)i;
        int k;
        for (k = 0; k < 8; k++) {
            r = (r & 1u) ? (r >> 1) ^ 0xEDB88320u : r >> 1;
        }
        tab[i] = r;
    }
    for (i = 0; i < n; i++) {
        c = tab[(c ^ p[i]) & 0xFFu] ^ (c >> 8);
    }
    return ~c;
}

static uint64_t le(const uint8_t *b, int n)
{
    uint64_t v = 0;
    int k;
    for (k = n - 1; k >= 0; k--) {
        v = (v << 8) | b[k];
    }
    return v;
}

static void test_checkpoint_layout(void **unused)
{
    lvec_state st;
    lvec_cfg cfg;
    uint8_t buf[LVEC_CKPT_SIZE + 16];
    size_t used = 0;
    const size_t R = sizeof(lvec_real);
    uint64_t eb;
    lvec_real e;
    (void)unused;
    assert_int_equal(lvec_crc32((const uint8_t *)"123456789", 9u), 0xCBF43926u);
    make_state(&st, &cfg);
    memset(buf, 0xEE, sizeof buf);
    assert_int_equal(lvec_checkpoint(&st, buf, sizeof buf, &used), LVEC_OK);
    assert_int_equal(used, LVEC_CKPT_SIZE);
    assert_int_equal(used, sizeof(lvec_state) + 4u);
    assert_int_equal(used, LVEC_DOUBLE ? 828u : 404u);
    assert_memory_equal(buf, "LVCK", 4);
    assert_int_equal(le(&buf[4], 2), LVEC_STATE_VERSION);
    assert_int_equal(le(&buf[6], 2), LVEC_PRECISION_ID);
    assert_int_equal(le(&buf[8], 4), LVEC_CKPT_SIZE);
    assert_int_equal(le(&buf[12], 4), st.regime);
    assert_int_equal(le(&buf[16], 4), st.flags);
    assert_int_equal((int32_t)le(&buf[20], 4), st.rev0);
    assert_int_equal((int64_t)le(&buf[24], 8), st.t_peri);
    assert_int_equal(le(&buf[32], 8), st.rate_hi);
    assert_int_equal(le(&buf[40], 8), st.rate_lo);
    eb = le(&buf[48], (int)R);
    memcpy(&e, &eb, R); /* little-endian host */
    assert_true(e == st.e);
    assert_int_equal((int64_t)le(&buf[48 + 28 * R], 8), st.t0);
    assert_int_equal(le(&buf[LVEC_CKPT_SIZE - 4], 4), crc32_ref(buf, LVEC_CKPT_SIZE - 4));
    assert_int_equal(buf[LVEC_CKPT_SIZE], 0xEE); /* nothing written beyond */
}

static void roundtrip(lvec_real a1)
{
    lvec_state st, back;
    lvec_cfg cfg;
    uint8_t buf[LVEC_CKPT_SIZE + 3];
    size_t used;
    int k;
    g_a1 = a1;
    make_state(&st, &cfg);
    g_a1 = LVEC_R(0.0);
    assert_true(((st.flags & LVEC_FLAG_A1) != 0u) == (a1 != LVEC_R(0.0)));
    assert_int_equal(lvec_reanchor_epoch(&st, 5000 * T_DAY + 17), LVEC_OK);
    assert_int_equal(lvec_checkpoint(&st, buf, sizeof buf, &used), LVEC_OK);
    memset(&back, 0x3C, sizeof back);
    assert_int_equal(lvec_restore(&back, buf, sizeof buf), LVEC_OK); /* longer buffer is fine */
    assert_memory_equal(&back, &st, sizeof st);
    for (k = 0; k < 200; k++) {
        lvec_out a, b;
        lvec_time_t t = 5000 * T_DAY + (lvec_time_t)k * 37 * T_DAY + 1234567 * k;
        memset(&a, 0, sizeof a); /* lvec_out has padding in the double build */
        memset(&b, 0, sizeof b);
        assert_int_equal(lvec_predict(&st, t, &a), LVEC_OK);
        assert_int_equal(lvec_predict(&back, t, &b), LVEC_OK);
        assert_memory_equal(&a, &b, sizeof a);
    }
}

/* with and without the a1 solution in the state */
static void test_restore_roundtrip(void **unused)
{
    (void)unused;
    roundtrip(LVEC_R(0.0));
    roundtrip(LVEC_R(2.0e-4));
    roundtrip(LVEC_R(-5.0e-5));
}

/* Every truncation and every single-bit flip of a checkpoint is refused. */
static void test_restore_refuses(void **unused)
{
    lvec_state st, tgt, before;
    lvec_cfg cfg;
    uint8_t buf[LVEC_CKPT_SIZE], bad[LVEC_CKPT_SIZE];
    size_t used, n, bit;
    unsigned flips = 0;
    (void)unused;
    make_state(&st, &cfg);
    assert_int_equal(lvec_checkpoint(&st, buf, sizeof buf, &used), LVEC_OK);
    make_state(&tgt, &cfg);
    assert_int_equal(lvec_reanchor_epoch(&tgt, 42 * T_DAY), LVEC_OK);
    before = tgt;
    for (n = 0; n < LVEC_CKPT_SIZE; n++) {
        assert_int_equal(lvec_restore(&tgt, buf, n), LVEC_E_CORRUPT);
    }
    for (bit = 0; bit < 8u * LVEC_CKPT_SIZE; bit++) {
        lvec_status r;
        memcpy(bad, buf, sizeof bad);
        bad[bit / 8u] ^= (uint8_t)(1u << (bit % 8u));
        r = lvec_restore(&tgt, bad, sizeof bad);
        assert_true(r == LVEC_E_CORRUPT || r == LVEC_E_STATE);
        flips++;
    }
    assert_memory_equal(&tgt, &before, sizeof tgt);
    printf("    %u truncations and %u single-bit flips of a checkpoint refused\n",
           (unsigned)LVEC_CKPT_SIZE, flips);
}

/* ---- restore's content checks: a sealed checkpoint with one field spoiled */
static void put_le(uint8_t *b, uint64_t v, size_t n)
{
    size_t k;
    for (k = 0; k < n; k++) {
        b[k] = (uint8_t)(v >> (8u * k));
    }
}

static void reseal(uint8_t *buf)
{
    put_le(&buf[LVEC_CKPT_SIZE - 4], crc32_ref(buf, LVEC_CKPT_SIZE - 4), 4);
}

/* payload offsets: run 3 reals from 48, run 5 reals after t0 */
#define R3(j) (48u + (j) * sizeof(lvec_real))
#define R5(j) (48u + 28u * sizeof(lvec_real) + 8u + (j) * sizeof(lvec_real))

static void poke_real(uint8_t *buf, size_t off, lvec_real v)
{
    memcpy(&buf[off], &v, sizeof v); /* little-endian host */
}

static lvec_real peek_real(const uint8_t *buf, size_t off)
{
    lvec_real v;
    memcpy(&v, &buf[off], sizeof v);
    return v;
}

typedef struct {
    const char *what;
    size_t off;
    int how; /* 0: set to v, 1: multiply by (1 + v), 2: u32 set, 3: zero 16 bytes */
    double v;
} sane_row;

static void test_restore_content(void **unused)
{
    static const sane_row rows[] = {
        {"regime 4", 12, 2, 4}, {"flags 0x100", 16, 2, 256}, {"rate 0", 32, 3, 0},
        {"e < 0", R3(0), 0, -0.1}, {"e = 1", R3(0), 0, 1.0}, {"p < 1", R3(1), 0, 0.5},
        {"p > 1e15", R3(1), 0, 2e15}, {"sq1pe", R3(2), 1, 1e-6}, {"sq1me", R3(3), 1, 1e-6},
        {"sq1pe < 1", R3(2), 0, 0.9}, {"sq1me > 1", R3(3), 0, 1.1},
        {"I0 tiny", R3(4), 0, 1e-7}, {"I1 huge", R3(5), 0, 2e9}, {"I2 < 0", R3(6), 0, -1.0},
        {"a0 > 1e3", R3(7), 0, 2e3}, {"a1 < -1e3", R3(8), 0, -2e3}, {"kscale 0", R3(9), 0, 0.0},
        {"kscale > max", R3(9), 0, 1e35}, {"L tiny", R3(10), 0, 1e-10}, {"L huge", R3(10), 0, 1e13},
        {"L small: kappa0 > 1000", R3(10), 0, 2e-9}, {"D 0", R3(11), 0, 0.0},
        {"F > 1", R3(12), 0, 1.5}, {"F < -1", R3(12), 0, -1.5}, {"G < -0.5", R3(13), 0, -0.6},
        {"G > 1", R3(13), 0, 1.1}, {"k2 < 0", R3(14), 0, -0.1}, {"k2 > 1", R3(14), 0, 1.1},
        {"t_nut < 0", R3(16), 0, -1.0}, {"kappa0 changed", R3(17), 1, 1e-5},
        {"kappa1 != 0", R3(18), 0, 1e-9}, {"w_mag changed", R3(19), 1, 1e-5},
        {"w_m1 changed", R3(20), 1, 1e-3}, {"w_hat[2] changed", R3(23), 1, 1e-5},
        {"period_nu changed", R3(24), 1, 1e-5}, {"spare != 0", R3(27), 0, 1e-3},
        {"sun_nu_tol < 0", R3(25), 0, -0.1}, {"sun_nu_tol > pi", R3(25), 0, 4.0},
        {"sun_unit_tol < 0", R3(26), 0, -0.1}, {"sun_unit_tol 0.5", R3(26), 0, 0.5},
        {"nu0 > pi", R5(0), 0, 3.2}, {"nu0 < -pi", R5(0), 0, -3.2}, {"cA[1] > 2", R5(2), 0, 3.0},
        {"cB[0] < -2", R5(4), 0, -3.0}, {"cC[2] > 2", R5(9), 0, 3.0},
        {"cB[1] off", R5(5), 0, 0.5}, {"cC[0] off", R5(7), 1, 1e-3},
        {"inertia NaN", R3(5), 4, 0}, {"cB[2] NaN", R5(6), 4, 0},
    };
    lvec_state st, tgt, before;
    lvec_cfg cfg;
    uint8_t buf[LVEC_CKPT_SIZE], bad[LVEC_CKPT_SIZE];
    size_t used, i;
    int wrong = 0;
    (void)unused;
    make_state(&st, &cfg);
    assert_int_equal(lvec_checkpoint(&st, buf, sizeof buf, &used), LVEC_OK);
    make_state(&tgt, &cfg);
    before = tgt;
    for (i = 0; i < sizeof rows / sizeof rows[0]; i++) {
        const sane_row *r = &rows[i];
        lvec_status rc;
        memcpy(bad, buf, sizeof bad);
        switch (r->how) {
        case 0: poke_real(bad, r->off, (lvec_real)r->v); break;
        case 1: poke_real(bad, r->off, peek_real(bad, r->off) * (lvec_real)(1.0 + r->v)); break;
        case 2: put_le(&bad[r->off], (uint64_t)r->v, 4); break;
        case 3: memset(&bad[r->off], 0, 16); break;
        default: {
            const uint64_t nan64 = 0x7ff8000000000000ull;
            const uint32_t nan32 = 0x7fc00000u;
            if (sizeof(lvec_real) == 8u) {
                memcpy(&bad[r->off], &nan64, 8);
            } else {
                memcpy(&bad[r->off], &nan32, 4);
            }
        }
        }
        reseal(bad);
        rc = lvec_restore(&tgt, bad, sizeof bad);
        if (rc != LVEC_E_CORRUPT) {
            printf("    restore %-24s: %s\n", r->what, lvec_status_name(rc));
            wrong++;
        }
    }
    assert_memory_equal(&tgt, &before, sizeof tgt);
    printf("    %u spoiled-content checkpoints, %d accepted\n",
           (unsigned)(sizeof rows / sizeof rows[0]), wrong);
    assert_int_equal(wrong, 0);
    /* an a1 state: its solution checked for identity, copies, flags, finiteness, |l0| */
    {
        static const sane_row a1rows[] = {
            {"sol_a1.magic", R5(10), 2, 0x12345678}, {"sol_a1.flags", R5(10) + 4u, 2, 1},
            {"sol_a1.k0 != kappa0", R5(10) + 8u, 1, 1e-5},
            {"sol_a1.k1 != kappa1", R5(10) + 8u + sizeof(lvec_real), 1, 1e-5},
            {"sol_a1.l0 not unit", R5(10) + 8u + 3u * sizeof(lvec_real), 0, 0.9},
            {"sol_a1.period_nu", R5(10) + 8u + 15u * sizeof(lvec_real), 1, 1e-5},
            {"sol_a1.A NaN", R5(10) + 8u + 9u * sizeof(lvec_real), 4, 0},
            {"sol_a1.jp.K NaN", R5(10) + 16u + (18u + 3u * LVEC_JACOBI_ITER) * sizeof(lvec_real), 4, 0},
        };
        uint8_t b1[LVEC_CKPT_SIZE];
        g_a1 = LVEC_R(2.0e-4);
        make_state(&st, &cfg);
        g_a1 = LVEC_R(0.0);
        assert_true((st.flags & LVEC_FLAG_A1) != 0u);
        assert_int_equal(lvec_checkpoint(&st, b1, sizeof b1, &used), LVEC_OK);
        for (i = 0; i < sizeof a1rows / sizeof a1rows[0]; i++) {
            const sane_row *r = &a1rows[i];
            lvec_status rc;
            memcpy(bad, b1, sizeof bad);
            switch (r->how) {
            case 0: poke_real(bad, r->off, (lvec_real)r->v); break;
            case 1: poke_real(bad, r->off, peek_real(bad, r->off) * (lvec_real)(1.0 + r->v)); break;
            case 2: put_le(&bad[r->off], (uint64_t)r->v, 4); break;
            default: {
                const uint64_t nan64 = 0x7ff8000000000000ull;
                const uint32_t nan32 = 0x7fc00000u;
                if (sizeof(lvec_real) == 8u) {
                    memcpy(&bad[r->off], &nan64, 8);
                } else {
                    memcpy(&bad[r->off], &nan32, 4);
                }
            }
            }
            reseal(bad);
            rc = lvec_restore(&tgt, bad, sizeof bad);
            if (rc != LVEC_E_CORRUPT) {
                printf("    restore a1 %-21s: %s\n", r->what, lvec_status_name(rc));
                wrong++;
            }
        }
        assert_memory_equal(&tgt, &before, sizeof tgt);
        assert_int_equal(wrong, 0);
        assert_int_equal(lvec_restore(&tgt, b1, sizeof b1), LVEC_OK);
        make_state(&tgt, &cfg);
    }
    /* and the unspoiled one, resealed, is accepted */
    memcpy(bad, buf, sizeof bad);
    reseal(bad);
    assert_int_equal(lvec_restore(&tgt, bad, sizeof bad), LVEC_OK);
}

/* jacobi_theta_inv depends only on the direction of (s, c): huge values
 * (near a separatrix) give the angle of the scaled-down vector, no overflow */
static void test_theta_inv_huge(void **unused)
{
    lvec_jacobi_prep jp;
    lvec_real a, b;
    (void)unused;
    assert_int_equal(lvec_jacobi_init(LVEC_R(0.3), LVEC_R(0.7), &jp, NULL), LVEC_OK);
    a = lvec_jacobi_theta_inv(&jp, LVEC_R(-3.0e23), LVEC_R(1.0));
    b = lvec_jacobi_theta_inv(&jp, LVEC_R(-1.0), LVEC_R(1.0) / LVEC_R(3.0e23));
    assert_true(a == b);
    a = lvec_jacobi_theta_inv(&jp, LVEC_R(2.0), LVEC_R(4.0e20));
    b = lvec_jacobi_theta_inv(&jp, LVEC_R(2.0) / LVEC_R(4.0e20), LVEC_R(1.0));
    assert_true(a == b);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_no_padding),        cmocka_unit_test(test_bit_flips),
        cmocka_unit_test(test_checkpoint_layout), cmocka_unit_test(test_restore_roundtrip),
        cmocka_unit_test(test_restore_refuses), cmocka_unit_test(test_restore_content),
        cmocka_unit_test(test_theta_inv_huge),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
