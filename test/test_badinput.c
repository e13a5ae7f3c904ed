/*
 * test_badinput.c - the bad-input catalogue (docs/robustness.md): one table
 * row per bad input, across every public function. Each row starts from a
 * good set of arguments and a valid state, spoils one thing, calls the
 * function and requires (1) the expected status and (2) the caller's state
 * and output objects byte-identical afterwards (memcmp against a snapshot).
 * Field sweeps (every real of lvec_cfg and every real input argument, with
 * NaN, +Inf, -Inf and the smallest subnormal) expand into rows of the same
 * table. Special values are made from their bit patterns, so this test runs
 * unchanged under floating-point traps (the f32-fpe, f64-fpe variants):
 * the module must check them before it computes with them.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "lvec_test.h"

/* Special values by kind (no floating-point operation makes them). */
enum { V_NAN, V_PINF, V_NINF, V_DENORM, V_NKINDS };
static const char *const vname[V_NKINDS] = {"NaN", "+Inf", "-Inf", "subnormal"};
static lvec_real special(int kind)
{
    switch (kind) {
    case V_NAN: return from_bits(BITS_NAN);
    case V_PINF: return from_bits(BITS_INF);
    case V_NINF: return from_bits(BITS_INF | BITS_SIGN);
    default: return from_bits(BITS_DENORM);
    }
}

/* ---- the arguments of every call, good by default ------------------------ */
typedef struct {
    lvec_cfg cfg;
    lvec_state st;        /* valid unless a row spoils it */
    lvec_real w[3], q[4]; /* lvec_init_omega */
    lvec_real L[3], T, cz; /* lvec_init_lt, lvec_reanchor_l (L) */
    lvec_real s[3];       /* sun vector */
    lvec_time_t t, t0;
    int32_t rev;
    uint8_t buf[LVEC_CKPT_SIZE + 8u];
    size_t len, used;
    unsigned null_arg;    /* 1-based index of the pointer argument passed as NULL */
    lvec_out out;
    lvec_angles ang;
    lvec_diagnostics diag;
    lvec_sun_chk chk;
    lvec_jac jac;         /* lvec_predict_jac */
    lvec_est est;         /* the estimator, valid unless a row spoils it */
    lvec_est_cfg ecfg;
    lvec_est_out eout;
    lvec_state st2;       /* lvec_est_state's output */
    lvec_real y[3], sig;  /* a measurement at ty */
    lvec_time_t ty;
} args;

#define T_DAY 86400000LL

static void good_args(args *a)
{
    size_t used;
    memset(a, 0, sizeof *a);
    assert_int_equal(lvec_cfg_defaults(&a->cfg), LVEC_OK);
    a->cfg.inertia_B[0] = LVEC_R(2000.0);
    a->cfg.inertia_B[1] = LVEC_R(1500.0);
    a->cfg.inertia_B[2] = LVEC_R(1000.0);
    a->cfg.a0 = LVEC_R(2.3e-5);
    a->cfg.r0 = LVEC_R(1.495978707e11);
    a->cfg.mu = LVEC_R(1.32712440018e20);
    a->cfg.p = LVEC_R(1.4915e11);
    a->cfg.e = LVEC_R(0.0167);
    a->cfg.t_peri = -100 * T_DAY;
    a->w[0] = LVEC_R(0.01);
    a->w[1] = LVEC_R(-0.02);
    a->w[2] = LVEC_R(0.3);
    a->q[0] = LVEC_R(0.8);
    a->q[1] = LVEC_R(0.0);
    a->q[2] = LVEC_R(0.6);
    a->q[3] = LVEC_R(0.0);
    /* |L| = 600: T in [600^2/4000, 600^2/2000] = [90, 180] */
    a->L[0] = LVEC_R(360.0);
    a->L[1] = LVEC_R(0.0);
    a->L[2] = LVEC_R(480.0);
    a->T = LVEC_R(120.0);
    a->cz = LVEC_R(0.5);
    a->s[0] = LVEC_R(0.0);
    a->s[1] = LVEC_R(0.0);
    a->s[2] = LVEC_R(-1.0);
    a->t0 = 5 * T_DAY;
    a->t = 400 * T_DAY;
    a->rev = 0;
    a->len = sizeof a->buf;
    assert_int_equal(lvec_init_omega(&a->st, &a->cfg, a->w, a->q, a->t0), LVEC_OK);
    assert_int_equal(lvec_checkpoint(&a->st, a->buf, a->len, &used), LVEC_OK);
    assert_int_equal(used, LVEC_CKPT_SIZE);
    /* the estimator from that state, and a measurement a day later on the prediction */
    assert_int_equal(lvec_est_cfg_defaults(&a->ecfg), LVEC_OK);
    a->ecfg.a0 = LVEC_R(3.0e-5);
    a->ecfg.sigma_a0 = LVEC_R(7.0e-6);
    assert_int_equal(lvec_est_init(&a->est, &a->st, &a->ecfg), LVEC_OK);
    a->ty = a->t0 + T_DAY;
    {
        lvec_out o;
        assert_int_equal(lvec_predict(&a->st, a->ty, &o), LVEC_OK);
        memcpy(a->y, o.l_O, sizeof a->y);
    }
    a->sig = LVEC_R(1e-3);
    a->st2 = a->st;
}

/* ---- the call ------------------------------------------------------------ */
enum {
    FN_INIT_OMEGA, FN_INIT_LT, FN_PREDICT, FN_PREDICT_SUN, FN_SUN_CHECK, FN_REANCHOR_EPOCH,
    FN_REANCHOR_L, FN_CFG_DEFAULTS, FN_CHECKPOINT, FN_RESTORE, FN_PREDICT_ANGLES, FN_DIAG,
    FN_PREDICT_JAC, FN_EST_CFG_DEFAULTS, FN_EST_INIT, FN_EST_UPDATE, FN_EST_GET, FN_EST_STATE, FN_N
};
static const char *const fn_name[FN_N] = {
    "init_omega", "init_lt", "predict", "predict_sun", "sun_check", "reanchor_epoch",
    "reanchor_l", "cfg_defaults", "checkpoint", "restore", "predict_angles", "diag",
    "predict_jac", "est_cfg_defaults", "est_init", "est_update", "est_get", "est_state"};

#define P(i, p) ((a->null_arg == (i)) ? NULL : (p))
static lvec_status call(args *a, int fn)
{
    switch (fn) {
    case FN_INIT_OMEGA:
        return lvec_init_omega(P(1, &a->st), P(2, &a->cfg), P(3, a->w), P(4, a->q), a->t0);
    case FN_INIT_LT:
        return lvec_init_lt(P(1, &a->st), P(2, &a->cfg), P(3, a->L), a->T, a->cz, a->t0);
    case FN_PREDICT: return lvec_predict(P(1, &a->st), a->t, P(2, &a->out));
    case FN_PREDICT_SUN: return lvec_predict_sun(P(1, &a->st), P(2, a->s), a->rev, P(3, &a->out));
    case FN_SUN_CHECK: return lvec_sun_check(P(1, &a->st), P(2, a->s), a->t, P(3, &a->chk));
    case FN_REANCHOR_EPOCH: return lvec_reanchor_epoch(P(1, &a->st), a->t);
    case FN_REANCHOR_L: return lvec_reanchor_l(P(1, &a->st), P(2, a->L), a->t);
    case FN_CFG_DEFAULTS: return lvec_cfg_defaults(P(1, &a->cfg));
    case FN_CHECKPOINT:
        return lvec_checkpoint(P(1, &a->st), P(2, a->buf), a->len, P(3, &a->used));
    case FN_PREDICT_ANGLES: return lvec_predict_angles(P(1, &a->st), a->t, P(2, &a->out), P(3, &a->ang));
    case FN_DIAG: return lvec_diag(P(1, &a->st), P(2, &a->diag));
    case FN_PREDICT_JAC: return lvec_predict_jac(P(1, &a->st), a->t, P(2, &a->out), P(3, &a->jac));
    case FN_EST_CFG_DEFAULTS: return lvec_est_cfg_defaults(P(1, &a->ecfg));
    case FN_EST_INIT: return lvec_est_init(P(1, &a->est), P(2, &a->st), P(3, &a->ecfg));
    case FN_EST_UPDATE: return lvec_est_update(P(1, &a->est), a->ty, P(2, a->y), a->sig);
    case FN_EST_GET: return lvec_est_get(P(1, &a->est), P(2, &a->eout));
    case FN_EST_STATE: return lvec_est_state(P(1, &a->est), P(2, &a->st), P(3, &a->st2));
    default: return lvec_restore(P(1, &a->st), P(2, a->buf), a->len);
    }
}
#undef P

