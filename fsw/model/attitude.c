/*
 * model/attitude.c - the body's attitude from its torque-free Euler-Poinsot
 * motion: the constants of the motion, the anchor's phases, and the attitude
 * at given phases. The frame of the averaged L that it rides in is
 * model/att_frame.c; the derivation is docs/attitude.md.
 *
 * Canonical frame. The principal frame P of the configuration (model/
 * principal.c: moments I_P, axes V in the body frame, V made proper here) is
 * relabelled as (a, b, c): c the axis the polhode circulates about, b the
 * middle one, a the other end, with e_i = sg_i e_P(ax_i), right-handed and
 * l . e_c > 0. Every ordering of the moments and both regimes reduce to one
 * set of formulas; q_CB is the rotation body -> canonical (a signed
 * permutation of V^T; for principal body axes exactly the permutation).
 *
 * Body components (torque-free), u = lambda (t - t0) + u0:
 *   l = (A_a cn u, A_b sn u, A_c dn u),
 *   A_a^2 = (I_a/D)|I_c-D|/|I_c-I_a|, A_b^2 = (I_b/D)|I_c-D|/|I_c-I_b|,
 *   A_c^2 = (I_c/D)|D-I_a|/|I_c-I_a|, A_b carrying the sign s_c (+1 about
 *   the largest moment, -1 about the smallest),
 *   m = (|I_b-I_a|/|D-I_a|)(|I_c-D|/|I_c-I_b|),
 *   m1 = (|D-I_b|/|D-I_a|)(|I_c-I_a|/|I_c-I_b|),
 *   lambda = |L| sqrt((|I_c-I_b|/I_c)(|D-I_a|/D)/(I_a I_b)),
 * each factor a ratio in [0, 1] but |I_c-I_a|/|I_c-I_b| >= 1 (no overflow,
 * m1 never 1 - m). The phase is x = pi u / (2K) (period 2 pi); sn, cn, dn
 * come from sin x, cos x by the ascending Landen steps (math/jacobi.c).
 *
 * Attitude about L. Canonical -> L frame (z = l) is R_z(chi) R_align(l),
 * R_align the minimal rotation taking l to e_c, quaternion (1 + l_c, l_b,
 * -l_a, 0) unnormalised, and the twist, by Jacobi's theta-function solution
 * of the precession (docs/attitude.md, section 3),
 *   e^(i chi) ~ e^(i Phi) Theta(x + i y) conj(cn + i r sn),
 * conjugated as a whole about the smallest moment, Phi the precession phase
 * (mean rate Omega_psi = |L|/I_a - s_c lambda z0) and
 *   Theta(x + i y) = 1 + sum_j gam_j cos 2jx + i sum_j del_j sin 2jx,
 *   gam_j = alpha_j + beta_j, del_j = beta_j - alpha_j,
 *   alpha_j = (-1)^j q^(j^2-j) rho^j, beta_j = (-1)^j q^(j^2-j) (q^2/rho)^j,
 * with the nome q and the zero's distance rho from the Landen moduli by
 * square roots only:
 *   q = (m/16) (1 + k_1)^2 (1 + k_2) sqrt((1 + k_3) sqrt((1 + k_4) ...)),
 *   sig_0 = sqrt(I_c |I_b-I_a| / (I_a |I_c-I_b|)),
 *   sig_(n+1) = ((1 + k) sig_n + sqrt((1 + k)^2 sig_n^2 + 4k)) / 2,
 *   rho = sig_N^2 / (1 + sqrt(1 + sig_N^2))^2,  z0 = (pi/2K) 2 sum j del_j / (1 + sum gam_j).
 * Neither Theta nor cn + i r sn vanishes (the pure spin included), so the
 * half-angle phasor of e^(i chi) is defined everywhere; one normalisation
 * of the whole quaternion chain, no atan2, no winding count.
 *
 * Limits, as special cases of the formulas: two equal moments (the odd axis
 * circulates): m = q = rho = 0, Theta = 1, r = 1, the regular precession
 * (LVEC_ATT_F_AXISYM, no Landen or theta loop); a pure spin (D at the
 * circulation moment): A_a = A_b = 0; l fixed in the body (a sphere, D on a
 * pair of equal moments): a rotation about l at |L|/D with c the principal
 * axis of largest |l| component (LVEC_ATT_F_RIGID); near the separatrix the
 * theta tail is bounded (LVEC_ATT_F_TRUNC beyond 4 eps) and at D = I2 m1 is
 * clamped to the smallest normal: finite, unit, flagged.
 *
 * Phase rates are held in the fixed point of the orbit's phase (orbit/
 * phase.c, turn/ms: 64 + 64 bits), so x(t) = x0 + wx (t - t0) is exact
 * modulo a turn at any horizon; the anchor's x0 is a Q0.64 turn. The rates
 * must be below 1 turn/ms (LVEC_E_RANGE otherwise: the attitude is then not
 * available, the L prediction is).
 */

