/*
 * main.c - lvec-sim, the host CLI (docs/cli.md).
 *   lvec-sim [--model averaged|full|compare|avgode] [--precision double|float]
 *            [--csv FILE] [--rtol R] [--window DAYS] [--attitude] [--illum]
 *            [--init omega|lt] SCENARIO
 *   lvec-sim --fit TELEMETRY.csv [--fit-a1] [--sigma S] [--sigma-a0 S] [--sigma-a1 S]
 *            [--precision double|float] SCENARIO
 * Writes CSV (header first; first five columns t,nu,lx,ly,lz; --attitude and --illum
 * append the columns of xcols[]) to stdout or FILE;
 * --fit writes key = value lines (a0, sigma_a0, [a1, sigma_a1,] rms, n, rejected).
 * Exit codes: 0 success; 2 bad option or scenario, output failure or failed
 * integration (one line on stderr; a bad scenario writes no CSV).
 */
#include <errno.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <math.h>

#include "avg_ode.h"
#include "avg_run.h"
#include "fit_run.h"
#include "full_run.h"
#include "module_domain.h"
#include "scenario.h"

#define STR_(x) #x
#define STR(x) STR_(x)

#define COMPARE_HEADER AVG_HEADER_BASE ",lx_full,ly_full,lz_full,angle,eps_torque,eps_orbit,validity,err_bound"

#define USAGE "usage: lvec-sim [--model averaged|full|compare|avgode] [--precision double|float]\n" \
              "                [--csv FILE] [--rtol R] [--window DAYS] [--attitude] [--illum]\n" \
              "                [--init omega|lt] SCENARIO\n"                                     \
              "       lvec-sim --fit TELEMETRY.csv [--fit-a1] [--sigma S] [--sigma-a0 S] [--sigma-a1 S]\n" \
              "                [--precision double|float] SCENARIO\n"

/* --help; docs/cli.md holds the same text (test/cli/test_cli.sh compares them). */
static const char help_text[] =
    USAGE
    "The direction of the angular momentum L over the scenario's time grid, as CSV (header\n"
    "first) on stdout, or in FILE with --csv. docs/cli.md describes every option, column and key.\n"
    "\n"
    "  --model averaged   the flight module's averaged closed form (default)\n"
    "  --model full       the unaveraged rigid-body and orbit equations, integrated (DOP853)\n"
    "  --model compare    averaged and full side by side: the angle between them, eps\n"
    "                     estimates; a summary line on stderr\n"
    "  --model avgode     the averaged equations integrated numerically (a reference that\n"
    "                     shares no code with fsw/)\n"
    "  --precision P      the flight module in double (default) or float (averaged, compare)\n"
    "  --csv FILE         write the CSV to FILE instead of stdout\n"
    "  --rtol R           DOP853 relative tolerance in [1e-14, 1e-3], default 1e-12 (full,\n"
    "                     compare; avgode uses max(R, 1e-13))\n"
    "  --window DAYS      full, compare: integrate only the first DAYS days of the scenario\n"
    "  --attitude         averaged, full: append the attitude q_BO [-] and the body rate\n"
    "                     omega_B [rad/s] to each row\n"
    "  --illum            averaged, full: append the mean, least and largest cos eps of the\n"
    "                     torque axis over the tumbling cycle (full: over a window of " STR(FULL_ILLUM_CYCLES) "\n"
    "                     cycles centred on the row's time)\n"
    "  --init omega|lt    averaged: the module's state from omega and q_BO (lvec_init_omega,\n"
    "                     default) or from L and T alone (lvec_init_lt: it knows no attitude,\n"
    "                     the --attitude columns are nan)\n"
    "  --fit FILE         run the flight module's estimator over the telemetry FILE (CSV t,lx,ly,lz\n"
    "                     and optionally sigma) from the scenario's state at t_start, with its a0\n"
    "                     and a1 as the a priori values; print a0, sigma_a0, rms, n, rejected\n"
    "  --fit-a1           estimate a1 as well (prints a1, sigma_a1 too)\n"
    "  --sigma S          the noise [rad] of rows without a sigma column, default 1e-3\n"
    "  --sigma-a0 S       a priori sigma of a0 [N m], default |a0|; --sigma-a1: of a1,\n"
    "                     default max(|a1|, |a0|)\n"
    "  -h, --help         this text, on stdout\n"
    "\n"
    "Step limit (full, compare): the integration is bounded by 1e4 steps + 400 per spin period\n"
    "at the fastest rate |L|/I_min and per orbit revolution + 2 per row (with --illum, + the\n"
    "windows' steps); a span whose bound exceeds 2e9 steps (about a minute of CPU) is refused\n"
    "at once, with the largest --window that fits.\n"
    "\n"
    "Exit status: 0 success; 2 for a bad option or scenario, an output that cannot be written\n"
    "or a failed integration, with one line on stderr (a bad scenario writes no CSV at all);\n"
    "for --fit also a malformed telemetry row (its row and line number on stderr, nothing on\n"
    "stdout).\n";

