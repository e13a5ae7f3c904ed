/*
 * chain_tmpl.h - a chain of re-anchors in one precision, public API only.
 * A template: included once per precision by test/test_endurance.c with
 *   CH_P(name)   the call or type of the precision: lvec_f32_##name
 *   CH_REAL      float or double
 *   CH_EPS       FLT_EPSILON or DBL_EPSILON
 *   CH_FN(name)  the name of this copy's function: name##_f32
 * and the precision-free chain_spec, chain_res, ch_meas, ch_dev, ch_angle
 * defined before it.
 */

/* The documented checkpoint (docs/interface.md) of a configuration and an
 * anchor, written here from the public tables, not by the module: restoring
 * it must give the chain's state byte for byte (nothing else is kept). */
#define CH_PUT(type, name, count, ...)                                                             \
    for (j = 0; j < (count); j++) {                                                                \
        memcpy(&b[o], (const uint8_t *)&cfg->name + (size_t)j * sizeof(type), sizeof(type));       \
        o += sizeof(type);                                                                         \
    }
static size_t CH_FN(ch_ckpt)(const CH_P(cfg) * cfg, int64_t t0, const CH_REAL l_in[3], CH_REAL L,
                             CH_REAL D, CH_REAL cz, const CH_REAL att[6], uint8_t *b)
{
    /* the anchor, and its attitude: q, the attitude's |L| and D */
    const CH_REAL tail[12] = {l_in[0], l_in[1], l_in[2], L, D, cz, att[0], att[1], att[2], att[3], att[4], att[5]};
    size_t o = 12u, n;
    int j;
    memcpy(b, "LVCK", 4);
    b[4] = 4u; /* layout version */
    b[5] = 0u;
    b[6] = (uint8_t)(8u * sizeof(CH_REAL)); /* precision */
    b[7] = 0u;
    LVEC_CFG_INT_FIELDS(CH_PUT)
    LVEC_CFG_REAL_FIELDS(CH_PUT, CH_REAL)
    memcpy(&b[o], &t0, 8); /* little-endian host */
    o += 8u;
    memcpy(&b[o], tail, sizeof tail);
    o += sizeof tail;
    n = o + 4u;
    b[8] = (uint8_t)n;
    b[9] = (uint8_t)(n >> 8);
    b[10] = 0u;
    b[11] = 0u;
    {
        const uint32_t crc = lvec_crc32(b, o);
        for (j = 0; j < 4; j++) {
            b[o + (size_t)j] = (uint8_t)(crc >> (8 * j));
        }
    }
    return n;
}

/* q turned by the minimal rotation from the unit u to the direction of v,
 * as lvec_*_reanchor_l turns the predicted attitude onto a measured l
 * (fsw/api/attitude.c), operation for operation. */
static void CH_FN(ch_turn)(const CH_REAL u[3], const CH_REAL vin[3], CH_REAL q[4])
{
    const CH_REAL one = (CH_REAL)1;
    const CH_REAL n = one / (CH_REAL)sqrt((double)(vin[0] * vin[0] + vin[1] * vin[1] + vin[2] * vin[2]));
    const CH_REAL v[3] = {vin[0] * n, vin[1] * n, vin[2] * n};
    CH_REAL g[4], gi, r[4];
    g[0] = one + (u[0] * v[0] + u[1] * v[1] + u[2] * v[2]);
    g[1] = u[1] * v[2] - u[2] * v[1];
    g[2] = u[2] * v[0] - u[0] * v[2];
    g[3] = u[0] * v[1] - u[1] * v[0];
    gi = one / (CH_REAL)sqrt((double)(g[0] * g[0] + g[1] * g[1] + g[2] * g[2] + g[3] * g[3]));
    g[0] *= gi;
    g[1] *= gi;
    g[2] *= gi;
    g[3] *= gi;
    r[0] = g[0] * q[0] - g[1] * q[1] - g[2] * q[2] - g[3] * q[3];
    r[1] = g[0] * q[1] + g[1] * q[0] + g[2] * q[3] - g[3] * q[2];
    r[2] = g[0] * q[2] - g[1] * q[3] + g[2] * q[0] + g[3] * q[1];
    r[3] = g[0] * q[3] + g[1] * q[2] - g[2] * q[1] + g[3] * q[0];
    q[0] = r[0];
    q[1] = r[1];
    q[2] = r[2];
    q[3] = r[3];
}

static void CH_FN(ch_cfg)(const chain_spec *sp, CH_P(cfg) * cfg)
{
    int i;
    (void)CH_P(cfg_defaults)(cfg);
    for (i = 0; i < 3; i++) {
        cfg->inertia_B[i] = (CH_REAL)sp->I[i];
    }
    cfg->a0 = (CH_REAL)sp->a0;
    cfg->r0 = (CH_REAL)sp->r0;
    cfg->mu = (CH_REAL)sp->mu;
    cfg->p = (CH_REAL)sp->p;
    cfg->e = (CH_REAL)sp->e;
    cfg->t_peri = sp->t_peri;
}

static int CH_FN(ch_init)(const chain_spec *sp, CH_P(state) * st)
{
    CH_P(cfg) cfg;
    CH_REAL w[3], q[4];
    int i;
    CH_FN(ch_cfg)(sp, &cfg);
    for (i = 0; i < 3; i++) {
        w[i] = (CH_REAL)sp->w[i];
    }
    for (i = 0; i < 4; i++) {
        q[i] = (CH_REAL)sp->q[i];
    }
    return CH_P(init_omega)(st, &cfg, w, q, sp->t0) == LVEC_OK;
}

