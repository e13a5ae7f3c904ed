/*
 * lvec_anomaly.c - true anomaly at an integer mission time.
 *
 * Mean anomaly from the fixed-point phase (lvec_phase.c), so it is exact to
 * the precision of the mean motion at any mission time; then Kepler's
 * equation (lvec_kepler.c). The revolution number is that of the nearest
 * perihelion: nu in [-pi, pi] and nu_total = 2 pi rev + nu.
 */
#include "lvec_internal.h"
#include "lvec_kepler.h"
#include "lvec_phase.h"

lvec_status lvec_anomaly_at(const lvec_state *st, lvec_time_t t, lvec_anomaly *an)
{
    int64_t dt, rev;
    uint64_t frac;
    lvec_real M;
    if (!lvec_time_diff(t, st->t_peri, &dt)) {
        return LVEC_E_TIME;
    }
    lvec_phase_at(st->rate_hi, st->rate_lo, dt, &rev, &frac);
    if (rev > (int64_t)INT32_MAX || rev < -(int64_t)INT32_MAX) {
        return LVEC_E_TIME;
    }
    M = lvec_phase_angle(frac);
    an->rev = (int32_t)rev;
    an->nu = lvec_kepler_nu(M, st->e, st->sq1pe, st->sq1me, &an->cos_nu, &an->sin_nu);
    return LVEC_OK;
}
