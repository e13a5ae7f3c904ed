/*
 * lvec_a1.h - closed-form motion of l under the a0 + a1 cos(eps) torque.
 * Internal; independent of lvec_state (the caller keeps an lvec_a1 beside it).
 *
 * In the frame turning with the Sun line, basis (tau, n, e_r) with
 * tau = de_r/dnu, n = Y, tau x n = e_r, write l = (x, y, z). The averaged
 * motion dl/dnu = Omega x l, Omega = (0, -1, k0 + k1 z), is
 *     x' = -z - (k0 + k1 z) y,   y' = (k0 + k1 z) x,   z' = x     (' = d/dnu)
 * with the integrals |l| = 1 and H = y - k0 z - (k1/2) z^2, so that
 * z'^2 = P(z) = 1 - z^2 - (H + k0 z + k1 z^2 / 2)^2. z librates between the two
 * roots of P around its anchor value; docs/a1.md gives the solution.
 * k1 = 0 is the rigid rotation about (0, -1, k0) and is covered continuously.
 */
#ifndef LVEC_A1_H
#define LVEC_A1_H

#include "lvec_config.h"
#include "lvec_status.h"
#include "lvec_jacobi.h"

/* Bisection steps per root of P and of its derivatives (fixed): enough to
 * halve a bracket of width 2 down to below half an ulp of 1. */
#if LVEC_DOUBLE
#define LVEC_A1_BISECT 56
#else
#define LVEC_A1_BISECT 27
#endif

/** Largest accepted |k0|, |k1| (beyond it: LVEC_E_RANGE). */
#define LVEC_A1_KMAX LVEC_R(1.0e3)
/** Accepted | |c0| - 1 | of the anchor vector (it is then normalised). */
#define LVEC_A1_UNIT_TOL LVEC_R(1.0e-3)
/** Largest accepted |dnu_frac| [rad] in lvec_a1_eval. Full accuracy needs only
 *  |dnu_frac| <= 2 pi; dN carries whole orbits exactly. */
#define LVEC_A1_DNU_MAX LVEC_R(1.0e4)

/** Native m1 below which LVEC_A1_F_NEAR_SEP is set (K > 3.7: the motion's
 *  sensitivity to the anchor grows like 1/m1; exactly on a separatrix the
 *  anchor's rounding alone leaves m1 ~ 1e-3 in binary64). */
#define LVEC_A1_SEP_M1 LVEC_R(1.0e-2)

/* Flag bits of lvec_a1.flags */
#define LVEC_A1_F_ROOTS4 0x01u   /**< P has four real roots (else two, or degree 2) */
#define LVEC_A1_F_DEG2 0x02u     /**< k1 == 0: P is quadratic, rigid rotation */
#define LVEC_A1_F_FIXED 0x04u    /**< relative equilibrium: l is constant */
#define LVEC_A1_F_NEAR_SEP 0x08u /**< native m1 < LVEC_A1_SEP_M1: near a separatrix */
#define LVEC_A1_F_M1_CLAMP 0x10u /**< m1 underflowed (on the separatrix): clamped */

#define LVEC_A1_MAGIC 0xa1e111f0u

#define lvec_a1 LVEC_SYM(lvec_a1)
#define lvec_a1_setup LVEC_SYM(lvec_a1_setup)
#define lvec_a1_eval LVEC_SYM(lvec_a1_eval)

/** Solution for one anchor; filled by lvec_a1_setup, read-only afterwards. */
typedef struct {
    uint32_t magic;        /* LVEC_A1_MAGIC ^ LVEC_PRECISION_ID when set up */
    uint32_t flags;        /* LVEC_A1_F_* */
    lvec_real k0;          /* [-] kappa0 */
    lvec_real k1;          /* [-] kappa1 */
    lvec_real H;           /* [-] y - k0 z - (k1/2) z^2 at the anchor */
    lvec_real l0[3];       /* [-] anchor l in (tau, n, e_r), normalised */
    lvec_real w0;          /* [-] k0 + k1 z0 */
    lvec_real za;          /* [-] z_lo - z0 <= 0 */
    lvec_real zb;          /* [-] z_hi - z0 >= 0 */
    lvec_real A;           /* [-] sqrt(Q(z_lo)), Q = P / ((z - z_lo)(z_hi - z)) */
    lvec_real B;           /* [-] sqrt(Q(z_hi)) */
    lvec_real m;           /* [-] parameter of the Jacobi functions used (native, >= 0) */
    lvec_real m1;          /* [-] 1 - m, without cancellation */
    lvec_real mc;          /* [-] 1 (two real roots) or m1 (four real roots) */
    lvec_real xscale;      /* [-] 2 A B (zb - za) rho, rho = dU/dnu */
    lvec_real period_nu;   /* [rad] period of l(nu); 0 for a relative equilibrium */
    lvec_real t0;          /* [turn] phase at the anchor, in [-1/2, 1/2] */
    lvec_real turn_per_nu; /* [turn/rad] 1 / period_nu */
    uint64_t frac_orbit;   /* [2^-64 turn] fractional part of the phase gained per orbit */
    lvec_jacobi_prep jp;   /* Landen moduli of m */
} lvec_a1;

/**
 * Set up the solution through c0 = l at the anchor, in (tau, n, e_r).
 * Returns LVEC_OK; LVEC_E_NULL; LVEC_E_NONFINITE (k0, k1 or c0 not finite);
 * LVEC_E_RANGE (|k0| or |k1| > LVEC_A1_KMAX, | |c0| - 1 | > LVEC_A1_UNIT_TOL,
 * or an internal quantity not representable). On error *sol is untouched.
 * Fixed cost: 10 root brackets of LVEC_A1_BISECT steps, LVEC_JACOBI_ITER
 * Landen steps.
 */
lvec_status lvec_a1_setup(lvec_real k0, lvec_real k1, const lvec_real c0[3], lvec_a1 *sol);

/**
 * l in (tau, n, e_r) after Delta nu = 2 pi dN + dnu_frac from the anchor.
 * Fixed cost, any dN. Returns LVEC_OK; LVEC_E_NULL; LVEC_E_STATE (sol not set
 * up); LVEC_E_NONFINITE (dnu_frac); LVEC_E_RANGE (|dnu_frac| > LVEC_A1_DNU_MAX).
 * On error c is untouched. c is unit to rounding.
 */
lvec_status lvec_a1_eval(const lvec_a1 *sol, int32_t dN, lvec_real dnu_frac, lvec_real c[3]);

#endif /* LVEC_A1_H */
