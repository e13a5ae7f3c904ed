/*
 * ground.c - the ground library's calls for a ctypes caller (see ground.h):
 * the public records' layout from the field tables, status texts, the
 * scenario grid, and the models of lvec-sim into row arrays.
 */
#include "ground.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "avg_ode.h"
#include "avg_run.h"
#include "full_run.h"

int lvec_ground_abi(void) { return LVEC_GROUND_ABI; }

/* ---- records: those of each precision (ground_prec.c), f32 first ---------- */

static const ground_record *rec_at(size_t r)
{
    size_t n32, n64;
    const ground_record *a = lvec_ground_records_f32(&n32), *b = lvec_ground_records_f64(&n64);
    return (r < n32) ? &a[r] : (r < n32 + n64) ? &b[r - n32] : NULL;
}

size_t lvec_ground_nrecords(void)
{
    size_t n32, n64;
    (void)lvec_ground_records_f32(&n32);
    (void)lvec_ground_records_f64(&n64);
    return n32 + n64;
}

int lvec_ground_record(size_t r, const char **name, size_t *size, size_t *align, size_t *nfields)
{
    const ground_record *g = rec_at(r);
    if (g == NULL) {
        return 0;
    }
    *name = g->name;
    *size = g->size;
    *align = g->align;
    *nfields = g->nfields;
    return 1;
}

int lvec_ground_field(size_t r, size_t f, const char **name, const char **type, size_t *offset,
                      size_t *elem_size, size_t *count, const char **unit, const char **doc)
{
    const ground_record *g = rec_at(r);
    const ground_field *d;
    if (g == NULL || f >= g->nfields) {
        return 0;
    }
    d = &g->fields[f];
    *name = d->name;
    *type = d->type;
    *offset = d->offset;
    *elem_size = d->elem_size;
    *count = d->count;
    *unit = d->unit;
    *doc = d->doc;
    return 1;
}

#define STATUS_DOC(name, doc) doc,
static const char *const status_docs[] = {LVEC_STATUS_LIST(STATUS_DOC)};

int lvec_ground_status_count(void) { return (int)LVEC_STATUS_COUNT; }

const char *lvec_ground_status_doc(int s)
{
    return (s >= 0 && s < (int)LVEC_STATUS_COUNT) ? status_docs[s] : "unknown status";
}

/* ---- scenarios -------------------------------------------------------------- */

size_t lvec_ground_scenario_size(void) { return sizeof(scenario_t); }

long lvec_ground_grid(const scenario_t *sc, double *t_s, int64_t *t_ms, long cap)
{
    long n = scenario_rows(sc), k;
    for (k = 0; k < n && k < cap; k++) {
        const double t = sc->t_start + (double)k * sc->dt; /* as avg_run.c, full_run.c */
        t_s[k] = t;
        t_ms[k] = (int64_t)avg_time_ms(t);
    }
    return n;
}

/* ---- the models -------------------------------------------------------------- */

const char *lvec_ground_avg_header(void) { return AVG_HEADER; }
const char *lvec_ground_l_header(void) { return GROUND_L_HEADER; }

typedef struct {
    double *rows;
    long cap, n, ncol;
} rows_ctx;

static int keep_avg(const avg_row_t *r, void *vctx)
{
    rows_ctx *c = vctx;
    double *o;
    if (c->n >= c->cap) {
        return 1;
    }
    o = &c->rows[c->n++ * c->ncol];
    o[0] = r->t;
    o[1] = r->nu;
    o[2] = r->l_O[0];
    o[3] = r->l_O[1];
    o[4] = r->l_O[2];
    o[5] = r->rho;
    o[6] = r->sigma;
    o[7] = r->chi;
    o[8] = r->eps_L;
    o[9] = r->R;
    o[10] = (double)r->rev;
    o[11] = (double)r->validity;
    o[12] = r->err_bound;
    return 0;
}

int lvec_ground_averaged(const scenario_t *sc, int dbl, long cap, double *rows, double *info, char *err,
                         size_t len)
{
    rows_ctx c = {rows, cap, 0, AVG_NCOL + 1};
    avg_info_t in;
    int rc;
    if (cap < scenario_rows(sc)) {
        snprintf(err, len, "output: %ld rows do not fit in %ld", scenario_rows(sc), cap);
        return 5;
    }
    rc = (dbl ? avg_run_f64 : avg_run_f32)(sc, keep_avg, &c, &in, err, len);
    if (rc == 0 && info != NULL) {
        info[0] = in.F;
        info[1] = in.G;
        info[2] = in.kappa0;
        info[3] = in.k2;
        info[4] = in.sep;
        info[5] = in.t_nut;
        info[6] = (double)in.regime;
        info[7] = (double)in.flags;
    }
    return rc;
}

static int keep_l(double t, double nu, const double l_O[3], void *vctx)
{
    rows_ctx *c = vctx;
    double *o;
    if (c->n >= c->cap) {
        return 1;
    }
    o = &c->rows[c->n++ * 5];
    o[0] = t;
    o[1] = nu;
    o[2] = l_O[0];
    o[3] = l_O[1];
    o[4] = l_O[2];
    return 0;
}

long lvec_ground_full_rows(const scenario_t *sc, double window_days, char *err, size_t len)
{
    scenario_t s = *sc;
    return (full_run_span(&s, window_days, err, len) != 0) ? -1 : full_run_rows(&s);
}

/* 4 from a run means keep_l stopped it: more rows than cap. */
static int rows_rc(int rc, const rows_ctx *c, char *err, size_t len)
{
    if (rc == 4) {
        snprintf(err, len, "output: more than %ld rows", c->cap);
        return 5;
    }
    return rc;
}

int lvec_ground_full(const scenario_t *sc, double rtol, double window_days, long cap, double *rows, long *n,
                     char *err, size_t len)
{
    scenario_t s = *sc;
    rows_ctx c = {rows, cap, 0, 5};
    int rc = full_run_span(&s, window_days, err, len);
    if (rc == 0) {
        rc = rows_rc(full_run_stoppable(&s, rtol, keep_l, &c, err, len), &c, err, len);
    }
    *n = c.n;
    return rc;
}

int lvec_ground_avgode(const scenario_t *sc, double rtol, long cap, double *rows, long *n, double *kappa,
                       char *err, size_t len)
{
    rows_ctx c = {rows, cap, 0, 5};
    int rc = rows_rc(avgode_run_stoppable(sc, rtol, NULL, keep_l, &c, kappa, err, len), &c, err, len);
    *n = c.n;
    return rc;
}