/* lvec-sim --help: to stdout, checked like any output. */
static int help(void)
{
    if (fputs(help_text, stdout) == EOF || fflush(stdout) != 0 || ferror(stdout)) {
        fprintf(stderr, "lvec-sim: stdout: write failed: %s\n", strerror(errno));
        return 2;
    }
    return 0;
}

/* The module's validity class and reason bits (lvec.h, docs/validity.md) as text. */
static const char *validity_name(unsigned v)
{
    return v == LVEC_VALID ? "VALID" : (v == LVEC_DEGRADED ? "DEGRADED" : "INVALID");
}

static const char *reasons_text(unsigned r, char *b, size_t n)
{
    static const struct {
        unsigned bit;
        const char *name;
    } names[] = {{LVEC_VAL_R_TORQUE, "torque"},         {LVEC_VAL_R_ORBIT, "orbit"},
                 {LVEC_VAL_R_NUTATION, "nutation"},     {LVEC_VAL_R_SLOWNUT, "slow-nutation"},
                 {LVEC_VAL_R_RESONANCE, "resonance"},   {LVEC_VAL_R_SEPARATRIX, "separatrix"},
                 {LVEC_VAL_R_SECULAR, "secular"},       {LVEC_VAL_R_DOMAIN, "outside-calibrated-domain"}};
    size_t i, k = 0;
    b[0] = '\0';
    for (i = 0; i < sizeof names / sizeof names[0]; i++) {
        if ((r & names[i].bit) != 0u && k < n) {
            k += (size_t)snprintf(b + k, n - k, "%s%s", k > 0 ? " " : "", names[i].name);
        }
    }
    if (k == 0) {
        snprintf(b, n, "none");
    }
    return b;
}

/* The columns --attitude (XC_ATT) and --illum (XC_ILL) append to every row, in this order
 * (attitude first): one table for the header and the rows; docs/cli.md lists them. */
enum { XC_ATT = 1, XC_ILL = 2 };
static const struct {
    const char *name;
    unsigned opt; /* XC_ATT or XC_ILL: the option that adds it */
    size_t off;   /* of its double in avg_row_t */
} xcols[] = {
    {"qw", XC_ATT, offsetof(avg_row_t, q_BO[0])},        /* [-] */
    {"qx", XC_ATT, offsetof(avg_row_t, q_BO[1])},
    {"qy", XC_ATT, offsetof(avg_row_t, q_BO[2])},
    {"qz", XC_ATT, offsetof(avg_row_t, q_BO[3])},
    {"wx", XC_ATT, offsetof(avg_row_t, omega_B[0])},     /* [rad/s] */
    {"wy", XC_ATT, offsetof(avg_row_t, omega_B[1])},
    {"wz", XC_ATT, offsetof(avg_row_t, omega_B[2])},
    {"cos_eps_mean", XC_ILL, offsetof(avg_row_t, cos_eps_mean)}, /* [-] */
    {"cos_eps_min", XC_ILL, offsetof(avg_row_t, cos_eps_min)},
    {"cos_eps_max", XC_ILL, offsetof(avg_row_t, cos_eps_max)},
};
#define NXCOLS (sizeof xcols / sizeof xcols[0])

/* The header of a run: base, then the columns of the options in xc. */
static void header_of(char *h, size_t n, const char *base, unsigned xc)
{
    size_t i, k = (size_t)snprintf(h, n, "%s", base);
    for (i = 0; i < NXCOLS; i++) {
        if ((xcols[i].opt & xc) != 0u && k < n) {
            k += (size_t)snprintf(h + k, n - k, ",%s", xcols[i].name);
        }
    }
}

/* The first column of option o, "..", its last: "qw..wz" */
static const char *xcol_range(unsigned o, char *b, size_t n)
{
    const char *first = NULL, *last = NULL;
    size_t i;
    for (i = 0; i < NXCOLS; i++) {
        if (xcols[i].opt == o) {
            first = first != NULL ? first : xcols[i].name;
            last = xcols[i].name;
        }
    }
    snprintf(b, n, "%s..%s", first != NULL ? first : "", last != NULL ? last : "");
    return b;
}

