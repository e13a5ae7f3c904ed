/*
 * fuzz_lvec.c - libFuzzer harness over init, predict, the sun path,
 * re-anchoring, checkpoint and restore, driven by arbitrary bytes
 * (mk/robust.mk: make fuzz, make fuzz-short). Built per precision with clang
 * -fsanitize=fuzzer,address,undefined -DLVEC_DOUBLE=0/1 from this file and
 * fsw/lvec_common.c: it includes the module of its precision
 * (fsw/lvec_module.c), so the internals are at hand. Run with the
 * floating-point traps FE_DIVBYZERO | FE_INVALID | FE_OVERFLOW on, so an
 * exception inside the module is a crash too.
 *
 * Input: byte 0 picks the entry point; the rest feeds the arguments. Each
 * real is either a raw bit pattern (any NaN, Inf, subnormal, huge value) or
 * a nominal value scaled by 2^(k/8), k a signed byte, so that most inputs
 * also reach the deep paths.
 *   mode 0, 1  init_omega, init_lt from a fuzzed configuration
 *   mode 2     restore of the raw bytes
 *   mode 3     restore of a checkpoint whose header and CRC the harness makes
 *              valid around fuzzed contents
 * then a few calls on the state (predict, the sun path, re-anchoring, a
 * checkpoint round trip, a restore of the state's checkpoint with fuzzed
 * bytes, resealed, the derivatives, the estimator: init from the state with
 * a fuzzed configuration, fuzzed measurements, the estimate, the state with
 * the estimate).
 *
 * Invariants (abort otherwise):
 *   - every restore follows the rule of test/support/ckpt_rule.h: refused
 *     with the state untouched exactly when the header is not this build's
 *     or lvec_build refuses the decoded configuration and anchor, else the
 *     state lvec_build writes from them, byte for byte, with finite unit
 *     predictions over a spread of times and finite telemetry;
 *   - a call that returns LVEC_OK gives finite outputs and | |l| - 1 | <=
 *     CK_UNIT_BAR eps; a call that fails leaves the state byte-identical;
 *   - every state passes its integrity check (every block in use) after
 *     every call, and a valid state's checkpoint restores byte-identically;
 *   - an estimator call that fails leaves the estimator byte-identical
 *     (LVEC_REJECTED: the refusal counters only), an accepted one leaves
 *     an estimator that passes its integrity check with a finite estimate.
 */
#define _GNU_SOURCE
#include <fenv.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "lvec_module.c"

#include "../support/ckpt_rule.h"

static ck_layout g_lay;

typedef struct {
    const uint8_t *p;
    size_t n;
} src;

static uint8_t byte(src *s)
{
    uint8_t b = 0;
    if (s->n > 0) {
        b = s->p[0];
        s->p++;
        s->n--;
    }
    return b;
}

static lvec_real real_raw(src *s)
{
    uint8_t b[sizeof(lvec_real)];
    lvec_real x;
    size_t i;
    for (i = 0; i < sizeof b; i++) {
        b[i] = byte(s);
    }
    memcpy(&x, b, sizeof x);
    return x;
}

/* nominal * 2^(k/8) (k signed byte), negated when asked, or raw bits */
static lvec_real real(src *s, double nominal)
{
    uint8_t sel = byte(s);
    if ((sel & 3u) == 0u) {
        return real_raw(s);
    } else {
        int k = (int8_t)byte(s);
        double v = nominal * __builtin_exp2((double)k / 8.0);
        if ((sel & 4u) != 0u) {
            v = -v;
        }
        if ((sel & 8u) != 0u) {
            v = 0.0;
        }
        return (lvec_real)v;
    }
}

static int64_t i64(src *s, int64_t nominal)
{
    uint8_t sel = byte(s);
    int64_t v = 0;
    size_t i;
    if ((sel & 3u) == 0u) {
        for (i = 0; i < 8; i++) {
            v = (int64_t)(((uint64_t)v << 8) | byte(s));
        }
        return v;
    }
    v = (int64_t)(int16_t)(byte(s) | (byte(s) << 8)) * (int64_t)(sel >> 2) * 1000000000LL;
    return (int64_t)((uint64_t)nominal + (uint64_t)v); /* wraps, no UB */
}

