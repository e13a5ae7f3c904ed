/*
 * ckpt_rule.h - the acceptance rule of lvec_*_restore, shared by the tests
 * and the fuzz harness that include fsw/lvec_module.c (include this header
 * after it; header-only, every function static inline). No cmocka here: each call
 * returns NULL when the rule holds, else a constant string naming what broke.
 *
 * The rule, for any buffer given to restore:
 *   - the header is not exactly this build's (magic "LVCK", version, the
 *     precision, length LVEC_CKPT_SIZE, CRC-32), or the one build path
 *     (lvec_rebuild) refuses the decoded configuration and anchor: restore
 *     refuses (LVEC_E_CORRUPT, or LVEC_E_STATE for another version or
 *     precision) and the state is byte-identical to what it was;
 *   - otherwise restore returns LVEC_OK with a state byte-identical to the
 *     one lvec_build writes from the decoded values, and that state predicts
 *     finite, unit l (by time, with the angles, by sun vector) at every time
 *     it accepts over a spread from the anchor to 1e6 orbits, reports finite
 *     telemetry, and checkpoints back to the same bytes.
 * The payload is decoded here, independently of fsw/ckpt/ckpt.c, from the
 * field tables (lvec_fields.h, state/layout.h) and the documented layout:
 * 12-byte header, the configuration's integer then real fields, the anchor's
 * integer field t0 then its real fields, each little-endian, then the CRC.
 * The tests run on little-endian hosts only (ck_host_le).
 */
#ifndef CKPT_RULE_H
#define CKPT_RULE_H

#include <stddef.h>
#include <stdint.h>
#include <string.h>

/* ---- the reference states of the tests ------------------------------------ */

enum { CK_BASE_A0 = 0, CK_BASE_A1 = 1, CK_BASE_BOTH = 2, CK_NBASE = 3 };
static const char *const ck_base_name[CK_NBASE] = {"a0 only", "a1 only", "a0 and a1"};

#define CK_DAY 86400000LL

static inline double ck_period_ms(const lvec_cfg *c);

/** The configuration of a reference state: a0 only, a1 only, or both (with
 *  an integer period_ns, an inertia tensor and an oblique torque axis as
 *  well). */
static inline void ck_base_cfg(int kind, lvec_cfg *cfg)
{
    (void)lvec_cfg_defaults(cfg);
    cfg->inertia_B[0] = LVEC_R(1200.0);
    cfg->inertia_B[1] = LVEC_R(1700.0);
    cfg->inertia_B[2] = LVEC_R(2100.0);
    cfg->a0 = (kind == CK_BASE_A1) ? LVEC_R(0.0) : LVEC_R(3.0e-4);
    cfg->a1 = (kind == CK_BASE_A0) ? LVEC_R(0.0) : LVEC_R(2.0e-4);
    cfg->r0 = LVEC_R(1.495978707e11);
    cfg->mu = LVEC_R(1.32712440018e20);
    cfg->p = LVEC_R(1.3e11);
    cfg->e = LVEC_R(0.3);
    cfg->t_peri = 77 * CK_DAY;
    if (kind == CK_BASE_BOTH) {
        cfg->period_ns = (uint64_t)(ck_period_ms(cfg) * 1e6);
        /* and a general body: products of inertia, a torque axis off the principal axes */
        cfg->inertia_off_B[0] = LVEC_R(40.0);
        cfg->inertia_off_B[1] = LVEC_R(-25.0);
        cfg->inertia_off_B[2] = LVEC_R(15.0);
        cfg->k_B[0] = LVEC_R(0.28);
        cfg->k_B[2] = LVEC_R(0.96);
    }
}

/** A reference state: init from a body rate at day 3, re-anchored once. */
static inline lvec_status ck_base_state(int kind, lvec_state *st)
{
    const lvec_real w[3] = {LVEC_R(0.02), LVEC_R(-0.01), LVEC_R(0.4)};
    const lvec_real q[4] = {LVEC_R(0.6), LVEC_R(0.0), LVEC_R(0.0), LVEC_R(0.8)};
    lvec_cfg cfg;
    lvec_status rc;
    ck_base_cfg(kind, &cfg);
    rc = lvec_init_omega(st, &cfg, w, q, 3 * CK_DAY);
    return (rc == LVEC_OK) ? lvec_reanchor_epoch(st, 400 * CK_DAY + 12345) : rc;
}

/* ---- the payload layout, from the tables ---------------------------------- */

