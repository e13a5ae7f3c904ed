/*
 * model/validity.c - when the averaged theory can be trusted: the validity
 * indicators of an anchor, its class (LVEC_VALID, LVEC_DEGRADED,
 * LVEC_INVALID) with the reasons, and the constants of the error bound
 *   err_bound = c0 + c1 |nu - nu_anchor|   [rad]
 * that every prediction reports (docs/validity.md gives the evidence for
 * each constant and law; sim_host/validity_ref.c is the independent double
 * reference of the study these values are checked against).
 *
 * Computed once per build (init, re-anchor, restore) from what the module
 * knows: the principal moments and the torque axis on them (the build's
 * principal frame, formed once), |L|, D, the polhode's t_nut, F and 1 - k^2,
 * the torque coefficients, the orbit and kappa.
 *
 * Domain of the calibration: the study's bodies have the torque axis k on a
 * principal axis (k = body z of principal body axes, any ordering of the
 * moments). Here k_P is taken as on a principal axis when its components off
 * that axis are within LVEC_VAL_AXIS_TOL (a rounding allowance of the
 * principal frame, not a calibrated margin); that axis plays body z. For any
 * other k the indicators are formed about the principal axis nearest k, the
 * class is at least LVEC_DEGRADED with LVEC_VAL_R_DOMAIN, and the bound is
 * the trivial c0 = pi, c1 = 0 (no calibrated bound exists there).
 *
 * Every intermediate stays finite over the whole input domain (the module's
 * FP-trap tests): the ratios and products of unbounded quantities saturate
 * at LVEC_VAL_BIG.
 */

/* Constants of the study (docs/validity.md; the same values as sim_host/validity_ref.h). */
#define LVEC_VAL_DN_AX LVEC_R(0.55) /* axial wobble per unit amplitude, dn */
#define LVEC_VAL_CN_AX LVEC_R(1.0)  /* ... cn and sn */
#define LVEC_VAL_C0 LVEC_R(1.5)     /* c0 = C0 W + NUM0 u */
#define LVEC_VAL_C1 LVEC_R(0.25)    /* c1 = C1 S + NUM1 u (|kappa0| + |kappa1|)^2 */
#define LVEC_VAL_LAG LVEC_R(2.0)    /* weight of the lag term in S */
#define LVEC_VAL_NUM0 LVEC_R(16.0)
#define LVEC_VAL_NUM1 LVEC_R(4.0)
#define LVEC_VAL_H_REF LVEC_R(5.0) /* [orbits] horizon the class speaks for */
#define LVEC_VAL_B_EPS LVEC_R(20.0) /* VALID: bound over H_REF orbits <= B_EPS eps ... */
#define LVEC_VAL_B_ABS LVEC_R(0.05) /* ... and <= B_ABS [rad] */
#define LVEC_VAL_EPS_DEG LVEC_R(0.02)
#define LVEC_VAL_EPS_INV LVEC_R(0.1)
#define LVEC_VAL_NUT_DEG LVEC_R(0.05)
#define LVEC_VAL_NUT_INV LVEC_R(0.5)
#define LVEC_VAL_SEP_DEG LVEC_R(3.0)
#define LVEC_VAL_SEP_INV LVEC_R(1.0)
#define LVEC_VAL_W_INV LVEC_R(0.3) /* [rad] */
/* Largest |k_P| component off the chosen principal axis taken as on it. */
#define LVEC_VAL_AXIS_TOL LVEC_R(1.0e-4)
/* "No limit", and where the ratios and products saturate (fits float). */
#define LVEC_VAL_BIG LVEC_R(1.0e30)
#define LVEC_VAL_IBIG LVEC_R(1.0e-30)
/* Iterations of lvec_val_mean_inv: <= 10 measured in double down to 1 - k^2 = 1e-12. */
#define LVEC_VAL_MEAN_ITER 12
#if LVEC_DOUBLE
#define LVEC_VAL_MEANTOL LVEC_R(1.0e-17)
#else
#define LVEC_VAL_MEANTOL LVEC_R(3.0e-8)
#endif

