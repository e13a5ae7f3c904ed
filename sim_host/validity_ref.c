/*
 * validity_ref.c - see validity_ref.h and docs/validity.md.
 */
#include "validity_ref.h"

#include <math.h> /* sqrt only (the float build: __builtin_sqrtf) */

#define VR_PI 3.14159265358979323846
#define VR_MEAN_ITER 12 /* bound of vr_mean_inv; measured <= 10 in double down to 1 - k^2 = 1e-12 */


/*
 * <1/(1 + Q sn^2(u|m))> = Pi(-Q|m)/K(m), by the Gauss transformation of
 * G(p; a, b) = int dt / ((t^2 + p^2) sqrt((t^2 + a^2)(t^2 + b^2))) over the
 * real line (docs/validity.md):  mean = 1 - Q S,
 *   S = sum_n (prod_{j<n} e_j) / (2 p_n^2),  e_n = (p_n^2 - q_n^2) / (8 p_n^2),
 *   q_n = a_n b_n / p_n,  p_{n+1} = (p_n + q_n)/2,  (a, b) the AGM of (1, sqrt(m1)),
 *   p_0 = sqrt(1 + Q).
 */
vr_real vr_mean_inv(vr_real Q, vr_real m1, int *iterations)
{
    vr_real a = VR_R(1.0), b = VR_SQRT(m1), p = VR_SQRT(VR_R(1.0) + Q), prod = VR_R(1.0), S = VR_R(0.0);
    int n;
    for (n = 0; n < VR_MEAN_ITER; n++) {
        vr_real ip2 = VR_R(1.0) / (p * p), q = a * b / p, term = prod * VR_R(0.5) * ip2, an;
        S += term;
        if (term <= VR_MEANTOL * S) {
            break;
        }
        prod *= (p * p - q * q) * ip2 * VR_R(0.125);
        p = VR_R(0.5) * (p + q);
        an = VR_R(0.5) * (a + b);
        b = VR_SQRT(a * b);
        a = an;
    }
    if (iterations != 0) {
        *iterations = n;
    }
    return VR_R(1.0) - Q * S;
}

static vr_real vabs(vr_real x) { return VR_FABS(x); }
static vr_real vmax(vr_real x, vr_real y) { return x > y ? x : y; }
static vr_real vmin(vr_real x, vr_real y) { return x < y ? x : y; }

vr_real vr_bound(const vr_out *o, vr_real dnu)
{
    return o->c0 + o->c1 * vabs(dnu);
}

/* 1 / max(d, floor): a resonant line's detuning d [rad/s] never counts below the orbit rate
 * at perihelion, because e_r turns: the line's torque then has frequencies d +- nudot */
static vr_real inv_det(vr_real d, vr_real floor_)
{
    return VR_R(1.0) / (d > floor_ ? d : floor_);
}

