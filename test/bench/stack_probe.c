/*
 * stack_probe.c - peak stack of every public function, measured by
 * painting (tgt_stack_measure, port/common/tgt_stack.c) in QEMU, to confirm
 * the static worst case of tools/stack-report.py (`make size` prints
 * both). Each function runs on several inputs (nominal, e = 0.99, near
 * the separatrix, the a1 solution, bad inputs that take early exits); the
 * largest figure is printed as "stack <function> <bytes>", with the short
 * name (lvec_predict for lvec_f32_predict / lvec_f64_predict). The figure
 * includes the call from the probe's thunk (one return address and the
 * thunk's frame, a few words).
 */
#include "bench_case.h"
#include "tgt.h"

typedef struct {
    lvec_state st;
    lvec_cfg cfg;
    lvec_out out;
    lvec_angles ang;
    lvec_sun_chk chk;
    lvec_diagnostics dg;
    lvec_jac jac;
    lvec_est est;
    lvec_est_cfg ecfg;
    lvec_est_out eout;
    lvec_att att;
    lvec_illum_stat ill;
    lvec_state st2;
    uint8_t ck[LVEC_CKPT_SIZE];
    size_t used;
    lvec_real L_O[3], s_O[3], T, cz;
    lvec_time_t t, tb[11], te; /* te: the estimator's measurement time */
    lvec_real lb[11][3];
    int32_t rev;
    int rc;
} pctx;

static pctx P;

static void p_defaults(void *c) { ((pctx *)c)->rc = lvec_cfg_defaults(&((pctx *)c)->cfg); }
static void p_init_omega(void *c)
{
    pctx *p = c;
    p->rc = lvec_init_omega(&p->st, &p->cfg, bench_w, bench_q, p->t);
}
static void p_init_lt(void *c)
{
    pctx *p = c;
    p->rc = lvec_init_lt(&p->st, &p->cfg, p->L_O, p->T, p->cz, p->t);
}
static void p_predict(void *c)
{
    pctx *p = c;
    p->rc = lvec_predict(&p->st, p->t, &p->out);
}
#if LVEC_WITH_BATCH
static void p_predict_batch(void *c)
{
    pctx *p = c;
    unsigned i;
    for (i = 0u; i < 11u; i++) { /* a block and a part of one */
        p->tb[i] = p->t + (lvec_time_t)i * 86400000;
    }
    p->rc = lvec_predict_batch(&p->st, p->tb, 11u, p->lb);
}
#endif
static void p_predict_angles(void *c)
{
    pctx *p = c;
    p->rc = lvec_predict_angles(&p->st, p->t, &p->out, &p->ang);
}
static void p_predict_sun(void *c)
{
    pctx *p = c;
    p->rc = lvec_predict_sun(&p->st, p->s_O, p->rev, &p->out);
}
static void p_sun_check(void *c)
{
    pctx *p = c;
    p->rc = lvec_sun_check(&p->st, p->s_O, p->t, &p->chk);
}
static void p_reanchor_epoch(void *c)
{
    pctx *p = c;
    p->rc = lvec_reanchor_epoch(&p->st, p->t);
}
static void p_reanchor_l(void *c)
{
    pctx *p = c;
    p->rc = lvec_reanchor_l(&p->st, p->L_O, p->t);
}
static void p_diag(void *c)
{
    pctx *p = c;
    p->rc = lvec_diag(&p->st, &p->dg);
}
static void p_checkpoint(void *c)
{
    pctx *p = c;
    p->rc = lvec_checkpoint(&p->st, p->ck, sizeof p->ck, &p->used);
}
static void p_restore(void *c)
{
    pctx *p = c;
    p->rc = lvec_restore(&p->st, p->ck, sizeof p->ck);
}
static void p_predict_jac(void *c)
{
    pctx *p = c;
    p->rc = lvec_predict_jac(&p->st, p->t, &p->out, &p->jac);
}
static void p_est_cfg_defaults(void *c)
{
    pctx *p = c;
    p->rc = lvec_est_cfg_defaults(&p->ecfg);
}
static void p_est_init(void *c)
{
    pctx *p = c;
    p->rc = lvec_est_init(&p->est, &p->st, &p->ecfg);
}
static void p_est_update(void *c)
{
    pctx *p = c;
    p->rc = lvec_est_update(&p->est, p->te, p->out.l_O, LVEC_R(1e-3));
}
static void p_est_get(void *c)
{
    pctx *p = c;
    p->rc = lvec_est_get(&p->est, &p->eout);
}
static void p_est_state(void *c)
{
    pctx *p = c;
    p->rc = lvec_est_state(&p->est, &p->st, &p->st2);
}
static void p_predict_attitude(void *c)
{
    pctx *p = c;
    p->rc = lvec_predict_attitude(&p->st, p->t, &p->att);
}
static void p_illum(void *c)
{
    pctx *p = c;
    p->rc = lvec_illum(&p->st, p->t, &p->ill);
}
static void p_reanchor_attitude(void *c)
{
    pctx *p = c;
    p->rc = lvec_reanchor_attitude(&p->st, p->t, bench_q, bench_w);
}
static void p_status_name(void *c)
{
    pctx *p = c;
    p->rc = lvec_status_name((lvec_status)p->rc)[0];
}
static void p_crc32(void *c)
{
    pctx *p = c;
    p->rc = (int)(lvec_crc32(p->ck, sizeof p->ck) & 1u);
}

