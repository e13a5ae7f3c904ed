/*
 * validity.c - lvec-validity: when the averaged theory fails (docs/validity.md).
 *   lvec-validity --study [--md FILE] [--fig DIR] [--cal N] [--cal-seed S] [--hold N] [--hold-seed S]
 *       the families (one cause each, fitted laws), the calibration Monte Carlo
 *       and the held-out one (coverage, sharpness, recall, false alarms), the
 *       figures docs/fig/validity_*.svg; exit 1 if a bar is missed
 *   lvec-validity --mc N [--seed S] [--dist calib|holdout]
 *       one Monte Carlo set, its table to stdout; exit 1 if a bar is missed
 *   research modes: validity_lab.c
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "montecarlo.h"
#include "svg.h"
#include "validity_fam.h"
#include "validity_lab.h"
#include "validity_ref.h"

/* the calibration set (the constants of validity_ref.c were tuned on its first 800
 * samples) and the held-out set (another distribution, another seed, not tuned on) */
#define CAL_SEED 2ull
#define CAL_N 2000L
#define HOLD_SEED 9001ull
#define HOLD_N 1000L
/* the earlier held-out sets: each had one miss that changed S (docs/validity.md, section 5),
 * so they are shown again after the changes, no longer as held out */
#define NREC 2
static const unsigned long long rec_seeds[NREC] = {777ull, 4242ull};
static const long rec_miss[NREC] = {879L, 75L}; /* their misses, re-run by the study */
#define RECHECK_N 1000L

static const char *bench_log = NULL; /* --bench-log: accepted and ignored (the cost is in docs/footprint.md) */

/* ---- the calibration / held-out report ----------------------------------- */

static const char *dist_name(int d)
{
    return d == MC_DIST_HOLDOUT ? "holdout" : (d == MC_DIST_LEGACY ? "legacy" : "calib");
}

/* LVEC_VAL_R_* bits 0..8 (bit 7 is the reference's VR_R_INPUT, never set by the flight module) */
static const char *reason_name[MC_NREASON] = {"TORQUE", "ORBIT", "NUTATION", "SLOWNUT", "RESONANCE", "SEPARATRIX", "SECULAR", "INPUT", "DOMAIN"};

/* subgroup selectors */
static int sel_f0(const mc_vsample *v) { return v->F == 0.0; }
static int sel_f1(const mc_vsample *v) { return v->F != 0.0; }
static int sel_tri(const mc_vsample *v) { return v->di.shape == 0; }
static int sel_naxi(const mc_vsample *v) { return v->di.shape == 1; }
static int sel_axi(const mc_vsample *v) { return v->di.shape == 2; }
static int sel_spu(const mc_vsample *v) { return v->di.spin == 0; }
static int sel_sps(const mc_vsample *v) { return v->di.spin == 1; }
static int sel_spp(const mc_vsample *v) { return v->di.spin == 2; }
static int sel_t0(const mc_vsample *v) { return v->di.torque == 0; }
static int sel_t1(const mc_vsample *v) { return v->di.torque == 1; }
static int sel_t2(const mc_vsample *v) { return v->di.torque == 2; }
static int sel_e1(const mc_vsample *v) { return v->e < 0.1; }
static int sel_e2(const mc_vsample *v) { return v->e >= 0.1 && v->e < 0.5; }
static int sel_e3(const mc_vsample *v) { return v->e >= 0.5; }

static double qsorted(double *v, long n, double q)
{
    long k;
    if (n <= 0) return (double)NAN;
    k = (long)ceil(q * (double)n) - 1;
    return v[k < 0 ? 0 : (k >= n ? n - 1 : k)];
}

