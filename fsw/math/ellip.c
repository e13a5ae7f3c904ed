/*
 * math/ellip.c - complete elliptic integrals by the arithmetic-geometric mean.
 *
 * Method (Gauss; Abramowitz & Stegun 17.6): a_0 = 1, b_0 = sqrt(m1), c_0^2 = m,
 *   a_{n+1} = (a_n + b_n)/2,  b_{n+1} = sqrt(a_n b_n),  c_{n+1} = c_n^2 / (4 a_{n+1}),
 *   K = pi / (2 a_N),   K - E = K sum_{n>=0} 2^(n-1) c_n^2.
 * c_{n+1} is formed as c_n^2/(4 a_{n+1}), never as (a_n - b_n)/2, so there is no
 * cancellation. We carry t_n = c_n^2 / m instead of c_n^2:
 *   t_0 = 1,  t_{n+1} = t_n^2 m / (16 a_{n+1}^2),  s = (K - E)/(m K) = sum 2^(n-1) t_n,
 * a sum of positive terms, so s is accurate for every m, including m -> 0
 * (s -> 1/2 + m/16 + ..., no 0/0) and m -> 1 (s -> 1 - 1/K).
 * The complement m1 is an input: near m = 1 it is known far better than 1 - m.
 *
 * Iteration count: fixed, LVEC_AGM_ITER (lvec_config.h), no convergence test.
 * The slowest case is the smallest m1: b_0/a_0 = sqrt(m1), and while the ratio
 * r_n = b_n/a_n is small, r_{n+1} = 2 sqrt(r_n)/(1 + r_n) ~ 2 sqrt(r_n): -ln r
 * roughly halves each step, after which the AGM converges quadratically.
 * Measured (tools/agm_iter.c, m1 on a log sweep from 1 down to the smallest
 * normal, every value of the last step equal to the fully converged one):
 *   binary32: 8 steps suffice (382 values of m1), LVEC_AGM_ITER = 9.
 *   binary64: 12 steps suffice (3070 values of m1), LVEC_AGM_ITER = 13.
 * (bit-identical to 40 steps; 7 resp. 11 steps leave 93 resp. 808 values off.)
 * Extra steps are harmless: once converged, a and b are fixed to within an ulp
 * and t_n underflows to 0.
 *
 * Error, relative, measured by test/test_ellip.c against the tabulated K, E
 * (test/vectors, 0 <= m <= 1 - 1e-12, m1 given) and against the asymptotic
 * forms for 1 - m = 2^-30 .. smallest normal:
 *   binary64: K <= 2.4e-16 (table), 5.2e-16 (asymptote); s <= 4.6e-16;
 *             E <= 2.0e-16 for m <= 0.9, 2.7e-15 at m = 1 - 1e-12.
 *   binary32: K <= 1.0e-7 (table), 1.8e-7 (asymptote); s <= 2.4e-7;
 *             E <= 1.3e-7 for m <= 0.9, 2.0e-6 at m = 1 - 1e-12.
 * E = K (1 - m s) loses ~log2(K) bits as m -> 1 (1 - m s ~ 1/K); the absolute
 * error of E/K, which is what the polhode averages use, stays ~1 ulp.
 * See docs/polhode.md.
 */

static void lvec_ellip_agm(lvec_real m, lvec_real m1, lvec_real *agm, lvec_real *s)
{
    if (m1 <= LVEC_R(0.0)) {
        /* k^2 = 1: K is infinite, pi/(2K) = 0, (K - E)/(m K) = 1. */
        *agm = LVEC_R(0.0);
        *s = LVEC_R(1.0);
        return;
    }
    lvec_real a = LVEC_R(1.0);
    lvec_real b = lvec_sqrt(m1);
    lvec_real t = LVEC_R(1.0);   /* t_n = c_n^2 / m */
    lvec_real w = LVEC_R(0.5);   /* 2^(n-1) */
    lvec_real sum = LVEC_R(0.5); /* 2^(-1) t_0 */
    /* Bound: LVEC_AGM_ITER steps, fixed (see header). */
    for (int n = 0; n < LVEC_AGM_ITER; n++) {
        lvec_real an = LVEC_R(0.5) * (a + b);
        b = lvec_sqrt(a * b);
        a = an;
        /* t_{n+1} = t_n c_n^2 / (16 a_{n+1}^2), c_n^2 = m t_n */
        lvec_real q = t / (LVEC_R(4.0) * a);
        t = q * q * m;
        w *= LVEC_R(2.0);
        sum += w * t;
    }
    *agm = a;
    *s = sum;
}
