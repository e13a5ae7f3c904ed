/*
 * fuzz_lvec.c - libFuzzer harness over init, predict, the sun path,
 * re-anchoring and restore, driven by arbitrary bytes (mk/robust.mk:
 * make fuzz, make fuzz-short). Built per precision with clang
 * -fsanitize=fuzzer,address,undefined, and run with the floating-point
 * traps FE_DIVBYZERO | FE_INVALID | FE_OVERFLOW on, so an exception inside
 * the module is a crash too.
 *
 * Input: byte 0 picks the entry point; the rest feeds the arguments. Each
 * real is either a raw bit pattern (any NaN, Inf, subnormal, huge value) or
 * a nominal value scaled by 2^(k/8), k a signed byte, so that most inputs
 * also reach the deep paths. Mode 3 gives restore a buffer whose header and
 * CRC the harness makes valid, so that the content checks are exercised.
 *
 * Invariant (aborts otherwise): a call that returns LVEC_OK gives finite
 * outputs and |l| = 1 within 1e-5 (float) or 1e-12 (double); a call that
 * fails leaves the state byte-identical.
 */
#define _GNU_SOURCE
#include <fenv.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "lvec_internal.h"

#if LVEC_DOUBLE
#define UNIT_TOL 1e-12
#else
#define UNIT_TOL 1e-5
#endif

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

static int finite(lvec_real x) { return x == x && x <= LVEC_REAL_MAX && x >= -LVEC_REAL_MAX; }

static void check_out(const lvec_out *o)
{
    double n;
    if (!finite(o->l_O[0]) || !finite(o->l_O[1]) || !finite(o->l_O[2]) || !finite(o->rho) ||
        !finite(o->sigma) || !finite(o->chi) || !finite(o->eps_L) || !finite(o->nu) ||
        !finite(o->nu_frac) || !finite(o->R)) {
        abort();
    }
    n = __builtin_sqrt((double)o->l_O[0] * o->l_O[0] + (double)o->l_O[1] * o->l_O[1] +
                       (double)o->l_O[2] * o->l_O[2]);
    if (!(__builtin_fabs(n - 1.0) <= UNIT_TOL)) {
        abort();
    }
}

static void check_chk(const lvec_sun_chk *c)
{
    if (!finite(c->nu_sun) || !finite(c->nu_kepler) || !finite(c->dnu)) {
        abort();
    }
}

/* A few calls on an initialised (or restored) state. */
static void exercise(src *s, lvec_state *st)
{
    int k;
    for (k = 0; k < 4 && s->n > 0; k++) {
        lvec_state before = *st;
        lvec_out o;
        lvec_sun_chk chk;
        lvec_real v[3];
        lvec_status rc;
        uint8_t op = byte(s);
        lvec_time_t t = i64(s, st->t0);
        switch (op % 5u) {
        case 0:
            rc = lvec_predict(st, t, &o);
            if (rc == LVEC_OK) {
                check_out(&o);
            }
            break;
        case 1:
            v[0] = real(s, 0.6);
            v[1] = real(s, 0.01);
            v[2] = real(s, -0.8);
            rc = lvec_predict_sun(st, v, (int32_t)(int8_t)byte(s) + st->rev0, &o);
            if (rc == LVEC_OK) {
                check_out(&o);
            }
            rc = lvec_sun_check(st, v, t, &chk);
            if (rc == LVEC_OK) {
                check_chk(&chk);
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
        default: {
            uint8_t buf[LVEC_CKPT_SIZE];
            size_t used;
            rc = lvec_checkpoint(st, buf, sizeof buf, &used);
            if (rc != LVEC_OK || lvec_restore(st, buf, used) != LVEC_OK ||
                memcmp(st, &before, sizeof before) != 0) {
                abort(); /* a valid state always round-trips */
            }
            break;
        }
        }
        if (rc != LVEC_OK && memcmp(st, &before, sizeof before) != 0) {
            abort();
        }
        if (lvec_state_check(st) != LVEC_OK) {
            abort();
        }
    }
}

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    (void)argc;
    (void)argv;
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
        s.n = 0;
        break;
    default: {
        /* a checkpoint with a valid header and CRC around fuzzed contents */
        uint8_t buf[LVEC_CKPT_SIZE];
        size_t i;
        uint32_t crc;
        for (i = 0; i < sizeof buf; i++) {
            buf[i] = byte(&s);
        }
        memcpy(buf, "LVCK", 4);
        buf[4] = (uint8_t)LVEC_STATE_VERSION;
        buf[5] = 0;
        buf[6] = (uint8_t)LVEC_PRECISION_ID;
        buf[7] = 0;
        buf[8] = (uint8_t)LVEC_CKPT_SIZE;
        buf[9] = (uint8_t)(LVEC_CKPT_SIZE >> 8);
        buf[10] = 0;
        buf[11] = 0;
        crc = lvec_crc32(buf, LVEC_CKPT_SIZE - 4u);
        for (i = 0; i < 4; i++) {
            buf[LVEC_CKPT_SIZE - 4u + i] = (uint8_t)(crc >> (8u * i));
        }
        rc = lvec_restore(&st, buf, sizeof buf);
        break;
    }
    }
    if (rc != LVEC_OK) {
        if (memcmp(&st, &before, sizeof st) != 0) {
            abort();
        }
        return 0;
    }
    if (lvec_state_check(&st) != LVEC_OK) {
        abort();
    }
    exercise(&s, &st);
    return 0;
}
