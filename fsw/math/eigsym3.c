/*
 * math/eigsym3.c - eigenvalues and eigenvectors of a real symmetric 3x3
 * matrix (the inertia tensor), by cyclic Jacobi rotations.
 *
 * Method. Each sweep zeroes the pairs (0,1), (0,2), (1,2) in turn by a plane
 * rotation. For the pair (p, q) with a_pq != 0:
 *     theta = (a_qq - a_pp) / (2 a_pq),
 *     t = sign(theta) / (|theta| + sqrt(theta^2 + 1))   (the smaller root of
 *         t^2 + 2 t theta - 1 = 0: the rotation by less than pi/4),
 *     c = 1 / sqrt(t^2 + 1), s = t c, tau = s / (1 + c),
 *     a_pp -= t a_pq, a_qq += t a_pq, a_pq = 0, and for the third index r
 *     a_rp -= s (a_rq + tau a_rp), a_rq += s (a_rp - tau a_rq) (old values),
 * and the same update on the columns p, q of V (V starts as the identity).
 * For |theta| > 1/eps, theta^2 + 1 rounds to theta^2 and t = 1/(2 theta)
 * = a_pq / (a_qq - a_pp) is used directly, tested as
 * |a_qq - a_pp| eps > |2 a_pq| before any division: theta itself is never
 * formed there, so neither theta^2 nor theta overflows (a tiny or
 * subnormal a_pq beside distinct diagonal entries would make theta
 * overflow: the fuzzer's case). The off-diagonal sum of
 * squares falls quadratically once it is small; LVEC_EIG_SWEEPS
 * (lvec_config.h: 4 float, 5 double) fixed sweeps bring it to the rounding
 * floor over the inertia domain (measured in test/test_eigsym3.c: the
 * residual |V^T A V - diag(w)| / |A| and |V^T V - 1| after the sweeps).
 *
 * Result: w[i] the eigenvalues (unsorted), V[r][i] component r of the
 * eigenvector of w[i] (the columns are the eigenvectors, V orthonormal to
 * rounding, a proper or improper rotation). A diagonal input is returned
 * exactly: w = its diagonal, V = identity (no rotation is applied where
 * a_pq == 0).
 */

/* The rotation of one pair (p, q), r the third index. */
static void lvec_eig_rotate(lvec_real a[3][3], lvec_real v[3][3], int p, int q, int r)
{
    const lvec_real apq = a[p][q];
    const lvec_real diff = a[q][q] - a[p][p];
    lvec_real t, c, s, tau, arp, arq;
    int i;
    if (lvec_abs(diff) * LVEC_EPS > lvec_abs(LVEC_R(2.0) * apq)) {
        t = apq / diff; /* |theta| > 1/eps: t = 1/(2 theta) */
    } else {
        const lvec_real theta = diff / (LVEC_R(2.0) * apq); /* |theta| <= 1/eps */
        const lvec_real at = lvec_abs(theta);
        t = LVEC_R(1.0) / (at + lvec_sqrt(at * at + LVEC_R(1.0)));
        t = (theta < LVEC_R(0.0)) ? -t : t;
    }
    c = LVEC_R(1.0) / lvec_sqrt(t * t + LVEC_R(1.0));
    s = t * c;
    tau = s / (LVEC_R(1.0) + c);
    a[p][p] -= t * apq;
    a[q][q] += t * apq;
    a[p][q] = LVEC_R(0.0);
    a[q][p] = LVEC_R(0.0);
    arp = a[r][p];
    arq = a[r][q];
    a[r][p] = arp - s * (arq + tau * arp);
    a[r][q] = arq + s * (arp - tau * arq);
    a[p][r] = a[r][p];
    a[q][r] = a[r][q];
    for (i = 0; i < 3; i++) { /* bound: 3 */
        const lvec_real vip = v[i][p], viq = v[i][q];
        v[i][p] = vip - s * (viq + tau * vip);
        v[i][q] = viq + s * (vip - tau * viq);
    }
}

/* Eigen-decomposition of the symmetric a (finite entries; overwritten). */
static void lvec_eigsym3(lvec_real a[3][3], lvec_real w[3], lvec_real v[3][3])
{
    static const int pp[3] = {0, 0, 1}, qq[3] = {1, 2, 2}, rr[3] = {2, 1, 0};
    int sweep, k, i, j;
    for (i = 0; i < 3; i++) {     /* bound: 3 */
        for (j = 0; j < 3; j++) { /* bound: 3 */
            v[i][j] = (i == j) ? LVEC_R(1.0) : LVEC_R(0.0);
        }
    }
    for (sweep = 0; sweep < LVEC_EIG_SWEEPS; sweep++) { /* bound: LVEC_EIG_SWEEPS */
        for (k = 0; k < 3; k++) {                       /* bound: 3 pairs */
            if (a[pp[k]][qq[k]] != LVEC_R(0.0)) {
                lvec_eig_rotate(a, v, pp[k], qq[k], rr[k]);
            }
        }
    }
    w[0] = a[0][0];
    w[1] = a[1][1];
    w[2] = a[2][2];
}
