/*
 * test_ckpt_repro.c - the reproducers of issue 14, rebuilt for layout 3.
 * Each failed on the module of layout 2 (the checkpoint was the state's
 * bytes, derived fields included) and passes now that a checkpoint holds
 * the configuration and the anchor's primary quantities only, and restore
 * rebuilds through lvec_build:
 *   (a) an a1 checkpoint with sol_a1.t0 = 1e12 was accepted: now the a1
 *       solution is not in the checkpoint; 1e12 written into every real of
 *       the payload, and every byte at every value, is refused or rebuilds
 *       the a1 block that lvec_build writes (its phase t0 in [-1/2, 1/2]);
 *   (b) rev0 + 1, nu0 + 0.5 forgeries of derived fields: nothing derived is
 *       stored; a forged t0 restores to exactly lvec_build's state for that
 *       t0, whose rev0 and nu0 are the anomaly at t0, and every accepted
 *       forgery's rev0 and nu0 are the anomaly at its own t0;
 *   (c) the sun_unit_tol limit mismatch (init accepted what restore refused):
 *       sun_unit_tol and quat_unit_tol at the largest value below 0.5 and at
 *       0.5 (ranges are inclusive): init, checkpoint, restore all accept and
 *       predict bit-identically; just above 0.5 both refuse;
 *   (d) every configuration real (LVEC_CFG_REAL_FIELDS) at each end of its
 *       range (for e, the largest value below 1) and just outside, the other
 *       fields nominal: where init accepts, checkpoint and restore give the
 *       same state and bit-identical predictions, and a nominal checkpoint
 *       forged with the value is that init's checkpoint byte for byte;
 *       where init refuses, restore of the forged checkpoint refuses too;
 *   (e) found while porting (fails until fixed in fsw/state/layout.h): a pure
 *       spin about the axis of smallest moment at I1 = LVEC_INERTIA_MIN, or
 *       largest at I3 = LVEC_INERTIA_MAX, is refused by init when its D
 *       rounds past the end of D's range.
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

static void checkpoint_of(const lvec_state *st, uint8_t buf[LVEC_CKPT_SIZE])
{
    size_t used = 0;
    assert_int_equal(lvec_checkpoint(st, buf, LVEC_CKPT_SIZE, &used), LVEC_OK);
    assert_int_equal(used, LVEC_CKPT_SIZE);
}

/* Every reader of two states gives bit-identical results over a spread of times. */
static void same_predictions(const lvec_state *a, const lvec_state *b)
{
    lvec_diagnostics d;
    unsigned k;
    assert_int_equal(lvec_diag(a, &d), LVEC_OK);
    for (k = 0; k < CK_NT; k++) {
        const lvec_time_t t = ck_time(d.t0, 3.0e10, k);
        lvec_out oa, ob;
        lvec_angles aa, ab;
        lvec_status ra, rb;
        memset(&oa, 0, sizeof oa);
        memset(&ob, 0, sizeof ob);
        ra = lvec_predict_angles(a, t, &oa, &aa);
        rb = lvec_predict_angles(b, t, &ob, &ab);
        assert_int_equal(ra, rb);
        if (ra == LVEC_OK) {
            assert_memory_equal(&oa, &ob, sizeof oa);
            assert_memory_equal(&aa, &ab, sizeof aa);
        }
    }
}

/* ---- (a) the a1 solution is not in the checkpoint ---------------------------- */

typedef struct {
    ck_tally t;
    unsigned long bad;
    double worst_t0; /* largest |a1.t0| of an accepted a1 state */
} a1_count;

/* Restore b (already sealed) and apply the rule; an accepted state with the
 * a1 solution in use has lvec_build's a1 block, its phase in [-1/2, 1/2]. */
static void a1_try(const uint8_t *b, a1_count *c)
{
    lvec_state st, before;
    lvec_status rc;
    const char *why;
    memset(&st, 0x5A, sizeof st);
    before = st;
    rc = lvec_restore(&st, b, LVEC_CKPT_SIZE);
    why = ck_judge(&g_lay, b, LVEC_CKPT_SIZE, rc, &st, &before, &c->t);
    if (why == NULL && rc == LVEC_OK && (lvec_cimpl(&st)->core.flags & LVEC_FLAG_A1) != 0u) {
        const double t0 = (double)lvec_cimpl(&st)->a1.t0;
        const double m = (t0 < 0.0) ? -t0 : t0;
        c->worst_t0 = (m > c->worst_t0) ? m : c->worst_t0;
        if (!(m <= 0.5)) {
            why = "a1 phase t0 outside [-1/2, 1/2]";
        }
    }
    if (why != NULL) {
        if (c->bad < 8u) {
            printf("    RULE BROKEN: %s\n", why);
        }
        c->bad++;
    }
}

