/*
 * validity_lab.c - the research modes of lvec-validity (docs/validity.md says
 * which finding came from which): per-sample dumps with the exact spectrum,
 * families, single samples with one ingredient changed, effective-F/G fits,
 * the measured excursion of D, vr_eval over inputs read from stdin.
 */
#include "validity_lab.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "avg_ode.h"
#include "avg_run.h"
#include "dop853.h"
#include "fastspec.h"
#include "full_model.h"
#include "full_run.h"
#include "montecarlo.h"
#include "scenario.h"
#include "validity_fam.h"
#include "validity_ref.h"

typedef struct {
    int ok, rc;
    scenario_t sc;
    mc_drawinfo di;
    avg_info_t info;
    fastspec_t fs;
    int fs_rc;
    double L, Imax, eps_t, eps_o, nudp, kap_a, kap1;
    double err_max, err_end, err_half1, err_half2, dnu_end;
    double err_orb[6]; /* max error within orbit 0..5 from the anchor (by |nu - nu0|) */
    double err_bin[48]; /* max error per 1/8 orbit, 6 orbits */
    double ratio_max;  /* max over rows of err / vr_bound */
    vr_in vi;
    vr_out vo;
    long rows;
} dump_t;

typedef struct {
    int dist;
    unsigned long long seed;
    dump_t *out;
} dump_ctx;

static void dump_one(long i, void *vc)
{
    dump_ctx *c = vc;
    dump_t *d = &c->out[i];
    char msg[256];
    double *err, *nu, L2 = 0.0;
    long k;
    memset(d, 0, sizeof *d);
    mc_draw(c->dist, c->seed, i, &d->sc, &d->di);
    d->rows = scenario_rows(&d->sc);
    err = malloc((size_t)d->rows * 2 * sizeof(double));
    if (err == NULL) return;
    nu = err + d->rows;
    d->rc = mc_compare(&d->sc, err, nu, &d->info, msg, sizeof msg);
    d->fs_rc = fastspec(d->sc.inertia_B, d->sc.omega_B, &d->fs);
    for (k = 0; k < 3; k++) L2 += pow(d->sc.inertia_B[k] * d->sc.omega_B[k], 2);
    d->L = sqrt(L2);
    d->Imax = fmax(d->sc.inertia_B[0], fmax(d->sc.inertia_B[1], d->sc.inertia_B[2]));
    d->eps_t = full_eps_torque(&d->sc, d->sc.t_peri);
    d->eps_o = full_eps_orbit(&d->sc, d->sc.t_peri);
    {
        double g = 1.0 + d->sc.e, smp = sqrt(d->sc.mu * d->sc.p);
        d->nudp = smp * g * g / (d->sc.p * d->sc.p);
        d->kap_a = (fabs(d->sc.a0) + fabs(d->sc.a1)) * d->sc.r0 * d->sc.r0 / (d->L * smp);
        d->kap1 = d->sc.a1 * d->info.G * d->sc.r0 * d->sc.r0 / (d->L * smp);
    }
    mc_vr_in(&d->sc, &d->info, &d->vi);
    vr_eval(&d->vi, &d->vo);
    if (d->rc == 0) {
        d->ok = 1;
        for (k = 0; k < d->rows; k++) {
            double dn = fabs(nu[k] - nu[0]);
            int o = (int)(dn / (2.0 * M_PI));
            int b = (int)(dn / (0.25 * M_PI));
            if (o < 6) d->err_orb[o] = fmax(d->err_orb[o], err[k]);
            if (b < 48) d->err_bin[b] = fmax(d->err_bin[b], err[k]);
            d->ratio_max = fmax(d->ratio_max, err[k] / vr_bound(&d->vo, dn));
        }
        for (k = 0; k < d->rows; k++) {
            d->err_max = fmax(d->err_max, err[k]);
            if (k < d->rows / 2) d->err_half1 = fmax(d->err_half1, err[k]);
            else d->err_half2 = fmax(d->err_half2, err[k]);
        }
        d->err_end = err[d->rows - 1];
        d->dnu_end = nu[d->rows - 1] - nu[0];
    }
    free(err);
}

