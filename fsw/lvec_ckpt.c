/*
 * lvec_ckpt.c - checkpoint and restore of a state in an endian-independent
 * byte layout (docs/interface.md, "Checkpoint layout").
 *
 *   offset  size  field
 *   0       4     magic 0x4B43564C, bytes "LVCK"
 *   4       2     LVEC_STATE_VERSION
 *   6       2     precision: 32 (float build) or 64 (double build)
 *   8       4     total length n in bytes, CRC included (LVEC_CKPT_SIZE)
 *   12      n-16  the state's fields from regime on, in declaration order,
 *                 each little-endian (reals as their IEEE-754 bit pattern)
 *   n-4     4     CRC-32 (IEEE 802.3, reflected 0xEDB88320, init and final
 *                 xor 0xFFFFFFFF) of bytes 0 .. n-5
 * All multi-byte fields little-endian. magic, version, precision and the
 * state's own check are not in the payload: restore re-derives them.
 *
 * The state is a few runs of equal scalars without gaps (asserted in
 * lvec_state.c), so the payload is written run by run. Reals are assumed to
 * have the byte order of the integers (true on every target of this module).
 *
 * Restore refuses (state untouched): short or long length field, wrong
 * magic or CRC (LVEC_E_CORRUPT); other version or precision with a valid
 * CRC (LVEC_E_STATE); contents no init could have produced (LVEC_E_CORRUPT):
 * a non-finite real, e outside [0, 1), sqrt(1 +- e) not the stored value,
 * kappa0 and its derived fields not those lvec_kappa_set computes, an anchor
 * whose l(phi) is not unit for every phi, tolerances out of range.
 *
 * CRC: bitwise, 8 fixed steps per byte, no table; at most LVEC_CKPT_MAX
 * bytes. Loop bounds: runs 9, scalars per run <= 38, bytes per scalar <= 8,
 * CRC bytes <= LVEC_CKPT_MAX - 4, 8 steps per byte.
 */
#include "lvec_internal.h"
#include "lvec_math.h"

#define CKPT_MAGIC 0x4B43564Cu
#define CKPT_HDR 12u
#define CKPT_MAX 828u /* largest checkpoint of either build */
#define CKPT_PAYLOAD (LVEC_CKPT_SIZE - CKPT_HDR - 4u)
/* Tolerance of the summed anchor residuals (unit l for every phi). */
#define ANCHOR_TOL (LVEC_R(32.0) * LVEC_EPS)

typedef struct {
    uint16_t off;  /* offset in lvec_state */
    uint8_t size;  /* bytes per scalar: 4 or 8 */
    uint8_t count; /* scalars in the run */
} ckpt_run;

#define NJP (3u * (uint32_t)LVEC_JACOBI_ITER + 2u)
#define NRUNS 9u
static const ckpt_run runs[NRUNS] = {
    {(uint16_t)offsetof(lvec_state, regime), 4u, 3u},
    {(uint16_t)offsetof(lvec_state, t_peri), 8u, 3u},
    {(uint16_t)offsetof(lvec_state, e), (uint8_t)sizeof(lvec_real), 28u},
    {(uint16_t)offsetof(lvec_state, t0), 8u, 1u},
    {(uint16_t)offsetof(lvec_state, nu0), (uint8_t)sizeof(lvec_real), 10u},
    {(uint16_t)offsetof(lvec_state, sol_a1.magic), 4u, 2u},
    {(uint16_t)offsetof(lvec_state, sol_a1.k0), (uint8_t)sizeof(lvec_real), 18u},
    {(uint16_t)offsetof(lvec_state, sol_a1.frac_orbit), 8u, 1u},
    {(uint16_t)offsetof(lvec_state, sol_a1.jp), (uint8_t)sizeof(lvec_real), (uint8_t)NJP},
};

/* Payload size from the runs, checked against LVEC_CKPT_SIZE at compile time
 * (the runs' contiguity is asserted in lvec_state.c). */
typedef char lvec_assert_ckpt_size[(CKPT_PAYLOAD == 12u + 24u + 8u + 8u + 8u +
                                                    (38u + 18u + NJP) * sizeof(lvec_real))
                                       ? 1
                                       : -1];
typedef char lvec_assert_ckpt_max[(LVEC_CKPT_SIZE <= CKPT_MAX) ? 1 : -1];