static void test_a1_t0_forgery(void **unused)
{
    int kind;
    (void)unused;
    /* nothing of the a1 block is in a checkpoint: it is the header, the
     * configuration, the anchor and the CRC (the tables' sum), and smaller
     * than the a1 block alone */
    assert_int_equal(LVEC_CKPT_SIZE, g_lay.end + 4u);
    assert_true(LVEC_CKPT_SIZE < sizeof(lvec_a1blk));
    for (kind = CK_BASE_A1; kind <= CK_BASE_BOTH; kind++) {
        lvec_state st;
        uint8_t good[LVEC_CKPT_SIZE];
        a1_count c;
        unsigned i, v;
        memset(&c, 0, sizeof c);
        assert_int_equal(ck_base_state(kind, &st), LVEC_OK);
        assert_true((lvec_cimpl(&st)->core.flags & LVEC_FLAG_A1) != 0u);
        checkpoint_of(&st, good);
        /* the old forgery: 1e12 wherever a real is */
        for (i = 0; i < g_lay.n; i++) {
            uint8_t b[LVEC_CKPT_SIZE];
            if (g_lay.e[i].kind != CK_REAL) {
                continue;
            }
            memcpy(b, good, sizeof b);
            ck_set_real(b, &g_lay.e[i], LVEC_R(1.0e12));
            ck_reseal(b);
            a1_try(b, &c);
        }
        /* and any forged byte */
        for (i = 0; i < LVEC_CKPT_SIZE - 4u; i++) {
            for (v = 0; v < 256u; v++) {
                uint8_t b[LVEC_CKPT_SIZE];
                if (v == good[i]) {
                    continue;
                }
                memcpy(b, good, sizeof b);
                b[i] = (uint8_t)v;
                ck_reseal(b);
                a1_try(b, &c);
            }
        }
        printf("    (a) %s: %lu forgeries (1e12 in each real, every byte at every value): %lu "
               "refused, %lu rebuilt; largest |a1 t0| %.3f turn\n",
               ck_base_name[kind], c.t.tried, c.t.refused, c.t.accepted, c.worst_t0);
        assert_int_equal(c.bad, 0);
        assert_true(c.t.accepted > 0u && c.t.refused > 0u);
    }
}

/* ---- (b) nothing derived is stored -------------------------------------------- */

/* rev0 and nu0 of st are the anomaly at its own t0, as st predicts it. */
static int anchor_consistent(const lvec_state *st)
{
    lvec_diagnostics d;
    lvec_out o;
    if (lvec_diag(st, &d) != LVEC_OK || lvec_predict(st, d.t0, &o) != LVEC_OK) {
        return 0;
    }
    return o.rev == d.rev0 && ck_bits_of(o.nu_frac) == ck_bits_of(d.nu0);
}