/* x / y for x, y >= 0, LVEC_VAL_BIG where it would exceed it (and for 0 / 0: no limit). */
static lvec_real lvec_val_div(lvec_real x, lvec_real y)
{
    return (y > x * LVEC_VAL_IBIG) ? x / y : LVEC_VAL_BIG;
}

/* x y for 0 <= x <= LVEC_VAL_BIG, 0 <= y < 1e8 LVEC_VAL_BIG, LVEC_VAL_BIG where it would exceed
 * it: the test (x / LVEC_VAL_BIG) y <= 1 cannot overflow (and where x / LVEC_VAL_BIG underflows,
 * x y is far below the limit). */
static lvec_real lvec_val_mul(lvec_real x, lvec_real y)
{
    return (x * LVEC_VAL_IBIG * y <= LVEC_R(1.0)) ? x * y : LVEC_VAL_BIG;
}

static lvec_real lvec_val_max(lvec_real x, lvec_real y) { return (x > y) ? x : y; }
static lvec_real lvec_val_min(lvec_real x, lvec_real y) { return (x < y) ? x : y; }

/*
 * <1/(1 + Q sn^2(u|m))> over a period, m1 = 1 - m in (0, 1], Q >= 0: Pi(-Q|m)/K(m) by the
 * Gauss transformation (docs/validity.md): 1 - Q S, S = sum_n (prod_{j<n} e_j) / (2 p_n^2),
 * e_n = (p_n^2 - q_n^2) / (8 p_n^2), q_n = a_n b_n / p_n, p_{n+1} = (p_n + q_n) / 2, (a, b)
 * the AGM of (1, sqrt(m1)), p_0 = sqrt(1 + Q).
 */
static lvec_real lvec_val_mean_inv(lvec_real Q, lvec_real m1)
{
    lvec_real a = LVEC_R(1.0), b = lvec_sqrt(m1), p = lvec_sqrt(LVEC_R(1.0) + Q);
    lvec_real hprod = LVEC_R(0.5), S = LVEC_R(0.0); /* hprod: prod_{j<n} e_j / 2 (exact halves) */
    int n;
    for (n = 0; n < LVEC_VAL_MEAN_ITER; n++) { /* bound: LVEC_VAL_MEAN_ITER */
        const lvec_real ip2 = LVEC_R(1.0) / (p * p), q = a * b / p, term = hprod * ip2;
        const lvec_real en = (p * p - q * q) * ip2 * LVEC_R(0.125);
        lvec_real an;
        S += term;
        /* the next term is term e_n (p_n / p_{n+1})^2 <= 4 term e_n (p_{n+1} >= p_n / 2), and
         * the ones after it shrink faster still: stop when 4 term e_n <= tol S */
        if (term * en <= (LVEC_R(0.25) * LVEC_VAL_MEANTOL) * S) {
            break;
        }
        hprod *= en;
        p = LVEC_R(0.5) * (p + q);
        an = LVEC_R(0.5) * (a + b);
        b = lvec_sqrt(a * b);
        a = an;
    }
    return LVEC_R(1.0) - Q * S;
}

/* The working values of one evaluation. */
typedef struct {
    lvec_real I1, I2, I3;      /* [kg m^2] sorted moments */
    lvec_real L, D;            /* [kg m^2/s], [kg m^2] (D clamped to [I1, I3]) */
    lvec_real ws;              /* [rad/s] |L| / I3 */
    lvec_real A0, A1, rate;    /* [rad/s] torque rates at perihelion: a0, a1 and their sum */
    lvec_real fl;              /* [rad/s] orbit rate at perihelion: the detuning floor; over the
                                * domain (mu >= 1e-6, p <= 1e15) >= 3.1e-26, so x / max(d, fl) for
                                * x <= 1 stays below LVEC_VAL_BIG: a plain division */
    lvec_real wp, wn;          /* [rad/s] precession and nutation rates (wn 0: none) */
    lvec_real tr0, tr1, ax0, ax1, rs0, rs1; /* [s] lines per unit torque rate, a0 and a1 */
    uint32_t zs;               /* sorted position of k's axis (ties low) */
    int form;                  /* -1 l fixed in the body, 0 dn (k circulates), 1 cn, 2 sn */
} lvec_val_work;

