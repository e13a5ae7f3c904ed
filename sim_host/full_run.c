/*
 * full_run.c - full-model run over a scenario grid (see full_run.h).
 * The state is scaled (L_B / |L(t_start)|) so that every component is O(1)
 * and one tolerance serves all: rtol = atol.
 */
#include "full_run.h"

#include <math.h>
#include <stdio.h>
#include <time.h>

#include "dop853.h"
#include "full_model.h"

typedef struct {
    full_model_t model;
    full_row_fn row;
    full_row_stop_fn row_stop; /* used instead of row when not NULL */
    void *row_ctx;
    long rhs_calls;
    double t0, t1;          /* [s] span of the run, for progress */
    struct timespec start;  /* wall clock at the start */
    double last_report;     /* [s] wall time of the last progress line */
} run_ctx;

static double wall_since(const struct timespec *s)
{
    struct timespec now;
    clock_gettime(CLOCK_MONOTONIC, &now);
    return (double)(now.tv_sec - s->tv_sec) + 1e-9 * (double)(now.tv_nsec - s->tv_nsec);
}

static void rhs(double t, const double *y, double *dy, void *ctx)
{
    run_ctx *c = (run_ctx *)ctx;
    full_model_rhs(t, y, dy, &c->model);
    if ((++c->rhs_calls & 0xFFFFF) == 0) { /* ~1e6 calls: a few tenths of a second */
        double w = wall_since(&c->start);
        if (w > 3.0 && w - c->last_report > 2.0) {
            double frac = c->t1 > c->t0 ? (t - c->t0) / (c->t1 - c->t0) : 1.0;
            fprintf(stderr, "full_run: %5.1f%%  t = %.6g s  (%.0f s wall)\n", 100.0 * frac, t, w);
            c->last_report = w;
        }
    }
}

static void project(double t, double *y, void *ctx)
{
    (void)ctx;
    full_model_project(t, y, NULL);
}

static int out(double t, const double *y, void *ctx)
{
    run_ctx *c = (run_ctx *)ctx;
    if (c->row != NULL || c->row_stop != NULL) {
        double L_O[3];
        full_model_L_O(&c->model, y, L_O);
        double n = sqrt(L_O[0] * L_O[0] + L_O[1] * L_O[1] + L_O[2] * L_O[2]);
        const double l_O[3] = {L_O[0] / n, L_O[1] / n, L_O[2] / n};
        if (c->row_stop != NULL) return c->row_stop(t, y[7], l_O, c->row_ctx);
        c->row(t, y[7], l_O, c->row_ctx);
    }
    return 0;
}

long full_run_rows(const scenario_t *sc)
{
    return scenario_rows(sc); /* one grid rule for every model */
}

static double l_norm(const scenario_t *sc)
{
    double L[3];
    scenario_L_B(sc, L);
    return sqrt(L[0] * L[0] + L[1] * L[1] + L[2] * L[2]);
}

/* largest and smallest principal moment */
static double i_max(const scenario_t *sc)
{
    double I[3];
    scenario_principal(sc, I);
    return I[2];
}

static double i_min(const scenario_t *sc)
{
    double I[3];
    scenario_principal(sc, I);
    return I[0];
}

static double nu_at(const scenario_t *sc, double t)
{
    return full_kepler_nu(sc->mu, sc->p, sc->e, t - sc->t_peri);
}

double full_eps_torque(const scenario_t *sc, double t)
{
    double L = l_norm(sc);
    double rr = sc->r0 * (1.0 + sc->e * cos(nu_at(sc, t))) / sc->p;
    return (fabs(sc->a0) + fabs(sc->a1)) * rr * rr * i_max(sc) / (L * L);
}

double full_eps_orbit(const scenario_t *sc, double t)
{
    double g = 1.0 + sc->e * cos(nu_at(sc, t));
    double nudot = sqrt(sc->mu * sc->p) * g * g / (sc->p * sc->p);
    return nudot * i_max(sc) / l_norm(sc);
}

double full_run_step_bound(const scenario_t *sc)
{
    long rows = full_run_rows(sc);
    if (rows < 1) return FULL_RUN_MAX_STEPS + 1.0;
    /* spin periods at the fastest rate |L|/I_min, plus orbit revolutions */
    double t1 = sc->t_start + (double)(rows - 1) * sc->dt;
    double spins = (t1 - sc->t_start) * (l_norm(sc) / i_min(sc)) / (2.0 * 3.14159265358979323846);
    double revs = (nu_at(sc, t1) - nu_at(sc, sc->t_start)) / (2.0 * 3.14159265358979323846);
    return 1e4 + 400.0 * (spins + revs) + 2.0 * (double)rows;
}

static int fail(char *err, size_t errlen, int code, const char *msg)
{
    if (err != NULL && errlen > 0) snprintf(err, errlen, "%s", msg);
    return code;
}

