/*
 * ground.h - the calls of the ground library (build/host/liblvec_ground.so)
 * that exist for a ctypes caller, the Python package sim_host/python/lvec.
 *
 * The library holds both precisions of the flight module (fsw/lvec_f32.c,
 * fsw/lvec_f64.c, fsw/lvec_common.c: every lvec_f32_* / lvec_f64_* call of
 * lvec.h), the host references of sim_host/ (scenario_load_prec,
 * scenario_key_at, scenario_rows, avg_cfg_f32/_f64, avg_time_ms,
 * full_eps_torque, ...) and the calls below. Nothing here is hand-copied to
 * Python: the layout of every public record comes from the field tables of
 * fsw/lvec_fields.h through lvec_ground_record_* / lvec_ground_field, and the
 * package builds its ctypes structures from them at load time (and checks
 * them against sizeof and offsetof as compiled here); scenario values are read
 * through the parser's own key table (scenario_key_at).
 *
 * Row layouts: lvec_ground_averaged writes the columns of AVG_HEADER (the CSV
 * of lvec-sim --model averaged, in its order: t,nu,lx,ly,lz,rho,sigma,chi,
 * eps_L,R,rev); lvec_ground_full and lvec_ground_avgode write t,nu,lx,ly,lz
 * (GROUND_L_HEADER). All doubles, row by row.
 */
#ifndef LVEC_GROUND_H
#define LVEC_GROUND_H

#include <stddef.h>
#include <stdint.h>

#include "lvec.h"
#include "scenario.h"

/** Version of this interface; the package refuses a library of another. */
#define LVEC_GROUND_ABI 1
int lvec_ground_abi(void);

/* ---- the public records, from the field tables -------------------------- */

/** Number of records: cfg, out, angles, sun_chk, diagnostics and state, each
 *  in f32 and f64 (the state as one opaque uint64_t array). */
size_t lvec_ground_nrecords(void);
/** Record r: its name ("f32_cfg", "f64_out", ..., "f64_state"), sizeof,
 *  alignment and number of fields. 1, or 0 for r out of range. */
int lvec_ground_record(size_t r, const char **name, size_t *size, size_t *align, size_t *nfields);
/** Field f of record r, in declaration order: name, C type as the table writes
 *  it (float, double, int64_t, uint64_t, int32_t, uint32_t, bool), offsetof,
 *  sizeof one element, element count, unit and meaning. 1, or 0 out of range. */
int lvec_ground_field(size_t r, size_t f, const char **name, const char **type, size_t *offset,
                      size_t *elem_size, size_t *count, const char **unit, const char **doc);

/** LVEC_STATUS_COUNT, and the meaning of status s (lvec_fields.h); lvec_status_name names it. */
int lvec_ground_status_count(void);
const char *lvec_ground_status_doc(int s);

/* ---- scenarios ------------------------------------------------------------ */

/** sizeof(scenario_t): the storage scenario_load_prec fills. */
size_t lvec_ground_scenario_size(void);
/** The grid of a scenario: t_s[k] = t_start + k dt [s] and t_ms[k] its mission
 *  time in ms (avg_time_ms), as lvec-sim computes them, k < min(rows, cap).
 *  Returns the number of rows (scenario_rows). */
long lvec_ground_grid(const scenario_t *sc, double *t_s, int64_t *t_ms, long cap);

/* ---- the models of lvec-sim, into row arrays -------------------------------- */

/** The columns of lvec_ground_averaged (AVG_HEADER) and of the two others. */
const char *lvec_ground_avg_header(void);
#define GROUND_L_HEADER "t,nu,lx,ly,lz"
const char *lvec_ground_l_header(void);

/** lvec-sim --model averaged: the flight module of the precision (dbl 0:
 *  float, 1: double) over the grid, cap >= scenario_rows rows of AVG_NCOL + 1
 *  doubles; info[8] = F, G, kappa0, k2, sep, t_nut, regime, flags (may be
 *  NULL). 0; or 2 with "key: reason" in err. */
int lvec_ground_averaged(const scenario_t *sc, int dbl, long cap, double *rows, double *info, char *err,
                         size_t len);

/** Rows of the full model for the first window_days of sc (0: all), after
 *  the step limit (full_run_span); -1 with err set if the span is refused. */
long lvec_ground_full_rows(const scenario_t *sc, double window_days, char *err, size_t len);
/** lvec-sim --model full (rtol, --window): *n rows of t,nu,lx,ly,lz. 0; 2
 *  (bad scenario or span), 3 (integration failed) or 5 (cap too small) with err. */
int lvec_ground_full(const scenario_t *sc, double rtol, double window_days, long cap, double *rows, long *n,
                     char *err, size_t len);
/** lvec-sim --model avgode at rtol: rows of t,nu,lx,ly,lz; kappa[4] = F, G,
 *  kappa0, kappa1 (may be NULL). Return codes as lvec_ground_full. */
int lvec_ground_avgode(const scenario_t *sc, double rtol, long cap, double *rows, long *n, double *kappa,
                       char *err, size_t len);

/* ---- predictions with the angles, many times (ground_prec.c) ----------------- */

/** lvec_*_predict_angles at t[0..n-1] into out[i], ang[i]. LVEC_OK, or the
 *  first refusal's status with its index in *failed (the later rows unset). */
lvec_status lvec_ground_predict_f32(const lvec_f32_state *st, const int64_t *t, size_t n, lvec_f32_out *out,
                                    lvec_f32_angles *ang, size_t *failed);
lvec_status lvec_ground_predict_f64(const lvec_f64_state *st, const int64_t *t, size_t n, lvec_f64_out *out,
                                    lvec_f64_angles *ang, size_t *failed);

/* ---- inside the library: the record tables of one precision (ground_prec.c) ---- */

typedef struct {
    const char *name, *type;
    size_t offset, elem_size, count;
    const char *unit, *doc;
} ground_field;

typedef struct {
    const char *name;
    size_t size, align, nfields;
    const ground_field *fields;
} ground_record;

/** The records of the precision (cfg, out, angles, sun_chk, diagnostics, state), *n of them. */
const ground_record *lvec_ground_records_f32(size_t *n);
const ground_record *lvec_ground_records_f64(size_t *n);

#endif
