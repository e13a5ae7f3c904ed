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
#include "scenario.h"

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
    if (avg_run_f64(&sc, keep_avg, &a, &info, err, sizeof err) == 0) {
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
        }
    }
    free(a.l);
}

typedef struct {
    pthread_mutex_t mu;
    long next, n;
    uint64_t seed;
    mc_sample *out;
} pool_t;

static void *worker(void *arg)
{
    pool_t *p = arg;
    for (;;) {
        long i;
        pthread_mutex_lock(&p->mu);
        i = p->next++;
        pthread_mutex_unlock(&p->mu);
        if (i >= p->n) return NULL;
        run_one(p->seed, i, &p->out[i]);
    }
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
    pool_t p;
    pthread_t th[64];
    struct timespec t0, t1, c0, c1;
    double *e1, *e2;
    long i, m = 0;
    int k, started = 0;
    if (workers < 1) workers = 1;
    if (workers > 64) workers = 64;
    pthread_mutex_init(&p.mu, NULL);
    p.next = 0;
    p.n = n;
    p.seed = seed;
    p.out = out;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &c0);
    for (k = 0; k < workers; k++) {
        if (pthread_create(&th[k], NULL, worker, &p) != 0) break;
        started++;
    }
    for (k = 0; k < started; k++) pthread_join(th[k], NULL);
    clock_gettime(CLOCK_MONOTONIC, &t1);
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &c1);
    pthread_mutex_destroy(&p.mu);
    if (started == 0) return -1;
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