/* The three forms of the motion (the block's flags). */
#define LVEC_ATT_MODE_GENERAL 0
#define LVEC_ATT_MODE_AXISYM 1
#define LVEC_ATT_MODE_RIGID 2

/** What the setup finds besides the block's constants: the later steps of
 *  a build (the first-order terms, the mean elements) read it. */
typedef struct {
    lvec_real I[3];   /* [kg m^2] I_a, I_b, I_c */
    lvec_real L, D;   /* [kg m^2/s], [kg m^2] after the snap */
    lvec_real m1, s;  /* [-] complement of the parameter, (K - E)/(m K) */
    lvec_real agm;    /* [-] pi / (2K) */
    lvec_real wx, wp; /* [rad/s] polhode phase rate, mean precession rate */
    lvec_real F;      /* [-] <l.k> of this motion (torque axis on (a, b, c)) */
    lvec_real kC[3];  /* [-] torque axis on (a, b, c) */
    lvec_real lC[3];  /* [-] the anchor's l on (a, b, c) */
    lvec_real q_OF0[4]; /* [-] the anchor's L frame (z = l at t0) -> OXYZ, its phases folded in */
} lvec_att_aux;

static int lvec_att_mode(const lvec_attblk *a)
{
    if ((a->flags & LVEC_ATT_F_RIGID) != 0u) {
        return LVEC_ATT_MODE_RIGID;
    }
    return ((a->flags & LVEC_ATT_F_AXISYM) != 0u) ? LVEC_ATT_MODE_AXISYM : LVEC_ATT_MODE_GENERAL;
}

/* Q0.64 turns of a signed f, |f| < 2^31 (exact to 2^-64 turn: orbit/phase.c). */
static uint64_t lvec_sturn_q64(lvec_real f)
{
    return (f >= LVEC_R(0.0)) ? lvec_turn_q64(f) : ((uint64_t)0u - lvec_turn_q64(-f));
}

/* A phase rate w [rad/s] >= 0 in the orbit's fixed point [turn/ms]; false
 * if it is 1 turn/ms or more (0 is held as zero). */
static bool lvec_att_rate(lvec_real w, uint64_t *hi, uint64_t *lo)
{
    const lvec_real v = w * REV_MS_PER_RAD_S;
    if (v == LVEC_R(0.0)) {
        *hi = 0u;
        *lo = 0u;
        return true;
    }
    return lvec_phase_rate(v, hi, lo);
}

/* A fixed-point rate [turn/ms] back in rad/s (telemetry). */
static lvec_real lvec_att_rate_of(uint64_t hi, uint64_t lo)
{
    const lvec_real turns = (lvec_real)(uint32_t)(hi >> 32) * TWOM32 + (lvec_real)(uint32_t)hi * TWOM64 +
                            (lvec_real)(uint32_t)(lo >> 32) * (TWOM64 * TWOM32);
    return turns / REV_MS_PER_RAD_S;
}

/*
 * The canonical frame for axes (ia, ib, ic) of P, V proper and l_P the
 * anchor's l in P: M_CB (v_C = M_CB v_B) and q_CB, and l and the torque axis
 * k_B on (a, b, c).
 */
