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

/*
 * The illumination window of a row (lvec-sim --model full --illum): FULL_ILLUM_CYCLES
 * tumbling cycles centred on the row's time, the cycle being the period of l_B on its
 * polhode, 4 K(m) / beta, of the torque-free motion with the row's L_B (one turn about L,
 * 2 pi / |omega|, where l is fixed in the body), sampled at least FULL_ILLUM_SAMPLES times
 * per turn at the fastest rate |L|/I_min (2 n + 1 equally spaced samples, n per half),
 * each half integrated from the row's state (the first half backwards in time).
 * At most FULL_ILLUM_MAX samples per window (a body at the separatrix has none).
 */
#define FULL_ILLUM_CYCLES 20   /* [-] (an integer literal: lvec-sim --help prints it) */
#define FULL_ILLUM_SAMPLES 128 /* [-] per turn at |L|/I_min */
#define FULL_ILLUM_MAX 1e8     /* [-] samples */

/* One row of full_run_ex. */
typedef struct {
    double t;            /* [s] */
    double nu;           /* [rad] continuous */
    double l_O[3];       /* [-] unit L in OXYZ */
    double q_BO[4];      /* [-] attitude, body -> OXYZ, scalar first (the integrated, renormalised q) */
    double omega_B[3];   /* [rad/s] J^-1 L_B */
    /* with illum, over the row's window (NaN without): cos eps = k_O . e_r, k_O = q k_B q*,
     * e_r = (sin nu, 0, cos nu) at each sample: the trapezoid mean, the least and the largest
     * sample (refined by the parabola through it and its neighbours) */
    double cos_eps_mean, cos_eps_min, cos_eps_max; /* [-] */
    double illum_window; /* [s] the window's length; NaN without illum */
} full_row_t;

/* A row of full_run_ex; a non-zero return stops the run. */
typedef int (*full_row_ex_fn)(const full_row_t *row, void *ctx);

/* full_run_stoppable with the attitude, and with illum != 0 the illumination window of
 * every row; returns as full_run_stoppable, and 3 (err set) when a window fails (the body
 * at the separatrix, or its integration). The windows' steps count in the step bound. */
int full_run_ex(const scenario_t *sc, double rtol, int illum, full_row_ex_fn row, void *ctx,
                char *err, size_t errlen);

/* full_run_span for full_run_ex (illum: with the windows' steps in the bound). */
int full_run_span_ex(scenario_t *sc, double window, int illum, char *err, size_t len);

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