static int zpos_of(const double I[3])
{
    int n = (I[0] < I[2]) + (I[1] < I[2]);
    return n; /* 0 min, 1 mid, 2 max (ties count low) */
}

int lab_dump(long n, unsigned long long seed, int dist)
{
    dump_ctx c;
    long i;
    c.dist = dist;
    c.seed = seed;
    c.out = calloc((size_t)n, sizeof *c.out);
    if (c.out == NULL) return 2;
    if (mc_pool(n, 2, dump_one, &c) != 0) return 2;
    printf("i\tshape\tspin\ttorq\tzpos\tregime\tI0\tI1\tI2\te\tF\tG\tk2\tsep\tt_nut\tkappa0\tkappa1\tkap_a\teps_t\teps_o\t"
           "eps_nut\tOm\twp\tw0ax\tw0tr\tw1\tjres\tcres\twres\tW\terr\terr1\terr2\terr_end\tdnu\torbits\trc\t"
           "v_wp\tv_wn\tv_amp\tv_eps_tr\tv_eps_ax\tv_res\tv_ratio\tv_eps_res\tv_sepm\tv_W\tv_kap\tv_eps\tv_epsnut\tv_S\t"
           "eo0\teo1\teo2\teo3\teo4\teo5\tratio_max\tin_I0\tin_I1\tin_I2\tin_L\tin_D\tin_tnut\tin_F\tin_a0\tin_a1\tin_r0\tin_mu\tin_p\tin_e");
    for (i = 0; i < 48; i++) printf("\tb%ld", i);
    printf("\n");
    for (i = 0; i < n; i++) {
        const dump_t *d = &c.out[i];
        double W = (fabs(d->sc.a0) * d->fs.w0 + fabs(d->sc.a1) * d->fs.w1) * pow(d->sc.r0 * (1.0 + d->sc.e) / d->sc.p, 2) / d->L;
        printf("%ld\t%d\t%d\t%d\t%d\t%u\t%.4f\t%.4f\t%.4f\t%.3f\t%.4f\t%.4f\t%.4g\t%.4g\t%.4g\t%.4g\t%.4g\t%.4g\t%.3e\t%.3e\t"
               "%.3e\t%.4g\t%.4g\t%.4g\t%.4g\t%.4g\t%d\t%.3e\t%.3e\t%.3e\t%.3e\t%.3e\t%.3e\t%.3e\t%.3f\t%.2f\t%d",
               i, d->di.shape, d->di.spin, d->di.torque, zpos_of(d->sc.inertia_B), d->info.regime, d->sc.inertia_B[0],
               d->sc.inertia_B[1], d->sc.inertia_B[2], d->sc.e, d->info.F, d->info.G, d->info.k2, d->info.sep, d->info.t_nut,
               d->info.kappa0, d->kap1, d->kap_a, d->eps_t, d->eps_o, d->nudp * d->info.t_nut / (2.0 * M_PI), d->fs.Om,
               d->fs.omega_p, d->fs.w0_ax, d->fs.w0_tr, d->fs.w1, d->fs.jres, d->fs.cres, d->fs.wres, W, d->err_max,
               d->err_half1, d->err_half2, d->err_end, d->dnu_end, d->di.orbits, d->rc);
        printf("\t%.6g\t%.6g\t%.4g\t%.4g\t%.4g\t%.4g\t%.5g\t%.4g\t%.4g\t%.4g\t%.4g\t%.4g\t%.4g", d->vo.omega_p, d->vo.omega_n,
               d->vo.amp, d->vo.eps_tr, d->vo.eps_ax, d->vo.res, d->vo.res_ratio, d->vo.eps_res, d->vo.sep_margin, d->vo.W,
               d->vo.kappa_a, d->vo.eps, d->vo.eps_nut);
        printf("\t%.4g", d->vo.S);
        for (int o = 0; o < 6; o++) printf("\t%.4g", d->err_orb[o]);
        printf("\t%.4g", d->ratio_max);
        printf("\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g", d->vi.I[0], d->vi.I[1],
               d->vi.I[2], d->vi.L, d->vi.D, d->vi.t_nut, d->vi.F, d->vi.a0, d->vi.a1, d->vi.r0, d->vi.mu, d->vi.p, d->vi.e);
        for (int b = 0; b < 48; b++) printf("\t%.4g", d->err_bin[b]);
        printf("\n");
    }
    free(c.out);
    return 0;
}