static void lvec_att_frame_of(lvec_real V[3][3], int ia, int ib, int ic, const lvec_real lP[3],
                              const lvec_real l_B[3], const lvec_real k_B[3], lvec_attblk *a,
                              lvec_real lC[3], lvec_real kC[3])
{
    /* an even permutation (a, b, c) of (0, 1, 2) keeps e_a x e_b = e_c */
    const lvec_real sgc = (lP[ic] < LVEC_R(0.0)) ? LVEC_R(-1.0) : LVEC_R(1.0);
    const int ax[3] = {ia, ib, ic};
    const lvec_real sg[3] = {LVEC_R(1.0), (ib == (ia + 1) % 3) ? sgc : -sgc, sgc};
    lvec_real M[3][3];
    int i, r;
    for (i = 0; i < 3; i++) {     /* bound: 3 */
        for (r = 0; r < 3; r++) { /* bound: 3 */
            M[i][r] = sg[i] * V[r][ax[i]];
        }
    }
    lvec_quat_of_matrix(M, a->q_CB);
    for (i = 0; i < 3; i++) { /* bound: 3 */
        lC[i] = lvec_dot3(M[i], l_B);
        kC[i] = lvec_dot3(M[i], k_B);
    }
}

/* Nome, zero distance and theta coefficients of the general (triaxial)
 * motion; the Landen moduli are in a. Returns z0 / agm (the sum ratio). */
static lvec_real lvec_att_theta(lvec_attblk *a, lvec_real m, lvec_real sig0)
{
    lvec_real inner = LVEC_R(1.0), k1p, q, sg = sig0, den, rho, bq;
    lvec_real qp = LVEC_R(1.0), q2j, rj, bj, th0 = LVEC_R(1.0), dsum = LVEC_R(0.0);
    int n, j;
    /* q = (m/16) (1 + k_1)^2 (1 + k_2) sqrt((1 + k_3) sqrt((1 + k_4) ...)) */
    for (n = LVEC_JACOBI_ITER - 1; n >= 2; n--) { /* bound: LVEC_JACOBI_ITER */
        inner = lvec_sqrt((LVEC_R(1.0) + a->lk[n]) * inner);
    }
    k1p = LVEC_R(1.0) + a->lk[0];
    q = (m / LVEC_R(16.0)) * (k1p * k1p) * (LVEC_R(1.0) + a->lk[1]) * inner;
    /* the theta function's zero: sig_0 = 1 / sc(w | m1) down the ladder */
    for (n = 0; n < LVEC_JACOBI_ITER; n++) { /* bound: LVEC_JACOBI_ITER */
        const lvec_real kp = LVEC_R(1.0) + a->lk[n];
        sg = LVEC_R(0.5) * (kp * sg + lvec_sqrt(kp * kp * sg * sg + LVEC_R(4.0) * a->lk[n]));
    }
    den = LVEC_R(1.0) + lvec_sqrt(LVEC_R(1.0) + sg * sg);
    rho = (sg / den) * (sg / den);
    bq = (rho > LVEC_R(0.0)) ? q * (q / rho) : LVEC_R(0.0);
    q2j = q * q;
    rj = rho;
    bj = bq;
    a->n_up = (uint32_t)lvec_jacobi_steps(a->lk); /* the ascending steps that act */
    for (j = 0; j < LVEC_THETA_TERMS; j++) { /* bound: LVEC_THETA_TERMS; term j + 1 */
        const lvec_real sgn = ((j % 2) == 0) ? LVEC_R(-1.0) : LVEC_R(1.0);
        const lvec_real al = sgn * qp * rj, be = sgn * qp * bj;
        const lvec_real jr = (lvec_real)j;
        a->gam[j] = al + be;
        a->del[j] = be - al;
        /* the terms that act: those left out move Theta by less than eps/16
         * each (and the terms fall off as q^(j^2 - j), so all of them by
         * less than eps/8 together, below the tail that LVEC_ATT_F_TRUNC
         * allows) */
        if (lvec_abs(a->gam[j]) + lvec_abs(a->del[j]) >= LVEC_EPS / LVEC_R(16.0)) {
            a->n_th = (uint32_t)j + 1u;
        }
        th0 += al + be;
        dsum += (jr + LVEC_R(1.0)) * (be - al);
        qp *= q2j;
        q2j *= q * q;
        rj *= rho;
        bj *= bq;
    }
    /* the tail 2 q^(J (J + 1)) */
    if (LVEC_R(2.0) * qp > LVEC_R(4.0) * LVEC_EPS) {
        a->flags |= LVEC_ATT_F_TRUNC;
    }
    return (th0 > LVEC_R(0.0)) ? LVEC_R(2.0) * dsum / th0 : LVEC_R(0.0);
}

/* The circulating motion on (a, b, c) (moments I = (I_a, I_b, I_c), D not
 * I_b or moments distinct): amplitudes, rates, Landen moduli and theta
 * coefficients into a; the rest into x. */
