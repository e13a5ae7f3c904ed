/*
 * full_run.c - full-model run over a scenario grid (see full_run.h).
 * The state is scaled (L_B / |L(t_start)|) so that every component is O(1)
 * and one tolerance serves all: rtol = atol.
 */
#include "full_run.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "dop853.h"
#include "euler_poinsot.h"
#include "full_model.h"

typedef struct {
    full_model_t model;
    full_row_fn row;
    full_row_stop_fn row_stop; /* used instead of row when not NULL */
    full_row_ex_fn row_ex;     /* used instead of both when not NULL */
    int illum;                 /* row_ex: the illumination window of every row */
    double rtol;               /* [-] of the run, for the windows too */
    double I_P[3], V[3][3];    /* principal moments [kg m^2] and axes (V[r][i]: body r of axis i) */
    double *cos_eps;           /* [-] the window's samples, cap of them */
    long cap;
    long win_centre, win_dir, win_j; /* the half window running: sample j -> cos_eps[centre + dir j] */
    char win_err[160];         /* a window's failure, one line ("" none) */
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

/* The rhs in reversed time s = -t, for the first half of a window. */
static void rhs_back(double s, const double *y, double *dy, void *ctx)
{
    rhs(-s, y, dy, ctx);
    for (int i = 0; i < FULL_N; i++) dy[i] = -dy[i];
}

/* cos eps = k_O . e_r of the state, e_r = (sin nu, 0, cos nu), k_O = q k_B q* [-] */
static double cos_eps_of(const full_model_t *m, const double *y)
{
    double k_O[3];
    full_quat_rotate(y + 3, m->k_B, k_O);
    return k_O[0] * sin(y[7]) + k_O[2] * cos(y[7]);
}

/* The illumination window of a body whose L_B is L_B [kg m^2/s]: its length w [s] =
 * FULL_ILLUM_CYCLES tumbling cycles, n_half samples after (and before) the centre, spaced
 * h = w / (2 n_half) <= 2 pi / (FULL_ILLUM_SAMPLES |L|/I_min) [s]. 0; or -1 at the separatrix
 * (or an L_B that is zero or not finite), -2 for a window of more than FULL_ILLUM_MAX samples. */
static int illum_plan(const double I_P[3], double V[3][3], const double L_B[3], double *w,
                      long *n_half, double *h, double *spins_half)
{
    ep_solution_t ep;
    double LP[3], L, w_max, cyc, half;
    for (int i = 0; i < 3; i++) LP[i] = V[0][i] * L_B[0] + V[1][i] * L_B[1] + V[2][i] * L_B[2];
    L = sqrt(LP[0] * LP[0] + LP[1] * LP[1] + LP[2] * LP[2]);
    if (!(L > 0.0) || !isfinite(L) || ep_init(&ep, I_P, LP) != 0) return -1;
    w_max = L / fmin(I_P[0], fmin(I_P[1], I_P[2])); /* [rad/s] >= |omega| */
    if (ep.regime == EP_STILL || !(ep.beta > 0.0)) {
        /* l fixed in the body: one cycle is one turn about L, at |omega| */
        double w_B[3] = {LP[0] / I_P[0], LP[1] / I_P[1], LP[2] / I_P[2]};
        cyc = 2.0 * M_PI / sqrt(w_B[0] * w_B[0] + w_B[1] * w_B[1] + w_B[2] * w_B[2]);
    } else {
        cyc = 4.0 * ep_ellip_k(ep.m) / ep.beta; /* the period of l_B on its polhode */
    }
    *w = (double)FULL_ILLUM_CYCLES * cyc;
    half = 0.5 * *w * w_max * (double)FULL_ILLUM_SAMPLES / (2.0 * M_PI); /* samples of a half window */
    if (!(half <= FULL_ILLUM_MAX / 2)) return -2;
    *n_half = (long)ceil(half);
    *h = 0.5 * *w / (double)*n_half;
    *spins_half = 0.5 * *w * w_max / (2.0 * M_PI);
    return 0;
}

/* The step bound of one half window (as full_run's: 1e4 + 400 per spin + 2 per sample). */
static double half_bound(long n_half, double spins_half)
{
    return 1e4 + 400.0 * spins_half + 2.0 * (double)(n_half + 1);
}

static int win_out(double t, const double *y, void *ctx)
{
    run_ctx *c = (run_ctx *)ctx;
    (void)t;
    c->cos_eps[c->win_centre + c->win_dir * c->win_j] = cos_eps_of(&c->model, y);
    c->win_j++;
    return 0;
}

/* The window's mean, least and largest cos eps about the state y at t: 0, or 1 with
 * c->win_err set. */
static int illum_window(run_ctx *c, double t, const double *y, full_row_t *r)
{
    double L_B[3], w, h, spins_half, yw[FULL_N];
    long n_half, n;
    for (int i = 0; i < 3; i++) L_B[i] = c->model.l_scale * y[i];
    int rc = illum_plan(c->I_P, c->V, L_B, &w, &n_half, &h, &spins_half);
    if (rc != 0) {
        snprintf(c->win_err, sizeof c->win_err, rc == -1 ? "omega: --illum: at t = %.9g s the body is at "
                 "the separatrix: its tumbling cycle has no finite period" : "omega: --illum: at t = %.9g s "
                 "the window would take more than 1e8 samples", t);
        return 1;
    }
    n = 2 * n_half + 1;
    if (n > c->cap) {
        double *p = realloc(c->cos_eps, (size_t)n * sizeof *p);
        if (p == NULL) {
            snprintf(c->win_err, sizeof c->win_err, "full_run: --illum: out of memory");
            return 1;
        }
        c->cos_eps = p;
        c->cap = n;
    }
    dop853_opts o = dop853_default_opts();
    o.rtol = c->rtol;
    o.atol = c->rtol;
    o.max_steps = (long)half_bound(n_half, spins_half);
    o.proj = project;
    for (int dir = 1; dir >= -1; dir -= 2) { /* the half after t, then the half before */
        dop853_grid g = {NULL, (double)dir * t, h, n_half + 1};
        c->win_centre = n_half;
        c->win_dir = dir;
        c->win_j = 0;
        for (int i = 0; i < FULL_N; i++) yw[i] = y[i];
        rc = dop853_run(dir > 0 ? rhs : rhs_back, c, FULL_N, (double)dir * t, yw, &g, &o, win_out, NULL);
        if (rc != DOP853_OK || c->win_j != n_half + 1) {
            snprintf(c->win_err, sizeof c->win_err, "full_run: --illum: the window's integration failed "
                     "(dop853 code %d) about t = %.9g s", rc, t);
            return 1;
        }
    }
    /* trapezoid mean over the whole cycles; the extremes refined by the parabola through the
     * extreme sample and its neighbours */
    double sum = 0.0;
    long jmin = 0, jmax = 0;
    for (long j = 0; j < n; j++) {
        sum += (j == 0 || j == n - 1) ? 0.5 * c->cos_eps[j] : c->cos_eps[j];
        if (c->cos_eps[j] < c->cos_eps[jmin]) jmin = j;
        if (c->cos_eps[j] > c->cos_eps[jmax]) jmax = j;
    }
    r->cos_eps_mean = sum / (double)(n - 1);
    r->cos_eps_min = c->cos_eps[jmin];
    r->cos_eps_max = c->cos_eps[jmax];
    if (jmin > 0 && jmin < n - 1) {
        double a = c->cos_eps[jmin - 1], b = c->cos_eps[jmin], d = c->cos_eps[jmin + 1], q = a - 2.0 * b + d;
        if (q > 0.0) r->cos_eps_min = fmax(-1.0, b - (d - a) * (d - a) / (8.0 * q));
    }
    if (jmax > 0 && jmax < n - 1) {
        double a = c->cos_eps[jmax - 1], b = c->cos_eps[jmax], d = c->cos_eps[jmax + 1], q = a - 2.0 * b + d;
        if (q < 0.0) r->cos_eps_max = fmin(1.0, b - (d - a) * (d - a) / (8.0 * q));
    }
    r->illum_window = w;
    return 0;
}

static int out(double t, const double *y, void *ctx)
{
    run_ctx *c = (run_ctx *)ctx;
    if (c->row_ex != NULL) {
        full_row_t r;
        double L_O[3];
        full_model_L_O(&c->model, y, L_O);
        double n = sqrt(L_O[0] * L_O[0] + L_O[1] * L_O[1] + L_O[2] * L_O[2]);
        r.t = t;
        r.nu = y[7];
        for (int i = 0; i < 3; i++) r.l_O[i] = L_O[i] / n;
        for (int i = 0; i < 4; i++) r.q_BO[i] = y[3 + i];
        full_model_omega_B(&c->model, y, r.omega_B);
        r.cos_eps_mean = r.cos_eps_min = r.cos_eps_max = r.illum_window = NAN;
        if (c->illum && illum_window(c, t, y, &r) != 0) return 1;
        return c->row_ex(&r, c->row_ctx);
    }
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

/* The step bound of the illumination windows of one row, from the state at t_start
 * (FULL_RUN_MAX_STEPS + 1 where it has none). */
static double illum_row_bound(const scenario_t *sc)
{
    double I[3], V[3][3], L_B[3], w, h, spins_half;
    long n_half;
    scenario_principal_axes(sc, I, V);
    scenario_L_B(sc, L_B);
    if (illum_plan(I, V, L_B, &w, &n_half, &h, &spins_half) != 0) return FULL_RUN_MAX_STEPS + 1.0;
    return 2.0 * half_bound(n_half, spins_half);
}

static double step_bound(const scenario_t *sc, int illum)
{
    long rows = full_run_rows(sc);
    if (rows < 1) return FULL_RUN_MAX_STEPS + 1.0;
    /* spin periods at the fastest rate |L|/I_min, plus orbit revolutions */
    double t1 = sc->t_start + (double)(rows - 1) * sc->dt;
    double spins = (t1 - sc->t_start) * (l_norm(sc) / i_min(sc)) / (2.0 * 3.14159265358979323846);
    double revs = (nu_at(sc, t1) - nu_at(sc, sc->t_start)) / (2.0 * 3.14159265358979323846);
    return 1e4 + 400.0 * (spins + revs) + 2.0 * (double)rows + (illum ? (double)rows * illum_row_bound(sc) : 0.0);
}

double full_run_step_bound(const scenario_t *sc)
{
    return step_bound(sc, 0);
}

static int fail(char *err, size_t errlen, int code, const char *msg)
{
    if (err != NULL && errlen > 0) snprintf(err, errlen, "%s", msg);
    return code;
}

static int run(const scenario_t *sc, double rtol, full_row_fn row, full_row_stop_fn row_stop,
               full_row_ex_fn row_ex, int illum, void *ctx, char *err, size_t errlen)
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
    c.row_ex = row_ex;
    c.illum = row_ex != NULL && illum;
    c.rtol = rtol;
    scenario_principal_axes(sc, c.I_P, c.V);
    c.cos_eps = NULL;
    c.cap = 0;
    c.win_err[0] = '\0';
    c.row_ctx = ctx;
    c.rhs_calls = 0;
    c.t0 = sc->t_start;
    c.t1 = sc->t_start + (double)(rows - 1) * sc->dt;
    c.last_report = 0.0;
    clock_gettime(CLOCK_MONOTONIC, &c.start);
    full_model_state(&c.model, sc->omega_B, sc->q_BO, nu_at(sc, sc->t_start), y);

    double bound = step_bound(sc, c.illum);
    if (bound > FULL_RUN_MAX_STEPS)
        return fail(err, errlen, 2, "t_end: run too long for the full model (step bound > 2e9)");

    dop853_opts o = dop853_default_opts();
    o.rtol = rtol;
    o.atol = rtol;
    o.max_steps = (long)step_bound(sc, 0); /* the run's own steps (each window has its bound) */
    o.proj = project;
    dop853_grid g = {NULL, sc->t_start, sc->dt, rows};
    dop853_stats st = {0, 0, 0, 0.0, 0.0};
    int rc = dop853_run(rhs, &c, FULL_N, sc->t_start, y, &g, &o, out, &st);
    free(c.cos_eps);
    if (c.win_err[0] != '\0') return fail(err, errlen, 3, c.win_err);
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
    return run(sc, rtol, row, NULL, NULL, 0, ctx, err, errlen);
}

int full_run_stoppable(const scenario_t *sc, double rtol, full_row_stop_fn row, void *ctx,
                       char *err, size_t errlen)
{
    return run(sc, rtol, NULL, row, NULL, 0, ctx, err, errlen);
}

int full_run_ex(const scenario_t *sc, double rtol, int illum, full_row_ex_fn row, void *ctx,
                char *err, size_t errlen)
{
    return run(sc, rtol, NULL, NULL, row, illum, ctx, err, errlen);
}

int full_run_span(scenario_t *sc, double window, char *err, size_t len)
{
    return full_run_span_ex(sc, window, 0, err, len);
}

int full_run_span_ex(scenario_t *sc, double window, int illum, char *err, size_t len)
{
    double span = sc->t_end - sc->t_start, lo = 0.0, hi, b;
    scenario_t s = *sc;
    int i;
    if (window > 0.0 && window * 86400.0 < span) {
        sc->t_end = sc->t_start + window * 86400.0;
    }
    b = step_bound(sc, illum);
    if (b <= FULL_RUN_MAX_STEPS) {
        return 0;
    }
    if (illum && !(illum_row_bound(sc) <= FULL_RUN_MAX_STEPS)) {
        snprintf(err, len, "omega: --illum: the body is at the separatrix (no finite tumbling cycle) or its "
                           "window would take more than %g samples", FULL_ILLUM_MAX);
        return 2;
    }
    /* the largest window that fits (the bound grows with t_end): bisection in days */
    hi = (sc->t_end - sc->t_start) / 86400.0;
    for (i = 0; i < 60; i++) {
        double mid = 0.5 * (lo + hi);
        s.t_end = sc->t_start + mid * 86400.0;
        if (step_bound(&s, illum) <= FULL_RUN_MAX_STEPS) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    snprintf(err, len, "t_end: the full model's step bound for this span is %.3g steps, beyond its limit of %g "
                       "(400 steps per spin period at |L|/I_min and per orbit revolution%s); integrate the first days "
                       "with --window DAYS with DAYS <= %g", b, FULL_RUN_MAX_STEPS,
             illum ? ", and the --illum windows of every row" : "", lo >= 1.0 ? floor(lo) : floor(lo * 1e3) / 1e3);
    return 2;
}
