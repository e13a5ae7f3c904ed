/*
 * validate.c - lvec-validate: the averaged model (flight module) against the
 * full model (DOP853), the O(eps) study of docs/validation.md.
 *   lvec-validate [--md FILE] [--fig DIR] [--check] [--mc N] [--seed S] [SCN...]
 * For every scenario, at its own eps and at eps/2, eps/4 (omega x2, a0 x2 per
 * halving: kappa0 = a0 F r0^2 / (|L| sqrt(mu p)) and the orbit are unchanged,
 * eps_torque ~ a0/|L|^2 and eps_orbit ~ 1/|L| halve):
 *   - the largest angle between averaged (double build) and full l on the grid,
 *     and the ratio of successive errors (first order: 2);
 *   - the float build against the double build on the same grid;
 *   - wall time of the full run against the averaged prediction, same process.
 * Then the full model at several rtol against an independent long-double RK4
 * of the same physics (test/support/ref_full_ld.h), and, with --mc N, the
 * Monte Carlo of montecarlo.h with 1 and with 2 workers.
 * --check: exit 1 if a scenario not flagged near the separatrix has a ratio
 * outside [1.6, 2.4] or an error above VAL_C x eps, or if the full model at
 * rtol 1e-12 misses the reference by more than 1e-7 rad.
 * Figures (SVG, --fig DIR): track_<name>.svg, err_<name>.svg, order.svg.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "avg_run.h"
#include "full_run.h"
#include "lvec.h"
#include "montecarlo.h"
#include "ref_full_ld.h"
#include "scenario.h"
#include "svg.h"
#include "track_plot.h"

#define NLEV 3
#define VAL_C 10.0     /* bar: error <= VAL_C eps */
#define RTOL_FULL 1e-12
#define NAME_MAX_ 64

typedef struct {
    double *l; /* 3 per row */
    double *nu;
    long k, n;
} track_t;

typedef struct {
    char name[NAME_MAX_], path[256];
    scenario_t sc;
    avg_info_t info;
    double eps_t, eps_o, eps;      /* at perihelion, level 0 */
    double err[NLEV], f32[NLEV];   /* [rad] */
    double t_full[NLEV], t_avg_grid[NLEV], t_avg_one[NLEV]; /* [s] wall */
    long rows;
    double *err_t[NLEV];           /* angle per row */
    int sep_flag;
} case_t;

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static double angle(const double a[3], const double b[3])
{
    double x = a[1] * b[2] - a[2] * b[1], y = a[2] * b[0] - a[0] * b[2], z = a[0] * b[1] - a[1] * b[0];
    return atan2(sqrt(x * x + y * y + z * z), a[0] * b[0] + a[1] * b[1] + a[2] * b[2]);
}

static int track_alloc(track_t *t, long n)
{
    t->k = 0;
    t->n = n;
    t->l = malloc((size_t)n * 3 * sizeof(double));
    t->nu = malloc((size_t)n * sizeof(double));
    return (t->l == NULL || t->nu == NULL) ? -1 : 0;
}

static void track_free(track_t *t)
{
    free(t->l);
    free(t->nu);
}

static int keep_avg(const avg_row_t *r, void *ctx)
{
    track_t *t = ctx;
    if (t->k >= t->n) return 1;
    memcpy(t->l + 3 * t->k, r->l_O, sizeof r->l_O);
    t->nu[t->k] = r->nu;
    t->k++;
    return 0;
}

static int count_avg(const avg_row_t *r, void *ctx)
{
    (void)r;
    (*(long *)ctx)++;
    return 0;
}

static void keep_full(double t, double nu, const double l[3], void *ctx)
{
    track_t *tr = ctx;
    (void)t;
    if (tr->k >= tr->n) return;
    memcpy(tr->l + 3 * tr->k, l, 3 * sizeof(double));
    tr->nu[tr->k] = nu;
    tr->k++;
}

static void keep_ref(long k, double t, const double l[3], void *ctx)
{
    track_t *tr = ctx;
    (void)t;
    if (k < tr->n) {
        memcpy(tr->l + 3 * k, l, 3 * sizeof(double));
        tr->k = k + 1;
    }
}

static void scale(scenario_t *sc, double s)
{
    int i;
    for (i = 0; i < 3; i++) sc->omega_B[i] *= s;
    sc->a0 *= s;
    sc->a1 *= s; /* kappa1 = a1 G r0^2 / (|L| sqrt(mu p)) unchanged too */
}

/* time one averaged run (repeated to at least 50 ms) */
static double time_avg(const scenario_t *sc)
{
    char err[256];
    double t0 = now(), t;
    long reps = 0, cnt = 0;
    do {
        if (avg_run_f64(sc, count_avg, &cnt, NULL, err, sizeof err) != 0) return NAN;
        reps++;
        t = now() - t0;
    } while (t < 0.05);
    return t / (double)reps;
}

static void basename_of(const char *path, char *out, size_t n)
{
    const char *b = strrchr(path, '/');
    size_t len;
    b = b ? b + 1 : path;
    len = strcspn(b, ".");
    if (len >= n) len = n - 1;
    memcpy(out, b, len);
    out[len] = '\0';
}