uint32_t lvec_crc32(const uint8_t *buf, uint32_t n)
{
    uint32_t crc = 0xFFFFFFFFu;
    uint32_t i, k;
    for (i = 0u; i < n; i++) { /* bound: n <= CKPT_MAX - 4 at every call site */
        crc ^= (uint32_t)buf[i];
        for (k = 0u; k < 8u; k++) { /* bound: 8 */
            uint32_t mask = (uint32_t)0u - (crc & 1u);
            crc = (crc >> 1) ^ (0xEDB88320u & mask);
        }
    }
    return crc ^ 0xFFFFFFFFu;
}

static void put_le(uint8_t *b, uint32_t v, uint32_t n)
{
    uint32_t k;
    for (k = 0u; k < n; k++) { /* bound: n <= 4 */
        b[k] = (uint8_t)(v >> (8u * k));
    }
}

static uint32_t get_le(const uint8_t *b, uint32_t n)
{
    uint32_t v = 0u, k;
    for (k = 0u; k < n; k++) { /* bound: n <= 4 */
        v |= (uint32_t)b[k] << (8u * k);
    }
    return v;
}

/* 1 on a little-endian machine (the first byte of a 1 is 1). */
static bool host_le(void)
{
    const uint32_t one = 1u;
    return *(const uint8_t *)&one == 1u;
}

/* Copy the runs between the state's native bytes and the little-endian
 * payload: to_buf, src is the state and dst the payload; else the reverse. */
static void ckpt_copy(const uint8_t *src, uint8_t *dst, bool to_buf)
{
    const bool le = host_le();
    uint32_t r, j, k, o = 0u;
    for (r = 0u; r < NRUNS; r++) { /* bound: NRUNS = 9 */
        const uint32_t sz = runs[r].size;
        for (j = 0u; j < runs[r].count; j++) { /* bound: count <= 38 */
            const uint32_t base = (uint32_t)runs[r].off + (j * sz);
            for (k = 0u; k < sz; k++) { /* bound: sz <= 8 */
                const uint32_t si = base + (le ? k : (sz - 1u - k)); /* LCOV_EXCL_BR_LINE: big-endian hosts only */
                if (to_buf) {
                    dst[o + k] = src[si];
                } else {
                    dst[si] = src[o + k];
                }
            }
            o += sz;
        }
    }
}

lvec_status lvec_checkpoint(const lvec_state *st, uint8_t *buf, size_t len, size_t *used)
{
    lvec_status rc;
    if (buf == NULL || used == NULL) {
        return LVEC_E_NULL;
    }
    rc = lvec_state_check(st);
    if (rc != LVEC_OK) {
        return rc;
    }
    if (len < (size_t)LVEC_CKPT_SIZE) {
        return LVEC_E_RANGE;
    }
    put_le(&buf[0], CKPT_MAGIC, 4u);
    put_le(&buf[4], LVEC_STATE_VERSION, 2u);
    put_le(&buf[6], LVEC_PRECISION_ID, 2u);
    put_le(&buf[8], LVEC_CKPT_SIZE, 4u);
    ckpt_copy((const uint8_t *)st, &buf[CKPT_HDR], true);
    put_le(&buf[LVEC_CKPT_SIZE - 4u], lvec_crc32(buf, LVEC_CKPT_SIZE - 4u), 4u);
    *used = (size_t)LVEC_CKPT_SIZE;
    return LVEC_OK;
}

