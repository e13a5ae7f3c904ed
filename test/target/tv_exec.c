/*
 * tv_exec.c - run one test-vector operation (tv.h) on the flight API of
 * this build's precision and report the results in doubles. Compiled once
 * per precision (tv_exec_f32, tv_exec_f64); the host generator links both,
 * a target test image links the one of its build.
 *
 * The executor owns the current state (a file-scope object: this is test
 * code, not flight code). Before every call the output objects are filled
 * with a byte pattern and the state is copied; after a call that did not
 * return LVEC_OK, res->unchanged tells whether all of them are still
 * byte-for-byte as they were (the API's contract).
 */
#include "lvec_short.h"
#include "tv.h"

double sqrt(double x); /* libm on the host, port/common/tgt_sqrt.c on the targets */

static lvec_state cur;
static lvec_state snap;

#define PAT 0xA5u

static void fill(void *p, unsigned n)
{
    unsigned char *b = p;
    for (unsigned i = 0; i < n; i++) {
        b[i] = (unsigned char)PAT;
    }
}

static int is_pat(const void *p, unsigned n)
{
    const unsigned char *b = p;
    for (unsigned i = 0; i < n; i++) {
        if (b[i] != (unsigned char)PAT) {
            return 0;
        }
    }
    return 1;
}

static int same(const void *a, const void *b, unsigned n)
{
    const unsigned char *x = a, *y = b;
    for (unsigned i = 0; i < n; i++) {
        if (x[i] != y[i]) {
            return 0;
        }
    }
    return 1;
}

static void state_res(const lvec_state *s, tv_res *res)
{
    double *r = res->r;
    r[TV_ST_F] = (double)s->F;
    r[TV_ST_G] = (double)s->G;
    r[TV_ST_K2] = (double)s->k2;
    r[TV_ST_SEP] = (double)s->sep;
    r[TV_ST_TNUT] = (double)s->t_nut;
    r[TV_ST_KAPPA0] = (double)s->kappa0;
    r[TV_ST_WMAG] = (double)s->w_mag;
    r[TV_ST_WM1] = (double)s->w_m1;
    r[TV_ST_L] = (double)s->L;
    r[TV_ST_D] = (double)s->D;
    r[TV_ST_KSCALE] = (double)s->kscale;
    r[TV_ST_SQ1PE] = (double)s->sq1pe;
    r[TV_ST_SQ1ME] = (double)s->sq1me;
    r[TV_ST_NU0] = (double)s->nu0;
    for (int i = 0; i < 3; i++) {
        r[TV_ST_WHAT + i] = (double)s->w_hat[i];
        r[TV_ST_CA + i] = (double)s->cA[i];
        r[TV_ST_CB + i] = (double)s->cB[i];
        r[TV_ST_CC + i] = (double)s->cC[i];
    }
    res->nr = TV_ST_END;
    res->regime = s->regime;
    res->flags = s->flags;
    res->rev = s->rev0;
    res->t0 = s->t0;
    res->rate_hi = s->rate_hi;
    res->rate_lo = s->rate_lo;
}

static void out_res(const lvec_out *o, tv_res *res)
{
    double *r = res->r;
    for (int i = 0; i < 3; i++) {
        r[TV_O_L + i] = (double)o->l_O[i];
    }
    r[TV_O_RHO] = (double)o->rho;
    r[TV_O_SIGMA] = (double)o->sigma;
    r[TV_O_CHI] = (double)o->chi;
    r[TV_O_EPS] = (double)o->eps_L;
    r[TV_O_NU] = (double)o->nu;
    r[TV_O_NUFRAC] = (double)o->nu_frac;
    r[TV_O_R] = (double)o->R;
    res->nr = TV_O_END;
    res->rev = o->rev;
}

static void make_cfg(const tv_cfg *c, lvec_cfg *cfg)
{
    (void)lvec_cfg_defaults(cfg);
    for (int i = 0; i < 3; i++) {
        cfg->inertia_B[i] = (lvec_real)c->inertia_B[i];
    }
    cfg->a0 = (lvec_real)c->a0;
    cfg->a1 = (lvec_real)c->a1;
    cfg->r0 = (lvec_real)c->r0;
    cfg->mu = (lvec_real)c->mu;
    cfg->p = (lvec_real)c->p;
    cfg->e = (lvec_real)c->e;
    cfg->sep_tol = (lvec_real)c->sep_tol;
    cfg->sun_nu_tol = (lvec_real)c->sun_nu_tol;
    cfg->sun_unit_tol = (lvec_real)c->sun_unit_tol;
    cfg->quat_unit_tol = (lvec_real)c->quat_unit_tol;
    cfg->t_peri = c->t_peri;
    cfg->period_ns = c->period_ns;
}