static void lvec_att_circ(lvec_attblk *a, lvec_att_aux *x, lvec_real sc, lvec_real sep_tol,
                          lvec_real sep)
{
    const lvec_real Ia = x->I[0], Ib = x->I[1], Ic = x->I[2], D = x->D, L = x->L;
    const lvec_real dca = lvec_abs(Ic - Ia), dcb = lvec_abs(Ic - Ib), dba = lvec_abs(Ib - Ia);
    const lvec_real dDc = lvec_abs(Ic - D), dDa = lvec_abs(D - Ia), dDb = lvec_abs(D - Ib);
    lvec_real m, m1, Aa2, Ab2, Ac2, lam, z0r = LVEC_R(0.0), s = LVEC_R(0.5);
    lvec_real agm = LVEC_R(1.0);
    if (dba == LVEC_R(0.0)) {
        a->flags |= LVEC_ATT_F_AXISYM;
    }
    if (dDc == LVEC_R(0.0)) {
        a->flags |= LVEC_ATT_F_PURE_SPIN;
    }
    if (lvec_abs(sep) < sep_tol && dba > LVEC_R(0.0)) {
        a->flags |= LVEC_ATT_F_NEAR_SEP;
    }
    m = (dba / dDa) * (dDc / dcb);
    m1 = (dDb / dDa) * (dca / dcb);
    m = (m > LVEC_R(1.0)) ? LVEC_R(1.0) : m;
    m1 = (m1 > LVEC_R(1.0)) ? LVEC_R(1.0) : ((m1 < LVEC_REAL_MIN) ? LVEC_REAL_MIN : m1);
    Aa2 = (Ia / D) * (dDc / dca);
    Ab2 = (Ib / D) * (dDc / dcb);
    Ac2 = (Ic / D) * (dDa / dca);
    a->amp[0] = lvec_sqrt((Aa2 > LVEC_R(1.0)) ? LVEC_R(1.0) : Aa2);
    a->amp[1] = sc * lvec_sqrt((Ab2 > LVEC_R(1.0)) ? LVEC_R(1.0) : Ab2);
    a->amp[2] = lvec_sqrt((Ac2 > LVEC_R(1.0)) ? LVEC_R(1.0) : Ac2);
    a->wl[0] = L / Ia;
    a->wl[1] = L / Ib;
    a->wl[2] = L / Ic;
    a->r = lvec_sqrt((Ib / Ia) * (dca / dcb));
    lam = L * lvec_sqrt((dcb / Ic) * (dDa / D) / (Ia * Ib));
    if (dba > LVEC_R(0.0)) {
        lvec_landen(m, m1, NULL, a->lk, a->lk1m);
        lvec_ellip_agm(m, m1, &agm, &s);
        z0r = lvec_att_theta(a, m, lvec_sqrt((Ic / Ia) * (dba / dcb)));
    }
    x->m1 = m1;
    x->s = s;
    x->agm = agm;
    x->wx = agm * lam;
    x->wp = L / Ia - sc * lam * (agm * z0r);
    /* <l.k>: only the circulation axis's component averages to non-zero */
    x->F = x->kC[2] * a->amp[2] * agm;
}

/*
 * The torque-free motion of principal moments I_P (axes V, columns in the
 * body frame) with |L| = L and D (within [Imin, Imax] but for rounding: the
 * build checks it by lvec_D_onto_moments), through the body-frame direction l_B (its sign on the
 * circulation axis, and l itself for a rigid spin), torque axis k_B (unit):
 * the block's frame, amplitudes, rates, Landen and theta constants, and x.
 * sep is the polhode's (D - I2)/(Imax - Imin). Returns LVEC_OK or
 * LVEC_E_RANGE (a phase rate of 1 turn/ms or more). Writes a; x.
 */