int lab_family(const char *which)
{
    fam_spec f;
    fam_res r;
    scenario_t sc;
    double x;
    int k;
    fam_print_header();
    for (k = 0; fam_point(which, k, &f, &x) == 0; k++) {
        fam_scenario(&f, &sc);
        fam_run(&sc, &r, 0);
        fam_print(which, x, &r);
    }
    if (k == 0) {
        fprintf(stderr, "unknown family %s\n", which);
        return 2;
    }
    return 0;
}

/* one Monte Carlo sample, optionally modified: e=, a0=, a1= (factor), orbits= */
int lab_sample(int dist, unsigned long long seed, long idx, int argc, char **argv)
{
    scenario_t sc;
    mc_drawinfo di;
    fam_res r;
    int i;
    mc_draw(dist, seed, idx, &sc, &di);
    for (i = 0; i < argc; i++) {
        double v;
        if (sscanf(argv[i], "e=%lf", &v) == 1) {
            /* keep the orbit rate at perihelion and the torque at perihelion */
            double g0 = 1.0 + sc.e, g1 = 1.0 + v, nudp = sqrt(sc.mu * sc.p) * g0 * g0 / (sc.p * sc.p), P;
            sc.a0 *= (g0 * g0) / (g1 * g1);
            sc.a1 *= (g0 * g0) / (g1 * g1);
            sc.e = v;
            sc.mu = pow(nudp * sc.p * sc.p / (g1 * g1), 2) / sc.p;
            P = 2.0 * M_PI / (sqrt(sc.mu / (sc.p * sc.p * sc.p)) * pow(1.0 - sc.e * sc.e, 1.5));
            sc.dt = floor(P / 200.0 * 1000.0) / 1000.0;
            sc.t_end = ceil(di.orbits * 200.0) * sc.dt;
            sc.t_peri = 0.0;
        } else if (sscanf(argv[i], "a0=%lf", &v) == 1) {
            sc.a0 *= v;
        } else if (sscanf(argv[i], "a1=%lf", &v) == 1) {
            sc.a1 *= v;
        } else if (sscanf(argv[i], "orb=%lf", &v) == 1) {
            /* orbit rate x v (mu x v^2), torque unchanged: kappa / v; same number of orbits */
            double P;
            sc.mu *= v * v;
            P = 2.0 * M_PI / (sqrt(sc.mu / (sc.p * sc.p * sc.p)) * pow(1.0 - sc.e * sc.e, 1.5));
            sc.dt = floor(P / 200.0 * 1000.0) / 1000.0;
            sc.t_end = ceil(di.orbits * 200.0) * sc.dt;
            sc.t_peri /= v;
        } else if (sscanf(argv[i], "spin=%lf", &v) == 1) {
            /* eps / v: spin and torque x v */
            int j;
            for (j = 0; j < 3; j++) sc.omega_B[j] *= v;
            sc.a0 *= v;
            sc.a1 *= v;
        }
    }
    fam_print_header();
    fam_run(&sc, &r, 0);
    fam_print("sample", (double)idx, &r);
    printf("# I %.6g %.6g %.6g  omega %.6g %.6g %.6g  e %.4f a0 %.4g a1 %.4g  sep %.4g k2 %.4g t_nut %.4g\n", sc.inertia_B[0],
           sc.inertia_B[1], sc.inertia_B[2], sc.omega_B[0], sc.omega_B[1], sc.omega_B[2], sc.e, sc.a0, sc.a1, r.info.sep,
           r.info.k2, r.info.t_nut);
    return 0;
}

