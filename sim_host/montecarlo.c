/*
 * montecarlo.c - see montecarlo.h. Workers take the next sample index from a
 * counter under a mutex; each sample writes only its own slot.
 */
#include "montecarlo.h"

#include <math.h>
#include <pthread.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "avg_run.h"
#include "full_run.h"
#include "lvec_config.h"
#include "scenario.h"

/* the flight module of this build's precision (the tools build this file in double) */
#if LVEC_DOUBLE
#define MC_AVG_RUN avg_run_f64
#define MC_UNIT_ROUNDOFF 0x1p-53
#else
#define MC_AVG_RUN avg_run_f32
#define MC_UNIT_ROUNDOFF 0x1p-24
#endif

/* splitmix64: one generator per sample */
static uint64_t mix(uint64_t *s)
{
    uint64_t z = (*s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

static double unif(uint64_t *s) { return (double)(mix(s) >> 11) * 0x1.0p-53; }

static double gauss(uint64_t *s)
{
    double u = unif(s), v = unif(s);
    return sqrt(-2.0 * log(1.0 - u)) * cos(2.0 * M_PI * v);
}

typedef struct {
    double *l;  /* 3 per row */
    long k, n;
} rows_t;

static int keep_avg(const avg_row_t *r, void *ctx)
{
    rows_t *v = ctx;
    if (v->k >= v->n) return 1;
    memcpy(v->l + 3 * v->k, r->l_O, sizeof r->l_O);
    v->k++;
    return 0;
}

typedef struct {
    const rows_t *avg;
    long k;
    double worst;
} cmp_t;

static void cmp_row(double t, double nu, const double l[3], void *ctx)
{
    cmp_t *c = ctx;
    const double *a = c->avg->l + 3 * c->k;
    double x = a[1] * l[2] - a[2] * l[1], y = a[2] * l[0] - a[0] * l[2], z = a[0] * l[1] - a[1] * l[0];
    (void)t;
    (void)nu;
    if (c->k < c->avg->n) {
        c->worst = fmax(c->worst, atan2(sqrt(x * x + y * y + z * z), a[0] * l[0] + a[1] * l[1] + a[2] * l[2]));
        c->k++;
    }
}

/* Draw sample i; returns the scenario and fills the descriptive fields. */
static void draw(uint64_t seed, long i, scenario_t *sc, mc_sample *m)
{
    uint64_t s = seed ^ (0xD1B54A32D192ED03ull * (uint64_t)(i + 1));
    double I[3], w[3], q[4], qn = 0.0, L2, T2, Lm, Imax, Imin, Imid, sep, eps, g, nudp, P, M0;
    int j;
    mix(&s);
    do {
        for (j = 0; j < 3; j++) I[j] = 1.0 + 2.0 * unif(&s);
    } while (I[0] + I[1] < I[2] || I[1] + I[2] < I[0] || I[0] + I[2] < I[1]);
    Imax = fmax(I[0], fmax(I[1], I[2]));
    Imin = fmin(I[0], fmin(I[1], I[2]));
    Imid = I[0] + I[1] + I[2] - Imax - Imin;
    do {
        double n2 = 0.0;
        for (j = 0; j < 3; j++) {
            w[j] = gauss(&s) / I[j]; /* L direction uniform: omega = L / I */
            n2 += (I[j] * w[j]) * (I[j] * w[j]);
        }
        for (j = 0; j < 3; j++) w[j] *= 0.3 * Imax / sqrt(n2); /* |L| / Imax = 0.3 rad/s */
        L2 = T2 = 0.0;
        for (j = 0; j < 3; j++) {
            L2 += (I[j] * w[j]) * (I[j] * w[j]);
            T2 += I[j] * w[j] * w[j];
        }
        sep = (L2 / T2 - Imid) / (Imax - Imin);
    } while (fabs(sep) < MC_SEP_MIN);
    for (j = 0; j < 4; j++) {
        q[j] = gauss(&s);
        qn += q[j] * q[j];
    }
    memset(sc, 0, sizeof *sc);
    for (j = 0; j < 3; j++) {
        sc->inertia_B[j] = I[j];
        sc->omega_B[j] = w[j];
    }
    for (j = 0; j < 4; j++) sc->q_BO[j] = q[j] / sqrt(qn);
    Lm = sqrt(L2);
    eps = exp(log(2e-3) + (log(1e-2) - log(2e-3)) * unif(&s));
    sc->e = 0.6 * unif(&s);
    sc->p = sc->r0 = 1e7;
    g = 1.0 + sc->e;
    nudp = eps * Lm / Imax;                          /* orbit rate at perihelion [rad/s] */
    sc->mu = pow(nudp * sc->p * sc->p / (g * g), 2) / sc->p; /* sqrt(mu p) g^2 / p^2 = nudp */
    sc->a0 = (unif(&s) < 0.5 ? -1.0 : 1.0) * (0.3 + 0.7 * unif(&s)) * eps * L2 / (Imax * g * g);
    P = 2.0 * M_PI / (sqrt(sc->mu / (sc->p * sc->p * sc->p)) * pow(1.0 - sc->e * sc->e, 1.5));
    M0 = unif(&s);
    /* times in whole ms (the flight module's clock) */
    sc->t_peri = -floor(M0 * P * 1000.0) / 1000.0;
    sc->t_start = 0.0;
    sc->dt = floor(P / 400.0 * 1000.0) / 1000.0;
    sc->t_end = 400.0 * sc->dt;
    m->eps = fmax(full_eps_torque(sc, sc->t_peri), full_eps_orbit(sc, sc->t_peri));
    m->e = sc->e;
    for (j = 0; j < 3; j++) m->I[j] = I[j];
    m->sep = sep;
    m->err = NAN;
    m->kappa0 = NAN;
    m->z_circ = 0;
    m->ok = 0;
}

static void run_one(uint64_t seed, long i, mc_sample *m)
{
    scenario_t sc;
    avg_info_t info;
    char err[256];
    rows_t a;
    cmp_t c;
    draw(seed, i, &sc, m);
    a.n = scenario_rows(&sc);
    a.k = 0;
    a.l = malloc((size_t)a.n * 3 * sizeof(double));
    if (a.l == NULL) return;
    if (MC_AVG_RUN(&sc, keep_avg, &a, &info, err, sizeof err) == 0) {
        c.avg = &a;
        c.k = 0;
        c.worst = 0.0;
        if (full_run(&sc, 1e-12, cmp_row, &c, err, sizeof err) == 0 && c.k == a.n) {
            m->err = c.worst;
            m->kappa0 = info.kappa0;
            m->z_circ = info.F != 0.0;
            m->t_nut = info.t_nut;
            m->eps_nut = info.t_nut / (2.0 * M_PI) * sqrt(sc.mu * sc.p) * (1.0 + sc.e) * (1.0 + sc.e) / (sc.p * sc.p);
            m->ok = 1;
            m->vcls = (int)info.validity; /* the flight module's class (lvec_*_diag) */
            m->vreasons = info.reasons;
        }
    }
    free(a.l);
}

typedef struct {
    uint64_t seed;
    mc_sample *out;
} legacy_t;

static void legacy_one(long i, void *ctx)
{
    legacy_t *p = ctx;
    run_one(p->seed, i, &p->out[i]);
}

static int cmp_d(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* nearest-rank quantile of a sorted array */
static double quant(const double *v, long n, double q)
{
    long k = (long)ceil(q * (double)n) - 1;
    return v[k < 0 ? 0 : (k >= n ? n - 1 : k)];
}

int mc_run(long n, unsigned long long seed, int workers, mc_sample *out, mc_summary *sum)
{
    legacy_t p;
    struct timespec t0, t1, c0, c1;
    double *e1, *e2;
    long i, m = 0;
    int k;
    p.seed = seed;
    p.out = out;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &c0);
    k = mc_pool(n, workers, legacy_one, &p);
    clock_gettime(CLOCK_MONOTONIC, &t1);
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &c1);
    if (k != 0) return -1;
    memset(sum, 0, sizeof *sum);
    sum->n = n;
    sum->wall = (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec);
    sum->cpu = (double)(c1.tv_sec - c0.tv_sec) + 1e-9 * (double)(c1.tv_nsec - c0.tv_nsec);
    e1 = malloc((size_t)(n > 0 ? n : 1) * 2 * sizeof(double));
    if (e1 == NULL) return -1;
    e2 = e1 + (n > 0 ? n : 1);
    for (i = 0; i < n; i++) sum->failed += !out[i].ok;
    for (k = 0; k < MC_NCLASS; k++) {
        mc_stats *st = &sum->cls[k];
        m = 0;
        for (i = 0; i < n; i++) {
            const mc_sample *x = &out[i];
            int in = x->ok && (k == MC_ALL || (k == MC_ZCIRC && x->z_circ) || (k == MC_FZERO && !x->z_circ) ||
                               (k == MC_FASTNUT && x->eps_nut <= MC_NUT_MAX));
            if (!in) continue;
            e1[m] = x->err;
            e2[m] = x->err / x->eps;
            m++;
        }
        st->n = m;
        if (m == 0) continue;
        qsort(e1, (size_t)m, sizeof *e1, cmp_d);
        qsort(e2, (size_t)m, sizeof *e2, cmp_d);
        st->med = quant(e1, m, 0.5);
        st->p95 = quant(e1, m, 0.95);
        st->max = e1[m - 1];
        st->nmed = quant(e2, m, 0.5);
        st->np95 = quant(e2, m, 0.95);
        st->nmax = e2[m - 1];
    }
    free(e1);
    return 0;
}

/* ---- building blocks ------------------------------------------------------ */

/* A user-like distribution (MC_DIST_CALIB, MC_DIST_HOLDOUT). Per sample:
 *   shape   near-axisymmetric with probability p_axi (a pair split by a
 *           relative delta, log-uniform in [axi_lo, axi_hi], or exactly equal
 *           with probability p_axi0 of those; the odd moment is rho x the
 *           pair, rho uniform in [0.3, 1.95]), else three moments uniform in
 *           [Ilo, Ihi] (triangle inequality); then assigned to body x, y, z
 *           in a uniformly random order (body z: min, mid or max);
 *   spin    near the separatrix with probability p_sep (|sep| log-uniform in
 *           [sep_lo, sep_hi], either sign, a uniform point of that energy
 *           level), near a pure spin with probability p_pure (about the
 *           largest moment 60 %, the smallest 40 %, at an angle log-uniform in
 *           [1e-3, 0.3] rad), else a uniform L direction in the body;
 *           |L|/Imax = w_spin;
 *   orbit   e from a mixture: [0, 0.1] 40 %, [0.1, 0.5] 30 %, [0.5, e_hi] 30 %
 *           (uniform in each); p = r0 = 1e7 m; mu such that the orbit rate at
 *           perihelion over |L|/Imax is eps, log-uniform in [eps_lo, eps_hi];
 *   torque  (|a0| + |a1|)(r0/rp)^2 / |L| = f x the orbit rate at perihelion,
 *           f log-uniform in [f_lo, f_hi]; a0 only (p_a0), a1 only (p_a1), or
 *           both with the a1 share uniform in [0.05, 0.95]; random signs;
 *   horizon uniform in [orb_lo, orb_hi] orbits from a random mean anomaly,
 *           rows_orbit grid points per orbit, times in whole ms.
 * Attitude q_BO uniform. */
typedef struct {
    double Ilo, Ihi, p_axi, p_axi0, axi_lo, axi_hi;
    double p_sep, sep_lo, sep_hi, p_pure, w_spin;
    double e_hi, eps_lo, eps_hi, f_lo, f_hi, p_a0, p_a1;
    double orb_lo, orb_hi;
    int rows_orbit;
} user_dist;

static const user_dist dist_calib = {1.0, 3.0, 0.25, 0.2, 1e-4, 3e-2, 0.10, 1e-4, 3e-2, 0.10, 0.3,
                                     0.9, 1e-3, 1e-2, 0.05, 2.0, 0.2, 0.2, 1.0, 4.0, 200};
static const user_dist dist_holdout = {1.0, 5.0, 0.35, 0.2, 3e-5, 1e-1, 0.15, 3e-5, 1e-1, 0.10, 0.5,
                                       0.9, 5e-4, 5e-3, 0.03, 3.0, 0.2, 0.2, 1.0, 5.0, 160};

static double logu(uint64_t *s, double lo, double hi) { return exp(log(lo) + (log(hi) - log(lo)) * unif(s)); }

void mc_level_point(const double Is[3], double D, double frac, double ls[3])
{
    /* on the level D: l3^2 = (a - l2^2 b) / c, l1^2 = 1 - l2^2 - l3^2, with l2^2 = frac of
     * its feasible range [0, min(a/b, (c - a)/(c - b))] */
    double a = 1.0 / Is[0] - 1.0 / D, b = 1.0 / Is[0] - 1.0 / Is[1], c = 1.0 / Is[0] - 1.0 / Is[2], l2, l3;
    l2 = c > b ? (c - a) / (c - b) : 1.0; /* c = b (I2 = I3): that bound does not apply, a/b < 1 does */
    if (b > 0.0 && a / b < l2) l2 = a / b;
    l2 *= frac;
    l3 = (a - l2 * b) / c;
    ls[1] = sqrt(fmax(0.0, l2));
    ls[2] = sqrt(fmax(0.0, l3));
    ls[0] = sqrt(fmax(0.0, 1.0 - l2 - l3));
}

static void draw_user(const user_dist *u, uint64_t seed, long i, scenario_t *sc, mc_drawinfo *di)
{
    uint64_t s = seed ^ (0x8CB92BA72F3D8DD7ull * (uint64_t)(i + 1));
    double Is[3], I[3], lB[3], q[4], qn = 0.0, L, Imax, eps, g, nudp, P, A, sh, rows;
    int perm[3] = {0, 1, 2}, j;
    mix(&s);
    memset(sc, 0, sizeof *sc);
    memset(di, 0, sizeof *di);
    /* moments, sorted Is[0] <= Is[1] <= Is[2] */
    if (unif(&s) < u->p_axi) {
        double Ip = u->Ilo + (u->Ihi - u->Ilo) * unif(&s), rho = 0.3 + 1.65 * unif(&s), d;
        di->shape = 1;
        d = logu(&s, u->axi_lo, u->axi_hi);
        if (unif(&s) < u->p_axi0) {
            d = 0.0;
            di->shape = 2;
        }
        I[0] = Ip * (1.0 + 0.5 * d);
        I[1] = Ip * (1.0 - 0.5 * d);
        I[2] = rho * Ip;
    } else {
        do {
            for (j = 0; j < 3; j++) I[j] = u->Ilo + (u->Ihi - u->Ilo) * unif(&s);
        } while (I[0] + I[1] < I[2] || I[1] + I[2] < I[0] || I[0] + I[2] < I[1]);
    }
    for (j = 0; j < 3; j++) Is[j] = I[j];
    for (j = 0; j < 2; j++) { /* sort */
        int k;
        for (k = 0; k < 2 - j; k++)
            if (Is[k] > Is[k + 1]) {
                double t = Is[k];
                Is[k] = Is[k + 1];
                Is[k + 1] = t;
            }
    }
    /* random body axis for each sorted moment (Fisher-Yates) */
    for (j = 2; j > 0; j--) {
        int k = (int)(unif(&s) * (double)(j + 1)), t;
        if (k > j) k = j;
        t = perm[j];
        perm[j] = perm[k];
        perm[k] = t;
    }
    for (j = 0; j < 3; j++) sc->inertia_B[perm[j]] = Is[j];
    Imax = Is[2];
    /* direction of L, in sorted coordinates ls[] */
    {
        double ls[3] = {0.0, 0.0, 0.0}, r = unif(&s);
        if (r < u->p_sep && Is[2] > Is[0]) {
            double sep = logu(&s, u->sep_lo, u->sep_hi) * (unif(&s) < 0.5 ? -1.0 : 1.0);
            double D;
            di->spin = 1;
            /* the side of the separatrix that exists (two close moments leave only one) */
            if (Is[1] + sep * (Is[2] - Is[0]) <= Is[0] || Is[1] + sep * (Is[2] - Is[0]) >= Is[2]) sep = -sep;
            D = Is[1] + sep * (Is[2] - Is[0]);
            if (D <= Is[0]) D = Is[0] + 0.5 * (Is[1] - Is[0]);
            if (D >= Is[2]) D = Is[2] - 0.5 * (Is[2] - Is[1]);
            mc_level_point(Is, D, unif(&s), ls);
            for (j = 0; j < 3; j++)
                if (unif(&s) < 0.5) ls[j] = -ls[j];
        } else if (r < u->p_sep + u->p_pure) {
            double th = logu(&s, 1e-3, 0.3), ph = 2.0 * M_PI * unif(&s);
            int ax = unif(&s) < 0.6 ? 2 : 0, o1 = 1, o2 = 2 - ax;
            di->spin = 2;
            ls[ax] = (unif(&s) < 0.5 ? -1.0 : 1.0) * cos(th);
            ls[o1] = sin(th) * cos(ph);
            ls[o2] = sin(th) * sin(ph);
        } else {
            double n2 = 0.0;
            for (j = 0; j < 3; j++) {
                ls[j] = gauss(&s);
                n2 += ls[j] * ls[j];
            }
            for (j = 0; j < 3; j++) ls[j] /= sqrt(n2);
        }
        for (j = 0; j < 3; j++) lB[perm[j]] = ls[j];
    }
    L = u->w_spin * Imax;
    for (j = 0; j < 3; j++) sc->omega_B[j] = L * lB[j] / sc->inertia_B[j];
    for (j = 0; j < 4; j++) {
        q[j] = gauss(&s);
        qn += q[j] * q[j];
    }
    for (j = 0; j < 4; j++) sc->q_BO[j] = q[j] / sqrt(qn);
    /* orbit */
    {
        double r = unif(&s);
        if (r < 0.4) sc->e = 0.1 * unif(&s);
        else if (r < 0.7) sc->e = 0.1 + 0.4 * unif(&s);
        else sc->e = 0.5 + (u->e_hi - 0.5) * unif(&s);
    }
    eps = logu(&s, u->eps_lo, u->eps_hi);
    sc->p = sc->r0 = 1e7;
    g = 1.0 + sc->e;
    nudp = eps * L / Imax;
    sc->mu = pow(nudp * sc->p * sc->p / (g * g), 2) / sc->p;
    di->eps = eps;
    di->f_torque = logu(&s, u->f_lo, u->f_hi);
    A = di->f_torque * L * nudp / (g * g); /* |a0| + |a1| [N m] at r0 */
    {
        double r = unif(&s), s0 = unif(&s) < 0.5 ? -1.0 : 1.0, s1 = unif(&s) < 0.5 ? -1.0 : 1.0;
        if (r < u->p_a0) {
            di->torque = 0;
            sh = 0.0;
        } else if (r < u->p_a0 + u->p_a1) {
            di->torque = 1;
            sh = 1.0;
        } else {
            di->torque = 2;
            sh = 0.05 + 0.9 * unif(&s);
        }
        sc->a0 = s0 * (1.0 - sh) * A;
        sc->a1 = s1 * sh * A;
    }
    /* horizon */
    P = 2.0 * M_PI / (sqrt(sc->mu / (sc->p * sc->p * sc->p)) * pow(1.0 - sc->e * sc->e, 1.5));
    di->orbits = u->orb_lo + (u->orb_hi - u->orb_lo) * unif(&s);
    sc->t_peri = -floor(unif(&s) * P * 1000.0) / 1000.0;
    sc->t_start = 0.0;
    rows = ceil(di->orbits * (double)u->rows_orbit);
    sc->dt = floor(P / (double)u->rows_orbit * 1000.0) / 1000.0;
    sc->t_end = rows * sc->dt;
}

void mc_draw(int dist, unsigned long long seed, long i, scenario_t *sc, mc_drawinfo *di)
{
    if (dist == MC_DIST_LEGACY) {
        mc_sample m;
        draw((uint64_t)seed, i, sc, &m);
        memset(di, 0, sizeof *di);
        di->eps = m.eps;
        di->orbits = 1.0;
        return;
    }
    draw_user(dist == MC_DIST_HOLDOUT ? &dist_holdout : &dist_calib, (uint64_t)seed, i, sc, di);
}

typedef struct {
    const rows_t *avg;
    const double *nu;
    double *err;
    long k;
} cmp2_t;

static void cmp_row2(double t, double nu, const double l[3], void *ctx)
{
    cmp2_t *c = ctx;
    (void)t;
    (void)nu;
    if (c->k < c->avg->n) {
        const double *a = c->avg->l + 3 * c->k;
        double x = a[1] * l[2] - a[2] * l[1], y = a[2] * l[0] - a[0] * l[2], z = a[0] * l[1] - a[1] * l[0];
        c->err[c->k] = atan2(sqrt(x * x + y * y + z * z), a[0] * l[0] + a[1] * l[1] + a[2] * l[2]);
        c->k++;
    }
}

typedef struct {
    rows_t r;
    double *nu;
    double *bound;
} keep2_t;

static int keep_avg2(const avg_row_t *r, void *ctx)
{
    keep2_t *v = ctx;
    if (v->r.k >= v->r.n) return 1;
    memcpy(v->r.l + 3 * v->r.k, r->l_O, sizeof r->l_O);
    v->nu[v->r.k] = r->nu;
    if (v->bound != NULL) v->bound[v->r.k] = r->err_bound;
    v->r.k++;
    return 0;
}

int mc_compare(const scenario_t *sc, double *err, double *nu, avg_info_t *info, char *err_msg, size_t len)
{
    return mc_compare_b(sc, err, nu, NULL, info, err_msg, len);
}

int mc_compare_b(const scenario_t *sc, double *err, double *nu, double *bound, avg_info_t *info, char *err_msg,
                 size_t len)
{
    keep2_t a;
    cmp2_t c;
    int rc;
    a.r.n = scenario_rows(sc);
    a.r.k = 0;
    a.nu = nu;
    a.bound = bound;
    a.r.l = malloc((size_t)(a.r.n > 0 ? a.r.n : 1) * 3 * sizeof(double));
    if (a.r.l == NULL) return -1;
    rc = MC_AVG_RUN(sc, keep_avg2, &a, info, err_msg, len);
    if (rc == 0) {
        c.avg = &a.r;
        c.nu = nu;
        c.err = err;
        c.k = 0;
        rc = full_run(sc, 1e-12, cmp_row2, &c, err_msg, len);
        if (rc == 0 && c.k != a.r.n) rc = 3;
        if (rc == 2) rc = 3;
    } else {
        rc = 2;
    }
    free(a.r.l);
    return rc;
}

typedef struct {
    pthread_mutex_t mu;
    long next, n;
    void (*fn)(long, void *);
    void *ctx;
} gpool_t;

static void *gworker(void *arg)
{
    gpool_t *p = arg;
    for (;;) {
        long i;
        pthread_mutex_lock(&p->mu);
        i = p->next++;
        pthread_mutex_unlock(&p->mu);
        if (i >= p->n) return NULL;
        p->fn(i, p->ctx);
    }
}

int mc_pool(long n, int workers, void (*fn)(long i, void *ctx), void *ctx)
{
    gpool_t p;
    pthread_t th[64];
    int k, started = 0;
    if (workers < 1) workers = 1;
    if (workers > 64) workers = 64;
    pthread_mutex_init(&p.mu, NULL);
    p.next = 0;
    p.n = n;
    p.fn = fn;
    p.ctx = ctx;
    for (k = 0; k < workers; k++) {
        if (pthread_create(&th[k], NULL, gworker, &p) != 0) break;
        started++;
    }
    for (k = 0; k < started; k++) pthread_join(th[k], NULL);
    pthread_mutex_destroy(&p.mu);
    return started == 0 ? -1 : 0;
}

void mc_vr_in(const scenario_t *sc, const avg_info_t *info, vr_in *vi)
{
    double L2 = 0.0, T2 = 0.0;
    int j;
    for (j = 0; j < 3; j++) {
        double Lj = sc->inertia_B[j] * sc->omega_B[j];
        L2 += Lj * Lj;
        T2 += Lj * sc->omega_B[j];
        vi->I[j] = sc->inertia_B[j];
    }
    vi->L = sqrt(L2);
    vi->D = L2 / T2;
    vi->t_nut = info->t_nut;
    vi->F = info->F;
    vi->a0 = sc->a0;
    vi->a1 = sc->a1;
    vi->r0 = sc->r0;
    vi->mu = sc->mu;
    vi->p = sc->p;
    vi->e = sc->e;
    vi->kappa0 = info->kappa0;
    vi->kappa1 = sc->a1 * info->G * sc->r0 * sc->r0 / (vi->L * sqrt(sc->mu * sc->p)); /* as the module forms it */
    vi->u = MC_UNIT_ROUNDOFF;
}

/* ---- the validity check: coverage, sharpness, recall, false alarms -------- */

typedef struct {
    int dist;
    unsigned long long seed;
    const long *idx;
    mc_vsample *out;
} vpool_t;

static void validity_one(long k, void *ctx)
{
    vpool_t *p = ctx;
    mc_vsample *v = &p->out[k];
    scenario_t sc;
    avg_info_t info;
    vr_in vi;
    char msg[256];
    double *err, *nu, *bound;
    long i = p->idx != NULL ? p->idx[k] : k, r;
    memset(v, 0, sizeof *v);
    v->index = i;
    mc_draw(p->dist, p->seed, i, &sc, &v->di);
    v->rows = scenario_rows(&sc);
    v->e = sc.e;
    err = malloc((size_t)(v->rows > 0 ? v->rows : 1) * 3 * sizeof(double));
    if (err == NULL) {
        v->rc = -1;
        return;
    }
    nu = err + v->rows;
    bound = nu + v->rows;
    memset(&info, 0, sizeof info);
    v->rc = mc_compare_b(&sc, err, nu, bound, &info, msg, sizeof msg);
    if (v->rc == 0) {
        /* the flight module's class and bound are what is checked; the reference's class
         * (validity_ref.c, double) is kept beside it */
        mc_vr_in(&sc, &info, &vi);
        vr_eval(&vi, &v->vo);
        v->cls = (int)info.validity;
        v->reasons = info.reasons;
        v->c0 = info.c0;
        v->c1 = info.c1;
        v->eps = fmax(info.eps_torque, info.eps_orbit);
        v->F = info.F;
        v->sep = info.sep;
        for (r = 0; r < v->rows; r++) {
            v->err_max = fmax(v->err_max, err[r]);
            v->worst = fmax(v->worst, err[r] / bound[r]);
        }
        v->dnu_end = fabs(nu[v->rows - 1] - nu[0]);
        v->bound_end = bound[v->rows - 1];
        v->ok = 1;
    }
    free(err);
}

int mc_validity(int dist, unsigned long long seed, long n, const long *idx, int workers, mc_vsample *out)
{
    vpool_t p;
    p.dist = dist;
    p.seed = seed;
    p.idx = idx;
    p.out = out;
    return mc_pool(n, workers, validity_one, &p);
}

int mc_big(const mc_vsample *v)
{
    return v->ok && (v->err_max > MC_BIG_ABS || v->err_max > MC_BIG_EPS * v->eps);
}

void mc_vstats_of(const mc_vsample *s, long n, int (*sel)(const mc_vsample *), mc_vstats *st)
{
    double *sh = malloc((size_t)(n > 0 ? n : 1) * sizeof *sh);
    long i, m = 0, j;
    memset(st, 0, sizeof *st);
    for (i = 0; i < n; i++) {
        const mc_vsample *v = &s[i];
        if (!v->ok) {
            st->failed++;
            continue;
        }
        if (sel != NULL && !sel(v)) continue;
        st->n++;
        st->ncls[v->cls]++;
        st->ref_differs += v->vo.cls != v->cls;
        for (j = 0; j < MC_NREASON; j++)
            if (v->reasons & (1u << j)) st->nreason[j]++;
        if (mc_big(v)) {
            st->big++;
            st->big_flagged += v->cls != LVEC_VALID;
        }
        if (v->cls != LVEC_VALID) {
            st->flagged++;
            if (v->err_max < MC_FA_EPS * v->eps) {
                st->false_alarm++;
                for (j = 0; j < MC_NREASON; j++)
                    if (v->reasons & (1u << j)) st->fa_reason[j]++;
            }
            if (v->cls == LVEC_DEGRADED) st->covered_deg += v->worst <= 1.0;
        } else {
            st->covered += v->worst <= 1.0;
            if (sh != NULL) sh[m++] = v->bound_end / fmax(v->err_max, 1e-300);
        }
    }
    st->coverage = st->ncls[LVEC_VALID] > 0 ? (double)st->covered / (double)st->ncls[LVEC_VALID] : (double)NAN;
    st->coverage_deg = st->ncls[LVEC_DEGRADED] > 0 ? (double)st->covered_deg / (double)st->ncls[LVEC_DEGRADED] : (double)NAN;
    st->recall = st->big > 0 ? (double)st->big_flagged / (double)st->big : 1.0;
    st->fa_rate = st->flagged > 0 ? (double)st->false_alarm / (double)st->flagged : (double)NAN;
    st->sharp_p10 = st->sharp_med = st->sharp_p90 = (double)NAN;
    if (sh != NULL && m > 0) {
        qsort(sh, (size_t)m, sizeof *sh, cmp_d);
        st->sharp_p10 = quant(sh, m, 0.10);
        st->sharp_med = quant(sh, m, 0.50);
        st->sharp_p90 = quant(sh, m, 0.90);
    }
    free(sh);
}