/* The principal axis nearest k (largest |k_i|, the first of equals): the sorted moments (three
 * compare-exchanges) and that axis's sorted position (ties low) into w; true if k lies on it. */
static bool lvec_val_axis(const lvec_real I_P[3], const lvec_real k_P[3], lvec_val_work *w)
{
    const lvec_real a0 = lvec_abs(k_P[0]), a1 = lvec_abs(k_P[1]), a2 = lvec_abs(k_P[2]);
    lvec_real a, b, c, t, off;
    if (a0 > a1 && a0 > a2) {
        a = I_P[1];
        b = I_P[2];
        c = I_P[0];
        off = lvec_val_max(a1, a2);
    } else if (a1 > a2) {
        a = I_P[2];
        b = I_P[0];
        c = I_P[1];
        off = lvec_val_max(a2, a0);
    } else {
        a = I_P[0];
        b = I_P[1];
        c = I_P[2];
        off = lvec_val_max(a0, a1);
    }
    /* c: the moment of k's axis; a <= b the other two, then c's sorted place (ties low) */
    if (a > b) { t = a; a = b; b = t; }
    if (c <= a) {
        w->zs = 0u;
        w->I1 = c;
        w->I2 = a;
        w->I3 = b;
    } else if (c <= b) {
        w->zs = 1u;
        w->I1 = a;
        w->I2 = c;
        w->I3 = b;
    } else {
        w->zs = 2u;
        w->I1 = a;
        w->I2 = b;
        w->I3 = c;
    }
    return off <= LVEC_VAL_AXIS_TOL;
}

/* l fixed in the body (sphere, pure spin, on an equal pair): rigid rotation about l, one line.
 * D clamped to [I1, I3] (the polhode snaps a D outside by rounding). */
static void lvec_val_fixed(lvec_real F, lvec_val_work *w)
{
    const lvec_real c = lvec_abs(F), sn = lvec_sqrt(lvec_val_max(LVEC_R(0.0), LVEC_R(1.0) - c * c));
    w->D = lvec_val_min(lvec_val_max(w->D, w->I1), w->I3);
    w->wp = w->L / w->D;
    w->wn = LVEC_R(0.0);
    w->form = -1;
    w->tr0 = sn / w->wp;
    w->tr1 = (c * sn + LVEC_R(0.5) * sn * sn) / w->wp;
    w->ax0 = LVEC_R(0.0);
    w->rs0 = LVEC_R(0.0);
}

/* l fixed in the body with D on an equal pair of moments (the polhode's snap: sep = 0, not a
 * sphere), k one of the pair, under a torque: l is not held there. Any l in the plane of the
 * pair is a rigid spin, and off it l circulates about the odd axis at a rate proportional to
 * its component along that axis (0 on the plane), sweeping l.k through +-1: the torque's own
 * drift of l in the body (along l x k, out of the plane) starts a nutation with omega_n -> 0
 * and amplitude 1, eps_ax = rate / omega_n unbounded. With k the odd axis (l.k = 0 held) or
 * a sphere (l.k held by the drift itself) the fixed l holds. */
static bool lvec_val_neutral(lvec_real sep, const lvec_val_work *w)
{
    const uint32_t zpair = (w->I1 == w->I2) ? 0u : 1u; /* k's sorted position in the pair (ties low) */
    return sep == LVEC_R(0.0) && w->I1 < w->I3 && (w->I1 == w->I2 || w->I2 == w->I3) && w->zs == zpair &&
           w->rate > LVEC_R(0.0);
}

/* The geometry of a circulating polhode: circulation axis c (Ic), the other end axis (Io). */
typedef struct {
    lvec_real Ic, Io, dc, dof, ecm, eom, d2, e31, m1, Q;
} lvec_val_circ;

