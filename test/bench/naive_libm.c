/*
 * naive_libm.c - what a user would write instead of the flight module's
 * kernels: the same closed form (the state's anchor, |Omega|, the
 * rotation in the turning frame), but with newlib's libm (sinf, cosf,
 * atan2f, acosf, sqrtf, fmodf; the double versions in the double build),
 * the mean anomaly as a floating-point product n (t - t_peri), and
 * Newton's method on Kepler's equation from E = M until |dE| < 1e-6
 * (1e-12 in double), at most 50 steps. naive_predict_l stops at l_O (the
 * batch comparison of the host bench, bench_host_prec.c), naive_predict adds
 * the angles (the m4f bench: there is no libm for the RV32 toolchain here).
 * Not accurate at long times in float (the mean anomaly loses digits): it
 * is a cost comparison.
 */
#include <math.h>

#include "bench_case.h"
#include "naive_libm.h"

#if LVEC_DOUBLE
#define SIN sin
#define COS cos
#define ATAN2 atan2
#define ACOS acos
#define SQRT sqrt
#define FMOD fmod
#define POW pow
#define KTOL 1e-12
#else
#define SIN sinf
#define COS cosf
#define ATAN2 atan2f
#define ACOS acosf
#define SQRT sqrtf
#define FMOD fmodf
#define POW powf
#define KTOL 1e-6f
#endif
#define TWO_PI LVEC_R(6.283185307179586)
#define PI_ LVEC_R(3.141592653589793)

static volatile lvec_real sink_angles;

void naive_setup(naive_anchor *a, const lvec_cfg *cfg, const lvec_diagnostics *d)
{
    /* Rodrigues' constants of the anchor, the obvious way (docs/theory.md) */
    const lvec_real k0 = d->kappa0, w = SQRT(LVEC_R(1.0) + k0 * k0);
    const lvec_real wh[3] = {LVEC_R(0.0), LVEC_R(-1.0) / w, k0 / w};
    const lvec_real cn = COS(d->nu0), sn = SIN(d->nu0);
    const lvec_real c0[3] = {d->l0_O[0] * cn - d->l0_O[2] * sn, d->l0_O[1], d->l0_O[0] * sn + d->l0_O[2] * cn};
    const lvec_real dd = wh[0] * c0[0] + wh[1] * c0[1] + wh[2] * c0[2];
    for (int i = 0; i < 3; i++) {
        a->cA[i] = wh[i] * dd;
        a->cB[i] = c0[i] - a->cA[i];
    }
    a->cC[0] = wh[1] * c0[2] - wh[2] * c0[1];
    a->cC[1] = wh[2] * c0[0] - wh[0] * c0[2];
    a->cC[2] = wh[0] * c0[1] - wh[1] * c0[0];
    a->w_mag = w;
    a->nu0 = d->nu0;
    a->rev0 = d->rev0;
    a->e = cfg->e;
    a->p = cfg->p;
    a->t_peri = cfg->t_peri;
    a->n = (cfg->period_ns != 0u) ? TWO_PI / ((lvec_real)cfg->period_ns * LVEC_R(1.0e-6))
                                  : SQRT(cfg->mu / (cfg->p * cfg->p * cfg->p)) *
                                        POW(LVEC_R(1.0) - cfg->e * cfg->e, LVEC_R(1.5)) * LVEC_R(1.0e-3);
}

void naive_predict_l(const naive_anchor *st, lvec_time_t t, lvec_out *out, lvec_real c[3])
{
    lvec_real n = st->n; /* mean motion [rad/ms] */
    lvec_real Mt = n * (lvec_real)(t - st->t_peri);
    lvec_real rev = (lvec_real)(int32_t)((Mt + PI_) / TWO_PI - (Mt + PI_ < LVEC_R(0.0) ? LVEC_R(1.0) : LVEC_R(0.0)));
    lvec_real M = FMOD(Mt, TWO_PI), E, nu, cn, sn, phi, cp, sp, e = st->e;
    if (M >= PI_) {
        M -= TWO_PI;
    } else if (M < -PI_) {
        M += TWO_PI;
    }
    E = M;
    for (int i = 0; i < 50; i++) {
        lvec_real dE = (E - e * SIN(E) - M) / (LVEC_R(1.0) - e * COS(E));
        E -= dE;
        if (dE < KTOL && dE > -KTOL) {
            break;
        }
    }
    nu = LVEC_R(2.0) * ATAN2(SQRT(LVEC_R(1.0) + e) * SIN(LVEC_R(0.5) * E),
                             SQRT(LVEC_R(1.0) - e) * COS(LVEC_R(0.5) * E));
    cn = COS(nu);
    sn = SIN(nu);
    phi = st->w_mag * (nu + TWO_PI * (rev - (lvec_real)st->rev0) - st->nu0);
    cp = COS(phi);
    sp = SIN(phi);
    for (int i = 0; i < 3; i++) {
        c[i] = st->cA[i] + st->cB[i] * cp + st->cC[i] * sp;
    }
    out->l_O[0] = c[0] * cn + c[2] * sn;
    out->l_O[1] = c[1];
    out->l_O[2] = c[2] * cn - c[0] * sn;
    out->nu_frac = nu;
    out->rev = (int32_t)rev;
    out->nu = TWO_PI * rev + nu;
    out->R = st->p / (LVEC_R(1.0) + e * cn);
}

void naive_predict(const naive_anchor *st, lvec_time_t t, lvec_out *out)
{
    lvec_real c[3], rho, sigma, chi, eps_L;
    naive_predict_l(st, t, out, c);
    rho = ACOS(out->l_O[1]);
    sigma = ATAN2(out->l_O[0], out->l_O[2]);
    chi = sigma - out->nu_frac;
    if (chi >= PI_) {
        chi -= TWO_PI;
    } else if (chi < -PI_) {
        chi += TWO_PI;
    }
    eps_L = ACOS(c[2]);
    sink_angles = rho + sigma + chi + eps_L; /* the angles, as the flight module's predict_angles gives */
}
