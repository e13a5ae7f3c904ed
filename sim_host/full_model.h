/*
 * full_model.h - the full (unaveraged) rigid-body + SRP-torque model of
 * docs/theory.md, host side, double. Independent of fsw/.
 *
 * State y[FULL_N] (time t in s is the independent variable):
 *   y[0..2] = L_B / l_scale   body angular momentum, scaled      [-]
 *   y[3..6] = q_BO            body -> OXYZ, scalar first        [-]
 *   y[7]    = nu              true anomaly, continuous (unwrapped) [rad]
 * Equations:
 *   dL_B/dt = L_B x omega_B + M_B,  omega_B = J^-1 L_B  (J the inertia tensor;
 *             component-wise L_B / I when J is diagonal, as before)
 *   dq/dt   = 0.5 q (x) (0, omega_B)          (renormalised after each step)
 *   dnu/dt  = sqrt(mu p) / R^2,  R = p / (1 + e cos nu)
 *   M = (a0 + a1 cos eps) (r0/R)^2 e_r x k,  k = k_B (default body z),
 *   cos eps = e_r . k, e_r = (sin nu, 0, cos nu) in OXYZ, rotated into the body frame.
 * The true anomaly at t_start comes from a Kepler solve in long double
 * (full_kepler_nu); after that nu is integrated with the rest of the state.
 */
#ifndef LVEC_FULL_MODEL_H
#define LVEC_FULL_MODEL_H

#include "scenario.h"

#define FULL_N 8

typedef struct {
    double inertia_B[3]; /* [kg m^2] the diagonal of J (the principal moments when diag) */
    double J[3][3];      /* [kg m^2] inertia tensor, L_B = J omega_B (scenario_J) */
    double Jinv[3][3];   /* [1/(kg m^2)] its inverse */
    int diag;            /* J diagonal: omega_B = L_B / inertia_B, component-wise */
    double k_B[3];       /* [-] unit torque axis in the body frame (scenario_k) */
    double a0, a1;       /* [N m] at r0 */
    double r0;           /* [m] */
    double mu;           /* [m^3/s^2] */
    double p;            /* [m] */
    double e;            /* [-] 0 <= e < 1 */
    double l_scale;      /* [kg m^2/s] L_B = l_scale * y[0..2] */
    double sqrt_mu_p;    /* [m^2/s] sqrt(mu p), set by full_model_init */
} full_model_t;

/* Copy the body, torque and orbit parameters of sc into m; l_scale > 0. */
void full_model_init(full_model_t *m, const scenario_t *sc, double l_scale);

/* Right-hand side, dop853_rhs-compatible; ctx is a const full_model_t *. */
void full_model_rhs(double t, const double *y, double *dy, void *ctx);

/* Renormalise q_BO in y (dop853_proj-compatible; ctx unused). */
void full_model_project(double t, double *y, void *ctx);

/* Build y from the body rate omega_B [rad/s], q_BO and nu [rad]. */
void full_model_state(const full_model_t *m, const double omega_B[3], const double q_BO[4],
                      double nu, double y[FULL_N]);

/* L in OXYZ [kg m^2/s] from the state. */
void full_model_L_O(const full_model_t *m, const double *y, double L_O[3]);

/* The body rate omega_B = J^-1 L_B [rad/s] of the state. */
void full_model_omega_B(const full_model_t *m, const double *y, double omega_B[3]);

/* Rotational kinetic energy T = L_B . omega_B / 2 [J]. */
double full_model_energy(const full_model_t *m, const double *y);

/* SRP torque in the body frame [N m] for the state y. */
void full_model_torque_B(const full_model_t *m, const double *y, double M_B[3]);

/* v_O = q v_B q* (q unit, scalar first). */
void full_quat_rotate(const double q[4], const double v_B[3], double v_O[3]);

/*
 * Continuous true anomaly [rad] at dt_peri = t - t_peri [s] on the ellipse
 * (mu, p, e), 0 <= e < 1: Kepler's equation solved by safeguarded Newton in
 * long double, nu = 2 pi (revolutions since perihelion) + nu in (-pi, pi].
 */
double full_kepler_nu(double mu, double p, double e, double dt_peri);

#endif /* LVEC_FULL_MODEL_H */
