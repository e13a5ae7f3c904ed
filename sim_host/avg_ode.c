/*
 * avg_ode.c - the averaged model integrated numerically (see avg_ode.h).
 */
#include "avg_ode.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "dop853.h"
#include "euler_poinsot.h"
#include "full_model.h"

#define NQUAD 512 /* trapezoid points over one period of L_B(t) */

/* The body in its principal frame: moments I, L and k there (L_P = V^T J omega_B,
 * k_P = V^T k_B), and |L|. */
static double principal_state(const scenario_t *sc, double I[3], double LP[3], double kP[3])
{
    double V[3][3], LB[3], k[3], L;
    int i;
    scenario_principal_axes(sc, I, V);
    scenario_L_B(sc, LB);
    scenario_k(sc, k);
    for (i = 0; i < 3; i++) {
        LP[i] = V[0][i] * LB[0] + V[1][i] * LB[1] + V[2][i] * LB[2];
        kP[i] = V[0][i] * k[0] + V[1][i] * k[1] + V[2][i] * k[2];
    }
    L = sqrt(LB[0] * LB[0] + LB[1] * LB[1] + LB[2] * LB[2]);
    return L;
}

int avgode_FG(const scenario_t *sc, double *F, double *G)
{
    ep_solution_t ep;
    double I[3], LP[3], kP[3], L, s1 = 0.0, s2 = 0.0;
    int i;
    L = principal_state(sc, I, LP, kP);
    if (ep_init(&ep, I, LP) != 0) {
        return -2;
    }
    if (ep.regime == EP_STILL || ep.beta == 0.0) {
        /* l fixed in the body: l.k is constant */
        *F = (LP[0] * kP[0] + LP[1] * kP[1] + LP[2] * kP[2]) / L;
        *G = 1.5 * (*F) * (*F) - 0.5;
        return 0;
    }
    {
        double period = 4.0 * ep_ellip_k(ep.m) / ep.beta;
        for (i = 0; i < NQUAD; i++) {
            double Lt[3], c;
            ep_eval(&ep, period * (double)i / NQUAD, Lt);
            c = (Lt[0] * kP[0] + Lt[1] * kP[1] + Lt[2] * kP[2]) /
                sqrt(Lt[0] * Lt[0] + Lt[1] * Lt[1] + Lt[2] * Lt[2]);
            s1 += c;
            s2 += c * c;
        }
    }
    *F = s1 / NQUAD;
    *G = 1.5 * (s2 / NQUAD) - 0.5;
    return 0;
}

typedef struct {
    double k0, k1;
    const scenario_t *sc;
    const double *t; /* grid times, by index */
    long k;
    full_row_fn row;
    full_row_stop_fn row_stop; /* used instead of row when not NULL */
    void *ctx;
} ode_ctx;

static void rhs(double nu, const double *l, double *d, void *vc)
{
    const ode_ctx *c = vc;
    double er[3] = {sin(nu), 0.0, cos(nu)};
    double k = c->k0 + c->k1 * (er[0] * l[0] + er[2] * l[2]);
    d[0] = k * (er[1] * l[2] - er[2] * l[1]);
    d[1] = k * (er[2] * l[0] - er[0] * l[2]);
    d[2] = k * (er[0] * l[1] - er[1] * l[0]);
}

static void renorm(double nu, double *l, void *vc)
{
    double n = sqrt(l[0] * l[0] + l[1] * l[1] + l[2] * l[2]);
    (void)nu;
    (void)vc;
    l[0] /= n;
    l[1] /= n;
    l[2] /= n;
}

static int out(double nu, const double *l, void *vc)
{
    ode_ctx *c = vc;
    int stop = 0;
    if (c->row_stop != NULL) {
        stop = c->row_stop(c->t[c->k], nu, l, c->ctx);
    } else if (c->row != NULL) {
        c->row(c->t[c->k], nu, l, c->ctx);
    }
    c->k++;
    return stop;
}

static int run(const scenario_t *sc, double rtol, const double *FG, full_row_fn row,
               full_row_stop_fn row_stop, void *ctx, double *kappa, char *err, size_t errlen)
{
    double F, G, LB[3], L = 0.0, l[3], q[4], scale;
    long n = scenario_rows(sc), k;
    double *nu_grid, *t_grid;
    ode_ctx c;
    dop853_grid grid;
    dop853_opts opt = dop853_default_opts();
    int i, rc;
    if (FG != NULL) {
        F = FG[0];
        G = FG[1];
    } else if (avgode_FG(sc, &F, &G) != 0) {
        snprintf(err, errlen, "omega: at the separatrix, the averages are undefined");
        return 2;
    }
    scenario_L_B(sc, LB);
    L = sqrt(LB[0] * LB[0] + LB[1] * LB[1] + LB[2] * LB[2]);
    for (i = 0; i < 4; i++) {
        q[i] = sc->q_BO[i];
    }
    full_quat_rotate(q, LB, l);
    for (i = 0; i < 3; i++) {
        l[i] /= L;
    }
    scale = sc->r0 * sc->r0 / (L * sqrt(sc->mu * sc->p));
    c.k0 = sc->a0 * F * scale;
    c.k1 = sc->a1 * G * scale;
    if (kappa != NULL) {
        kappa[0] = F;
        kappa[1] = G;
        kappa[2] = c.k0;
        kappa[3] = c.k1;
    }
    nu_grid = malloc((size_t)(n > 0 ? n : 1) * sizeof *nu_grid);
    t_grid = malloc((size_t)(n > 0 ? n : 1) * sizeof *t_grid);
    if (nu_grid == NULL || t_grid == NULL) {
        free(nu_grid);
        free(t_grid);
        snprintf(err, errlen, "output: out of memory");
        return 2;
    }
    for (k = 0; k < n; k++) {
        t_grid[k] = sc->t_start + (double)k * sc->dt;
        nu_grid[k] = full_kepler_nu(sc->mu, sc->p, sc->e, t_grid[k] - sc->t_peri);
    }
    c.sc = sc;
    c.t = t_grid;
    c.k = 0;
    c.row = row;
    c.row_stop = row_stop;
    c.ctx = ctx;
    grid.t = nu_grid;
    grid.t_first = 0.0;
    grid.dt = 0.0;
    grid.n = n;
    opt.rtol = rtol;
    opt.atol = rtol;
    opt.hmax = 0.05 / (1.0 + fabs(c.k0) + fabs(c.k1)); /* resolve e_r(nu) and the rotation */
    opt.proj = renorm;
    opt.max_steps = 200000000L;
    rc = dop853_run(rhs, &c, 3, nu_grid[0], l, &grid, &opt, out, NULL);
    free(nu_grid);
    free(t_grid);
    if (rc == DOP853_STOPPED) {
        return 4;
    }
    if (rc != DOP853_OK) {
        snprintf(err, errlen, "integration: DOP853 failed (code %d)", rc);
        return 3;
    }
    return 0;
}

int avgode_run(const scenario_t *sc, double rtol, const double *FG, full_row_fn row, void *ctx,
               double *kappa, char *err, size_t errlen)
{
    return run(sc, rtol, FG, row, NULL, ctx, kappa, err, errlen);
}

int avgode_run_stoppable(const scenario_t *sc, double rtol, const double *FG, full_row_stop_fn row,
                         void *ctx, double *kappa, char *err, size_t errlen)
{
    return run(sc, rtol, FG, NULL, row, ctx, kappa, err, errlen);
}