static void test_derived_not_stored(void **unused)
{
    int kind;
    unsigned long forged = 0, checked = 0;
    (void)unused;
    for (kind = 0; kind < CK_NBASE; kind++) {
        const ck_elem *et0 = ck_find(&g_lay, "t0", 0);
        lvec_state st;
        lvec_cfg cfg;
        lvec_prim pr;
        lvec_diagnostics d0;
        uint8_t good[LVEC_CKPT_SIZE];
        double P;
        unsigned i, v;
        assert_non_null(et0);
        assert_int_equal(ck_base_state(kind, &st), LVEC_OK);
        checkpoint_of(&st, good);
        assert_int_equal(lvec_diag(&st, &d0), LVEC_OK);
        ck_decode(&g_lay, good, &cfg, &pr);
        P = ck_period_ms(&cfg);
        assert_true(anchor_consistent(&st));
        /* a forged t0: exactly lvec_build's state for it, with the anomaly at it */
        {
            const lvec_time_t tp = cfg.t_peri;
            const lvec_time_t ts[] = {d0.t0 + 1,
                                      d0.t0 - 1,
                                      ck_tadd(d0.t0, P),           /* rev0 + 1, about */
                                      ck_tadd(d0.t0, 0.5 / 6.283185307179586 * P), /* nu0 + 0.5, about */
                                      ck_tadd(d0.t0, -CK_DAY * 1.0),
                                      ck_tadd(d0.t0, 1000.0 * P),
                                      tp,
                                      ck_tadd(tp, 0.5 * P), /* aphelion: nu = +-pi */
                                      ck_tadd(tp, 0.5 * P) - 1,
                                      ck_tadd(tp, 0.5 * P) + 1};
            size_t k;
            for (k = 0; k < sizeof ts / sizeof ts[0]; k++) {
                uint8_t b[LVEC_CKPT_SIZE];
                lvec_state back, ref;
                lvec_prim p2 = pr;
                lvec_diagnostics d;
                lvec_out o;
                memcpy(b, good, sizeof b);
                ck_set_int(b, et0, (uint64_t)ts[k]);
                ck_reseal(b);
                memset(&back, 0x11, sizeof back);
                assert_int_equal(lvec_restore(&back, b, sizeof b), LVEC_OK);
                p2.t0 = ts[k];
                memset(&ref, 0x22, sizeof ref);
                assert_int_equal(lvec_rebuild(lvec_impl(&ref), &cfg, &p2), LVEC_OK);
                assert_memory_equal(&back, &ref, sizeof ref);
                /* rev0, nu0: the anomaly at t0, the same as the original state's at t0 */
                assert_int_equal(lvec_diag(&back, &d), LVEC_OK);
                assert_int_equal(lvec_predict(&st, ts[k], &o), LVEC_OK);
                assert_int_equal(d.t0, ts[k]);
                assert_int_equal(d.rev0, o.rev);
                assert_true(ck_bits_of(d.nu0) == ck_bits_of(o.nu_frac));
                assert_true(anchor_consistent(&back));
                forged++;
            }
        }
        /* any accepted single-byte forgery: its rev0 and nu0 are its t0's */
        for (i = 12; i < LVEC_CKPT_SIZE - 4u; i++) {
            for (v = 0; v < 256u; v += 5u) {
                uint8_t b[LVEC_CKPT_SIZE];
                lvec_state back;
                memcpy(b, good, sizeof b);
                b[i] = (uint8_t)(good[i] ^ (v | 1u));
                ck_reseal(b);
                if (lvec_restore(&back, b, sizeof b) == LVEC_OK) {
                    assert_true(anchor_consistent(&back));
                    checked++;
                }
            }
        }
    }
    printf("    (b) %lu forged epochs restore to lvec_build's state with the anomaly at t0; "
           "%lu accepted byte forgeries all have rev0, nu0 of their t0\n",
           forged, checked);
}

/* ---- (c) the tolerance limits are inclusive, in init and restore alike ---------- */

static void test_unit_tol_limits(void **unused)
{
    const lvec_real below = ck_next(LVEC_R(0.5), 0);
    const lvec_real vals[3] = {below, LVEC_R(0.5), ck_next(LVEC_R(0.5), 1)};
    const lvec_real w[3] = {LVEC_R(0.02), LVEC_R(-0.01), LVEC_R(0.4)};
    int f, j;
    (void)unused;
    /* the values of the issue */
#if LVEC_DOUBLE
    assert_true(below == 0.49999999999999994);
#else
    assert_true(below == 0.49999997f);
#endif
    for (f = 0; f < 2; f++) { /* sun_unit_tol, quat_unit_tol */
        const ck_elem *e = ck_find(&g_lay, (f == 0) ? "sun_unit_tol" : "quat_unit_tol", 0);
        assert_non_null(e);
        assert_true((lvec_real)e->hi == LVEC_R(0.5));
        for (j = 0; j < 3; j++) {
            const lvec_real tol = vals[j];
            /* a vector norm just inside the tolerance: the quaternion's (quat_unit_tol)
             * or the sun vector's (sun_unit_tol) */
            const lvec_real s = LVEC_R(1.0) + tol * LVEC_R(0.99), sq = (f == 1) ? s : LVEC_R(1.0);
            const lvec_real q[4] = {LVEC_R(0.6) * sq, LVEC_R(0.0), LVEC_R(0.0), LVEC_R(0.8) * sq};
            lvec_cfg cfg;
            lvec_state st, back, before;
            uint8_t buf[LVEC_CKPT_SIZE], nom[LVEC_CKPT_SIZE];
            ck_base_cfg(CK_BASE_BOTH, &cfg);
            /* the nominal checkpoint, forged with the value */
            assert_int_equal(ck_base_state(CK_BASE_BOTH, &st), LVEC_OK);
            checkpoint_of(&st, nom);
            ck_set_real(nom, e, tol);
            ck_reseal(nom);
            if (f == 0) {
                cfg.sun_unit_tol = tol;
            } else {
                cfg.quat_unit_tol = tol;
            }
            memset(&back, 0x33, sizeof back);
            before = back;
            if (j == 2) { /* just above 0.5: refused by init and by restore */
                assert_int_equal(lvec_init_omega(&st, &cfg, w, q, 0), LVEC_E_TOL);
                assert_int_equal(lvec_restore(&back, nom, sizeof nom), LVEC_E_CORRUPT);
                assert_memory_equal(&back, &before, sizeof back);
                continue;
            }
            assert_int_equal(lvec_restore(&back, nom, sizeof nom), LVEC_OK);
            assert_int_equal(lvec_init_omega(&st, &cfg, w, q, 5 * CK_DAY), LVEC_OK);
            checkpoint_of(&st, buf);
            assert_int_equal(lvec_restore(&back, buf, sizeof buf), LVEC_OK);
            assert_memory_equal(&back, &st, sizeof st);
            same_predictions(&st, &back);
            if (f == 0) { /* a sun vector of norm 1 + 0.99 tol: accepted by both, the same */
                const lvec_real sv[3] = {LVEC_R(0.6) * s, LVEC_R(0.0), LVEC_R(-0.8) * s};
                lvec_out oa, ob;
                memset(&oa, 0, sizeof oa);
                memset(&ob, 0, sizeof ob);
                assert_int_equal(lvec_predict_sun(&st, sv, 3, &oa), LVEC_OK);
                assert_int_equal(lvec_predict_sun(&back, sv, 3, &ob), LVEC_OK);
                assert_memory_equal(&oa, &ob, sizeof oa);
            }
        }
    }
}

