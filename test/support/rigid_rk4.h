/*
 * rigid_rk4.h - test-side brute force for torque-free rigid-body motion.
 * Integrates Euler's equations dL_B/dt = L_B x omega, omega = L_B / I, in
 * double with classical RK4 at a fixed step, and averages l.k and (l.k)^2
 * (k = body z) over whole periods of the motion. Independent of fsw/.
 */
#ifndef RIGID_RK4_H
#define RIGID_RK4_H

typedef struct {
    double avg_lz;   /* [-] <L_z/|L|> over whole periods */
    double avg_lz2;  /* [-] <(L_z/|L|)^2> over whole periods */
    double period;   /* [s] mean period of the body-frame motion of L (4K/beta) */
    int periods;     /* whole periods averaged */
} rigid_avg;

/**
 * inertia_B: principal moments about x, y, z; L0_B: initial body angular
 * momentum; h [s]: step; n_periods: periods to average. The period is taken
 * between upward zero crossings (linearly interpolated) of the L component
 * along the axis of intermediate moment, which every non-degenerate motion
 * crosses once per 4K/beta. Returns 0 on success, -1 if fewer than n_periods
 * were found within max_steps.
 */
int rigid_rk4_average(const double inertia_B[3], const double L0_B[3], double h, int n_periods,
                      long max_steps, rigid_avg *out);

#endif /* RIGID_RK4_H */