static const char *colors[NLEV] = {"#d62728", "#2ca02c", "#1f4fb4"};

static double period_of(const scenario_t *sc)
{
    return 2.0 * M_PI / (sqrt(sc->mu / (sc->p * sc->p * sc->p)) * pow(1.0 - sc->e * sc->e, 1.5));
}

static int fig_err(const char *path, const case_t *c)
{
    svg_doc d;
    svg_panel A = {80, 60, 420, 330, 0, 1, 0, 1, 0, 0}, B = {590, 60, 420, 330, 0, 1, 0, 1, 0, 0};
    double *x = malloc((size_t)c->rows * 2 * sizeof(double)), *y, P = period_of(&c->sc), ymax = 0.0, nmax = 0.0;
    char title[160], lab[NLEV][48];
    const char *labs[NLEV];
    long k;
    int j;
    if (x == NULL) return -1;
    y = x + c->rows;
    for (k = 0; k < c->rows; k++) x[k] = (double)k * c->sc.dt / P;
    for (j = 0; j < NLEV; j++)
        for (k = 0; k < c->rows; k++) {
            ymax = fmax(ymax, c->err_t[j][k]);
            nmax = fmax(nmax, c->err_t[j][k] / (c->eps / (double)(1 << j)));
        }
    A.x1 = B.x1 = x[c->rows - 1];
    A.y1 = ymax * 1.08;
    B.y1 = nmax * 1.08;
    if (svg_begin(&d, path, 1060, 470) != 0) {
        free(x);
        return -1;
    }
    snprintf(title, sizeof title, "%s: angle between averaged and full l, at eps, eps/2, eps/4%s", c->name,
             c->sep_flag ? " (NEAR THE SEPARATRIX: theory not valid)" : "");
    svg_text(&d, 530, 24, 15, "middle", "#000", title);
    svg_axes(&d, &A, "angle [rad]", "time [orbits]", "angle averaged vs full [rad]");
    svg_axes(&d, &B, "angle / eps (first order: the curves coincide)", "time [orbits]", "angle / eps");
    for (j = 0; j < NLEV; j++) {
        double e = c->eps / (double)(1 << j);
        svg_band(&d, &A, x, c->err_t[j], c->err_t[j], c->rows, colors[j], 0.45);
        for (k = 0; k < c->rows; k++) y[k] = c->err_t[j][k] / e;
        svg_band(&d, &B, x, y, y, c->rows, colors[j], 0.35);
        snprintf(lab[j], sizeof lab[j], "eps = %.2e (x%d spin)", e, 1 << j);
        labs[j] = lab[j];
    }
    svg_legend(&d, &A, 0, NLEV, labs, colors, NULL, NULL);
    svg_text(&d, 80, 440, 12, "start", "#000",
             "eps = max(eps_torque, eps_orbit) at perihelion; eps/2 and eps/4: spin and a0 doubled per halving (kappa0 and the orbit fixed).");
    svg_text(&d, 80, 458, 12, "start", "#000",
             "Bands: min..max of the angle over the grid points in each pixel column; the fast oscillation is the nutation the averaging removes.");
    free(x);
    return svg_end(&d);
}