/* ---- spoilers ------------------------------------------------------------ */
static void put_le32(uint8_t *b, uint32_t v)
{
    b[0] = (uint8_t)v;
    b[1] = (uint8_t)(v >> 8);
    b[2] = (uint8_t)(v >> 16);
    b[3] = (uint8_t)(v >> 24);
}
/* independent CRC-32 (table made here, from the polynomial) */
static uint32_t crc32_ref(const uint8_t *p, size_t n)
{
    static uint32_t tab[256];
    uint32_t c = 0xFFFFFFFFu;
    size_t i;
    if (tab[1] == 0u) {
        for (i = 0; i < 256; i++) {
            uint32_t r = (uint32_t)i;
            int k;
            for (k = 0; k < 8; k++) {
                r = (r & 1u) ? (r >> 1) ^ 0xEDB88320u : r >> 1;
            }
            tab[i] = r;
        }
    }
    for (i = 0; i < n; i++) {
        c = tab[(c ^ p[i]) & 0xFFu] ^ (c >> 8);
    }
    return ~c;
}
static void reseal_buf(args *a)
{
    put_le32(&a->buf[LVEC_CKPT_SIZE - 4u], crc32_ref(a->buf, LVEC_CKPT_SIZE - 4u));
}
/* edit a state field, then make it look legitimately written (resealed via
 * checkpoint -> patch -> restore is not possible for header fields, so the
 * test recomputes the check by a round trip through a copy) */
static void spoil_zero_state(args *a) { memset(&a->st, 0, sizeof a->st); }
static void spoil_garbage_state(args *a) { memset(&a->st, 0xA5, sizeof a->st); }
/* a byte of the core (read by every call) and one of the model block (the
 * configuration and anchor: read by re-anchoring, telemetry, checkpoint) */
static void spoil_core_byte(args *a) { ((uint8_t *)&a->st)[20] ^= 0x10u; }
static void spoil_state_byte(args *a) { ((uint8_t *)&a->st)[sizeof a->st - 3u] ^= 0x10u; }
/* The core's identity word opens the state: 'L' << 24 | block << 16 |
 * version << 8 | precision (fsw/state/layout.h), little-endian on the host. */
static void spoil_other_precision(args *a)
{
    /* a state of the other build: its identity says so; the rest is ours */
    a->st.opaque[0] ^= (uint64_t)(32u ^ 64u);
}
static void spoil_other_version(args *a) { a->st.opaque[0] ^= (uint64_t)1u << 8; }
static void spoil_magic(args *a) { a->st.opaque[0] ^= (uint64_t)1u << 24; }
static void spoil_T_low(args *a) { a->T = LVEC_R(89.0); }
static void spoil_T_high(args *a) { a->T = LVEC_R(181.0); }
static void spoil_T_zero(args *a) { a->T = LVEC_R(0.0); }
static void spoil_T_neg(args *a) { a->T = LVEC_R(-120.0); }
static void spoil_cz(args *a) { a->cz = LVEC_R(1.0001); }
static void spoil_cz_neg(args *a) { a->cz = LVEC_R(-1.5); }
static void spoil_w_zero(args *a) { a->w[0] = a->w[1] = a->w[2] = LVEC_R(0.0); }
static void spoil_w_huge(args *a) { a->w[2] = LVEC_REAL_MAX; }
static void spoil_q_zero(args *a) { a->q[0] = a->q[2] = LVEC_R(0.0); }
static void spoil_q_long(args *a) { a->q[0] = LVEC_R(1.6); }
static void spoil_q_huge(args *a) { a->q[1] = LVEC_REAL_MAX; }
static void spoil_L_zero(args *a) { a->L[0] = a->L[2] = LVEC_R(0.0); }
static void spoil_L_huge(args *a) { a->L[0] = LVEC_REAL_MAX; }
static void spoil_I_big(args *a) { a->cfg.inertia_B[0] = LVEC_R(2.0e9); }
/* J with Jxy = 2000 beside Jxx = 2000, Jyy = 1500: the 2x2 minor is negative */
static void spoil_J_indefinite(args *a) { a->cfg.inertia_off_B[0] = LVEC_R(2000.0); }
static void spoil_J_off_big(args *a) { a->cfg.inertia_off_B[2] = LVEC_R(-2.0e9); }
/* Jxz = 1400 beside Jxx = 2000, Jzz = 1000 (Jyy = 1500): the principal
 * moments are 1500 and 1500 +- 1486.6, positive but off the triangle
 * inequality (2986.6 > 1500 + 13.4) */
