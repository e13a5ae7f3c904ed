/*
 * test_integrity.c - the state's blocks and their integrity checks, and
 * checkpoint/restore (state version 5: five blocks; checkpoint version 4: a checkpoint of the
 * configuration and the anchor's primary quantities, its attitude included).
 *   - the state has no padding and one writer: inits into storage pre-filled
 *     with different bytes are byte-identical, and so are re-anchored and
 *     restored states; each block opens with its identity; the a1 block is
 *     all zero when not in use;
 *   - every single-bit flip of every byte of every block, one at a time:
 *       core, and a1 when in use: refused by every reader (the predictions,
 *         the attitude and illumination, re-anchoring, diag, checkpoint);
 *       illum, att: refused by lvec_*_illum resp. lvec_*_predict_attitude
 *         and by the readers of every block (the re-anchors, diag,
 *         checkpoint); the other predictions are bit-identical;
 *       model: refused by the re-anchors, diag and checkpoint;
 *         the predictions, which do not read it, are bit-identical;
 *       a1 not in use (no LVEC_FLAG_A1): changes nothing at all;
 *     a refusing call leaves the state and its outputs as they were;
 *   - the checkpoint's layout against hand-written offsets of the documented
 *     layout, its CRC against an independent table CRC-32 and the standard
 *     check value;
 *   - a restored state is byte-identical to the checkpointed one and
 *     predicts bit-identically (time, angles, sun vector, sun check, diag);
 *   - every truncation, every single-bit flip, every other length field
 *     (with a CRC that matches it), another version or precision (also a
 *     real checkpoint of the other precision) is refused, state untouched;
 *   - every field element just outside each end of its range, and NaN: the
 *     build refuses it with the table's status, restore refuses it.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <stdio.h>
#include <string.h>

#include "lvec_module.c"

#include "ckpt_rule.h"

static ck_layout g_lay;

static int setup(void **unused)
{
    (void)unused;
    ck_layout_of(&g_lay);
    return ck_host_le() ? 0 : -1;
}

static void make_state(int kind, lvec_state *st)
{
    lvec_diagnostics d;
    assert_int_equal(ck_base_state(kind, st), LVEC_OK);
    assert_int_equal(lvec_diag(st, &d), LVEC_OK);
    assert_true(((d.flags & LVEC_FLAG_A1) != 0u) == (kind != CK_BASE_A0));
}

static uint32_t word(const void *blk) /* a block's first word: its identity */
{
    uint32_t w;
    memcpy(&w, blk, sizeof w);
    return w;
}

static int all_zero(const void *p, size_t n)
{
    const uint8_t *b = (const uint8_t *)p;
    size_t i;
    for (i = 0; i < n; i++) {
        if (b[i] != 0u) {
            return 0;
        }
    }
    return 1;
}

/* ---- layout, no padding, one writer -------------------------------------- */

static void test_no_padding(void **unused)
{
    int kind;
    (void)unused;
    assert_int_equal(sizeof(lvec_state), LVEC_STATE_SIZE);
    assert_int_equal(sizeof(lvec_state), sizeof(lvec_state_impl));
    assert_int_equal(offsetof(lvec_state_impl, core), 0u);
    assert_int_equal(offsetof(lvec_state_impl, a1), sizeof(lvec_core));
    assert_int_equal(offsetof(lvec_state_impl, illum), sizeof(lvec_core) + sizeof(lvec_a1blk));
    assert_int_equal(offsetof(lvec_state_impl, att), offsetof(lvec_state_impl, illum) + sizeof(lvec_illumblk));
    assert_int_equal(offsetof(lvec_state_impl, model), offsetof(lvec_state_impl, att) + sizeof(lvec_attblk));
    for (kind = 0; kind < CK_NBASE; kind++) {
        lvec_state a, b;
        const lvec_state_impl *s = lvec_cimpl(&a);
        const lvec_real L[3] = {LVEC_R(30.0), LVEC_R(-20.0), LVEC_R(800.0)};
        uint8_t buf[LVEC_CKPT_SIZE];
        size_t used;
        memset(&a, 0x00, sizeof a);
        memset(&b, 0xFF, sizeof b);
        make_state(kind, &a);
        make_state(kind, &b);
        assert_memory_equal(&a, &b, sizeof a);
        assert_int_equal(word(&s->core), LVEC_BLOCK_ID('C'));
        assert_int_equal(word(&s->model), LVEC_BLOCK_ID('M'));
        assert_int_equal(word(&s->illum), LVEC_BLOCK_ID('I')); /* always in use */
        assert_int_equal(word(&s->att), LVEC_BLOCK_ID('T'));
        if (kind == CK_BASE_A0) {
            assert_int_equal(s->att.status, LVEC_OK);
        } else {
            /* a1 != 0: no attitude, the block zero but for its identity, check and status */
            lvec_attblk z;
            memcpy(&z, &s->att, sizeof z);
            assert_int_equal(z.status, LVEC_E_ATT_A1);
            z.id = 0u;
            z.check = 0u;
            z.status = 0u;
            assert_true(all_zero(&z, sizeof z));
        }
        if (kind == CK_BASE_A0) {
            assert_true(all_zero(&s->a1, sizeof s->a1)); /* not in use: no identity */
        } else {
            assert_int_equal(word(&s->a1), LVEC_BLOCK_ID('A'));
        }
        /* re-anchoring and restore write whole states too */
        assert_int_equal(lvec_reanchor_l(&a, L, 900 * CK_DAY), LVEC_OK);
        assert_int_equal(lvec_reanchor_l(&b, L, 900 * CK_DAY), LVEC_OK);
        assert_memory_equal(&a, &b, sizeof a);
        assert_int_equal(lvec_checkpoint(&a, buf, sizeof buf, &used), LVEC_OK);
        memset(&b, 0x3C, sizeof b);
        assert_int_equal(lvec_restore(&b, buf, sizeof buf), LVEC_OK);
        assert_memory_equal(&a, &b, sizeof a);
    }
}