/* ---- (d) every configuration real at the ends of its range --------------------- */

static void test_cfg_extremes(void **unused)
{
    const lvec_real L_O[3] = {LVEC_R(360.0), LVEC_R(-10.0), LVEC_R(480.0)};
    const lvec_real T = LVEC_R(120.0), cz = LVEC_R(0.75);
    const lvec_time_t t0 = 250 * CK_DAY + 7;
    lvec_cfg nom;
    lvec_state st0;
    uint8_t nbuf[LVEC_CKPT_SIZE];
    unsigned i, accepted = 0, refused = 0;
    (void)unused;
    ck_base_cfg(CK_BASE_BOTH, &nom);
    nom.period_ns = 0u; /* the orbit from mu, p, e: each may move alone */
    assert_int_equal(lvec_init_lt(&st0, &nom, L_O, T, cz, t0), LVEC_OK);
    assert_true((lvec_cimpl(&st0)->core.flags & LVEC_FLAG_A1) != 0u);
    checkpoint_of(&st0, nbuf);
    /* the upper end of e is the largest real below 1 */
    assert_true((lvec_real)ck_find(&g_lay, "e", 0)->hi == ck_next(LVEC_R(1.0), 0));
    for (i = 0; i < g_lay.n; i++) {
        const ck_elem *e = &g_lay.e[i];
        const lvec_real lo = (lvec_real)e->lo, hi = (lvec_real)e->hi;
        const lvec_real v[4] = {lo, hi, ck_next(lo, 0), ck_next(hi, 1)};
        int j;
        if (e->part != CK_CFG || e->kind != CK_REAL) {
            continue;
        }
        for (j = 0; j < 4; j++) {
            lvec_cfg cfg = nom;
            lvec_state st, back, before;
            uint8_t buf[LVEC_CKPT_SIZE], forged[LVEC_CKPT_SIZE];
            lvec_status ri, rr;
            memcpy((uint8_t *)&cfg + e->mem, &v[j], sizeof v[j]);
            memcpy(forged, nbuf, sizeof forged);
            ck_set_real(forged, e, v[j]);
            ck_reseal(forged);
            memset(&st, 0x44, sizeof st);
            memset(&back, 0x55, sizeof back);
            before = back;
            ri = lvec_init_lt(&st, &cfg, L_O, T, cz, t0);
            rr = lvec_restore(&back, forged, sizeof forged);
            printf("    (d) %-13s[%u] %-3s init %-17s restore of the forged checkpoint %s\n", e->name,
                   e->elem, j == 0 ? "lo" : j == 1 ? "hi" : j == 2 ? "lo-" : "hi+",
                   lvec_status_name(ri), lvec_status_name(rr));
            if (j >= 2) { /* outside: the table's status, and restore refuses */
                assert_int_equal(ri, e->st);
            }
            if (ri != LVEC_OK) {
                assert_int_equal(rr, LVEC_E_CORRUPT);
                assert_memory_equal(&back, &before, sizeof back);
                refused++;
                continue;
            }
            /* init accepts: its checkpoint is the forged one, and restores to it */
            checkpoint_of(&st, buf);
            assert_memory_equal(buf, forged, sizeof buf);
            assert_int_equal(rr, LVEC_OK);
            assert_memory_equal(&back, &st, sizeof st);
            memset(&back, 0x66, sizeof back);
            assert_int_equal(lvec_restore(&back, buf, sizeof buf), LVEC_OK);
            assert_memory_equal(&back, &st, sizeof st);
            same_predictions(&st, &back);
            accepted++;
        }
    }
    printf("    (d) %u values accepted by init (and restore, identically), %u refused by both\n",
           accepted, refused);
    assert_true(accepted > 0u && refused > 0u);
}