static void spoil_J_triangle(args *a) { a->cfg.inertia_off_B[1] = LVEC_R(1400.0); }
static void spoil_k_short(args *a) { a->cfg.k_B[2] = LVEC_R(0.5); }
static void spoil_k_big(args *a) { a->cfg.k_B[0] = LVEC_R(3.0); }
static void spoil_k_near(args *a)
{
    a->cfg.k_B[1] = LVEC_R(0.6);
    a->cfg.k_B[2] = LVEC_R(0.8) * (LVEC_R(1.0) + LVEC_R(2.0e-3)); /* |k| - 1 = 1.3e-3 */
}
static void spoil_p_small(args *a) { a->cfg.p = LVEC_R(0.5); }
static void spoil_mu_big(args *a) { a->cfg.mu = LVEC_R(2.0e25); }
static void spoil_r0_big(args *a) { a->cfg.r0 = LVEC_R(2.0e15); }
static void spoil_a0_big(args *a) { a->cfg.a0 = LVEC_R(-2.0e3); }
static void spoil_w_big(args *a) { a->w[1] = LVEC_R(1001.0); }
static void spoil_L_tiny(args *a) { a->L[0] = LVEC_R(5.0e-10); a->L[1] = LVEC_R(0.0); a->L[2] = LVEC_R(0.0); }
static void spoil_T_tiny(args *a) { a->T = LVEC_R(1.0e-20); }
static void spoil_I1_big(args *a) { a->cfg.inertia_B[1] = LVEC_R(2.0e9); }
static void spoil_I2_big(args *a) { a->cfg.inertia_B[2] = LVEC_R(2.0e9); }
static void spoil_tri_y(args *a) { a->cfg.inertia_B[1] = LVEC_R(3001.0); }
static void spoil_tri_z(args *a) { a->cfg.inertia_B[2] = LVEC_R(3501.0); }
static void spoil_p_big(args *a) { a->cfg.p = LVEC_R(2.0e15); }
static void spoil_a1_big(args *a) { a->cfg.a1 = LVEC_R(2.0e3); }
static void spoil_nutol_big(args *a) { a->cfg.sun_nu_tol = LVEC_R(3.5); }
static void spoil_unittol_neg(args *a) { a->cfg.sun_unit_tol = LVEC_R(-0.1); }
static void spoil_unittol_big(args *a) { a->cfg.sun_unit_tol = LVEC_R(0.5000001); }
static void spoil_quattol_neg(args *a) { a->cfg.quat_unit_tol = LVEC_R(-0.1); }
static void spoil_septol_neg(args *a) { a->cfg.sep_tol = LVEC_R(-0.1); }
static void spoil_L_kappa(args *a) { a->L[0] = LVEC_R(2.0e-9); a->L[1] = LVEC_R(0.0); a->L[2] = LVEC_R(0.0); }
static void spoil_fast_far(args *a)
{
    /* a fast orbit (p = 1e6 m, mu = 1e25): 2^31 revolutions in ~4e9 ms */
    a->cfg.p = LVEC_R(1.0e6);
    a->cfg.mu = LVEC_R(1.0e25);
    a->cfg.r0 = LVEC_R(1.0e6);
    a->cfg.a0 = LVEC_R(0.0);
    a->cfg.t_peri = 0;
    a->t0 = 0;
    assert_int_equal(lvec_init_omega(&a->st, &a->cfg, a->w, a->q, a->t0), LVEC_OK);
    a->t = 4000000000000000000LL;
}
static void spoil_fast_far_neg(args *a)
{
    spoil_fast_far(a);
    a->t = -4000000000000000000LL;
}
static void spoil_ckpt_len(args *a)
{
    /* a valid-CRC checkpoint of this build but 8 bytes shorter than the layout */
    put_le32(&a->buf[8], LVEC_CKPT_SIZE - 8u);
    put_le32(&a->buf[LVEC_CKPT_SIZE - 12u], crc32_ref(a->buf, LVEC_CKPT_SIZE - 12u));
}
static void spoil_orbit_fast(args *a) { a->cfg.p = LVEC_R(1.0); a->cfg.mu = LVEC_R(1.0e25); a->cfg.r0 = LVEC_R(1.0); }
static void spoil_kappa1(args *a) { a->cfg.a0 = LVEC_R(0.0); a->cfg.a1 = LVEC_R(1.0e3); }
static void spoil_I_zero(args *a) { a->cfg.inertia_B[1] = LVEC_R(0.0); }
static void spoil_I_neg(args *a) { a->cfg.inertia_B[2] = LVEC_R(-1000.0); }
static void spoil_I_negzero(args *a) { a->cfg.inertia_B[0] = -LVEC_R(0.0); }
static void spoil_triangle(args *a) { a->cfg.inertia_B[0] = LVEC_R(2500.5); }
static void spoil_e_neg(args *a) { a->cfg.e = LVEC_R(-0.001); }
static void spoil_e_one(args *a) { a->cfg.e = LVEC_R(1.0); }
static void spoil_e_beyond(args *a) { a->cfg.e = LVEC_R(1.5); }
static void spoil_p_zero(args *a) { a->cfg.p = LVEC_R(0.0); }
static void spoil_p_neg(args *a) { a->cfg.p = LVEC_R(-1.0); }
static void spoil_mu_zero(args *a) { a->cfg.mu = LVEC_R(0.0); }
static void spoil_r0_neg(args *a) { a->cfg.r0 = LVEC_R(-1.0); }
static void spoil_tol_neg(args *a) { a->cfg.sun_nu_tol = LVEC_R(-0.01); }
static void spoil_tol_big(args *a) { a->cfg.quat_unit_tol = LVEC_R(0.5000001); }
static void spoil_sep_tol(args *a) { a->cfg.sep_tol = LVEC_R(1.0000001); }
static void spoil_period(args *a) { a->cfg.period_ns = 1000u; }
static void spoil_period_off(args *a) { a->cfg.period_ns = 31557600000000000ull; }
static void spoil_kappa(args *a) { a->cfg.a0 = LVEC_R(1.0e3); }
static void spoil_sun_zero(args *a) { a->s[2] = LVEC_R(0.0); }
static void spoil_sun_long(args *a) { a->s[2] = LVEC_R(-1.01); }
static void spoil_sun_short(args *a) { a->s[0] = LVEC_R(0.5); a->s[2] = LVEC_R(-0.5); }
static void spoil_sun_outplane(args *a) { a->s[1] = LVEC_R(0.9); a->s[2] = LVEC_R(-0.43589); }
static void spoil_sun_huge(args *a) { a->s[0] = LVEC_REAL_MAX; }
static void spoil_t_max(args *a) { a->t = INT64_MAX; }
static void spoil_t_min(args *a) { a->t = INT64_MIN; }
static void spoil_t_far(args *a) { a->t = a->t0 + 1100000LL * 365 * T_DAY; }
static void spoil_t0_max(args *a) { a->t0 = INT64_MAX; }
static void spoil_t0_min(args *a) { a->t0 = INT64_MIN; a->cfg.t_peri = 100 * T_DAY; }
static void spoil_I_denorm(args *a)
{
    a->cfg.inertia_B[0] = a->cfg.inertia_B[1] = a->cfg.inertia_B[2] = from_bits(BITS_DENORM);
}
static void spoil_I_huge(args *a)
{
    a->cfg.inertia_B[0] = LVEC_REAL_MAX * LVEC_R(0.5);
    a->cfg.inertia_B[1] = LVEC_REAL_MAX * LVEC_R(0.375);
    a->cfg.inertia_B[2] = LVEC_REAL_MAX * LVEC_R(0.25);
}
static void spoil_tperi_min(args *a) { a->cfg.t_peri = INT64_MIN; a->t0 = 1; }
static void spoil_rev_max(args *a) { a->rev = INT32_MAX; }
static void spoil_rev_min(args *a) { a->rev = INT32_MIN; }
static void spoil_len_short(args *a) { a->len = LVEC_CKPT_SIZE - 1u; }
static void spoil_len_tiny(args *a) { a->len = 3u; }
static void spoil_buf_crc(args *a) { a->buf[LVEC_CKPT_SIZE - 1u] ^= 0x80u; }
static void spoil_buf_byte(args *a) { a->buf[40] ^= 0x01u; }
static void spoil_buf_magic(args *a) { a->buf[0] = 'X'; reseal_buf(a); }
static void spoil_buf_version(args *a) { a->buf[4] = (uint8_t)(a->buf[4] + 1u); reseal_buf(a); }
static void spoil_buf_precision(args *a)
{
    a->buf[6] = (uint8_t)(LVEC_DOUBLE ? 32u : 64u);
    reseal_buf(a);
}
static void spoil_buf_length(args *a) { put_le32(&a->buf[8], LVEC_CKPT_SIZE + 4u); }
static void spoil_buf_length_small(args *a) { put_le32(&a->buf[8], 8u); }
static void spoil_buf_length_huge(args *a) { put_le32(&a->buf[8], 0xFFFFFFF0u); }
/* Checkpoint payload (fsw/ckpt/ckpt.c): 12-byte header, t_peri, period_ns,
 * the configuration's reals (inertia_B[3], a0, a1, r0, mu, p, e, ...), then
 * t0 and the anchor's reals (l_in[3], L, D, cos_lk). */
#define CK_CFG_REAL(i) (12u + 16u + (size_t)(i) * sizeof(lvec_real))
#define CK_PRIM_REAL(i) (12u + 16u + 19u * sizeof(lvec_real) + 8u + (size_t)(i) * sizeof(lvec_real))
static void put_real(args *a, size_t off, ubits b)
{
    size_t k;
    for (k = 0; k < sizeof b; k++) {
        a->buf[off + k] = (uint8_t)(b >> (8u * k));
    }
    reseal_buf(a);
}
static void spoil_buf_e(args *a)
{
    lvec_real two = LVEC_R(2.0);
    ubits b;
    memcpy(&b, &two, sizeof b);
    put_real(a, CK_CFG_REAL(14), b); /* e = 2 */
}
/* a non-finite real inside a correctly sealed checkpoint (mu) */
static void spoil_buf_nan(args *a) { put_real(a, CK_CFG_REAL(12), BITS_NAN); }
/* |L| = 0 in the anchor */
static void spoil_buf_L(args *a) { put_real(a, CK_PRIM_REAL(3), 0u); }
/* D beyond the moments: no torque-free motion has it */
static void spoil_buf_D(args *a)
{
    lvec_real big = LVEC_R(9000.0);
    ubits b;
    memcpy(&b, &big, sizeof b);
    put_real(a, CK_PRIM_REAL(4), b);
}
/* the estimator: never initialised, one bit changed, bad measurements and configurations */
static void spoil_zero_est(args *a) { memset(&a->est, 0, sizeof a->est); }
static void spoil_est_byte(args *a) { ((uint8_t *)&a->est)[40] ^= 0x10u; }
static void spoil_sig_zero(args *a) { a->sig = LVEC_R(0.0); }
static void spoil_sig_big(args *a) { a->sig = LVEC_R(0.2); }
static void spoil_y_long(args *a) { a->y[0] = a->y[0] * LVEC_R(1.002) + LVEC_R(0.002); }
static void spoil_y_huge(args *a) { a->y[1] = LVEC_REAL_MAX; }
static void spoil_ty_before(args *a) { a->ty = a->t0 - 1; }
static void spoil_ty_far(args *a) { a->ty = a->t0 + 1100LL * 366 * T_DAY; }
static void spoil_ecfg_sigl(args *a) { a->ecfg.sigma_l0 = LVEC_R(0.0); }
static void spoil_ecfg_flag(args *a) { a->ecfg.estimate_a1 = 2u; }
static void spoil_ecfg_gate(args *a) { a->ecfg.gate = LVEC_R(0.99); }
static void spoil_ecfg_kappa(args *a) { a->ecfg.a0 = LVEC_R(900.0); }
static void spoil_other_body(args *a)
{
    /* a valid state of another |L|: not the estimator's */
    lvec_real L[3] = {LVEC_R(540.0), LVEC_R(0.0), LVEC_R(720.0)};
    assert_int_equal(lvec_reanchor_l(&a->st, L, a->t0), LVEC_OK);
}
static void null1(args *a) { a->null_arg = 1u; }
static void null2(args *a) { a->null_arg = 2u; }
static void null3(args *a) { a->null_arg = 3u; }
static void null4(args *a) { a->null_arg = 4u; }

