/*
 * scenario.h - a scenario file of lvec-sim, parsed (host side, double).
 * File format: "key = value" lines, '#' starts a comment, SI units.
 *   inertia = Ix Iy Iz    [kg m^2]   principal moments about body x, y, z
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

/* Number of output rows of the grid. */
long scenario_rows(const scenario_t *sc);

#endif
