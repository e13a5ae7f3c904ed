/*
 * lvec_kepler.c - true anomaly from mean anomaly: E - e sin E = M, then nu.
 *
 * Method
 *   By symmetry solve for m = |M| in [0, pi] (E in [0, pi]) and restore the
 *   sign at the end. All work is on the half angle x = E/2 in [0, pi/2] with
 *   s = sin x, c = cos x:
 *     sin E = 2 s c,   1 - e cos E = (1 - e) + 2 e s^2   (no cancellation).
 *   Starter (no trigonometry):
 *     E0 = min(m/(1 - e), y, m + e, pi), y ~ (6 m / max(e, 0.1))^(1/3),
 *   the linear (small m), cubic (e near 1: E - e sin E ~ (1-e) E + e E^3/6)
 *   and bounded (E - M = e sin E <= e) limits. y: one Halley step for the
 *   cube root from w^(1/4) (two square roots); w is clamped to [1e-30, 40],
 *   where the cube root branch can be the minimum.
 *   Iteration (fixed count LVEC_KEPLER_ITER, no convergence test): with
 *   f = E - e sin E - M, f1 = 1 - e cos E, u = f/f1, a2 = e sin E / f1,
 *   a3 = e cos E / f1, the quartic (Danby-order) correction from the series
 *   reversion of the cubic Taylor model of f, with one division:
 *     dE = -u - (a2/2) u^2 + (a3/6 - a2^2/2) u^3.
 *   Each iteration evaluates sincos(x) once; the last correction is applied
 *   to (s, c) by a small-angle rotation (h = dE/2: sin h ~ h (1 - h^2/6),
 *   cos h ~ 1 - h^2/2 + h^4/24), so there is no extra sincos.
 *   True anomaly: X = sqrt(1-e) c, Y = sqrt(1+e) s (tan(nu/2) = Y/X),
 *     cos nu = (X^2 - Y^2)/(X^2 + Y^2), sin nu = 2 X Y/(X^2 + Y^2),
 *     nu = 2 atan2(Y, X). X^2 + Y^2 >= 1 - e > 0: no division by zero.
 *
 * Accuracy (measured by test/test_kepler.c, dense sweep e in [0, 0.99],
 * M in [-pi, pi), residual and nu in long double): see docs/math.md and
 * LVEC_KEPLER_ITER in lvec_config.h.
 */
#include "lvec_kepler.h"

#include "lvec_math.h"

lvec_real lvec_kepler_nu(lvec_real M, lvec_real e, lvec_real sq1pe, lvec_real sq1me,
                         lvec_real *cos_nu, lvec_real *sin_nu)
{
    const lvec_real m = lvec_abs(M);
    const lvec_real ome = LVEC_R(1.0) - e;

    /* ---- starter ---- */
    lvec_real w = LVEC_R(6.0) * m / ((e > LVEC_R(0.1)) ? e : LVEC_R(0.1));
    w = (w > LVEC_R(40.0)) ? LVEC_R(40.0) : w;
    w = (w > LVEC_R(1e-30)) ? w : LVEC_R(1e-30);
    lvec_real y = lvec_sqrt(lvec_sqrt(w));
    const lvec_real y3 = y * y * y;
    y = y * (y3 + LVEC_R(2.0) * w) / (LVEC_R(2.0) * y3 + w);
    lvec_real E0 = m / ome;
    E0 = (y < E0) ? y : E0;
    E0 = (m + e < E0) ? m + e : E0;
    E0 = (LVEC_PI < E0) ? LVEC_PI : E0;

    /* ---- fixed number of quartic corrections on the half angle ---- */
    lvec_real x = LVEC_R(0.5) * E0;
    lvec_real s = LVEC_R(0.0), c = LVEC_R(1.0), h = LVEC_R(0.0);
    for (int i = 0; i < LVEC_KEPLER_ITER; i++) { /* bound: LVEC_KEPLER_ITER */
        x += h;
        lvec_sincos(x, &s, &c);
        const lvec_real es2 = LVEC_R(2.0) * e * s;
        const lvec_real esinE = es2 * c;            /* e sin E */
        const lvec_real es2s = es2 * s;             /* 2 e s^2 = e (1 - cos E) */
        const lvec_real f = (LVEC_R(2.0) * x - m) - esinE;
        const lvec_real inv = LVEC_R(1.0) / (ome + es2s);
        const lvec_real u = f * inv;
        const lvec_real a2 = esinE * inv;
        const lvec_real a3 = (e - es2s) * inv;        /* e cos E / f1 */
        const lvec_real dE = -u * (LVEC_R(1.0) + u * (LVEC_R(0.5) * a2 -
                                   u * (a3 * LVEC_R(0.16666666666666667) - LVEC_R(0.5) * a2 * a2)));
        h = LVEC_R(0.5) * dE;
    }

    /* ---- last correction by rotation of (s, c) through h ---- */
    const lvec_real h2 = h * h;
    const lvec_real sh = h * (LVEC_R(1.0) - h2 * LVEC_R(0.16666666666666667));
    const lvec_real ch = LVEC_R(1.0) - LVEC_R(0.5) * h2 * (LVEC_R(1.0) - h2 * LVEC_R(0.083333333333333333));
    lvec_real s1 = s * ch + c * sh;
    lvec_real c1 = c * ch - s * sh;
    s1 = (s1 > LVEC_R(0.0)) ? s1 : LVEC_R(0.0); /* x in [0, pi/2] */
    c1 = (c1 > LVEC_R(0.0)) ? c1 : LVEC_R(0.0);

    /* ---- true anomaly from the half-angle components ---- */
    const lvec_real X = sq1me * c1;
    const lvec_real Y = sq1pe * s1;
    const lvec_real X2 = X * X, Y2 = Y * Y;
    const lvec_real invD = LVEC_R(1.0) / (X2 + Y2);
    const lvec_real snu = LVEC_R(2.0) * X * Y * invD;
    *cos_nu = (X2 - Y2) * invD;
    lvec_real nu = LVEC_R(2.0) * lvec_atan2(Y, X);
    if (M < LVEC_R(0.0)) {
        nu = -nu;
        *sin_nu = -snu;
    } else {
        *sin_nu = snu;
    }
    return nu;
}