enum { CK_CFG = 0, CK_PRIM = 1 };
enum { CK_SINT = 0, CK_UINT = 1, CK_REAL = 2 };

/** One element of a field of the checkpoint's payload. */
typedef struct {
    const char *name; /* field name, e.g. "inertia_B" */
    int part;         /* CK_CFG or CK_PRIM */
    int kind;         /* CK_SINT, CK_UINT, CK_REAL */
    unsigned size;    /* bytes of the element */
    unsigned elem;    /* index in the field (0 for a scalar) */
    unsigned count;   /* elements of the field */
    size_t mem;       /* offset of the element in lvec_cfg or lvec_prim */
    size_t off;       /* offset of the element in the checkpoint */
    double lo, hi;    /* the field's inclusive range (reals) */
    lvec_status st;   /* the status that refuses a value outside it */
} ck_elem;

#define CK_MAX_ELEMS 40

typedef struct {
    ck_elem e[CK_MAX_ELEMS];
    unsigned n;     /* elements */
    size_t end;     /* offset after the last element: the CRC's */
} ck_layout;

/* one row per field: name, part, kind, element size, count, offset in its record, range */
#define CK_ROW(part, rec, kind, type, name, count, lo, hi, st)                                    \
    {#name, part, kind, (unsigned)sizeof(type), 0u, (unsigned)(count), offsetof(rec, name),        \
     0u, (double)(lo), (double)(hi), (st)},
