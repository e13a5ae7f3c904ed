/*
 * lvec_jacobi.h - Jacobi elliptic functions sn, cn, dn(u | m), 0 <= m <= 1,
 * by the descending Landen transformation (the AGM of 1 and sqrt(m1)).
 * Internal. The complement m1 = 1 - m is passed separately: near m = 1 the
 * caller knows it far better than 1 - m can be formed.
 *
 * Use: lvec_jacobi_init() once per parameter (the Landen moduli and the
 * quarter period K), then lvec_jacobi_theta() / lvec_jacobi_u() per point.
 * The natural argument of the kernel is theta = pi u / (2 K): u = K maps to
 * theta = pi/2, the period 4K of sn and cn to 2 pi. Evaluating at theta is
 * the argument reduction by the quarter period: it is exact, it costs one
 * multiplication, and a caller that tracks phase in turns (as lvec_a1 does)
 * never forms u at all.
 */
#ifndef LVEC_JACOBI_H
#define LVEC_JACOBI_H

#include "lvec_config.h"
#include "lvec_status.h"

/*
 * Number of Landen steps; fixed, never convergence-tested. After n steps the
 * parameter is m_n ~ (m_{n-1}/16)^2; the count is the smallest for which
 * m_n < eps/16 at the worst case m1 = LVEC_REAL_MIN (smaller m1 is clamped
 * to it): 8 steps in binary32 (m_8 = 1.1e-11), 12 in binary64
 * (m_12 = 3.3e-24). Measured in test/test_jacobi.c.
 */
#ifndef LVEC_JACOBI_ITER
#if LVEC_DOUBLE
#define LVEC_JACOBI_ITER 12
#else
#define LVEC_JACOBI_ITER 8
#endif
#endif

#define lvec_jacobi_prep LVEC_SYM(lvec_jacobi_prep)
#define lvec_jacobi_init LVEC_SYM(lvec_jacobi_init)
#define lvec_jacobi_theta LVEC_SYM(lvec_jacobi_theta)
#define lvec_jacobi_u LVEC_SYM(lvec_jacobi_u)
#define lvec_jacobi_theta_inv LVEC_SYM(lvec_jacobi_theta_inv)

/** Landen moduli of one parameter m; filled by lvec_jacobi_init. */
typedef struct {
    lvec_real kc[LVEC_JACOBI_ITER];  /* [-] k'_n, complementary modulus at step n */
    lvec_real k[LVEC_JACOBI_ITER];   /* [-] k_{n+1} = (1 - k'_n) / (1 + k'_n) */
    lvec_real k1m[LVEC_JACOBI_ITER]; /* [-] 1 - k_{n+1} = 2 k'_n / (1 + k'_n) */
    lvec_real K;                     /* [-] quarter period K(m) */
    lvec_real th_per_u;              /* [-] pi / (2 K) */
} lvec_jacobi_prep;

/**
 * Prepare parameter m with complement m1. Requires finite 0 <= m <= 1,
 * 0 <= m1 <= 1, |m + m1 - 1| <= 8 eps; else LVEC_E_RANGE (LVEC_E_NULL for a
 * NULL jp), jp untouched. m1 < LVEC_REAL_MIN (including 0, where K is
 * infinite) is replaced by LVEC_REAL_MIN, and *clamped (if not NULL) is set.
 */
lvec_status lvec_jacobi_init(lvec_real m, lvec_real m1, lvec_jacobi_prep *jp, bool *clamped);

/**
 * sn, cn, dn at u = 2 K theta / pi. theta is reduced by lvec_sincos: full
 * accuracy for |theta| <= pi, documented accuracy to LVEC_SINCOS_XMAX.
 */
void lvec_jacobi_theta(const lvec_jacobi_prep *jp, lvec_real theta, lvec_real *sn,
                       lvec_real *cn, lvec_real *dn);

/** sn, cn, dn at u (theta = u pi / (2K), then lvec_jacobi_theta). */
void lvec_jacobi_u(const lvec_jacobi_prep *jp, lvec_real u, lvec_real *sn, lvec_real *cn,
                   lvec_real *dn);

/**
 * Inverse: theta in [-pi, pi] such that (sn, cn)(2 K theta / pi) points along
 * (s, c) (the amplitude am(u) = atan2(s, c); (s, c) need not be unit, only
 * not both zero; (0, 0) gives 0). u = F(am | m) = 2 K theta / pi.
 */
lvec_real lvec_jacobi_theta_inv(const lvec_jacobi_prep *jp, lvec_real s, lvec_real c);

#endif /* LVEC_JACOBI_H */
