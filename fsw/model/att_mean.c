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
 * (a direct transform, summed sample by sample, each sample's harmonics by
 * Clenshaw's recurrence: lvec_att_mean); a term within 1e-3 of a
 * resonance n omega_x + Omega_psi = 0 is dropped (the averaging
 * itself excludes resonances). Init only.
 */

/** Samples of the polhode period in the mean-element transform. */
#define LVEC_ATT_NF 32

/* The two lines of harmonic n >= 0: 1/dp and 1/dm with dp = n omega_x + Omega_psi and dm =
 * Omega_psi - n omega_x, each 0 where it is within 1e-3 of a resonance (dm also for n = 0:
 * that line is dp's). */
static void lvec_att_lines(const lvec_att_aux *x, int n, lvec_real *ip, lvec_real *im)
{
    const lvec_real nr = (lvec_real)n;
    const lvec_real dp = nr * x->wx + x->wp, dm = x->wp - nr * x->wx;
    *ip = (lvec_abs(dp) >= LVEC_R(1.0e-3) * x->wp) ? LVEC_R(1.0) / dp : LVEC_R(0.0);
    *im = (n > 0 && lvec_abs(dm) >= LVEC_R(1.0e-3) * x->wp) ? LVEC_R(1.0) / dm : LVEC_R(0.0);
}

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
    /* The terms n and -n of the sum, K_n / dp_n + K_-n / dm_n, of one sample kF (e^(-i n th))
     * come to kF0 cos(n th) P_n - kF1 sin(n th) M_n + i (kF1 cos(n th) P_n + kF0 sin(n th) M_n)
     * with P_n = 1/dp_n + 1/dm_n and M_n = 1/dm_n - 1/dp_n. Where both lines are kept (n > 0)
     * M_n = (n omega_x / Omega_psi) P_n; the recurrence takes that for every n, and the sample
     * then adds the difference at the n where a line is dropped (odd, near a resonance). */
    lvec_real sr = LVEC_R(0.0), si = LVEC_R(0.0), Tm, dG, L, Imin, Imax;
    {
        lvec_real P[LVEC_ATT_NF / 2];
        const lvec_real r = x->wx / x->wp;
        lvec_real sx, cx, sth = LVEC_R(0.0), cth = LVEC_R(1.0), ss, cs;
        uint32_t odd = 0u;
        const int ntop = LVEC_ATT_NF / 2 - 1; /* the highest harmonic */
        int j, n;
        for (n = 0; n < LVEC_ATT_NF / 2; n++) { /* bound: LVEC_ATT_NF / 2 */
            lvec_real ip, im;
            lvec_att_lines(x, n, &ip, &im);
            P[n] = ip + im;
            odd |= (n > 0 && (ip == LVEC_R(0.0) || im == LVEC_R(0.0))) ? (1u << (uint32_t)n) : 0u;
        }
        /* the samples' phases x0 + th_j, th_j = 2 pi j / LVEC_ATT_NF, by rotation through the step */
        lvec_sincos(LVEC_2PI / (lvec_real)LVEC_ATT_NF, &ss, &cs);
        lvec_sincos(lvec_phase_angle(a->x0), &sx, &cx);
        for (j = 0; j < LVEC_ATT_NF; j++) { /* bound: LVEC_ATT_NF */
            lvec_real q[4], l[3], kF[3], t, c2, U, V, rn = (lvec_real)ntop * r;
            lvec_real b1 = LVEC_R(0.0), b2 = LVEC_R(0.0), d1 = LVEC_R(0.0), d2 = LVEC_R(0.0);
            lvec_att_body(a, sx, cx, LVEC_R(1.0), LVEC_R(0.0), q, l);
            lvec_quat_unit(q);
            lvec_quat_rotate(q, x->kC, kF);
            /* U = sum_n P_n cos(n th), V = -sum_n M_n sin(n th) by Clenshaw's recurrence */
            c2 = LVEC_R(2.0) * cth;
            for (n = ntop; n > 0; n--) { /* bound: LVEC_ATT_NF / 2 - 1 */
                const lvec_real bn = P[n] + c2 * b1 - b2, dn = rn * P[n] + c2 * d1 - d2;
                rn -= r;
                b2 = b1;
                b1 = bn;
                d2 = d1;
                d1 = dn;
            }
            U = P[0] + cth * b1 - b2;
            V = -(sth * d1);
            if (odd != 0u) {
                for (n = 1; n < LVEC_ATT_NF / 2; n++) { /* bound: LVEC_ATT_NF / 2 - 1 */
                    if (((odd >> (uint32_t)n) & 1u) != 0u) {
                        const int nj = (n * j) % LVEC_ATT_NF; /* n th_j in steps of 2 pi / LVEC_ATT_NF */
                        lvec_real ip, im, sn, cn;
                        lvec_att_lines(x, n, &ip, &im);
                        lvec_sincos(LVEC_2PI * (lvec_real)nj / (lvec_real)LVEC_ATT_NF, &sn, &cn);
                        V -= ((im - ip) - ((lvec_real)n * r) * P[n]) * sn;
                    }
                }
            }
            sr += kF[0] * U + kF[1] * V;
            si += kF[1] * U - kF[0] * V;
            t = sx * cs + cx * ss;
            cx = cx * cs - sx * ss;
            sx = t;
            t = sth * cs + cth * ss;
            cth = cth * cs - sth * ss;
            sth = t;
        }
    }
    {
        const lvec_real e_r[3] = {sin_nu0, LVEC_R(0.0), cos_nu0};
        const lvec_real e_z[3] = {LVEC_R(0.0), LVEC_R(0.0), LVEC_R(1.0)};
        lvec_real kO[3], l0[3], eF[3];
        lvec_quat_rotate(q_BO, k_B, kO);
        lvec_quat_rotate(x->q_OF0, e_z, l0);
        Tm = LVEC_R(0.5) * x->L * (x->L / x->D) + a0r * lvec_dot3(e_r, kO) - a0r * x->F * lvec_dot3(e_r, l0);
        lvec_quat_unrotate(x->q_OF0, e_r, eF);
        sr /= (lvec_real)LVEC_ATT_NF;
        si /= (lvec_real)LVEC_ATT_NF;
        dG = -a0r * (eF[0] * sr + eF[1] * si);
    }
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