typedef struct {
    const char *what;
    int fn;
    void (*spoil)(args *a);
    lvec_status expect;
} bad_row;

static const bad_row rows[] = {
    /* NULL, every pointer argument of every function */
    {"st NULL", FN_INIT_OMEGA, null1, LVEC_E_NULL},
    {"cfg NULL", FN_INIT_OMEGA, null2, LVEC_E_NULL},
    {"omega NULL", FN_INIT_OMEGA, null3, LVEC_E_NULL},
    {"q NULL", FN_INIT_OMEGA, null4, LVEC_E_NULL},
    {"st NULL", FN_INIT_LT, null1, LVEC_E_NULL},
    {"cfg NULL", FN_INIT_LT, null2, LVEC_E_NULL},
    {"L NULL", FN_INIT_LT, null3, LVEC_E_NULL},
    {"st NULL", FN_PREDICT, null1, LVEC_E_NULL},
    {"out NULL", FN_PREDICT, null2, LVEC_E_NULL},
    {"st NULL", FN_PREDICT_SUN, null1, LVEC_E_NULL},
    {"s NULL", FN_PREDICT_SUN, null2, LVEC_E_NULL},
    {"out NULL", FN_PREDICT_SUN, null3, LVEC_E_NULL},
    {"st NULL", FN_SUN_CHECK, null1, LVEC_E_NULL},
    {"s NULL", FN_SUN_CHECK, null2, LVEC_E_NULL},
    {"chk NULL", FN_SUN_CHECK, null3, LVEC_E_NULL},
    {"st NULL", FN_REANCHOR_EPOCH, null1, LVEC_E_NULL},
    {"st NULL", FN_REANCHOR_L, null1, LVEC_E_NULL},
    {"L NULL", FN_REANCHOR_L, null2, LVEC_E_NULL},
    {"cfg NULL", FN_CFG_DEFAULTS, null1, LVEC_E_NULL},
    {"st NULL", FN_CHECKPOINT, null1, LVEC_E_NULL},
    {"buf NULL", FN_CHECKPOINT, null2, LVEC_E_NULL},
    {"used NULL", FN_CHECKPOINT, null3, LVEC_E_NULL},
    {"st NULL", FN_RESTORE, null1, LVEC_E_NULL},
    {"st NULL", FN_PREDICT_ANGLES, null1, LVEC_E_NULL},
    {"out NULL", FN_PREDICT_ANGLES, null2, LVEC_E_NULL},
    {"ang NULL", FN_PREDICT_ANGLES, null3, LVEC_E_NULL},
    {"st NULL", FN_DIAG, null1, LVEC_E_NULL},
    {"diag NULL", FN_DIAG, null2, LVEC_E_NULL},
    {"core byte changed", FN_PREDICT_ANGLES, spoil_core_byte, LVEC_E_CORRUPT},
    {"core byte changed", FN_DIAG, spoil_core_byte, LVEC_E_CORRUPT},
    {"one byte changed", FN_DIAG, spoil_state_byte, LVEC_E_CORRUPT},
    {"zero state", FN_DIAG, spoil_zero_state, LVEC_E_STATE},
    {"zero state", FN_PREDICT_ANGLES, spoil_zero_state, LVEC_E_STATE},
    {"t = INT64_MAX", FN_PREDICT_ANGLES, spoil_t_max, LVEC_E_TIME},
    {"buf NULL", FN_RESTORE, null2, LVEC_E_NULL},
    /* zero and negative values, e at 1 and beyond, triangle, tolerances */
    {"I = 0", FN_INIT_OMEGA, spoil_I_zero, LVEC_E_INERTIA},
    {"I < 0", FN_INIT_LT, spoil_I_neg, LVEC_E_INERTIA},
    {"I = -0", FN_INIT_OMEGA, spoil_I_negzero, LVEC_E_INERTIA},
    {"Ix > Iy + Iz", FN_INIT_OMEGA, spoil_triangle, LVEC_E_TRIANGLE},
    {"Ix > Iy + Iz", FN_INIT_LT, spoil_triangle, LVEC_E_TRIANGLE},
    {"e < 0", FN_INIT_OMEGA, spoil_e_neg, LVEC_E_ECC},
    {"e = 1", FN_INIT_OMEGA, spoil_e_one, LVEC_E_ECC},
    {"e = 1.5", FN_INIT_LT, spoil_e_beyond, LVEC_E_ECC},
    {"p = 0", FN_INIT_OMEGA, spoil_p_zero, LVEC_E_P},
    {"p < 0", FN_INIT_LT, spoil_p_neg, LVEC_E_P},
    {"mu = 0", FN_INIT_OMEGA, spoil_mu_zero, LVEC_E_MU},
    {"r0 < 0", FN_INIT_OMEGA, spoil_r0_neg, LVEC_E_R0},
    {"sun_nu_tol < 0", FN_INIT_OMEGA, spoil_tol_neg, LVEC_E_TOL},
    {"quat_unit_tol > 0.5", FN_INIT_LT, spoil_tol_big, LVEC_E_TOL},
    {"sep_tol > 1", FN_INIT_OMEGA, spoil_sep_tol, LVEC_E_TOL},
    {"period_ns = 1 us", FN_INIT_OMEGA, spoil_period, LVEC_E_PERIOD},
    {"period_ns 1000 y", FN_INIT_LT, spoil_period_off, LVEC_E_PERIOD},
    {"|kappa0| > 1000", FN_INIT_OMEGA, spoil_kappa, LVEC_E_RANGE},
    {"|kappa1| > 1000", FN_INIT_OMEGA, spoil_kappa1, LVEC_E_RANGE},
    {"mean motion > 1 rev/ms", FN_INIT_OMEGA, spoil_orbit_fast, LVEC_E_RANGE},
    {"omega = 0", FN_INIT_OMEGA, spoil_w_zero, LVEC_E_L_ZERO},
    {"omega_z = REAL_MAX", FN_INIT_OMEGA, spoil_w_huge, LVEC_E_RANGE},
    {"q = 0", FN_INIT_OMEGA, spoil_q_zero, LVEC_E_QUAT},
    {"|q| = 1.25", FN_INIT_OMEGA, spoil_q_long, LVEC_E_QUAT},
    {"q_x = REAL_MAX", FN_INIT_OMEGA, spoil_q_huge, LVEC_E_QUAT},
    {"L = 0", FN_INIT_LT, spoil_L_zero, LVEC_E_L_ZERO},
    {"L_x = REAL_MAX", FN_INIT_LT, spoil_L_huge, LVEC_E_RANGE},
    {"L = 0", FN_REANCHOR_L, spoil_L_zero, LVEC_E_L_ZERO},
    {"L_x = REAL_MAX", FN_REANCHOR_L, spoil_L_huge, LVEC_E_RANGE},
    /* T inconsistent with L */
    {"T < L^2/(2 Imax)", FN_INIT_LT, spoil_T_low, LVEC_E_ENERGY},
    {"T > L^2/(2 Imin)", FN_INIT_LT, spoil_T_high, LVEC_E_ENERGY},
    {"T = 0", FN_INIT_LT, spoil_T_zero, LVEC_E_ENERGY},
    {"T < 0", FN_INIT_LT, spoil_T_neg, LVEC_E_ENERGY},
    {"cos_lk > 1", FN_INIT_LT, spoil_cz, LVEC_E_COS_LK},
    {"cos_lk < -1", FN_INIT_LT, spoil_cz_neg, LVEC_E_COS_LK},
    /* sun vector */
    {"s = 0", FN_PREDICT_SUN, spoil_sun_zero, LVEC_E_SUN},
    {"|s| = 1.01", FN_PREDICT_SUN, spoil_sun_long, LVEC_E_SUN},
    {"|s| = 0.71", FN_SUN_CHECK, spoil_sun_short, LVEC_E_SUN},
    {"s 64 deg out of plane", FN_PREDICT_SUN, spoil_sun_outplane, LVEC_E_SUN},
    {"s 64 deg out of plane", FN_SUN_CHECK, spoil_sun_outplane, LVEC_E_SUN},
    {"s = 0", FN_SUN_CHECK, spoil_sun_zero, LVEC_E_SUN},
    {"s_x = REAL_MAX", FN_PREDICT_SUN, spoil_sun_huge, LVEC_E_SUN},
    /* times at the edges of int64, revolutions beyond the anchor's range */
    {"t = INT64_MAX", FN_PREDICT, spoil_t_max, LVEC_E_TIME},
    {"t = INT64_MIN", FN_PREDICT, spoil_t_min, LVEC_E_TIME},
    {"t = INT64_MAX", FN_SUN_CHECK, spoil_t_max, LVEC_E_TIME},
    {"t = INT64_MAX", FN_REANCHOR_EPOCH, spoil_t_max, LVEC_E_TIME},
    {"t = INT64_MAX", FN_REANCHOR_L, spoil_t_max, LVEC_E_TIME},
    {"t0 + 1.1e6 years", FN_PREDICT, spoil_t_far, LVEC_E_TIME},
    {"t0 + 1.1e6 years", FN_REANCHOR_EPOCH, spoil_t_far, LVEC_E_TIME},
    {"t0 = INT64_MAX", FN_INIT_OMEGA, spoil_t0_max, LVEC_E_TIME},
    {"t0 = INT64_MIN, t_peri > 0", FN_INIT_LT, spoil_t0_min, LVEC_E_TIME},
    {"all moments subnormal", FN_INIT_OMEGA, spoil_I_denorm, LVEC_E_INERTIA},
    {"moments REAL_MAX/2", FN_INIT_OMEGA, spoil_I_huge, LVEC_E_INERTIA},
    {"moments REAL_MAX/2", FN_INIT_LT, spoil_I_huge, LVEC_E_INERTIA},
    {"I > 1e9 (domain)", FN_INIT_OMEGA, spoil_I_big, LVEC_E_INERTIA},
    {"J indefinite (Jxy)", FN_INIT_OMEGA, spoil_J_indefinite, LVEC_E_INERTIA},
    {"J indefinite (Jxy)", FN_INIT_LT, spoil_J_indefinite, LVEC_E_INERTIA},
    {"|Jyz| > 1e9 (domain)", FN_INIT_OMEGA, spoil_J_off_big, LVEC_E_INERTIA},
    {"principal moments off the triangle", FN_INIT_OMEGA, spoil_J_triangle, LVEC_E_TRIANGLE},
    {"principal moments off the triangle", FN_INIT_LT, spoil_J_triangle, LVEC_E_TRIANGLE},
    {"|k_B| = 0.5", FN_INIT_OMEGA, spoil_k_short, LVEC_E_AXIS},
    {"|k_B| = 0.5", FN_INIT_LT, spoil_k_short, LVEC_E_AXIS},
    {"k_B[0] = 3 (domain)", FN_INIT_OMEGA, spoil_k_big, LVEC_E_AXIS},
    {"|k_B| - 1 = 1.3e-3", FN_INIT_OMEGA, spoil_k_near, LVEC_E_AXIS},
    {"Iy > 1e9 (domain)", FN_INIT_OMEGA, spoil_I1_big, LVEC_E_INERTIA},
    {"Iz > 1e9 (domain)", FN_INIT_LT, spoil_I2_big, LVEC_E_INERTIA},
    {"Iy > Ix + Iz", FN_INIT_OMEGA, spoil_tri_y, LVEC_E_TRIANGLE},
    {"Iz > Ix + Iy", FN_INIT_OMEGA, spoil_tri_z, LVEC_E_TRIANGLE},
    {"p > 1e15 (domain)", FN_INIT_OMEGA, spoil_p_big, LVEC_E_P},
    {"|a1| > 1e3 (domain)", FN_INIT_OMEGA, spoil_a1_big, LVEC_E_RANGE},
    {"sun_nu_tol > pi", FN_INIT_OMEGA, spoil_nutol_big, LVEC_E_TOL},
    {"sun_unit_tol < 0", FN_INIT_OMEGA, spoil_unittol_neg, LVEC_E_TOL},
    {"sun_unit_tol > 0.5", FN_INIT_OMEGA, spoil_unittol_big, LVEC_E_TOL},
    {"quat_unit_tol < 0", FN_INIT_OMEGA, spoil_quattol_neg, LVEC_E_TOL},
    {"sep_tol < 0", FN_INIT_OMEGA, spoil_septol_neg, LVEC_E_TOL},
    {"|L| 2e-9: |kappa0| > 1000", FN_REANCHOR_L, spoil_L_kappa, LVEC_E_RANGE},
    {"2^31 revolutions ahead", FN_SUN_CHECK, spoil_fast_far, LVEC_E_TIME},
    {"2^31 revolutions back", FN_SUN_CHECK, spoil_fast_far_neg, LVEC_E_TIME},
    {"length 8 short (CRC valid)", FN_RESTORE, spoil_ckpt_len, LVEC_E_CORRUPT},
    {"p < 1 m (domain)", FN_INIT_OMEGA, spoil_p_small, LVEC_E_P},
    {"mu > 1e25 (domain)", FN_INIT_LT, spoil_mu_big, LVEC_E_MU},
    {"r0 > 1e15 (domain)", FN_INIT_OMEGA, spoil_r0_big, LVEC_E_R0},
    {"|a0| > 1e3 (domain)", FN_INIT_OMEGA, spoil_a0_big, LVEC_E_RANGE},
    {"|omega| > 1e3 (domain)", FN_INIT_OMEGA, spoil_w_big, LVEC_E_RANGE},
    {"|L| < 1e-9 (domain)", FN_INIT_LT, spoil_L_tiny, LVEC_E_L_ZERO},
    {"|L| < 1e-9 (domain)", FN_REANCHOR_L, spoil_L_tiny, LVEC_E_L_ZERO},
    {"T << L^2/(2 Imax)", FN_INIT_LT, spoil_T_tiny, LVEC_E_ENERGY},
    {"t_peri = INT64_MIN", FN_INIT_OMEGA, spoil_tperi_min, LVEC_E_TIME},
    {"rev = INT32_MAX", FN_PREDICT_SUN, spoil_rev_max, LVEC_E_TIME},
    {"rev = INT32_MIN", FN_PREDICT_SUN, spoil_rev_min, LVEC_E_TIME},
    /* a state never initialised, garbage, corrupt, other build or version */
    {"zero state", FN_PREDICT, spoil_zero_state, LVEC_E_STATE},
    {"zero state", FN_PREDICT_SUN, spoil_zero_state, LVEC_E_STATE},
    {"zero state", FN_SUN_CHECK, spoil_zero_state, LVEC_E_STATE},
    {"zero state", FN_REANCHOR_EPOCH, spoil_zero_state, LVEC_E_STATE},
    {"zero state", FN_REANCHOR_L, spoil_zero_state, LVEC_E_STATE},
    {"zero state", FN_CHECKPOINT, spoil_zero_state, LVEC_E_STATE},
    {"0xA5 state", FN_PREDICT, spoil_garbage_state, LVEC_E_STATE},
    {"bad magic", FN_PREDICT, spoil_magic, LVEC_E_STATE},
    {"other precision", FN_PREDICT, spoil_other_precision, LVEC_E_STATE},
    {"other precision", FN_REANCHOR_L, spoil_other_precision, LVEC_E_STATE},
    {"other precision", FN_CHECKPOINT, spoil_other_precision, LVEC_E_STATE},
    {"other version", FN_PREDICT, spoil_other_version, LVEC_E_STATE},
    {"other version", FN_SUN_CHECK, spoil_other_version, LVEC_E_STATE},
    {"core byte changed", FN_PREDICT, spoil_core_byte, LVEC_E_CORRUPT},
    {"core byte changed", FN_PREDICT_SUN, spoil_core_byte, LVEC_E_CORRUPT},
    {"core byte changed", FN_SUN_CHECK, spoil_core_byte, LVEC_E_CORRUPT},
    {"core byte changed", FN_REANCHOR_L, spoil_core_byte, LVEC_E_CORRUPT},
    {"core byte changed", FN_CHECKPOINT, spoil_core_byte, LVEC_E_CORRUPT},
    {"one byte changed", FN_REANCHOR_EPOCH, spoil_state_byte, LVEC_E_CORRUPT},
    {"one byte changed", FN_REANCHOR_L, spoil_state_byte, LVEC_E_CORRUPT},
    {"one byte changed", FN_CHECKPOINT, spoil_state_byte, LVEC_E_CORRUPT},
    /* checkpoint buffers */
    {"len = size - 1", FN_CHECKPOINT, spoil_len_short, LVEC_E_RANGE},
    {"len = size - 1 (truncated)", FN_RESTORE, spoil_len_short, LVEC_E_CORRUPT},
    {"len = 3", FN_RESTORE, spoil_len_tiny, LVEC_E_CORRUPT},
    {"CRC bit flipped", FN_RESTORE, spoil_buf_crc, LVEC_E_CORRUPT},
    {"payload bit flipped", FN_RESTORE, spoil_buf_byte, LVEC_E_CORRUPT},
    {"magic (CRC valid)", FN_RESTORE, spoil_buf_magic, LVEC_E_CORRUPT},
    {"other version (CRC valid)", FN_RESTORE, spoil_buf_version, LVEC_E_STATE},
    {"other precision (CRC valid)", FN_RESTORE, spoil_buf_precision, LVEC_E_STATE},
    {"length field + 4", FN_RESTORE, spoil_buf_length, LVEC_E_CORRUPT},
    {"length field 8", FN_RESTORE, spoil_buf_length_small, LVEC_E_CORRUPT},
    {"length field 4 GiB", FN_RESTORE, spoil_buf_length_huge, LVEC_E_CORRUPT},
    {"e = 2 (CRC valid)", FN_RESTORE, spoil_buf_e, LVEC_E_CORRUPT},
    {"mu NaN (CRC valid)", FN_RESTORE, spoil_buf_nan, LVEC_E_CORRUPT},
    {"|L| = 0 (CRC valid)", FN_RESTORE, spoil_buf_L, LVEC_E_CORRUPT},
    {"D > Imax (CRC valid)", FN_RESTORE, spoil_buf_D, LVEC_E_CORRUPT},
    /* the derivatives and the estimator */
    {"st NULL", FN_PREDICT_JAC, null1, LVEC_E_NULL},
    {"out NULL", FN_PREDICT_JAC, null2, LVEC_E_NULL},
    {"jac NULL", FN_PREDICT_JAC, null3, LVEC_E_NULL},
    {"zero state", FN_PREDICT_JAC, spoil_zero_state, LVEC_E_STATE},
    {"core byte changed", FN_PREDICT_JAC, spoil_core_byte, LVEC_E_CORRUPT},
    {"one byte changed", FN_PREDICT_JAC, spoil_state_byte, LVEC_E_CORRUPT},
    {"t = INT64_MAX", FN_PREDICT_JAC, spoil_t_max, LVEC_E_TIME},
    {"t0 + 1.1e6 years", FN_PREDICT_JAC, spoil_t_far, LVEC_E_TIME},
    {"ecfg NULL", FN_EST_CFG_DEFAULTS, null1, LVEC_E_NULL},
    {"est NULL", FN_EST_INIT, null1, LVEC_E_NULL},
    {"st NULL", FN_EST_INIT, null2, LVEC_E_NULL},
    {"ecfg NULL", FN_EST_INIT, null3, LVEC_E_NULL},
    {"zero state", FN_EST_INIT, spoil_zero_state, LVEC_E_STATE},
    {"one byte changed", FN_EST_INIT, spoil_state_byte, LVEC_E_CORRUPT},
    {"sigma_l0 = 0", FN_EST_INIT, spoil_ecfg_sigl, LVEC_E_RANGE},
    {"estimate_a1 = 2", FN_EST_INIT, spoil_ecfg_flag, LVEC_E_RANGE},
    {"gate < 1", FN_EST_INIT, spoil_ecfg_gate, LVEC_E_RANGE},
    {"a priori |kappa0| > 1000", FN_EST_INIT, spoil_ecfg_kappa, LVEC_E_RANGE},
    {"est NULL", FN_EST_UPDATE, null1, LVEC_E_NULL},
    {"l_meas NULL", FN_EST_UPDATE, null2, LVEC_E_NULL},
    {"zero estimator", FN_EST_UPDATE, spoil_zero_est, LVEC_E_STATE},
    {"estimator byte changed", FN_EST_UPDATE, spoil_est_byte, LVEC_E_CORRUPT},
    {"sigma = 0", FN_EST_UPDATE, spoil_sig_zero, LVEC_E_RANGE},
    {"sigma = 0.2", FN_EST_UPDATE, spoil_sig_big, LVEC_E_RANGE},
    {"| |l| - 1 | > 1e-3", FN_EST_UPDATE, spoil_y_long, LVEC_E_RANGE},
    {"l_y = REAL_MAX", FN_EST_UPDATE, spoil_y_huge, LVEC_E_RANGE},
    {"t before the epoch", FN_EST_UPDATE, spoil_ty_before, LVEC_E_TIME},
    {"t > 1000 orbits on", FN_EST_UPDATE, spoil_ty_far, LVEC_E_TIME},
    {"est NULL", FN_EST_GET, null1, LVEC_E_NULL},
    {"out NULL", FN_EST_GET, null2, LVEC_E_NULL},
    {"zero estimator", FN_EST_GET, spoil_zero_est, LVEC_E_STATE},
    {"estimator byte changed", FN_EST_GET, spoil_est_byte, LVEC_E_CORRUPT},
    {"est NULL", FN_EST_STATE, null1, LVEC_E_NULL},
    {"st_in NULL", FN_EST_STATE, null2, LVEC_E_NULL},
    {"st_out NULL", FN_EST_STATE, null3, LVEC_E_NULL},
    {"zero estimator", FN_EST_STATE, spoil_zero_est, LVEC_E_STATE},
    {"estimator byte changed", FN_EST_STATE, spoil_est_byte, LVEC_E_CORRUPT},
    {"zero state", FN_EST_STATE, spoil_zero_state, LVEC_E_STATE},
    {"one byte changed", FN_EST_STATE, spoil_state_byte, LVEC_E_CORRUPT},
    {"another body's state", FN_EST_STATE, spoil_other_body, LVEC_E_STATE},
};
#define NROWS (sizeof rows / sizeof rows[0])

