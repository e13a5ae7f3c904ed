/*
 * model/att_frame.c - the frame of the averaged L that the attitude rides
 * in, and the torque's first-order corrections of the fast phases
 * (docs/attitude.md, sections 4 and 5).
 *
 * Frame. The a0 closed form (model/rotation.c) is l(nu) = R(nu) l0 with
 * R(nu) = R_Y(nu) R_w(phi) R_Y(-nu0), phi = |Omega| (nu - nu0), w the axis
 * (0, -1, kappa0) / |Omega| in the turning frame. R turns about l at
 * kappa0 (e_r . l) per radian of nu; the frame that does not spin about L
 * (parallel transport: the one in which the body's mean precession rate is
 * its torque-free one) is R followed by a twist -kappa0 Z about l(t),
 *   Z = int_{nu0}^{nu} (e_r . l) dnu = cA_e (nu - nu0) + (cB_e sin phi + cC_e (1 - cos phi)) / |Omega|
 * with cA_e, cB_e, cC_e the e_r components of the rotation's constants
 * (the core's cA_nr[1], cB[2], cC[2]).
 *
 * First order. F depends on the actions through D, so the averaged
 * Hamiltonian's torque term a0 (r0/R)^2 F(D) (e_r . l) shifts the two fast
 * rates; in nu they are shifts proportional to Z again:
 *   dPhi = c_psi Z,  dx = c_x Z,  g = 2 tscale F'(D) (D/|L|)^2,
 *   c_psi = g (|L|/D - Omega_psi),  c_x = -g omega_x,  tscale = a0 r0^2 / sqrt(mu p),
 *   F'/F = s_c [I_a / (2 D |D - I_a|) + (1 - s) |I_b - I_a| / (2 |D - I_a| |D - I_b|)],
 * s = (K - E)/(m K). They vanish where F = 0 and for l fixed in the body.
 *
 * The secular parts, cA_e 2 pi per orbit, are held as Q0.64 turns per orbit
 * and multiplied by the whole orbits exactly (orbit/phase.c), as the
 * rotation's phase is; the rest is a bounded real. The half angles of nu and
 * phi come from their cosines and sines (unnormalised half-angle phasors:
 * no trigonometry beyond the prediction's own), and the frame's quaternion
 * is normalised with the attitude's, once.
 *
 * The anchor's frame q_OF0 is folded into the constants: with the turn by
 * -nu0 about Y, q_NF0 = q_Y(-nu0) (x) q_OF0, and the rotation's axis as the
 * pure quaternion w = (0, 0, w_n, w_e), q_WF0 = w (x) q_NF0, the frame at t is
 *   q_OF = q_T (x) q_OF0 = q_Y(nu) (x) (p0 q_NF0 + p1 q_WF0),
 * (p0, p1) the half-angle phasor of phi, and q_Y(nu) (x) X = v0 X + v1 (j (x) X)
 * with j (x) X a signed permutation of X: 16 products, no quaternion product.
 */

/* Largest |turns per orbit| of a phase correction: lvec_sturn_q64's range, with margin. */
#define LVEC_ATT_TURNS_MAX LVEC_R(1.0e9)

/*
 * The frame's constants: the anchor's frame x->q_OF0 turned by -nu0 (cos nu0,
 * sin nu0 at the anchor) and with the axis w applied, the twist and the
 * first-order rates per unit Z and per orbit (cA_e: the secular part of
 * l . e_r). tscale = a0 r0^2 / sqrt(mu p).
 * LVEC_OK, or LVEC_E_RANGE if a correction turns 1e9 times per orbit.
 */