/* The lines of the dn form (k circulates: l.k = a dn): the transverse lines wp + j wn, the
 * axial wobble, and the nearest resonant lines wp - j wn (j = 1..3) and, with a1, 2 wp - j wn
 * (j = 1..5): within each family the bound is the same, so the largest is at the integer j
 * nearest wp/wn (2 wp/wn), clipped to the family's range. The a1 lines only where the a1 rate
 * is not zero (else they stay 0: they would be multiplied by 0). The resonant lines divide
 * numerators <= 1 by at least the orbit rate: no saturation (lvec_val_work). Returns the
 * smallest detuning. */
static lvec_real lvec_val_dn(const lvec_val_circ *g, lvec_val_work *w)
{
    const lvec_real a2 = lvec_val_min((g->Ic / w->D) * (g->dof / g->e31), LVEC_R(1.0));
    const lvec_real a = lvec_sqrt(a2), sm1 = lvec_sqrt(g->m1);
    /* a2 <= 1 and m1 <= 1: both differences are >= 0 as rounded */
    const lvec_real smax = lvec_sqrt(LVEC_R(1.0) - a2 * g->m1);
    const lvec_real smin = lvec_sqrt(LVEC_R(1.0) - a2);
    const lvec_real psi = lvec_val_div(LVEC_R(0.5) * w->L * lvec_abs(LVEC_R(1.0) / g->Io - LVEC_R(1.0) / g->Ic) *
                                           (g->Q / (LVEC_R(1.0) + g->Q)), w->wn);
    /* smax <= 1: smax psi <= psi <= LVEC_VAL_BIG, a plain product */
    const lvec_real x1 = lvec_val_min(LVEC_R(1.0), LVEC_R(0.5) * (smax * psi + LVEC_R(0.5) * (smax - smin)));
    const lvec_real rr = lvec_val_div(w->wp, w->wn);
    const lvec_real h1 = rr + LVEC_R(0.5); /* rounded below */
    lvec_real d, dfl, jr1 = LVEC_R(3.0);
    if (rr < LVEC_R(3.5)) {
        jr1 = lvec_val_max(LVEC_R(1.0), (lvec_real)(int32_t)h1);
    }
    d = lvec_abs(w->wp - jr1 * w->wn);
    dfl = lvec_val_max(d, w->fl);
    w->tr0 = smax / w->wp;
    w->ax0 = lvec_val_div(LVEC_VAL_DN_AX * a * (LVEC_R(1.0) - sm1), w->wn);
    w->rs0 = x1 / dfl;
    if (w->A1 > LVEC_R(0.0)) {
        const lvec_real h2 = LVEC_R(2.0) * rr + LVEC_R(0.5); /* rounded below */
        lvec_real e, jr2 = LVEC_R(5.0);
        if (rr < LVEC_R(2.75)) {
            jr2 = lvec_val_max(LVEC_R(1.0), (lvec_real)(int32_t)h2);
        }
        e = lvec_abs(LVEC_R(2.0) * w->wp - jr2 * w->wn);
        w->tr1 = (a * smax + LVEC_R(0.5) * smax * smax) / w->wp;
        w->ax1 = lvec_val_div(LVEC_VAL_DN_AX * LVEC_R(0.5) * a2 * (LVEC_R(1.0) - g->m1), w->wn);
        w->rs1 = lvec_val_max((a * x1) / dfl, lvec_val_min(LVEC_R(1.0), LVEC_R(2.0) * x1) / lvec_val_max(e, w->fl));
        d = lvec_val_min(d, LVEC_R(0.5) * e);
    }
    return d;
}

/* The lines of the F = 0 forms (l.k = a cn or a sn: odd lines of wn): k's transverse lines
 * wp + j wn, j odd; k k^T's lines: l.k g at wp + even j wn, g^2 at 2 wp + even j wn (the a1
 * lines, only where the a1 rate is not zero; the resonant lines as in lvec_val_dn).
 * Returns the smallest detuning. */
