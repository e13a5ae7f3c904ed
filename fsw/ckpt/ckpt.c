/*
 * ckpt/ckpt.c - checkpoint and restore.
 *
 * A checkpoint holds the primary quantities only: the configuration, as the
 * caller gave it, and the anchor's epoch, direction of L, |L|, D and cos_lk,
 * and (LVEC_WITH_ATTITUDE) its attitude q_BO and that attitude's mean |L|
 * and D (state/layout.h). Restore decodes them and rebuilds the state through the
 * path of init and re-anchoring (state/build.c), with every check of that
 * path. So a restored state is by construction one the module could have
 * written, it predicts bit-identically to the state that was checkpointed,
 * and a checkpoint of an accepted init always restores. Nothing derived is
 * stored, so nothing derived can be forged.
 *
 * Layout (docs/interface.md, "Checkpoint layout"; generated from the tables):
 *   offset  size  field
 *   0       4     magic 0x4B43564C, bytes "LVCK"
 *   4       2     LVEC_CKPT_VERSION
 *   6       2     precision: 32 (float build) or 64 (double build)
 *   8       4     total length n in bytes, CRC included (LVEC_F32/F64_CKPT_SIZE)
 *   12      n-16  the configuration's integer fields, its real fields, the
 *                 anchor's integer field (t0) and its real fields, in table
 *                 order, each little-endian (reals as their IEEE-754 bits)
 *   n-4     4     CRC-32 (lvec_crc32) of bytes 0 .. n-5
 * Reals are assumed to have the byte order of the integers (true on every
 * target of this module).
 *
 * Restore refuses, the state untouched: fewer than 16 bytes, a wrong magic,
 * a length outside [16, LVEC_F64_CKPT_SIZE] or beyond len, a wrong CRC, another
 * length than this build's (LVEC_E_CORRUPT: also a checkpoint of a build with
 * another LVEC_WITH_ATTITUDE); another version or precision
 * with a valid CRC (LVEC_E_STATE); contents that the build refuses
 * (LVEC_E_CORRUPT).
 * The payload is written and read by the field tables (state/fields.c): the
 * same descriptors drive both directions. CRC: lvec_crc32 (fsw/lvec_common.c),
 * over at most LVEC_F64_CKPT_SIZE - 4 bytes.
 */

#define CKPT_MAGIC 0x4B43564Cu
#define CKPT_HDR 12u
#if LVEC_DOUBLE
#define CKPT_SIZE LVEC_F64_CKPT_SIZE
#else
#define CKPT_SIZE LVEC_F32_CKPT_SIZE
#endif
/* the larger checkpoint of the two builds: a longer length field is corrupt */
#define CKPT_MAX LVEC_F64_CKPT_SIZE

/* The payload's size from the tables, against the public size. */
#define LVEC_CK_BYTES(type, name, count, ...) +sizeof(type) * (size_t)(count)
LVEC_STATIC_ASSERT(ckpt_size, CKPT_SIZE == CKPT_HDR + 4u LVEC_CFG_INT_FIELDS(LVEC_CK_BYTES)
                                               LVEC_CFG_REAL_FIELDS(LVEC_CK_BYTES, lvec_real)
                                                   LVEC_PRIM_INT_FIELDS(LVEC_CK_BYTES)
                                                       LVEC_PRIM_REAL_FIELDS(LVEC_CK_BYTES, lvec_real));
LVEC_STATIC_ASSERT(ckpt_max, CKPT_SIZE <= CKPT_MAX);

static void lvec_put_le(uint8_t *b, uint32_t v, uint32_t n)
{
    uint32_t k;
    for (k = 0u; k < n; k++) { /* bound: n <= 4 */
        b[k] = (uint8_t)(v >> (8u * k));
    }
}

static uint32_t lvec_get_le(const uint8_t *b, uint32_t n)
{
    uint32_t v = 0u, k;
    for (k = 0u; k < n; k++) { /* bound: n <= 4 */
        v |= (uint32_t)b[k] << (8u * k);
    }
    return v;
}

lvec_status LVEC_API(checkpoint)(const lvec_state *st, uint8_t *buf, size_t len, size_t *used)
{
    const lvec_state_impl *s;
    lvec_status rc;
    if (st == NULL || buf == NULL || used == NULL) {
        return LVEC_E_NULL;
    }
    s = lvec_cimpl(st);
    rc = lvec_check_all(s);
    if (rc != LVEC_OK) {
        return rc;
    }
    if (len < (size_t)CKPT_SIZE) {
        return LVEC_E_RANGE;
    }
    lvec_put_le(&buf[0], CKPT_MAGIC, 4u);
    lvec_put_le(&buf[4], LVEC_CKPT_VERSION, 2u);
    lvec_put_le(&buf[6], LVEC_PRECISION_ID, 2u);
    lvec_put_le(&buf[8], CKPT_SIZE, 4u);
    (void)lvec_fields_put(&s->model.prim, lvec_prim_fields, LVEC_NFIELDS(lvec_prim_fields), buf,
                          lvec_fields_put(&s->model.cfg, lvec_cfg_fields, LVEC_NFIELDS(lvec_cfg_fields), buf,
                                          CKPT_HDR));
    lvec_put_le(&buf[CKPT_SIZE - 4u], lvec_crc32(buf, CKPT_SIZE - 4u), 4u);
    *used = (size_t)CKPT_SIZE;
    return LVEC_OK;
}

lvec_status LVEC_API(restore)(lvec_state *st, const uint8_t *buf, size_t len)
{
    lvec_cfg cfg;
    lvec_prim pr;
    uint32_t n;
    if (st == NULL || buf == NULL) {
        return LVEC_E_NULL;
    }
    if (len < (size_t)16u || lvec_get_le(&buf[0], 4u) != CKPT_MAGIC) {
        return LVEC_E_CORRUPT;
    }
    n = lvec_get_le(&buf[8], 4u);
    if (n < 16u || n > CKPT_MAX || (size_t)n > len ||
        lvec_crc32(buf, (size_t)n - 4u) != lvec_get_le(&buf[n - 4u], 4u)) {
        return LVEC_E_CORRUPT;
    }
    if (lvec_get_le(&buf[4], 2u) != LVEC_CKPT_VERSION ||
        lvec_get_le(&buf[6], 2u) != LVEC_PRECISION_ID) {
        return LVEC_E_STATE;
    }
    if (n != CKPT_SIZE) {
        return LVEC_E_CORRUPT;
    }
    (void)lvec_fields_get(&pr, lvec_prim_fields, LVEC_NFIELDS(lvec_prim_fields), buf,
                          lvec_fields_get(&cfg, lvec_cfg_fields, LVEC_NFIELDS(lvec_cfg_fields), buf,
                                          CKPT_HDR));
    return (lvec_rebuild(lvec_impl(st), &cfg, &pr) == LVEC_OK) ? LVEC_OK : LVEC_E_CORRUPT;
}
