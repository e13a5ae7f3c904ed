/*
 * full_run.h - run the full (unaveraged) model of full_model.h over a
 * scenario's output grid with DOP853 (host side, double, independent of fsw/).
 */
#ifndef LVEC_FULL_RUN_H
#define LVEC_FULL_RUN_H

#include <stddef.h>

#include "scenario.h"

/* One output row: t [s], nu [rad] (continuous), unit L in OXYZ. */
typedef void (*full_row_fn)(double t, double nu, const double l_O[3], void *ctx);

/*
 * Integrate from t_start to the last grid time t_start + k dt <= t_end
 * (k = 0, 1, ...; rows = floor((t_end - t_start)/dt + 1e-9) + 1), calling row()
 * once per grid time (row may be NULL). rtol: DOP853 relative tolerance
 * (1e-14 .. 1e-3; atol = rtol on the scaled state), e.g. 1e-11.
 * The step count is bounded (full_run_step_bound: 10^4 + 400 steps per spin
 * period at the fastest rate |L|/I_min and per orbit revolution spanned, plus 2
 * per row); a run whose bound exceeds FULL_RUN_MAX_STEPS is refused (2).
 * Writes progress lines to stderr every ~2 s once a run has taken > 3 s.
 * Returns 0; or 2 with a one-line message in err for a bad scenario, 3 when
 * the integration fails (step limit, step-size underflow, non-finite state).
 */
int full_run(const scenario_t *sc, double rtol, full_row_fn row, void *ctx,
             char *err, size_t errlen);

/* Largest step bound full_run accepts: at ~40 steps per spin period in
 * practice, a run at the bound would take about a minute of CPU. */
#define FULL_RUN_MAX_STEPS 2e9

/* The step bound of full_run for sc (FULL_RUN_MAX_STEPS + 1 if the grid is
 * invalid); it grows with t_end. */
double full_run_step_bound(const scenario_t *sc);

/* The span the full model integrates (lvec-sim --window): t_end cut to the
 * first `window` days (0: all), within the step limit. 0; or 2 with
 * "t_end: ..." in err naming the largest window that fits (sc untouched then
 * but for the cut). */
int full_run_span(scenario_t *sc, double window, char *err, size_t len);

/* As full_row_fn, but a non-zero return stops the run. */
typedef int (*full_row_stop_fn)(double t, double nu, const double l_O[3], void *ctx);

/* full_run with a row callback that can stop the run (e.g. when the output
 * cannot be written): returns 4 when row stopped it, err untouched. */
int full_run_stoppable(const scenario_t *sc, double rtol, full_row_stop_fn row, void *ctx,
                       char *err, size_t errlen);

/* Number of rows full_run gives for sc (0 if the grid is invalid). */
long full_run_rows(const scenario_t *sc);

/*
 * Epsilon estimates at time t (both dimensionless, must be << 1 for the
 * averaged theory), with |L| and I_max taken from the scenario at t_start:
 *   eps_torque = (|a0| + |a1|) (r0/R)^2 / (|L|^2 / I_max)
 *              = largest torque-induced turning rate of L over the slowest spin rate |L|/I_max;
 *   eps_orbit  = (dnu/dt) / (|L| / I_max), the orbital angular rate over the slowest spin rate.
 */
double full_eps_torque(const scenario_t *sc, double t);
double full_eps_orbit(const scenario_t *sc, double t);

#endif /* LVEC_FULL_RUN_H */