/* ---- every single-bit flip ----------------------------------------------- */

/* What each reader of a state gives: statuses, and the outputs (zeroed
 * first: lvec_out has padding in the double build). */
typedef struct {
    lvec_status rc[10];
    lvec_out o_t, o_s;
    lvec_sun_chk chk;
    lvec_att att;
    lvec_illum_stat ill;
    lvec_diagnostics d;
    uint8_t ck[LVEC_CKPT_SIZE];
    size_t used;
    lvec_state after_epoch, after_l, after_att; /* the state after each re-anchor */
} readers;

enum { R_PREDICT, R_SUN, R_SUNCHK, R_ATT, R_ILLUM, R_EPOCH, R_L, R_REATT, R_DIAG, R_CKPT, NR };
static const char *const r_name[NR] = {"predict", "predict_sun", "sun_check", "predict_attitude",
                                       "illum", "reanchor_epoch", "reanchor_l", "reanchor_attitude",
                                       "diag", "checkpoint"};
#define RB(k) (1u << (k))
/* the readers of every block (check_all): the re-anchors, diag, checkpoint */
#define R_ALLBLK (RB(R_EPOCH) | RB(R_L) | RB(R_REATT) | RB(R_DIAG) | RB(R_CKPT))

static void read_all(const lvec_state *st, readers *r)
{
    const lvec_real sun[3] = {LVEC_R(0.6), LVEC_R(0.0), LVEC_R(-0.8)};
    const lvec_real L[3] = {LVEC_R(100.0), LVEC_R(200.0), LVEC_R(700.0)};
    const lvec_real w[3] = {LVEC_R(0.021), LVEC_R(-0.01), LVEC_R(0.39)};
    const lvec_real q[4] = {LVEC_R(0.0), LVEC_R(0.6), LVEC_R(0.8), LVEC_R(0.0)};
    memset(r, 0xE7, sizeof *r);
    r->rc[R_PREDICT] = lvec_predict(st, 1000 * CK_DAY, &r->o_t);
    r->rc[R_SUN] = lvec_predict_sun(st, sun, 2, &r->o_s);
    r->rc[R_SUNCHK] = lvec_sun_check(st, sun, 1000 * CK_DAY, &r->chk);
    r->rc[R_ATT] = lvec_predict_attitude(st, 1000 * CK_DAY, &r->att);
    r->rc[R_ILLUM] = lvec_illum(st, 1000 * CK_DAY, &r->ill);
    r->rc[R_DIAG] = lvec_diag(st, &r->d);
    r->rc[R_CKPT] = lvec_checkpoint(st, r->ck, sizeof r->ck, &r->used);
    r->after_epoch = *st;
    r->rc[R_EPOCH] = lvec_reanchor_epoch(&r->after_epoch, 1000 * CK_DAY);
    r->after_l = *st;
    r->rc[R_L] = lvec_reanchor_l(&r->after_l, L, 1000 * CK_DAY);
    r->after_att = *st;
    r->rc[R_REATT] = lvec_reanchor_attitude(&r->after_att, 1000 * CK_DAY, q, w);
}