static lvec_real lvec_val_cnsn(const lvec_val_circ *g, lvec_val_work *w)
{
    const lvec_real wp = w->wp, wn = w->wn, fl = w->fl;
    const lvec_real d1 = lvec_abs(wp - wn), d3 = lvec_abs(wp - LVEC_R(3.0) * wn);
    const lvec_real a2 = lvec_val_min((w->form == 1) ? (g->Io / w->D) * (g->dc / g->e31)
                                                     : (w->I2 / w->D) * (g->dc / g->ecm),
                                      LVEC_R(1.0));
    const lvec_real a = lvec_sqrt(a2);
    lvec_real dmin = lvec_val_min(d1, d3);
    w->tr0 = LVEC_R(1.0) / (wp + wn);
    w->ax0 = lvec_val_div(LVEC_VAL_CN_AX * a, wn);
    w->rs0 = lvec_val_max(LVEC_R(1.0) / lvec_val_max(d1, fl), LVEC_R(0.2) / lvec_val_max(d3, fl));
    if (w->A1 > LVEC_R(0.0)) {
        const lvec_real d2l = lvec_abs(wp - LVEC_R(2.0) * wn);
        const lvec_real e2 = lvec_abs(LVEC_R(2.0) * wp - LVEC_R(2.0) * wn), e4 = lvec_abs(LVEC_R(2.0) * wp - LVEC_R(4.0) * wn);
        w->tr1 = LVEC_R(0.5) * a * (LVEC_R(1.0) / wp + LVEC_R(1.0) / (wp + LVEC_R(2.0) * wn)) + LVEC_R(0.25) / wp +
                 LVEC_R(1.0) / (LVEC_R(2.0) * wp + LVEC_R(2.0) * wn);
        w->ax1 = lvec_val_div(LVEC_VAL_CN_AX * LVEC_R(0.25) * a2, wn);
        w->rs1 = lvec_val_max((LVEC_R(0.5) * a) / lvec_val_max(d2l, fl),
                              lvec_val_max(LVEC_R(1.0) / lvec_val_max(e2, fl), LVEC_R(0.4) / lvec_val_max(e4, fl)));
        dmin = lvec_val_min(dmin, lvec_val_min(d2l, LVEC_R(0.5) * lvec_val_min(e2, e4)));
    }
    return dmin;
}

/* Distance to the separatrix in units of the torque's excursion of D over the motion:
 * dD/dt = 2 D A e_r.(k x u), u_i = l_i (1 - D/I_i): a fast part (|u| <= max |1 - D/I|, lines
 * near wp) and a slow part along l, 2 D^2 A (1/I_x - 1/I_y) l_x l_y (e_r.l), at the nutation
 * frequency; x, y the axes other than k's, a_x, a_y the amplitudes of l along them. */
static lvec_real lvec_val_sep(const lvec_val_circ *g, const lvec_val_work *w)
{
    const lvec_real I1 = w->I1, I2 = w->I2, I3 = w->I3, D = w->D;
    const lvec_real sA = (I1 / D) * ((I3 - D) / g->e31), sB = (I3 / D) * ((D - I1) / g->e31);
    const lvec_real sM = (I2 / D) * (g->dc / g->ecm);
    const lvec_real sx = (w->zs == 0u) ? sM : sA, sy = (w->zs == 2u) ? sM : sB;
    const lvec_real Ix = (w->zs == 0u) ? I2 : I1, Iy = (w->zs == 2u) ? I2 : I3;
    const lvec_real axy = lvec_sqrt(lvec_val_min(LVEC_R(1.0), sx) * lvec_val_min(LVEC_R(1.0), sy));
    const lvec_real umax = lvec_val_max(LVEC_R(1.0) - D / I3, D / I1 - LVEC_R(1.0)); /* D < I3 */
    const lvec_real slow = lvec_val_div(D * lvec_abs(LVEC_R(1.0) / Ix - LVEC_R(1.0) / Iy) * axy, w->wn);
    if (I2 == I1 || I2 == I3) {
        return LVEC_VAL_BIG; /* two equal moments: no separatrix to cross (as the module's flag) */
    }
    /* d2 / dD as (d2 / 2D) / (rate (umax/wp + slow)): d2 / 2D < I3 / I1 <= 1e15 */
    return lvec_val_div(g->d2 / (LVEC_R(2.0) * D), lvec_val_mul(w->rate, umax / w->wp + slow));
}

