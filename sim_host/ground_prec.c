/*
 * ground_prec.c - the ground library's calls of one precision (see ground.h);
 * compiled twice, -DLVEC_DOUBLE=0 and 1 (the short names of lvec_short.h).
 */
#include "ground.h"

#include "lvec_short.h"

#if LVEC_DOUBLE
#define GROUND_PREDICT lvec_ground_predict_f64
#define GROUND_RECORDS lvec_ground_records_f64
#define GROUND_P "f64_"
#define GROUND_REAL double
#else
#define GROUND_PREDICT lvec_ground_predict_f32
#define GROUND_RECORDS lvec_ground_records_f32
#define GROUND_P "f32_"
#define GROUND_REAL float
#endif

/* One row per field of a table; GROUND_REC names the struct being described,
 * GROUND_REAL is the real's own name (so the type column reads float or double). */
#define CFG_F(type, name, count, lo, hi, st, def, unit, doc)                                         \
    {#name, #type, offsetof(GROUND_REC, name), sizeof(type), (size_t)(count), unit, doc},
#define REC_F(type, name, count, unit, doc)                                                          \
    {#name, #type, offsetof(GROUND_REC, name), sizeof(type), (size_t)(count), unit, doc},
#define ALIGN_OF(T) offsetof(struct { char c_; T x_; }, x_)
#define NF(a) (sizeof(a) / sizeof((a)[0]))

#define GROUND_REC lvec_cfg
static const ground_field cfg_f[] = {LVEC_CFG_INT_FIELDS(CFG_F) LVEC_CFG_REAL_FIELDS(CFG_F, GROUND_REAL)};
#undef GROUND_REC
#define GROUND_REC lvec_out
static const ground_field out_f[] = {LVEC_OUT_FIELDS(REC_F, GROUND_REAL)};
#undef GROUND_REC
#define GROUND_REC lvec_angles
static const ground_field angles_f[] = {LVEC_ANGLES_FIELDS(REC_F, GROUND_REAL)};
#undef GROUND_REC
#define GROUND_REC lvec_sun_chk
static const ground_field sun_chk_f[] = {LVEC_SUNCHK_FIELDS(REC_F, GROUND_REAL)};
#undef GROUND_REC
#define GROUND_REC lvec_diagnostics
static const ground_field diag_f[] = {LVEC_DIAG_FIELDS(REC_F, GROUND_REAL)};
#undef GROUND_REC
/* a state is opaque storage: its size and alignment are what a caller needs */
static const ground_field state_f[] = {{"opaque", "uint64_t", offsetof(lvec_state, opaque), sizeof(uint64_t),
                                        LVEC_STATE_SIZE / 8u, "-", "opaque state (lvec.h)"}};

#define REC(name, T, f) {GROUND_P name, sizeof(T), ALIGN_OF(T), NF(f), f}
static const ground_record records[] = {
    REC("cfg", lvec_cfg, cfg_f),          REC("out", lvec_out, out_f),
    REC("angles", lvec_angles, angles_f), REC("sun_chk", lvec_sun_chk, sun_chk_f),
    REC("diagnostics", lvec_diagnostics, diag_f), REC("state", lvec_state, state_f),
};

const ground_record *GROUND_RECORDS(size_t *n)
{
    *n = NF(records);
    return records;
}

lvec_status GROUND_PREDICT(const lvec_state *st, const int64_t *t, size_t n, lvec_out *out, lvec_angles *ang,
                           size_t *failed)
{
    size_t i;
    for (i = 0; i < n; i++) {
        const lvec_status rc = lvec_predict_angles(st, t[i], &out[i], &ang[i]);
        if (rc != LVEC_OK) {
            *failed = i;
            return rc;
        }
    }
    return LVEC_OK;
}