static LVEC_COLD lvec_status lvec_att_setup(const lvec_real I_P[3], const lvec_real V_in[3][3],
                                            lvec_real L, lvec_real D, const lvec_real l_B[3],
                                            const lvec_real k_B[3], lvec_real sep_tol, lvec_attblk *a,
                                            lvec_att_aux *x)
{
    lvec_real V[3][3], lP[3], Imin, Imid, Imax, e31, sep = LVEC_R(0.0);
    int lo = 0, mi = 1, hi = 2, t, i, j, ic;
    bool rigid;
    /* a proper V: a column reversed if the sweeps gave a reflection */
    const lvec_real det = V_in[0][0] * (V_in[1][1] * V_in[2][2] - V_in[2][1] * V_in[1][2]) -
                          V_in[0][1] * (V_in[1][0] * V_in[2][2] - V_in[2][0] * V_in[1][2]) +
                          V_in[0][2] * (V_in[1][0] * V_in[2][1] - V_in[2][0] * V_in[1][1]);
    for (i = 0; i < 3; i++) {     /* bound: 3 */
        for (j = 0; j < 3; j++) { /* bound: 3 */
            V[i][j] = (j == 0 && det < LVEC_R(0.0)) ? -V_in[i][j] : V_in[i][j];
        }
    }
    for (i = 0; i < 3; i++) { /* bound: 3 */
        lP[i] = V[0][i] * l_B[0] + V[1][i] * l_B[1] + V[2][i] * l_B[2];
    }
    /* sort the axes by moment (three compare-exchanges; ties keep their order) */
    if (I_P[mi] < I_P[lo]) {
        t = lo;
        lo = mi;
        mi = t;
    }
    if (I_P[hi] < I_P[mi]) {
        t = mi;
        mi = hi;
        hi = t;
    }
    if (I_P[mi] < I_P[lo]) {
        t = lo;
        lo = mi;
        mi = t;
    }
    Imin = I_P[lo];
    Imid = I_P[mi];
    Imax = I_P[hi];
    /* within the moments but for rounding: the build checked it (D of the
     * measurement; a converted mean D comes from inside) */
    (void)lvec_D_onto_moments(Imin, Imax, &D);
    e31 = Imax - Imin;
    if (e31 > LVEC_R(0.0)) {
        sep = (D - Imid) / e31;
    }
    a->flags = 0u;
    a->n_up = 0u;
    a->n_th = 0u;
    x->L = L;
    x->D = D;
    rigid = (e31 == LVEC_R(0.0)) || (D == Imid && (Imid == Imin || Imid == Imax));
    if (rigid) {
        /* l fixed in the body: c the principal axis of largest |l| (so 1 + l_c >= 1.57) */
        ic = (lvec_abs(lP[1]) > lvec_abs(lP[0])) ? 1 : 0;
        ic = (lvec_abs(lP[2]) > lvec_abs(lP[ic])) ? 2 : ic;
        lvec_att_frame_of(V, (ic + 1) % 3, (ic + 2) % 3, ic, lP, l_B, k_B, a, x->lC, x->kC);
        a->flags |= LVEC_ATT_F_RIGID | LVEC_ATT_F_PURE_SPIN;
        for (i = 0; i < 3; i++) { /* bound: 3 */
            a->amp[i] = x->lC[i];
            x->I[i] = I_P[(ic + 1 + i) % 3];
            a->wl[i] = L / x->I[i];
        }
        a->r = LVEC_R(1.0);
        x->m1 = LVEC_R(1.0);
        x->s = LVEC_R(0.5);
        x->agm = LVEC_R(1.0);
        x->wx = LVEC_R(0.0);
        x->wp = L / D;
        x->F = lvec_dot3(x->lC, x->kC);
    } else {
        const bool amax = D >= Imid;
        const int ia = amax ? lo : hi;
        ic = amax ? hi : lo;
        if (!amax) {
            a->flags |= LVEC_ATT_F_CMIN;
        }
        lvec_att_frame_of(V, ia, mi, ic, lP, l_B, k_B, a, x->lC, x->kC);
        x->I[0] = I_P[ia];
        x->I[1] = Imid;
        x->I[2] = I_P[ic];
        lvec_att_circ(a, x, amax ? LVEC_R(1.0) : LVEC_R(-1.0), sep_tol, sep);
    }
    if (!lvec_att_rate(x->wx, &a->wx_hi, &a->wx_lo) || !lvec_att_rate(x->wp, &a->wp_hi, &a->wp_lo)) {
        return LVEC_E_RANGE;
    }
    return LVEC_OK;
}

/*
 * The canonical-frame l and the unnormalised quaternion q_LC (canonical ->
 * L frame) at polhode phase x, given as (s1, c1) = (sin x, cos x) (not
 * read for l fixed in the body), and precession phasor (cphi, sphi).
 * |q|^2 = 2 (1 + l_c) |h|^2 with l_c >= 0 and |h| >= sqrt(2) |W|, |W| >= a
 * positive bound (neither factor of W vanishes): never zero.
 */