/* ---- (e) found while porting: the energy at the ends of the moment domain ---- */

/* A pure spin about the axis of smallest moment with I1 = LVEC_INERTIA_MIN
 * (T = L^2 / (2 Imin)), or of largest with I3 = LVEC_INERTIA_MAX
 * (T = L^2 / (2 Imax)), is inside every documented range (lvec_fields.h:
 * LVEC_E_ENERGY is T outside [L^2/(2 Imax), L^2/(2 Imin)], inclusive), and
 * the polhode accepts D within 8 eps of I1 or I3 (model/polhode.c,
 * LVEC_POLHODE_ROUND). Init must accept every such body; the range of the
 * primary quantity D in state/layout.h, [LVEC_INERTIA_MIN, LVEC_INERTIA_MAX]
 * without that allowance, refuses those whose D = (L/2)(L/T) rounds past
 * the end (measured: 4 to 6 % and 12 to 13 % of them). Fix: D's range
 * [LVEC_INERTIA_MIN / 2, 2 LVEC_INERTIA_MAX]; the polhode bounds D tightly. */
static void test_energy_at_domain_end(void **unused)
{
    const lvec_real q[4] = {LVEC_R(1.0), LVEC_R(0.0), LVEC_R(0.0), LVEC_R(0.0)};
    int j, k;
    unsigned refused[2] = {0, 0}, tried = 0;
    (void)unused;
    for (j = 0; j < 2; j++) {
        for (k = 0; k < 500; k++) {
            lvec_cfg cfg;
            lvec_state st;
            lvec_real w[3] = {LVEC_R(0.0), LVEC_R(0.0), LVEC_R(0.0)};
            lvec_status rc;
            ck_base_cfg(CK_BASE_A0, &cfg);
            cfg.a0 = LVEC_R(0.0);
            if (j == 0) { /* about x, the smallest moment, at the domain's lower end */
                cfg.inertia_B[0] = (lvec_real)LVEC_INERTIA_MIN;
                cfg.inertia_B[1] = (lvec_real)1.5e-6;
                cfg.inertia_B[2] = (lvec_real)2.0e-6;
                w[0] = (lvec_real)(10.0 + 0.0137 * k);
            } else { /* about z, the largest moment, at the domain's upper end */
                cfg.inertia_B[0] = (lvec_real)5.0e8;
                cfg.inertia_B[1] = (lvec_real)7.0e8;
                cfg.inertia_B[2] = (lvec_real)LVEC_INERTIA_MAX;
                w[2] = (lvec_real)(1.0e-3 + 1.37e-6 * k);
            }
            rc = lvec_init_omega(&st, &cfg, w, q, 0);
            tried++;
            if (rc != LVEC_OK) {
                if (refused[j] == 0u) {
                    printf("    (e) pure spin about the %s axis, moment %g, w %.9g: %s\n",
                           j == 0 ? "smallest" : "largest", j == 0 ? LVEC_INERTIA_MIN : LVEC_INERTIA_MAX,
                           (double)(w[0] + w[2]), lvec_status_name(rc));
                }
                refused[j]++;
            }
        }
    }
    printf("    (e) %u pure spins at the ends of the moment domain: %u (smallest axis) + %u "
           "(largest axis) refused by init\n",
           tried, refused[0], refused[1]);
    assert_int_equal(refused[0] + refused[1], 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_a1_t0_forgery),
        cmocka_unit_test(test_derived_not_stored),
        cmocka_unit_test(test_unit_tol_limits),
        cmocka_unit_test(test_cfg_extremes),
        cmocka_unit_test(test_energy_at_domain_end),
    };
    return cmocka_run_group_tests(tests, setup, NULL);
}