/* The meaning of a status (lvec_fields.h), next to its lvec_status_name. */
#define STATUS_DOC_ITEM(name, doc) doc,
static const char *const status_doc[] = {LVEC_STATUS_LIST(STATUS_DOC_ITEM)};

static const char *status_meaning(lvec_status s)
{
    return (unsigned)s < sizeof status_doc / sizeof status_doc[0] ? status_doc[(unsigned)s] : "unknown status";
}

/* The angles of a row from l_O and nu (full model rows; same definitions as fsw). */
static void row_from_l(avg_row_t *r, double t, double nu, const double l[3], const scenario_t *sc)
{
    double nf = remainder(nu, 2.0 * M_PI);
    double cn = cos(nf), sn = sin(nf);
    double ct = l[0] * cn - l[2] * sn, ce = l[0] * sn + l[2] * cn;
    r->t = t;
    r->nu = nu;
    r->l_O[0] = l[0];
    r->l_O[1] = l[1];
    r->l_O[2] = l[2];
    r->chi = atan2(ct, ce);
    r->rho = atan2(sqrt(ct * ct + ce * ce), l[1]);
    r->eps_L = atan2(sqrt(ct * ct + l[1] * l[1]), ce);
    r->sigma = remainder(r->chi + nf, 2.0 * M_PI);
    r->R = sc->p / (1.0 + sc->e * cn);
    r->rev = lround((nu - nf) / (2.0 * M_PI));
    r->validity = -1; /* a reference model's row: no class, no bound (nan in the CSV) */
    r->err_bound = NAN;
    r->q_BO[0] = r->q_BO[1] = r->q_BO[2] = r->q_BO[3] = NAN;
    r->omega_B[0] = r->omega_B[1] = r->omega_B[2] = NAN;
    r->cos_eps_mean = r->cos_eps_min = r->cos_eps_max = NAN;
}

static double angle(const double a[3], const double b[3])
{
    double cx = a[1] * b[2] - a[2] * b[1], cy = a[2] * b[0] - a[0] * b[2], cz = a[0] * b[1] - a[1] * b[0];
    return atan2(sqrt(cx * cx + cy * cy + cz * cz), a[0] * b[0] + a[1] * b[1] + a[2] * b[2]);
}

/* The flight module's derived quantities kappa0 = a0 F s, kappa1 = a1 G s,
 * s = r0^2 / (|L| sqrt(mu p)), against its range (module_domain.h), with F and
 * G from the host's own quadrature (avg_ode.c), so that the message names a0
 * or a1. At the separatrix (no averages) the module decides. */
static int kappa_check(const scenario_t *sc, char *err, size_t len)
{
    double F, G, L[3], s, k0, k1;
    if (avgode_FG(sc, &F, &G) != 0) {
        return 0;
    }
    scenario_L_B(sc, L);
    s = sc->r0 * sc->r0 / (sqrt(L[0] * L[0] + L[1] * L[1] + L[2] * L[2]) * sqrt(sc->mu * sc->p));
    k0 = sc->a0 * F * s;
    k1 = sc->a1 * G * s;
    if (!(fabs(k0) <= DOM_KAPPA_MAX) || !(fabs(k1) <= DOM_KAPPA_MAX)) {
        int one = !(fabs(k0) <= DOM_KAPPA_MAX);
        snprintf(err, len, "%s: kappa%d = %s r0^2/(|L| sqrt(mu p)) = %.6g is outside the module's range "
                           "|kappa%d| <= %g", one ? "a0" : "a1", one ? 0 : 1, one ? "a0 F" : "a1 G",
                 one ? k0 : k1, one ? 0 : 1, DOM_KAPPA_MAX);
        return 2;
    }
    return 0;
}

/* Output opened at the first row: the run validates everything (init and
 * both ends of the grid) before it emits a row, so a rejected scenario
 * writes no CSV at all, not even a header or an empty file. Every write,
 * the flush and the close are checked; the first failure is kept in why
 * and stops the run. */