int vr_eval(const vr_in *restrict in, vr_out *restrict o)
{
    vr_real I1 = in->I[0], I2 = in->I[1], I3 = in->I[2], t;
    vr_real L = in->L, D = in->D, rp, smp, e31, g2, A0, A1;
    vr_real tr0 = VR_R(0.0), tr1 = VR_R(0.0), ax0 = VR_R(0.0), ax1 = VR_R(0.0), rs0 = VR_R(0.0), rs1 = VR_R(0.0), dmin = VR_BIG;
    int zs, form = -1; /* form: -1 still, 0 dn (z circulates), 1 cn, 2 sn */
    o->cls = VR_INVALID;
    o->reasons = VR_R_INPUT;
    o->c0 = VR_R(VR_PI);
    o->c1 = VR_R(0.0);
#if !VR_TRUSTED_INPUTS /* a port whose inputs the module has already checked can drop this */
    if (!(I1 > VR_R(0.0) && I2 > VR_R(0.0) && I3 > VR_R(0.0) && L > VR_R(0.0) && D > VR_R(0.0) && in->r0 > VR_R(0.0) && in->mu > VR_R(0.0) &&
          in->p > VR_R(0.0) && in->e >= VR_R(0.0) && in->e < VR_R(1.0) && in->t_nut >= VR_R(0.0) && in->F >= -VR_R(1.0) && in->F <= VR_R(1.0) && in->u >= VR_R(0.0))) {
        return -1;
    }
#endif
    /* sort (three compare-exchanges); body z's sorted position by counting, ties low */
    if (I1 > I2) { t = I1; I1 = I2; I2 = t; }
    if (I2 > I3) { t = I2; I2 = I3; I3 = t; }
    if (I1 > I2) { t = I1; I1 = I2; I2 = t; }
    zs = (in->I[0] < in->I[2]) + (in->I[1] < in->I[2]);
    e31 = I3 - I1;
    if (D < I1) D = I1;
    if (D > I3) D = I3;
    /* orbit and torque at perihelion */
    rp = in->p / (VR_R(1.0) + in->e);
    smp = VR_SQRT(in->mu * in->p);
    g2 = (in->r0 / rp) * (in->r0 / rp);
    o->nudot_p = smp / (rp * rp);
    A0 = vabs(in->a0) * g2 / L;
    A1 = vabs(in->a1) * g2 / L;
    o->rate_p = A0 + A1;
    o->kappa_a = o->rate_p / o->nudot_p;
    o->eps_torque = o->rate_p * I3 / L;
    o->eps_orbit = o->nudot_p * I3 / L;
    o->eps = vmax(o->eps_torque, o->eps_orbit);
    o->omega_n = in->t_nut > VR_R(0.0) ? VR_R(2.0) * VR_R(VR_PI) / in->t_nut : VR_R(0.0);
    o->amp = VR_R(0.0);
    o->res = VR_R(1.0);
    o->res_ratio = VR_R(0.0);
    o->sep_margin = VR_BIG;
    o->eps_nut = VR_R(0.0);
    if (e31 <= VR_R(0.0) || D <= I1 || D >= I3 || in->t_nut <= VR_R(0.0)) {
        /* l fixed in the body (sphere, pure spin): rigid rotation about l, one line */
        vr_real c = vabs(in->F), sn = VR_SQRT(vmax(VR_R(0.0), VR_R(1.0) - c * c));
        if (e31 > VR_R(0.0) && (I1 == I2 || I2 == I3) && VR_R(2.0) * vabs(D - I2) < e31 && in->I[2] == I2 &&
            o->rate_p > VR_R(0.0)) {
            /* D on an equal pair (nearer it than the odd moment), body z one of the pair, a torque:
             * every l in the pair's plane is a rigid spin, and off it l circulates about the odd
             * axis at a rate proportional to its component along that axis, l.k sweeping +-1. The
             * torque drifts l in the body along l x k, out of the plane: a nutation of amplitude
             * 1 and omega_n -> 0 (eps_ax unbounded), no first-order theory and no bound. With z
             * the odd axis (l.k = 0 kept) or a sphere (l.k kept by the drift) l stays put. */
            o->omega_p = L / D;
            o->eps_tr = o->eps_ax = o->eps_res = o->W = o->S = VR_R(0.0);
            o->reasons = VR_R_SLOWNUT;
            return 0;
        }
        o->omega_p = L / D;
        tr0 = sn / o->omega_p;
        tr1 = (c * sn + VR_R(0.5) * sn * sn) / o->omega_p;
    } else {
        int amax = D > I2, c = amax ? 2 : 0;
        vr_real Ic = amax ? I3 : I1, Io = amax ? I1 : I3;
        vr_real dc = amax ? I3 - D : D - I1, dof = amax ? D - I1 : I3 - D;
        vr_real ecm = amax ? I3 - I2 : I2 - I1, eom = amax ? I2 - I1 : I3 - I2;
        vr_real d2 = vabs(D - I2), m1, Q, R, a2, a, wp, wn, fl = o->nudot_p;
        if (d2 <= VR_R(0.0) || ecm <= VR_R(0.0)) {
            /* at the separatrix (ecm = 0 cannot circulate: D would be at the end point) */
            o->reasons = VR_R_SEPARATRIX;
            o->sep_margin = VR_R(0.0);
            return 0;
        }
        m1 = (d2 / dof) * (e31 / ecm);
        if (m1 > VR_R(1.0)) m1 = VR_R(1.0);
        Q = (Ic / Io) * (eom / ecm);
        R = vr_mean_inv(Q, m1, 0);
        wp = L / Ic + L * (VR_R(1.0) / Io - VR_R(1.0) / Ic) * R;
        wn = o->omega_n;
        o->omega_p = wp;
        o->res_ratio = wp / wn;
        o->eps_nut = o->nudot_p / wn;
        form = (zs == c) ? 0 : (zs == 2 - c ? 1 : 2);
        if (form == 0) {
            /* z circulates: l.k = a dn; g = sin(theta) exp(i psi~) has every line wp + j wn */
            vr_real smax, smin, Psi, X1;
            a2 = vmin((Ic / D) * (dof / e31), VR_R(1.0));
            a = VR_SQRT(a2);
            smax = VR_SQRT(vmax(VR_R(0.0), VR_R(1.0) - a2 * m1));
            smin = VR_SQRT(vmax(VR_R(0.0), VR_R(1.0) - a2));
            o->amp = a * (VR_R(1.0) - VR_SQRT(m1));
            tr0 = smax / wp;
            tr1 = (a * smax + VR_R(0.5) * smax * smax) / wp;
            ax0 = VR_R(VR_DN_AX) * o->amp / wn;
            ax1 = VR_R(VR_DN_AX) * VR_R(0.5) * a2 * (VR_R(1.0) - m1) / wn;
            Psi = VR_R(0.5) * L * vabs(VR_R(1.0) / Io - VR_R(1.0) / Ic) * (Q / (VR_R(1.0) + Q)) / wn;
            X1 = vmin(VR_R(1.0), VR_R(0.5) * (smax * Psi + VR_R(0.5) * (smax - smin)));
            {
                /* lines wp - j wn (j = 1..3) and 2 wp - j wn (j = 1..5, a1 only): within each family
                 * the bound X is the same, so the largest X / max(d, nudot_p) is at the integer j
                 * nearest wp/wn (2 wp/wn), clipped to the family's range */
                vr_real rr = wp / wn, d, e;
                int j1 = rr < VR_R(3.5) ? (int)(rr + VR_R(0.5)) : 3, j2 = rr < VR_R(2.75) ? (int)(VR_R(2.0) * rr + VR_R(0.5)) : 5;
                if (j1 < 1) j1 = 1;
                if (j2 < 1) j2 = 1;
                d = vabs(wp - (vr_real)j1 * wn);
                e = vabs(VR_R(2.0) * wp - (vr_real)j2 * wn);
                dmin = A1 > VR_R(0.0) ? vmin(d, VR_R(0.5) * e) : d;
                rs0 = X1 * inv_det(d, fl);
                rs1 = vmax(a * X1 * inv_det(d, fl), vmin(VR_R(1.0), VR_R(2.0) * X1) * inv_det(e, fl));
            }
        } else {
            /* F = 0: l.k = a cn or a sn (odd lines of wn); k's transverse lines wp + j wn, j odd;
             * k k^T's lines: l.k g at wp + even j wn, g^2 at 2 wp + even j wn */
            vr_real d1 = vabs(wp - wn), d3 = vabs(wp - VR_R(3.0) * wn), d2l = vabs(wp - VR_R(2.0) * wn);
            vr_real e2 = vabs(VR_R(2.0) * wp - VR_R(2.0) * wn), e4 = vabs(VR_R(2.0) * wp - VR_R(4.0) * wn);
            a2 = vmin(form == 1 ? (Io / D) * (dc / e31) : (I2 / D) * (dc / ecm), VR_R(1.0));
            a = VR_SQRT(a2);
            o->amp = a;
            tr0 = VR_R(1.0) / (wp + wn);
            tr1 = VR_R(0.5) * a * (VR_R(1.0) / wp + VR_R(1.0) / (wp + VR_R(2.0) * wn)) + VR_R(0.25) / wp + VR_R(1.0) / (VR_R(2.0) * wp + VR_R(2.0) * wn);
            ax0 = VR_R(VR_CN_AX) * a / wn;
            ax1 = VR_R(VR_CN_AX) * VR_R(0.25) * a2 / wn;
            rs0 = vmax(inv_det(d1, fl), VR_R(0.2) * inv_det(d3, fl));
            rs1 = vmax(VR_R(0.5) * a * inv_det(d2l, fl), vmax(inv_det(e2, fl), VR_R(0.4) * inv_det(e4, fl)));
            dmin = vmin(d1, d3);
            if (A1 > VR_R(0.0)) dmin = vmin(dmin, vmin(d2l, vmin(VR_R(0.5) * e2, VR_R(0.5) * e4)));
        }
        o->res = dmin / wp;
        {
            /* excursion of D under the torque: dD/dt = 2 D A e_r.(k x u), u_i = l_i (1 - D/I_i):
             * a fast part (|u| <= max |1 - D/I|, lines near omega_p) and a slow part along l,
             * 2 D^2 A (1/I_y - 1/I_x) l_x l_y (e_r.l), at the nutation frequency; x, y the body
             * axes other than z, a_x, a_y the amplitudes of l along them (docs/validity.md) */
            /* the squared amplitudes of l on the sorted axes other than z (x, y) */
            vr_real sA = (I1 / D) * ((I3 - D) / e31), sB = (I3 / D) * ((D - I1) / e31), sM = (I2 / D) * (dc / ecm);
            vr_real sx = zs == 0 ? sM : sA, sy = zs == 2 ? sM : sB, axy, Ix, Iy, umax, dD;
            axy = VR_SQRT(vmin(VR_R(1.0), sx) * vmin(VR_R(1.0), sy));
            Ix = zs == 0 ? I2 : I1;
            Iy = zs == 2 ? I2 : I3;
            umax = vmax(vabs(VR_R(1.0) - D / I3), D / I1 - VR_R(1.0));
            dD = VR_R(2.0) * D * o->rate_p * (umax / wp + D * vabs(VR_R(1.0) / Ix - VR_R(1.0) / Iy) * axy / wn);
            o->sep_margin = dD > d2 * VR_TINY2 ? d2 / dD : VR_BIG;
            if (I2 == I1 || I2 == I3) {
                o->sep_margin = VR_BIG; /* two equal moments: no separatrix to cross (as the module's flag) */
            }
        }
    }
    o->eps_tr = A0 * tr0 + A1 * tr1;
    o->eps_ax = A0 * ax0 + A1 * ax1;
    o->eps_res = A0 * rs0 + A1 * rs1;
    o->W = o->eps_tr + o->eps_ax + o->eps_res;
    /* secular strength: the lag of the body behind the moving L and the near-resonant lines
     * (every form); for F = 0 the nutation lines and the torque's tilt of l in the body, which
     * the body-frame motion lets build up over 1/omega_n into an effective F ~ rate/omega_n */
    o->S = o->kappa_a * (VR_R(VR_LAG) * o->rate_p / o->omega_p + o->eps_res +
                         (form > 0 ? o->eps_ax + o->rate_p / o->omega_n : VR_R(0.0)));
    /* the module's own rounding (docs/accuracy.md: float ~5e-7 at the anchor, phase error
     * ~2.5 u kappa^2 per radian of nu) */
    {
        vr_real k = vabs(in->kappa0) + vabs(in->kappa1);
        o->c0 = VR_R(VR_C0) * o->W + VR_R(VR_NUM0) * in->u;
        o->c1 = VR_R(VR_C1) * o->S + VR_R(VR_NUM1) * in->u * k * k;
    }
    /* class: INVALID when an assumption fails outright, DEGRADED when it holds only
     * marginally or the bound over VR_H_REF orbits exceeds the first-order scale */
    {
        unsigned inv = 0u, deg = 0u;
        vr_real bH = o->c0 + o->c1 * VR_R(2.0) * VR_R(VR_PI) * VR_R(VR_H_REF), lim = vmin(VR_R(VR_B_EPS) * o->eps, VR_R(VR_B_ABS));
        if (o->eps_torque > VR_R(VR_EPS_INV)) inv |= VR_R_TORQUE;
        else if (o->eps_torque > VR_R(VR_EPS_DEG)) deg |= VR_R_TORQUE;
        if (o->eps_orbit > VR_R(VR_EPS_INV)) inv |= VR_R_ORBIT;
        else if (o->eps_orbit > VR_R(VR_EPS_DEG)) deg |= VR_R_ORBIT;
        if (o->eps_nut > VR_R(VR_NUT_INV)) inv |= VR_R_NUTATION;
        else if (o->eps_nut > VR_R(VR_NUT_DEG)) deg |= VR_R_NUTATION;
        if (o->sep_margin < VR_R(VR_SEP_INV)) inv |= VR_R_SEPARATRIX;
        else if (o->sep_margin < VR_R(VR_SEP_DEG)) deg |= VR_R_SEPARATRIX;
        if (o->W > VR_R(VR_W_INV)) {
            inv |= (o->eps_res > o->eps_ax && o->eps_res > o->eps_tr) ? VR_R_RESONANCE
                   : (o->eps_ax > o->eps_tr ? VR_R_SLOWNUT : VR_R_TORQUE);
        }
        if (bH > lim) {
            /* the bound outgrows the first-order scale: blame the larger of its two parts, and
             * within the wobble the largest of its three lines */
            if (o->c1 * VR_R(2.0) * VR_R(VR_PI) * VR_R(VR_H_REF) > o->c0) {
                deg |= VR_R_SECULAR;
            } else if (o->eps_res > o->eps_ax && o->eps_res > o->eps_tr) {
                deg |= VR_R_RESONANCE;
            } else {
                deg |= o->eps_ax > o->eps_tr ? VR_R_SLOWNUT : VR_R_TORQUE;
            }
        }
        o->reasons = inv | deg;
        o->cls = inv != 0u ? VR_INVALID : (deg != 0u ? VR_DEGRADED : VR_VALID);
    }
    return 0;
}