/* Run one row: expected status, and every object byte-identical. */
static int run_row(const char *what, int fn, void (*spoil)(args *a), lvec_status expect)
{
    static args a, before;
    lvec_status got;
    good_args(&a);
    memset(&a.out, 0x5A, sizeof a.out);
    memset(&a.chk, 0x5A, sizeof a.chk);
    memset(&a.ang, 0x5A, sizeof a.ang);
    memset(&a.diag, 0x5A, sizeof a.diag);
    a.used = 12345u;
    spoil(&a);
    memcpy(&before, &a, sizeof a);
    got = call(&a, fn);
    if (got != expect) {
        printf("    %-14s %-28s: got %s, expected %s\n", fn_name[fn], what, lvec_status_name(got),
               lvec_status_name(expect));
        return 1;
    }
    if (memcmp(&a, &before, sizeof a) != 0) {
        printf("    %-14s %-28s: arguments changed\n", fn_name[fn], what);
        return 1;
    }
    return 0;
}

static void test_catalogue(void **unused)
{
    size_t i;
    int bad = 0;
    (void)unused;
    for (i = 0; i < NROWS; i++) {
        bad += run_row(rows[i].what, rows[i].fn, rows[i].spoil, rows[i].expect);
    }
    printf("    %u catalogue rows, %d wrong\n", (unsigned)NROWS, bad);
    assert_int_equal(bad, 0);
}

