/*
 * lvec_internal.h - what the API files share. Internal.
 */
#ifndef LVEC_INTERNAL_H
#define LVEC_INTERNAL_H

#include "lvec.h"

/** magic of an initialised state: 'LVEC' ^ precision, so a state of the
 *  other precision's build is refused. */
#define LVEC_MAGIC (0x4C564543u ^ LVEC_PRECISION_ID)

/** Largest |kappa0| accepted: keeps the phase of the rotation within the
 *  accurate range of lvec_sincos after one revolution. */
#define LVEC_KAPPA_MAX LVEC_R(1000.0)

/** Largest |rev - rev0| a prediction accepts (re-anchor beyond). With
 *  |kappa0| <= LVEC_KAPPA_MAX this keeps frac(w_m1 * drev) in int32. */
#define LVEC_DREV_MAX 1000000

#define lvec_cfg_check LVEC_SYM(lvec_cfg_check)
#define lvec_state_check LVEC_SYM(lvec_state_check)
#define lvec_anomaly_at LVEC_SYM(lvec_anomaly_at)
#define lvec_anchor LVEC_SYM(lvec_anchor)
#define lvec_kappa_set LVEC_SYM(lvec_kappa_set)
#define lvec_eval LVEC_SYM(lvec_eval)
#define lvec_vec_check LVEC_SYM(lvec_vec_check)

/** True anomaly at a time: revolution number and nu in [-pi, pi]. */
typedef struct {
    int32_t rev;      /* [rev] */
    lvec_real nu;     /* [rad] */
    lvec_real cos_nu; /* [-] */
    lvec_real sin_nu; /* [-] */
} lvec_anomaly;

/** Validate every field of a configuration. */
lvec_status lvec_cfg_check(const lvec_cfg *cfg);

/** LVEC_OK if st is an initialised state of this build. */
lvec_status lvec_state_check(const lvec_state *st);

/** LVEC_E_NONFINITE if any of v[0..n-1] is NaN or Inf. */
lvec_status lvec_vec_check(const lvec_real *v, int n);

/** Kepler at mission time t. LVEC_E_TIME on time overflow. */
lvec_status lvec_anomaly_at(const lvec_state *st, lvec_time_t t, lvec_anomaly *an);

/** kappa0, kappa1, |Omega|, Omega-hat from a0, a1, F, G, kscale and L in st. */
lvec_status lvec_kappa_set(lvec_state *st);

/** Anchor st at anomaly an with direction l_O (unit): the rotation constants,
 *  and the a1 solution when LVEC_FLAG_A1. On error st is partly written: call
 *  it on a copy. */
lvec_status lvec_anchor(lvec_state *st, const lvec_anomaly *an, lvec_time_t t0,
                        const lvec_real l_O[3]);

/** Prediction at anomaly an. LVEC_E_TIME if an->rev is too far from rev0. */
lvec_status lvec_eval(const lvec_state *st, const lvec_anomaly *an, lvec_out *out);

#endif /* LVEC_INTERNAL_H */
