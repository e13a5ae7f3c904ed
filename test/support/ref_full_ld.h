/*
 * ref_full_ld.h - test-side, independent reference for the full (unaveraged)
 * rigid-body + SRP motion, in long double, written separately from
 * sim_host/full_model.c and formulated differently:
 *   - state in OXYZ: L_O and the attitude matrix A (body -> OXYZ, its columns
 *     are the body axes), not L_B and a quaternion;
 *   - omega_O = A diag(1/I) A^T L_O, dA/dt = [omega_O]x A,
 *     dL_O/dt = (a0 + a1 cos eps) (r0/R)^2 e_r x k_O, k_O = third column of A;
 *   - the true anomaly from Kepler's equation at every stage time (no
 *     integrated nu), via ref_kepler_E (ref_avg.h);
 *   - classical RK4 at a fixed step (no error control).
 * Truncation error ~ h^4: halving h divides it by ~16, which the caller can
 * use to bound the reference's own error (ref(h) - ref(2h) ~ 15 err(h)).
 */
#ifndef LVEC_REF_FULL_LD_H
#define LVEC_REF_FULL_LD_H

#include "scenario.h"

/* Called at every grid time t_start + k dt (k = 0 .. rows-1) with unit L in OXYZ. */
typedef void (*ref_full_row_fn)(long k, double t, const double l_O[3], void *ctx);

/*
 * Integrate sc from t_start over its grid (rows = scenario_rows(sc)) with
 * fixed RK4 steps of at most h [s] (each grid interval is split into
 * ceil(dt/h) equal steps). Returns the number of RK4 steps taken, or -1 on
 * bad input.
 */
long ref_full_ld_run(const scenario_t *sc, double h, ref_full_row_fn row, void *ctx);

#endif