/* ---- sweeps: NaN, +-Inf and subnormal in every real field and argument --- */
typedef struct {
    const char *what;
    int fn;
    size_t off;        /* offsetof(args, ...) of the lvec_real */
    lvec_status denorm; /* what a subnormal there gets (docs/robustness.md) */
} field_row;

#define A(f) offsetof(args, f)
static const field_row fields[] = {
    {"cfg.inertia_B[0]", FN_INIT_OMEGA, A(cfg.inertia_B[0]), LVEC_E_INERTIA},
    {"cfg.inertia_B[1]", FN_INIT_LT, A(cfg.inertia_B[1]), LVEC_E_INERTIA},
    {"cfg.inertia_B[2]", FN_INIT_OMEGA, A(cfg.inertia_B[2]), LVEC_E_INERTIA},
    /* a subnormal product of inertia beside distinct moments: the principal
     * frame is found without overflow (math/eigsym3.c) */
    {"cfg.inertia_off_B[0]", FN_INIT_OMEGA, A(cfg.inertia_off_B[0]), LVEC_OK},
    {"cfg.inertia_off_B[1]", FN_INIT_LT, A(cfg.inertia_off_B[1]), LVEC_OK},
    {"cfg.inertia_off_B[2]", FN_INIT_OMEGA, A(cfg.inertia_off_B[2]), LVEC_OK},
    /* k_B zero (body z) in the base arguments: a subnormal component makes
     * it neither zero nor unit */
    {"cfg.k_B[0]", FN_INIT_OMEGA, A(cfg.k_B[0]), LVEC_E_AXIS},
    {"cfg.k_B[1]", FN_INIT_LT, A(cfg.k_B[1]), LVEC_E_AXIS},
    {"cfg.k_B[2]", FN_INIT_OMEGA, A(cfg.k_B[2]), LVEC_E_AXIS},
    {"cfg.a0", FN_INIT_OMEGA, A(cfg.a0), LVEC_OK},
    {"cfg.a1", FN_INIT_LT, A(cfg.a1), LVEC_OK},
    {"cfg.r0", FN_INIT_OMEGA, A(cfg.r0), LVEC_E_R0},
    {"cfg.mu", FN_INIT_LT, A(cfg.mu), LVEC_E_MU},
    {"cfg.p", FN_INIT_OMEGA, A(cfg.p), LVEC_E_P},
    {"cfg.e", FN_INIT_LT, A(cfg.e), LVEC_OK},
    {"cfg.sep_tol", FN_INIT_OMEGA, A(cfg.sep_tol), LVEC_OK},
    {"cfg.sun_nu_tol", FN_INIT_LT, A(cfg.sun_nu_tol), LVEC_OK},
    {"cfg.sun_unit_tol", FN_INIT_OMEGA, A(cfg.sun_unit_tol), LVEC_OK},
    {"cfg.quat_unit_tol", FN_INIT_OMEGA, A(cfg.quat_unit_tol), LVEC_OK},
    {"omega_B[0]", FN_INIT_OMEGA, A(w[0]), LVEC_OK},
    {"omega_B[1]", FN_INIT_OMEGA, A(w[1]), LVEC_OK},
    {"omega_B[2]", FN_INIT_OMEGA, A(w[2]), LVEC_OK},
    {"q_BO[0]", FN_INIT_OMEGA, A(q[0]), LVEC_E_QUAT},
    {"q_BO[1]", FN_INIT_OMEGA, A(q[1]), LVEC_OK},
    {"q_BO[2]", FN_INIT_OMEGA, A(q[2]), LVEC_E_QUAT},
    {"q_BO[3]", FN_INIT_OMEGA, A(q[3]), LVEC_OK},
    {"L_O[0]", FN_INIT_LT, A(L[0]), LVEC_E_ENERGY},
    {"L_O[1]", FN_INIT_LT, A(L[1]), LVEC_OK},
    {"L_O[2]", FN_INIT_LT, A(L[2]), LVEC_E_ENERGY},
    {"T", FN_INIT_LT, A(T), LVEC_E_ENERGY},
    {"cos_lk", FN_INIT_LT, A(cz), LVEC_OK},
    {"s_O[0]", FN_PREDICT_SUN, A(s[0]), LVEC_OK},
    {"s_O[1]", FN_PREDICT_SUN, A(s[1]), LVEC_OK},
    {"s_O[2]", FN_PREDICT_SUN, A(s[2]), LVEC_E_SUN},
    {"s_O[0]", FN_SUN_CHECK, A(s[0]), LVEC_OK},
    {"s_O[2]", FN_SUN_CHECK, A(s[2]), LVEC_E_SUN},
    {"L_O[0]", FN_REANCHOR_L, A(L[0]), LVEC_OK},
    {"L_O[1]", FN_REANCHOR_L, A(L[1]), LVEC_OK},
    {"L_O[2]", FN_REANCHOR_L, A(L[2]), LVEC_OK},
    {"ecfg.a0", FN_EST_INIT, A(ecfg.a0), LVEC_OK},
    {"ecfg.sigma_a0", FN_EST_INIT, A(ecfg.sigma_a0), LVEC_OK},
    {"ecfg.a1", FN_EST_INIT, A(ecfg.a1), LVEC_OK},
    {"ecfg.sigma_a1", FN_EST_INIT, A(ecfg.sigma_a1), LVEC_OK},
    {"ecfg.sigma_l0", FN_EST_INIT, A(ecfg.sigma_l0), LVEC_E_RANGE},
    {"ecfg.gate", FN_EST_INIT, A(ecfg.gate), LVEC_E_RANGE},
    {"ecfg.q_l", FN_EST_INIT, A(ecfg.q_l), LVEC_OK},
    {"ecfg.q_k0", FN_EST_INIT, A(ecfg.q_k0), LVEC_OK},
    {"ecfg.q_k1", FN_EST_INIT, A(ecfg.q_k1), LVEC_OK},
    {"l_meas_O[0]", FN_EST_UPDATE, A(y[0]), LVEC_E_RANGE},
    {"l_meas_O[1]", FN_EST_UPDATE, A(y[1]), LVEC_E_RANGE},
    {"l_meas_O[2]", FN_EST_UPDATE, A(y[2]), LVEC_E_RANGE},
    {"sigma", FN_EST_UPDATE, A(sig), LVEC_E_RANGE},
};
#undef A
#define NFIELDS (sizeof fields / sizeof fields[0])