static int cmpd(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* quantiles of f over the samples with sel, as "p5 / median / p95 / max" */
static void spread(FILE *o, const mc_vsample *s, long n, int (*sel)(const mc_vsample *), double (*f)(const mc_vsample *))
{
    double *v = malloc((size_t)(n > 0 ? n : 1) * sizeof *v);
    long i, m = 0;
    if (v == NULL) return;
    for (i = 0; i < n; i++)
        if (s[i].ok && (sel == NULL || sel(&s[i]))) v[m++] = f(&s[i]);
    qsort(v, (size_t)m, sizeof *v, cmpd);
    if (m == 0) fprintf(o, "- | - | - | -");
    else fprintf(o, "%.3g | %.3g | %.3g | %.3g", qsorted(v, m, 0.05), qsorted(v, m, 0.5), qsorted(v, m, 0.95), v[m - 1]);
    free(v);
}

/* the Monte Carlo checks the flight module's class and bound (mc_vsample.cls, .reasons, the
 * err_bound of each prediction); vo is the reference's, for the diagnostics of a miss */
static int is_valid(const mc_vsample *v) { return v->cls == LVEC_VALID; }
static int is_deg(const mc_vsample *v) { return v->cls == LVEC_DEGRADED; }
static int is_inv(const mc_vsample *v) { return v->cls == LVEC_INVALID; }
static double f_ratio(const mc_vsample *v) { return v->worst; }
static double f_erreps(const mc_vsample *v) { return v->err_max / v->eps; }
static double f_err(const mc_vsample *v) { return v->err_max; }

static void row_stats(FILE *o, const char *name, const mc_vsample *s, long n, int (*sel)(const mc_vsample *))
{
    mc_vstats st;
    mc_vstats_of(s, n, sel, &st);
    fprintf(o, "| %s | %ld | %ld / %ld / %ld | %.1f %% | %.2f | %ld / %ld | %ld / %ld |\n", name, st.n, st.ncls[0], st.ncls[1],
            st.ncls[2], 100.0 * st.coverage, st.sharp_med, st.big_flagged, st.big, st.false_alarm, st.flagged);
}

/* The report of one Monte Carlo set; returns 1 if a bar is missed. */
static int mc_report(FILE *o, const char *title, int dist, unsigned long long seed, long n, const mc_vsample *s, double wall,
                     double cpu)
{
    mc_vstats st;
    int j, miss;
    mc_vstats_of(s, n, NULL, &st);
    miss = !(st.coverage >= 0.95) || !(st.sharp_med <= 10.0) || st.big_flagged != st.big;
    fprintf(o, "### %s: distribution `%s`, seed %llu, %ld samples\n\n", title, dist_name(dist), seed, n);
    fprintf(o, "| figure | value | bar |\n|---|---|---|\n");
    fprintf(o, "| samples run / failed | %ld / %ld | |\n", st.n, st.failed);
    fprintf(o, "| VALID / DEGRADED / INVALID | %ld / %ld / %ld | |\n", st.ncls[0], st.ncls[1], st.ncls[2]);
    fprintf(o, "| **coverage** (VALID with err <= err_bound at every grid point) | **%.1f %%** (%ld of %ld) | >= 95 %% %s |\n",
            100.0 * st.coverage, st.covered, st.ncls[0], st.coverage >= 0.95 ? "met" : "**MISSED**");
    fprintf(o, "| **sharpness** (VALID: median of err_bound at the horizon / max error) | **%.2f** (p10 %.2f, p90 %.2f) | <= 10 %s |\n",
            st.sharp_med, st.sharp_p10, st.sharp_p90, st.sharp_med <= 10.0 ? "met" : "**MISSED**");
    fprintf(o, "| **recall** (error > %.1f rad or > %.0f eps: DEGRADED or INVALID) | **%ld of %ld** (%.0f %%) | 100 %% %s |\n", MC_BIG_ABS,
            MC_BIG_EPS, st.big_flagged, st.big, 100.0 * st.recall, st.big_flagged == st.big ? "met" : "**MISSED**");
    fprintf(o, "| false alarms (flagged with error < %.0f eps) | %ld of %ld (%.1f %%) | reported |\n", MC_FA_EPS, st.false_alarm,
            st.flagged, 100.0 * st.fa_rate);
    fprintf(o, "| the reference's class (sim_host/validity_ref.c) differs from the module's | %ld of %ld | |\n", st.ref_differs, st.n);
    fprintf(o, "| coverage among DEGRADED (information) | %.1f %% (%ld of %ld) | |\n", 100.0 * st.coverage_deg, st.covered_deg,
            st.ncls[1]);
    fprintf(o, "| reasons (samples with the bit) |");
    for (j = 0; j < MC_NREASON; j++)
        if (st.nreason[j] > 0) fprintf(o, " %s %ld", reason_name[j], st.nreason[j]);
    fprintf(o, " | |\n| reasons among the false alarms |");
    for (j = 0; j < MC_NREASON; j++)
        if (st.fa_reason[j] > 0) fprintf(o, " %s %ld", reason_name[j], st.fa_reason[j]);
    fprintf(o, " | |\n");
    if (wall > 0.0) fprintf(o, "| run time | %.0f s wall, %.0f s CPU (2 workers) | |\n", wall, cpu);
    {
        /* the misses, reproducible from (distribution, seed, index) with --sample */
        long i, shown = 0;
        for (i = 0; i < n; i++) {
            const mc_vsample *v = &s[i];
            if (!v->ok || !mc_big(v) || v->cls != LVEC_VALID) continue;
            if (shown++ == 0) fprintf(o, "\nMissed (VALID but must be flagged):\n\n");
            fprintf(o, "- sample %ld: error %.3g rad = %.1f eps, err/err_bound %.2f; F %.3f, sep %.3g, e %.2f, eps_tr %.2e, eps_ax %.2e, "
                       "eps_res %.2e (res %.3g, omega_p/omega_n %.4g), eps_nut %.3g, sep_margin %.3g, W %.2e, S %.2e, kappa_a %.3g, "
                       "shape %d, spin %d, torque %d, %.1f orbits\n",
                    v->index, v->err_max, v->err_max / v->eps, v->worst, v->F, v->sep, v->e, v->vo.eps_tr, v->vo.eps_ax,
                    v->vo.eps_res, v->vo.res, v->vo.res_ratio, v->vo.eps_nut, v->vo.sep_margin, v->vo.W, v->vo.S, v->vo.kappa_a,
                    v->di.shape, v->di.spin, v->di.torque, v->di.orbits);
        }
    }
    fprintf(o, "\nBy subgroup (VALID / DEGRADED / INVALID; coverage and sharpness over VALID; recall as flagged / must be flagged):\n\n");
    fprintf(o, "| subgroup | samples | V / D / I | coverage | sharpness | recall | false alarms |\n|---|---|---|---|---|---|---|\n");
    row_stats(o, "F = 0 (body z not the circulation axis)", s, n, sel_f0);
    row_stats(o, "F != 0", s, n, sel_f1);
    row_stats(o, "triaxial", s, n, sel_tri);
    row_stats(o, "near-axisymmetric", s, n, sel_naxi);
    row_stats(o, "exactly axisymmetric", s, n, sel_axi);
    row_stats(o, "L direction uniform", s, n, sel_spu);
    row_stats(o, "near the separatrix", s, n, sel_sps);
    row_stats(o, "near a pure spin", s, n, sel_spp);
    row_stats(o, "a0 only", s, n, sel_t0);
    row_stats(o, "a1 only", s, n, sel_t1);
    row_stats(o, "a0 and a1", s, n, sel_t2);
    row_stats(o, "e < 0.1", s, n, sel_e1);
    row_stats(o, "0.1 <= e < 0.5", s, n, sel_e2);
    row_stats(o, "e >= 0.5", s, n, sel_e3);
    fprintf(o, "\nSpread (p5 | median | p95 | max):\n\n| quantity | class | p5 | median | p95 | max |\n|---|---|---|---|---|---|\n");
    {
        static const struct {
            const char *q, *c;
            int (*sel)(const mc_vsample *);
            double (*f)(const mc_vsample *);
        } rows[] = {{"max over the grid of err / err_bound", "VALID", is_valid, f_ratio},
                    {"max over the grid of err / err_bound", "DEGRADED", is_deg, f_ratio},
                    {"max error / eps", "VALID", is_valid, f_erreps},
                    {"max error / eps", "DEGRADED", is_deg, f_erreps},
                    {"max error / eps", "INVALID", is_inv, f_erreps},
                    {"max error [rad]", "VALID", is_valid, f_err},
                    {"max error [rad]", "INVALID", is_inv, f_err}};
        size_t r;
        for (r = 0; r < sizeof rows / sizeof rows[0]; r++) {
            fprintf(o, "| %s | %s | ", rows[r].q, rows[r].c);
            spread(o, s, n, rows[r].sel, rows[r].f);
            fprintf(o, " |\n");
        }
        fprintf(o, "\n");
    }
    return miss;
}

static double now_s(int cpu)
{
    struct timespec t;
    clock_gettime(cpu ? CLOCK_PROCESS_CPUTIME_ID : CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* run and report one set; *out (may be NULL) receives the samples (caller frees) */
static int run_set(FILE *o, const char *title, int dist, unsigned long long seed, long n, mc_vsample **out)
{
    mc_vsample *s = calloc((size_t)(n > 0 ? n : 1), sizeof *s);
    double w0 = now_s(0), c0 = now_s(1);
    int miss;
    if (s == NULL) return 2;
    fprintf(stderr, "lvec-validity: %s set, %ld samples of %s, seed %llu...\n", title, n, dist_name(dist), seed);
    if (mc_validity(dist, seed, n, NULL, 2, s) != 0) return 2;
    miss = mc_report(o, title, dist, seed, n, s, now_s(0) - w0, now_s(1) - c0);
    if (out != NULL) *out = s;
    else free(s);
    return miss;
}


/* ---- the study: families, checks, Monte Carlo, docs/validity.md ----------- */

#define FAM_MAX 16

typedef struct {
    const char *name, *doc;
    int n;
    double x[FAM_MAX];
    fam_res r[FAM_MAX];
} fam_data;

static void fam_collect(const char *name, const char *doc, fam_data *d)
{
    fam_spec f;
    scenario_t sc;
    int k;
    d->name = name;
    d->doc = doc;
    d->n = 0;
    fprintf(stderr, "lvec-validity: family %s\n", name);
    for (k = 0; k < FAM_MAX && fam_point(name, k, &f, &d->x[k]) == 0; k++) {
        fam_scenario(&f, &sc);
        fam_run(&sc, &d->r[k], 0);
        d->n++;
    }
}

static const fam_data *fam_get(const fam_data *all, int n, const char *name)
{
    int i;
    for (i = 0; i < n; i++)
        if (strcmp(all[i].name, name) == 0) return &all[i];
    return NULL;
}

/* least squares of log y = log C + p log x over the points with x, y > 0: C, p and the
 * largest factor by which a point departs from the line */
static void fit_pow(const double *x, const double *y, int n, double *C, double *p, double *dev)
{
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    int i, m = 0;
    *C = *p = *dev = (double)NAN;
    for (i = 0; i < n; i++)
        if (x[i] > 0.0 && y[i] > 0.0) {
            double a = log(x[i]), b = log(y[i]);
            sx += a;
            sy += b;
            sxx += a * a;
            sxy += a * b;
            m++;
        }
    if (m < 2) return;
    *p = (sxy - sx * sy / m) / (sxx - sx * sx / m);
    *C = exp((sy - *p * sx) / m);
    *dev = 1.0;
    for (i = 0; i < n; i++)
        if (x[i] > 0.0 && y[i] > 0.0) {
            double f = y[i] / (*C * pow(x[i], *p));
            *dev = fmax(*dev, fmax(f, 1.0 / f));
        }
}

static void reasons_str(unsigned r, char *b, size_t n)
{
    int j;
    size_t k = 0;
    b[0] = '\0';
    for (j = 0; j < MC_NREASON; j++)
        if (r & (1u << j)) k += (size_t)snprintf(b + k, n > k ? n - k : 0, "%s%s", k ? " " : "", reason_name[j]);
    if (k == 0) snprintf(b, n, "-");
}

static const char *cls_name(int c) { return c == VR_VALID ? "VALID" : (c == VR_DEGRADED ? "DEGRADED" : "INVALID"); }

/* the table of one family */
static void fam_table(FILE *o, const fam_data *d, const char *xname)
{
    int k;
    fprintf(o, "Family `%s`: %s.\n\n", d->name, d->doc);
    fprintf(o, "| %s | F | eps | eps_tr | eps_ax | eps_res | eps_nut | sep_margin | W [rad] | S | max err [rad] | per orbit 1, 2, 3, 4 [rad] | "
               "drift [rad/rad] | c0 [rad] | c1 [rad/rad] | err/bound (max) | class | reasons |\n"
               "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n", xname);
    for (k = 0; k < d->n; k++) {
        const fam_res *r = &d->r[k];
        char rs[96];
        reasons_str(r->vo.reasons, rs, sizeof rs);
        fprintf(o, "| %.4g | %.3f | %.2e | %.2e | %.2e | %.2e | %.3g | %.3g | %.2e | %.2e | %.3e | %.2e, %.2e, %.2e, %.2e | %.2e | %.2e | %.2e | %.2f | %s | %s |\n",
                d->x[k], r->info.F, r->vo.eps, r->vo.eps_tr, r->vo.eps_ax, r->vo.eps_res, r->vo.eps_nut, r->vo.sep_margin, r->vo.W,
                r->vo.S, r->err_max, r->err_orb[0], r->err_orb[1], r->err_orb[2], r->err_orb[3], r->rate, r->vo.c0, r->vo.c1,
                r->worst, cls_name(r->vo.cls), rs);
    }
    fprintf(o, "\n");
}

/* ---- figures ---- */

typedef struct {
    const double *x, *y;
    long n;
    const char *color, *label;
    int line;      /* 1: polyline, 0: dots */
    const char *dash;
} ser_t;

static void range_of(const ser_t *s, int ns, int axis, int lg, double *lo, double *hi)
{
    int i;
    long k;
    *lo = 1e300;
    *hi = -1e300;
    for (i = 0; i < ns; i++)
        for (k = 0; k < s[i].n; k++) {
            double v = axis ? s[i].y[k] : s[i].x[k];
            if (!isfinite(v) || (lg && v <= 0.0)) continue;
            *lo = fmin(*lo, v);
            *hi = fmax(*hi, v);
        }
    if (*lo > *hi) {
        *lo = lg ? 1e-3 : 0.0;
        *hi = 1.0;
    }
    if (lg) {
        *lo = pow(10.0, floor(log10(*lo) + 1e-9));
        *hi = pow(10.0, ceil(log10(*hi) - 1e-9));
        if (*hi <= *lo) *hi = *lo * 10.0;
    } else {
        double pad = 0.05 * (*hi - *lo + 1e-300);
        *lo -= pad;
        *hi += pad;
    }
}

static int fig_xy(const char *dir, const char *file, const char *title, const char *xl, const char *yl, int xlog, int ylog,
                  const ser_t *s, int ns, const char *note1, const char *note2)
{
    svg_doc d;
    svg_panel P = {90, 60, 640, 420, 0, 1, 0, 1, 0, 0};
    const char *labs[12], *cols[12], *dash[12];
    int dots[12], i, nl = 0;
    char path[512];
    if (dir == NULL) return 0;
    snprintf(path, sizeof path, "%s/%s", dir, file);
    P.xlog = xlog;
    P.ylog = ylog;
    range_of(s, ns, 0, xlog, &P.x0, &P.x1);
    range_of(s, ns, 1, ylog, &P.y0, &P.y1);
    if (svg_begin(&d, path, 1000, 560) != 0) return -1;
    svg_text(&d, 500, 26, 15, "middle", "#000", title);
    svg_axes(&d, &P, NULL, xl, yl);
    for (i = 0; i < ns; i++) {
        if (s[i].line) svg_line(&d, &P, s[i].x, s[i].y, s[i].n, s[i].color, 1.6, s[i].dash);
        else svg_dots(&d, &P, s[i].x, s[i].y, s[i].n, s[i].color, 3.0);
        if (s[i].label != NULL && nl < 12) {
            labs[nl] = s[i].label;
            cols[nl] = s[i].color;
            dash[nl] = s[i].dash;
            dots[nl] = !s[i].line;
            nl++;
        }
    }
    {
        svg_panel L = P;
        L.x = P.x + P.w + 20;
        L.w = 1;
        svg_legend(&d, &L, 0, nl, labs, cols, dash, dots);
    }
    if (note1 != NULL) svg_text(&d, 90, 525, 12, "start", "#000", note1);
    if (note2 != NULL) svg_text(&d, 90, 545, 12, "start", "#000", note2);
    return svg_end(&d);
}

/* a power law C x^p over [x0, x1] as a 2-point series */
static void law_line(double C, double p, double x0, double x1, double *xs, double *ys)
{
    xs[0] = x0;
    xs[1] = x1;
    ys[0] = C * pow(x0, p);
    ys[1] = C * pow(x1, p);
}

static int cmp_dbl(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* quantiles of v[0..n-1] (finite entries) into q[5]: p5, median, p95, max, and the count */
static long quants(const double *v, long n, double q[4])
{
    double *w = malloc((size_t)(n > 0 ? n : 1) * sizeof *w);
    long i, m = 0;
    q[0] = q[1] = q[2] = q[3] = (double)NAN;
    if (w == NULL) return 0;
    for (i = 0; i < n; i++)
        if (isfinite(v[i])) w[m++] = v[i];
    qsort(w, (size_t)m, sizeof *w, cmp_dbl);
    if (m > 0) {
        q[0] = qsorted(w, m, 0.05);
        q[1] = qsorted(w, m, 0.5);
        q[2] = qsorted(w, m, 0.95);
        q[3] = w[m - 1];
    }
    free(w);
    return m;
}

typedef struct {
    fam_data fd[16];
    int nf;
    double wk, wwp;
    int maxit;
    long nwp, nw, nqW, nqD;
    double qW[4], qD[4];
    double *w_ex, *w_ch;
    mc_vsample *cal, *hold, *rec[NREC];
    long cal_n, hold_n, rec_n;
    unsigned long long cal_seed, hold_seed;
    double cal_wall, cal_cpu, hold_wall, hold_cpu, rec_wall[NREC], rec_cpu[NREC];
    fam_res missed[NREC]; /* the earlier misses, re-run with the current code */
    int miss;
} study_t;

static void write_doc(FILE *o, study_t *st, const char *fig);
static void st_miss_set(study_t *st, int m) { st->miss |= m; }
static int write_figs(const char *fig, const study_t *st);

static int do_study(const char *md, const char *fig, long cal_n, unsigned long long cal_seed, long hold_n,
                    unsigned long long hold_seed, long rec_n)
{
    static study_t st;
    static double w_ex[300], w_ch[300], d_me[300], d_es[300], rq[300], dq[300];
    FILE *o = stdout;
    double t0 = now_s(0);
    long k;
    int i;
    memset(&st, 0, sizeof st);
    st.nw = 300;
    st.w_ex = w_ex;
    st.w_ch = w_ch;
    st.cal_n = cal_n;
    st.hold_n = hold_n;
    st.cal_seed = cal_seed;
    st.hold_seed = hold_seed;
    st.rec_n = rec_n;
    /* 1. checks of the tools */
    fprintf(stderr, "lvec-validity: spectrum and omega_p checks\n");
    if (lab_spec_check(7, &st.wk, &st.wwp, &st.maxit, &st.nwp) != 0) return 2;
    fprintf(stderr, "lvec-validity: wobble and D-excursion estimates on %ld calibration samples\n", st.nw);
    if (lab_wobble_check(st.nw, cal_seed, w_ex, w_ch, d_me, d_es) != 0) return 2;
    for (k = 0; k < st.nw; k++) {
        rq[k] = w_ex[k] / w_ch[k];
        dq[k] = d_me[k] / d_es[k];
    }
    st.nqW = quants(rq, st.nw, st.qW);
    st.nqD = quants(dq, st.nw, st.qD);
    /* 2. families */
    for (i = 0; fam_names[i] != NULL && st.nf < 16; i++) fam_collect(fam_names[i], fam_doc[i], &st.fd[st.nf++]);
    /* 3. Monte Carlo */
    st.cal = calloc((size_t)(cal_n > 0 ? cal_n : 1), sizeof *st.cal);
    st.hold = calloc((size_t)(hold_n > 0 ? hold_n : 1), sizeof *st.hold);
    for (i = 0; i < NREC; i++) {
        st.rec[i] = calloc((size_t)(rec_n > 0 ? rec_n : 1), sizeof *st.rec[i]);
        if (st.rec[i] == NULL) return 2;
    }
    if (st.cal == NULL || st.hold == NULL) return 2;
    for (i = 0; i < NREC; i++) {
        scenario_t msc;
        mc_drawinfo mdi;
        mc_draw(MC_DIST_HOLDOUT, rec_seeds[i], rec_miss[i], &msc, &mdi);
        fam_run(&msc, &st.missed[i], 0);
    }
    {
        double w0 = now_s(0), c0 = now_s(1);
        fprintf(stderr, "lvec-validity: calibration set, %ld samples, seed %llu\n", cal_n, cal_seed);
        if (mc_validity(MC_DIST_CALIB, cal_seed, cal_n, NULL, 2, st.cal) != 0) return 2;
        st.cal_wall = now_s(0) - w0;
        st.cal_cpu = now_s(1) - c0;
        w0 = now_s(0);
        c0 = now_s(1);
        fprintf(stderr, "lvec-validity: held-out set, %ld samples, seed %llu\n", hold_n, hold_seed);
        if (mc_validity(MC_DIST_HOLDOUT, hold_seed, hold_n, NULL, 2, st.hold) != 0) return 2;
        st.hold_wall = now_s(0) - w0;
        st.hold_cpu = now_s(1) - c0;
        for (i = 0; i < NREC && rec_n > 0; i++) {
            w0 = now_s(0);
            c0 = now_s(1);
            fprintf(stderr, "lvec-validity: earlier held-out set again, %ld samples, seed %llu\n", rec_n, rec_seeds[i]);
            if (mc_validity(MC_DIST_HOLDOUT, rec_seeds[i], rec_n, NULL, 2, st.rec[i]) != 0) return 2;
            st.rec_wall[i] = now_s(0) - w0;
            st.rec_cpu[i] = now_s(1) - c0;
        }
    }
    if (md != NULL) {
        o = fopen(md, "w");
        if (o == NULL) {
            perror(md);
            return 2;
        }
    }
    write_doc(o, &st, fig);
    fprintf(o, "Total run time of this report: %.0f s.\n", now_s(0) - t0);
    if (o != stdout) fclose(o);
    if (write_figs(fig, &st) != 0) {
        fprintf(stderr, "lvec-validity: cannot write the figures\n");
        return 2;
    }
    free(st.cal);
    free(st.hold);
    for (i = 0; i < NREC; i++) free(st.rec[i]);
    fprintf(stderr, "lvec-validity: %.0f s%s\n", now_s(0) - t0, st.miss ? " - a bar is MISSED" : "");
    return st.miss ? 1 : 0;
}

static double sel_ratio(const fam_data *d, int a, int b) { return d->r[a].err_max / d->r[b].err_max; }

static void fam_xy(const fam_data *d, double *x, double *y, int which_x, int which_y)
{
    int k;
    for (k = 0; k < d->n; k++) {
        const fam_res *r = &d->r[k];
        x[k] = which_x == 0 ? d->x[k] : (which_x == 1 ? r->vo.eps_ax : (which_x == 2 ? r->vo.W : r->vo.eps_nut));
        y[k] = which_y == 0 ? r->err_max : r->rate;
    }
}

static void sep_bins(FILE *o, const mc_vsample *s, long n)
{
    static const double lo[] = {0.0, 1.0, 3.0, 10.0, 30.0, 100.0}, hi[] = {1.0, 3.0, 10.0, 30.0, 100.0, 1e300};
    int b;
    fprintf(o, "| sep_margin | samples | err / err_bound: median | p90 | p95 | max | must be flagged (err > 0.1 rad or 20 eps) |\n"
               "|---|---|---|---|---|---|---|\n");
    for (b = 0; b < 6; b++) {
        double *v = malloc((size_t)(n > 0 ? n : 1) * sizeof *v);
        long i, m = 0, big = 0;
        if (v == NULL) return;
        for (i = 0; i < n; i++) {
            const mc_vsample *x = &s[i];
            if (!x->ok || !(x->vo.sep_margin >= lo[b] && x->vo.sep_margin < hi[b])) continue;
            v[m++] = x->worst;
            big += mc_big(x);
        }
        qsort(v, (size_t)m, sizeof *v, cmp_dbl);
        if (hi[b] > 1e299) fprintf(o, "| >= %g | %ld |", lo[b], m);
        else fprintf(o, "| [%g, %g) | %ld |", lo[b], hi[b], m);
        if (m > 0) fprintf(o, " %.3g | %.3g | %.3g | %.3g | %ld |\n", qsorted(v, m, 0.5), qsorted(v, m, 0.9), qsorted(v, m, 0.95), v[m - 1], big);
        else fprintf(o, " - | - | - | - | 0 |\n");
        free(v);
    }
    fprintf(o, "\n");
}

static void write_doc(FILE *o, study_t *st, const char *fig)
{
    const fam_data *sn = fam_get(st->fd, st->nf, "slownut"), *sne = fam_get(st->fd, st->nf, "slownut_eps");
    const fam_data *fz = fam_get(st->fd, st->nf, "fzero_eps"), *sa = fam_get(st->fd, st->nf, "secular_a0");
    const fam_data *so = fam_get(st->fd, st->nf, "secular_orb"), *pa = fam_get(st->fd, st->nf, "purespin_a0");
    const fam_data *ps = fam_get(st->fd, st->nf, "purespin"), *rs = fam_get(st->fd, st->nf, "resonance");
    const fam_data *sm = fam_get(st->fd, st->nf, "sep_mid"), *sc = fam_get(st->fd, st->nf, "sep_circ");
    const fam_data *en = fam_get(st->fd, st->nf, "epsnut"), *ax = fam_get(st->fd, st->nf, "axisym");
    const fam_data *ap = fam_get(st->fd, st->nf, "axisym_pair");
    double x[FAM_MAX], y[FAM_MAX], C_sn, p_sn, d_sn, C_sa, p_sa, d_sa, C_pa, p_pa, d_pa, C_so, p_so, d_so, C_rs, p_rs, d_rs;
    double axmin = 1e300, axmax = 0.0, apmin = 1e300, apmax = 0.0, rsmax = 0.0, rsnear = 0.0, en_okmax = 0.0, en_okx = 0.0;
    mc_vstats sc_, sh_;
    int k;
    fam_xy(sn, x, y, 1, 0);
    fit_pow(x, y, sn->n, &C_sn, &p_sn, &d_sn);
    fam_xy(sa, x, y, 0, 1);
    fit_pow(x, y, sa->n, &C_sa, &p_sa, &d_sa);
    fam_xy(pa, x, y, 0, 1);
    fit_pow(x, y, pa->n, &C_pa, &p_pa, &d_pa);
    fam_xy(so, x, y, 0, 1);
    fit_pow(x, y, so->n, &C_so, &p_so, &d_so);
    fam_xy(rs, x, y, 2, 0);
    fit_pow(x, y, rs->n, &C_rs, &p_rs, &d_rs);
    for (k = 0; k < ax->n; k++) {
        axmin = fmin(axmin, ax->r[k].err_max);
        axmax = fmax(axmax, ax->r[k].err_max);
    }
    for (k = 0; k < ap->n; k++) {
        apmin = fmin(apmin, ap->r[k].err_max);
        apmax = fmax(apmax, ap->r[k].err_max);
    }
    for (k = 0; k < rs->n; k++) {
        rsmax = fmax(rsmax, rs->r[k].err_max);
        if (fabs(rs->x[k] - 2.0 / 3.0) < 1e-3) rsnear = rs->r[k].err_max;
    }
    for (k = 0; k < en->n && en->r[k].worst <= 1.0; k++) {
        en_okmax = fmax(en_okmax, en->r[k].worst);
        en_okx = en->r[k].vo.eps_nut;
    }
    mc_vstats_of(st->cal, st->cal_n, NULL, &sc_);
    mc_vstats_of(st->hold, st->hold_n, NULL, &sh_);

    fprintf(o, "# When the averaged theory fails: validity indicators, class and error bound\n\n");
    fprintf(o, "*Generated by `make validate` (`build/host/lvec-validity --study --md docs/validity.md --fig docs/fig`); do not "
               "edit, re-run it. Source: `sim_host/validity.c` (this report), `validity_fam.c` (families), `validity_lab.c` "
               "(research modes and checks), `validity_ref.c` (the study's double reference of the indicators, class and bound; the flight module's "
               "`fsw/model/validity.c` is checked against it), `montecarlo.c` "
               "(distributions, the check), `fastspec.c` (the exact line spectrum).*\n\n");
    fprintf(o, "docs/validation.md's Monte Carlo found 11 of 100 samples off by more than 10 eps (worst about 1 rad), all with "
               "F = 0, while the module said nothing. This page finds why, defines what the flight module can compute at init "
               "to know it, and calibrates a class and an error bound on %ld + %ld Monte Carlo samples.\n\n", st->cal_n, st->hold_n);

    fprintf(o, "## Summary\n\n");
    fprintf(o, "The error of the averaged prediction against the full dynamics is, in every case studied, the sum of two parts:\n\n");
    fprintf(o, "- a **wobble** that does not grow: the torque's fluctuating part, integrated, at each frequency of the fast "
               "motion; of size `W = sum over the lines of (torque rate) x (line amplitude) / |line frequency|`;\n");
    fprintf(o, "- a **drift** that grows linearly with the true anomaly travelled: the second-order averaged torque that the "
               "first-order model leaves out, `S |nu - nu0|` with `S ~ kappa_a x (torque rate / fast frequency)`.\n\n");
    fprintf(o, "So `err_bound = c0 + c1 |nu - nu0|` with `c0 = %.2f W` and `c1 = %.2f S` (plus the build's rounding). "
               "The first-order theory holds when `W` and `S` are O(eps); it fails when a fast frequency becomes slow:\n\n", VR_C0, VR_C1);
    fprintf(o, "| class | parameter that predicts it | law (fitted on its family) | module's answer |\n|---|---|---|---|\n");
    fprintf(o, "| slow nutation (the failures of docs/validation.md) | `eps_ax = rate_p amp / omega_n` | err = %.2f eps_ax^%.2f "
               "(within x%.2f), first order: halving eps gives err ratios %.3f, %.3f; no growth over 4 orbits | DEGRADED/INVALID "
               "`SLOWNUT` when the bound leaves the first-order scale |\n", C_sn, p_sn, d_sn, sel_ratio(sne, 0, 1), sel_ratio(sne, 1, 2));
    fprintf(o, "| F = 0: first-order motion zero | first order `W`, second order `S` | err ratios %.3f, %.3f per halving of eps; "
               "drift rate = %.3g f^%.2f [rad/rad] in the torque f = kappa_a (x%.2f), and per radian ~ eps_orbit^%.2f at fixed "
               "torque rate | `SECULAR` when `c1` dominates the bound |\n", sel_ratio(fz, 0, 1), sel_ratio(fz, 1, 2), C_sa, p_sa, d_sa, p_so);
    fprintf(o, "| lag of the body behind the moving L (near pure spins) | `kappa_a rate_p / omega_p` | drift rate = %.3g f^%.2f "
               "(x%.2f); no wobble at all | part of `S` (weight %.1f) |\n", C_pa, p_pa, d_pa, VR_LAG);
    fprintf(o, "| near the separatrix | `sep_margin = |D - I2| / (excursion of D)` | a threshold, not a power law: below 1 "
               "the bound no longer holds (table in section 2.4) | `SEPARATRIX`: INVALID < %g, DEGRADED < %g |\n", VR_SEP_INV, VR_SEP_DEG);
    fprintf(o, "| precession near a multiple of the nutation | `eps_res = rate_p X / max(detuning, nudot_p)` | err = %.3g W^%.2f "
               "(x%.2f) along the family; at exact resonance err = %.3g rad, finite (the orbit turns e_r) | `RESONANCE` |\n",
            C_rs, p_rs, d_rs, rsnear);
    fprintf(o, "| orbit against the nutation | `eps_nut = nudot_p / omega_n` | a threshold: err/err_bound <= %.2f up to eps_nut = "
               "%.3g, then %.2f at %.3g and %.2f at %.3g (section 2.6) | `NUTATION`: DEGRADED > %g, INVALID > %g |\n", en_okmax, en_okx,
            en->r[en->n - 2].worst, en->r[en->n - 2].vo.eps_nut, en->r[en->n - 1].worst, en->r[en->n - 1].vo.eps_nut, VR_NUT_DEG,
            VR_NUT_INV);
    fprintf(o, "| near-axisymmetric bodies | the pair's split delta | no effect of its own: err within x%.2f (z the symmetry "
               "axis) and x%.2f (z in the pair) over delta = 0.3 .. 0; but at delta = 0 exactly, with l in the plane of the pair "
               "and z one of the pair, l is only neutrally held (section 4) | the other indicators; that one case INVALID "
               "`SLOWNUT` |\n\n",
            axmax / axmin, apmax / apmin);
    fprintf(o, "Calibration (`calib`, seed %llu, %ld samples): coverage **%.1f %%**, sharpness **%.2f**, recall **%ld/%ld**, "
               "false alarms %.1f %%. Held-out (`holdout`, seed %llu, %ld samples, not tuned on): coverage **%.1f %%**, "
               "sharpness **%.2f**, recall **%ld/%ld**, false alarms %.1f %%. Tables in section 5.\n\n",
            st->cal_seed, st->cal_n, 100.0 * sc_.coverage, sc_.sharp_med, sc_.big_flagged, sc_.big, 100.0 * sc_.fa_rate,
            st->hold_seed, st->hold_n, 100.0 * sh_.coverage, sh_.sharp_med, sh_.big_flagged, sh_.big, 100.0 * sh_.fa_rate);
    for (k = 0; k < NREC && st->rec_n > 0; k++) {
        mc_vstats sr_;
        mc_vstats_of(st->rec[k], st->rec_n, NULL, &sr_);
        fprintf(o, "Earlier held-out set %d (seed %llu), %s (section 5), with the current code: coverage "
                   "%.1f %%, sharpness %.2f, recall %ld/%ld, false alarms %.1f %%.\n\n", k + 1, rec_seeds[k],
                k == 0 ? "whose one miss changed `S`"
                       : "whose one miss changed `S` and whose three misses on a re-run added the equal-pair rule of section 4",
                100.0 * sr_.coverage, sr_.sharp_med, sr_.big_flagged, sr_.big, 100.0 * sr_.fa_rate);
    }
    fprintf(o, "## 1. How the error is made\n\n");
    fprintf(o, "**Method.** Every number below compares the flight module (double build, `avg_run_f64`) with the full "
               "rigid-body + SRP + Kepler integration (DOP853, rtol 1e-12, `full_run`), on scaled scenarios (p = r0 = 1e7 m, "
               "|L|/I_max = 0.3 rad/s unless stated) so that eps is 1e-3 .. 1e-2 and a run takes seconds. The error is the angle "
               "between the two `l` at each grid point (200 per orbit in the families).\n\n");
    fprintf(o, "**The fast motion as the torque sees it.** Seen from inertial space, with `l` as pole, the body axis `k` "
               "moves quasi-periodically with two frequencies: `Om = 2 pi / P` (P = 4K/beta, the full polhode period) and "
               "`omega_p`, the mean rate at which the circulation axis c precesses about `l`. Its component along `l`, `l.k`, "
               "has lines at `j Om` (zero mean when F = 0); its transverse part `k_U + i k_V = g(t) exp(i omega_p t)` has lines "
               "at `omega_p + j Om`. `sim_host/fastspec.c` computes these lines from the analytic Euler-Poinsot solution "
               "(1024 samples per period, the periodic part of the precession angle by spectral integration of "
               "`dpsi/dt = |L| (2T - L_c^2/I_c) / (L^2 - L_c^2)`). Checked against an integration of the torque-free "
               "attitude (DOP853, rtol 1e-13, 7 bodies, 20 polhode periods): the reconstructed `k(t)` agrees to **%.1e**.\n\n", st->wk);
    fprintf(o, "A torque `a (r0/R)^2 e_r x k` turns `l` by the integral of its fluctuating part: a line of amplitude c at "
               "frequency w adds `rate c / w` to the wobble (rate = a (r0/R)^2 / |L|). Where the module says F = 0 the axial "
               "lines are the whole of `l.k` (amplitude a, the amplitude of `l.k` on the polhode) at `Om`: when the nutation is "
               "slow this term is large, which is what docs/validation.md saw. Where `omega_p - j Om` is near zero a transverse "
               "line becomes slow: a resonance. Where D sits near the separatrix, `Om -> 0` and the torque's excursion of D "
               "can change the polhode itself.\n\n");
    fprintf(o, "**omega_p in closed form.** With `c` the circulation axis, `o` the opposite end, "
               "`Q = I_c (I2 - I_o) / (I_o (I_c - I2))` (independent of D) and `l_c^2 = a_c^2 dn^2`, the rate above becomes "
               "`|L|/I_c + |L| (1/I_o - 1/I_c) / (1 + Q sn^2)`, so `omega_p = |L|/I_c + |L| (1/I_o - 1/I_c) R`, "
               "`R = <1/(1 + Q sn^2 u)> = Pi(-Q|k^2)/K(k^2)`. `vr_mean_inv` evaluates R by the Gauss transformation of "
               "`G(p; a, b) = int dt / ((t^2 + p^2) sqrt((t^2 + a^2)(t^2 + b^2)))` over the real line: the substitution "
               "`s = (t - ab/t)/2` maps (a, b, p) to the AGM step (a+b)/2, sqrt(ab) with `p' = (p + ab/p)/2` and gives "
               "`G(p) = I0/(2p^2) + (p^2 - q^2)/(8p^2) G(p')`, `q = ab/p`, `I0 = pi/AGM`; with `p0 = sqrt(1 + Q)`, a = 1, "
               "b = sqrt(1 - k^2): `R = 1 - Q S`, `S = sum_n (prod_{j<n} e_j) / (2 p_n^2)`, `e_n = (p_n^2 - q_n^2)/(8 p_n^2)`. "
               "Only sqrt and division; %d iterations at most in double down to 1 - k^2 = 1e-12. Against the spectral "
               "`omega_p` over %ld random bodies: largest relative difference **%.1e**.\n\n", st->maxit, st->nwp, st->wwp);
    fprintf(o, "**The cheap wobble estimate W.** `vr_eval` replaces the exact line sums by bounds from what the module knows "
               "(section 3). Over %ld calibration samples, exact / cheap: p5 %.3g, median %.3g, p95 %.3g, max %.3g: W is mostly "
               "above the exact sum, and below it in the top few percent, where `c0 = %.2f W` (and the per-sample coverage of "
               "section 5) has to absorb the difference.\n\n",
            st->nqW, st->qW[0], st->qW[1], st->qW[2], st->qW[3], VR_C0);
    if (fig != NULL) fprintf(o, "![wobble](fig/validity_wobble.svg)\n\n");

    fprintf(o, "## 2. The classes, one cause at a time\n\n");
    fprintf(o, "Each family varies one parameter and keeps the rest (e = 0, eps = 4e-3, f = kappa_a = 0.5, 4 orbits unless "
               "stated; `sim_host/validity_fam.c`). Columns: the indicators of section 3 at init, the measured error (overall and "
               "the largest in each orbit from the anchor), the least-squares drift of the per-orbit maxima after the first "
               "orbit, the bound coefficients, the largest `err / err_bound` over the grid and the class.\n\n");
    fprintf(o, "### 2.1 Slow nutation (torque not small against the nutation)\n\n");
    fprintf(o, "F = 0 and a slow nutation (`omega_n` small against `omega_p`): the axial wobble `rate_p a / omega_n` dominates. "
               "The fitted law is **err = %.2f eps_ax^%.2f** (largest departure from the line x%.2f), constant over 4 orbits, and "
               "first order in eps (`slownut_eps`: ratios %.3f, %.3f per halving).\n\n", C_sn, p_sn, d_sn, sel_ratio(sne, 0, 1),
            sel_ratio(sne, 1, 2));
    fam_table(o, sn, "Is");
    fam_table(o, sne, "eps");
    if (fig != NULL) fprintf(o, "![slow nutation](fig/validity_slownut.svg)\n\n");
    fprintf(o, "### 2.2 F = 0: the first-order motion vanishes, the second order drifts\n\n");
    fprintf(o, "With F = 0 (and a0 alone) the averaged L does not move. The full L wobbles (first order: `fzero_eps` ratios "
               "%.3f, %.3f per halving of eps) and, for some bodies, drifts: the drift grows linearly with the orbits, scales "
               "as **f^%.2f** in the torque (`secular_a0`, rate = %.3g f^%.2f, x%.2f) and per radian as **eps^%.2f** of the orbit "
               "rate at fixed torque rate (`secular_orb`): a second-order torque effect `~ rate^2 / omega` in time. Fitting an "
               "effective F to the full track does not remove it (research mode `--fitfg`); for F != 0 an effective F does "
               "(the drift is a rate error of relative size eps_tr).\n\n", sel_ratio(fz, 0, 1), sel_ratio(fz, 1, 2), p_sa, C_sa, p_sa,
            d_sa, p_so);
    fam_table(o, fz, "eps");
    fam_table(o, sa, "f");
    fam_table(o, so, "eps");
    fprintf(o, "### 2.3 The lag of the body behind a moving L (near pure spins)\n\n");
    fprintf(o, "For a spin about z the wobble vanishes (`sin theta = 0`), but the body lags the turning L by about "
               "`rate/omega_p`, and the torque on the lagging axis drifts L: rate = %.3g f^%.2f (x%.2f), independent of the spin "
               "angle (`purespin`). `S` carries it as `%.1f kappa_a rate_p / omega_p`.\n\n", C_pa, p_pa, d_pa, VR_LAG);
    fam_table(o, ps, "theta");
    fam_table(o, pa, "f");
    if (fig != NULL) fprintf(o, "![secular drift](fig/validity_secular.svg)\n\n![growth](fig/validity_growth.svg)\n\n");
    fprintf(o, "### 2.4 Near the separatrix\n\n");
    fprintf(o, "Two effects meet: the nutation slows (K grows like log 1/|sep|), and the torque moves D itself. From Euler's "
               "equations, `dD/dt = 2 D rate e_r.(k x u)` with `u_i = l_i (1 - D/I_i)`: a fast part (lines near omega_p, size "
               "`|u|/omega_p`) and a slow part along l, `2 D^2 rate (1/I_y - 1/I_x) l_x l_y (e_r.l)` (x, y the body axes other "
               "than z), at the nutation frequency. `vr_eval` bounds the excursion by "
               "`2 D rate (max|1 - D/I| / omega_p + D |1/I_x - 1/I_y| a_x a_y / omega_n)`; measured over one orbit on %ld "
               "calibration samples, measured / estimate: p5 %.3g, median %.3g, p95 %.3g, max %.3g. When the excursion reaches "
               "|D - I2| the polhode can cross the separatrix and the averages change: the error is then no longer bounded by "
               "anything first order.\n\n", st->nqD, st->qD[0], st->qD[1], st->qD[2], st->qD[3]);
    fam_table(o, sm, "|sep|");
    fam_table(o, sc, "|sep|");
    fprintf(o, "The threshold, from the calibration Monte Carlo (all classes):\n\n");
    sep_bins(o, st->cal, st->cal_n);
    if (fig != NULL) fprintf(o, "![separatrix](fig/validity_separatrix.svg)\n\n");
    fprintf(o, "### 2.5 Resonance between the precession and the nutation\n\n");
    fprintf(o, "An axisymmetric prolate body with z in the equal pair: the transverse line `omega_p - omega_n` crosses zero at "
               "cos = 2/3. The error peaks at %.3g rad and stays finite at exact resonance (%.3g rad): e_r turns with the "
               "orbit, so the resonant torque's direction turns too and the detuning never counts below the orbit rate. The "
               "indicator `eps_res = rate_p X / max(detuning, nudot_p)` follows it: err = %.3g W^%.2f (x%.2f).\n\n", rsmax, rsnear,
            C_rs, p_rs, d_rs);
    fam_table(o, rs, "cos");
    if (fig != NULL) fprintf(o, "![resonance](fig/validity_resonance.svg)\n\n");
    fprintf(o, "### 2.6 The orbit against the nutation\n\n");
    fprintf(o, "The slow-nutation body with the torque rate fixed and the orbit rate raised, so that `eps_nut = nudot_p / omega_n` "
               "goes from %.3g to %.3g (kappa_a falls as the orbit speeds up, so the low end has the longest time per orbit). The "
               "wobble W stays the same; the bound holds (err/err_bound <= %.2f) up to eps_nut = %.3g and fails beyond "
               "(%.2f at %.3g, %.2f at %.3g): when the orbit rate approaches the nutation frequency the average over the "
               "nutation no longer holds.\n\n", en->r[0].vo.eps_nut, en->r[en->n - 1].vo.eps_nut, en_okmax, en_okx,
            en->r[en->n - 2].worst, en->r[en->n - 2].vo.eps_nut, en->r[en->n - 1].worst, en->r[en->n - 1].vo.eps_nut);
    fam_table(o, en, "eps");
    if (fig != NULL) fprintf(o, "![orbit against nutation](fig/validity_epsnut.svg)\n\n");
    fprintf(o, "### 2.7 Near-axisymmetric bodies\n\n");
    fprintf(o, "Splitting the equal pair by delta from 0.3 to exactly 0 changes nothing of its own: the error varies by x%.2f "
               "(z the symmetry axis) and x%.2f (z in the pair). Near-axisymmetric bodies matter only through the other "
               "indicators (a slow nutation when L circulates about one of the pair, which is a near-separatrix case).\n\n",
            axmax / axmin, apmax / apmin);
    fam_table(o, ax, "delta");
    fam_table(o, ap, "delta");
    if (fig != NULL) fprintf(o, "![near-axisymmetric](fig/validity_axisym.svg)\n\n");

    fprintf(o, "## 3. Indicators (what the flight module computes at init or re-anchoring)\n\n");
    fprintf(o, "Inputs: the moments (any order, z the torque axis), |L|, D = |L|^2/2T, t_nut (the module's period of l.k), F "
               "(only its magnitude, when l is fixed in the body), a0, a1, r0, mu, p, e, and for the rounding floor kappa0, "
               "kappa1 and the build's unit roundoff u. Sort I1 <= I2 <= I3; zs = the sorted position of z (ties low); "
               "e31 = I3 - I1.\n\n");
    fprintf(o, "| indicator | definition |\n|---|---|\n");
    fprintf(o, "| `nudot_p` | orbit rate at perihelion, `sqrt(mu p) / rp^2`, rp = p/(1+e) |\n");
    fprintf(o, "| `A0, A1`, `rate_p` | `|a0| (r0/rp)^2 / |L|`, `|a1| (r0/rp)^2 / |L|`, `rate_p = A0 + A1` [rad/s]: the torque's turning rate at perihelion |\n");
    fprintf(o, "| `eps_torque`, `eps_orbit`, `eps` | `rate_p I3/|L|`, `nudot_p I3/|L|`, their max (as in docs/validation.md) |\n");
    fprintf(o, "| `kappa_a` | `rate_p / nudot_p = (|a0|+|a1|) r0^2 / (|L| sqrt(mu p))`: kappa without F or G |\n");
    fprintf(o, "| `omega_n` | `2 pi / t_nut` (0: l fixed in the body) |\n");
    fprintf(o, "| `omega_p` | l fixed in the body (sphere, pure spin, t_nut = 0): `|L|/D`. Else c = I3 if D > I2 (o = I1), c = I1 "
               "if D < I2 (o = I3); `m1 = 1 - k^2 = (|D - I2| / |D - I_o|) (e31 / |I_c - I2|)`, `Q = (I_c/I_o) (|I2 - I_o| / |I_c - I2|)`; "
               "`omega_p = |L|/I_c + |L| (1/I_o - 1/I_c) vr_mean_inv(Q, m1)` |\n");
    fprintf(o, "| form, `a`, `amp` | dn if z is c (F != 0), cn if z is o, sn if z is I2 (F = 0); `a^2` = `(I_c/D)(|D-I_o|/e31)` (dn), "
               "`(I_o/D)(|I_c-D|/e31)` (cn), `(I2/D)(|I_c-D|/|I_c-I2|)` (sn), clipped to 1; `amp = a (1 - sqrt(m1))` (dn), `a` (cn, sn) |\n");
    fprintf(o, "| `eps_nut` | `nudot_p / omega_n` |\n");
    fprintf(o, "| `eps_tr` | transverse lines: dn `A0 smax/omega_p + A1 (a smax + smax^2/2)/omega_p`, smax = sqrt(1 - a^2 m1); cn, sn "
               "`A0/(omega_p + omega_n) + A1 [ (a/2)(1/omega_p + 1/(omega_p + 2 omega_n)) + 1/(4 omega_p) + 1/(2 omega_p + 2 omega_n) ]`; "
               "fixed l: `A0 s/omega_p + A1 (|F| s + s^2/2)/omega_p`, s = sqrt(1 - F^2) |\n");
    fprintf(o, "| `eps_ax` | axial lines: dn `%.2f (A0 amp + A1 a^2 (1 - m1)/2) / omega_n`; cn, sn `%.2f (A0 a + A1 a^2/4) / omega_n` |\n",
            VR_DN_AX, VR_CN_AX);
    fprintf(o, "| `eps_res`, `res` | the largest `A X / max(d, nudot_p)` over the lines that can come near zero: dn `omega_p - j omega_n` "
               "(j = 1..3, X = X1 for a0, a X1 for a1) and `2 omega_p - j omega_n` (j = 1..5, a1 only, X = min(1, 2 X1)), "
               "`X1 = min(1, (smax Psi + (smax - smin)/2)/2)`, `Psi = |L| |1/I_o - 1/I_c| Q/(1+Q) / (2 omega_n)`, smin = sqrt(1 - a^2); "
               "cn, sn: `omega_p - omega_n` (X = 1), `omega_p - 3 omega_n` (0.2) for a0, and for a1 `omega_p - 2 omega_n` (a/2), "
               "`2 omega_p - 2 omega_n` (1), `2 omega_p - 4 omega_n` (0.4). `res` = the smallest detuning / omega_p |\n");
    fprintf(o, "| `sep_margin` | `|D - I2| / dD`, `dD = 2 D rate_p (max(|1 - D/I3|, D/I1 - 1) / omega_p + D |1/I_x - 1/I_y| a_x a_y / omega_n)`, "
               "x, y the sorted axes other than z, `a_i^2` the squared amplitudes of l (I1: `(I1/D)(I3-D)/e31`, I3: `(I3/D)(D-I1)/e31`, "
               "I2: `(I2/D)|I_c-D|/|I_c-I2|`). At D = I2: 0 |\n");
    fprintf(o, "| `W` | `eps_tr + eps_ax + eps_res` [rad]: the wobble |\n");
    fprintf(o, "| `S` | `kappa_a (%.1f rate_p/omega_p + eps_res + [F = 0 forms] (eps_ax + rate_p/omega_n))` [rad/rad]: the drift "
               "strength (the lag, the near-resonant lines, and for F = 0 the nutation lines and the torque's tilt of l in the "
               "body) |\n\n", VR_LAG);
    fprintf(o, "Resonance proximity is therefore defined on the transverse lines `n omega_p - j omega_n` (n = 1 for the a0 "
               "torque, n = 1, 2 for a1) with the measure `res = min |n omega_p - j omega_n| / omega_p`, and its effect "
               "`eps_res` weighted by the line's amplitude bound; the orbit resonance is `eps_nut`.\n\n");

    fprintf(o, "## 4. Class, reasons, bound\n\n");
    fprintf(o, "**Bound:** `err_bound(nu) = c0 + c1 |nu - nu0|` [rad], `c0 = %.2f W + %.0f u`, `c1 = %.2f S + %.0f u (|kappa0| + |kappa1|)^2`, "
               "nu the continuous true anomaly, nu0 at the anchor (the u terms are the module's own rounding, docs/accuracy.md). "
               "Per prediction: one subtraction, one absolute value, one multiply-add.\n\n", VR_C0, VR_NUM0, VR_C1, VR_NUM1);
    fprintf(o, "**Class:** INVALID if any INVALID condition holds, else DEGRADED if any DEGRADED condition holds, else VALID. "
               "The class speaks for `H_REF = %.0f` orbits from the anchor: VALID means the bound over H_REF orbits, "
               "`bH = c0 + c1 2 pi H_REF`, stays within the first-order scale `lim = min(%.0f eps, %.2f rad)`. Beyond, use "
               "err_bound.\n\n", VR_H_REF, VR_B_EPS, VR_B_ABS);
    fprintf(o, "| bit | value | reason | DEGRADED if | INVALID if |\n|---|---|---|---|---|\n");
    fprintf(o, "| `VR_R_TORQUE` | 0x01 | torque not small against the spin | eps_torque > %g, or bH > lim with eps_tr the largest wobble term | eps_torque > %g, or W > %g rad with eps_tr the largest |\n", VR_EPS_DEG, VR_EPS_INV, VR_W_INV);
    fprintf(o, "| `VR_R_ORBIT` | 0x02 | orbit not slow against the spin | eps_orbit > %g | eps_orbit > %g |\n", VR_EPS_DEG, VR_EPS_INV);
    fprintf(o, "| `VR_R_NUTATION` | 0x04 | orbit not slow against the nutation | eps_nut > %g | eps_nut > %g |\n", VR_NUT_DEG, VR_NUT_INV);
    fprintf(o, "| `VR_R_SLOWNUT` | 0x08 | torque not small against the nutation | bH > lim with eps_ax the largest wobble term | W > %g rad with eps_ax the largest, or l fixed in the body with D on an equal pair of moments, z one of the pair, and a torque (omega_n -> 0, below) |\n", VR_W_INV);
    fprintf(o, "| `VR_R_RESONANCE` | 0x10 | precession near a multiple of the nutation | bH > lim with eps_res the largest | W > %g rad with eps_res the largest |\n", VR_W_INV);
    fprintf(o, "| `VR_R_SEPARATRIX` | 0x20 | the torque's excursion of D can reach the separatrix | sep_margin < %g | sep_margin < %g (and D = I2) |\n", VR_SEP_DEG, VR_SEP_INV);
    fprintf(o, "| `VR_R_SECULAR` | 0x40 | the second-order drift dominates | bH > lim with c1 2 pi H_REF > c0 | - |\n");
    fprintf(o, "| `VR_R_INPUT` | 0x80 | inputs out of the domain | - | any input out of its domain |\n\n");
    fprintf(o, "Where the bound leaves the first-order scale, one bit names the larger of its two parts (drift: SECULAR) or the "
               "largest wobble term (TORQUE, SLOWNUT, RESONANCE).\n\n");
    fprintf(o, "**In the flight module.** `fsw/model/validity.c` computes these indicators, the class, the reasons and "
               "c0, c1 at init, at every re-anchor and at restore (the one build path, fsw/state/build.c); c0 and c1 are in "
               "the state's core, so every prediction (`lvec_*_predict`, `_predict_angles`, `_predict_sun`) returns "
               "`err_bound = c0 + c1 |nu - nu_anchor|` in `lvec_out`; the class, the reasons and the indicators are telemetry "
               "(`lvec_*_diag`: `validity`, `reasons`, `c0`, `c1`, `eps_torque`, `eps_orbit`, `eps_nut`, `eps_res`, `res`, "
               "`sep_margin`, `W`, `S`). Predictions return LVEC_OK in every class. The module's reason bits are those of the "
               "table with the prefix `LVEC_VAL_R_`, without `VR_R_INPUT` (the module has checked its inputs before) and with "
               "`LVEC_VAL_R_DOMAIN` (0x100): a torque axis k not on a principal axis (beyond a 1e-4 rounding allowance) is "
               "outside what this study calibrated, so the class is at least DEGRADED and the bound the trivial `c0 = pi, "
               "c1 = 0`. The exact separatrix D = I2 is INVALID with `c0 = pi`, and so is (`SLOWNUT`) a spin in the plane of "
               "an equal pair of moments that holds k: the polhode snaps D onto the pair (docs/polhode.md) and takes l as "
               "fixed in the body, but every l in that plane is a rigid spin and l is only neutrally held there; the torque "
               "drifts l in the body along l x k, out of the plane, and off it l circulates about the odd axis at a rate "
               "proportional to its component along that axis, so l.k sweeps through +-1 at a nutation rate that starts "
               "at 0 (eps_ax = rate amp / omega_n with amp = 1 and omega_n -> 0; in the full dynamics of seed 4242, l turns "
               "through the pair's plane: l.k from -1.00 to +0.91 within an orbit in sample 431, from 0.00 to 0.99 in 632). With "
               "k the odd axis (l.k = 0 stays) or a sphere (l.k stays: the drift is normal to k) the fixed l holds and "
               "nothing is flagged. Where no bound is formed, W = S = 0. The module and this reference agree to "
               "1e-15 relative in double with the same class and reasons on 400 random bodies (test/test_validity.c), and the "
               "Monte Carlo below checks the module's own class and each prediction's own err_bound (double build); the "
               "reference's class is counted beside it.\n\n");
    /* the measured cost (issue 10): figures of `make bench` on the commits named, not re-measured by this run */
    fprintf(o, "**Its cost** (Cortex-M4F float, -O2, QEMU `-icount`, `make bench`; docs/footprint.md has the current "
               "figures and the bar). The validity step of a build alone, `lvec_validity_of` (the bench's row of that "
               "name, a1 = 0): 600 instructions on the mean, 665 in the worst case of the init sweep (RV32IMF, whose "
               "counter is exact: 561 and 614), against a bar of 500: **missed**. At commit 123f268 it was 666 / 740; "
               "on the port as merged (298c1b5) init with it against init with the call removed showed 986-1040 "
               "instructions added (RV32IMF 889-942), at 123f268 648-745 (not re-measured since). The equal-pair rule "
               "of this section costs nothing on a circulating anchor (it is tested only where l is fixed in the body). "
               "A prediction's `err_bound` costs 12 (mean) to 15 (worst case) instructions of `lvec_predict` and 4 of "
               "its integrity check (the core's 8 more bytes): within the bar of 20.\n\n");
    fprintf(o, "Where the step goes (an instruction trace of the bench's nominal anchor, dn form, a1 = 0: 589 instructions "
               "of the step itself): the mean precession rate's series (`lvec_val_mean_inv`, the AGM-like sum of section 1) "
               "111, the dn form's lines 92, the separatrix margin 76, the class 50, the principal axis of k and the "
               "sorted moments 33, the rest (geometry, omega_p's clamp, the nutation rate, the torque and orbit rates, eps, "
               "the sums, S, c0 and c1) about 230; the saturating ratio and product alone are 70 and 38 of them. Every "
               "ratio and product that can leave the float range over the module's input domain saturates at 1e30, each "
               "a comparison with its flag transfer and branch. Cut from the port, with the same bits in float and "
               "double (every indicator, c0, c1, class, reasons and err_bound of 52,000 init_omega and init_lt anchors "
               "over the input domain, with and without FP traps): the principal frame is formed once per build and "
               "carried to the step, the step writes into the state's blocks directly, the a1 lines are formed only "
               "where the a1 rate is not zero, an INVALID threshold is tested only where its DEGRADED one holds, the "
               "polhode's own 1 - k^2 is used, and a saturation is dropped where the domain bounds the quantity (the "
               "resonant lines: a numerator <= 1 over at least the orbit rate; the first product of a torque's rate). "
               "Cut since 123f268, checked on the four Monte Carlo sets of section 5 (no class or reason of the double "
               "module changed on any sample, c0 and c1 the same to 9 digits) and by test/test_validity.c in the plain, "
               "FP-trap and sanitizer builds: more saturations and clamps dropped where the domain bounds the quantity "
               "(a torque's rate's product |a| (r0/rp)^2 < 4e33 before its ratio; smax psi, smax <= 1; the nutation "
               "rate, <= 3.6e18; 1 - a^2 (1 - k^2) and 1 - a^2, >= 0 as rounded), the series' half product carried, the "
               "moments sorted by one compare-exchange and the place of k's moment, |L|/I3 formed once (eps_torque and "
               "eps_orbit over it), each case writing its own lines instead of zeroing them first, the separatrix "
               "margin as (|D - I2| / 2D) / (rate (...)) (one saturating product fewer), the saturating product tested "
               "as (x / 1e30) y <= 1 (no division), and the series stopped once 4 term e_n, a bound on its next term, "
               "is below the tolerance. Not done: folding the series into the polhode's AGM loop (about 20 "
               "instructions net, with the loop's fixed count and the series' own stop to reconcile), dropping the "
               "other saturations (the domain does not bound those quantities: rates over a nutation rate that can be "
               "0), and an early exit once the class is INVALID (the reasons, W, S, c0 and c1 of such anchors would then "
               "differ from this reference's). Reaching 500 would take a formulation with fewer saturation points.\n\n");

    fprintf(o, "## 5. Calibration and held-out Monte Carlo\n\n");
    fprintf(o, "**Distributions** (`sim_host/montecarlo.c`, `draw_user`; each sample from its own generator seeded by "
               "(seed, index), so the set does not depend on the number of workers):\n\n");
    fprintf(o, "| | calib | holdout |\n|---|---|---|\n");
    fprintf(o, "| moments (triaxial) | uniform in [1, 3], triangle inequality | uniform in [1, 5] |\n");
    fprintf(o, "| near-axisymmetric | 25 %%: pair split delta log-uniform in [1e-4, 3e-2] (20 %% of them delta = 0), odd moment 0.3 .. 1.95 x the pair | 35 %%, delta in [3e-5, 0.1] |\n");
    fprintf(o, "| body axes | the three moments in a random order (z min, mid or max alike) | same |\n");
    fprintf(o, "| L direction | 80 %% uniform in the body, 10 %% near the separatrix (|sep| log-uniform in [1e-4, 3e-2], a uniform point of that level), 10 %% near a pure spin (largest axis 60 %%, smallest 40 %%, at 1e-3 .. 0.3 rad) | 75 %% / 15 %% (|sep| in [3e-5, 0.1]) / 10 %% |\n");
    fprintf(o, "| spin | |L|/I_max = 0.3 rad/s | 0.5 rad/s |\n");
    fprintf(o, "| e | [0, 0.1] 40 %%, [0.1, 0.5] 30 %%, [0.5, 0.9] 30 %% | same |\n");
    fprintf(o, "| eps (orbit rate at perihelion / spin) | log-uniform [1e-3, 1e-2] | [5e-4, 5e-3] |\n");
    fprintf(o, "| torque | kappa_a log-uniform [0.05, 2]; a0 only 20 %%, a1 only 20 %%, both 60 %% (a1 share 0.05 .. 0.95), random signs | kappa_a in [0.03, 3] |\n");
    fprintf(o, "| horizon | 1 .. 4 orbits from a random mean anomaly, 200 points per orbit | 1 .. 5 orbits, 160 points per orbit |\n\n");
    fprintf(o, "**Definitions.** coverage = fraction of VALID samples whose error is <= err_bound at every grid point; "
               "sharpness = median over VALID samples of `err_bound at the horizon / max error over the grid` (the literal "
               "`max over the grid of err_bound/err` is infinite at the anchor, where the error is 0); recall = must-be-flagged "
               "samples (error > %.1f rad or > %.0f eps anywhere on the grid) that are DEGRADED or INVALID; false alarm = a "
               "DEGRADED or INVALID sample whose error stays below %.0f eps. eps = max(eps_torque, eps_orbit) at perihelion.\n\n",
            MC_BIG_ABS, MC_BIG_EPS, MC_FA_EPS);
    fprintf(o, "**Tuning, and the history of the held-out sets.** The constants of `validity_ref.h` were chosen on the first "
               "800 samples of the calibration seed (and 300 of seed 1); the calibration set below is those 800 and %ld more "
               "of the same seed. Two held-out sets were run before the current code, once each, and each had one miss "
               "that changed how `S` is formed (no constant changed); the generated docs/validity.md of those runs are in "
               "git (commits 4fedd1a and d636627). The second, re-run with the code of the held-out set (commit 123f268), "
               "had three misses, which added the equal-pair rule (no constant changed either):\n\n", st->cal_n > 800 ? st->cal_n - 800 : 0);
    fprintf(o, "1. Seed %llu, with `S = kappa_a (%.1f rate_p/omega_p + [F = 0] (eps_ax + eps_res))`: coverage 99.0 %%, sharpness "
               "5.80, recall 98 of 99. The miss, sample %ld, is a body whose z circulates (F = %.3f), omega_p / omega_n = %.4g, near "
               "the line omega_p - 2 omega_n: a near-resonant line drives a drift whatever F is, so `S` took `eps_res` for every "
               "form. Re-run now: drift %.2e rad/rad, c1 %.2e, largest err/err_bound %.2f, class %s%s.\n", rec_seeds[0], VR_LAG,
            rec_miss[0], st->missed[0].info.F, st->missed[0].vo.res_ratio, st->missed[0].rate, st->missed[0].vo.c1, st->missed[0].worst,
            cls_name(st->missed[0].vo.cls), st->missed[0].worst > 1.0 ? " (flagged, but still above its bound)" : "");
    fprintf(o, "2. Seed %llu, drawn after that change: coverage 98.5 %%, sharpness 5.85, recall 87 of 88. The miss, sample %ld, "
               "spins almost purely about its smallest axis, with z the nearly equal middle one (F = 0, amplitude of l.k %.3g, "
               "omega_p / omega_n = %.4g): the torque tilts l in the body and the slow body-frame motion lets the tilt build up "
               "over 1/omega_n into an effective F ~ rate/omega_n, which eps_ax (proportional to the amplitude) does not see; "
               "`S` took `kappa_a rate_p/omega_n` for the F = 0 forms. Re-run now: drift %.2e rad/rad, c1 %.2e, largest "
               "err/err_bound %.2f, class %s%s.\n\n", rec_seeds[1], rec_miss[1], st->missed[1].vo.amp, st->missed[1].vo.res_ratio,
            st->missed[1].rate, st->missed[1].vo.c1, st->missed[1].worst, cls_name(st->missed[1].vo.cls),
            st->missed[1].worst > 1.0 ? " (flagged, but still above its bound: only VALID promises the bound)" : "");
    {
        static const long pair_miss[3] = {431, 589, 632};
        fprintf(o, "3. Seed %llu again (after the held-out set below): coverage 98.8 %%, sharpness 6.67, recall 86 of 89. The "
                   "misses, samples %ld, %ld and %ld (errors 0.10, 0.19 and 1.5 rad), are exactly axisymmetric bodies spinning "
                   "in the plane of the equal pair with z one of the pair (F -1.000, -1.000, -0.002): D snapped onto the pair, "
                   "l fixed in the body, omega_n = eps_ax = eps_nut = 0, and no indicator saw the neutral drift of section 4; "
                   "that case became INVALID `SLOWNUT` with no bound. Re-run now, their classes:", rec_seeds[1], pair_miss[0],
                pair_miss[1], pair_miss[2]);
        for (k = 0; k < 3; k++) {
            const mc_vsample *v = (NREC > 1 && st->rec_n > pair_miss[k]) ? &st->rec[1][pair_miss[k]] : NULL;
            fprintf(o, "%s %s", k == 0 ? "" : ",", v != NULL && v->ok ? cls_name(v->cls) : "(not run)");
        }
        fprintf(o, ". Of the other sets only seed %llu has such a sample with z in the pair (sample 829, error 2.9 rad, "
                   "DEGRADED `SECULAR` before, INVALID `SLOWNUT` now); seed %llu has one with z the odd axis (sample 708, "
                   "error 8e-6 rad, VALID before and now), seed %llu none.\n\n", rec_seeds[0], st->hold_seed, st->cal_seed);
    }
    fprintf(o, "All three seeds are therefore no longer held out; they are shown again below with the current code, for the "
               "record. The held-out set (seed %llu) was drawn and run once after the second change; the equal-pair rule "
               "came after it and changes none of its classes.\n\n", st->hold_seed);
    st_miss_set(st, mc_report(o, "Calibration set", MC_DIST_CALIB, st->cal_seed, st->cal_n, st->cal, st->cal_wall, st->cal_cpu));
    st_miss_set(st, mc_report(o, "Held-out set", MC_DIST_HOLDOUT, st->hold_seed, st->hold_n, st->hold, st->hold_wall, st->hold_cpu));
    for (k = 0; k < NREC && st->rec_n > 0; k++) {
        char t[96];
        snprintf(t, sizeof t, "Earlier held-out set %d, with the current code (no longer held out)", k + 1);
        st_miss_set(st, mc_report(o, t, MC_DIST_HOLDOUT, rec_seeds[k], st->rec_n, st->rec[k], st->rec_wall[k], st->rec_cpu[k]));
    }
    if (fig != NULL) fprintf(o, "![Monte Carlo](fig/validity_mc.svg)\n\n");
    fprintf(o, "## 6. Reproduce\n\n- `make validate`: everything on this page (and docs/validation.md).\n"
               "- `make montecarlo [N=2000] [SEED=2] [DIST=calib|holdout]`: one set's table, exit 1 if a bar is missed.\n"
               "- `build/host/lvec-validity --family NAME`, `--sample I [e=.. a0=.. a1=.. spin=.. orb=..]`, `--fitfg I`, "
               "`--dump N`, `--dwob N` (with `--seed`, `--dist` before them): the research modes behind sections 1-2.\n"
               "- `test/test_validity.c` (in `make test`): the flight module against this reference (every indicator, c0, c1, "
               "class, reasons), k on another principal axis and off them, the separatrix, the ends of the input domain, "
               "err_bound of every prediction through re-anchor and restore, and coverage and recall of the module on a "
               "fixed small set (calib seed 2, samples 0..35); `vr_mean_inv` and `omega_p` against quadrature.\n\n");
    fprintf(o, "## 7. What this does not cover\n\n"
               "- A torque axis k off the principal axes: the study's bodies all have k on one. The flight module flags it "
               "(LVEC_VAL_R_DOMAIN, at least DEGRADED) and claims no bound there (c0 = pi).\n"
               "- Real missions have eps ~ 1e-5 .. 1e-7; the laws are in dimensionless indicators and first order (or second "
               "order for the drift), verified here for eps 5e-4 .. 1e-2. The class and bound extrapolate through them, not "
               "through a measurement at flight values.\n"
               "- The drift could be removed rather than bounded: for F != 0 it is a rate error from using the instantaneous "
               "|L| and D (an effective F fits the track); a first-order near-identity correction of |L|, D at init would "
               "remove it. Not done: it changes the model, not the indicators.\n"
               "- Other torques, eclipses, and horizons far beyond H_REF (the bound keeps growing linearly; its slope is "
               "calibrated over 1 .. 5 orbits).\n\n");
}

static int write_figs(const char *fig, const study_t *st)
{
    const fam_data *sn = fam_get(st->fd, st->nf, "slownut"), *sne = fam_get(st->fd, st->nf, "slownut_eps");
    const fam_data *sa = fam_get(st->fd, st->nf, "secular_a0"), *pa = fam_get(st->fd, st->nf, "purespin_a0");
    const fam_data *rs = fam_get(st->fd, st->nf, "resonance"), *en = fam_get(st->fd, st->nf, "epsnut");
    const fam_data *ax = fam_get(st->fd, st->nf, "axisym"), *ap = fam_get(st->fd, st->nf, "axisym_pair");
    double x1[FAM_MAX], y1[FAM_MAX], x2[FAM_MAX], y2[FAM_MAX], x3[FAM_MAX], y3[FAM_MAX], x4[FAM_MAX], y4[FAM_MAX];
    double lx[2], ly[2], lx2[2], ly2[2], C, p, dv;
    int k, rc = 0;
    if (fig == NULL) return 0;
    /* slow nutation: err against eps_ax, the bound at the horizon, the fit */
    fam_xy(sn, x1, y1, 1, 0);
    fam_xy(sne, x2, y2, 1, 0);
    for (k = 0; k < sn->n; k++) {
        x3[k] = x1[k];
        y3[k] = sn->r[k].vo.c0 + sn->r[k].vo.c1 * sn->r[k].dnu_end;
    }
    fit_pow(x1, y1, sn->n, &C, &p, &dv);
    law_line(C, p, x1[0] * 0.7, x1[sn->n - 1] * 1.4, lx, ly);
    {
        char lab[96];
        snprintf(lab, sizeof lab, "fit err = %.2f eps_ax^%.2f", C, p);
        ser_t s[4] = {{x1, y1, sn->n, "#1f77b4", "slownut (Is -> 2)", 0, NULL}, {x2, y2, sne->n, "#ff7f0e", "slownut_eps (eps halved)", 0, NULL},
                      {x3, y3, sn->n, "#d62728", "err_bound at the horizon", 0, NULL}, {lx, ly, 2, "#777", lab, 1, "4,3"}};
        rc |= fig_xy(fig, "validity_slownut.svg", "Slow nutation (F = 0): max error against eps_ax = rate_p amp / omega_n",
                     "eps_ax", "max angle averaged vs full over 4 orbits [rad]", 1, 1, s, 4,
                     "Axisymmetric body, z in the equal pair; the nutation slows as the odd moment Is -> the pair.",
                     "First order: halving eps (orange) halves the error; no growth with the horizon.");
    }
    /* secular drift: rate against the torque */
    fam_xy(sa, x1, y1, 0, 1);
    fam_xy(pa, x2, y2, 0, 1);
    for (k = 0; k < sa->n; k++) {
        x3[k] = x1[k];
        y3[k] = sa->r[k].vo.c1;
    }
    for (k = 0; k < pa->n; k++) {
        x4[k] = x2[k];
        y4[k] = pa->r[k].vo.c1;
    }
    fit_pow(x1, y1, sa->n, &C, &p, &dv);
    law_line(C, p, 0.1, 3.0, lx, ly);
    {
        double C2, p2, d2;
        char lab1[96], lab2[96];
        fit_pow(x2, y2, pa->n, &C2, &p2, &d2);
        law_line(C2, p2, 0.1, 3.0, lx2, ly2);
        snprintf(lab1, sizeof lab1, "fit %.3g f^%.2f", C, p);
        snprintf(lab2, sizeof lab2, "fit %.3g f^%.2f", C2, p2);
        {
            ser_t s[6] = {{x1, y1, sa->n, "#1f77b4", "secular_a0 (F = 0, triaxial): drift", 0, NULL},
                          {x2, y2, pa->n, "#2ca02c", "purespin_a0 (lag): drift", 0, NULL},
                          {x3, y3, sa->n, "#d62728", "c1 of the bound, secular_a0", 0, NULL},
                          {x4, y4, pa->n, "#9467bd", "c1 of the bound, purespin_a0", 0, NULL},
                          {lx, ly, 2, "#1f77b4", lab1, 1, "4,3"},
                          {lx2, ly2, 2, "#2ca02c", lab2, 1, "4,3"}};
            rc |= fig_xy(fig, "validity_secular.svg", "Second-order drift: slope of the per-orbit error maxima against the torque",
                         "f = kappa_a (torque scaled, orbit fixed)", "drift [rad per rad of nu]", 1, 1, s, 6,
                         "Least-squares slope of the largest error in each orbit after the first, 4 orbits.",
                         "Slope 2 in the torque: a second-order effect. The bound's c1 stays above it.");
        }
    }
    /* growth: per-orbit maxima and the bound for three cases */
    {
        static double xo[4] = {1, 2, 3, 4}, ya[4], yb[4], yc[4], ba[4], bb[4], bc[4];
        const fam_res *a = &sa->r[2], *b = &pa->r[3], *c = &sn->r[4];
        ser_t s[6] = {{xo, ya, 4, "#1f77b4", "secular_a0 f = 1.43", 1, NULL}, {xo, ba, 4, "#1f77b4", "its bound", 1, "4,3"},
                      {xo, yb, 4, "#2ca02c", "purespin_a0 f = 1", 1, NULL},   {xo, bb, 4, "#2ca02c", "its bound", 1, "4,3"},
                      {xo, yc, 4, "#ff7f0e", "slownut Is = 1.9", 1, NULL},    {xo, bc, 4, "#ff7f0e", "its bound", 1, "4,3"}};
        for (k = 0; k < 4; k++) {
            ya[k] = a->err_orb[k];
            yb[k] = b->err_orb[k];
            yc[k] = c->err_orb[k];
            ba[k] = a->vo.c0 + a->vo.c1 * 2.0 * M_PI * (double)(k + 1);
            bb[k] = b->vo.c0 + b->vo.c1 * 2.0 * M_PI * (double)(k + 1);
            bc[k] = c->vo.c0 + c->vo.c1 * 2.0 * M_PI * (double)(k + 1);
        }
        rc |= fig_xy(fig, "validity_growth.svg", "Error against the horizon: largest error in each orbit, and err_bound at its end",
                     "orbit from the anchor", "angle [rad]", 0, 1, s, 6,
                     "Drift (blue, green): linear growth, covered by c1 |nu - nu0|. Wobble only (orange): flat, covered by c0.", NULL);
    }
    /* resonance */
    {
        double yW[FAM_MAX], yB[FAM_MAX];
        for (k = 0; k < rs->n; k++) {
            x1[k] = rs->x[k];
            y1[k] = rs->r[k].err_max;
            yW[k] = rs->r[k].vo.W;
            yB[k] = rs->r[k].vo.c0 + rs->r[k].vo.c1 * rs->r[k].dnu_end;
        }
        {
            ser_t s[3] = {{x1, y1, rs->n, "#1f77b4", "max error", 1, NULL}, {x1, yW, rs->n, "#777", "W (wobble estimate)", 1, "4,3"},
                          {x1, yB, rs->n, "#d62728", "err_bound at the horizon", 1, NULL}};
            rc |= fig_xy(fig, "validity_resonance.svg", "Resonance omega_p = omega_n: error against the direction of L (cos from the symmetry axis)",
                         "cos of L from the symmetry axis (resonance at 2/3)", "angle [rad]", 0, 1, s, 3,
                         "Axisymmetric prolate body, z in the pair (F = 0). The error is finite at the resonance: e_r turns,",
                         "so the detuning counts no less than the orbit rate; eps_res = rate_p X / max(detuning, nudot_p).");
        }
    }
    /* eps_nut */
    {
        double yB[FAM_MAX];
        for (k = 0; k < en->n; k++) {
            x1[k] = en->r[k].vo.eps_nut;
            y1[k] = en->r[k].err_max;
            yB[k] = en->r[k].vo.c0 + en->r[k].vo.c1 * en->r[k].dnu_end;
        }
        {
            ser_t s[2] = {{x1, y1, en->n, "#1f77b4", "max error", 1, NULL}, {x1, yB, en->n, "#d62728", "err_bound at the horizon", 1, NULL}};
            rc |= fig_xy(fig, "validity_epsnut.svg", "Orbit against nutation: error against eps_nut = nudot_p / omega_n (torque rate fixed)",
                         "eps_nut", "angle [rad]", 1, 1, s, 2, "Slow-nutation body (Is = 1.9); the orbit rate is raised at a fixed torque rate.",
                         "Flat until the orbit rate approaches the nutation frequency.");
        }
    }
    /* near-axisymmetric */
    for (k = 0; k < ax->n; k++) {
        x1[k] = ax->x[k] > 0.0 ? ax->x[k] : 1e-5;
        y1[k] = ax->r[k].err_max;
    }
    for (k = 0; k < ap->n; k++) {
        x2[k] = ap->x[k] > 0.0 ? ap->x[k] : 1e-5;
        y2[k] = ap->r[k].err_max;
    }
    {
        ser_t s[2] = {{x1, y1, ax->n, "#1f77b4", "z the symmetry axis (F != 0)", 1, NULL},
                      {x2, y2, ap->n, "#ff7f0e", "z in the equal pair (F = 0)", 1, NULL}};
        rc |= fig_xy(fig, "validity_axisym.svg", "Near-axisymmetric bodies: error against the split delta of the pair",
                     "delta (delta = 0 drawn at 1e-5)", "max angle [rad]", 1, 1, s, 2, "No effect of its own down to an exactly axisymmetric body.", NULL);
    }
    /* the Monte Carlo: error against the bound, and err/bound against sep_margin */
    {
        long n = st->cal_n + st->hold_n, i, m[6] = {0, 0, 0, 0, 0, 0};
        double *buf = malloc((size_t)(n > 0 ? n : 1) * 12 * sizeof *buf);
        double *X[6], *Y[6], *SX[3], *SY[3];
        long ms[3] = {0, 0, 0};
        static const char *cc[3] = {"#2ca02c", "#ff7f0e", "#d62728"};
        if (buf == NULL) return -1;
        for (i = 0; i < 6; i++) {
            X[i] = buf + 2 * i * n;
            Y[i] = X[i] + n;
        }
        for (i = 0; i < 3; i++) {
            SX[i] = malloc((size_t)(st->cal_n > 0 ? st->cal_n : 1) * 2 * sizeof(double));
            if (SX[i] == NULL) return -1;
            SY[i] = SX[i] + st->cal_n;
        }
        for (i = 0; i < n; i++) {
            const mc_vsample *v = i < st->cal_n ? &st->cal[i] : &st->hold[i - st->cal_n];
            int g = v->cls + (i < st->cal_n ? 0 : 3);
            if (!v->ok) continue;
            X[g][m[g]] = v->bound_end;
            Y[g][m[g]] = v->err_max;
            m[g]++;
            if (i < st->cal_n) {
                SX[v->cls][ms[v->cls]] = fmax(v->vo.sep_margin, 1e-3);
                SY[v->cls][ms[v->cls]] = v->worst;
                ms[v->cls]++;
            }
        }
        {
            static double dx[2] = {1e-7, 10.0}, dy[2] = {1e-7, 10.0};
            ser_t s[7] = {{X[0], Y[0], m[0], "#2ca02c", "calib VALID", 0, NULL},     {X[1], Y[1], m[1], "#ff7f0e", "calib DEGRADED", 0, NULL},
                          {X[2], Y[2], m[2], "#d62728", "calib INVALID", 0, NULL},   {X[3], Y[3], m[3], "#17becf", "holdout VALID", 0, NULL},
                          {X[4], Y[4], m[4], "#bcbd22", "holdout DEGRADED", 0, NULL}, {X[5], Y[5], m[5], "#9467bd", "holdout INVALID", 0, NULL},
                          {dx, dy, 2, "#000", "error = bound", 1, "4,3"}};
            rc |= fig_xy(fig, "validity_mc.svg", "Monte Carlo: max error over the grid against err_bound at the horizon",
                         "err_bound at the horizon [rad]", "max error [rad]", 1, 1, s, 7,
                         "Below the dashed line: the bound holds at the horizon (coverage is checked at every grid point).", NULL);
        }
        {
            static double hx[2] = {1e-3, 1e8}, hy[2] = {1.0, 1.0};
            double vx1[2] = {VR_SEP_INV, VR_SEP_INV}, vx3[2] = {VR_SEP_DEG, VR_SEP_DEG}, vy[2] = {1e-4, 1e3};
            ser_t s[6] = {{SX[0], SY[0], ms[0], cc[0], "VALID", 0, NULL},  {SX[1], SY[1], ms[1], cc[1], "DEGRADED", 0, NULL},
                          {SX[2], SY[2], ms[2], cc[2], "INVALID", 0, NULL}, {hx, hy, 2, "#000", "err = err_bound", 1, "4,3"},
                          {vx1, vy, 2, "#d62728", "INVALID below", 1, "2,3"},   {vx3, vy, 2, "#ff7f0e", "DEGRADED below", 1, "2,3"}};
            rc |= fig_xy(fig, "validity_separatrix.svg", "Calibration Monte Carlo: largest err / err_bound against sep_margin",
                         "sep_margin = |D - I2| / (excursion of D)", "max over the grid of err / err_bound", 1, 1, s, 6,
                         "Below sep_margin ~ 1 the torque can carry D across the separatrix: the bound stops holding.", NULL);
        }
        for (i = 0; i < 3; i++) free(SX[i]);
        free(buf);
    }
    /* W cheap against exact */
    {
        static double dx[2] = {1e-7, 10.0}, dy[2] = {1e-7, 10.0};
        ser_t s[2] = {{st->w_ch, st->w_ex, st->nw, "#1f77b4", "calibration samples", 0, NULL}, {dx, dy, 2, "#000", "equal", 1, "4,3"}};
        rc |= fig_xy(fig, "validity_wobble.svg", "Wobble: exact line sum (fastspec) against the cheap bound W of vr_eval",
                     "W (vr_eval) [rad]", "exact wobble [rad]", 1, 1, s, 2, "Points below the line: W is conservative.", NULL);
    }
    return rc;
}

static void usage(void)
{
    fprintf(stderr,
            "usage: lvec-validity --study [--md FILE] [--fig DIR] [--cal N] [--cal-seed S] [--hold N] [--hold-seed S]\n"
            "                     [--recheck N] [--bench-log FILE]\n"
            "       lvec-validity --mc N [--seed S] [--dist calib|holdout]\n"
            "       research: --dump N | --family NAME | --sample I [mods] | --fitfg I | --dwob N | --vr-stdin\n"
            "                 (--seed S, --dist D before them)\n");
}

int main(int argc, char **argv)
{
    unsigned long long seed = 2ull, cal_seed = CAL_SEED, hold_seed = HOLD_SEED;
    long cal_n = CAL_N, hold_n = HOLD_N, rec_n = RECHECK_N;
    const char *md = NULL, *fig = NULL;
    int dist = MC_DIST_CALIB, i, study = 0;
    for (i = 1; i < argc; i++) {
        const char *a = argv[i];
        int more = i + 1 < argc;
        if (strcmp(a, "--seed") == 0 && more) {
            seed = strtoull(argv[++i], NULL, 10);
        } else if (strcmp(a, "--dist") == 0 && more) {
            const char *d = argv[++i];
            dist = strcmp(d, "legacy") == 0 ? MC_DIST_LEGACY : (strcmp(d, "holdout") == 0 ? MC_DIST_HOLDOUT : MC_DIST_CALIB);
        } else if (strcmp(a, "--mc") == 0 && more) {
            long n = strtol(argv[++i], NULL, 10);
            int k;
            for (k = i + 1; k + 1 < argc; k++) { /* --seed / --dist may also follow */
                if (strcmp(argv[k], "--seed") == 0) seed = strtoull(argv[k + 1], NULL, 10);
                if (strcmp(argv[k], "--dist") == 0) dist = strcmp(argv[k + 1], "holdout") == 0 ? MC_DIST_HOLDOUT : MC_DIST_CALIB;
            }
            return run_set(stdout, dist == MC_DIST_HOLDOUT ? "Held-out set" : "Calibration set", dist, seed, n, NULL);
        } else if (strcmp(a, "--study") == 0) {
            study = 1;
        } else if (strcmp(a, "--md") == 0 && more) {
            md = argv[++i];
        } else if (strcmp(a, "--fig") == 0 && more) {
            fig = argv[++i];
        } else if (strcmp(a, "--cal") == 0 && more) {
            cal_n = strtol(argv[++i], NULL, 10);
        } else if (strcmp(a, "--cal-seed") == 0 && more) {
            cal_seed = strtoull(argv[++i], NULL, 10);
        } else if (strcmp(a, "--hold") == 0 && more) {
            hold_n = strtol(argv[++i], NULL, 10);
        } else if (strcmp(a, "--recheck") == 0 && more) {
            rec_n = strtol(argv[++i], NULL, 10);
        } else if (strcmp(a, "--bench-log") == 0 && more) {
            bench_log = argv[++i];
        } else if (strcmp(a, "--hold-seed") == 0 && more) {
            hold_seed = strtoull(argv[++i], NULL, 10);
        } else if (strcmp(a, "--dump") == 0 && more) {
            return lab_dump(strtol(argv[++i], NULL, 10), seed, dist);
        } else if (strcmp(a, "--family") == 0 && more) {
            return lab_family(argv[++i]);
        } else if (strcmp(a, "--sample") == 0 && more) {
            long idx = strtol(argv[++i], NULL, 10);
            return lab_sample(dist, seed, idx, argc - i - 1, argv + i + 1);
        } else if (strcmp(a, "--fitfg") == 0 && more) {
            return lab_fitfg(dist, seed, strtol(argv[++i], NULL, 10));
        } else if (strcmp(a, "--dwob") == 0 && more) {
            return lab_dwob(strtol(argv[++i], NULL, 10), seed, dist);
        } else if (strcmp(a, "--vr-stdin") == 0) {
            return lab_vr_stdin();
        } else {
            usage();
            return 2;
        }
    }
    if (study) return do_study(md, fig, cal_n, cal_seed, hold_n, hold_seed, rec_n);
    usage();
    return 2;
}
