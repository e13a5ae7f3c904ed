/*
 * avg_ode.h - the averaged model integrated numerically (host, double),
 * independently of fsw/: a reference for the flight module's closed forms,
 * including the a1 (cos eps) term.
 *   F, G: period averages of l.k and (l.k)^2 over the analytic torque-free
 *         motion (euler_poinsot.c), by the trapezoid rule over one period
 *         (exponentially convergent for a periodic analytic integrand);
 *   then dl/dnu = [kappa0 + kappa1 (l.e_r)] e_r x l integrated in nu with
 *   DOP853 to rtol, and reported at nu(t) of the scenario's grid
 *   (full_kepler_nu, long-double Kepler).
 */
#ifndef LVEC_AVG_ODE_H
#define LVEC_AVG_ODE_H

#include <stddef.h>

#include "full_run.h"
#include "scenario.h"

/* F and G of the scenario's body and initial rate. 0, or -2 at the separatrix. */
int avgode_FG(const scenario_t *sc, double *F, double *G);

/* Run over the grid (row as in full_run). FG: F, G to use instead of the
 * quadrature (NULL: avgode_FG). kappa (may be NULL) receives F, G, kappa0,
 * kappa1. Returns 0; 2 bad scenario (err); 3 integration failure. */
int avgode_run(const scenario_t *sc, double rtol, const double *FG, full_row_fn row, void *ctx,
               double *kappa, char *err, size_t errlen);

/* avgode_run with a row callback that can stop the run: returns 4 when it did. */
int avgode_run_stoppable(const scenario_t *sc, double rtol, const double *FG, full_row_stop_fn row,
                         void *ctx, double *kappa, char *err, size_t errlen);

#endif