static LVEC_HOT void lvec_att_body(const lvec_attblk *a, lvec_real s1, lvec_real c1, lvec_real cphi,
                                   lvec_real sphi, lvec_real q[4], lvec_real l[3])
{
    lvec_real wr = LVEC_R(1.0), wi = LVEC_R(0.0), zr, zi, h0, h1, b0;
    const int mode = lvec_att_mode(a);
    /* the counts of the steps and terms that act, within their arrays */
    const int n_up = (a->n_up < (uint32_t)LVEC_JACOBI_ITER) ? (int)a->n_up : LVEC_JACOBI_ITER;
    const int n_th = (a->n_th < (uint32_t)LVEC_THETA_TERMS) ? (int)a->n_th : LVEC_THETA_TERMS;
    if (mode == LVEC_ATT_MODE_RIGID) {
        l[0] = a->amp[0];
        l[1] = a->amp[1];
        l[2] = a->amp[2];
    } else {
        lvec_real sn, cn, dn, pr, gr = LVEC_R(1.0), gi = LVEC_R(0.0);
        if (mode == LVEC_ATT_MODE_AXISYM) {
            sn = s1;
            cn = c1;
            dn = LVEC_R(1.0);
        } else {
            /* Theta(x + i y): cos 2jx, sin 2jx by rotation from 2x */
            const lvec_real c2 = (c1 - s1) * (c1 + s1);
            const lvec_real s2 = LVEC_R(2.0) * s1 * c1;
            lvec_real cj = c2, sj = s2;
            int j;
            lvec_jacobi_up(a->lk, a->lk1m, n_up, s1, c1, &sn, &cn, &dn);
            for (j = 0; j < n_th; j++) { /* bound: LVEC_THETA_TERMS (n_th) */
                const lvec_real cn2 = cj * c2 - sj * s2;
                gr += a->gam[j] * cj;
                gi += a->del[j] * sj;
                sj = sj * c2 + cj * s2;
                cj = cn2;
            }
        }
        l[0] = a->amp[0] * cn;
        l[1] = a->amp[1] * sn;
        l[2] = a->amp[2] * dn;
        /* W = Theta conj(cn + i r sn), conjugated about the smallest moment */
        pr = a->r * sn;
        wr = gr * cn + gi * pr;
        wi = gi * cn - gr * pr;
        if ((a->flags & LVEC_ATT_F_CMIN) != 0u) {
            wi = -wi;
        }
    }
    zr = cphi * wr - sphi * wi;
    zi = sphi * wr + cphi * wi;
    lvec_half_phasor(zr, zi, lvec_sqrt(zr * zr + zi * zi), &h0, &h1);
    /* (h0, 0, 0, h1) (x) (1 + l_c, l_b, -l_a, 0): the twist after the minimal
     * rotation l -> e_c */
    b0 = LVEC_R(1.0) + l[2];
    q[0] = h0 * b0;
    q[1] = h0 * l[1] + h1 * l[0];
    q[2] = h1 * l[1] - h0 * l[0];
    q[3] = h1 * b0;
}

/*
 * The anchor's phases from its attitude q_BO (unit) at epoch t0 and its l
 * on (a, b, c), lC (lvec_att_setup): x0 from the
 * direction of (l_b / A_b, l_a / A_a) by the inverse Landen steps (only
 * the direction: an l a little off the polhode of D is harmless), and the
 * anchor frame x->q_OF0 = q_BO (x) q_CB* (x) q_LC* (x0, no precession).
 */
