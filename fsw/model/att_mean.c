/*
 * model/att_mean.c - the mean actions of a measured attitude (docs/
 * attitude.md, section 5): a measurement gives the osculating |L| and T,
 * which differ from the averages over the fast motion by O(eps); through
 * the phase rates that offset would drift the attitude by O(eps omega t).
 *
 *   T_mean = T + U - <U>,  U = a0 (r0/R)^2 (e_r . k),  <U> = a0 (r0/R)^2 F (e_r . l)
 * (the fast motion with the Sun frozen keeps T + U), and
 *   |L| = L_mean + dG,  dG = -a0 (r0/R)^2 Re[conj(E) sum_n K_n / (n omega_x + Omega_psi)]
 * (dG/dt = M . l integrated along the torque-free motion), E the transverse
 * part of e_r in the anchor's L frame, K_n the Fourier coefficients of the
 * transverse part of k there in the polhode phase from the anchor's. The
 * K_n come from LVEC_ATT_NF samples of the attitude over one polhode period
 * (a direct transform, summed sample by sample: no arrays); a term within
 * 1e-3 of a resonance n omega_x + Omega_psi = 0 is dropped (the averaging
 * itself excludes resonances). Init only.
 */

/** Samples of the polhode period in the mean-element transform. */
#define LVEC_ATT_NF 32

/*
 * The mean |L| (*Lm) and D (*Dm) of the attitude block a (built from the
 * measured |L| and D, x its setup's), at its anchor's attitude q_BO (unit),
 * torque axis k_B (unit) and torque a0r = a0 (r0/R)^2 [N m] from the Sun
 * direction e_r = (sin nu0, 0, cos nu0). D is kept within [Imin, Imax];
 * where the conversion is not defined (T_mean <= 0, |L| below LVEC_L_MIN)
 * the measured values are returned. Cannot fail.
 */
static LVEC_COLD void lvec_att_mean(const lvec_attblk *a, const lvec_att_aux *x, const lvec_real q_BO[4],
                                    const lvec_real k_B[3], lvec_real a0r, lvec_real cos_nu0,
                                    lvec_real sin_nu0, lvec_real *Lm, lvec_real *Dm)
{
    const lvec_real e_r[3] = {sin_nu0, LVEC_R(0.0), cos_nu0};
    const lvec_real e_z[3] = {LVEC_R(0.0), LVEC_R(0.0), LVEC_R(1.0)};
    const lvec_real x0 = lvec_phase_angle(a->x0);
    lvec_real kO[3], l0[3], eF[3], Tm, sr = LVEC_R(0.0), si = LVEC_R(0.0), dG, L, Imin, Imax;
    int j, n;
    lvec_quat_rotate(q_BO, k_B, kO);
    lvec_quat_rotate(x->q_OF0, e_z, l0);
    Tm = LVEC_R(0.5) * x->L * (x->L / x->D) + a0r * lvec_dot3(e_r, kO) - a0r * x->F * lvec_dot3(e_r, l0);
    lvec_quat_unrotate(x->q_OF0, e_r, eF);
    for (j = 0; j < LVEC_ATT_NF; j++) { /* bound: LVEC_ATT_NF */
        const lvec_real jr = (lvec_real)j;
        const lvec_real th = LVEC_2PI * jr / (lvec_real)LVEC_ATT_NF;
        lvec_real q[4], l[3], kF[3], s, c, wr = LVEC_R(1.0), wi = LVEC_R(0.0);
        lvec_sincos(x0 + th, &s, &c);
        lvec_att_body(a, s, c, LVEC_R(1.0), LVEC_R(0.0), q, l);
        lvec_quat_unit(q);
        lvec_quat_rotate(q, x->kC, kF);
        lvec_sincos(th, &s, &c);
        /* e^(-i n th) for n = 0, 1, ..., NF/2 - 1, and its conjugate for -n */
        for (n = 0; n < LVEC_ATT_NF / 2; n++) { /* bound: LVEC_ATT_NF / 2 */
            const lvec_real nr = (lvec_real)n;
            const lvec_real dp = nr * x->wx + x->wp, dm = x->wp - nr * x->wx;
            const lvec_real t = wr * c + wi * s;
            if (lvec_abs(dp) >= LVEC_R(1.0e-3) * x->wp) {
                sr += (kF[0] * wr - kF[1] * wi) / dp;
                si += (kF[1] * wr + kF[0] * wi) / dp;
            }
            if (n > 0 && lvec_abs(dm) >= LVEC_R(1.0e-3) * x->wp) {
                sr += (kF[0] * wr + kF[1] * wi) / dm;
                si += (kF[1] * wr - kF[0] * wi) / dm;
            }
            wi = wi * c - wr * s;
            wr = t;
        }
    }
    sr /= (lvec_real)LVEC_ATT_NF;
    si /= (lvec_real)LVEC_ATT_NF;
    dG = -a0r * (eF[0] * sr + eF[1] * si);
    L = x->L - dG;
    lvec_moment_range(x->I, &Imin, &Imax);
    if (!(Tm > LVEC_R(0.0)) || !(L >= LVEC_DOM(LVEC_L_MIN))) {
        *Lm = x->L;
        *Dm = x->D;
        return;
    }
    *Lm = L;
    *Dm = (LVEC_R(0.5) * L) * (L / Tm);
    *Dm = (*Dm < Imin) ? Imin : ((*Dm > Imax) ? Imax : *Dm);
}
