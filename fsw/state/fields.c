/*
 * state/fields.c - the field tables as data: one descriptor per field of the
 * configuration (lvec_fields.h) and of the anchor's primary quantities
 * (state/layout.h), generated from the tables, and the two walks over them
 * that the module needs: the range check (init, re-anchor and restore run
 * the same one) and the little-endian codec of the checkpoint. A field added
 * to a table is checked and serialised without another edit.
 *
 * A descriptor gives the field's offset in its record, its element size and
 * count, whether it is a real with a range, that range and the status that
 * refuses it. The walks reach a field through its offset
 * (docs/misra-deviations.md, rule 11.3/11.5: the offset and the type both
 * come from the same table row, so the access has the field's own type).
 * Loop bounds: the table's rows (15 for the configuration, 7 for the
 * anchor), elements per field <= 3, bytes per element <= 8.
 */

typedef struct {
    uint16_t off;    /* offsetof(record, field) */
    uint8_t size;    /* bytes per element: 4 or 8 */
    uint8_t count;   /* elements */
    uint8_t real;    /* 1: an lvec_real with the range below; 0: an integer */
    uint8_t status;  /* lvec_status that refuses a value outside [lo, hi] */
    lvec_real lo, hi; /* inclusive range of every element (reals) */
} lvec_field;

#define LVEC_INT_ROW(rec, type, name, count, lo, hi, st)                                           \
    {(uint16_t)offsetof(rec, name), (uint8_t)sizeof(type), (uint8_t)(count), 0u, (uint8_t)(st),      \
     LVEC_R(0.0), LVEC_R(0.0)},
#define LVEC_REAL_ROW(rec, type, name, count, lo, hi, st)                                          \
    {(uint16_t)offsetof(rec, name), (uint8_t)sizeof(type), (uint8_t)(count), 1u, (uint8_t)(st),      \
     LVEC_DOM(lo), LVEC_DOM(hi)},
#define LVEC_CFG_INT_ROW(type, name, count, lo, hi, st, ...) LVEC_INT_ROW(lvec_cfg, type, name, count, lo, hi, st)
#define LVEC_CFG_REAL_ROW(type, name, count, lo, hi, st, ...) LVEC_REAL_ROW(lvec_cfg, type, name, count, lo, hi, st)
#define LVEC_PRIM_INT_ROW(type, name, count, lo, hi, st, ...) LVEC_INT_ROW(lvec_prim, type, name, count, lo, hi, st)
#define LVEC_PRIM_REAL_ROW(type, name, count, lo, hi, st, ...) LVEC_REAL_ROW(lvec_prim, type, name, count, lo, hi, st)

/* The configuration and the anchor, in checkpoint order: integers, then reals. */
static const lvec_field lvec_cfg_fields[] = {
    LVEC_CFG_INT_FIELDS(LVEC_CFG_INT_ROW) LVEC_CFG_REAL_FIELDS(LVEC_CFG_REAL_ROW, lvec_real)};
static const lvec_field lvec_prim_fields[] = {
    LVEC_PRIM_INT_FIELDS(LVEC_PRIM_INT_ROW) LVEC_PRIM_REAL_FIELDS(LVEC_PRIM_REAL_ROW, lvec_real)};
#define LVEC_NFIELDS(t) (sizeof(t) / sizeof((t)[0]))

/* The reals of a field. */
static const lvec_real *lvec_field_reals(const void *rec, const lvec_field *f)
{
    return (const lvec_real *)(const void *)&((const uint8_t *)rec)[f->off];
}

/* Every real of the record, in table order: the first that is not finite
 * gives LVEC_E_NONFINITE, the first out of its range its field's status.
 * (Finiteness from the bits comes before any comparison: no input raises a
 * floating-point exception.) */
static lvec_status lvec_fields_check(const void *rec, const lvec_field *t, size_t n)
{
    size_t i;
    uint32_t j;
    for (i = 0u; i < n; i++) { /* bound: n <= 15 (the configuration's fields) */
        const lvec_real *v = lvec_field_reals(rec, &t[i]);
        for (j = 0u; j < ((t[i].real != 0u) ? (uint32_t)t[i].count : 0u); j++) { /* bound: 3 */
            if (!lvec_finite(v[j])) {
                return LVEC_E_NONFINITE;
            }
            if (!(v[j] >= t[i].lo) || !(v[j] <= t[i].hi)) {
                return (lvec_status)t[i].status;
            }
        }
    }
    return LVEC_OK;
}

/* Index in memory of byte k (little-endian order) of an element of size
 * bytes: the reals' and integers' byte order is the host's. */
static uint32_t lvec_le_byte(uint32_t k, uint32_t size)
{
    const uint32_t one = 1u;
    const bool le = *(const uint8_t *)&one == 1u;
    return le ? k : (size - 1u - k); /* LCOV_EXCL_BR_LINE: big-endian hosts only */
}

/* The record's fields into buf from offset o, little-endian; the offset after them. */
static uint32_t lvec_fields_put(const void *rec, const lvec_field *t, size_t n, uint8_t *buf,
                                uint32_t o)
{
    const uint8_t *m = (const uint8_t *)rec;
    size_t i;
    uint32_t j;
    for (i = 0u; i < n; i++) { /* bound: n <= 15 (the configuration's fields) */
        const uint32_t bytes = (uint32_t)t[i].size * (uint32_t)t[i].count;
        for (j = 0u; j < bytes; j++) { /* bound: 3 x 8 */
            buf[o + j] = m[(uint32_t)t[i].off + (j - j % t[i].size) + lvec_le_byte(j % t[i].size, t[i].size)];
        }
        o += bytes;
    }
    return o;
}

/* The reverse: the record's fields from buf at offset o; the offset after them. */
static uint32_t lvec_fields_get(void *rec, const lvec_field *t, size_t n, const uint8_t *buf,
                                uint32_t o)
{
    uint8_t *m = (uint8_t *)rec;
    size_t i;
    uint32_t j;
    for (i = 0u; i < n; i++) { /* bound: n <= 15 (the configuration's fields) */
        const uint32_t bytes = (uint32_t)t[i].size * (uint32_t)t[i].count;
        for (j = 0u; j < bytes; j++) { /* bound: 3 x 8 */
            m[(uint32_t)t[i].off + (j - j % t[i].size) + lvec_le_byte(j % t[i].size, t[i].size)] = buf[o + j];
        }
        o += bytes;
    }
    return o;
}