typedef struct {
    FILE *f;
    const char *path;  /* --csv FILE, or NULL for stdout */
    const scenario_t *sc;
    avg_row_t *avg;    /* compare: the averaged rows */
    long n_avg, k;     /* compare: rows kept, next row */
    double worst;      /* compare: largest angle */
    unsigned xc;       /* XC_ATT, XC_ILL: the columns appended to each row */
    char header[256];  /* averaged, full, avgode: AVG_HEADER and the appended columns */
    int failed;
    char why[320];     /* the output failure, one line */
} out_ctx;

/* "--csv FILE: WHAT: reason" or "stdout: WHAT: reason" */
static int out_fail(out_ctx *c, const char *what, int e)
{
    if (!c->failed) {
        snprintf(c->why, sizeof c->why, "%s%s: %s: %s", c->path != NULL ? "--csv " : "",
                 c->path != NULL ? c->path : "stdout", what, e != 0 ? strerror(e) : "error");
    }
    c->failed = 1;
    return 1;
}

static int out_open(out_ctx *c, const char *header)
{
    if (c->failed) {
        return 1;
    }
    if (c->f == NULL) {
        errno = 0;
        c->f = (c->path != NULL) ? fopen(c->path, "w") : stdout;
        if (c->f == NULL) {
            return out_fail(c, "cannot open for writing", errno);
        }
        errno = 0;
        if (fprintf(c->f, "%s\n", header) < 0) {
            return out_fail(c, "write failed", errno);
        }
    }
    return 0;
}

/* Flush and close the output (stdout is flushed, not closed). 0, or 1 with why set. */
static int out_close(out_ctx *c)
{
    FILE *f = c->f;
    c->f = NULL;
    errno = 0;
    if (f != NULL && f != stdout) {
        int bad = fflush(f) != 0 || ferror(f);
        int e = errno;
        if (fclose(f) != 0 && !bad) {
            bad = 1;
            e = errno;
        }
        if (bad) {
            out_fail(c, "write failed", e);
        }
    }
    errno = 0;
    if (fflush(stdout) != 0 || ferror(stdout)) {
        const char *p = c->path;
        c->path = NULL; /* the failure is stdout's */
        out_fail(c, "write failed", errno);
        c->path = p;
    }
    return c->failed;
}

static int print_avg(const avg_row_t *r, void *vctx)
{
    out_ctx *c = vctx;
    size_t i;
    int bad;
    if (out_open(c, c->header) != 0) {
        return 1;
    }
    errno = 0;
    bad = fprintf(c->f, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%ld,", r->t, r->nu,
                  r->l_O[0], r->l_O[1], r->l_O[2], r->rho, r->sigma, r->chi, r->eps_L, r->R, r->rev) < 0 ||
          (r->validity >= 0 ? fprintf(c->f, "%d,%.17g", r->validity, r->err_bound) : fprintf(c->f, "nan,nan")) < 0;
    for (i = 0; i < NXCOLS && !bad; i++) {
        if ((xcols[i].opt & c->xc) != 0u) {
            double v;
            memcpy(&v, (const char *)r + xcols[i].off, sizeof v);
            bad = (isnan(v) ? fputs(",nan", c->f) : fprintf(c->f, ",%.17g", v)) < 0; /* nan, never -nan */
        }
    }
    if (bad || fputc('\n', c->f) == EOF) {
        return out_fail(c, "write failed", errno);
    }
    return 0;
}

static int keep_avg(const avg_row_t *r, void *vctx)
{
    out_ctx *c = vctx;
    if (c->k >= c->n_avg) {
        return 1;
    }
    c->avg[c->k++] = *r;
    return 0;
}

static int full_row(double t, double nu, const double l_O[3], void *vctx)
{
    avg_row_t r;
    row_from_l(&r, t, nu, l_O, ((out_ctx *)vctx)->sc);
    return print_avg(&r, vctx);
}

/* A row of the full model with its attitude and illumination (full_run_ex). */
static int full_row_ex(const full_row_t *f, void *vctx)
{
    avg_row_t r;
    int i;
    row_from_l(&r, f->t, f->nu, f->l_O, ((out_ctx *)vctx)->sc);
    for (i = 0; i < 4; i++) {
        r.q_BO[i] = f->q_BO[i];
    }
    for (i = 0; i < 3; i++) {
        r.omega_B[i] = f->omega_B[i];
    }
    r.cos_eps_mean = f->cos_eps_mean;
    r.cos_eps_min = f->cos_eps_min;
    r.cos_eps_max = f->cos_eps_max;
    return print_avg(&r, vctx);
}