/* After an accepted call: its outputs (or, for an init or re-anchor, a
 * prediction and the telemetry of the state it wrote) are finite. */
static int outputs_finite(args *a, int fn)
{
    lvec_out o;
    lvec_diagnostics d;
    const lvec_real *v;
    size_t i, n;
    if (fn == FN_SUN_CHECK) {
        return isfinite((double)a->chk.nu_sun) && isfinite((double)a->chk.nu_kepler) &&
               isfinite((double)a->chk.dnu);
    }
    if (fn == FN_EST_INIT || fn == FN_EST_UPDATE) {
        lvec_est_out e;
        if (lvec_est_get(&a->est, &e) != LVEC_OK) {
            return 0;
        }
        v = e.l_O; /* the reals of the record follow the integers (lvec_fields.h) */
        n = (sizeof e - offsetof(lvec_est_out, l_O)) / sizeof(lvec_real);
        for (i = 0; i < n; i++) {
            if (!isfinite((double)v[i])) {
                return 0;
            }
        }
        return 1;
    }
    if (fn == FN_PREDICT || fn == FN_PREDICT_SUN) {
        o = a->out;
    } else if (lvec_predict(&a->st, a->t, &o) != LVEC_OK) {
        return 0;
    }
    if (!(isfinite((double)o.l_O[0]) && isfinite((double)o.l_O[1]) && isfinite((double)o.l_O[2]) &&
          isfinite((double)o.nu) && isfinite((double)o.R)) ||
        fabs(sqrt((double)o.l_O[0] * (double)o.l_O[0] + (double)o.l_O[1] * (double)o.l_O[1] +
                  (double)o.l_O[2] * (double)o.l_O[2]) - 1.0) > 8.0 * (double)LVEC_EPS) {
        return 0;
    }
    if (lvec_diag(&a->st, &d) != LVEC_OK) {
        return 0;
    }
    v = &d.nu0; /* the reals of the record follow nu0 (lvec_fields.h) */
    n = (sizeof d - offsetof(lvec_diagnostics, nu0)) / sizeof(lvec_real);
    for (i = 0; i < n; i++) {
        if (!isfinite((double)v[i])) {
            return 0;
        }
    }
    return 1;
}

static int sweep_kind;
static size_t sweep_off;
static void spoil_field(args *a)
{
    lvec_real v = special(sweep_kind);
    memcpy((uint8_t *)a + sweep_off, &v, sizeof v);
}

