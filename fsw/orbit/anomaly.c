/*
 * orbit/anomaly.c - true anomaly at an integer mission time.
 *
 * Mean anomaly from the fixed-point phase (orbit/phase.c), so it is exact to
 * the precision of the mean motion at any mission time; then Kepler's
 * equation (orbit/kepler.c). The revolution number is that of the nearest
 * perihelion: nu in [-pi, pi) and nu_total = 2 pi rev + nu. (Kepler can
 * return +pi for a mean anomaly just below pi; that is -pi of the next
 * revolution.) The three steps are apart: the mean anomaly at t, Kepler,
 * the anomaly of Kepler's nu; lvec_anomaly_at runs them in turn, the batch
 * (api/batch.c) stage by stage over a block of times.
 */

/** True anomaly at a time: revolution number and nu in [-pi, pi). */
typedef struct {
    int32_t rev;      /* [rev] */
    lvec_real nu;     /* [rad] */
    lvec_real cos_nu; /* [-] */
    lvec_real sin_nu; /* [-] */
} lvec_anomaly;

/* The revolution of the nearest perihelion and the mean anomaly M in [-pi, pi]
 * at mission time t; false if t - t_peri overflows. */
static LVEC_FLAT bool lvec_mean_anomaly_at(const lvec_orbit *o, lvec_time_t t, int64_t *rev,
                                          lvec_real *M)
{
    int64_t dt;
    uint64_t frac;
    if (!lvec_time_diff(t, o->t_peri, &dt)) {
        return false;
    }
    lvec_phase_at(o->rate_hi, o->rate_lo, dt, rev, &frac);
    *M = lvec_phase_angle(frac);
    return true;
}

/* The anomaly of Kepler's nu (with cos nu, sin nu) in revolution rev: +pi is
 * -pi of the next. LVEC_E_TIME for a revolution count beyond int32. */
static LVEC_HOT lvec_status lvec_anomaly_of(int64_t rev, lvec_real nu, lvec_real cos_nu,
                                            lvec_real sin_nu, lvec_anomaly *an)
{
    if (nu >= LVEC_PI) {
        nu = -LVEC_PI;
        rev += 1;
    }
    if (rev > (int64_t)INT32_MAX || rev < -(int64_t)INT32_MAX) {
        return LVEC_E_TIME;
    }
    an->rev = (int32_t)rev;
    an->nu = nu;
    an->cos_nu = cos_nu;
    an->sin_nu = sin_nu;
    return LVEC_OK;
}

/* Kepler at mission time t. LVEC_E_TIME on time overflow or a revolution
 * count beyond int32. */
static LVEC_HOT lvec_status lvec_anomaly_at(const lvec_orbit *o, lvec_time_t t, lvec_anomaly *an)
{
    int64_t rev;
    lvec_real M, nu, c, s;
    if (!lvec_mean_anomaly_at(o, t, &rev, &M)) {
        return LVEC_E_TIME;
    }
    nu = lvec_kepler_nu(M, o->e, &c, &s);
    return lvec_anomaly_of(rev, nu, c, s, an);
}

#if LVEC_WITH_EST
/* lvec_anomaly_at in a frame of its own, for the estimator and the
 * derivatives (one copy of the inline Kepler, and its locals not held while
 * the caller's deeper calls run). */
static LVEC_COLD lvec_status lvec_anomaly_call(const lvec_orbit *o, lvec_time_t t, lvec_anomaly *an)
{
    return lvec_anomaly_at(o, t, an);
}
#endif