static int compare_row(double t, double nu, const double l_O[3], void *vctx)
{
    out_ctx *c = vctx;
    const avg_row_t *r;
    double a;
    (void)nu;
    if (c->k >= c->n_avg) {
        snprintf(c->why, sizeof c->why, "compare: more full rows than averaged rows");
        c->failed = 1;
        return 1;
    }
    if (out_open(c, COMPARE_HEADER) != 0) {
        return 1;
    }
    r = &c->avg[c->k++];
    a = angle(r->l_O, l_O);
    if (a > c->worst) {
        c->worst = a;
    }
    errno = 0;
    if (fprintf(c->f, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%ld,%.17g,%.17g,%.17g,%.6e,%.6e,%.6e,%d,%.17g\n",
                t, r->nu, r->l_O[0], r->l_O[1], r->l_O[2], r->rho, r->sigma, r->chi, r->eps_L, r->R,
                r->rev, l_O[0], l_O[1], l_O[2], a, full_eps_torque(c->sc, t), full_eps_orbit(c->sc, t),
                r->validity, r->err_bound) < 0) {
        return out_fail(c, "write failed", errno);
    }
    return 0;
}

/* A number option's value: finite and > 0, else 2 with one line. */
static int positive(const char *opt, const char *v, double *out)
{
    char *end;
    *out = strtod(v, &end);
    if (*end != '\0' || end == v || !isfinite(*out) || !(*out > 0.0)) {
        fprintf(stderr, "lvec-sim: %s must be a number > 0\n", opt);
        return 2;
    }
    return 0;
}

/* lvec-sim --fit: the telemetry read and checked whole, the estimator run,
 * then the keys on stdout (nothing there on any error). */
static int fit_main(const scenario_t *sc, const char *telem, int fit_a1, double sigma, double sig_a0,
                    double sig_a1, int use_float)
{
    telem_row_t *rows;
    long n;
    fit_opt_t opt;
    fit_out_t r;
    char err[512];
    int rc;
    if (telem_read(telem, sigma, sc->t_start, &rows, &n, err, sizeof err) != 0) {
        fprintf(stderr, "lvec-sim: --fit %s\n", err);
        return 2;
    }
    opt.sigma_a0 = isnan(sig_a0) ? fabs(sc->a0) : sig_a0;
    opt.sigma_a1 = isnan(sig_a1) ? fmax(fabs(sc->a1), fabs(sc->a0)) : sig_a1;
    opt.sigma_l0 = 1e-2;
    opt.fit_a1 = fit_a1;
    if (!(opt.sigma_a0 > 0.0) || (fit_a1 && !(opt.sigma_a1 > 0.0))) {
        free(rows);
        fprintf(stderr, "lvec-sim: --fit: a0 %s= 0 in the scenario: give its a priori sigma with --sigma-a%d\n",
                fit_a1 && !(opt.sigma_a1 > 0.0) ? "and a1 " : "", (opt.sigma_a0 > 0.0) ? 1 : 0);
        return 2;
    }
    rc = (use_float ? fit_run_f32 : fit_run_f64)(sc, rows, n, &opt, &r, err, sizeof err);
    free(rows);
    if (rc != 0) {
        fprintf(stderr, "lvec-sim: --fit %s%s%s\n", strncmp(err, "row ", 4) == 0 ? telem : "",
                strncmp(err, "row ", 4) == 0 ? ": " : "", err);
        return 2;
    }
    errno = 0;
    if (printf("a0 = %.10g\nsigma_a0 = %.10g\n", r.a0, r.sigma_a0) < 0 ||
        (fit_a1 && printf("a1 = %.10g\nsigma_a1 = %.10g\n", r.a1, r.sigma_a1) < 0) ||
        printf("rms = %.6g\nn = %ld\nrejected = %ld\n", r.rms, r.n, r.rejected) < 0 || fflush(stdout) != 0 ||
        ferror(stdout)) {
        fprintf(stderr, "lvec-sim: stdout: write failed: %s\n", strerror(errno != 0 ? errno : EIO));
        return 2;
    }
    if (r.a0_unobs) {
        fprintf(stderr, "lvec-sim: warning: --fit: a0 does not act on this body (F = 0): the a priori a0 is printed\n");
    }
    fprintf(stderr, "lvec-sim: fit: %ld rows, %ld accepted, %ld refused by the gate; kappa0=%.9g kappa1=%.9g flags=0x%x (%s precision)\n",
            n, r.n, r.rejected, r.kappa0, r.kappa1, r.flags, use_float ? "float" : "double");
    return 0;
}