typedef struct {
    unsigned long flips, refused, corrupt, state, missed[NR], differ;
} flip_count;

/* Flip every bit of [off, off + n) of good; the readers in `refuse` must
 * refuse every flip (LVEC_E_CORRUPT or LVEC_E_STATE) and leave their
 * outputs and the state as they were; the others must give what they gave
 * for the unflipped state, outputs included (they do not read the block). */
static void flip_block(const lvec_state *good, const readers *ok, size_t off, size_t n, unsigned refuse,
                       flip_count *c)
{
    size_t bit;
    readers untouched;
    memset(&untouched, 0xE7, sizeof untouched);
    for (bit = 0; bit < 8u * n; bit++) {
        lvec_state s = *good, copy;
        readers r;
        int k;
        ((uint8_t *)&s)[off + bit / 8u] ^= (uint8_t)(1u << (bit % 8u));
        copy = s;
        read_all(&s, &r);
        assert_memory_equal(&s, &copy, sizeof s); /* const readers leave it alone */
        c->flips++;
        for (k = 0; k < NR; k++) {
            if ((refuse & RB(k)) != 0u) {
                if (r.rc[k] == LVEC_E_CORRUPT || r.rc[k] == LVEC_E_STATE) {
                    c->refused++;
                    c->corrupt += (r.rc[k] == LVEC_E_CORRUPT);
                    c->state += (r.rc[k] == LVEC_E_STATE);
                } else {
                    c->missed[k]++;
                }
            } else if (r.rc[k] != ok->rc[k]) {
                c->differ++;
            }
        }
        /* a refusing reader leaves its outputs (and the state) as they were;
         * one that does not read the block gives what it gave */
#define SAME_OR_UNTOUCHED(k, field)                                                                \
    assert_memory_equal(&r.field,                                                                  \
                        ((refuse & RB(k)) != 0u) ? (const void *)&untouched.field : (const void *)&ok->field, \
                        sizeof r.field)
        SAME_OR_UNTOUCHED(R_PREDICT, o_t);
        SAME_OR_UNTOUCHED(R_SUN, o_s);
        SAME_OR_UNTOUCHED(R_SUNCHK, chk);
        SAME_OR_UNTOUCHED(R_ATT, att);
        SAME_OR_UNTOUCHED(R_ILLUM, ill);
        SAME_OR_UNTOUCHED(R_DIAG, d);
        SAME_OR_UNTOUCHED(R_CKPT, ck);
        SAME_OR_UNTOUCHED(R_CKPT, used);
#undef SAME_OR_UNTOUCHED
        if ((refuse & R_ALLBLK) != 0u) {
            assert_memory_equal(&r.after_epoch, &copy, sizeof copy);
            assert_memory_equal(&r.after_l, &copy, sizeof copy);
            assert_memory_equal(&r.after_att, &copy, sizeof copy);
        } else {
            /* nothing reads it: a re-anchor writes the same state as from the unflipped one */
            assert_memory_equal(&r.after_epoch, &ok->after_epoch, sizeof r.after_epoch);
            assert_memory_equal(&r.after_l, &ok->after_l, sizeof r.after_l);
            assert_memory_equal(&r.after_att, &ok->after_att, sizeof r.after_att);
        }
    }
}

static unsigned popcount(unsigned m)
{
    unsigned n = 0;
    for (; m != 0u; m &= m - 1u) {
        n++;
    }
    return n;
}