/* Research: does an effective F, G explain the full track? (avg_ode with F, G overridden) */
typedef struct {
    const double *lf; /* full track, 3 per row */
    long k, n;
    double ss, mx;
} fit_acc;

static void fit_row(double t, double nu, const double l[3], void *ctx)
{
    fit_acc *a = ctx;
    const double *b = a->lf + 3 * a->k;
    double x = b[1] * l[2] - b[2] * l[1], y = b[2] * l[0] - b[0] * l[2], z = b[0] * l[1] - b[1] * l[0];
    double ang = atan2(sqrt(x * x + y * y + z * z), b[0] * l[0] + b[1] * l[1] + b[2] * l[2]);
    (void)t;
    (void)nu;
    if (a->k < a->n) {
        a->ss += ang * ang;
        a->mx = fmax(a->mx, ang);
        a->k++;
    }
}

static void keep_full_row(double t, double nu, const double l[3], void *ctx)
{
    fit_acc *a = ctx;
    (void)t;
    (void)nu;
    if (a->k < a->n) {
        memcpy((double *)a->lf + 3 * a->k, l, 3 * sizeof(double));
        a->k++;
    }
}

static double fit_obj(const scenario_t *sc, const double *lf, long n, double F, double G, double *mx)
{
    fit_acc a = {lf, 0, n, 0.0, 0.0};
    double FG[2] = {F, G};
    char msg[128];
    if (avgode_run(sc, 1e-11, FG, fit_row, &a, NULL, msg, sizeof msg) != 0) return 1e9;
    if (mx != NULL) *mx = a.mx;
    return sqrt(a.ss / (double)n);
}

int lab_fitfg(int dist, unsigned long long seed, long idx)
{
    scenario_t sc;
    mc_drawinfo di;
    char msg[256];
    double F, G, bestF, bestG, best, stepF = 0.05, stepG = 0.05, mx0, mx1;
    long n;
    int it;
    fit_acc a;
    mc_draw(dist, seed, idx, &sc, &di);
    n = scenario_rows(&sc);
    a.lf = malloc((size_t)n * 3 * sizeof(double));
    a.k = 0;
    a.n = n;
    if (a.lf == NULL || full_run(&sc, 1e-12, keep_full_row, &a, msg, sizeof msg) != 0) return 2;
    if (avgode_FG(&sc, &F, &G) != 0) return 2;
    bestF = F;
    bestG = G;
    best = fit_obj(&sc, a.lf, n, F, G, &mx0);
    printf("sample %ld: F %.6f G %.6f  rms %.4e max %.4e\n", idx, F, G, best, mx0);
    for (it = 0; it < 60 && (stepF > 1e-6 || stepG > 1e-6); it++) {
        int moved = 0, dir;
        for (dir = 0; dir < 4; dir++) {
            double tf = bestF + (dir == 0 ? stepF : dir == 1 ? -stepF : 0.0);
            double tg = bestG + (dir == 2 ? stepG : dir == 3 ? -stepG : 0.0);
            double v = fit_obj(&sc, a.lf, n, tf, sc.a1 != 0.0 ? tg : bestG, NULL);
            if (v < best) {
                best = v;
                bestF = tf;
                bestG = sc.a1 != 0.0 ? tg : bestG;
                moved = 1;
            }
        }
        if (!moved) {
            stepF *= 0.5;
            stepG *= 0.5;
        }
    }
    fit_obj(&sc, a.lf, n, bestF, bestG, &mx1);
    printf("  fitted F %.6f (dF %.3e) G %.6f (dG %.3e): rms %.4e max %.4e\n", bestF, bestF - F, bestG, bestG - G, best, mx1);
    free((void *)a.lf);
    return 0;
}