static void fill_cfg(src *s, lvec_cfg *c)
{
    lvec_cfg_defaults(c);
    c->inertia_B[0] = real(s, 2000.0);
    c->inertia_B[1] = real(s, 1500.0);
    c->inertia_B[2] = real(s, 1000.0);
    c->a0 = real(s, 2.3e-5);
    if ((byte(s) & 7u) == 0u) {
        c->a1 = real(s, 1.0e-5);
    }
    c->r0 = real(s, 1.495978707e11);
    c->mu = real(s, 1.32712440018e20);
    c->p = real(s, 1.4915e11);
    c->e = real(s, 0.0167);
    c->t_peri = i64(s, 0);
    if ((byte(s) & 7u) == 0u) {
        c->sep_tol = real(s, 1e-3);
        c->sun_nu_tol = real(s, 0.01);
        c->sun_unit_tol = real(s, 1e-3);
        c->quat_unit_tol = real(s, 1e-3);
    }
    if ((byte(s) & 7u) == 0u) {
        c->period_ns = (uint64_t)i64(s, 31557600000000000LL);
    }
}

static ck_tally g_tally; /* counts of the rule (not reported; the rule aborts) */

static void check(const char *why)
{
    if (why != NULL) {
        abort();
    }
}

/* A restore of buf into junk-filled storage, judged by the rule. */
static void restore_judged(const uint8_t *buf, size_t len)
{
    check(ck_try(&g_lay, buf, len, &g_tally));
}

/* Every real of the estimate finite (the reals follow the integers). */
static void est_finite(const lvec_est *e)
{
    lvec_est_out o;
    const lvec_real *v = o.l_O;
    size_t i, n = (sizeof o - offsetof(lvec_est_out, l_O)) / sizeof(lvec_real);
    if (lvec_est_get(e, &o) != LVEC_OK) {
        abort();
    }
    for (i = 0; i < n; i++) {
        if (!ck_finite(v[i])) {
            abort();
        }
    }
}

/* A small fuzzed offset: real(s, nominal) where it is finite and within 1, else 0. */
static lvec_real small(src *s, double nominal)
{
    const lvec_real v = real(s, nominal);
    return (ck_finite(v) && v <= LVEC_R(1.0) && v >= LVEC_R(-1.0)) ? v : LVEC_R(0.0);
}

/* The estimator on a valid state: init with a fuzzed configuration, fuzzed
 * measurements (around the prediction), the estimate, the state with it. */