static const struct {
    const char *name;
    void (*fn)(void *);
} fns[] = {
    {"lvec_cfg_defaults", p_defaults},         {"lvec_init_omega", p_init_omega},
    {"lvec_init_lt", p_init_lt},               {"lvec_predict", p_predict},
#if LVEC_WITH_BATCH
    {"lvec_predict_batch", p_predict_batch},
#endif
    {"lvec_predict_angles", p_predict_angles},
    {"lvec_predict_sun", p_predict_sun},
    {"lvec_sun_check", p_sun_check},           {"lvec_reanchor_epoch", p_reanchor_epoch},
    {"lvec_reanchor_l", p_reanchor_l},         {"lvec_diag", p_diag},
    {"lvec_checkpoint", p_checkpoint},         {"lvec_restore", p_restore},
    {"lvec_status_name", p_status_name},       {"lvec_crc32", p_crc32},
    {"lvec_predict_jac", p_predict_jac},       {"lvec_est_cfg_defaults", p_est_cfg_defaults},
    {"lvec_est_init", p_est_init},             {"lvec_est_update", p_est_update},
    {"lvec_est_get", p_est_get},               {"lvec_est_state", p_est_state},
    {"lvec_predict_attitude", p_predict_attitude}, {"lvec_illum", p_illum},
    {"lvec_reanchor_attitude", p_reanchor_attitude},
};
#define NFN (sizeof fns / sizeof fns[0])
#define NSET 5u

/* Input set k: 0 nominal, 1 e = 0.99, 2 near the separatrix, 3 the a1
 * solution (a1 = 2 a0), 4 bad inputs. Returns 1 if a set that should
 * initialise does not. */
static int inputs(unsigned k)
{
    static const lvec_real es[NSET] = {LVEC_R(0.0167), LVEC_R(0.99), LVEC_R(0.3), LVEC_R(0.0167),
                                       LVEC_R(0.0167)};
    lvec_real L = LVEC_R(700.0);
    int bad = 0;
    bench_cfg(&P.cfg, es[k], 0u);
    P.cfg.p = P.cfg.p * (LVEC_R(1.0) - es[k] * es[k]);
    if (k == 3u) {
        P.cfg.a1 = LVEC_R(2.0) * P.cfg.a0;
    }
    P.t = BENCH_T0;
    bad |= lvec_init_omega(&P.st, &P.cfg, bench_w, bench_q, P.t) != LVEC_OK;
    bad |= lvec_diag(&P.st, &P.dg) != LVEC_OK;
    bad |= lvec_checkpoint(&P.st, P.ck, sizeof P.ck, &P.used) != LVEC_OK;
    P.rev = P.dg.rev0;
    P.L_O[0] = LVEC_R(0.6) * L;
    P.L_O[1] = LVEC_R(0.0);
    P.L_O[2] = LVEC_R(-0.8) * L;
    /* D just above I2 = 1500 (1 - m ~ 1e-6 for k = 2), else mid-range */
    P.T = L * L / (LVEC_R(2.0) * ((k == 2u) ? LVEC_R(1500.0005) : LVEC_R(1800.0)));
    P.cz = LVEC_R(0.7);
    P.s_O[0] = LVEC_R(-0.6);
    P.s_O[1] = LVEC_R(0.0);
    P.s_O[2] = LVEC_R(-0.8);
    P.t = BENCH_T0 + INT64_C(12345678901);
    /* the estimator of the state (a1 estimated on the a1 set), its measurement a day on */
    bad |= lvec_est_cfg_defaults(&P.ecfg) != LVEC_OK;
    P.ecfg.a0 = LVEC_R(1.3) * P.cfg.a0;
    P.ecfg.sigma_a0 = LVEC_R(0.3) * P.cfg.a0;
    P.ecfg.sigma_a1 = LVEC_R(1e-5);
    P.ecfg.estimate_a1 = (k == 3u) ? 1u : 0u;
    bad |= lvec_est_init(&P.est, &P.st, &P.ecfg) != LVEC_OK;
    P.te = BENCH_T0 + INT64_C(86400000);
    bad |= lvec_predict(&P.st, P.te, &P.out) != LVEC_OK;
    if (k == 4u) {
        P.cfg.inertia_B[0] = LVEC_R(-1.0);
        P.ecfg.gate = LVEC_R(0.0);
        P.s_O[1] = LVEC_R(0.9);
        P.T = LVEC_R(0.0);
        P.ck[20] ^= 1u;
        bad = 0;
    }
    return bad;
}

int main(void)
{
    int bad = 0;
    for (unsigned f = 0; f < NFN; f++) {
        size_t worst = 0;
        for (unsigned k = 0; k < NSET; k++) {
            size_t s;
            bad |= inputs(k);
            s = tgt_stack_measure(fns[f].fn, &P);
            worst = s > worst ? s : worst;
        }
        tgt_puts("stack ");
        tgt_puts(fns[f].name);
        tgt_puts(" ");
        tgt_put_u64(worst);
        tgt_puts("\n");
    }
    tgt_puts("stack sizeof_lvec_state ");
    tgt_put_u64(sizeof(lvec_state));
    tgt_puts("\n");
    if (bad) {
        tgt_puts("stack_probe: FAILED (an input set did not initialise)\n");
    }
    return bad;
}
