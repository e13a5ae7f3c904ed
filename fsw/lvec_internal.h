/*
 * lvec_internal.h - what the API files share. Internal.
 */
#ifndef LVEC_INTERNAL_H
#define LVEC_INTERNAL_H

#include "lvec.h"

/** magic of an initialised state ('LVEC'); version and precision are
 *  separate fields, so a state of the other build is refused. */
#define LVEC_STATE_MAGIC 0x4C564543u

/** Largest |kappa0| accepted: keeps the phase of the rotation within the
 *  accurate range of lvec_sincos after one revolution. */
#define LVEC_KAPPA_MAX LVEC_R(1000.0)

/* The physical domain of the inputs (both builds), checked before any
 * arithmetic, so that no operation inside the module can overflow or divide
 * by zero for any finite input (docs/robustness.md, "Domain"):
 * every product and quotient below then stays far inside the float range. */
#define LVEC_INERTIA_MIN LVEC_R(1.0e-6) /* [kg m^2] */
#define LVEC_INERTIA_MAX LVEC_R(1.0e9)  /* [kg m^2] */
#define LVEC_OMEGA_MAX LVEC_R(1.0e3)    /* [rad/s] per component */
#define LVEC_LCOMP_MAX LVEC_R(1.0e12)   /* [kg m^2/s] per component of L_O */
#define LVEC_L_MIN LVEC_R(1.0e-9)       /* [kg m^2/s] smaller |L| is LVEC_E_L_ZERO */
#define LVEC_MU_MIN LVEC_R(1.0e-6)      /* [m^3/s^2] */
#define LVEC_MU_MAX LVEC_R(1.0e25)      /* [m^3/s^2] */
#define LVEC_DIST_MIN LVEC_R(1.0)       /* [m] p and r0 */
#define LVEC_DIST_MAX LVEC_R(1.0e15)    /* [m] p and r0 */
#define LVEC_TORQUE_MAX LVEC_R(1.0e3)   /* [N m] |a0|, |a1| */
#define LVEC_UNIT_MAX LVEC_R(2.0)       /* [-] per component of q_BO and s_O */
#define LVEC_KSCALE_MAX LVEC_R(1.0e34)  /* [s/(kg m^2)] > DIST_MAX^2 / sqrt(MU_MIN DIST_MIN) */

/** Largest |rev - rev0| a prediction accepts (re-anchor beyond). With
 *  |kappa0| <= LVEC_KAPPA_MAX this keeps frac(w_m1 * drev) in int32. */
#define LVEC_DREV_MAX 1000000

#define lvec_cfg_check LVEC_SYM(lvec_cfg_check)
#define lvec_state_check LVEC_SYM(lvec_state_check)
#define lvec_state_seal LVEC_SYM(lvec_state_seal)
#define lvec_state_sum LVEC_SYM(lvec_state_sum)
#define lvec_crc32 LVEC_SYM(lvec_crc32)
#define lvec_anomaly_at LVEC_SYM(lvec_anomaly_at)
#define lvec_anchor LVEC_SYM(lvec_anchor)
#define lvec_kappa_set LVEC_SYM(lvec_kappa_set)
#define lvec_eval LVEC_SYM(lvec_eval)
#define lvec_vec_check LVEC_SYM(lvec_vec_check)
#define lvec_vec_within LVEC_SYM(lvec_vec_within)

/** True anomaly at a time: revolution number and nu in [-pi, pi]. */
typedef struct {
    int32_t rev;      /* [rev] */
    lvec_real nu;     /* [rad] */
    lvec_real cos_nu; /* [-] */
    lvec_real sin_nu; /* [-] */
} lvec_anomaly;

/** Validate every field of a configuration. */
lvec_status lvec_cfg_check(const lvec_cfg *cfg);

/** LVEC_OK if st is an initialised state of this build (E_NULL, E_STATE:
 *  magic, version or precision, E_CORRUPT: integrity check). */
lvec_status lvec_state_check(const lvec_state *st);

/** Set the identity fields and the integrity check of st (after a write). */
void lvec_state_seal(lvec_state *st);

/** The integrity check of st's bytes (every 32-bit word except check). */
uint32_t lvec_state_sum(const lvec_state *st);

/** CRC-32 (IEEE 802.3, reflected, as zlib's crc32) of buf[0..n-1]; bitwise. */
uint32_t lvec_crc32(const uint8_t *buf, uint32_t n);

/** LVEC_E_NONFINITE if any of v[0..n-1] is NaN or Inf. */
lvec_status lvec_vec_check(const lvec_real *v, int n);

/** True if |v[i]| <= m for i < n (v already finite). */
bool lvec_vec_within(const lvec_real *v, int n, lvec_real m);

/** Kepler at mission time t. LVEC_E_TIME on time overflow. */
lvec_status lvec_anomaly_at(const lvec_state *st, lvec_time_t t, lvec_anomaly *an);

/** kappa0, kappa1, |Omega|, Omega-hat from a0, a1, F, G, kscale and L in st. */
lvec_status lvec_kappa_set(lvec_state *st);

/** |L_O| into *L: LVEC_E_RANGE if a component exceeds LVEC_LCOMP_MAX,
 *  LVEC_E_L_ZERO if |L_O| < LVEC_L_MIN (L_O finite, checked by the caller). */
#define lvec_l_norm LVEC_SYM(lvec_l_norm)
lvec_status lvec_l_norm(const lvec_real L_O[3], lvec_real *L);

/** The shared end of init and re-anchoring: kappa from s's torque, F, G, L;
 *  the anomaly at t; the anchor through L_O/L; seal; then *st = *s.
 *  On error *st is untouched (*s is scratch). */
#define lvec_restart LVEC_SYM(lvec_restart)
lvec_status lvec_restart(lvec_state *s, lvec_state *st, const lvec_real L_O[3], lvec_real L,
                         lvec_time_t t);

/** Anchor st at anomaly an with direction l_O (unit): the rotation constants,
 *  and the a1 solution when LVEC_FLAG_A1. On error st is partly written: call
 *  it on a copy. */
lvec_status lvec_anchor(lvec_state *st, const lvec_anomaly *an, lvec_time_t t0,
                        const lvec_real l_O[3]);

/** Prediction at anomaly an. LVEC_E_TIME if an->rev is too far from rev0. */
lvec_status lvec_eval(const lvec_state *st, const lvec_anomaly *an, lvec_out *out);

#endif /* LVEC_INTERNAL_H */