#define CK_ROW_CI(type, name, count, lo, hi, st, ...)                                              \
    CK_ROW(CK_CFG, lvec_cfg, ((#type)[0] == 'u') ? CK_UINT : CK_SINT, type, name, count, lo, hi, st)
#define CK_ROW_CR(type, name, count, lo, hi, st, ...)                                              \
    CK_ROW(CK_CFG, lvec_cfg, CK_REAL, type, name, count, lo, hi, st)
#define CK_ROW_PI(type, name, count, lo, hi, st, ...)                                              \
    CK_ROW(CK_PRIM, lvec_prim, ((#type)[0] == 'u') ? CK_UINT : CK_SINT, type, name, count, lo, hi, st)
#define CK_ROW_PR(type, name, count, lo, hi, st, ...)                                              \
    CK_ROW(CK_PRIM, lvec_prim, CK_REAL, type, name, count, lo, hi, st)

/** The payload's elements in checkpoint order (table order), with their offsets. */
static inline void ck_layout_of(ck_layout *L)
{
    const ck_elem rows[] = {LVEC_CFG_INT_FIELDS(CK_ROW_CI) LVEC_CFG_REAL_FIELDS(CK_ROW_CR, lvec_real)
                                LVEC_PRIM_INT_FIELDS(CK_ROW_PI)
                                    LVEC_PRIM_REAL_FIELDS(CK_ROW_PR, lvec_real)};
    size_t off = 12u, i;
    unsigned j;
    L->n = 0u;
    for (i = 0; i < sizeof rows / sizeof rows[0]; i++) {
        for (j = 0; j < rows[i].count && L->n < CK_MAX_ELEMS; j++) {
            ck_elem *e = &L->e[L->n++];
            *e = rows[i];
            e->elem = j;
            e->mem += (size_t)j * e->size;
            e->off = off;
            off += e->size;
        }
    }
    L->end = off;
}

#undef CK_ROW
#undef CK_ROW_CI
#undef CK_ROW_CR
#undef CK_ROW_PI
#undef CK_ROW_PR

/** The element named name[elem], or NULL. */
static inline const ck_elem *ck_find(const ck_layout *L, const char *name, unsigned elem)
{
    unsigned i;
    for (i = 0; i < L->n; i++) {
        if (strcmp(L->e[i].name, name) == 0 && L->e[i].elem == elem) {
            return &L->e[i];
        }
    }
    return NULL;
}

static inline int ck_host_le(void)
{
    const uint32_t one = 1u;
    uint8_t b;
    memcpy(&b, &one, 1);
    return b == 1u;
}

static inline uint64_t ck_le(const uint8_t *b, size_t n)
{
    uint64_t v = 0;
    size_t k;
    for (k = n; k > 0; k--) {
        v = (v << 8) | b[k - 1];
    }
    return v;
}

static inline void ck_put_le(uint8_t *b, uint64_t v, size_t n)
{
    size_t k;
    for (k = 0; k < n; k++) {
        b[k] = (uint8_t)(v >> (8u * k));
    }
}

/* element values in a buffer (little-endian host: the bytes as they are) */
static inline lvec_real ck_get_real(const uint8_t *buf, const ck_elem *e)
{
    lvec_real v;
    memcpy(&v, &buf[e->off], sizeof v);
    return v;
}
static inline void ck_set_real(uint8_t *buf, const ck_elem *e, lvec_real v) { memcpy(&buf[e->off], &v, sizeof v); }
static inline uint64_t ck_get_int(const uint8_t *buf, const ck_elem *e) { return ck_le(&buf[e->off], e->size); }
static inline void ck_set_int(uint8_t *buf, const ck_elem *e, uint64_t v) { ck_put_le(&buf[e->off], v, e->size); }

/** A new CRC-32 over a checkpoint of this build (lvec_crc32). */
static inline void ck_reseal(uint8_t *buf)
{
    ck_put_le(&buf[LVEC_CKPT_SIZE - 4u], lvec_crc32(buf, LVEC_CKPT_SIZE - 4u), 4u);
}

/** 1 if buf[0..len-1] opens with exactly this build's header and CRC. */
static inline int ck_header_ok(const uint8_t *buf, size_t len)
{
    return len >= LVEC_CKPT_SIZE && memcmp(buf, "LVCK", 4) == 0 &&
           ck_le(&buf[4], 2) == LVEC_CKPT_VERSION && ck_le(&buf[6], 2) == LVEC_PRECISION_ID &&
           ck_le(&buf[8], 4) == LVEC_CKPT_SIZE &&
           ck_le(&buf[LVEC_CKPT_SIZE - 4u], 4) == lvec_crc32(buf, LVEC_CKPT_SIZE - 4u);
}

/** The configuration and the anchor of a checkpoint's payload. */
static inline void ck_decode(const ck_layout *L, const uint8_t *buf, lvec_cfg *cfg, lvec_prim *pr)
{
    unsigned i;
    memset(cfg, 0, sizeof *cfg);
    memset(pr, 0, sizeof *pr);
    for (i = 0; i < L->n; i++) {
        const ck_elem *e = &L->e[i];
        uint8_t *rec = (e->part == CK_CFG) ? (uint8_t *)cfg : (uint8_t *)pr;
        memcpy(&rec[e->mem], &buf[e->off], e->size);
    }
}

/* ---- reals from bits (no arithmetic: no FP exception for any pattern) ----- */

#if LVEC_DOUBLE
typedef uint64_t ck_bits;
#define CK_SIGN UINT64_C(0x8000000000000000)
#define CK_EXP UINT64_C(0x7FF0000000000000)
#define CK_QNAN UINT64_C(0x7FF8000000000000)
#else
typedef uint32_t ck_bits;
#define CK_SIGN 0x80000000u
#define CK_EXP 0x7F800000u
#define CK_QNAN 0x7FC00000u
#endif

static inline lvec_real ck_real(ck_bits b)
{
    lvec_real x;
    memcpy(&x, &b, sizeof x);
    return x;
}
static inline ck_bits ck_bits_of(lvec_real x)
{
    ck_bits b;
    memcpy(&b, &x, sizeof b);
    return b;
}
static inline int ck_finite(lvec_real x) { return (ck_bits_of(x) & CK_EXP) != CK_EXP; }

/** The next real after x towards +Inf (up != 0) or -Inf; x finite. */
static inline lvec_real ck_next(lvec_real x, int up)
{
    ck_bits b = ck_bits_of(x);
    const int neg = (b & CK_SIGN) != 0u;
    if ((b & ~CK_SIGN) == 0u) {
        return ck_real(up ? (ck_bits)1u : (ck_bits)(CK_SIGN | 1u));
    }
    b = (neg == !up) ? (ck_bits)(b + 1u) : (ck_bits)(b - 1u);
    return ck_real(b);
}

/* ---- a spread of times from an anchor ------------------------------------ */

/** t + d [ms], d a real clamped to +-9e18, saturating at the int64 ends. */
static inline lvec_time_t ck_tadd(lvec_time_t t, double d)
{
    int64_t dd;
    d = (d > 9.0e18) ? 9.0e18 : ((d < -9.0e18) ? -9.0e18 : d);
    dd = (int64_t)d;
    if (dd > 0 && t > INT64_MAX - dd) {
        return INT64_MAX;
    }
    if (dd < 0 && t < INT64_MIN - dd) {
        return INT64_MIN;
    }
    return t + dd;
}

/** The orbit's period [ms] of a checked configuration, clamped to [1, 1e15]. */
static inline double ck_period_ms(const lvec_cfg *c)
{
    double P;
    if (c->period_ns != 0u) {
        P = (double)c->period_ns * 1e-6;
    } else {
        const double e = (double)c->e, p = (double)c->p, mu = (double)c->mu;
        const double q = (1.0 - e) * (1.0 + e);
        P = 6.283185307179586 / (__builtin_sqrt(mu / p) / p * q * __builtin_sqrt(q)) * 1e3;
    }
    return (P < 1.0) ? 1.0 : ((P > 1e15) ? 1e15 : P);
}

/** Offsets from the anchor, in orbits (k >= CK_NT_ABS: in ms instead). */
static const double ck_dt_orbits[] = {0.0,   1.0 / 7.0, 0.5,    -1.0 / 3.0, 1.0,   3.5,
                                      -10.25, 99.9,     1000.1, -31415.9,   1.0e6, 2.0e6};
static const double ck_dt_ms[] = {1.0, -1.0, 3.6e6, -8.64e7};
#define CK_NT (sizeof ck_dt_orbits / sizeof ck_dt_orbits[0] + sizeof ck_dt_ms / sizeof ck_dt_ms[0])

static inline lvec_time_t ck_time(lvec_time_t t0, double P, unsigned k)
{
    const unsigned no = (unsigned)(sizeof ck_dt_orbits / sizeof ck_dt_orbits[0]);
    return (k < no) ? ck_tadd(t0, ck_dt_orbits[k] * P) : ck_tadd(t0, ck_dt_ms[k - no]);
}

/* ---- the checks of a state that was accepted ------------------------------ */

/** Counts of a campaign and the worst | |l| - 1 | of an accepted prediction. */
typedef struct {
    unsigned long tried, refused, accepted, preds;
    double worst_unit; /* [eps] */
} ck_tally;

/** Bar on | |l| - 1 | of any prediction [eps of the precision]. */
#define CK_UNIT_BAR 16.0

/** NULL if out is finite with unit l (and records |l| - 1 in t). */
static inline const char *ck_out_ok(const lvec_out *o, ck_tally *t)
{
    long double n2, dev;
    if (!ck_finite(o->l_O[0]) || !ck_finite(o->l_O[1]) || !ck_finite(o->l_O[2]) ||
        !ck_finite(o->nu) || !ck_finite(o->nu_frac) || !ck_finite(o->R)) {
        return "non-finite output with LVEC_OK";
    }
    if (!(o->R > LVEC_R(0.0)) || !(o->nu_frac >= -LVEC_PI) || !(o->nu_frac < LVEC_PI)) {
        return "R <= 0 or nu_frac outside [-pi, pi) with LVEC_OK";
    }
    n2 = (long double)o->l_O[0] * (long double)o->l_O[0] + (long double)o->l_O[1] * (long double)o->l_O[1] +
         (long double)o->l_O[2] * (long double)o->l_O[2];
    dev = __builtin_fabsl(__builtin_sqrtl(n2) - 1.0L) / (long double)LVEC_EPS;
    if ((double)dev > t->worst_unit) {
        t->worst_unit = (double)dev;
    }
    t->preds++;
    return (dev <= (long double)CK_UNIT_BAR) ? NULL : "non-unit l with LVEC_OK";
}

#define CK_DIAG_FINITE(type, name, count, ...)                                                     \
    if (sizeof(type) == sizeof(lvec_real) && (#type)[0] == 'l') {                                  \
        unsigned j_;                                                                               \
        for (j_ = 0; j_ < (unsigned)(count); j_++) {                                               \
            lvec_real v_;                                                                          \
            memcpy(&v_, (const uint8_t *)&d.name + j_ * sizeof(lvec_real), sizeof v_);             \
            fin = fin && ck_finite(v_);                                                            \
        }                                                                                          \
    }

/** Every reader of an accepted state: finite, unit results, or a documented refusal. */
static inline const char *ck_exercise(const lvec_state *st, double P, ck_tally *t)
{
    lvec_diagnostics d;
    unsigned k;
    int fin = 1;
    const char *why;
    if (lvec_diag(st, &d) != LVEC_OK) {
        return "diag refuses an accepted state";
    }
    LVEC_DIAG_FIELDS(CK_DIAG_FINITE, lvec_real)
    if (!fin) {
        return "non-finite telemetry";
    }
    for (k = 0; k < CK_NT; k++) {
        const lvec_time_t tk = ck_time(d.t0, P, k);
        lvec_out o, os;
        lvec_angles an;
        lvec_sun_chk chk;
        lvec_real s[3];
        lvec_status rc = lvec_predict_angles(st, tk, &o, &an);
        if (rc == LVEC_E_TIME) {
            continue;
        }
        if (rc != LVEC_OK) {
            return "predict: a status other than LVEC_OK or LVEC_E_TIME";
        }
        if ((why = ck_out_ok(&o, t)) != NULL) {
            return why;
        }
        if (!ck_finite(an.rho) || !ck_finite(an.sigma) || !ck_finite(an.chi) || !ck_finite(an.eps_L)) {
            return "non-finite angles with LVEC_OK";
        }
        /* the sun vector of that anomaly, s = -e_r */
        s[0] = (lvec_real)(-__builtin_sin((double)o.nu_frac));
        s[1] = LVEC_R(0.0);
        s[2] = (lvec_real)(-__builtin_cos((double)o.nu_frac));
        rc = lvec_predict_sun(st, s, o.rev, &os);
        if (rc == LVEC_OK) {
            if ((why = ck_out_ok(&os, t)) != NULL) {
                return why;
            }
        } else if (rc != LVEC_E_SUN && rc != LVEC_E_TIME) {
            return "predict_sun: unexpected status";
        }
        rc = lvec_sun_check(st, s, tk, &chk);
        if (rc == LVEC_OK) {
            if (!ck_finite(chk.nu_sun) || !ck_finite(chk.nu_kepler) || !ck_finite(chk.dnu)) {
                return "non-finite sun check with LVEC_OK";
            }
        } else if (rc != LVEC_E_SUN && rc != LVEC_E_TIME) {
            return "sun_check: unexpected status";
        }
    }
    return NULL;
}

/**
 * The verdict on restore(st, buf, len) that returned rc; before is the state
 * as it was before the call. NULL if the rule held. Counts into t.
 */
static inline const char *ck_judge(const ck_layout *L, const uint8_t *buf, size_t len, lvec_status rc,
                            const lvec_state *st, const lvec_state *before, ck_tally *t)
{
    lvec_cfg cfg;
    lvec_prim pr;
    lvec_state ref;
    lvec_status brc = LVEC_E_CORRUPT;
    t->tried++;
    if (ck_header_ok(buf, len)) {
        ck_decode(L, buf, &cfg, &pr);
        memset(&ref, 0xA5, sizeof ref);
        brc = lvec_rebuild(lvec_impl(&ref), &cfg, &pr);
    }
    if (brc != LVEC_OK) {
        t->refused++;
        if (rc != LVEC_E_CORRUPT && rc != LVEC_E_STATE) {
            return (rc == LVEC_OK) ? "restore accepts what the build refuses (or a bad header)"
                                   : "restore refuses with a status other than CORRUPT/STATE";
        }
        return (memcmp(st, before, sizeof *st) == 0) ? NULL : "a refused restore wrote the state";
    }
    t->accepted++;
    if (rc != LVEC_OK) {
        return "restore refuses what the build accepts";
    }
    if (memcmp(st, &ref, sizeof ref) != 0) {
        return "restored state differs from lvec_build's";
    }
    if (lvec_check_all(lvec_cimpl(st)) != LVEC_OK) {
        return "restored state fails its integrity check";
    }
    {
        uint8_t again[LVEC_CKPT_SIZE + 8];
        size_t used = 0;
        if (lvec_checkpoint(st, again, sizeof again, &used) != LVEC_OK || used != LVEC_CKPT_SIZE ||
            memcmp(again, buf, LVEC_CKPT_SIZE) != 0) {
            return "checkpoint of the restored state differs from the buffer";
        }
    }
    return ck_exercise(st, ck_period_ms(&cfg), t);
}

/** Restore buf into a state pre-filled with junk and judge it. */
static inline const char *ck_try(const ck_layout *L, const uint8_t *buf, size_t len, ck_tally *t)
{
    lvec_state st, before;
    lvec_status rc;
    memset(&st, 0x5A, sizeof st);
    before = st;
    rc = lvec_restore(&st, buf, len);
    return ck_judge(L, buf, len, rc, &st, &before, t);
}

#endif /* CKPT_RULE_H */