static LVEC_COLD void lvec_att_anchor(lvec_attblk *a, lvec_att_aux *x, const lvec_real q_BO[4], lvec_time_t t0)
{
    lvec_real x0 = LVEC_R(0.0), q[4], l[3], tmp[4], sx, cx;
    const lvec_real lc0 = x->lC[0], lc1 = x->lC[1];
    const int mode = lvec_att_mode(a);
    if (mode != LVEC_ATT_MODE_RIGID && a->amp[0] > LVEC_R(0.0) && a->amp[1] != LVEC_R(0.0)) {
        const lvec_real sn = lc1 / a->amp[1], cn = lc0 / a->amp[0];
        if (mode == LVEC_ATT_MODE_AXISYM) {
            x0 = lvec_atan2(sn, cn);
        } else {
            lvec_real kc[LVEC_JACOBI_ITER];
            int n;
            for (n = 0; n < LVEC_JACOBI_ITER; n++) { /* bound: LVEC_JACOBI_ITER */
                /* k'_n = (1 - k_{n+1}) / (1 + k_{n+1}) of lvec_landen */
                kc[n] = a->lk1m[n] / (LVEC_R(1.0) + a->lk[n]);
            }
            x0 = lvec_jacobi_inv(kc, a->lk, sn, cn);
        }
    }
    lvec_sincos(x0, &sx, &cx);
    lvec_att_body(a, sx, cx, LVEC_R(1.0), LVEC_R(0.0), q, l);
    lvec_quat_unit(q);
    lvec_quat_mul_conj(q_BO, a->q_CB, tmp);
    lvec_quat_mul_conj(tmp, q, x->q_OF0);
    lvec_quat_unit(x->q_OF0);
    a->x0 = lvec_sturn_q64(x0 / LVEC_2PI);
    a->t0 = t0;
}

/*
 * The anchor's frame q_OF0 turned by the least rotation that takes its z
 * (the direction of L of the torque-free motion through the anchor's
 * phases) onto l_O (unit): the direction of the L model's anchor. The
 * anchor's x0 comes from the direction of l in the body only, so where the
 * measured l is off the polhode of the attitude's D (with the torque, by
 * the O(eps) offset of the mean actions from the measured ones; in a
 * re-anchor, by the error of the tensor) the polhode's l at x0 is off it
 * by as much. Without the turn the attitude's L would stay that far from
 * lvec's l at every t, and each later re-anchor (which reads l in the body
 * from lvec's l) would slip the polhode phase. With it, q_BO (J omega_B)
 * is along lvec's l to rounding and the other re-anchors carry the
 * attitude unchanged; at the anchor's epoch the prediction is the given
 * attitude turned by that angle. The polhode's l at x0 and the measured
 * one lie in the same quadrant of (a, b) with l_c >= 0, so 1 + u . l_O >= 1
 * (no antipode).
 */
static LVEC_COLD void lvec_att_onto(lvec_att_aux *x, const lvec_real l_O[3])
{
    const lvec_real e_z[3] = {LVEC_R(0.0), LVEC_R(0.0), LVEC_R(1.0)};
    lvec_real u[3], g[4];
    lvec_quat_rotate(x->q_OF0, e_z, u);
    lvec_quat_arc(u, l_O, g);
    lvec_quat_unit(g);
    lvec_quat_mul(g, x->q_OF0, x->q_OF0);
    lvec_quat_unit(x->q_OF0);
}

/*
 * The attitude at polhode phase xq and precession phase pq (Q0.64 turns)
 * in the L frame q_OF = q_T (x) q_OF0 (the anchor's frame carried to t,
 * model/att_frame.c; unnormalised, any non-zero norm): q_BO = q_OF (x) q_LC
 * (x) q_CB, normalised once; omega_B from the body's l on (a, b, c).
 */
static LVEC_HOT void lvec_att_eval(const lvec_attblk *a, uint64_t xq, uint64_t pq, const lvec_real q_OF[4],
                                   lvec_att *out)
{
    const bool rigid = lvec_att_mode(a) == LVEC_ATT_MODE_RIGID;
    lvec_real sx = LVEC_R(0.0), cx = LVEC_R(1.0), sp, cp, q[4], l[3], w_C[3];
    if (!rigid) {
        lvec_sincos_turn(xq, &sx, &cx);
    }
    lvec_sincos_turn(pq, &sp, &cp);
    lvec_att_body(a, sx, cx, cp, sp, q, l);
    lvec_quat_mul(q_OF, q, q);
    lvec_quat_mul(q, a->q_CB, q);
    lvec_quat_unit(q);
    out->q_BO[0] = q[0];
    out->q_BO[1] = q[1];
    out->q_BO[2] = q[2];
    out->q_BO[3] = q[3];
    w_C[0] = a->wl[0] * l[0];
    w_C[1] = a->wl[1] * l[1];
    w_C[2] = a->wl[2] * l[2];
    lvec_quat_unrotate(a->q_CB, w_C, out->omega_B);
    out->phase = rigid ? LVEC_R(0.0) : lvec_wrap_pi(lvec_phase_angle_abs(xq));
}