/* read lines "I0 I1 I2 L D t_nut F a0 a1 r0 mu p e" from stdin, print vr_eval's outputs */
int lab_vr_stdin(void)
{
    vr_in vi;
    vr_out vo;
    vi.kappa0 = vi.kappa1 = 0.0;
    vi.u = 0x1p-53;
    printf("wp\twn\tamp\teps_tr\teps_ax\tres\tratio\teps_res\tsepm\tW\tS\tkap\teps\teps_nut\teps_torque\teps_orbit\tcls\treasons\tc0\tc1\n");
    while (scanf("%lf %lf %lf %lf %lf %lf %lf %lf %lf %lf %lf %lf %lf", &vi.I[0], &vi.I[1], &vi.I[2], &vi.L, &vi.D, &vi.t_nut,
                 &vi.F, &vi.a0, &vi.a1, &vi.r0, &vi.mu, &vi.p, &vi.e) == 13) {
        vr_eval(&vi, &vo);
        printf("%.6g\t%.6g\t%.4g\t%.4g\t%.4g\t%.4g\t%.5g\t%.4g\t%.4g\t%.4g\t%.4g\t%.4g\t%.4g\t%.4g\t%.4g\t%.4g\t%d\t%u\t%.4g\t%.4g\n",
               vo.omega_p, vo.omega_n, vo.amp, vo.eps_tr, vo.eps_ax, vo.res, vo.res_ratio, vo.eps_res, vo.sep_margin, vo.W, vo.S,
               vo.kappa_a, vo.eps, vo.eps_nut, vo.eps_torque, vo.eps_orbit, vo.cls, vo.reasons, vo.c0, vo.c1);
    }
    return 0;
}

/* Research: measured excursion of D = |L|^2/2T over one orbit against the estimates */
typedef struct {
    full_model_t m;
    double D0, dmax;
} dw_ctx;

static void dw_rhs(double t, const double *y, double *dy, void *c) { full_model_rhs(t, y, dy, &((dw_ctx *)c)->m); }
static void dw_proj(double t, double *y, void *c) { (void)c; full_model_project(t, y, NULL); }
static int dw_out(double t, const double *y, void *vc)
{
    dw_ctx *c = vc;
    double L2 = 0.0, T = full_model_energy(&c->m, y);
    int j;
    (void)t;
    for (j = 0; j < 3; j++) L2 += pow(c->m.l_scale * y[j], 2);
    c->dmax = fmax(c->dmax, fabs(L2 / (2.0 * T) - c->D0));
    return 0;
}

static int count_row(const avg_row_t *r, void *ctx)
{
    (void)r;
    (*(long *)ctx)++;
    return 0;
}

static void dwob_one(long i, void *vc)
{
    dump_ctx *c = vc;
    dump_t *d = &c->out[i];
    dw_ctx w;
    double y[FULL_N], L2 = 0.0, T2 = 0.0, P;
    int k;
    memset(d, 0, sizeof *d);
    mc_draw(c->dist, c->seed, i, &d->sc, &d->di);
    for (k = 0; k < 3; k++) {
        L2 += pow(d->sc.inertia_B[k] * d->sc.omega_B[k], 2);
        T2 += d->sc.inertia_B[k] * d->sc.omega_B[k] * d->sc.omega_B[k];
        d->vi.I[k] = d->sc.inertia_B[k];
    }
    d->L = sqrt(L2);
    full_model_init(&w.m, &d->sc, d->L);
    full_model_state(&w.m, d->sc.omega_B, d->sc.q_BO, full_kepler_nu(d->sc.mu, d->sc.p, d->sc.e, d->sc.t_start - d->sc.t_peri), y);
    w.D0 = L2 / T2;
    w.dmax = 0.0;
    P = 2.0 * M_PI / (sqrt(d->sc.mu / pow(d->sc.p, 3)) * pow(1.0 - d->sc.e * d->sc.e, 1.5));
    {
        dop853_opts o = dop853_default_opts();
        dop853_grid g = {NULL, d->sc.t_start, P / 4000.0, 4001};
        o.rtol = o.atol = 1e-11;
        o.proj = dw_proj;
        o.max_steps = 100000000L;
        dop853_run(dw_rhs, &w, FULL_N, d->sc.t_start, y, &g, &o, dw_out, NULL);
    }
    d->err_max = w.dmax / w.D0; /* reuse: measured max |dD|/D over one orbit */
    {
        avg_info_t info;
        char msg[128];
        scenario_t one = d->sc;
        one.t_end = one.t_start;
        long cnt = 0;
        avg_run_f64(&one, count_row, &cnt, &info, msg, sizeof msg);
        d->info = info;
    }
    mc_vr_in(&d->sc, &d->info, &d->vi);
    vr_eval(&d->vi, &d->vo);
}

