/*
 * math/quat.c - unit quaternions, scalar first: q = (w, x, y, z) turns v_B
 * into v_O = q v_B q*. The product a (x) b applies b first. Used by init
 * (L_O from L_B) and by the attitude (model/attitude.c, model/att_frame.c).
 *
 * No normalisation hides in these helpers: a caller that builds a chain of
 * unnormalised factors normalises once at its end (lvec_quat_unit).
 */

/* v_O = q v_B q* for a unit q. */
static void lvec_quat_rotate(const lvec_real q[4], const lvec_real v_B[3], lvec_real v_O[3])
{
    const lvec_real w = q[0], x = q[1], y = q[2], z = q[3];
    v_O[0] = (LVEC_R(1.0) - LVEC_R(2.0) * (y * y + z * z)) * v_B[0] +
             LVEC_R(2.0) * (x * y - w * z) * v_B[1] + LVEC_R(2.0) * (x * z + w * y) * v_B[2];
    v_O[1] = LVEC_R(2.0) * (x * y + w * z) * v_B[0] +
             (LVEC_R(1.0) - LVEC_R(2.0) * (x * x + z * z)) * v_B[1] +
             LVEC_R(2.0) * (y * z - w * x) * v_B[2];
    v_O[2] = LVEC_R(2.0) * (x * z - w * y) * v_B[0] + LVEC_R(2.0) * (y * z + w * x) * v_B[1] +
             (LVEC_R(1.0) - LVEC_R(2.0) * (x * x + y * y)) * v_B[2];
}

#if LVEC_WITH_ATTITUDE
/* v_B = q* v_O q: the inverse rotation of a unit q. */
static void lvec_quat_unrotate(const lvec_real q[4], const lvec_real v_O[3], lvec_real v_B[3])
{
    const lvec_real qc[4] = {q[0], -q[1], -q[2], -q[3]};
    lvec_quat_rotate(qc, v_O, v_B);
}

/* r = a (x) b (r may be a or b). */
static void lvec_quat_mul(const lvec_real a[4], const lvec_real b[4], lvec_real r[4])
{
    const lvec_real r0 = a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3];
    const lvec_real r1 = a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2];
    const lvec_real r2 = a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1];
    const lvec_real r3 = a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0];
    r[0] = r0;
    r[1] = r1;
    r[2] = r2;
    r[3] = r3;
}

/* r = a (x) b* (r may be a or b). */
static void lvec_quat_mul_conj(const lvec_real a[4], const lvec_real b[4], lvec_real r[4])
{
    const lvec_real bc[4] = {b[0], -b[1], -b[2], -b[3]};
    lvec_quat_mul(a, bc, r);
}

/* q / |q| for a q whose norm is at least LVEC_REAL_MIN^(1/2) and finite
 * (every caller's chain of factors is bounded below: model/attitude.c). */
static void lvec_quat_unit(lvec_real q[4])
{
    const lvec_real inv =
        LVEC_R(1.0) / lvec_sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    q[0] *= inv;
    q[1] *= inv;
    q[2] *= inv;
    q[3] *= inv;
}

/* The least rotation taking unit u onto unit v, unnormalised: g = (1 + u . v,
 * u x v), |g|^2 = 2 (1 + u . v), zero only for v = -u (the caller rules it
 * out, or tests g[0] first). */
static void lvec_quat_arc(const lvec_real u[3], const lvec_real v[3], lvec_real g[4])
{
    g[0] = LVEC_R(1.0) + lvec_dot3(u, v);
    g[1] = u[1] * v[2] - u[2] * v[1];
    g[2] = u[2] * v[0] - u[0] * v[2];
    g[3] = u[0] * v[1] - u[1] * v[0];
}

/* The unit quaternion of a proper rotation matrix M (v' = M v), by
 * Shepperd's choice of the largest of the trace and the diagonal (no
 * cancellation in the square root, a divisor >= 1). */
static void lvec_quat_of_matrix(lvec_real M[3][3], lvec_real q[4])
{
    const lvec_real tr = M[0][0] + M[1][1] + M[2][2];
    lvec_real s;
    if (tr >= M[0][0] && tr >= M[1][1] && tr >= M[2][2]) {
        s = LVEC_R(2.0) * lvec_sqrt(LVEC_R(1.0) + tr);
        q[0] = LVEC_R(0.25) * s;
        q[1] = (M[2][1] - M[1][2]) / s;
        q[2] = (M[0][2] - M[2][0]) / s;
        q[3] = (M[1][0] - M[0][1]) / s;
    } else if (M[0][0] >= M[1][1] && M[0][0] >= M[2][2]) {
        s = LVEC_R(2.0) * lvec_sqrt(LVEC_R(1.0) + M[0][0] - M[1][1] - M[2][2]);
        q[0] = (M[2][1] - M[1][2]) / s;
        q[1] = LVEC_R(0.25) * s;
        q[2] = (M[0][1] + M[1][0]) / s;
        q[3] = (M[0][2] + M[2][0]) / s;
    } else if (M[1][1] >= M[2][2]) {
        s = LVEC_R(2.0) * lvec_sqrt(LVEC_R(1.0) + M[1][1] - M[0][0] - M[2][2]);
        q[0] = (M[0][2] - M[2][0]) / s;
        q[1] = (M[0][1] + M[1][0]) / s;
        q[2] = LVEC_R(0.25) * s;
        q[3] = (M[1][2] + M[2][1]) / s;
    } else {
        s = LVEC_R(2.0) * lvec_sqrt(LVEC_R(1.0) + M[2][2] - M[0][0] - M[1][1]);
        q[0] = (M[1][0] - M[0][1]) / s;
        q[1] = (M[0][2] + M[2][0]) / s;
        q[2] = (M[1][2] + M[2][1]) / s;
        q[3] = LVEC_R(0.25) * s;
    }
}

/* Half-angle phasor of the complex number (zr, zi) != 0 of modulus rz,
 * unnormalised: (h0, h1) = c e^(i arg/2) with c real, sqrt(2) rz <= |c| <=
 * 2 rz (no cancellation: the larger of rz + |zr| is formed). Either sign of
 * the half angle is right where it is used: it flips the sign of a whole
 * quaternion, not the rotation. */
static void lvec_half_phasor(lvec_real zr, lvec_real zi, lvec_real rz, lvec_real *h0, lvec_real *h1)
{
    if (zr >= LVEC_R(0.0)) {
        *h0 = rz + zr;
        *h1 = zi;
    } else {
        *h0 = zi;
        *h1 = rz - zr;
    }
}
#endif
