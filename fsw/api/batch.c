/*
 * api/batch.c - many predictions in one call, l_O only (ground work: Monte
 * Carlo, long tracks, dense grids).
 *
 * The state's integrity is checked once. A first pass then finds, for every
 * time, the status that lvec_*_predict would return, before any output is
 * written, so that on any status but LVEC_OK the output is untouched: the
 * time difference and the fixed-point phase give the revolution number
 * (integer arithmetic, no Kepler); Kepler can only add one to it (a mean
 * anomaly that rounds to +pi is -pi of the next revolution, orbit/anomaly.c),
 * so where both that number and the next pass the revolution bounds the time
 * is good, where neither does it is refused, and only in between (at the
 * edge of the range) does lvec_*_predict itself decide.
 *
 * The second pass runs the single prediction's steps over blocks of
 * LVEC_BATCH_BLOCK times, stage by stage: the mean anomalies, Kepler for the
 * whole block (one loop of a fixed count, which LVEC_LANES vectorises on an
 * x86-64 host), then the anomaly and lvec_eval per time. The operations are those of
 * lvec_*_predict: l_O[i] is bit for bit lvec_*_predict(st, t[i], &out).l_O.
 * Loop bounds: n (first pass), n / LVEC_BATCH_BLOCK + 1 (blocks),
 * LVEC_BATCH_BLOCK (the stages of a block).
 */

/** Times per block of the second pass: its stage arrays are on the stack
 *  (5 x 8 reals and int64: 192 B in float, 320 B in double). */
#define LVEC_BATCH_BLOCK 8u

/* The revolutions a prediction accepts: within int32 (orbit/anomaly.c) and
 * within LVEC_DREV_MAX of the anchor's (api/predict.c). */
typedef struct {
    int64_t lo, hi;
} lvec_rev_range;

static lvec_rev_range lvec_rev_range_of(int32_t rev0)
{
    lvec_rev_range r;
    const int64_t lo = (int64_t)rev0 - LVEC_DREV_MAX, hi = (int64_t)rev0 + LVEC_DREV_MAX;
    r.lo = (lo < -(int64_t)INT32_MAX) ? -(int64_t)INT32_MAX : lo;
    r.hi = (hi > (int64_t)INT32_MAX) ? (int64_t)INT32_MAX : hi;
    return r;
}

/* The status lvec_*_predict returns for t, the state's integrity checked;
 * at the edge of the range, the status it returns. */
static LVEC_HOT lvec_status lvec_batch_time(const lvec_state *st, lvec_rev_range r, lvec_time_t t)
{
    int64_t rev;
    lvec_real M;
    bool ok0, ok1;
    lvec_out o;
    if (!lvec_mean_anomaly_at(&lvec_cimpl(st)->core.orb, t, &rev, &M)) {
        return LVEC_E_TIME;
    }
    ok0 = rev >= r.lo && rev <= r.hi;         /* Kepler leaves rev */
    ok1 = rev >= r.lo - 1 && rev <= r.hi - 1; /* Kepler adds one */
    if (ok0 && ok1) {
        return LVEC_OK;
    }
    if (!ok0 && !ok1) {
        return LVEC_E_TIME;
    }
    return LVEC_API(predict)(st, t, &o);
}

/* One block of the second pass: the stages' values per time. */
typedef struct {
    int64_t rev[LVEC_BATCH_BLOCK];  /* [rev] of the nearest perihelion */
    lvec_real M[LVEC_BATCH_BLOCK];  /* [rad] mean anomaly */
    lvec_real nu[LVEC_BATCH_BLOCK]; /* [rad] Kepler's true anomaly, cos, sin */
    lvec_real cn[LVEC_BATCH_BLOCK];
    lvec_real sn[LVEC_BATCH_BLOCK];
} lvec_batch_block;

/* Kepler for the times of a block. */
static LVEC_LANES void lvec_batch_kepler(lvec_real e, lvec_batch_block *b)
{
    size_t j;
    for (j = 0u; j < LVEC_BATCH_BLOCK; j++) { /* bound: LVEC_BATCH_BLOCK */
        b->nu[j] = lvec_kepler_nu(b->M[j], e, &b->cn[j], &b->sn[j]);
    }
}

lvec_status LVEC_API(predict_batch)(const lvec_state *st, const lvec_time_t *t, size_t n,
                                    lvec_real (*l_O)[3])
{
    const lvec_state_impl *s;
    lvec_rev_range r;
    lvec_status rc;
    size_t i, j;
    if (st == NULL || t == NULL || l_O == NULL) {
        return LVEC_E_NULL;
    }
    s = lvec_cimpl(st);
    rc = lvec_check_predict(s);
    if (rc != LVEC_OK) {
        return rc;
    }
    r = lvec_rev_range_of(s->core.rev0);
    for (i = 0u; i < n; i++) { /* bound: n */
        rc = lvec_batch_time(st, r, t[i]);
        if (rc != LVEC_OK) {
            return rc;
        }
    }
    /* whole blocks: the places of a last, partial block past n repeat t[n - 1]
     * (a time the first pass took), their results are not written */
    for (i = 0u; i < n; i += LVEC_BATCH_BLOCK) { /* bound: n / LVEC_BATCH_BLOCK + 1 blocks */
        lvec_batch_block b;
        for (j = 0u; j < LVEC_BATCH_BLOCK; j++) { /* bound: LVEC_BATCH_BLOCK */
            const size_t k = (i + j < n) ? (i + j) : (n - 1u);
            /* no overflow: the first pass took every time */
            (void)lvec_mean_anomaly_at(&s->core.orb, t[k], &b.rev[j], &b.M[j]);
        }
        lvec_batch_kepler(s->core.orb.e, &b);
        for (j = 0u; (j < LVEC_BATCH_BLOCK) && (i + j < n); j++) { /* bound: LVEC_BATCH_BLOCK */
            lvec_anomaly an;
            lvec_out o;
            rc = lvec_anomaly_of(b.rev[j], b.nu[j], b.cn[j], b.sn[j], &an);
            if (rc == LVEC_OK) { /* LCOV_EXCL_BR_LINE: always, the first pass found every status */
                rc = lvec_eval(s, &an, &o, NULL);
            }
            if (rc != LVEC_OK) { /* LCOV_EXCL_BR_LINE: defensive, unreachable (as above) */
                return rc;
            }
            l_O[i + j][0] = o.l_O[0];
            l_O[i + j][1] = o.l_O[1];
            l_O[i + j][2] = o.l_O[2];
        }
    }
    return LVEC_OK;
}