/* Run the chain of sp; 0 if a call failed or a restore differed (r->why says which). */
static int CH_FN(run_chain)(const chain_spec *sp, chain_res *r)
{
    CH_P(state) st, st0, back;
    CH_P(cfg) cfg;
    CH_P(out) o;
    CH_P(diagnostics) d;
    uint8_t buf[LVEC_F64_CKPT_SIZE], mine[LVEC_F64_CKPT_SIZE];
    CH_REAL l_in[3] = {0, 0, 0};
    CH_REAL att[6] = {0, 0, 0, 0, 0, 0}; /* the anchor's attitude a re-anchor takes: q, |L|, D */
    long k;
    memset(r, 0, sizeof *r);
    CH_FN(ch_cfg)(sp, &cfg);
    if (!CH_FN(ch_init)(sp, &st)) {
        r->why = "init";
        return 0;
    }
    st0 = st;
    for (k = 1; k <= sp->n; k++) {
        const int64_t t = sp->t0 + k * sp->step;
        int i;
        CH_P(att) a;
        /* the attitude a re-anchor at t takes: the one predicted there */
        if (CH_P(predict_attitude)(&st, t, &a) != LVEC_OK || CH_P(predict)(&st, t, &o) != LVEC_OK) {
            r->why = "predict_attitude before re-anchor";
            return 0;
        }
        for (i = 0; i < 4; i++) {
            att[i] = a.q_BO[i];
        }
        if (sp->noisy) {
            double L[3];
            ch_meas(sp, t, L);
            for (i = 0; i < 3; i++) {
                l_in[i] = (CH_REAL)L[i];
            }
            CH_FN(ch_turn)(o.l_O, l_in, att); /* reanchor_l turns it onto the measured l */
            if (CH_P(reanchor_l)(&st, l_in, t) != LVEC_OK) {
                r->why = "reanchor_l";
                return 0;
            }
        } else {
            if (CH_P(predict)(&st, t, &o) != LVEC_OK) { /* the l the re-anchor will take */
                r->why = "predict before re-anchor";
                return 0;
            }
            for (i = 0; i < 3; i++) {
                l_in[i] = o.l_O[i];
            }
            if (CH_P(reanchor_epoch)(&st, t) != LVEC_OK) {
                r->why = "reanchor_epoch";
                return 0;
            }
        }
        if (CH_P(diag)(&st, &d) != LVEC_OK || CH_P(predict)(&st, t, &o) != LVEC_OK) {
            r->why = "diag or predict at the anchor";
            return 0;
        }
        r->dev_diag = fmax(r->dev_diag, ch_dev((double)d.l0_O[0], (double)d.l0_O[1], (double)d.l0_O[2], CH_EPS));
        r->dev_pred = fmax(r->dev_pred, ch_dev((double)o.l_O[0], (double)o.l_O[1], (double)o.l_O[2], CH_EPS));
        r->anchors++;
        if (k % 1000 == 0 || k == sp->n) {
            size_t used = 0, n;
            /* the module's checkpoint, and the one written here from the anchor */
            if (CH_P(checkpoint)(&st, buf, sizeof buf, &used) != LVEC_OK) {
                r->why = "checkpoint";
                return 0;
            }
            memset(&back, (int)(k & 0xFF), sizeof back);
            if (CH_P(restore)(&back, buf, used) != LVEC_OK || memcmp(&back, &st, sizeof st) != 0) {
                r->why = "restore of an intermediate checkpoint differs";
                return 0;
            }
            att[4] = d.att_L;
            att[5] = d.att_D;
            n = CH_FN(ch_ckpt)(&cfg, d.t0, l_in, d.L, d.D, d.cos_lk, att, mine);
            if (n != used || memcmp(mine, buf, n) != 0) {
                r->why = "the checkpoint is not the one of (cfg, t, l_in, |L|, D, cos_lk, the attitude)";
                return 0;
            }
            r->restores++;
        }
    }
    /* the end: the chain, and direct propagation from the first anchor (an
     * epoch chain) or from a fresh init at the last measured L (an L chain) */
    {
        const int64_t tf = sp->t0 + sp->n * sp->step + sp->step * 37 / 100;
        CH_P(out) od;
        if (CH_P(predict)(&st, tf, &o) != LVEC_OK) {
            r->why = "final predict";
            return 0;
        }
        if (sp->noisy) {
            CH_P(state) fresh;
            const CH_REAL T = d.L * d.L / (CH_REAL)2 / d.D;
            if (CH_P(init_lt)(&fresh, &cfg, l_in, T, d.cos_lk, d.t0) != LVEC_OK ||
                CH_P(predict)(&fresh, tf, &od) != LVEC_OK) {
                r->why = "fresh init at the last anchor";
                return 0;
            }
        } else if (CH_P(predict)(&st0, tf, &od) != LVEC_OK) {
            r->why = "direct predict";
            return 0;
        }
        for (k = 0; k < 3; k++) {
            r->l[k] = (double)o.l_O[k];
            r->l_direct[k] = (double)od.l_O[k];
        }
        r->revs = o.rev;
        r->kappa0 = (double)d.kappa0;
        r->angle = ch_angle(r->l, r->l_direct);
    }
    return 1;
}

#undef CH_PUT