int main(int argc, char **argv)
{
    const char *model = "averaged", *prec = "double", *csv = NULL, *path = NULL, *fit = NULL, *init = "omega";
    double rtol = 1e-12, window = 0.0; /* window [d], 0: the whole scenario */
    double sigma = 1e-3, sig_a0 = NAN, sig_a1 = NAN; /* --fit */
    int fit_a1 = 0, track_opt = 0, fit_opt = 0;      /* options of the track, of --fit given */
    unsigned xc = 0u;                                /* --attitude, --illum: XC_ATT | XC_ILL */
    avg_opt_t aopt;
    scenario_t sc;
    char err[512];
    out_ctx ctx;
    avg_info_t info;
    int i, rc;
    for (i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--model") == 0 && i + 1 < argc) {
            model = argv[++i];
            track_opt = 1;
        } else if (strcmp(argv[i], "--fit") == 0 && i + 1 < argc) {
            fit = argv[++i];
        } else if (strcmp(argv[i], "--fit-a1") == 0) {
            fit_a1 = 1;
            fit_opt = 1;
        } else if ((strcmp(argv[i], "--sigma") == 0 || strcmp(argv[i], "--sigma-a0") == 0 ||
                    strcmp(argv[i], "--sigma-a1") == 0) && i + 1 < argc) {
            const char *o = argv[i];
            if (positive(o, argv[++i], strcmp(o, "--sigma") == 0 ? &sigma
                                       : strcmp(o, "--sigma-a0") == 0 ? &sig_a0 : &sig_a1) != 0) {
                return 2;
            }
            if (strcmp(o, "--sigma") == 0 && !(sigma >= TELEM_SIGMA_MIN && sigma <= TELEM_SIGMA_MAX)) {
                fprintf(stderr, "lvec-sim: --sigma must be in [%g, %g] rad\n", TELEM_SIGMA_MIN, TELEM_SIGMA_MAX);
                return 2;
            }
            fit_opt = 1;
        } else if (strcmp(argv[i], "--precision") == 0 && i + 1 < argc) {
            prec = argv[++i];
        } else if (strcmp(argv[i], "--rtol") == 0 && i + 1 < argc) {
            char *end;
            rtol = strtod(argv[++i], &end);
            track_opt = 1;
            if (*end != '\0' || !(rtol >= 1e-14 && rtol <= 1e-3)) {
                fprintf(stderr, "lvec-sim: --rtol must be a number in [1e-14, 1e-3]\n");
                return 2;
            }
        } else if (strcmp(argv[i], "--window") == 0 && i + 1 < argc) {
            char *end;
            window = strtod(argv[++i], &end);
            track_opt = 1;
            if (*end != '\0' || end == argv[i] || !isfinite(window) || !(window > 0.0)) {
                fprintf(stderr, "lvec-sim: --window must be a number of days > 0\n");
                return 2;
            }
        } else if (strcmp(argv[i], "--csv") == 0 && i + 1 < argc) {
            csv = argv[++i];
            track_opt = 1;
        } else if (strcmp(argv[i], "--attitude") == 0 || strcmp(argv[i], "--illum") == 0) {
            xc |= strcmp(argv[i], "--attitude") == 0 ? (unsigned)XC_ATT : (unsigned)XC_ILL;
            track_opt = 1;
        } else if (strcmp(argv[i], "--init") == 0 && i + 1 < argc) {
            init = argv[++i];
            track_opt = 1;
        } else if (strcmp(argv[i], "-h") == 0 || strcmp(argv[i], "--help") == 0) {
            return help();
        } else if (i + 1 == argc && (strcmp(argv[i], "--model") == 0 || strcmp(argv[i], "--precision") == 0 ||
                                     strcmp(argv[i], "--rtol") == 0 || strcmp(argv[i], "--window") == 0 ||
                                     strcmp(argv[i], "--csv") == 0 || strcmp(argv[i], "--fit") == 0 ||
                                     strcmp(argv[i], "--init") == 0 ||
                                     strcmp(argv[i], "--sigma") == 0 || strcmp(argv[i], "--sigma-a0") == 0 ||
                                     strcmp(argv[i], "--sigma-a1") == 0)) {
            fprintf(stderr, "lvec-sim: %s needs a value (lvec-sim --help)\n", argv[i]);
            return 2;
        } else if (argv[i][0] == '-' && argv[i][1] != '\0') {
            fprintf(stderr, "lvec-sim: unknown option %s (lvec-sim --help lists them)\n", argv[i]);
            return 2;
        } else if (path == NULL) {
            path = argv[i];
        } else {
            fprintf(stderr, "lvec-sim: more than one scenario given\n");
            return 2;
        }
    }
    if (path == NULL) {
        fprintf(stderr, "lvec-sim: no scenario given (lvec-sim --help)\n");
        return 2;
    }
    if (strcmp(prec, "double") != 0 && strcmp(prec, "float") != 0) {
        fprintf(stderr, "lvec-sim: --precision must be double or float\n");
        return 2;
    }
    if (strcmp(model, "averaged") != 0 && strcmp(model, "full") != 0 && strcmp(model, "compare") != 0 &&
        strcmp(model, "avgode") != 0) {
        fprintf(stderr, "lvec-sim: --model must be averaged, full, compare or avgode\n");
        return 2;
    }
    if (strcmp(init, "omega") != 0 && strcmp(init, "lt") != 0) {
        fprintf(stderr, "lvec-sim: --init must be omega or lt\n");
        return 2;
    }
    if (fit != NULL && track_opt) {
        fprintf(stderr, "lvec-sim: --fit takes none of --model, --csv, --rtol, --window, --attitude, --illum, --init "
                        "(it prints keys on stdout)\n");
        return 2;
    }
    if (xc != 0u && strcmp(model, "averaged") != 0 && strcmp(model, "full") != 0) {
        fprintf(stderr, "lvec-sim: --attitude and --illum go with --model averaged and full only (%s)\n",
                strcmp(model, "avgode") == 0 ? "avgode integrates l alone: it has no attitude"
                                             : "compare: run --model averaged and --model full with them and set "
                                               "the two CSVs side by side");
        return 2;
    }
    if (strcmp(init, "lt") == 0 && strcmp(model, "averaged") != 0) {
        fprintf(stderr, "lvec-sim: --init lt goes with --model averaged only (the other models start from omega "
                        "and q_BO)\n");
        return 2;
    }
    if (fit == NULL && fit_opt) {
        fprintf(stderr, "lvec-sim: --fit-a1, --sigma, --sigma-a0 and --sigma-a1 go with --fit\n");
        return 2;
    }
    if (window > 0.0 && strcmp(model, "full") != 0 && strcmp(model, "compare") != 0) {
        fprintf(stderr, "lvec-sim: --window applies to --model full and compare only\n");
        return 2;
    }
    if (scenario_load_prec(path, strcmp(prec, "float") == 0 ? SCENARIO_FLOAT : SCENARIO_DOUBLE, &sc,
                           err, sizeof err) != 0 ||
        ((strcmp(model, "averaged") == 0 || strcmp(model, "compare") == 0) &&
         kappa_check(&sc, err, sizeof err) != 0)) {
        fprintf(stderr, "lvec-sim: %s\n", err);
        return 2;
    }
    if (fit != NULL) {
        return fit_main(&sc, fit, fit_a1, sigma, sig_a0, sig_a1, strcmp(prec, "float") == 0);
    }
    if ((strcmp(model, "full") == 0 || strcmp(model, "compare") == 0) &&
        full_run_span_ex(&sc, window, (xc & (unsigned)XC_ILL) != 0u, err, sizeof err) != 0) {
        fprintf(stderr, "lvec-sim: %s\n", err);
        return 2;
    }
    {
        int (*run)(const scenario_t *, avg_row_fn, void *, avg_info_t *, char *, size_t) =
            (strcmp(prec, "float") == 0) ? avg_run_f32 : avg_run_f64;
        int (*run_opt)(const scenario_t *, const avg_opt_t *, avg_row_fn, void *, avg_info_t *, char *, size_t) =
            (strcmp(prec, "float") == 0) ? avg_run_opt_f32 : avg_run_opt_f64;
        memset(&ctx, 0, sizeof ctx);
        ctx.path = csv;
        ctx.sc = &sc;
        ctx.xc = xc;
        header_of(ctx.header, sizeof ctx.header, AVG_HEADER, xc);
        aopt.init_lt = strcmp(init, "lt") == 0;
        aopt.attitude = (xc & (unsigned)XC_ATT) != 0u;
        aopt.illum = (xc & (unsigned)XC_ILL) != 0u;
        if (strcmp(model, "averaged") == 0) {
            rc = run_opt(&sc, &aopt, print_avg, &ctx, &info, err, sizeof err);
        } else if (strcmp(model, "full") == 0) {
            memset(&info, 0, sizeof info);
            rc = full_run_ex(&sc, rtol, aopt.illum, full_row_ex, &ctx, err, sizeof err);
        } else if (strcmp(model, "avgode") == 0) {
            double kap[4];
            memset(&info, 0, sizeof info);
            rc = avgode_run_stoppable(&sc, fmax(rtol, 1e-13), NULL, full_row, &ctx, kap, err, sizeof err);
            info.F = kap[0];
            info.G = kap[1];
            info.kappa0 = kap[2];
        } else {
            ctx.n_avg = scenario_rows(&sc);
            ctx.avg = malloc((size_t)ctx.n_avg * sizeof *ctx.avg);
            if (ctx.avg == NULL) {
                fprintf(stderr, "lvec-sim: out of memory\n");
                return 2;
            }
            rc = run(&sc, keep_avg, &ctx, &info, err, sizeof err);
            ctx.k = 0;
            if (rc == 0) {
                rc = full_run_stoppable(&sc, rtol, compare_row, &ctx, err, sizeof err);
            }
            free(ctx.avg);
        }
        /* the output is flushed and closed before anything is reported, and
         * an output failure is the one line reported */
        if (out_close(&ctx) != 0) {
            fprintf(stderr, "lvec-sim: %s\n", ctx.why);
            return 2;
        }
        if (rc != 0) {
            fprintf(stderr, "lvec-sim: %s\n", err);
            return 2;
        }
        /* hand-written quaternions are normalised, unlike the module, which refuses them:
         * say so (on success only: a failure stays one line) */
        if (fabs(sc.q_norm - 1.0) > DOM_QUAT_TOL) {
            fprintf(stderr, "lvec-sim: warning: q_BO: normalised, |q| = %.9g differs from 1 by %.3g (more "
                            "than %g, the module's quat_unit_tol: the flight module would refuse it)\n",
                    sc.q_norm, sc.q_norm - 1.0, DOM_QUAT_TOL);
        }
        /* the columns the module left nan, and why: once per option */
        if (strcmp(model, "averaged") == 0) {
            char b[64];
            if (aopt.attitude && info.att_nan_rows > 0) {
                fprintf(stderr, "lvec-sim: warning: --attitude: %s are nan in %ld of %ld rows: "
                                "lvec_predict_attitude returned %s (%s)\n",
                        xcol_range(XC_ATT, b, sizeof b), info.att_nan_rows, scenario_rows(&sc),
                        lvec_status_name(info.att_status), status_meaning(info.att_status));
            }
            if (aopt.illum && info.ill_nan_rows > 0) {
                fprintf(stderr, "lvec-sim: warning: --illum: %s are nan in %ld of %ld rows: "
                                "lvec_illum returned %s (%s)\n",
                        xcol_range(XC_ILL, b, sizeof b), info.ill_nan_rows, scenario_rows(&sc),
                        lvec_status_name(info.ill_status), status_meaning(info.ill_status));
            }
        }
        if (strcmp(model, "compare") == 0) {
            fprintf(stderr, "lvec-sim: compare: max angle averaged vs full %.3e rad over %ld rows; "
                            "eps_torque %.3e, eps_orbit %.3e at t_start\n",
                    ctx.worst, scenario_rows(&sc), full_eps_torque(&sc, sc.t_start),
                    full_eps_orbit(&sc, sc.t_start));
        }
        fprintf(stderr, "lvec-sim: %ld rows, %s model, %s precision; F=%.9g G=%.9g kappa0=%.9g k2=%.9g regime=%u flags=0x%x",
                scenario_rows(&sc), model, prec, info.F, info.G, info.kappa0, info.k2, info.regime,
                info.flags);
        if (strcmp(model, "averaged") == 0 || strcmp(model, "compare") == 0) {
            /* the module's validity, on the same line (one summary line) */
            char rs[160];
            fprintf(stderr, "; validity %s reasons=0x%03x (%s); err_bound = %.3e + %.3e |nu - nu0| rad; "
                            "eps_torque=%.3e eps_orbit=%.3e eps_nut=%.3e eps_res=%.3e res=%.3e sep_margin=%.3e W=%.3e S=%.3e",
                    validity_name(info.validity), info.reasons, reasons_text(info.reasons, rs, sizeof rs), info.c0,
                    info.c1, info.eps_torque, info.eps_orbit, info.eps_nut, info.eps_res, info.res, info.sep_margin,
                    info.W, info.S);
        }
        fputc('\n', stderr);
    }
    return 0;
}