static void test_bit_flips(void **unused)
{
    int kind, k;
    (void)unused;
    for (kind = 0; kind < CK_NBASE; kind++) {
        enum { B_CORE, B_A1, B_ILLUM, B_ATT, B_MODEL, NB };
        static const char *const blk[NB] = {"core", "a1", "illum", "att", "model"};
        const size_t off[NB] = {offsetof(lvec_state_impl, core), offsetof(lvec_state_impl, a1),
                                offsetof(lvec_state_impl, illum), offsetof(lvec_state_impl, att),
                                offsetof(lvec_state_impl, model)};
        const size_t len[NB] = {sizeof(lvec_core), sizeof(lvec_a1blk), sizeof(lvec_illumblk),
                                sizeof(lvec_attblk), sizeof(lvec_model)};
        /* who must refuse a flip in each block */
        const unsigned every = (1u << NR) - 1u;
        const unsigned refuse[NB] = {every, (kind == CK_BASE_A0) ? 0u : every, RB(R_ILLUM) | R_ALLBLK,
                                     RB(R_ATT) | R_ALLBLK, R_ALLBLK};
        lvec_state good;
        readers ok;
        int b;
        make_state(kind, &good);
        read_all(&good, &ok);
        for (k = 0; k < NR; k++) {
            /* with a1 != 0 the attitude is not modelled */
            const lvec_status want = (kind != CK_BASE_A0 && (k == R_ATT || k == R_REATT)) ? LVEC_E_ATT_A1 : LVEC_OK;
            assert_int_equal(ok.rc[k], want);
        }
        for (b = 0; b < NB; b++) {
            flip_count c;
            memset(&c, 0, sizeof c);
            flip_block(&good, &ok, off[b], len[b], refuse[b], &c);
            printf("    %-9s %-5s %5lu bit flips, %2u readers refuse each: %lu refusals (%lu LVEC_E_CORRUPT, %lu "
                   "LVEC_E_STATE)",
                   ck_base_name[kind], blk[b], c.flips, popcount(refuse[b]), c.refused, c.corrupt, c.state);
            for (k = 0; k < NR; k++) {
                if (c.missed[k] != 0u) {
                    printf("; MISSED by %s: %lu", r_name[k], c.missed[k]);
                }
            }
            printf("\n");
            for (k = 0; k < NR; k++) {
                assert_int_equal(c.missed[k], 0);
            }
            assert_int_equal(c.differ, 0);
            assert_int_equal(c.flips, 8u * len[b]);
            assert_int_equal(c.refused, c.flips * popcount(refuse[b]));
        }
    }
}

/* ---- the checkpoint's layout -------------------------------------------- */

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

static lvec_real lvec_sqrtr(lvec_real x) { return lvec_sqrt(x); }

static lvec_real real_at(const uint8_t *b, size_t off)
{
    lvec_real v;
    memcpy(&v, &b[off], sizeof v); /* little-endian host */
    return v;
}