static int run(const scenario_t *sc, double rtol, full_row_fn row, full_row_stop_fn row_stop,
               void *ctx, char *err, size_t errlen)
{
    run_ctx c;
    double y[FULL_N];

    for (int i = 0; i < 6; i++)
        if (!isfinite(sc->J_B[i]) || (i < 3 && !isfinite(sc->inertia_B[i])))
            return fail(err, errlen, 2, "inertia: moments must be finite and > 0");
    if (!(i_min(sc) > 0.0)) return fail(err, errlen, 2, "inertia: moments must be finite and > 0");
    for (int i = 0; i < 3; i++)
        if (!isfinite(sc->k_B[i])) return fail(err, errlen, 2, "k_B: not finite");
    double qn = 0.0;
    for (int i = 0; i < 4; i++) qn += sc->q_BO[i] * sc->q_BO[i];
    if (!(qn > 0.0) || !isfinite(qn)) return fail(err, errlen, 2, "q_BO: zero or not finite");
    if (!isfinite(sc->a0) || !isfinite(sc->a1)) return fail(err, errlen, 2, "a0: a0, a1 must be finite");
    if (!(sc->r0 > 0.0) || !isfinite(sc->r0)) return fail(err, errlen, 2, "r0: must be > 0");
    if (!(sc->mu > 0.0) || !isfinite(sc->mu)) return fail(err, errlen, 2, "mu: must be > 0");
    if (!(sc->p > 0.0) || !isfinite(sc->p)) return fail(err, errlen, 2, "p: must be > 0");
    if (!(sc->e >= 0.0 && sc->e < 1.0)) return fail(err, errlen, 2, "e: must be in [0, 1)");
    if (!isfinite(sc->t_peri) || !isfinite(sc->t_start))
        return fail(err, errlen, 2, "t_start: times must be finite");
    long rows = full_run_rows(sc);
    if (rows < 1) return fail(err, errlen, 2, "dt: need dt > 0 and t_end >= t_start");
    if (!(rtol >= 1e-14 && rtol <= 1e-3)) return fail(err, errlen, 2, "rtol: must be in [1e-14, 1e-3]");
    double L = l_norm(sc);
    if (!(L > 0.0) || !isfinite(L)) return fail(err, errlen, 2, "omega: |L| must be > 0");

    full_model_init(&c.model, sc, L);
    c.row = row;
    c.row_stop = row_stop;
    c.row_ctx = ctx;
    c.rhs_calls = 0;
    c.t0 = sc->t_start;
    c.t1 = sc->t_start + (double)(rows - 1) * sc->dt;
    c.last_report = 0.0;
    clock_gettime(CLOCK_MONOTONIC, &c.start);
    full_model_state(&c.model, sc->omega_B, sc->q_BO, nu_at(sc, sc->t_start), y);

    double bound = full_run_step_bound(sc);
    if (bound > FULL_RUN_MAX_STEPS)
        return fail(err, errlen, 2, "t_end: run too long for the full model (step bound > 2e9)");

    dop853_opts o = dop853_default_opts();
    o.rtol = rtol;
    o.atol = rtol;
    o.max_steps = (long)bound;
    o.proj = project;
    dop853_grid g = {NULL, sc->t_start, sc->dt, rows};
    dop853_stats st = {0, 0, 0, 0.0, 0.0};
    int rc = dop853_run(rhs, &c, FULL_N, sc->t_start, y, &g, &o, out, &st);
    if (rc == DOP853_STOPPED) return 4;
    if (rc != DOP853_OK) {
        char msg[160];
        snprintf(msg, sizeof msg, "full_run: integration failed (dop853 code %d) near t = %.9g s after %ld steps",
                 rc, st.t_reached, st.n_accept + st.n_reject);
        return fail(err, errlen, 3, msg);
    }
    return 0;
}

int full_run(const scenario_t *sc, double rtol, full_row_fn row, void *ctx,
             char *err, size_t errlen)
{
    return run(sc, rtol, row, NULL, ctx, err, errlen);
}

int full_run_stoppable(const scenario_t *sc, double rtol, full_row_stop_fn row, void *ctx,
                       char *err, size_t errlen)
{
    return run(sc, rtol, NULL, row, ctx, err, errlen);
}

int full_run_span(scenario_t *sc, double window, char *err, size_t len)
{
    double span = sc->t_end - sc->t_start, lo = 0.0, hi, b;
    scenario_t s = *sc;
    int i;
    if (window > 0.0 && window * 86400.0 < span) {
        sc->t_end = sc->t_start + window * 86400.0;
    }
    b = full_run_step_bound(sc);
    if (b <= FULL_RUN_MAX_STEPS) {
        return 0;
    }
    /* the largest window that fits (the bound grows with t_end): bisection in days */
    hi = (sc->t_end - sc->t_start) / 86400.0;
    for (i = 0; i < 60; i++) {
        double mid = 0.5 * (lo + hi);
        s.t_end = sc->t_start + mid * 86400.0;
        if (full_run_step_bound(&s) <= FULL_RUN_MAX_STEPS) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    snprintf(err, len, "t_end: the full model's step bound for this span is %.3g steps, beyond its limit of %g "
                       "(400 steps per spin period at |L|/I_min and per orbit revolution); integrate the first days "
                       "with --window DAYS with DAYS <= %g", b, FULL_RUN_MAX_STEPS, lo >= 1.0 ? floor(lo) : floor(lo * 1e3) / 1e3);
    return 2;
}