/* A circulating polhode (I1 < D < I3, t_nut > 0): precession, nutation, lines, separatrix
 * (eps_nut, res and sep_margin into the model block). m1 = 1 - k^2 is the polhode's own (the
 * same moments, D and formula). */
static void lvec_val_circulating(lvec_real t_nut, lvec_real m1, lvec_val_work *w, lvec_model *m)
{
    const bool amax = w->D > w->I2;
    const uint32_t c = amax ? 2u : 0u;
    lvec_val_circ g;
    lvec_real dmin;
    g.Ic = amax ? w->I3 : w->I1;
    g.Io = amax ? w->I1 : w->I3;
    g.dc = amax ? w->I3 - w->D : w->D - w->I1;
    g.dof = amax ? w->D - w->I1 : w->I3 - w->D;
    g.ecm = amax ? w->I3 - w->I2 : w->I2 - w->I1;
    g.eom = amax ? w->I2 - w->I1 : w->I3 - w->I2;
    g.d2 = lvec_abs(w->D - w->I2);
    g.e31 = w->I3 - w->I1;
    /* d2 > 0 (D = I2 is the separatrix, handled by the caller), dof > 0 and ecm > 0 (an equal
     * pair at the circulation end would put D at the end point, l fixed in the body): the
     * polhode's m1 = (d2 / dof) (e31 / ecm), at most 1 */
    g.m1 = m1;
    g.Q = (g.Ic / g.Io) * (g.eom / g.ecm);
    /* t_nut = pi (or 2 pi) / (agm |L| beta), agm <= 1, |L| <= 1.8e12, beta <= 1/I1 <= 1e6 over
     * the domain: wn = 2 pi / t_nut <= 3.6e18, a plain division */
    w->wn = LVEC_2PI / t_nut;
    w->wp = w->L / g.Ic + w->L * (LVEC_R(1.0) / g.Io - LVEC_R(1.0) / g.Ic) * lvec_val_mean_inv(g.Q, g.m1);
    /* between |L|/Imax and |L|/Imin, also where the sum cancels in rounding (Imax/Imin ~ 1/eps) */
    w->wp = lvec_val_min(lvec_val_max(w->wp, w->ws), w->L / w->I1);
    m->eps_nut = lvec_val_div(w->fl, w->wn);
    if (w->zs == c) {
        w->form = 0;
    } else {
        w->form = (w->zs == 2u - c) ? 1 : 2;
    }
    dmin = (w->form == 0) ? lvec_val_dn(&g, w) : lvec_val_cnsn(&g, w);
    m->res = dmin / w->wp;
    m->sep_margin = lvec_val_sep(&g, w);
}

/* The largest of the three wobble terms names the wobble's reason. */
static uint32_t lvec_val_wobble(lvec_real eps_tr, lvec_real eps_ax, lvec_real eps_res)
{
    return (eps_res > eps_ax && eps_res > eps_tr) ? LVEC_VAL_R_RESONANCE
                                                  : ((eps_ax > eps_tr) ? LVEC_VAL_R_SLOWNUT : LVEC_VAL_R_TORQUE);
}

/* The class from the indicators (the model block's, c0 and c1 in the core; eps_tr, eps_ax the
 * transverse and axial wobble): INVALID where an assumption fails outright, DEGRADED where it
 * holds only marginally or the bound over LVEC_VAL_H_REF orbits exceeds the first-order scale.
 * Into m->reasons (added to the bits already there) and m->validity. Each INVALID threshold
 * lies beyond its DEGRADED one, so it is tested only where that one holds. */