static void test_checkpoint_layout(void **unused)
{
    const size_t R = sizeof(lvec_real);
    const lvec_real L_O[3] = {LVEC_R(360.0), LVEC_R(-10.0), LVEC_R(480.0)};
    const lvec_real T = LVEC_R(120.0), cz = LVEC_R(0.625);
    lvec_state st;
    lvec_cfg cfg;
    lvec_diagnostics d;
    uint8_t buf[LVEC_CKPT_SIZE + 16], small[LVEC_CKPT_SIZE];
    size_t used = 0, i;
    double L2, Dref;
    (void)unused;
    assert_int_equal(lvec_crc32((const uint8_t *)"123456789", 9u), 0xCBF43926u);
    assert_int_equal(lvec_crc32((const uint8_t *)"123456789", 0u), 0u); /* zlib: crc32 of nothing */
    assert_int_equal(lvec_crc32(NULL, 9u), 0u);                          /* NULL: 0, nothing read */
    ck_base_cfg(CK_BASE_BOTH, &cfg);
    cfg.t_peri = -123456789012LL;
    assert_int_equal(lvec_init_lt(&st, &cfg, L_O, T, cz, 98765432101LL), LVEC_OK);
    assert_int_equal(lvec_diag(&st, &d), LVEC_OK);
    memset(buf, 0xEE, sizeof buf);
    assert_int_equal(lvec_checkpoint(&st, buf, sizeof buf, &used), LVEC_OK);
    assert_int_equal(used, LVEC_CKPT_SIZE);
    assert_int_equal(used, LVEC_DOUBLE ? 288u : 164u);
    assert_int_equal(used, 36u + 31u * R + 4u);
    /* header */
    assert_memory_equal(buf, "LVCK", 4);
    assert_int_equal(ck_le(&buf[4], 2), 4u); /* checkpoint version 4 */
    assert_int_equal(ck_le(&buf[6], 2), LVEC_DOUBLE ? 64u : 32u);
    assert_int_equal(ck_le(&buf[8], 4), LVEC_CKPT_SIZE);
    /* configuration: integers, then reals, in table order */
    assert_int_equal((int64_t)ck_le(&buf[12], 8), cfg.t_peri);
    assert_int_equal(ck_le(&buf[20], 8), cfg.period_ns);
    assert_true(cfg.period_ns != 0u);
    for (i = 0; i < 3; i++) {
        assert_true(real_at(buf, 28u + i * R) == cfg.inertia_B[i]);
        assert_true(real_at(buf, 28u + (3u + i) * R) == cfg.inertia_off_B[i]);
        assert_true(real_at(buf, 28u + (6u + i) * R) == cfg.k_B[i]);
    }
    assert_true(real_at(buf, 28u + 9u * R) == cfg.a0);
    assert_true(real_at(buf, 28u + 10u * R) == cfg.a1);
    assert_true(real_at(buf, 28u + 11u * R) == cfg.r0);
    assert_true(real_at(buf, 28u + 12u * R) == cfg.mu);
    assert_true(real_at(buf, 28u + 13u * R) == cfg.p);
    assert_true(real_at(buf, 28u + 14u * R) == cfg.e);
    assert_true(real_at(buf, 28u + 15u * R) == cfg.sep_tol);
    assert_true(real_at(buf, 28u + 16u * R) == cfg.sun_nu_tol);
    assert_true(real_at(buf, 28u + 17u * R) == cfg.sun_unit_tol);
    assert_true(real_at(buf, 28u + 18u * R) == cfg.quat_unit_tol);
    /* the anchor: t0, l_in (L_O as given), |L|, D = |L|^2 / (2 T), cos_lk */
    assert_int_equal((int64_t)ck_le(&buf[28u + 19u * R], 8), 98765432101LL);
    for (i = 0; i < 3; i++) {
        assert_true(real_at(buf, 36u + 19u * R + i * R) == L_O[i]);
    }
    L2 = (double)L_O[0] * (double)L_O[0] + (double)L_O[1] * (double)L_O[1] + (double)L_O[2] * (double)L_O[2];
    Dref = L2 / (2.0 * (double)T);
    assert_true(real_at(buf, 36u + 22u * R) == d.L);
    assert_true(__builtin_fabs((double)d.L - __builtin_sqrt(L2)) <= 2.0 * (double)LVEC_EPS * __builtin_sqrt(L2));
    assert_true(real_at(buf, 36u + 23u * R) == d.D);
    assert_true(__builtin_fabs((double)d.D - Dref) <= 4.0 * (double)LVEC_EPS * Dref);
    assert_true(real_at(buf, 36u + 24u * R) == cz);
    /* the anchor's attitude: none known after init_lt (all zero) */
    for (i = 0; i < 6; i++) {
        assert_true(real_at(buf, 36u + (25u + i) * R) == LVEC_R(0.0));
    }
    /* the table walk of ckpt_rule.h agrees with these offsets */
    assert_int_equal(g_lay.end, 36u + 31u * R);
    assert_int_equal(ck_find(&g_lay, "t0", 0)->off, 28u + 19u * R);
    assert_int_equal(ck_find(&g_lay, "cos_lk", 0)->off, 36u + 24u * R);
    assert_int_equal(ck_find(&g_lay, "att_q", 0)->off, 36u + 25u * R);
    assert_int_equal(ck_find(&g_lay, "att_D", 0)->off, 36u + 30u * R);
    /* with an attitude (init_omega, torque-free): q as given (normalised), and
     * the attitude's actions are L's (no torque: nothing to convert) */
    {
        const lvec_real w[3] = {LVEC_R(0.02), LVEC_R(-0.01), LVEC_R(0.4)};
        const lvec_real q[4] = {LVEC_R(0.6), LVEC_R(0.0), LVEC_R(0.0), LVEC_R(0.8)};
        lvec_state sa;
        lvec_cfg ca;
        uint8_t ba[LVEC_CKPT_SIZE];
        lvec_diagnostics da;
        ck_base_cfg(CK_BASE_A0, &ca);
        ca.a0 = LVEC_R(0.0);
        assert_int_equal(lvec_init_omega(&sa, &ca, w, q, 0), LVEC_OK);
        assert_int_equal(lvec_checkpoint(&sa, ba, sizeof ba, &used), LVEC_OK);
        assert_int_equal(lvec_diag(&sa, &da), LVEC_OK);
        for (i = 0; i < 4; i++) {
            assert_true(real_at(ba, 36u + (25u + i) * R) == q[i] / lvec_sqrtr(q[0] * q[0] + q[3] * q[3]));
        }
        assert_true(real_at(ba, 36u + 29u * R) == da.L);
        assert_true(real_at(ba, 36u + 30u * R) == da.D);
    }
    /* CRC, and nothing written beyond */
    assert_int_equal(ck_le(&buf[LVEC_CKPT_SIZE - 4], 4), crc32_ref(buf, LVEC_CKPT_SIZE - 4));
    for (i = LVEC_CKPT_SIZE; i < sizeof buf; i++) {
        assert_int_equal(buf[i], 0xEE);
    }
    /* too small a buffer: LVEC_E_RANGE, buffer and *used untouched */
    memset(small, 0xEE, sizeof small);
    used = 7;
    assert_int_equal(lvec_checkpoint(&st, small, sizeof small - 1u, &used), LVEC_E_RANGE);
    assert_int_equal(used, 7);
    for (i = 0; i < sizeof small; i++) {
        assert_int_equal(small[i], 0xEE);
    }
}

