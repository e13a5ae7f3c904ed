/*
 * tv_exec.c - run one test-vector operation (tv.h) on the public flight API
 * of this build's precision and report the results in doubles. Compiled once
 * per precision (tv_exec_f32, tv_exec_f64); the host generator links both,
 * a target test image links the one of its build.
 *
 * The executor owns the current state and the last checkpoint (file-scope
 * objects: this is test code, not flight code). Before every call the output
 * objects are filled with a byte pattern and the state is copied; after a
 * call that did not return LVEC_OK, res->unchanged tells whether all of them
 * are still byte-for-byte as they were (the API's contract; the state is
 * opaque storage, compared as bytes).
 */
#include "lvec_short.h"
#include "tv.h"

double sqrt(double x); /* libm on the host, port/common/tgt_sqrt.c on the targets */

static lvec_state cur;
static lvec_state snap;
/* the last checkpoint written, and its length */
static uint8_t ck[LVEC_CKPT_SIZE];
static size_t ck_used;
/* the buffers a call writes into (a little longer than a checkpoint, to see
 * that nothing is written beyond *used) */
static uint8_t ckbuf[LVEC_CKPT_SIZE + 8u];

#define PAT 0xA5u

static void fill(void *p, size_t n)
{
    unsigned char *b = p;
    for (size_t i = 0; i < n; i++) {
        b[i] = (unsigned char)PAT;
    }
}

static int is_pat(const void *p, size_t n)
{
    const unsigned char *b = p;
    for (size_t i = 0; i < n; i++) {
        if (b[i] != (unsigned char)PAT) {
            return 0;
        }
    }
    return 1;
}

static int same(const void *a, const void *b, size_t n)
{
    const unsigned char *x = a, *y = b;
    for (size_t i = 0; i < n; i++) {
        if (x[i] != y[i]) {
            return 0;
        }
    }
    return 1;
}

static void copy(void *d, const void *s, size_t n)
{
    unsigned char *x = d;
    const unsigned char *y = s;
    for (size_t i = 0; i < n; i++) {
        x[i] = y[i];
    }
}

/* The telemetry of the current state, and the CRC of its bytes. */
static lvec_status state_res(tv_res *res)
{
    lvec_diagnostics d;
    double *r = res->r;
    lvec_status rc = lvec_diag(&cur, &d);
    if (rc != LVEC_OK) {
        return rc;
    }
    r[TV_D_NU0] = (double)d.nu0;
    for (int i = 0; i < 3; i++) {
        r[TV_D_L0 + i] = (double)d.l0_O[i];
    }
    r[TV_D_L] = (double)d.L;
    r[TV_D_D] = (double)d.D;
    r[TV_D_COSLZ] = (double)d.cos_lk;
    r[TV_D_F] = (double)d.F;
    r[TV_D_G] = (double)d.G;
    r[TV_D_K2] = (double)d.k2;
    r[TV_D_SEP] = (double)d.sep;
    r[TV_D_TNUT] = (double)d.t_nut;
    r[TV_D_KAPPA0] = (double)d.kappa0;
    r[TV_D_KAPPA1] = (double)d.kappa1;
    r[TV_D_PERIOD] = (double)d.period_nu;
    res->nr = TV_D_END;
    res->regime = d.regime;
    res->flags = d.flags;
    res->rev = d.rev0;
    res->t0 = d.t0;
    res->crc = lvec_crc32((const uint8_t *)&cur, sizeof cur);
    return LVEC_OK;
}