static lvec_status exercise_est(src *s, lvec_state *st, const lvec_diagnostics *d)
{
    lvec_est e, eb;
    lvec_est_cfg ec;
    lvec_status rc;
    int k;
    lvec_est_cfg_defaults(&ec);
    ec.a0 = real(s, 2.3e-5);
    ec.sigma_a0 = real(s, 7e-6);
    ec.a1 = ((byte(s) & 3u) == 0u) ? real(s, 1e-5) : LVEC_R(0.0);
    ec.sigma_a1 = real(s, 1e-5);
    ec.estimate_a1 = byte(s) % 3u;
    ec.sigma_l0 = real(s, 1e-3);
    if ((byte(s) & 3u) == 0u) {
        ec.gate = real(s, 25.0);
        ec.q_l = real(s, 1e-9);
        ec.q_k0 = real(s, 1e-9);
        ec.q_k1 = real(s, 1e-9);
    }
    memset(&e, 0x5A, sizeof e);
    eb = e;
    rc = lvec_est_init(&e, st, &ec);
    if (rc != LVEC_OK) {
        if (memcmp(&e, &eb, sizeof e) != 0) {
            abort();
        }
        return rc;
    }
    est_finite(&e);
    for (k = 0; k < 3 && s->n > 0; k++) {
        lvec_out o;
        lvec_real y[3];
        /* up to 3.8e12 ms after the anchor, saturated at INT64_MAX (no signed
         * overflow in the harness for an anchor near the end of the time range) */
        const int64_t dt = (int64_t)(byte(s) | (byte(s) << 8)) * 3600000LL * (int64_t)(1 + byte(s) % 16u);
        const lvec_time_t t = (d->t0 > INT64_MAX - dt) ? INT64_MAX : d->t0 + dt;
        lvec_real sig = real(s, 1e-3);
        if (lvec_predict(st, t, &o) != LVEC_OK) {
            o.l_O[0] = small(s, 0.6);
            o.l_O[1] = small(s, 0.1);
            o.l_O[2] = small(s, 0.8);
        }
        y[0] = o.l_O[0] + small(s, 1e-3);
        y[1] = o.l_O[1] + small(s, 1e-3);
        y[2] = o.l_O[2];
        if ((byte(s) & 7u) == 0u) {
            y[byte(s) % 3u] = real_raw(s);
            sig = real_raw(s);
        }
        eb = e;
        rc = lvec_est_update(&e, t, y, sig);
        if (rc == LVEC_REJECTED) {
            lvec_est_out a, b;
            if (lvec_est_get(&eb, &a) != LVEC_OK || lvec_est_get(&e, &b) != LVEC_OK ||
                b.n_rejected != a.n_rejected + 1u || b.n_used != a.n_used || b.t != a.t ||
                memcmp(b.cov, a.cov, sizeof a.cov) != 0 || memcmp(b.l_O, a.l_O, sizeof a.l_O) != 0) {
                abort();
            }
        } else if (rc != LVEC_OK && memcmp(&e, &eb, sizeof e) != 0) {
            abort();
        }
        est_finite(&e);
    }
    return lvec_est_state(&e, st, st);
}

