/*
 * lvec_polhode.h - averages of body z over the torque-free motion (Euler-Poinsot).
 * Internal. Implements THEORY.md "The averages F and G for any ordering".
 */
#ifndef LVEC_POLHODE_H
#define LVEC_POLHODE_H

#include "lvec.h"

#define lvec_polhode LVEC_SYM(lvec_polhode)
#define lvec_polhode_avg LVEC_SYM(lvec_polhode_avg)

typedef struct {
    lvec_real F;     /* [-] <l.k>, signed by cos_lz */
    lvec_real G;     /* [-] (3 <(l.k)^2> - 1) / 2 */
    lvec_real k2;    /* [-] elliptic parameter m = k^2 */
    lvec_real m1;    /* [-] 1 - k^2, formed without cancellation */
    lvec_real sep;   /* [-] (D - I2) / (Imax - Imin); 0 for a sphere */
    lvec_real t_nut; /* [s] period of l.k in the body frame; 0 if l is fixed in the body */
    uint32_t regime; /* lvec_regime */
    uint32_t flags;  /* LVEC_FLAG_* (NEAR_SEPARATRIX set against sep_tol) */
} lvec_polhode;

/**
 * inertia_B: principal moments about body x, y, z (any order, already
 * validated > 0, finite, triangle inequality). L [kg m^2/s] > 0, T [J] > 0,
 * D = L^2/(2T) within [Imin, Imax] up to a few ulp (clamped).
 * cos_lz: l.k at the epoch, in [-1, 1]; its sign sets the sign of F, and its
 * value is used when l is fixed in the body along a direction that is
 * principal only because two moments are equal.
 * Returns LVEC_OK, LVEC_E_ENERGY (D outside the range beyond rounding, or
 * not finite), LVEC_E_RANGE (a result would not be finite: only for moments
 * beyond ~sqrt(LVEC_REAL_MAX)), or LVEC_E_AMBIGUOUS (never in the current
 * design; reserved). out is written only on LVEC_OK.
 * Sphere: F = G = 0 by convention (lvec.h). Limits and flags: lvec_polhode.c.
 */
lvec_status lvec_polhode_avg(const lvec_real inertia_B[3], lvec_real L, lvec_real T,
                             lvec_real cos_lz, lvec_real sep_tol, lvec_polhode *out);

#endif /* LVEC_POLHODE_H */