int lab_dwob(long n, unsigned long long seed, int dist)
{
    dump_ctx c;
    long i;
    c.dist = dist;
    c.seed = seed;
    c.out = calloc((size_t)n, sizeof *c.out);
    if (c.out == NULL || mc_pool(n, 2, dwob_one, &c) != 0) return 2;
    printf("i\tdD_meas\tsep\tin_I0\tin_I1\tin_I2\tin_L\tin_D\tin_tnut\tin_F\tin_a0\tin_a1\tin_r0\tin_mu\tin_p\tin_e\n");
    for (i = 0; i < n; i++) {
        const dump_t *d = &c.out[i];
        printf("%ld\t%.4g\t%.4g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\n", i,
               d->err_max, d->info.sep, d->vi.I[0], d->vi.I[1], d->vi.I[2], d->vi.L, d->vi.D, d->vi.t_nut, d->vi.F, d->vi.a0, d->vi.a1,
               d->vi.r0, d->vi.mu, d->vi.p, d->vi.e);
    }
    free(c.out);
    return 0;
}


/* ---- checks for the study ------------------------------------------------- */

static uint64_t mix(uint64_t *s)
{
    uint64_t z = (*s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

typedef struct {
    full_model_t m;
    const fastspec_t *s;
    double U[3], V[3], l[3], psi0, worst;
    int first;
} sc_ctx;

static void sc_rhs(double t, const double *y, double *dy, void *c) { full_model_rhs(t, y, dy, &((sc_ctx *)c)->m); }

static int sc_out(double t, const double *y, void *vc)
{
    sc_ctx *c = vc;
    const double kB[3] = {0.0, 0.0, 1.0};
    double kO[3], kr[3], kU, kV, kl, d;
    full_quat_rotate(y + 3, kB, kO);
    kU = kO[0] * c->U[0] + kO[1] * c->U[1] + kO[2] * c->U[2];
    kV = kO[0] * c->V[0] + kO[1] * c->V[1] + kO[2] * c->V[2];
    kl = kO[0] * c->l[0] + kO[1] * c->l[1] + kO[2] * c->l[2];
    if (c->first) {
        double g0[3];
        fastspec_k(c->s, 0.0, 0.0, g0);
        c->psi0 = atan2(kV, kU) - atan2(g0[1], g0[0]);
        c->first = 0;
    }
    fastspec_k(c->s, t, c->psi0, kr);
    d = sqrt((kU - kr[0]) * (kU - kr[0]) + (kV - kr[1]) * (kV - kr[1]) + (kl - kr[2]) * (kl - kr[2]));
    c->worst = fmax(c->worst, d);
    return 0;
}

int lab_spec_check(int nb, double *worst_k, double *worst_wp, int *max_iter, long *nwp)
{
    static const double bodies[][6] = {{2, 1.6, 1, 0.03, 0.04, 0.3},     {1, 2, 3, 0.2, 0.1, 0.05},
                                       {3, 2, 1, 0.05, 0.2, 0.1},        {1.2, 2.5, 2.4, 0.1, 0.05, 0.08},
                                       {2, 2, 1, 0.1, 0.02, 0.2},        {1, 2.5, 2.5, 0.1, 0.03, 0.05},
                                       {1.5, 2.5, 2, 0.1, 0.1, 0.1}};
    uint64_t st = 12345u;
    int b, it;
    *worst_k = 0.0;
    *worst_wp = 0.0;
    *max_iter = 0;
    *nwp = 0;
    /* 1. the spectrum reconstructs k(t) of an integrated torque-free motion, 20 polhode periods */
    for (b = 0; b < 7 && b < nb; b++) {
        scenario_t sc;
        fastspec_t s;
        sc_ctx c;
        double y[FULL_N], LO[3], L = 0.0, a[3] = {1.0, 0.0, 0.0}, d, n = 0.0;
        const double q[4] = {0.9 / sqrt(0.95), 0.3 / sqrt(0.95), 0.2 / sqrt(0.95), 0.1 / sqrt(0.95)};
        int i;
        memset(&sc, 0, sizeof sc);
        memset(&c, 0, sizeof c);
        for (i = 0; i < 3; i++) {
            sc.inertia_B[i] = bodies[b][i];
            sc.omega_B[i] = bodies[b][3 + i];
            L += pow(sc.inertia_B[i] * sc.omega_B[i], 2);
        }
        for (i = 0; i < 4; i++) sc.q_BO[i] = q[i];
        sc.r0 = sc.p = 1e7;
        sc.mu = 1e14;
        L = sqrt(L);
        if (fastspec(sc.inertia_B, sc.omega_B, &s) != 0) return -1;
        full_model_init(&c.m, &sc, L);
        full_model_state(&c.m, sc.omega_B, sc.q_BO, 0.0, y);
        c.s = &s;
        c.first = 1;
        full_model_L_O(&c.m, y, LO);
        for (i = 0; i < 3; i++) c.l[i] = LO[i] / L;
        if (fabs(c.l[0]) > 0.8) {
            a[0] = 0.0;
            a[1] = 1.0;
        }
        d = a[0] * c.l[0] + a[1] * c.l[1] + a[2] * c.l[2];
        for (i = 0; i < 3; i++) {
            c.U[i] = a[i] - d * c.l[i];
            n += c.U[i] * c.U[i];
        }
        for (i = 0; i < 3; i++) c.U[i] /= sqrt(n);
        c.V[0] = c.l[1] * c.U[2] - c.l[2] * c.U[1];
        c.V[1] = c.l[2] * c.U[0] - c.l[0] * c.U[2];
        c.V[2] = c.l[0] * c.U[1] - c.l[1] * c.U[0];
        {
            dop853_opts o = dop853_default_opts();
            double span = s.still ? 200.0 : 20.0 * s.P;
            dop853_grid g = {NULL, 0.0, span / 2000.0, 2001};
            o.rtol = o.atol = 1e-13;
            o.proj = dw_proj;
            o.max_steps = 100000000L;
            dop853_run(sc_rhs, &c, FULL_N, 0.0, y, &g, &o, sc_out, NULL);
        }
        *worst_k = fmax(*worst_k, c.worst);
    }
    /* 2. the cheap omega_p of vr_eval against the spectral one, random bodies and rates */
    for (it = 0; it < 400; it++) {
        double I[3], w[3];
        fastspec_t s;
        vr_in vi;
        vr_out vo;
        int j;
        for (j = 0; j < 3; j++) I[j] = 1.0 + 2.0 * (double)(mix(&st) >> 11) * 0x1.0p-53;
        if (I[0] + I[1] < I[2] || I[1] + I[2] < I[0] || I[0] + I[2] < I[1]) continue;
        for (j = 0; j < 3; j++) w[j] = ((double)(mix(&st) >> 11) * 0x1.0p-53 - 0.5) / I[j];
        if (fastspec(I, w, &s) != 0 || s.still) continue;
        memset(&vi, 0, sizeof vi);
        for (j = 0; j < 3; j++) vi.I[j] = I[j];
        vi.L = s.L;
        vi.D = s.D;
        vi.t_nut = s.P; /* any t_nut > 0: omega_p does not use it */
        vi.r0 = vi.mu = vi.p = 1.0;
        if (vr_eval(&vi, &vo) != 0 || vo.omega_p <= 0.0) continue;
        *worst_wp = fmax(*worst_wp, fabs(vo.omega_p - s.omega_p) / s.omega_p);
        (*nwp)++;
    }
    {
        int k;
        for (k = 0; k <= 12; k++) { /* iterations of vr_mean_inv down to 1 - k^2 = 1e-12 */
            int n;
            vr_mean_inv(3.0, pow(10.0, -(double)k), &n);
            if (n > *max_iter) *max_iter = n;
        }
    }
    return 0;
}

typedef struct {
    unsigned long long seed;
    double *wex, *wch, *dmeas, *dest;
} wk_ctx;

static void wobble_one(long i, void *vc)
{
    wk_ctx *c = vc;
    scenario_t sc;
    mc_drawinfo di;
    avg_info_t info;
    fastspec_t fs;
    vr_in vi;
    vr_out vo;
    char msg[128];
    long cnt = 0;
    scenario_t one;
    mc_draw(MC_DIST_CALIB, c->seed, i, &sc, &di);
    one = sc;
    one.t_end = one.t_start;
    c->wex[i] = c->wch[i] = c->dmeas[i] = c->dest[i] = (double)NAN;
    if (avg_run_f64(&one, count_row, &cnt, &info, msg, sizeof msg) != 0) return;
    mc_vr_in(&sc, &info, &vi);
    if (vr_eval(&vi, &vo) != 0) return;
    if (fastspec(sc.inertia_B, sc.omega_B, &fs) == 0) {
        double g = sc.r0 * (1.0 + sc.e) / sc.p;
        c->wex[i] = (fabs(sc.a0) * fs.w0 + fabs(sc.a1) * fs.w1) * g * g / vi.L;
        c->wch[i] = vo.W;
    }
    if (c->dmeas != NULL && vo.sep_margin < 1e29) {
        /* the measured excursion of D over one orbit against |D - I2| / sep_margin */
        dw_ctx w;
        double y[FULL_N], P, Is = fmin(sc.inertia_B[0], fmin(sc.inertia_B[1], sc.inertia_B[2]));
        double Ib = fmax(sc.inertia_B[0], fmax(sc.inertia_B[1], sc.inertia_B[2]));
        double Im = sc.inertia_B[0] + sc.inertia_B[1] + sc.inertia_B[2] - Is - Ib;
        full_model_init(&w.m, &sc, vi.L);
        full_model_state(&w.m, sc.omega_B, sc.q_BO, full_kepler_nu(sc.mu, sc.p, sc.e, sc.t_start - sc.t_peri), y);
        w.D0 = vi.D;
        w.dmax = 0.0;
        P = 2.0 * M_PI / (sqrt(sc.mu / pow(sc.p, 3)) * pow(1.0 - sc.e * sc.e, 1.5));
        {
            dop853_opts o = dop853_default_opts();
            dop853_grid gr = {NULL, sc.t_start, P / 4000.0, 4001};
            o.rtol = o.atol = 1e-11;
            o.proj = dw_proj;
            o.max_steps = 100000000L;
            dop853_run(dw_rhs, &w, FULL_N, sc.t_start, y, &gr, &o, dw_out, NULL);
        }
        c->dmeas[i] = w.dmax;
        c->dest[i] = fabs(vi.D - Im) / vo.sep_margin;
    }
}

int lab_wobble_check(long n, unsigned long long seed, double *w_exact, double *w_cheap, double *d_meas, double *d_est)
{
    wk_ctx c;
    c.seed = seed;
    c.wex = w_exact;
    c.wch = w_cheap;
    c.dmeas = d_meas;
    c.dest = d_est;
    return mc_pool(n, 2, wobble_one, &c);
}