static void out_res(const lvec_out *o, const lvec_angles *a, tv_res *res)
{
    double *r = res->r;
    for (int i = 0; i < 3; i++) {
        r[TV_O_L + i] = (double)o->l_O[i];
    }
    r[TV_O_NU] = (double)o->nu;
    r[TV_O_NUFRAC] = (double)o->nu_frac;
    r[TV_O_R] = (double)o->R;
    res->nr = TV_O_RHO;
    if (a != NULL) {
        r[TV_O_RHO] = (double)a->rho;
        r[TV_O_SIGMA] = (double)a->sigma;
        r[TV_O_CHI] = (double)a->chi;
        r[TV_O_EPS] = (double)a->eps_L;
        res->nr = TV_O_END;
    }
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

/* Byte v of an object of n bytes (v < 0: n + v, from the end), or n if out of range. */
static size_t byte_at(double v, size_t n)
{
    double k = v < 0.0 ? (double)n + v : v;
    return (k >= 0.0 && k < (double)n) ? (size_t)k : n;
}

#define NUL(k, p) (((in->nulls >> (k)) & 1u) != 0u ? NULL : (p))

/* The checkpoint operations. */
static lvec_status ckpt_op(const tv_in *in, tv_res *res, int *unchanged)
{
    lvec_status rc;
    size_t len, used = (size_t)0x5A5Au;
    if (in->op == TV_CHECKPOINT) {
        len = in->rev != 0 ? (size_t)in->rev : (size_t)LVEC_CKPT_SIZE;
        fill(ckbuf, sizeof ckbuf);
        rc = lvec_checkpoint(NUL(0, &cur), NUL(1, ckbuf), len, NUL(2, &used));
        if (rc == LVEC_OK) {
            res->used = (uint32_t)used;
            res->crc = lvec_crc32(ckbuf, used);
            /* nothing beyond *used, and the state read only */
            *unchanged = used <= sizeof ck && is_pat(&ckbuf[used], sizeof ckbuf - used) &&
                         same(&cur, &snap, sizeof cur);
            if (*unchanged && used <= sizeof ck) {
                copy(ck, ckbuf, used);
                ck_used = used;
            }
            return *unchanged ? LVEC_OK : (lvec_status)-2;
        }
        *unchanged = is_pat(ckbuf, sizeof ckbuf) && used == (size_t)0x5A5Au &&
                     same(&cur, &snap, sizeof cur);
        return rc;
    }
    /* TV_RESTORE: the last checkpoint, byte v[0] xor v[1] */
    copy(ckbuf, ck, ck_used);
    {
        size_t k = byte_at(in->v[0], ck_used);
        if (k < ck_used) {
            ckbuf[k] = (uint8_t)(ckbuf[k] ^ (uint8_t)in->v[1]);
        }
        if (in->v[2] != 0.0 && ck_used >= 4u) {
            uint32_t c = lvec_crc32(ckbuf, ck_used - 4u);
            for (unsigned i = 0; i < 4u; i++) {
                ckbuf[ck_used - 4u + i] = (uint8_t)(c >> (8u * i));
            }
        }
    }
    len = in->rev != 0 ? (size_t)in->rev : ck_used;
    rc = lvec_restore(NUL(0, &cur), NUL(1, ckbuf), len);
    if (rc == LVEC_OK) {
        rc = state_res(res);
    }
    *unchanged = same(&cur, &snap, sizeof cur);
    return rc;
}

int tv_exec(const tv_in *in, const tv_cfg *cfgs, tv_res *res)
{
    lvec_cfg cfg;
    lvec_out out;
    lvec_angles ang;
    lvec_sun_chk chk;
    lvec_diagnostics dg;
    lvec_real v[7];
    lvec_status rc = LVEC_OK;
    int unchanged = 1;

    fill(res, sizeof *res);
    res->nr = 0u;
    res->rev = 0;
    res->regime = res->flags = res->mismatch = 0u;
    res->t0 = 0;
    res->crc = res->used = 0u;
    for (int i = 0; i < 7; i++) {
        v[i] = (lvec_real)in->v[i];
    }
    for (int i = 0; i < TV_NR; i++) {
        res->r[i] = 0.0;
    }
    snap = cur;
    fill(&out, sizeof out);
    fill(&ang, sizeof ang);
    fill(&chk, sizeof chk);
    fill(&dg, sizeof dg);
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
            rc = state_res(res);
        }
        unchanged = same(&cur, &snap, sizeof cur);
        break;
    case TV_PREDICT:
        rc = lvec_predict(NUL(0, &cur), in->t, NUL(1, &out));
        if (rc == LVEC_OK) {
            out_res(&out, NULL, res);
        }
        unchanged = is_pat(&out, sizeof out) && same(&cur, &snap, sizeof cur);
        break;
    case TV_PREDICT_ANGLES:
        rc = lvec_predict_angles(NUL(0, &cur), in->t, NUL(1, &out), NUL(2, &ang));
        if (rc == LVEC_OK) {
            out_res(&out, &ang, res);
        }
        unchanged = is_pat(&out, sizeof out) && is_pat(&ang, sizeof ang) &&
                    same(&cur, &snap, sizeof cur);
        break;
    case TV_PREDICT_SUN:
        rc = lvec_predict_sun(NUL(0, &cur), NUL(1, &v[0]), in->rev, NUL(2, &out));
        if (rc == LVEC_OK) {
            out_res(&out, NULL, res);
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
            rc = state_res(res);
        }
        unchanged = same(&cur, &snap, sizeof cur);
        break;
    case TV_REANCHOR_L:
        rc = lvec_reanchor_l(NUL(0, &cur), NUL(1, &v[0]), in->t);
        if (rc == LVEC_OK) {
            rc = state_res(res);
        }
        unchanged = same(&cur, &snap, sizeof cur);
        break;
    case TV_DIAG:
        rc = lvec_diag(NUL(0, &cur), NUL(1, &dg));
        if (rc == LVEC_OK) {
            rc = state_res(res); /* the same call again: the record */
        }
        unchanged = is_pat(&dg, sizeof dg) && same(&cur, &snap, sizeof cur);
        break;
    case TV_CHECKPOINT:
    case TV_RESTORE:
        rc = ckpt_op(in, res, &unchanged);
        break;
    case TV_FLIP: {
        size_t k = byte_at(in->v[0], sizeof cur);
        if (k < sizeof cur) {
            ((uint8_t *)&cur)[k] = (uint8_t)(((uint8_t *)&cur)[k] ^ (uint8_t)in->v[1]);
        }
        break;
    }
    case TV_FORGET:
        for (size_t i = 0; i < sizeof cur; i++) {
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