static int fig_order(const char *path, const case_t *cs, int nc)
{
    svg_doc d;
    svg_panel A = {90, 60, 560, 420, 1e-4, 1e-1, 1e-6, 1, 1, 1};
    static const char *pal[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b",
                                "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
    const char *labs[12], *cols[12], *dash[12];
    double lo = 1e9, hi = 0, elo = 1e9, ehi = 0;
    int i, j, n = 0;
    for (i = 0; i < nc; i++)
        for (j = 0; j < NLEV; j++) {
            double e = cs[i].eps / (double)(1 << j);
            lo = fmin(lo, e);
            hi = fmax(hi, e);
            if (cs[i].err[j] > 0) {
                elo = fmin(elo, cs[i].err[j]);
                ehi = fmax(ehi, cs[i].err[j]);
            }
        }
    A.x0 = pow(10.0, floor(log10(lo)));
    A.x1 = pow(10.0, ceil(log10(hi)));
    A.y0 = pow(10.0, floor(log10(elo)));
    A.y1 = pow(10.0, ceil(log10(ehi)));
    if (svg_begin(&d, path, 960, 570) != 0) return -1;
    svg_text(&d, 480, 26, 15, "middle", "#000", "Largest angle averaged vs full against eps, every scenario");
    svg_axes(&d, &A, NULL, "eps = max(eps_torque, eps_orbit) at perihelion", "max angle averaged vs full [rad]");
    for (i = 0; i < nc && n < 10; i++) {
        double x[NLEV], y[NLEV];
        for (j = 0; j < NLEV; j++) {
            x[j] = cs[i].eps / (double)(1 << j);
            y[j] = cs[i].err[j];
        }
        svg_line(&d, &A, x, y, NLEV, pal[n % 10], 1.6, cs[i].sep_flag ? "4,3" : NULL);
        svg_dots(&d, &A, x, y, NLEV, pal[n % 10], 3.0);
        labs[n] = cs[i].name;
        cols[n] = pal[n % 10];
        dash[n] = cs[i].sep_flag ? "4,3" : NULL;
        n++;
    }
    {   /* slope-1 guides: err = C eps for C = 0.1, 1, 10 */
        static const double Cg[3] = {0.1, 1.0, 10.0};
        for (i = 0; i < 3; i++) {
            double x[2] = {A.x0, A.x1}, y[2] = {Cg[i] * A.x0, Cg[i] * A.x1};
            char b[32];
            svg_line(&d, &A, x, y, 2, "#999", 0.8, "2,4");
            snprintf(b, sizeof b, "%g eps", Cg[i]);
            if (Cg[i] * A.x1 <= A.y1 && Cg[i] * A.x1 > A.y0) {
                svg_text(&d, svg_px(&A, A.x1) + 4, svg_py(&A, Cg[i] * A.x1) + 4, 10, "start", "#777", b);
            } else if (Cg[i] * A.x1 > A.y1 && A.y1 / Cg[i] > A.x0) {
                svg_text(&d, svg_px(&A, A.y1 / Cg[i]), svg_py(&A, A.y1) - 4, 10, "middle", "#777", b);
            }
        }
    }
    {
        svg_panel L = A;
        L.x = A.x + A.w + 60;
        L.w = 1;
        svg_legend(&d, &L, 0, n, labs, cols, dash, NULL);
    }
    svg_text(&d, 90, 555, 12, "start", "#000",
             "Dotted grey: slope 1 (error proportional to eps). Dashed: flagged near the separatrix, where the averaging does not hold.");
    return svg_end(&d);
}

/* Run one scenario at the three levels. Returns 0 or -1. */
static int run_case(case_t *c, const char *figdir)
{
    char err[256];
    int j;
    long k;
    track_t keep_a0 = {0}, keep_f0 = {0};
    c->rows = scenario_rows(&c->sc);
    c->eps_t = full_eps_torque(&c->sc, c->sc.t_peri);
    c->eps_o = full_eps_orbit(&c->sc, c->sc.t_peri);
    c->eps = fmax(c->eps_t, c->eps_o);
    for (j = 0; j < NLEV; j++) {
        scenario_t s = c->sc, one;
        track_t a, f, a32;
        double t0;
        avg_info_t info;
        scale(&s, (double)(1 << j));
        if (track_alloc(&a, c->rows) || track_alloc(&f, c->rows) || track_alloc(&a32, c->rows)) return -1;
        if (avg_run_f64(&s, keep_avg, &a, &info, err, sizeof err) != 0 ||
            avg_run_f32(&s, keep_avg, &a32, NULL, err, sizeof err) != 0) {
            fprintf(stderr, "lvec-validate: %s: %s\n", c->name, err);
            return -1;
        }
        if (j == 0) {
            c->info = info;
            c->sep_flag = (info.flags & LVEC_FLAG_NEAR_SEPARATRIX) != 0;
        }
        t0 = now();
        if (full_run(&s, RTOL_FULL, keep_full, &f, err, sizeof err) != 0 || f.k != c->rows) {
            fprintf(stderr, "lvec-validate: %s: %s\n", c->name, err);
            return -1;
        }
        c->t_full[j] = now() - t0;
        c->t_avg_grid[j] = time_avg(&s);
        one = s;
        one.dt = s.t_end - s.t_start; /* init + predictions at both ends */
        c->t_avg_one[j] = time_avg(&one);
        c->err_t[j] = malloc((size_t)c->rows * sizeof(double));
        if (c->err_t[j] == NULL) return -1;
        c->err[j] = c->f32[j] = 0.0;
        for (k = 0; k < c->rows; k++) {
            c->err_t[j][k] = angle(a.l + 3 * k, f.l + 3 * k);
            c->err[j] = fmax(c->err[j], c->err_t[j][k]);
            c->f32[j] = fmax(c->f32[j], angle(a.l + 3 * k, a32.l + 3 * k));
        }
        track_free(&a32);
        if (j == 0) {
            keep_a0 = a;
            keep_f0 = f;
        } else {
            track_free(&a);
            track_free(&f);
        }
        fprintf(stderr, "  %-16s eps %.3e: max angle %.3e rad, f32-f64 %.2e rad, full %.3f s\n", c->name,
                c->eps / (double)(1 << j), c->err[j], c->f32[j], c->t_full[j]);
    }
    if (figdir != NULL) {
        char p[512], note[256];
        double k0 = c->info.kappa0, wn = sqrt(1.0 + k0 * k0);
        track_plot_t tp = {c->rows, keep_a0.nu, keep_a0.l, keep_f0.l, {0.0, -1.0 / wn, k0 / wn}, NULL, note};
        char title[200];
        snprintf(title, sizeof title, "%s: track of l, averaged vs full, at eps = %.2e (kappa0 = %.3f, F = %.3f, e = %.1f)%s",
                 c->name, c->eps, k0, c->info.F, c->sc.e, c->sep_flag ? " - near the separatrix" : "");
        tp.title = title;
        if (c->sc.a1 != 0.0) {
            snprintf(note, sizeof note, "a1 != 0: l does not move on a cone; the dashed cone is the a1 = 0 motion about Omega = (0, -1, %.4f).", k0);
        } else {
            snprintf(note, sizeof note, "Cone axis from the module's kappa0: Omega = kappa0 e_r - n = (0, -1, %.4f) in (tau, n, e_r).", k0);
        }
        snprintf(p, sizeof p, "%s/track_%s.svg", figdir, c->name);
        if (track_plot_svg(p, &tp) != 0) return -1;
        snprintf(p, sizeof p, "%s/err_%s.svg", figdir, c->name);
        if (fig_err(p, c) != 0) return -1;
    }
    track_free(&keep_a0);
    track_free(&keep_f0);
    return 0;
}

/* full model at several rtol against the long-double RK4 reference */
typedef struct {
    char name[NAME_MAX_];
    double h, span, e, ref_self, t_ref;
    double rtol[4], dev[4];
    long steps;
} refcmp_t;

static const double ref_rtols[4] = {1e-8, 1e-10, 1e-12, 1e-13};

static int run_ref(const case_t *c, double h, double span, refcmp_t *r)
{
    track_t a, b, f;
    char err[256];
    double t0;
    long k, rows;
    int i;
    scenario_t sc = c->sc;
    if (sc.t_end - sc.t_start > span) sc.t_end = sc.t_start + span;
    rows = scenario_rows(&sc);
    snprintf(r->name, sizeof r->name, "%s", c->name);
    r->h = h;
    r->span = sc.t_end - sc.t_start;
    r->e = sc.e;
    if (track_alloc(&a, rows) || track_alloc(&b, rows) || track_alloc(&f, rows)) return -1;
    t0 = now();
    r->steps = ref_full_ld_run(&sc, h, keep_ref, &a);
    r->t_ref = now() - t0;
    if (r->steps < 0 || ref_full_ld_run(&sc, 2.0 * h, keep_ref, &b) < 0) return -1;
    r->ref_self = 0.0;
    for (k = 0; k < rows; k++) r->ref_self = fmax(r->ref_self, angle(a.l + 3 * k, b.l + 3 * k));
    for (i = 0; i < 4; i++) {
        f.k = 0;
        r->rtol[i] = ref_rtols[i];
        if (full_run(&sc, ref_rtols[i], keep_full, &f, err, sizeof err) != 0) return -1;
        r->dev[i] = 0.0;
        for (k = 0; k < rows; k++) r->dev[i] = fmax(r->dev[i], angle(a.l + 3 * k, f.l + 3 * k));
    }
    track_free(&a);
    track_free(&b);
    track_free(&f);
    fprintf(stderr, "  reference %s: h %.1e s, self %.2e, full rtol 1e-12 vs ref %.2e rad\n", c->name, h,
            r->ref_self, r->dev[2]);
    return 0;
}

static const char *regime_name(const case_t *c)
{
    const double *I = c->sc.inertia_B;
    double mx = fmax(I[0], fmax(I[1], I[2])), mn = fmin(I[0], fmin(I[1], I[2]));
    int axi = (I[0] == I[1]);
    if (c->info.F == 0.0) return "z intermediate (F = 0)";
    if (axi) return I[2] < I[0] ? "axisymmetric, z min" : "axisymmetric, z max";
    if (I[2] == mn) return "z min, circulating";
    if (I[2] == mx) return "z max, circulating";
    return "?";
}

int main(int argc, char **argv)
{
    const char *md_path = NULL, *figdir = NULL;
    long mc_n = 0;
    unsigned long long seed = 20240601ull;
    int check = 0, nc = 0, i, j, fails = 0;
    case_t *cs = calloc((size_t)argc, sizeof *cs);
    refcmp_t ref[2];
    int nref = 0;
    mc_summary mc1, mc2;
    mc_sample *smp = NULL, *smp2 = NULL;
    int mc_same = 0, k;
    char loadavg[64] = "?";
    const char *mc_note = "";
    char mc_note_buf[900];
    static const char *mc_class[MC_NCLASS] = {"all", "body z circulating (F != 0)", "F = 0",
                                              "eps_nut <= 0.02 (any F)"};
    FILE *md = NULL;
    double t_start = now();
    if (cs == NULL) return 2;
    for (i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--md") == 0 && i + 1 < argc) {
            md_path = argv[++i];
        } else if (strcmp(argv[i], "--fig") == 0 && i + 1 < argc) {
            figdir = argv[++i];
        } else if (strcmp(argv[i], "--check") == 0) {
            check = 1;
        } else if (strcmp(argv[i], "--mc") == 0 && i + 1 < argc) {
            mc_n = strtol(argv[++i], NULL, 10);
        } else if (strcmp(argv[i], "--seed") == 0 && i + 1 < argc) {
            seed = strtoull(argv[++i], NULL, 10);
        } else if (argv[i][0] == '-') {
            fprintf(stderr, "usage: lvec-validate [--md FILE] [--fig DIR] [--check] [--mc N] [--seed S] [SCN...]\n");
            return 2;
        } else {
            char err[256];
            case_t *c = &cs[nc];
            snprintf(c->path, sizeof c->path, "%s", argv[i]);
            basename_of(argv[i], c->name, sizeof c->name);
            if (scenario_load(argv[i], &c->sc, err, sizeof err) != 0) {
                fprintf(stderr, "lvec-validate: %s: %s\n", argv[i], err);
                return 2;
            }
            nc++;
        }
    }
    if (nc > 0) fprintf(stderr, "lvec-validate: O(eps) study, %d scenarios x %d levels\n", nc, NLEV);
    for (i = 0; i < nc; i++) {
        if (run_case(&cs[i], figdir) != 0) return 2;
    }
    /* independent reference (slow in long double, with a Kepler solve per
     * stage): the first unflagged scenario with e = 0 and the first with
     * 0 < e <= 0.3 */
    for (i = 0; i < nc && nref < 2; i++) {
        int want = (nref == 0 || cs[i].sc.e != ref[0].e) && cs[i].sc.e <= 0.3;
        if (cs[i].sep_flag || !want || (nref == 0 && cs[i].sc.e != 0.0)) continue;
        if (run_ref(&cs[i], 1e-2, 14400.0, &ref[nref]) != 0) return 2;
        nref++;
    }
    if (figdir != NULL && nc > 0) {
        char p[512];
        snprintf(p, sizeof p, "%s/order.svg", figdir);
        if (fig_order(p, cs, nc) != 0) return 2;
    }
    if (mc_n > 0) {
        FILE *la = fopen("/proc/loadavg", "r");
        if (la != NULL) {
            if (fgets(loadavg, sizeof loadavg, la) != NULL) loadavg[strcspn(loadavg, " ")] = '\0';
            fclose(la);
        }
        smp = calloc((size_t)mc_n, sizeof *smp);
        if (smp == NULL) return 2;
        fprintf(stderr, "lvec-validate: Monte Carlo, %ld samples, seed %llu: 1 worker...\n", mc_n, seed);
        if (mc_run(mc_n, seed, 1, smp, &mc1) != 0) return 2;
        fprintf(stderr, "lvec-validate: ... 2 workers...\n");
        smp2 = calloc((size_t)mc_n, sizeof *smp2);
        if (smp2 == NULL || mc_run(mc_n, seed, 2, smp2, &mc2) != 0) return 2;
        {
            long big = 0, big_f0 = 0, big_slow = 0, big_flag = 0, ok_valid = 0, n_valid = 0;
            for (i = 0; i < mc_n; i++) {
                if (!smp2[i].ok) continue;
                if (smp2[i].vcls == LVEC_VALID) {
                    n_valid++;
                    ok_valid += smp2[i].err <= 10.0 * smp2[i].eps;
                }
                if (!(smp2[i].err > 10.0 * smp2[i].eps)) continue;
                big++;
                big_f0 += !smp2[i].z_circ;
                big_slow += smp2[i].eps_nut > MC_NUT_MAX;
                big_flag += smp2[i].vcls != LVEC_VALID;
            }
            snprintf(mc_note_buf, sizeof mc_note_buf,
                     "%ld of the %ld samples have angle > 10 eps: %ld of them with F = 0 (body z not the circulation "
                     "axis, so the averaged L stays fixed) and %ld with eps_nut > %.2f (a slow nutation). docs/validity.md "
                     "finds the causes (the wobble of a slow nutation, resonances between precession and nutation, the "
                     "separatrix, a second-order drift) and defines a validity class: it flags %ld of these %ld as DEGRADED "
                     "or INVALID; %ld of its %ld VALID samples are within 10 eps.",
                     big, mc_n, big_f0, big_slow, MC_NUT_MAX, big_flag, big, ok_valid, n_valid);
            mc_note = mc_note_buf;
        }
        mc_same = 1;
        for (i = 0; i < mc_n; i++) {
            if (!(smp[i].err == smp2[i].err) && !(isnan(smp[i].err) && isnan(smp2[i].err))) mc_same = 0;
        }
    }

    /* ---- report: stdout (text) and optional Markdown ---- */
    if (md_path != NULL) {
        md = fopen(md_path, "w");
        if (md == NULL) {
            perror(md_path);
            return 2;
        }
    }
    if (nc > 0) {
        printf("\n%-16s %9s | %10s %10s %10s | %6s %6s | %7s | %9s %9s %9s\n", "scenario", "eps", "err eps", "err eps/2",
               "err eps/4", "ratio1", "ratio2", "err/eps", "f32 eps", "f32 eps/2", "f32 eps/4");
        for (i = 0; i < nc; i++) {
            case_t *c = &cs[i];
            double r1 = c->err[0] / c->err[1], r2 = c->err[1] / c->err[2];
            int miss = !c->sep_flag && (r1 < 1.6 || r1 > 2.4 || r2 < 1.6 || r2 > 2.4 || c->err[0] > VAL_C * c->eps);
            fails += miss;
            printf("%-16s %9.3e | %10.3e %10.3e %10.3e | %6.3f %6.3f | %7.3f | %9.2e %9.2e %9.2e%s\n", c->name, c->eps,
                   c->err[0], c->err[1], c->err[2], r1, r2, c->err[0] / c->eps, c->f32[0], c->f32[1], c->f32[2],
                   c->sep_flag ? "  (near separatrix: no bar)" : (miss ? "  MISS" : ""));
        }
        printf("\n%-16s | %10s %10s %10s | %11s %11s | %9s %9s\n", "cost", "full eps", "full eps/2", "full eps/4",
               "avg grid", "avg 1 pred", "full/grid", "full/1");
        for (i = 0; i < nc; i++) {
            case_t *c = &cs[i];
            printf("%-16s | %9.3fs %9.3fs %9.3fs | %9.1fus %9.2fus | %9.0f %9.0f\n", c->name, c->t_full[0], c->t_full[1],
                   c->t_full[2], 1e6 * c->t_avg_grid[0], 1e6 * c->t_avg_one[0], c->t_full[0] / c->t_avg_grid[0],
                   c->t_full[0] / c->t_avg_one[0]);
        }
    }
    for (j = 0; j < nref; j++) {
        printf("\nreference %s over %.0f s (long-double RK4, h = %.1e s, %ld steps, %.1f s; |ref(h) - ref(2h)| = %.2e rad):\n",
               ref[j].name, ref[j].span, ref[j].h, ref[j].steps, ref[j].t_ref, ref[j].ref_self);
        for (i = 0; i < 4; i++) {
            printf("  full_run rtol %.0e: max angle vs reference %.3e rad\n", ref[j].rtol[i], ref[j].dev[i]);
        }
        if (ref[j].dev[2] > 1e-7) fails++;
    }
    if (mc_n > 0) {
        printf("\nMonte Carlo: %ld samples (seed %llu), %ld failed; results with 1 and 2 workers %s\n", mc_n, seed,
               mc2.failed, mc_same ? "identical" : "DIFFER");
        printf("  %-30s %5s | %10s %10s %10s | %8s %8s %8s\n", "class", "n", "median", "p95", "max", "med/eps",
               "p95/eps", "max/eps");
        for (k = 0; k < MC_NCLASS; k++) {
            const mc_stats *st = &mc2.cls[k];
            printf("  %-30s %5ld | %10.3e %10.3e %10.3e | %8.3f %8.3f %8.3f\n", mc_class[k], st->n, st->med, st->p95,
                   st->max, st->nmed, st->np95, st->nmax);
        }
        printf("  %s\n", mc_note);
        printf("  wall time: 1 worker %.2f s (CPU %.2f s), 2 workers %.2f s (CPU %.2f s): speed-up %.2f (load average before: %s)\n",
               mc1.wall, mc1.cpu, mc2.wall, mc2.cpu, mc1.wall / mc2.wall, loadavg);
    }
    if (md != NULL) {
        fprintf(md, "# Validation of the averaged model against the full dynamics\n\n");
        fprintf(md, "*Generated by `make validate` (`build/host/lvec-validate --md docs/validation.md --fig docs/fig --check --mc %ld "
                    "sim_host/scenarios/validate/*.scn`); do not edit, re-run it. Source: `sim_host/validate.c`.*\n\n", mc_n);
        fprintf(md, "The flight module predicts `l = L/|L|` from the first-order averaged theory (docs/theory.md). Here it is "
                    "compared with the full rigid-body + SRP + Kepler motion integrated by DOP853 in double precision "
                    "(`full_run`, rtol %.0e, docs/sim_host.md), on scenarios scaled so that the full run takes seconds: a "
                    "fictitious orbit of hours (p = r0 = 1e7 m) and a spin of ~0.3 rad/s, so that eps is 1e-2 .. 1e-3.\n\n", RTOL_FULL);
        fprintf(md, "**Small parameters.** `eps_torque = |a0| (r0/R)^2 / (|L|^2/I_max)` and `eps_orbit = (dnu/dt) / (|L|/I_max)`, "
                    "both at perihelion (their largest values); `eps = max` of the two. **Halving eps:** the body rate and `a0` are "
                    "doubled together (and `a1`). Then `kappa0 = a0 F r0^2 / (|L| sqrt(mu p))` (and `kappa1`, with `a1 G`) is unchanged, the orbit is unchanged, so the "
                    "averaged solution as a function of `nu` (and of time) is the same, while `eps_torque ~ a0/|L|^2` and "
                    "`eps_orbit ~ 1/|L|` both halve. The error is the largest angle between the two `l` over the scenario's output "
                    "grid. First order means each halving halves it: the ratio of successive errors is about 2.\n\n");
        fprintf(md, "## Scenarios\n\n| scenario | body | e | a0 [N m] | a1 [N m] | F | G | kappa0 | sep | eps_torque | eps_orbit | horizon [orbits] | rows |\n"
                    "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
        for (i = 0; i < nc; i++) {
            case_t *c = &cs[i];
            fprintf(md, "| %s%s | %s | %.1f | %.2e | %.2e | %.4f | %.4f | %.4f | %.2e | %.2e | %.2e | %.2f | %ld |\n", c->name,
                    c->sep_flag ? " (flagged)" : "", regime_name(c), c->sc.e, c->sc.a0, c->sc.a1, c->info.F, c->info.G, c->info.kappa0,
                    c->info.sep, c->eps_t, c->eps_o, (c->sc.t_end - c->sc.t_start) / period_of(&c->sc), c->rows);
        }
        fprintf(md, "\n`sep = (D - I2)/(Imax - Imin)`, `D = |L|^2/2T`, from the module's state; the module flags "
                    "`LVEC_FLAG_NEAR_SEPARATRIX` when `|sep| < 1e-3`. Scenario files: `sim_host/scenarios/validate/`.\n\n");
        fprintf(md, "## First order in eps\n\n| scenario | eps | max angle at eps [rad] | at eps/2 | at eps/4 | ratio eps : eps/2 | "
                    "ratio eps/2 : eps/4 | angle/eps at eps | verdict |\n|---|---|---|---|---|---|---|---|---|\n");
        for (i = 0; i < nc; i++) {
            case_t *c = &cs[i];
            double r1 = c->err[0] / c->err[1], r2 = c->err[1] / c->err[2];
            int miss = !c->sep_flag && (r1 < 1.6 || r1 > 2.4 || r2 < 1.6 || r2 > 2.4 || c->err[0] > VAL_C * c->eps);
            fprintf(md, "| %s | %.2e | %.3e | %.3e | %.3e | %.3f | %.3f | %.2f | %s |\n", c->name, c->eps, c->err[0], c->err[1],
                    c->err[2], r1, r2, c->err[0] / c->eps,
                    c->sep_flag ? "**near the separatrix: theory not valid**" : (miss ? "**MISS**" : "first order"));
        }
        fprintf(md, "\nBars of `--check` (scenarios not flagged): both ratios in [1.6, 2.4] and max angle <= %.0f eps. "
                    "Figure: [docs/fig/order.svg](fig/order.svg) (max angle against eps, log-log, every scenario).\n\n", VAL_C);
        fprintf(md, "## Float build against double build\n\nThe same runs, flight module compiled with `LVEC_DOUBLE=0` against "
                    "`LVEC_DOUBLE=1` (largest angle over the grid). It is far below the model error.\n\n"
                    "| scenario | f32 vs f64 at eps [rad] | at eps/2 | at eps/4 |\n|---|---|---|---|\n");
        for (i = 0; i < nc; i++) {
            fprintf(md, "| %s | %.2e | %.2e | %.2e |\n", cs[i].name, cs[i].f32[0], cs[i].f32[1], cs[i].f32[2]);
        }
        fprintf(md, "\n## Cost: full integration against the averaged prediction\n\nWall time in the same process (a report, "
                    "not a test; the machine is shared, so take the figures to a factor ~1.5). *avg grid*: `avg_run_f64` over the "
                    "whole output grid (init + one prediction per row); *avg one*: init and the predictions at both ends only "
                    "(a prediction's cost does not depend on the horizon). The full run's cost grows with the number of spin "
                    "periods, so doubles per halving of eps.\n\n"
                    "| scenario | rows | full at eps [s] | at eps/2 [s] | at eps/4 [s] | avg grid [ms] | avg one [us] | full / avg grid | full / avg one |\n"
                    "|---|---|---|---|---|---|---|---|---|\n");
        for (i = 0; i < nc; i++) {
            case_t *c = &cs[i];
            fprintf(md, "| %s | %ld | %.3f | %.3f | %.3f | %.3f | %.2f | %.0f | %.2e |\n", c->name, c->rows, c->t_full[0],
                    c->t_full[1], c->t_full[2], 1e3 * c->t_avg_grid[0], 1e6 * c->t_avg_one[0],
                    c->t_full[0] / c->t_avg_grid[0], c->t_full[0] / c->t_avg_one[0]);
        }
        fprintf(md, "\n## The full model against an independent integration\n\n`lvec-sim --model full` is `full_run` at rtol "
                    "1e-12. It is checked against `test/support/ref_full_ld.c`, written separately and formulated differently: "
                    "long double, the state in OXYZ (L_O and the attitude matrix instead of L_B and a quaternion), the true "
                    "anomaly from Kepler's equation at every stage instead of integrated, classical RK4 at a fixed step. "
                    "The reference's own error is bounded by `|ref(h) - ref(2h)|` (about 15 times the error of ref(h), RK4 being "
                    "fourth order). Largest angle over the grid (the first 4 hours at most), base eps:\n\n"
                    "| scenario | span [s] | RK4 step h [s] | steps | ref(h) vs ref(2h) [rad] | full rtol 1e-8 | 1e-10 | 1e-12 (lvec-sim) | 1e-13 |\n"
                    "|---|---|---|---|---|---|---|---|---|\n");
        for (j = 0; j < nref; j++) {
            fprintf(md, "| %s | %.0f | %.1e | %ld | %.2e | %.2e | %.2e | %.2e | %.2e |\n", ref[j].name, ref[j].span, ref[j].h, ref[j].steps,
                    ref[j].ref_self, ref[j].dev[0], ref[j].dev[1], ref[j].dev[2], ref[j].dev[3]);
        }
        fprintf(md, "\nBar: <= 1e-7 rad at rtol 1e-12. `test/test_validate.c` checks the same on a shorter run.\n\n");
        if (mc_n > 0) {
            fprintf(md, "## Monte Carlo\n\n%ld dispersed scenarios (seed %llu; `make montecarlo-legacy N=...` runs another size), "
                        "dispersion as in `sim_host/montecarlo.h`: moments in [1, 3] kg m^2 in any order, attitude uniform, "
                        "body direction of L uniform (|sep| < %.2f redrawn: the separatrix is excluded), |L|/I_max = 0.3 rad/s, "
                        "e in [0, 0.6], eps log-uniform in [2e-3, 1e-2], a0 of either sign with eps_torque 0.3 .. 1 x eps, one "
                        "orbit from a random epoch, 400 grid points.\n\n", mc_n, seed, MC_SEP_MIN);
            fprintf(md, "| class | samples | median angle [rad] | p95 | max | median angle/eps | p95 | max |\n"
                        "|---|---|---|---|---|---|---|---|\n");
            for (k = 0; k < MC_NCLASS; k++) {
                const mc_stats *st = &mc2.cls[k];
                fprintf(md, "| %s | %ld | %.2e | %.2e | %.2e | %.2f | %.2f | %.2f |\n", mc_class[k], st->n, st->med,
                        st->p95, st->max, st->nmed, st->np95, st->nmax);
            }
            fprintf(md, "\n`eps_nut` = orbit rate at perihelion x nutation period / 2 pi: the orbit against the *nutation*, "
                        "which the averaging also needs to be fast. `eps` (spin-based) does not see it: when two moments are "
                        "close, or the motion is near the separatrix, the nutation period 4K/beta is many spin periods. "
                        "%s\n\n", mc_note);
            fprintf(md, "Failed runs: %ld. The samples are the same whatever the number of workers (each is drawn from "
                        "its own generator): the 1-worker and 2-worker results are %s. Wall time: 1 worker %.2f s (CPU %.2f s), "
                        "2 workers %.2f s (CPU %.2f s), **speed-up %.2f** on this 2-core machine (load average %s just before the runs; CPU/wall "
                        "with 2 workers %.2f, where 2 would mean both cores were this job's: other jobs share the machine, so the "
                        "speed-up is bounded by what they left).\n\n", mc2.failed,
                        mc_same ? "identical" : "**different**", mc1.wall, mc1.cpu, mc2.wall, mc2.cpu, mc1.wall / mc2.wall,
                        loadavg, mc2.cpu / mc2.wall);
        }
        fprintf(md, "## Figures\n\n");
        for (i = 0; i < nc; i++) {
            fprintf(md, "- %s: [track](fig/track_%s.svg), [angle over time](fig/err_%s.svg)\n", cs[i].name, cs[i].name, cs[i].name);
        }
        fprintf(md, "\nThe track figures show `l` in two Lambert equal-area maps. Left, the frame that turns with the Sun line, "
                    "centred on the cone axis OP (`Omega = kappa0 e_r - n`, from the module's kappa0): there the averaged track "
                    "is the fixed dashed circle and the full track wiggles about it. Right, OXYZ centred on the orbit normal, "
                    "with the path of the turning cone axis dashed. This is the frame a reader knows; the left one is where the "
                    "theory is simple.\n\n");
        for (i = 0; i < nc && i < 2; i++) {
            fprintf(md, "![%s track](fig/track_%s.svg)\n\n![%s error](fig/err_%s.svg)\n\n", cs[i].name, cs[i].name, cs[i].name,
                    cs[i].name);
        }
        fprintf(md, "![order](fig/order.svg)\n\n");
        for (i = 0; i < nc; i++) {
            if (cs[i].sep_flag) {
                fprintf(md, "Near the separatrix (%s): ![%s error](fig/err_%s.svg)\n\n", cs[i].name, cs[i].name, cs[i].name);
            }
        }
        fprintf(md, "Total run time of this report: %.0f s.\n", now() - t_start);
        fclose(md);
    }
    printf("\nlvec-validate: %.0f s%s\n", now() - t_start, fails ? "" : "");
    if (check && fails > 0) {
        printf("lvec-validate: %d check(s) missed\n", fails);
        return 1;
    }
    for (i = 0; i < nc; i++)
        for (j = 0; j < NLEV; j++) free(cs[i].err_t[j]);
    free(cs);
    free(smp);
    free(smp2);
    return 0;
}
