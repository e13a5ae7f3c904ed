/*
 * scenario.h - a scenario file of lvec-sim, parsed (host side, double).
 * File format: "key = value" lines, '#' starts a comment, SI units.
 *   inertia = Ix Iy Iz    [kg m^2]   principal moments about body x, y, z
 *   inertia_tensor = Jxx Jyy Jzz Jxy Jxz Jyz  [kg m^2]  instead of inertia: the
 *                         symmetric J with L_B = J omega_B (an off-diagonal entry is
 *                         minus the product of inertia); full model only for now
 *   k_B     = x y z       [-]        torque axis in the body frame, unit within 1e-6
 *                                    (then normalised); default 0 0 1 (body z)
 *   omega   = wx wy wz    [rad/s]    body rate at t_start
 *   q_BO    = w x y z     [-]        body -> OXYZ, scalar first (normalised, whatever
 *                                    its norm; q_norm keeps the norm as written)
 *   a0, a1                [N m]      SRP torque coefficients at r0
 *   r0                    [m]        reference distance
 *   mu                    [m^3/s^2]
 *   p                     [m]        semi-latus rectum
 *   e                     [-]
 *   t_peri                [s]        time of perihelion passage
 *   t_start, t_end, dt    [s]        output grid t_start + k dt, up to t_end
 */
#ifndef LVEC_SCENARIO_H
#define LVEC_SCENARIO_H

#include <stddef.h>

typedef struct {
    double inertia_B[3]; /* [kg m^2] */
    double omega_B[3];   /* [rad/s] at t_start */
    double q_BO[4];      /* [-] unit, scalar first */
    double a0, a1;       /* [N m] */
    double r0;           /* [m] */
    double mu;           /* [m^3/s^2] */
    double p;            /* [m] */
    double e;            /* [-] */
    double t_peri;       /* [s] */
    double t_start;      /* [s] */
    double t_end;        /* [s] */
    double dt;           /* [s] */
    double q_norm;       /* [-] |q_BO| as written in the file (scenario_load normalises q_BO); 0 otherwise */
    /* General bodies (added after the fields above, which keep their meaning).
     * All zero = the defaults, so a scenario_t built field by field stays valid. */
    double J_B[6];       /* [kg m^2] Jxx Jyy Jzz Jxy Jxz Jyz of L_B = J omega_B; all zero: diag(inertia_B).
                          * scenario_load fills it always, and inertia_B with its diagonal */
    double k_B[3];       /* [-] unit torque axis in the body frame; all zero: body z */
} scenario_t;

/* Parse a file. Returns 0 on success; otherwise 2 and a one-line message
 * "KEY: reason" (no newline) in err. Besides the physical checks, every value
 * must lie in the flight module's domain (module_domain.h, docs/interface.md),
 * for every model. Lines may be of any length; a UTF-8 byte-order mark at the
 * start is skipped. */
int scenario_load(const char *path, scenario_t *sc, char *err, size_t errlen);

/* The precision of the flight module the scenario is for. */
#define SCENARIO_DOUBLE 0
#define SCENARIO_FLOAT 1 /* also: every value the module receives must be finite in float */

/* scenario_load for a given SCENARIO_DOUBLE or SCENARIO_FLOAT module. */
int scenario_load_prec(const char *path, int prec, scenario_t *sc, char *err, size_t errlen);

/* The inertia tensor J [kg m^2] (L_B = J omega_B): J_B, or diag(inertia_B) if J_B is all zero. */
void scenario_J(const scenario_t *sc, double J[3][3]);

/* The unit torque axis in the body frame: k_B / |k_B|, or body z if k_B is all zero. */
void scenario_k(const scenario_t *sc, double k[3]);

/* L_B = J omega_B [kg m^2/s] at t_start. */
void scenario_L_B(const scenario_t *sc, double L_B[3]);

/* Principal moments (eigenvalues of J) [kg m^2], ascending (Jacobi rotations). */
void scenario_principal(const scenario_t *sc, double I[3]);
/* The same without the sort, with the principal axes: V[r][i] is body component r of the
 * axis of I[i] (V^T J V = diag(I)). */
void scenario_principal_axes(const scenario_t *sc, double I[3], double V[3][3]);

/* 1 if the body is the one the averaged model takes: J diagonal and k = body z. */
int scenario_principal_z(const scenario_t *sc);

/* Number of output rows of the grid. */
long scenario_rows(const scenario_t *sc);

#endif