static lvec_real dot3(const lvec_real a[3], const lvec_real b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

typedef struct {
    lvec_real v, lo, hi;
} ckpt_range;

/* The stored a1 solution is one the anchor could have written for s:
 * identity, kappa0 and kappa1 copied from the state, every real finite,
 * |l0| = 1, period_nu and the state's a1 flags as the anchor derives them.
 * (Its internal values are not re-derived: recomputing from the stored unit
 * l0 is not bit-exact, and near a separatrix not even close; the CRC covers
 * them.) */
#define NA1 (18u + NJP)
static bool a1_plausible(const lvec_state *s)
{
    const lvec_a1 *a = &s->sol_a1;
    const lvec_real *x = &a->k0, *xj = a->jp.kc;
    const uint32_t f = (((a->flags & LVEC_A1_F_ROOTS4) != 0u) ? LVEC_FLAG_A1_ROOTS4 : 0u) |
                       (((a->flags & LVEC_A1_F_FIXED) != 0u) ? LVEC_FLAG_A1_EQUILIBRIUM : 0u) |
                       (((a->flags & LVEC_A1_F_NEAR_SEP) != 0u) ? LVEC_FLAG_A1_NEAR_SEP : 0u);
    bool ok = (a->magic == (LVEC_A1_MAGIC ^ LVEC_PRECISION_ID)) && (a->k0 == s->kappa0) &&
              (a->k1 == s->kappa1) && (a->period_nu == s->period_nu) &&
              ((s->flags & (LVEC_FLAG_A1_ROOTS4 | LVEC_FLAG_A1_EQUILIBRIUM |
                            LVEC_FLAG_A1_NEAR_SEP)) == f);
    uint32_t i;
    for (i = 0u; i < NA1; i++) { /* bound: NA1 = 18 + NJP */
        ok = ok && lvec_finite((i < 18u) ? x[i] : xj[i - 18u]);
    }
    return ok && (lvec_abs(a->l0[0] * a->l0[0] + a->l0[1] * a->l0[1] + a->l0[2] * a->l0[2] -
                           LVEC_R(1.0)) <= ANCHOR_TOL);
}

#define NRANGE 31u

/* Could an init or re-anchor of this build have written s? */
static bool ckpt_sane(const lvec_state *s)
{
    const lvec_real *r = &s->e; /* run 3: e .. sun_unit_tol */
    const lvec_real *r2 = &s->nu0; /* run 5: nu0, cA, cB, cC */
    const lvec_real BIG = LVEC_REAL_MAX;
    lvec_state k = *s;
    const uint8_t *kb = (const uint8_t *)&k, *sb = (const uint8_t *)s;
    lvec_real c0[3], x[3], res;
    uint32_t i, diff = 0u;
    bool ok = true;
    for (i = 0u; i < 28u; i++) { /* bound: 28 */
        ok = ok && lvec_finite(r[i]);
    }
    for (i = 0u; i < 10u; i++) { /* bound: 10 */
        ok = ok && lvec_finite(r2[i]);
    }
    if (!ok || s->regime > (uint32_t)LVEC_REGIME_SPHERE || (s->flags & ~0xFFu) != 0u ||
        (s->rate_hi | s->rate_lo) == 0u) {
        return false;
    }
    {
        /* every real within what lvec_cfg_check, init and the anchor produce */
        const ckpt_range rg[NRANGE] = {
            {s->e, LVEC_R(0.0), LVEC_R(1.0) - LVEC_R(0.5) * LVEC_EPS},
            {s->p, LVEC_DIST_MIN, LVEC_DIST_MAX},
            {s->inertia_B[0], LVEC_INERTIA_MIN, LVEC_INERTIA_MAX},
            {s->inertia_B[1], LVEC_INERTIA_MIN, LVEC_INERTIA_MAX},
            {s->inertia_B[2], LVEC_INERTIA_MIN, LVEC_INERTIA_MAX},
            {s->a0, -LVEC_TORQUE_MAX, LVEC_TORQUE_MAX},
            {s->a1, -LVEC_TORQUE_MAX, LVEC_TORQUE_MAX},
            {s->kscale, LVEC_REAL_MIN, LVEC_KSCALE_MAX},
            {s->L, LVEC_L_MIN, LVEC_R(2.0) * LVEC_LCOMP_MAX},
            {s->D, LVEC_REAL_MIN, BIG},
            {s->F, LVEC_R(-1.0), LVEC_R(1.0)},
            {s->G, LVEC_R(-0.5), LVEC_R(1.0)},
            {s->k2, LVEC_R(0.0), LVEC_R(1.0)},
            {s->t_nut, LVEC_R(0.0), BIG},
            {s->sun_nu_tol, LVEC_R(0.0), LVEC_PI},
            {s->sun_unit_tol, LVEC_R(0.0), LVEC_R(0.5) - LVEC_EPS},
            {s->nu0, -LVEC_PI, LVEC_PI},
            {s->sq1pe, LVEC_R(1.0), LVEC_R(1.5)},
            {s->sq1me, LVEC_R(0.0), LVEC_R(1.0)},
            {s->cA[0], -LVEC_UNIT_MAX, LVEC_UNIT_MAX},
            {s->cA[1], -LVEC_UNIT_MAX, LVEC_UNIT_MAX},
            {s->cA[2], -LVEC_UNIT_MAX, LVEC_UNIT_MAX},
            {s->cB[0], -LVEC_UNIT_MAX, LVEC_UNIT_MAX},
            {s->cB[1], -LVEC_UNIT_MAX, LVEC_UNIT_MAX},
            {s->cB[2], -LVEC_UNIT_MAX, LVEC_UNIT_MAX},
            {s->cC[0], -LVEC_UNIT_MAX, LVEC_UNIT_MAX},
            {s->cC[1], -LVEC_UNIT_MAX, LVEC_UNIT_MAX},
            {s->cC[2], -LVEC_UNIT_MAX, LVEC_UNIT_MAX},
            {s->sep, -BIG, BIG},
            {s->w_m1, -BIG, BIG},
            {s->spare, LVEC_R(0.0), LVEC_R(0.0)},
        };
        for (i = 0u; i < NRANGE; i++) { /* bound: NRANGE */
            ok = ok && (rg[i].v >= rg[i].lo) && (rg[i].v <= rg[i].hi);
        }
    }
    if (!ok || s->sq1pe != lvec_sqrt(LVEC_R(1.0) + s->e) ||
        s->sq1me != lvec_sqrt(LVEC_R(1.0) - s->e)) {
        return false;
    }
    /* kappa0, kappa1 and everything derived from them: exactly what
     * lvec_kappa_set gives (it changes nothing else, so the whole state must
     * compare equal, but for what the a1 anchor sets: period_nu, the a1 flags
     * and sol_a1, checked by a1_plausible). Without a1, sol_a1 is not read. */
    if (lvec_kappa_set(&k) != LVEC_OK) {
        return false;
    }
    if ((k.flags & LVEC_FLAG_A1) != 0u) {
        if (!a1_plausible(s)) {
            return false;
        }
        k.sol_a1 = s->sol_a1;
        k.period_nu = s->period_nu;
        k.flags = s->flags;
    } else {
        k.sol_a1 = s->sol_a1; /* unused without LVEC_FLAG_A1 (a re-anchor that
                                 makes kappa1 underflow leaves the old one) */
    }
    for (i = 0u; i < (uint32_t)sizeof k; i++) { /* bound: sizeof(lvec_state) */
        diff |= (uint32_t)kb[i] ^ (uint32_t)sb[i];
    }
    /* anchor: l(phi) = cA + cB cos + cC sin is unit for all phi and turns
     * about w_hat: |cA + cB| = 1, cA, cB, cC orthogonal, |cB| = |cC|,
     * cA parallel to w_hat; the residuals are summed */
    for (i = 0u; i < 3u; i++) { /* bound: 3 */
        c0[i] = s->cA[i] + s->cB[i];
    }
    x[0] = s->cA[1] * s->w_hat[2] - s->cA[2] * s->w_hat[1];
    x[1] = s->cA[2] * s->w_hat[0] - s->cA[0] * s->w_hat[2];
    x[2] = s->cA[0] * s->w_hat[1] - s->cA[1] * s->w_hat[0];
    res = lvec_abs(dot3(c0, c0) - LVEC_R(1.0)) + lvec_abs(dot3(s->cA, s->cB)) +
          lvec_abs(dot3(s->cA, s->cC)) + lvec_abs(dot3(s->cB, s->cC)) +
          lvec_abs(dot3(s->cB, s->cB) - dot3(s->cC, s->cC)) + lvec_abs(x[0]) + lvec_abs(x[1]) +
          lvec_abs(x[2]);
    return (diff == 0u) && (res <= ANCHOR_TOL);
}

lvec_status lvec_restore(lvec_state *st, const uint8_t *buf, size_t len)
{
    lvec_state s = {0};
    uint32_t n;
    if (st == NULL || buf == NULL) {
        return LVEC_E_NULL;
    }
    if (len < (size_t)16u || get_le(&buf[0], 4u) != CKPT_MAGIC) {
        return LVEC_E_CORRUPT;
    }
    n = get_le(&buf[8], 4u);
    if (n < 16u || n > CKPT_MAX || (size_t)n > len ||
        lvec_crc32(buf, n - 4u) != get_le(&buf[n - 4u], 4u)) {
        return LVEC_E_CORRUPT;
    }
    if (get_le(&buf[4], 2u) != LVEC_STATE_VERSION || get_le(&buf[6], 2u) != LVEC_PRECISION_ID) {
        return LVEC_E_STATE;
    }
    if (n != LVEC_CKPT_SIZE) {
        return LVEC_E_CORRUPT;
    }
    ckpt_copy(&buf[CKPT_HDR], (uint8_t *)&s, false);
    if (!ckpt_sane(&s)) {
        return LVEC_E_CORRUPT;
    }
    lvec_state_seal(&s);
    *st = s;
    return LVEC_OK;
}