/* ---- round trip ------------------------------------------------------------- */

static void same_readers(const lvec_state *a, const lvec_state *b, lvec_time_t t0)
{
    int k;
    for (k = 0; k < 200; k++) {
        const lvec_time_t t = t0 + (lvec_time_t)k * 37 * CK_DAY + 1234567 * k;
        lvec_out oa, ob;
        lvec_angles aa, ab;
        lvec_sun_chk ca, cb;
        lvec_real s[3];
        int32_t rev;
        memset(&oa, 0, sizeof oa);
        memset(&ob, 0, sizeof ob);
        assert_int_equal(lvec_predict_angles(a, t, &oa, &aa), LVEC_OK);
        assert_int_equal(lvec_predict_angles(b, t, &ob, &ab), LVEC_OK);
        assert_memory_equal(&oa, &ob, sizeof oa);
        assert_memory_equal(&aa, &ab, sizeof aa);
        s[0] = (lvec_real)(-__builtin_sin((double)oa.nu_frac + 1e-3));
        s[1] = LVEC_R(0.01);
        s[2] = (lvec_real)(-__builtin_cos((double)oa.nu_frac + 1e-3));
        rev = oa.rev + k % 3 - 1;
        memset(&oa, 0, sizeof oa);
        memset(&ob, 0, sizeof ob);
        assert_int_equal(lvec_predict_sun(a, s, rev, &oa), LVEC_OK);
        assert_int_equal(lvec_predict_sun(b, s, rev, &ob), LVEC_OK);
        assert_memory_equal(&oa, &ob, sizeof oa);
        memset(&ca, 0, sizeof ca);
        memset(&cb, 0, sizeof cb);
        assert_int_equal(lvec_sun_check(a, s, t, &ca), LVEC_OK);
        assert_int_equal(lvec_sun_check(b, s, t, &cb), LVEC_OK);
        assert_memory_equal(&ca, &cb, sizeof ca);
    }
    {
        lvec_diagnostics da, db;
        memset(&da, 0, sizeof da);
        memset(&db, 0, sizeof db);
        assert_int_equal(lvec_diag(a, &da), LVEC_OK);
        assert_int_equal(lvec_diag(b, &db), LVEC_OK);
        assert_memory_equal(&da, &db, sizeof da);
    }
}

static void test_restore_roundtrip(void **unused)
{
    int kind;
    (void)unused;
    for (kind = 0; kind < CK_NBASE; kind++) {
        const lvec_real L[3] = {LVEC_R(-30.0), LVEC_R(120.0), LVEC_R(790.0)};
        lvec_state st, back;
        uint8_t buf[LVEC_CKPT_SIZE + 3];
        size_t used;
        int step;
        make_state(kind, &st);
        for (step = 0; step < 3; step++) {
            if (step == 1) {
                assert_int_equal(lvec_reanchor_epoch(&st, 5000 * CK_DAY + 17), LVEC_OK);
            } else if (step == 2) {
                assert_int_equal(lvec_reanchor_l(&st, L, 6000 * CK_DAY - 3), LVEC_OK);
            }
            assert_int_equal(lvec_checkpoint(&st, buf, sizeof buf, &used), LVEC_OK);
            memset(&back, 0x3C, sizeof back);
            assert_int_equal(lvec_restore(&back, buf, sizeof buf), LVEC_OK); /* longer buffer */
            assert_memory_equal(&back, &st, sizeof st);
            same_readers(&st, &back, 5000 * CK_DAY);
        }
    }
}

/* ---- refusals --------------------------------------------------------------- */