/* A few calls on an initialised (or restored) state. */
static void exercise(src *s, lvec_state *st)
{
    int k;
    for (k = 0; k < 4 && s->n > 0; k++) {
        lvec_state before = *st;
        lvec_diagnostics d;
        lvec_out o;
        lvec_angles an;
        lvec_sun_chk chk;
        lvec_real v[3];
        lvec_status rc;
        uint8_t op;
        lvec_time_t t;
        if (lvec_diag(st, &d) != LVEC_OK) {
            abort();
        }
        op = byte(s);
        t = i64(s, d.t0);
        switch (op % 8u) {
        case 0:
            rc = lvec_predict_angles(st, t, &o, &an);
            if (rc == LVEC_OK) {
                check(ck_out_ok(&o, &g_tally));
                if (!ck_finite(an.rho) || !ck_finite(an.sigma) || !ck_finite(an.chi) ||
                    !ck_finite(an.eps_L)) {
                    abort();
                }
            }
            break;
        case 1:
            v[0] = real(s, 0.6);
            v[1] = real(s, 0.01);
            v[2] = real(s, -0.8);
            rc = lvec_predict_sun(st, v, (int32_t)(int8_t)byte(s) + d.rev0, &o);
            if (rc == LVEC_OK) {
                check(ck_out_ok(&o, &g_tally));
            }
            rc = lvec_sun_check(st, v, t, &chk);
            if (rc == LVEC_OK &&
                (!ck_finite(chk.nu_sun) || !ck_finite(chk.nu_kepler) || !ck_finite(chk.dnu))) {
                abort();
            }
            break;
        case 2:
            rc = lvec_reanchor_epoch(st, t);
            break;
        case 3:
            v[0] = real(s, 300.0);
            v[1] = real(s, 100.0);
            v[2] = real(s, 500.0);
            rc = lvec_reanchor_l(st, v, t);
            break;
        case 4: { /* a valid state always round-trips */
            uint8_t buf[LVEC_CKPT_SIZE];
            size_t used;
            rc = lvec_checkpoint(st, buf, sizeof buf, &used);
            if (rc != LVEC_OK || lvec_restore(st, buf, used) != LVEC_OK ||
                memcmp(st, &before, sizeof before) != 0) {
                abort();
            }
            break;
        }
        case 6: {
            lvec_jac j;
            rc = lvec_predict_jac(st, t, &o, &j);
            if (rc == LVEC_OK) {
                const lvec_real *v = j.b1_O;
                size_t i, n = (sizeof j - offsetof(lvec_jac, b1_O)) / sizeof(lvec_real);
                check(ck_out_ok(&o, &g_tally));
                for (i = 0; i < n; i++) {
                    if (!ck_finite(v[i])) {
                        abort();
                    }
                }
            }
            break;
        }
        case 7:
            rc = exercise_est(s, st, &d);
            break;
        default: { /* the state's checkpoint with fuzzed bytes, resealed */
            uint8_t buf[LVEC_CKPT_SIZE];
            size_t used;
            unsigned j, n = 1u + byte(s) % 4u;
            rc = lvec_checkpoint(st, buf, sizeof buf, &used);
            if (rc != LVEC_OK) {
                abort();
            }
            for (j = 0; j < n; j++) {
                const size_t at = 12u + byte(s) % (LVEC_CKPT_SIZE - 16u);
                buf[at] = byte(s);
            }
            ck_reseal(buf);
            restore_judged(buf, sizeof buf);
            break;
        }
        }
        if (rc != LVEC_OK && memcmp(st, &before, sizeof before) != 0) {
            abort();
        }
        if (lvec_check_all(lvec_cimpl(st)) != LVEC_OK) {
            abort();
        }
    }
}

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    (void)argc;
    (void)argv;
    ck_layout_of(&g_lay);
    if (!ck_host_le()) {
        abort();
    }
    feenableexcept(FE_DIVBYZERO | FE_INVALID | FE_OVERFLOW);
    return 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    src s = {data, size};
    lvec_state st, before;
    lvec_cfg cfg;
    lvec_status rc;
    uint8_t mode = byte(&s);
    memset(&st, 0x77, sizeof st);
    before = st;
    switch (mode % 4u) {
    case 0: {
        lvec_real w[3], q[4];
        fill_cfg(&s, &cfg);
        w[0] = real(&s, 0.01);
        w[1] = real(&s, 0.02);
        w[2] = real(&s, 0.3);
        q[0] = real(&s, 0.8);
        q[1] = real(&s, 0.1);
        q[2] = real(&s, 0.5);
        q[3] = real(&s, 0.3);
        rc = lvec_init_omega(&st, &cfg, w, q, i64(&s, 0));
        break;
    }
    case 1: {
        lvec_real L[3];
        lvec_real T, cz;
        fill_cfg(&s, &cfg);
        L[0] = real(&s, 360.0);
        L[1] = real(&s, 10.0);
        L[2] = real(&s, 480.0);
        T = real(&s, 120.0);
        cz = real(&s, 0.5);
        rc = lvec_init_lt(&st, &cfg, L, T, cz, i64(&s, 0));
        break;
    }
    case 2:
        rc = lvec_restore(&st, s.p, s.n);
        check(ck_judge(&g_lay, s.p, s.n, rc, &st, &before, &g_tally));
        s.n = 0;
        break;
    default: {
        /* a checkpoint with a valid header and CRC around fuzzed contents */
        uint8_t buf[LVEC_CKPT_SIZE];
        size_t i;
        for (i = 0; i < sizeof buf; i++) {
            buf[i] = byte(&s);
        }
        memcpy(buf, "LVCK", 4);
        ck_put_le(&buf[4], LVEC_CKPT_VERSION, 2);
        ck_put_le(&buf[6], LVEC_PRECISION_ID, 2);
        ck_put_le(&buf[8], LVEC_CKPT_SIZE, 4);
        ck_reseal(buf);
        rc = lvec_restore(&st, buf, sizeof buf);
        check(ck_judge(&g_lay, buf, sizeof buf, rc, &st, &before, &g_tally));
        break;
    }
    }
    if (rc != LVEC_OK) {
        if (memcmp(&st, &before, sizeof st) != 0) {
            abort();
        }
        return 0;
    }
    if (lvec_check_all(lvec_cimpl(&st)) != LVEC_OK) {
        abort();
    }
    exercise(&s, &st);
    return 0;
}