static void lvec_val_class(lvec_real eps_tr, lvec_real eps_ax, const lvec_core *core, lvec_model *m)
{
    const lvec_real h = LVEC_2PI * LVEC_VAL_H_REF, eps = lvec_val_max(m->eps_torque, m->eps_orbit);
    const lvec_real lim = lvec_val_min(LVEC_VAL_B_EPS * eps, LVEC_VAL_B_ABS);
    const bool wide = m->W > LVEC_VAL_W_INV, over = core->c0 + core->c1 * h > lim;
    uint32_t inv = 0u, deg = 0u;
    if (m->eps_torque > LVEC_VAL_EPS_DEG) {
        deg |= LVEC_VAL_R_TORQUE;
        inv |= (m->eps_torque > LVEC_VAL_EPS_INV) ? LVEC_VAL_R_TORQUE : 0u;
    }
    if (m->eps_orbit > LVEC_VAL_EPS_DEG) {
        deg |= LVEC_VAL_R_ORBIT;
        inv |= (m->eps_orbit > LVEC_VAL_EPS_INV) ? LVEC_VAL_R_ORBIT : 0u;
    }
    if (m->eps_nut > LVEC_VAL_NUT_DEG) {
        deg |= LVEC_VAL_R_NUTATION;
        inv |= (m->eps_nut > LVEC_VAL_NUT_INV) ? LVEC_VAL_R_NUTATION : 0u;
    }
    if (m->sep_margin < LVEC_VAL_SEP_DEG) {
        deg |= LVEC_VAL_R_SEPARATRIX;
        inv |= (m->sep_margin < LVEC_VAL_SEP_INV) ? LVEC_VAL_R_SEPARATRIX : 0u;
    }
    if (wide || over) {
        const uint32_t wob = lvec_val_wobble(eps_tr, eps_ax, m->eps_res);
        inv |= wide ? wob : 0u;
        if (over) {
            /* the bound outgrows the first-order scale: blame the larger of its two parts, and
             * within the wobble the largest of its three lines */
            deg |= (core->c1 * h > core->c0) ? LVEC_VAL_R_SECULAR : wob;
        }
    }
    m->reasons |= inv | deg;
    if (inv != 0u) {
        m->validity = (uint32_t)LVEC_INVALID;
    } else if (m->reasons != 0u) {
        m->validity = (uint32_t)LVEC_DEGRADED;
    } else {
        m->validity = (uint32_t)LVEC_VALID;
    }
}

/*
 * Indicators, class, reasons and the bound's constants of an anchor, written into the blocks
 * of the state s being built (the build calls this after its last check: nothing can fail
 * after it): c0, c1 into the core, the indicators, class and reasons into the model block's
 * telemetry. Inputs checked by the build: the anchor's |L| and D (pr), and of its checks (b)
 * the principal frame I_P, k_P (moments in the domain), the polhode averages on it (t_nut, F,
 * m1 = 1 - k^2), the torque the build uses (a0, a1: cfg's, or the estimator's in its place)
 * and its kappa; cfg checked, its orbit used (cfg may be the model block's own copy: it is
 * read before any write). pr and b do not point into s.
 */