static void test_restore_refuses(void **unused)
{
    int kind;
    unsigned long trunc = 0, flips = 0, lens = 0, hdr = 0;
    (void)unused;
    for (kind = 0; kind < CK_NBASE; kind++) {
        lvec_state st, tgt, before;
        uint8_t buf[LVEC_CKPT_SIZE], bad[LVEC_F64_CKPT_SIZE + 64];
        size_t used, n, bit;
        make_state(kind, &st);
        assert_int_equal(lvec_checkpoint(&st, buf, sizeof buf, &used), LVEC_OK);
        make_state(CK_BASE_A0, &tgt);
        assert_int_equal(lvec_reanchor_epoch(&tgt, 42 * CK_DAY), LVEC_OK);
        before = tgt;
        for (n = 0; n < LVEC_CKPT_SIZE; n++) {
            assert_int_equal(lvec_restore(&tgt, buf, n), LVEC_E_CORRUPT);
            trunc++;
        }
        for (bit = 0; bit < 8u * LVEC_CKPT_SIZE; bit++) {
            lvec_status r;
            memcpy(bad, buf, sizeof buf);
            bad[bit / 8u] ^= (uint8_t)(1u << (bit % 8u));
            r = lvec_restore(&tgt, bad, sizeof buf);
            assert_true(r == LVEC_E_CORRUPT || r == LVEC_E_STATE);
            flips++;
        }
        /* every other length field, with a CRC at its n - 4 over what precedes */
        for (n = 0; n < sizeof bad; n++) {
            size_t k;
            if (n == LVEC_CKPT_SIZE) {
                continue;
            }
            memset(bad, 0, sizeof bad);
            memcpy(bad, buf, sizeof buf);
            ck_put_le(&bad[8], n, 4);
            if (n >= 16u) {
                ck_put_le(&bad[n - 4u], lvec_crc32(bad, n - 4u), 4);
            }
            for (k = 0; k < 2; k++) { /* the exact length and a longer buffer */
                const lvec_status r = lvec_restore(&tgt, bad, (k == 0) ? n : sizeof bad);
                assert_int_equal(r, LVEC_E_CORRUPT);
                lens++;
            }
        }
        /* another version or precision, CRC valid: LVEC_E_STATE; wrong magic: CORRUPT */
        {
            static const size_t at[3] = {4u, 6u, 0u};
            static const uint16_t val[3][3] = {{3u, 5u, 0xFFFFu}, {16u, LVEC_DOUBLE ? 32u : 64u, 0u},
                                               {0x4C56u, 0u, 0xFFFFu}};
            int f, v;
            for (f = 0; f < 3; f++) {
                for (v = 0; v < 3; v++) {
                    memcpy(bad, buf, sizeof buf);
                    ck_put_le(&bad[at[f]], val[f][v], 2);
                    ck_reseal(bad);
                    assert_int_equal(lvec_restore(&tgt, bad, sizeof buf),
                                     (f < 2) ? LVEC_E_STATE : LVEC_E_CORRUPT);
                    hdr++;
                }
            }
        }
        assert_memory_equal(&tgt, &before, sizeof tgt);
    }
    /* a real checkpoint of the other precision (lvec_f32_* / lvec_f64_* from liblvec.a) */
    {
#if LVEC_DOUBLE
#define OTHER(name) lvec_f32_##name
#define OR(x) (x##f)
        typedef float oreal;
#else
#define OTHER(name) lvec_f64_##name
#define OR(x) (x)
        typedef double oreal;
#endif
        const oreal L[3] = {OR(300.0), OR(100.0), OR(500.0)};
        OTHER(cfg) oc;
        OTHER(state) os;
        uint8_t ob[LVEC_F64_CKPT_SIZE + 8];
        lvec_state tgt, before;
        size_t used;
        assert_int_equal(OTHER(cfg_defaults)(&oc), LVEC_OK);
        oc.inertia_B[0] = OR(1200.0);
        oc.inertia_B[1] = OR(1700.0);
        oc.inertia_B[2] = OR(2100.0);
        oc.a0 = OR(3.0e-4);
        oc.r0 = OR(1.495978707e11);
        oc.mu = OR(1.32712440018e20);
        oc.p = OR(1.3e11);
        oc.e = OR(0.3);
        assert_int_equal(OTHER(init_lt)(&os, &oc, L, OR(120.0), OR(0.5), 0), LVEC_OK);
        assert_int_equal(OTHER(checkpoint)(&os, ob, sizeof ob, &used), LVEC_OK);
        assert_int_equal(used, LVEC_DOUBLE ? LVEC_F32_CKPT_SIZE : LVEC_F64_CKPT_SIZE);
        make_state(CK_BASE_A1, &tgt);
        before = tgt;
        assert_int_equal(lvec_restore(&tgt, ob, sizeof ob), LVEC_E_STATE);
        assert_memory_equal(&tgt, &before, sizeof tgt);
        hdr++;
#undef OTHER
#undef OR
    }
    printf("    refused with the state untouched: %lu truncations, %lu single-bit flips, %lu "
           "length fields, %lu other versions/precisions/magics\n",
           trunc, flips, lens, hdr);
}

