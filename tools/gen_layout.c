/*
 * gen_layout.c - the tables of docs/interface.md, printed from the field
 * tables themselves (fsw/lvec_fields.h, fsw/state/layout.h, fsw/est/layout.h), so the page
 * cannot drift from the code. Compiled once per precision (-DLVEC_DOUBLE);
 * tools/layout-doc.sh splices the output into docs/interface.md and
 * `make layout-check` (part of `make test`) fails when the page is stale.
 *
 *   gen_layout records   the public records (precision-free: "real" columns)
 *   gen_layout blocks    this precision's state blocks, checkpoint and estimator layouts
 */
#include <stdio.h>
#include <string.h>

#include "lvec_module.c"

static const char *status_of(int st)
{
    static const char *const names[] = {
#define NAME_ITEM(name, doc) #name,
        LVEC_STATUS_LIST(NAME_ITEM)
#undef NAME_ITEM
    };
    return names[st];
}

/* ---- public records ---------------------------------------------------- */
static const char *type_name(const char *t) { return (strcmp(t, "Real") == 0) ? "real" : t; }

/* A table cell: '|' escaped for Markdown. */
static const char *cell(const char *s)
{
    static char buf[4][512];
    static int k;
    char *o = buf[k = (k + 1) % 4];
    size_t n = 0;
    for (; *s != '\0' && n + 2 < sizeof buf[0]; s++) {
        if (*s == '|') {
            o[n++] = '\\';
        }
        o[n++] = *s;
    }
    o[n] = '\0';
    return o;
}