static LVEC_COLD lvec_status lvec_att_frame_init(lvec_attblk *a, const lvec_att_aux *x, const lvec_kappa *kap,
                                                 lvec_real cA_e, lvec_real cos_nu0, lvec_real sin_nu0,
                                                 lvec_real tscale)
{
    lvec_real h0, h1, hn, c_psi = LVEC_R(0.0), c_x = LVEC_R(0.0), c_tw, w[4];
    /* the rotation by -nu0 about Y: the half angle of (cos nu0, -sin nu0) */
    lvec_half_phasor(cos_nu0, -sin_nu0, LVEC_R(1.0), &h0, &h1);
    hn = LVEC_R(1.0) / lvec_sqrt(h0 * h0 + h1 * h1);
    w[0] = h0 * hn;
    w[1] = LVEC_R(0.0);
    w[2] = h1 * hn;
    w[3] = LVEC_R(0.0);
    lvec_quat_mul(w, x->q_OF0, a->q_NF0);
    a->inv_w = LVEC_R(1.0) / kap->w_mag;
    w[0] = LVEC_R(0.0);
    w[2] = -a->inv_w;
    w[3] = kap->k0 * a->inv_w;
    lvec_quat_mul(w, a->q_NF0, a->q_WF0);
    if (tscale != LVEC_R(0.0) && (a->flags & LVEC_ATT_F_RIGID) == 0u && x->F != LVEC_R(0.0)) {
        const lvec_real Ia = x->I[0], Ib = x->I[1], D = x->D, L = x->L;
        const lvec_real dDa = lvec_abs(D - Ia), dDb = lvec_abs(D - Ib), dba = lvec_abs(Ib - Ia);
        if (dDb > LVEC_R(0.0)) {
            const lvec_real sc = ((a->flags & LVEC_ATT_F_CMIN) != 0u) ? LVEC_R(-1.0) : LVEC_R(1.0);
            const lvec_real dlnF = sc * (Ia / (LVEC_R(2.0) * D * dDa) +
                                         (LVEC_R(1.0) - x->s) * dba / (LVEC_R(2.0) * dDa * dDb));
            const lvec_real g = LVEC_R(2.0) * tscale * (x->F * dlnF) * (D / L) * (D / L);
            c_psi = g * (L / D - x->wp);
            c_x = -g * x->wx;
            a->flags |= LVEC_ATT_F_FIRST_ORDER;
        }
    }
    c_tw = c_psi - kap->k0;
    a->tw_z = c_tw / LVEC_2PI;
    a->dx_z = c_x / LVEC_2PI;
    if (!(lvec_abs(c_tw * cA_e) < LVEC_ATT_TURNS_MAX) || !(lvec_abs(c_x * cA_e) < LVEC_ATT_TURNS_MAX)) {
        return LVEC_E_RANGE;
    }
    a->tw_orbit = lvec_sturn_q64(c_tw * cA_e);
    a->dx_orbit = lvec_sturn_q64(c_x * cA_e);
    return LVEC_OK;
}

/*
 * The frame at an anomaly (cnu, snu = cos, sin nu) dN whole orbits and
 * d = nu - nu0 [rad] from the anchor, (cp, sp) the cosine and sine of the
 * rotation's phase phi there: the anchor's L frame carried there, q_OF =
 * q_T (x) q_OF0 (unnormalised, |q_OF| in [2, 4]), and the phase shifts of
 * the precession (*dpq) and of the polhode (*dxq), Q0.64.
 */
static LVEC_HOT void lvec_att_frame_at(const lvec_attblk *a, const lvec_core *core, int32_t dN, lvec_real d,
                                       lvec_real cnu, lvec_real snu, lvec_real cp, lvec_real sp,
                                       lvec_real q_OF[4], uint64_t *dpq, uint64_t *dxq)
{
    const lvec_real Z = core->cA_nr[1] * d + (core->cB[2] * sp + core->cC[2] * (LVEC_R(1.0) - cp)) * a->inv_w;
    const uint64_t n = (uint64_t)(int64_t)dN;
    lvec_real p0, p1, v0, v1, w[4];
    int i;
    *dpq = n * a->tw_orbit + lvec_sturn_q64(a->tw_z * Z);
    *dxq = n * a->dx_orbit + lvec_sturn_q64(a->dx_z * Z);
    /* q_w(phi) (x) q_NF0 = p0 q_NF0 + p1 q_WF0 */
    lvec_half_phasor(cp, sp, LVEC_R(1.0), &p0, &p1);
    for (i = 0; i < 4; i++) { /* bound: 4 */
        w[i] = p0 * a->q_NF0[i] + p1 * a->q_WF0[i];
    }
    /* q_Y(nu) (x) that = v0 w + v1 (j (x) w), j (x) w = (-w2, w3, w0, -w1) */
    lvec_half_phasor(cnu, snu, LVEC_R(1.0), &v0, &v1);
    q_OF[0] = v0 * w[0] - v1 * w[2];
    q_OF[1] = v0 * w[1] + v1 * w[3];
    q_OF[2] = v0 * w[2] + v1 * w[0];
    q_OF[3] = v0 * w[3] - v1 * w[1];
}