/* ---- contents outside the tables' ranges ---------------------------------------- */

/* Every element just outside each end of its range, and NaN, with the other
 * fields as checkpointed: lvec_build returns the table's status (NaN:
 * LVEC_E_NONFINITE), restore refuses with the state untouched. */
static void test_restore_content(void **unused)
{
    int kind;
    unsigned long rows = 0;
    (void)unused;
    for (kind = 0; kind < CK_NBASE; kind++) {
        lvec_state st, tgt, before, scratch;
        uint8_t buf[LVEC_CKPT_SIZE];
        size_t used;
        unsigned i;
        make_state(kind, &st);
        assert_int_equal(lvec_checkpoint(&st, buf, sizeof buf, &used), LVEC_OK);
        make_state(CK_BASE_A0, &tgt);
        before = tgt;
        for (i = 0; i < g_lay.n; i++) {
            const ck_elem *e = &g_lay.e[i];
            const lvec_real v[3] = {ck_next((lvec_real)e->lo, 0), ck_next((lvec_real)e->hi, 1),
                                    ck_real(CK_QNAN)};
            int j;
            if (e->kind != CK_REAL) {
                continue;
            }
            for (j = 0; j < 3; j++) {
                uint8_t bad[LVEC_CKPT_SIZE];
                lvec_cfg cfg;
                lvec_prim pr;
                lvec_status rc;
                memcpy(bad, buf, sizeof bad);
                ck_set_real(bad, e, v[j]);
                ck_reseal(bad);
                ck_decode(&g_lay, bad, &cfg, &pr);
                rc = lvec_rebuild(lvec_impl(&scratch), &cfg, &pr);
                if (rc != ((j == 2) ? LVEC_E_NONFINITE : e->st)) {
                    printf("    %s[%u] %s: build gives %s, the table says %s\n", e->name, e->elem,
                           j == 0 ? "below lo" : j == 1 ? "above hi" : "NaN", lvec_status_name(rc),
                           lvec_status_name((j == 2) ? LVEC_E_NONFINITE : e->st));
                }
                assert_int_equal(rc, (j == 2) ? LVEC_E_NONFINITE : e->st);
                assert_int_equal(lvec_restore(&tgt, bad, sizeof bad), LVEC_E_CORRUPT);
                rows++;
            }
        }
        assert_memory_equal(&tgt, &before, sizeof tgt);
    }
    printf("    %lu out-of-range checkpoints refused with the table's status\n", rows);
}

#if LVEC_WITH_A1
/* jacobi_theta_inv depends only on the direction of (s, c): huge values
 * (near a separatrix) give the angle of the scaled-down vector, no overflow */
static void test_theta_inv_huge(void **unused)
{
    lvec_jacobi_prep jp;
    lvec_real a, b, agm, s;
    (void)unused;
    lvec_ellip_agm(LVEC_R(0.3), LVEC_R(0.7), &agm, &s);
    lvec_jacobi_init(LVEC_R(0.3), LVEC_R(0.7), agm, &jp);
    a = lvec_jacobi_theta_inv(&jp, LVEC_R(-3.0e23), LVEC_R(1.0));
    b = lvec_jacobi_theta_inv(&jp, LVEC_R(-1.0), LVEC_R(1.0) / LVEC_R(3.0e23));
    assert_true(a == b);
    a = lvec_jacobi_theta_inv(&jp, LVEC_R(2.0), LVEC_R(4.0e20));
    b = lvec_jacobi_theta_inv(&jp, LVEC_R(2.0) / LVEC_R(4.0e20), LVEC_R(1.0));
    assert_true(a == b);
}
#endif

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_no_padding),        cmocka_unit_test(test_bit_flips),
        cmocka_unit_test(test_checkpoint_layout), cmocka_unit_test(test_restore_roundtrip),
        cmocka_unit_test(test_restore_refuses),   cmocka_unit_test(test_restore_content),
#if LVEC_WITH_A1
        cmocka_unit_test(test_theta_inv_huge),
#endif
    };
    return cmocka_run_group_tests(tests, setup, NULL);
}