#define CFG_ROW(type, name, count, lo, hi, st, def, unit, doc)                                      \
    printf("| `%s` | %s%s | %s | %s | `%s` | %s | %s |\n", #name, type_name(#type),                 \
           (count) > 1 ? "[" #count "]" : "", unit,                                                \
           strcmp(#type, "Real") == 0 ? "[" #lo ", " #hi "]" : "see below", status_of(st), #def, cell(doc));
#define REC_ROW(type, name, count, unit, doc)                                                       \
    printf("| `%s` | %s%s | %s | %s |\n", #name, type_name(#type), (count) > 1 ? "[" #count "]" : "", \
           unit, cell(doc));
/* an integer field of the estimator's configuration shows its range too */
#define ESTCFG_ROW(type, name, count, lo, hi, st, def, unit, doc)                                   \
    printf("| `%s` | %s%s | %s | %s | `%s` | %s | %s |\n", #name, type_name(#type),                 \
           (count) > 1 ? "[" #count "]" : "", unit, "[" #lo ", " #hi "]", status_of(st), #def, cell(doc));
#define STATUS_ROW(name, doc) printf("| %d | `%s` | %s |\n", n++, #name, cell(doc));

static void records(void)
{
    int n = 0;
    printf("### Configuration: `lvec_f32_cfg`, `lvec_f64_cfg` (lvec_fields.h)\n\n");
    printf("Ranges are inclusive; `LVEC_BELOW(x)` is the largest real below x. A value outside "
           "its range is refused with the status of its row (`LVEC_E_NONFINITE` for NaN or "
           "Inf), by init and by restore alike; `lvec_*_cfg_defaults` sets the defaults.\n\n");
    printf("| field | type | unit | range | status | default | meaning |\n");
    printf("|---|---|---|---|---|---|---|\n");
    LVEC_CFG_INT_FIELDS(CFG_ROW)
    LVEC_CFG_REAL_FIELDS(CFG_ROW, Real)
    printf("\nThe integer fields are checked against each other: `period_ns` is 0 or in "
           "(1e6, 2^62] ns and within 1e-3 of the period of mu, p, e (`LVEC_E_PERIOD`); "
           "`t_peri` is any mission time. The moments must also satisfy the triangle "
           "inequality (`LVEC_E_TRIANGLE`), and `a1` must be 0 in a build with "
           "`LVEC_WITH_A1` 0 (`LVEC_E_UNSUPPORTED`).\n\n");
    printf("| domain constant | value |\n|---|---|\n");
#define DOM(name) printf("| `%s` | %.9g |\n", #name, (double)(name));
    DOM(LVEC_INERTIA_MIN) DOM(LVEC_INERTIA_MAX) DOM(LVEC_TORQUE_MAX) DOM(LVEC_DIST_MIN)
    DOM(LVEC_DIST_MAX) DOM(LVEC_MU_MIN) DOM(LVEC_MU_MAX) DOM(LVEC_OMEGA_MAX) DOM(LVEC_LCOMP_MAX)
    DOM(LVEC_L_MIN) DOM(LVEC_UNIT_MAX) DOM(LVEC_PI_RAD)
#undef DOM
    printf("\n### One prediction: `lvec_f32_out`, `lvec_f64_out`\n\n");
    printf("| field | type | unit | meaning |\n|---|---|---|---|\n");
    LVEC_OUT_FIELDS(REC_ROW, Real)
    printf("\n### The angles: `lvec_f32_angles`, `lvec_f64_angles` (`lvec_*_predict_angles`)\n\n");
    printf("| field | type | unit | meaning |\n|---|---|---|---|\n");
    LVEC_ANGLES_FIELDS(REC_ROW, Real)
    printf("\n### Sun-vector check: `lvec_f32_sun_chk`, `lvec_f64_sun_chk`\n\n");
    printf("| field | type | unit | meaning |\n|---|---|---|---|\n");
    LVEC_SUNCHK_FIELDS(REC_ROW, Real)
    printf("\n### Telemetry: `lvec_f32_diagnostics`, `lvec_f64_diagnostics` (`lvec_*_diag`)\n\n");
    printf("| field | type | unit | meaning |\n|---|---|---|---|\n");
    LVEC_DIAG_FIELDS(REC_ROW, Real)
    printf("\n### Derivatives: `lvec_f32_jac`, `lvec_f64_jac` (`lvec_*_predict_jac`)\n\n");
    printf("| field | type | unit | meaning |\n|---|---|---|---|\n");
    LVEC_JAC_FIELDS(REC_ROW, Real)
    printf("\n### Estimator configuration: `lvec_f32_est_cfg`, `lvec_f64_est_cfg` (`lvec_*_est_init`)\n\n");
    printf("Checked by `lvec_*_est_init` like the configuration (`LVEC_E_NONFINITE` for NaN or Inf); "
           "`lvec_*_est_cfg_defaults` sets the defaults.\n\n");
    printf("| field | type | unit | range | status | default | meaning |\n");
    printf("|---|---|---|---|---|---|---|\n");
    LVEC_EST_CFG_INT_FIELDS(ESTCFG_ROW)
    LVEC_EST_CFG_REAL_FIELDS(ESTCFG_ROW, Real)
    printf("\n| domain constant | value |\n|---|---|\n");
#define DOM(name) printf("| `%s` | %.9g |\n", #name, (double)(name));
    DOM(LVEC_EST_SIGMA_MIN) DOM(LVEC_EST_SIGMA_MAX) DOM(LVEC_EST_UNIT_TOL) DOM(LVEC_EST_GATE_MAX)
#undef DOM
    printf("\n### The estimate: `lvec_f32_est_out`, `lvec_f64_est_out` (`lvec_*_est_get`)\n\n");
    printf("| field | type | unit | meaning |\n|---|---|---|---|\n");
    LVEC_EST_OUT_FIELDS(REC_ROW, Real)
    printf("\n### Status codes (`lvec_status`)\n\n| value | name | meaning |\n|---|---|---|\n");
    LVEC_STATUS_LIST(STATUS_ROW)
    printf("\n");
}

/* ---- this precision's state and checkpoint ------------------------------ */
#define BLK_ROW(blk, type, name, count, unit, doc)                                                   \
    printf("| %s | `%s` | %zu | %zu | %s | %s |\n", blk, #name, offsetof(BLKTYPE, name),         \
           sizeof(((BLKTYPE *)0)->name), unit, cell(doc));
#define CORE_ROW(type, name, count, unit, doc) BLK_ROW("core", type, name, count, unit, doc)
#define A1_ROW(type, name, count, unit, doc) BLK_ROW("a1", type, name, count, unit, doc)
#define DER_ROW(type, name, count, unit, doc) BLK_ROW("model", type, name, count, unit, doc)
#define EST_ROW(type, name, count, unit, doc) BLK_ROW("est", type, name, count, unit, doc)

static void blocks(void)
{
    const char *p = LVEC_DOUBLE ? "double" : "float";
    const int R = (int)sizeof(lvec_real);
    size_t i;
    uint32_t o = 12u;
    printf("### State blocks, %s build (`LVEC_F%d_STATE_SIZE` = %zu B with a1, state/layout.h)\n\n", p,
           8 * R, sizeof(lvec_state_impl));
    printf("Offsets are within each block. core: %zu B at %zu; ", sizeof(lvec_core),
           offsetof(lvec_state_impl, core));
#if LVEC_WITH_A1
    printf("a1: %zu B at %zu; ", sizeof(lvec_a1blk), offsetof(lvec_state_impl, a1));
#endif
    printf("model: %zu B at %zu.\n\n", sizeof(lvec_model), offsetof(lvec_state_impl, model));
    printf("| block | field | offset | bytes | unit | meaning |\n|---|---|---|---|---|---|\n");
#define BLKTYPE lvec_core
    LVEC_CORE_FIELDS(CORE_ROW, lvec_real)
#undef BLKTYPE
#if LVEC_WITH_A1
#define BLKTYPE lvec_a1blk
    LVEC_A1_FIELDS(A1_ROW, lvec_real)
#undef BLKTYPE
#endif
    printf("| model | `id`, `check` | 0 | 8 | - | LVEC_BLOCK_ID('M'), integrity sum |\n");
    printf("| model | `prim` | %zu | %zu | - | the anchor's primary quantities (checkpoint) |\n",
           offsetof(lvec_model, prim), sizeof(lvec_prim));
    printf("| model | `cfg` | %zu | %zu | - | the configuration (lvec_%s_cfg), padding zero |\n",
           offsetof(lvec_model, cfg), sizeof(lvec_cfg), LVEC_DOUBLE ? "f64" : "f32");
#define BLKTYPE lvec_model
    LVEC_MODEL_DERIVED_FIELDS(DER_ROW, lvec_real)
#undef BLKTYPE
    printf("\n### Checkpoint, %s build (`LVEC_F%d_CKPT_SIZE` = %u B, ckpt/ckpt.c)\n\n", p, 8 * R,
           (unsigned)(LVEC_DOUBLE ? LVEC_F64_CKPT_SIZE : LVEC_F32_CKPT_SIZE));
    printf("| offset | bytes | field |\n|---|---|---|\n");
    printf("| 0 | 4 | magic 0x4B43564C (bytes `L V C K`) |\n| 4 | 2 | checkpoint version (%u, `LVEC_CKPT_VERSION`) |\n"
           "| 6 | 2 | precision (%u) |\n| 8 | 4 | total length n, CRC included |\n",
           (unsigned)LVEC_CKPT_VERSION, (unsigned)LVEC_PRECISION_ID);
    {
#define CK_NAME(type, name, count, ...) #name,
        static const char *const cfg_names[] = {LVEC_CFG_INT_FIELDS(CK_NAME) LVEC_CFG_REAL_FIELDS(CK_NAME, Real)};
        static const char *const prim_names[] = {LVEC_PRIM_INT_FIELDS(CK_NAME) LVEC_PRIM_REAL_FIELDS(CK_NAME, Real)};
#undef CK_NAME
        for (i = 0u; i < LVEC_NFIELDS(lvec_cfg_fields); i++) {
            const uint32_t b = (uint32_t)lvec_cfg_fields[i].size * lvec_cfg_fields[i].count;
            printf("| %u | %u | cfg.`%s` |\n", (unsigned)o, (unsigned)b, cfg_names[i]);
            o += b;
        }
        for (i = 0u; i < LVEC_NFIELDS(lvec_prim_fields); i++) {
            const uint32_t b = (uint32_t)lvec_prim_fields[i].size * lvec_prim_fields[i].count;
            printf("| %u | %u | anchor `%s` |\n", (unsigned)o, (unsigned)b, prim_names[i]);
            o += b;
        }
    }
    printf("| %u | 4 | CRC-32 (`lvec_crc32`) of bytes 0 .. %u |\n\n", (unsigned)o, (unsigned)o - 1u);
    printf("### Estimator, %s build (`LVEC_F%d_EST_SIZE` = %zu B, est/layout.h)\n\n", p, 8 * R,
           sizeof(lvec_est_impl));
    printf("One block: identity `LVEC_BLOCK_ID('E')` and the integrity sum over every other word, like a "
           "state block; the same size with and without a1.\n\n");
    printf("| block | field | offset | bytes | unit | meaning |\n|---|---|---|---|---|---|\n");
#define BLKTYPE lvec_est_impl
    LVEC_EST_LAYOUT_FIELDS(EST_ROW, lvec_real)
#undef BLKTYPE
    printf("\n");
}

int main(int argc, char **argv)
{
    if (argc == 2 && strcmp(argv[1], "records") == 0) {
        records();
        return 0;
    }
    if (argc == 2 && strcmp(argv[1], "blocks") == 0) {
        blocks();
        return 0;
    }
    fprintf(stderr, "usage: gen_layout records|blocks\n");
    return 2;
}