static LVEC_COLD void lvec_validity_of(const lvec_cfg *cfg, const lvec_prim *pr, const lvec_build_in *b,
                                       lvec_state_impl *s)
{
    const lvec_real a0 = b->a0, a1 = b->a1;
    const lvec_real *I_P = b->I_P, *k_P = b->k_P;
    const lvec_real L = pr->L, D = pr->D, t_nut = b->ph.t_nut;
    const lvec_real kk = lvec_abs(b->kap.k0) + lvec_abs(b->kap.k1);
    lvec_core *core = &s->core;
    lvec_model *m = &s->model;
    lvec_val_work w;
    lvec_real g, eps_tr, eps_ax, eps_res;
    uint32_t nob = 0u; /* the reason where no bound is formed */
    const bool on_axis = lvec_val_axis(I_P, k_P, &w);
    const lvec_real rp = cfg->p / (LVEC_R(1.0) + cfg->e);
    w.L = L;
    w.D = D;
    /* orbit and torque at perihelion */
    g = cfg->r0 / rp;
    w.fl = (lvec_sqrt(cfg->mu / cfg->p) / cfg->p) * ((LVEC_R(1.0) + cfg->e) * (LVEC_R(1.0) + cfg->e));
    /* |a| <= 1e3 and g <= 2e15 over the domain: |a| g g < 4e33 is finite, the ratio saturates */
    w.A0 = lvec_val_div(lvec_abs(a0) * g * g, L);
    w.A1 = (a1 != LVEC_R(0.0)) ? lvec_val_div(lvec_abs(a1) * g * g, L) : LVEC_R(0.0);
    w.rate = lvec_val_min(w.A0 + w.A1, LVEC_VAL_BIG);
    /* over the spin rate |L|/I3 (>= 1e-18 over the domain) */
    w.ws = L / w.I3;
    m->eps_torque = lvec_val_div(w.rate, w.ws);
    m->eps_orbit = lvec_val_div(w.fl, w.ws);
    w.tr1 = LVEC_R(0.0);
    w.ax1 = LVEC_R(0.0);
    w.rs1 = LVEC_R(0.0);
    m->reasons = on_axis ? 0u : LVEC_VAL_R_DOMAIN;
    /* the polhode sets t_nut > 0 only where l circulates with D strictly inside (I1, I3), not
     * snapped and not on the separatrix (model/polhode.c): there D is the caller's D. The a1
     * lines start at 0 (each form writes them only where A1 > 0); the a0 lines and the rest
     * are written by each case. */
    if (t_nut > LVEC_R(0.0)) {
        lvec_val_circulating(t_nut, b->ph.m1, &w, m);
    } else {
        m->eps_nut = LVEC_R(0.0);
        m->res = LVEC_R(1.0);
        m->sep_margin = LVEC_VAL_BIG;
        if (w.I1 < w.I2 && w.I2 < w.I3 && w.D == w.I2) {
            nob = LVEC_VAL_R_SEPARATRIX; /* on the separatrix (lvec_regime SEPARATRIX) */
            m->sep_margin = LVEC_R(0.0);
        } else if (lvec_val_neutral(b->ph.sep, &w)) {
            nob = LVEC_VAL_R_SLOWNUT;
        } else {
            lvec_val_fixed(b->ph.F, &w);
        }
    }
    if (nob != 0u) {
        /* the averaged theory does not hold, no bound */
        m->eps_res = LVEC_R(0.0);
        m->W = LVEC_R(0.0);
        m->S = LVEC_R(0.0);
        core->c0 = LVEC_PI;
        core->c1 = LVEC_R(0.0);
        m->reasons |= nob;
        m->validity = (uint32_t)LVEC_INVALID;
        return;
    }
    eps_tr = lvec_val_mul(w.A0, w.tr0);
    eps_ax = lvec_val_mul(w.A0, w.ax0);
    eps_res = lvec_val_mul(w.A0, w.rs0);
    if (w.A1 > LVEC_R(0.0)) { /* else the a1 terms are 0 */
        eps_tr += lvec_val_mul(w.A1, w.tr1);
        eps_ax += lvec_val_mul(w.A1, w.ax1);
        eps_res += lvec_val_mul(w.A1, w.rs1);
    }
    m->eps_res = eps_res;
    m->W = eps_tr + eps_ax + eps_res;
    /* secular strength: the lag of the body behind the moving L and the near-resonant lines
     * (every form); for F = 0 the nutation lines and the torque's tilt of l in the body */
    m->S = lvec_val_mul(lvec_val_div(w.rate, w.fl),
                        LVEC_VAL_LAG * lvec_val_div(w.rate, w.wp) + eps_res +
                            ((w.form > 0) ? eps_ax + lvec_val_div(w.rate, w.wn) : LVEC_R(0.0)));
    /* with the module's own rounding (docs/accuracy.md) */
    core->c0 = lvec_val_min(LVEC_VAL_C0 * m->W + LVEC_VAL_NUM0 * (LVEC_R(0.5) * LVEC_EPS), LVEC_VAL_BIG);
    core->c1 = lvec_val_min(LVEC_VAL_C1 * m->S + LVEC_VAL_NUM1 * (LVEC_R(0.5) * LVEC_EPS) * kk * kk, LVEC_VAL_BIG);
    lvec_val_class(eps_tr, eps_ax, core, m);
    if (!on_axis) {
        /* outside the calibrated domain: no bound is claimed */
        core->c0 = LVEC_PI;
        core->c1 = LVEC_R(0.0);
        m->validity = (m->validity == (uint32_t)LVEC_INVALID) ? m->validity : (uint32_t)LVEC_DEGRADED;
    }
}