#define NUL(k, p) (((in->nulls >> (k)) & 1u) != 0u ? NULL : (p))

int tv_exec(const tv_in *in, const tv_cfg *cfgs, tv_res *res)
{
    lvec_cfg cfg;
    lvec_out out;
    lvec_sun_chk chk;
    lvec_real v[7];
    lvec_status rc = LVEC_OK;
    int unchanged = 1;

    fill(res, sizeof *res);
    res->nr = 0u;
    res->rev = 0;
    res->regime = res->flags = res->mismatch = 0u;
    res->t0 = 0;
    res->rate_hi = res->rate_lo = 0u;
    for (int i = 0; i < 7; i++) {
        v[i] = (lvec_real)in->v[i];
    }
    for (int i = 0; i < TV_NR; i++) {
        res->r[i] = 0.0;
    }
    snap = cur;
    fill(&out, sizeof out);
    fill(&chk, sizeof chk);
    switch (in->op) {
    case TV_INIT_OMEGA:
    case TV_INIT_LT:
        make_cfg(&cfgs[in->cfg], &cfg);
        if (in->op == TV_INIT_OMEGA) {
            rc = lvec_init_omega(NUL(0, &cur), NUL(1, &cfg), NUL(2, &v[0]), NUL(3, &v[3]), in->t);
        } else {
            rc = lvec_init_lt(NUL(0, &cur), NUL(1, &cfg), NUL(2, &v[0]), v[3], v[4], in->t);
        }
        if (rc == LVEC_OK) {
            state_res(&cur, res);
        }
        unchanged = same(&cur, &snap, sizeof cur);
        break;
    case TV_PREDICT:
        rc = lvec_predict(NUL(0, &cur), in->t, NUL(1, &out));
        if (rc == LVEC_OK) {
            out_res(&out, res);
        }
        unchanged = is_pat(&out, sizeof out) && same(&cur, &snap, sizeof cur);
        break;
    case TV_PREDICT_SUN:
        rc = lvec_predict_sun(NUL(0, &cur), NUL(1, &v[0]), in->rev, NUL(2, &out));
        if (rc == LVEC_OK) {
            out_res(&out, res);
        }
        unchanged = is_pat(&out, sizeof out) && same(&cur, &snap, sizeof cur);
        break;
    case TV_SUN_CHECK:
        rc = lvec_sun_check(NUL(0, &cur), NUL(1, &v[0]), in->t, NUL(2, &chk));
        if (rc == LVEC_OK) {
            res->r[0] = (double)chk.nu_sun;
            res->r[1] = (double)chk.nu_kepler;
            res->r[2] = (double)chk.dnu;
            res->nr = 3u;
            res->rev = chk.rev;
            res->mismatch = chk.mismatch ? 1u : 0u;
        }
        unchanged = is_pat(&chk, sizeof chk) && same(&cur, &snap, sizeof cur);
        break;
    case TV_REANCHOR_EPOCH:
        rc = lvec_reanchor_epoch(NUL(0, &cur), in->t);
        if (rc == LVEC_OK) {
            state_res(&cur, res);
        }
        unchanged = same(&cur, &snap, sizeof cur);
        break;
    case TV_REANCHOR_L:
        rc = lvec_reanchor_l(NUL(0, &cur), NUL(1, &v[0]), in->t);
        if (rc == LVEC_OK) {
            state_res(&cur, res);
        }
        unchanged = same(&cur, &snap, sizeof cur);
        break;
    case TV_FORGET:
        fill(&cur, sizeof cur);
        for (unsigned i = 0; i < sizeof cur; i++) {
            ((unsigned char *)&cur)[i] = 0u;
        }
        break;
    case TV_SQRT:
        res->r[0] = sqrt(in->v[0]);
        res->nr = 1u;
        break;
    default:
        rc = (lvec_status)-1;
        break;
    }
    res->status = (int32_t)rc;
    res->unchanged = (rc == LVEC_OK) ? 1 : unchanged;
    return (int)rc;
}