static void test_field_sweep(void **unused)
{
    size_t i;
    int k, bad = 0, n = 0;
    (void)unused;
    for (i = 0; i < NFIELDS; i++) {
        for (k = 0; k < V_NKINDS; k++) {
            char what[64];
            lvec_status want = (k == V_DENORM) ? fields[i].denorm : LVEC_E_NONFINITE;
            sweep_kind = k;
            sweep_off = fields[i].off;
            snprintf(what, sizeof what, "%s %s", fields[i].what, vname[k]);
            if (want == LVEC_OK) {
                /* accepted: the call succeeds and the outputs are finite */
                static args a;
                good_args(&a);
                spoil_field(&a);
                if (call(&a, fields[i].fn) != LVEC_OK) {
                    printf("    %-14s %-28s: refused, expected LVEC_OK\n", fn_name[fields[i].fn],
                           what);
                    bad++;
                } else if (!outputs_finite(&a, fields[i].fn)) {
                    printf("    %-14s %-28s: accepted, but an output is not finite\n",
                           fn_name[fields[i].fn], what);
                    bad++;
                }
            } else {
                bad += run_row(what, fields[i].fn, spoil_field, want);
            }
            n++;
        }
    }
    printf("    %d field-sweep rows (%u fields x %d values), %d wrong\n", n, (unsigned)NFIELDS,
           V_NKINDS, bad);
    assert_int_equal(bad, 0);
}

/* ---- sun check across nu = +-pi: the revolution number of the sun's nu ---
 * Sun vectors 0.02 rad ahead of and behind Kepler's nu, on hourly times
 * across an aphelion. The revolution that goes with the sun's nu follows
 * from the continuous anomaly: nu_s = nu + sgn 0.02 has
 * rev = floor((nu_s + pi) / (2 pi)) (nu_frac in [-pi, pi)); it must be
 * exactly that, and both crossings must occur. */
static void test_sun_wrap(void **unused)
{
    static args a;
    lvec_out o;
    int k, seen_up = 0, seen_down = 0;
    (void)unused;
    good_args(&a);
    for (k = -40; k <= 40; k++) {
        lvec_time_t t = a.cfg.t_peri + 182 * T_DAY + 15 * T_DAY / 24 + (lvec_time_t)k * 3600000LL;
        int sgn;
        assert_int_equal(lvec_predict(&a.st, t, &o), LVEC_OK);
        for (sgn = -1; sgn <= 1; sgn += 2) {
            const double nu_s = 2.0 * M_PI * (double)o.rev + (double)o.nu_frac + sgn * 0.02;
            const int32_t want = (int32_t)floor((nu_s + M_PI) / (2.0 * M_PI));
            lvec_real nu = o.nu_frac + (lvec_real)sgn * LVEC_R(0.02);
            lvec_sun_chk chk;
            lvec_real s[3];
            s[0] = (lvec_real)-sin((double)nu);
            s[1] = LVEC_R(0.0);
            s[2] = (lvec_real)-cos((double)nu);
            assert_int_equal(lvec_sun_check(&a.st, s, t, &chk), LVEC_OK);
            assert_true(chk.mismatch);
            if (fabs(remainder(nu_s, 2.0 * M_PI) - M_PI) > 1e-5 && fabs(remainder(nu_s, 2.0 * M_PI) + M_PI) > 1e-5) {
                assert_int_equal(chk.rev, want);
            }
            seen_up += (chk.rev == o.rev + 1);
            seen_down += (chk.rev == o.rev - 1);
        }
    }
    printf("    sun check across aphelion: rev + 1 %d times, rev - 1 %d times\n", seen_up,
           seen_down);
    assert_true(seen_up > 0 && seen_down > 0);
}

/* ---- the horizon: predictions within 1e6 revolutions of the anchor --------
 * (lvec.h: LVEC_E_TIME for more than 1e6). Exactly 1e6 either way is
 * accepted, one more is refused: through the revolution argument of
 * lvec_predict_sun, and by time on an orbit of exactly 1 s (period_ns given),
 * a quarter of an orbit after a perihelion, where the revolution number is
 * unambiguous. */
static void test_horizon(void **unused)
{
    static const lvec_real PI_REAL = (lvec_real)3.14159265358979323846;
    static args a;
    lvec_out o;
    int32_t rev0;
    int sgn;
    (void)unused;
    good_args(&a);
    rev0 = lvec_test_diag(&a.st).rev0;
    for (sgn = -1; sgn <= 1; sgn += 2) {
        assert_int_equal(lvec_predict_sun(&a.st, a.s, rev0 + sgn * 1000000, &o), LVEC_OK);
        assert_int_equal(o.rev, rev0 + sgn * 1000000);
        assert_int_equal(lvec_predict_sun(&a.st, a.s, rev0 + sgn * 1000001, &o), LVEC_E_TIME);
    }
    /* 1 s orbit: n = 2 pi rad/s = sqrt(mu / p^3) (e = 0) */
    a.cfg.e = LVEC_R(0.0);
    a.cfg.p = LVEC_R(1.0e6);
    a.cfg.r0 = LVEC_R(1.0e6);
    a.cfg.mu = (lvec_real)(4.0 * M_PI * M_PI * 1.0e18);
    a.cfg.period_ns = 1000000000u;
    a.cfg.t_peri = 0;
    assert_int_equal(lvec_init_omega(&a.st, &a.cfg, a.w, a.q, 0), LVEC_OK);
    assert_int_equal(lvec_test_diag(&a.st).rev0, 0);
    for (sgn = -1; sgn <= 1; sgn += 2) {
        assert_int_equal(lvec_predict(&a.st, sgn * 1000000000LL + 250, &o), LVEC_OK);
        assert_int_equal(o.rev, sgn * 1000000);
        assert_true(fabs((double)o.nu_frac - (double)PI_REAL / 2.0) < 1e-3);
        assert_int_equal(lvec_predict(&a.st, sgn * 1000001000LL + 250, &o), LVEC_E_TIME);
    }
}

/* ---- status names: each enumerator has its own name ---------------------- */
static void test_status_names(void **unused)
{
#define NAME_OF(s) {s, #s}
    static const struct {
        lvec_status s;
        const char *name;
    } names[] = {
        NAME_OF(LVEC_OK),        NAME_OF(LVEC_E_NULL),     NAME_OF(LVEC_E_NONFINITE), NAME_OF(LVEC_E_INERTIA),
        NAME_OF(LVEC_E_TRIANGLE), NAME_OF(LVEC_E_L_ZERO),  NAME_OF(LVEC_E_ENERGY),    NAME_OF(LVEC_E_ECC),
        NAME_OF(LVEC_E_P),       NAME_OF(LVEC_E_MU),       NAME_OF(LVEC_E_R0),        NAME_OF(LVEC_E_SUN),
        NAME_OF(LVEC_E_TIME),    NAME_OF(LVEC_E_UNSUPPORTED), NAME_OF(LVEC_E_QUAT),   NAME_OF(LVEC_E_STATE),
        NAME_OF(LVEC_E_RANGE),   NAME_OF(LVEC_E_TOL),      NAME_OF(LVEC_E_COS_LK),    NAME_OF(LVEC_E_PERIOD),
        NAME_OF(LVEC_E_CORRUPT), NAME_OF(LVEC_E_AXIS),     NAME_OF(LVEC_REJECTED),    NAME_OF(LVEC_E_NUMERIC),
        NAME_OF(LVEC_E_NO_ATTITUDE), NAME_OF(LVEC_E_ATT_A1),
    };
#undef NAME_OF
    size_t i;
    (void)unused;
    assert_int_equal(sizeof names / sizeof names[0], LVEC_STATUS_COUNT);
    for (i = 0; i < sizeof names / sizeof names[0]; i++) {
        assert_string_equal(lvec_status_name(names[i].s), names[i].name);
    }
    assert_string_equal(lvec_status_name(LVEC_STATUS_COUNT), "LVEC_E_UNKNOWN");
    assert_string_equal(lvec_status_name((lvec_status)-1), "LVEC_E_UNKNOWN");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_catalogue),
        cmocka_unit_test(test_field_sweep),
        cmocka_unit_test(test_status_names),
        cmocka_unit_test(test_sun_wrap),
        cmocka_unit_test(test_horizon),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
