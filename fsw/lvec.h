/*
 * lvec.h - public interface of the lvec flight module.
 *
 * lvec predicts where a spacecraft's angular-momentum direction l = L/|L|
 * points as solar-radiation-pressure torque turns it slowly, from the
 * first-order averaged theory (docs/theory.md): the fast torque-free tumbling
 * of the body is averaged out and l follows a closed-form solution in the
 * frame that turns with the Sun line.
 *
 * Conventions
 *   OXYZ   orbit frame, inertially fixed: Z to perihelion, X along the
 *          velocity at perihelion, Y = Z x X (orbit normal).
 *   e_r    Sun -> spacecraft unit vector = (sin nu, 0, cos nu) in OXYZ.
 *   q_BO   attitude quaternion, scalar first, body -> OXYZ: v_O = q v_B q*.
 *   Time   lvec_time_t, integer milliseconds of mission time.
 *   Units  SI throughout; every field's unit is in lvec_fields.h.
 *
 * Precision and names. The module is built in float (fsw/lvec_f32.c) and in
 * double (fsw/lvec_f64.c); every name says which: lvec_f32_predict,
 * lvec_f64_predict, lvec_f32_state, ... Both can be linked into one program.
 * What has no precision has one name: lvec_time_t, lvec_status,
 * lvec_status_name, lvec_crc32 (fsw/lvec_common.c) and the HAL (hal/).
 * lvec_short.h optionally maps short names (lvec_predict, lvec_state, ...)
 * onto one precision.
 *
 * Objects. The caller owns every object; the module keeps no static state.
 * A state is opaque storage of a public size: only the calls below read or
 * write it, and lvec_*_diag reports its contents for telemetry. Every call
 * returns a status; on any status but LVEC_OK every object the caller passed
 * is left byte-for-byte as it was (one exception: LVEC_REJECTED of
 * lvec_*_est_update counts the refusal in the estimator), and no output with
 * NaN or Inf is ever returned with LVEC_OK.
 *
 * Model assumptions (docs/theory.md, docs/interface.md): a rigid body whose
 * inertia_B are the principal moments and whose body z is the symmetry axis of
 * the sunlit surface; torque (a0 + a1 cos eps) (r0/R)^2 e_r x k with k = body
 * z and cos eps = e_r . k; torque and orbit rate small against the spin; a
 * Kepler orbit about the Sun.
 *
 * This header includes lvec_config.h, lvec_fields.h, <stdint.h>, <stddef.h>
 * and <stdbool.h>, nothing else.
 */
#ifndef LVEC_H
#define LVEC_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "lvec_config.h"
#include "lvec_fields.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Mission time [ms]. int64 ms covers +-2.9e8 years at 1 ms resolution. */
typedef int64_t lvec_time_t;

/** Status of every call (lvec_fields.h lists the meaning of each). */
#define LVEC_STATUS_ENUM_ITEM(name, doc) name,
typedef enum lvec_status { LVEC_STATUS_LIST(LVEC_STATUS_ENUM_ITEM) LVEC_STATUS_COUNT } lvec_status;

/** Regime of the torque-free motion (which principal axis the polhode circulates about). */
typedef enum lvec_regime {
    LVEC_REGIME_AXIS_MAX = 0,   /**< circulation about the axis of largest moment (D > I2) */
    LVEC_REGIME_AXIS_MIN = 1,   /**< circulation about the axis of smallest moment (D < I2) */
    LVEC_REGIME_SEPARATRIX = 2, /**< D == I2: outside the theory, averages are the limits */
    LVEC_REGIME_SPHERE = 3      /**< all moments equal: rigid spin about l, F = cos(l, k) */
} lvec_regime;

/** Flag bits (lvec_*_diagnostics.flags). */
#define LVEC_FLAG_NEAR_SEPARATRIX 0x01u /**< |sep| < cfg.sep_tol: averaging unreliable */
#define LVEC_FLAG_EQUAL_MOMENTS 0x02u   /**< two moments equal (axisymmetric inertia) */
#define LVEC_FLAG_PURE_SPIN 0x04u       /**< l fixed in the body: no nutation */
#define LVEC_FLAG_K_CIRCULATES 0x08u    /**< k has a component on the circulation axis (k = body z: z is that axis): F may be != 0 */
#define LVEC_FLAG_A1 0x10u              /**< kappa1 != 0: the a1 (cos eps) solution is in use */
#define LVEC_FLAG_A1_ROOTS4 0x20u       /**< a1: the quartic has four real roots */
#define LVEC_FLAG_A1_EQUILIBRIUM 0x40u  /**< a1: l sits at a relative equilibrium */
#define LVEC_FLAG_A1_NEAR_SEP 0x80u     /**< a1: near a separatrix of the averaged motion */

/** Flag bits of a prediction's derivatives (lvec_*_jac.flags). */
#define LVEC_JAC_F_SPLIT 0x01u  /**< kappa1 != 0: derivatives of the splitting propagation (docs/estimation.md) */
#define LVEC_JAC_F_COARSE 0x02u /**< the splitting's substeps were capped: below its accuracy rule */

/** Flag bits of the estimator (lvec_*_est_out.flags). */
#define LVEC_EST_F_A1 0x01u       /**< kappa1 (a1) is estimated */
#define LVEC_EST_F_A0_UNOBS 0x02u /**< F = 0: a0 does not act (kappa0 = 0) and is not estimated */
#define LVEC_EST_F_A1_UNOBS 0x04u /**< G = 0 with estimate_a1: a1 does not act, not estimated */
#define LVEC_EST_F_COARSE 0x08u   /**< the last propagation's splitting substeps were capped */
#define LVEC_EST_F_REJ_RUN 0x10u  /**< 8 or more refusals in a row: consider a re-init */

/** Validity class of an anchor (lvec_*_diagnostics.validity; docs/validity.md). Telemetry, not
 *  an error: predictions return LVEC_OK in every class, and the caller decides. */
typedef enum lvec_validity_class {
    LVEC_VALID = 0,    /**< every assumption of the averaged theory holds; err_bound is calibrated */
    LVEC_DEGRADED = 1, /**< an assumption holds only marginally, or the bound outgrows the first-order scale */
    LVEC_INVALID = 2   /**< an assumption fails outright: do not use the prediction for decisions */
} lvec_validity_class;

/** Reason bits of the class (lvec_*_diagnostics.reasons): which assumption fails or is marginal. */
#define LVEC_VAL_R_TORQUE 0x01u     /**< torque not small against the spin (eps_torque), or the transverse wobble */
#define LVEC_VAL_R_ORBIT 0x02u      /**< orbit not slow against the spin (eps_orbit) */
#define LVEC_VAL_R_NUTATION 0x04u   /**< orbit not slow against the nutation (eps_nut) */
#define LVEC_VAL_R_SLOWNUT 0x08u    /**< torque not small against the nutation (axial wobble) */
#define LVEC_VAL_R_RESONANCE 0x10u  /**< precession near a multiple of the nutation (eps_res) */
#define LVEC_VAL_R_SEPARATRIX 0x20u /**< the torque's wobble of D can reach the separatrix */
#define LVEC_VAL_R_SECULAR 0x40u    /**< second-order drift per orbit too large (c1) */
#define LVEC_VAL_R_DOMAIN 0x100u    /**< outside the calibrated domain (k not on a principal axis): no bound claimed */
/** Attitude flag bits (lvec_*_diagnostics.att_flags). */
#define LVEC_ATT_F_CMIN 0x01u       /**< the polhode circulates about the axis of smallest moment */
#define LVEC_ATT_F_AXISYM 0x02u     /**< two equal moments: the elementary regular precession */
#define LVEC_ATT_F_RIGID 0x04u      /**< l fixed in the body (a sphere, a spin in a plane of equal moments) */
#define LVEC_ATT_F_PURE_SPIN 0x08u  /**< D at the circulation axis's moment: no nutation */
#define LVEC_ATT_F_NEAR_SEP 0x10u   /**< |sep| < cfg.sep_tol: the phase rates are ill-conditioned */
#define LVEC_ATT_F_TRUNC 0x20u      /**< so near the separatrix that the theta series' tail exceeds 4 eps */
#define LVEC_ATT_F_FIRST_ORDER 0x40u /**< the torque's first-order phase corrections are in use (a0 != 0, F != 0) */

/* ---- the records of each precision, from the tables of lvec_fields.h ---- */

/** Module configuration. Fill it after lvec_f32_cfg_defaults(). */
typedef struct lvec_f32_cfg {
    LVEC_CFG_INT_FIELDS(LVEC_DECLARE_FIELD)
    LVEC_CFG_REAL_FIELDS(LVEC_DECLARE_FIELD, float)
} lvec_f32_cfg;
typedef struct lvec_f64_cfg {
    LVEC_CFG_INT_FIELDS(LVEC_DECLARE_FIELD)
    LVEC_CFG_REAL_FIELDS(LVEC_DECLARE_FIELD, double)
} lvec_f64_cfg;

/** One prediction: l_O, nu, rev, R. */
typedef struct lvec_f32_out { LVEC_OUT_FIELDS(LVEC_DECLARE_FIELD, float) } lvec_f32_out;
typedef struct lvec_f64_out { LVEC_OUT_FIELDS(LVEC_DECLARE_FIELD, double) } lvec_f64_out;

/** The angles of a prediction (on request: lvec_*_predict_angles). */
typedef struct lvec_f32_angles { LVEC_ANGLES_FIELDS(LVEC_DECLARE_FIELD, float) } lvec_f32_angles;
typedef struct lvec_f64_angles { LVEC_ANGLES_FIELDS(LVEC_DECLARE_FIELD, double) } lvec_f64_angles;

/** Result of a sun-vector consistency check. */
typedef struct lvec_f32_sun_chk { LVEC_SUNCHK_FIELDS(LVEC_DECLARE_FIELD, float) } lvec_f32_sun_chk;
typedef struct lvec_f64_sun_chk { LVEC_SUNCHK_FIELDS(LVEC_DECLARE_FIELD, double) } lvec_f64_sun_chk;

/** The body's attitude at a time (lvec_*_predict_attitude). */
typedef struct lvec_f32_att { LVEC_ATT_OUT_FIELDS(LVEC_DECLARE_FIELD, float) } lvec_f32_att;
typedef struct lvec_f64_att { LVEC_ATT_OUT_FIELDS(LVEC_DECLARE_FIELD, double) } lvec_f64_att;

/** Illumination statistics of the torque axis over the tumbling cycle (lvec_*_illum). */
typedef struct lvec_f32_illum_stat { LVEC_ILLUM_OUT_FIELDS(LVEC_DECLARE_FIELD, float) } lvec_f32_illum_stat;
typedef struct lvec_f64_illum_stat { LVEC_ILLUM_OUT_FIELDS(LVEC_DECLARE_FIELD, double) } lvec_f64_illum_stat;

/** Telemetry: what the state knows, for ground (lvec_*_diag). */
typedef struct lvec_f32_diagnostics { LVEC_DIAG_FIELDS(LVEC_DECLARE_FIELD, float) } lvec_f32_diagnostics;
typedef struct lvec_f64_diagnostics { LVEC_DIAG_FIELDS(LVEC_DECLARE_FIELD, double) } lvec_f64_diagnostics;

/** A prediction's derivatives (lvec_*_predict_jac). */
typedef struct lvec_f32_jac { LVEC_JAC_FIELDS(LVEC_DECLARE_FIELD, float) } lvec_f32_jac;
typedef struct lvec_f64_jac { LVEC_JAC_FIELDS(LVEC_DECLARE_FIELD, double) } lvec_f64_jac;

/** The estimator's configuration. Fill it after lvec_f32_est_cfg_defaults(). */
typedef struct lvec_f32_est_cfg {
    LVEC_EST_CFG_INT_FIELDS(LVEC_DECLARE_FIELD)
    LVEC_EST_CFG_REAL_FIELDS(LVEC_DECLARE_FIELD, float)
} lvec_f32_est_cfg;
typedef struct lvec_f64_est_cfg {
    LVEC_EST_CFG_INT_FIELDS(LVEC_DECLARE_FIELD)
    LVEC_EST_CFG_REAL_FIELDS(LVEC_DECLARE_FIELD, double)
} lvec_f64_est_cfg;

/** The estimate (lvec_*_est_get). */
typedef struct lvec_f32_est_out { LVEC_EST_OUT_FIELDS(LVEC_DECLARE_FIELD, float) } lvec_f32_est_out;
typedef struct lvec_f64_est_out { LVEC_EST_OUT_FIELDS(LVEC_DECLARE_FIELD, double) } lvec_f64_est_out;

/*
 * Module state: caller-owned storage of a fixed size, 8-byte aligned, plain
 * data (put it anywhere, copy it with memcpy). Its contents are private
 * (fsw/state/layout.h): read them through lvec_*_diag, never edit them - the
 * next call would return LVEC_E_CORRUPT. Sizes in bytes (checked against the
 * layout at compile time in fsw/state/state.c):
 */
#if LVEC_WITH_ATTITUDE
/* the illumination (32 / 56) and attitude (288 / 616) blocks, and the anchor's attitude (24 / 48) */
#define LVEC_ATT_BYTES_F32_ 344u
#define LVEC_ATT_BYTES_F64_ 720u
#else
#define LVEC_ATT_BYTES_F32_ 0u
#define LVEC_ATT_BYTES_F64_ 0u
#endif
#if LVEC_WITH_A1
#define LVEC_F32_STATE_SIZE (528u + LVEC_ATT_BYTES_F32_)
#define LVEC_F64_STATE_SIZE (1032u + LVEC_ATT_BYTES_F64_)
#else
#define LVEC_F32_STATE_SIZE (344u + LVEC_ATT_BYTES_F32_)
#define LVEC_F64_STATE_SIZE (592u + LVEC_ATT_BYTES_F64_)
#endif
typedef struct lvec_f32_state { uint64_t opaque[LVEC_F32_STATE_SIZE / 8u]; } lvec_f32_state;
typedef struct lvec_f64_state { uint64_t opaque[LVEC_F64_STATE_SIZE / 8u]; } lvec_f64_state;

/*
 * Estimator: caller-owned storage of a fixed size, 8-byte aligned, plain data,
 * private contents (fsw/est/layout.h) with an identity word and an integrity
 * check like a state's blocks; read it through lvec_*_est_get. The same size
 * with and without LVEC_WITH_A1 (checked at compile time in fsw/est/layout.h).
 */
#define LVEC_F32_EST_SIZE 152u
#define LVEC_F64_EST_SIZE 248u
typedef struct lvec_f32_est { uint64_t opaque[LVEC_F32_EST_SIZE / 8u]; } lvec_f32_est;
typedef struct lvec_f64_est { uint64_t opaque[LVEC_F64_EST_SIZE / 8u]; } lvec_f64_est;

/** Bytes of a checkpoint: 12-byte header, configuration, anchor (with its
 *  attitude, LVEC_WITH_ATTITUDE), CRC-32 (docs/interface.md). */
#if LVEC_WITH_ATTITUDE
#define LVEC_F32_CKPT_SIZE 164u
#define LVEC_F64_CKPT_SIZE 288u
#else
#define LVEC_F32_CKPT_SIZE 140u
#define LVEC_F64_CKPT_SIZE 240u
#endif

/* ---- calls without a precision (fsw/lvec_common.c) ---------------------- */

/** Constant name of a status, e.g. "LVEC_E_NULL"; "LVEC_E_UNKNOWN" for other values. Never NULL. */
const char *lvec_status_name(lvec_status s);

/** CRC-32 of buf[0..n-1] (IEEE 802.3, reflected 0xEDB88320, as zlib's crc32): the checkpoint's CRC. */
uint32_t lvec_crc32(const uint8_t *buf, size_t n);

/* ---- the float module (fsw/lvec_f32.c) ----------------------------------- */

/**
 * Fill cfg with zeros and the default tolerances.
 * @retval LVEC_OK
 * @retval LVEC_E_NULL cfg is NULL
 */
lvec_status lvec_f32_cfg_defaults(lvec_f32_cfg *cfg);

/**
 * Initialise from the angular momentum L_O [kg m^2/s] in OXYZ and the
 * rotational kinetic energy T [J] at epoch t0 [ms]. cos_lk is l.k at t0
 * (cosine of the angle between L and body z): its sign sets the sign of F;
 * its value is used only where the averages depend on it (a pure spin about an
 * axis in a plane of equal moments, a sphere).
 * @retval LVEC_OK
 * @retval LVEC_E_NULL, LVEC_E_NONFINITE, LVEC_E_COS_LK, LVEC_E_RANGE (|L_O[i]| > 1e12),
 *         LVEC_E_L_ZERO, LVEC_E_ENERGY, LVEC_E_TIME, LVEC_E_PERIOD, LVEC_E_UNSUPPORTED,
 *         and the configuration's statuses (lvec_fields.h): LVEC_E_INERTIA, LVEC_E_TRIANGLE,
 *         LVEC_E_ECC, LVEC_E_P, LVEC_E_MU, LVEC_E_R0, LVEC_E_TOL
 */
lvec_status lvec_f32_init_lt(lvec_f32_state *st, const lvec_f32_cfg *cfg, const float L_O[3],
                             float T, float cos_lk, lvec_time_t t0);

/**
 * Initialise from the body rate omega_B [rad/s] and the attitude q_BO (scalar
 * first, body -> OXYZ, unit within cfg.quat_unit_tol; it is normalised) at t0.
 * @retval LVEC_OK
 * @retval as lvec_f32_init_lt, and LVEC_E_QUAT; LVEC_E_RANGE for |omega_B[i]| > 1e3
 */
lvec_status lvec_f32_init_omega(lvec_f32_state *st, const lvec_f32_cfg *cfg,
                                const float omega_B[3], const float q_BO[4], lvec_time_t t0);

/**
 * Predict at mission time t [ms] (true anomaly from Kepler's equation).
 * @retval LVEC_OK
 * @retval LVEC_E_NULL, LVEC_E_STATE, LVEC_E_CORRUPT (the state's integrity),
 *         LVEC_E_TIME (time overflow, or more than 1e6 revolutions from the anchor)
 */
lvec_status lvec_f32_predict(const lvec_f32_state *st, lvec_time_t t, lvec_f32_out *out);

/**
 * Predict l_O at the n mission times t[0..n-1] [ms], for ground work (Monte
 * Carlo, dense tracks): l_O[i] is bit for bit the l_O of lvec_f32_predict(st,
 * t[i], ...). The state's integrity is checked once and every time before
 * anything is written, so on any status but LVEC_OK l_O is untouched. t and
 * l_O must not overlap. n = 0 checks the state only. Loops: one pass over the
 * n times, then the n predictions in blocks of 8 (fsw/api/batch.c).
 * Built with LVEC_WITH_BATCH (lvec_config.h; the default).
 * @retval LVEC_OK
 * @retval LVEC_E_NULL (st, t or l_O NULL), LVEC_E_STATE, LVEC_E_CORRUPT,
 *         LVEC_E_TIME (for any t[i], as lvec_f32_predict)
 */
#if LVEC_WITH_BATCH
lvec_status lvec_f32_predict_batch(const lvec_f32_state *st, const lvec_time_t *t, size_t n,
                                   float (*l_O)[3]);
#endif

/** lvec_f32_predict and the angles rho, sigma, chi, eps_L. @retval as lvec_f32_predict */
lvec_status lvec_f32_predict_angles(const lvec_f32_state *st, lvec_time_t t, lvec_f32_out *out,
                                    lvec_f32_angles *ang);

/**
 * Predict from a measured unit vector s_O from the spacecraft to the Sun in
 * OXYZ. rev is the revolution number (out.rev of a time prediction, or
 * chk.rev of lvec_f32_sun_check): nu = 2 pi rev + atan2(-s_x, -s_z). No Kepler.
 * @retval LVEC_OK
 * @retval LVEC_E_NULL, LVEC_E_STATE, LVEC_E_CORRUPT, LVEC_E_NONFINITE, LVEC_E_SUN, LVEC_E_TIME
 */
lvec_status lvec_f32_predict_sun(const lvec_f32_state *st, const float s_O[3], int32_t rev,
                                 lvec_f32_out *out);

/**
 * Compare the sun vector's true anomaly with Kepler's at t.
 * @retval LVEC_OK (chk->mismatch tells the verdict)
 * @retval LVEC_E_NULL, LVEC_E_STATE, LVEC_E_CORRUPT, LVEC_E_NONFINITE, LVEC_E_SUN, LVEC_E_TIME
 */
lvec_status lvec_f32_sun_check(const lvec_f32_state *st, const float s_O[3], lvec_time_t t,
                               lvec_f32_sun_chk *chk);

/**
 * Move the anchor to epoch t: l propagated there and renormalised; |L|, the
 * polhode (D, F, G) and the configuration are kept. The state is rebuilt
 * through the same path as init.
 * @retval LVEC_OK
 * @retval LVEC_E_STATE, LVEC_E_CORRUPT, LVEC_E_NULL, LVEC_E_TIME
 */
lvec_status lvec_f32_reanchor_epoch(lvec_f32_state *st, lvec_time_t t);

/**
 * Re-anchor to a newly measured L_O [kg m^2/s] at t: the polhode (D, F, G) is
 * kept, kappa0 and kappa1 follow the new |L|.
 * @retval LVEC_OK
 * @retval LVEC_E_STATE, LVEC_E_CORRUPT, LVEC_E_NULL, LVEC_E_NONFINITE, LVEC_E_RANGE,
 *         LVEC_E_L_ZERO, LVEC_E_TIME
 */
lvec_status lvec_f32_reanchor_l(lvec_f32_state *st, const float L_O[3], lvec_time_t t);

/**
 * Telemetry: the state's anchor, polhode averages, kappa, regime and flags.
 * @retval LVEC_OK
 * @retval LVEC_E_NULL, LVEC_E_STATE, LVEC_E_CORRUPT
 */
lvec_status lvec_f32_diag(const lvec_f32_state *st, lvec_f32_diagnostics *diag);

/**
 * Serialise st into buf[0..LVEC_F32_CKPT_SIZE-1]: the configuration and the
 * anchor's primary quantities (epoch, l, |L|, D, cos_lk), little-endian, with a
 * CRC-32 (docs/interface.md, "Checkpoint layout"). *used = LVEC_F32_CKPT_SIZE.
 * @retval LVEC_OK
 * @retval LVEC_E_NULL, LVEC_E_STATE, LVEC_E_CORRUPT (any block of the state),
 *         LVEC_E_RANGE (len < LVEC_F32_CKPT_SIZE; buf and *used untouched)
 */
lvec_status lvec_f32_checkpoint(const lvec_f32_state *st, uint8_t *buf, size_t len, size_t *used);

/**
 * Rebuild st from a checkpoint, through the same path as init: a restored
 * state is one the module writes from the stored configuration and anchor,
 * and predicts bit-identically to the state that was checkpointed.
 * @retval LVEC_OK
 * @retval LVEC_E_NULL
 * @retval LVEC_E_CORRUPT buffer truncated, wrong magic, length or CRC, or
 *         contents that init refuses
 * @retval LVEC_E_STATE   a checkpoint of the other precision or another version
 */
lvec_status lvec_f32_restore(lvec_f32_state *st, const uint8_t *buf, size_t len);

#if LVEC_WITH_EST /* the derivatives and the estimator (lvec_config.h; the default) */
/**
 * The prediction at t (as lvec_f32_predict) and its derivatives with respect
 * to the anchor's l0 on its tangent plane (d1 along jac->b1_O, d2 along
 * jac->b2_O, in radians), kappa0 and kappa1 (docs/estimation.md). With
 * kappa1 = 0 every column is in closed form, at any t the prediction
 * accepts; with kappa1 != 0 (LVEC_JAC_F_SPLIT) out is the exact elliptic
 * solution and the derivatives are those of the second-order splitting over
 * |nu(t) - nu0| <= 64 rad, with at most 64 substeps (LVEC_JAC_F_COARSE when
 * its accuracy rule wanted more).
 * @retval LVEC_OK
 * @retval LVEC_E_NULL, LVEC_E_STATE, LVEC_E_CORRUPT (the core, the a1 block in use, the model block), LVEC_E_TIME (as
 *         lvec_f32_predict), LVEC_E_RANGE (kappa1 != 0 and more than 64 rad of nu
 *         from the anchor)
 */
lvec_status lvec_f32_predict_jac(const lvec_f32_state *st, lvec_time_t t, lvec_f32_out *out,
                                 lvec_f32_jac *jac);

/**
 * Fill ecfg with zeros and the defaults (sigma_l0 1e-2 rad, gate 25).
 * @retval LVEC_OK
 * @retval LVEC_E_NULL ecfg is NULL
 */
lvec_status lvec_f32_est_cfg_defaults(lvec_f32_est_cfg *ecfg);

/**
 * Set up the estimator from an initialised predictor state st (its orbit,
 * F, G, r0^2/sqrt(mu p), |L|, and its anchor: l at t0 as the a priori l,
 * with ecfg->sigma_l0) and the a priori torque of ecfg. st is not changed.
 * The estimator keeps a copy of the orbit; st's a0 and a1 are not read.
 * @retval LVEC_OK
 * @retval LVEC_E_NULL, LVEC_E_STATE, LVEC_E_CORRUPT (st), LVEC_E_NONFINITE,
 *         LVEC_E_RANGE (a field of ecfg outside its range, or a priori kappa
 *         or its sigma beyond 1000), LVEC_E_UNSUPPORTED (estimate_a1 or a1 != 0
 *         in a build with LVEC_WITH_A1 0)
 */
lvec_status lvec_f32_est_init(lvec_f32_est *est, const lvec_f32_state *st,
                              const lvec_f32_est_cfg *ecfg);

/**
 * One measured unit l_meas_O (OXYZ, | |l| - 1 | <= 1e-3; normalised) with
 * angular noise sigma [rad] per tangent axis at time t, not before the
 * estimate's epoch: the propagation to t, then the Kalman update, and the
 * epoch moves to t.
 * @retval LVEC_OK        accepted
 * @retval LVEC_REJECTED  refused by the gate (squared Mahalanobis distance
 *         above ecfg.gate, or more than 60 deg off): the refusal is counted
 *         (n_rejected, rej_run, LVEC_EST_F_REJ_RUN) and nothing else changes.
 *         This is the one status other than LVEC_OK that writes the caller's object.
 * @retval LVEC_E_NULL, LVEC_E_STATE, LVEC_E_CORRUPT (est), LVEC_E_NONFINITE,
 *         LVEC_E_RANGE (not unit; sigma outside [1e-9, 0.1]; with kappa1 != 0 more
 *         than 64 rad of nu from the epoch), LVEC_E_TIME (before the epoch, time
 *         overflow, more than 1000 orbits), LVEC_E_NUMERIC: est unchanged
 */
lvec_status lvec_f32_est_update(lvec_f32_est *est, lvec_time_t t, const float l_meas_O[3],
                                float sigma);

/**
 * The estimate at its epoch: l, a0, a1 and their covariance.
 * @retval LVEC_OK
 * @retval LVEC_E_NULL, LVEC_E_STATE, LVEC_E_CORRUPT
 */
lvec_status lvec_f32_est_get(const lvec_f32_est *est, lvec_f32_est_out *out);

/**
 * The predictor state with the estimate in it, for the normal prediction
 * calls: st_out is built (through the path of init) from st_in's kept
 * configuration with a0 and a1 replaced by the estimator's (st_in's own where
 * F or G is 0) and anchored at the estimate's epoch on the estimated l; |L|,
 * D and cos_lk are st_in's. st_out may be st_in; otherwise they must not
 * overlap. st_in must be the state the estimator was initialised from, or
 * one made by this call from it (same orbit, F, G, |L|).
 * @retval LVEC_OK
 * @retval LVEC_E_NULL, LVEC_E_STATE (est or st_in; st_in of another orbit or body),
 *         LVEC_E_CORRUPT, LVEC_E_RANGE (an estimated a0 or a1 beyond 1000 N m),
 *         and the statuses of the build (as lvec_f32_reanchor_l): st_out unchanged
 */
lvec_status lvec_f32_est_state(const lvec_f32_est *est, const lvec_f32_state *st_in,
                               lvec_f32_state *st_out);
#endif
/**
 * The body's attitude at mission time t [ms] (docs/attitude.md): the
 * torque-free Euler-Poinsot motion from the anchor's attitude, in the frame
 * of the averaged L at t (parallel transport along the closed form, with
 * the torque's first-order phase corrections). Fixed cost at any horizon.
 * The state's attitude comes from lvec_f32_init_omega or
 * lvec_f32_reanchor_attitude and is kept by the other re-anchors.
 * @retval LVEC_OK
 * @retval LVEC_E_NULL, LVEC_E_STATE, LVEC_E_CORRUPT, LVEC_E_TIME (as lvec_f32_predict)
 * @retval LVEC_E_NO_ATTITUDE the state knows no attitude (lvec_f32_init_lt)
 * @retval LVEC_E_ATT_A1      cfg.a1 != 0: not modelled
 * @retval LVEC_E_RANGE       a phase rate of this body beyond 1 turn/ms
 * @retval LVEC_E_UNSUPPORTED a build with LVEC_WITH_ATTITUDE 0
 */
lvec_status lvec_f32_predict_attitude(const lvec_f32_state *st, lvec_time_t t, lvec_f32_att *att);

/**
 * Statistics of cos eps = k . e_r over the tumbling cycle at mission time t
 * [ms]: its mean F (l . e_r), its range over the polhode and the precession
 * about l, and the mean of cos^2 eps, with l the averaged L of lvec_f32_predict
 * (a1 solution included). Needs no attitude.
 * @retval LVEC_OK
 * @retval as lvec_f32_predict, and LVEC_E_UNSUPPORTED (LVEC_WITH_ATTITUDE 0)
 */
lvec_status lvec_f32_illum(const lvec_f32_state *st, lvec_time_t t, lvec_f32_illum_stat *ill);

/**
 * Re-anchor the fast phases to a measured attitude q_BO (body -> OXYZ, unit
 * within cfg.quat_unit_tol) and body rate omega_B [rad/s] at t: the new
 * anchor's L direction is q (J omega_B), the polhode phase comes from the
 * direction of J omega_B and the precession phase from q_BO; |L| and D (of
 * L and of the attitude) are kept, so the phase rates are kept (a state
 * without an attitude takes the attitude's from its |L| and D). The
 * attitude predicted at t is q_BO turned by the least rotation that puts
 * the kept polhode's L onto the measured direction: by the angle J omega_B
 * is off that polhode (the tensor's error; O(eps) with the torque). The
 * error this leaves grows with the horizon and the inertia's uncertainty
 * (docs/attitude.md, "Re-anchoring and the error budget").
 * @retval LVEC_OK
 * @retval LVEC_E_NULL, LVEC_E_STATE, LVEC_E_CORRUPT, LVEC_E_NONFINITE, LVEC_E_QUAT,
 *         LVEC_E_RANGE (|omega_B[i]| > 1e3), LVEC_E_L_ZERO, LVEC_E_TIME,
 *         LVEC_E_ATT_A1, LVEC_E_UNSUPPORTED (LVEC_WITH_ATTITUDE 0)
 */
lvec_status lvec_f32_reanchor_attitude(lvec_f32_state *st, lvec_time_t t, const float q_BO[4],
                                       const float omega_B[3]);

/* ---- the double module (fsw/lvec_f64.c): the same calls in double ------- */

lvec_status lvec_f64_cfg_defaults(lvec_f64_cfg *cfg);
lvec_status lvec_f64_init_lt(lvec_f64_state *st, const lvec_f64_cfg *cfg, const double L_O[3],
                             double T, double cos_lk, lvec_time_t t0);
lvec_status lvec_f64_init_omega(lvec_f64_state *st, const lvec_f64_cfg *cfg,
                                const double omega_B[3], const double q_BO[4], lvec_time_t t0);
lvec_status lvec_f64_predict(const lvec_f64_state *st, lvec_time_t t, lvec_f64_out *out);
#if LVEC_WITH_BATCH
lvec_status lvec_f64_predict_batch(const lvec_f64_state *st, const lvec_time_t *t, size_t n,
                                   double (*l_O)[3]);
#endif
lvec_status lvec_f64_predict_angles(const lvec_f64_state *st, lvec_time_t t, lvec_f64_out *out,
                                    lvec_f64_angles *ang);
lvec_status lvec_f64_predict_sun(const lvec_f64_state *st, const double s_O[3], int32_t rev,
                                 lvec_f64_out *out);
lvec_status lvec_f64_sun_check(const lvec_f64_state *st, const double s_O[3], lvec_time_t t,
                               lvec_f64_sun_chk *chk);
lvec_status lvec_f64_reanchor_epoch(lvec_f64_state *st, lvec_time_t t);
lvec_status lvec_f64_reanchor_l(lvec_f64_state *st, const double L_O[3], lvec_time_t t);
lvec_status lvec_f64_diag(const lvec_f64_state *st, lvec_f64_diagnostics *diag);
lvec_status lvec_f64_checkpoint(const lvec_f64_state *st, uint8_t *buf, size_t len, size_t *used);
lvec_status lvec_f64_restore(lvec_f64_state *st, const uint8_t *buf, size_t len);
#if LVEC_WITH_EST
lvec_status lvec_f64_predict_jac(const lvec_f64_state *st, lvec_time_t t, lvec_f64_out *out,
                                 lvec_f64_jac *jac);
lvec_status lvec_f64_est_cfg_defaults(lvec_f64_est_cfg *ecfg);
lvec_status lvec_f64_est_init(lvec_f64_est *est, const lvec_f64_state *st,
                              const lvec_f64_est_cfg *ecfg);
lvec_status lvec_f64_est_update(lvec_f64_est *est, lvec_time_t t, const double l_meas_O[3],
                                double sigma);
lvec_status lvec_f64_est_get(const lvec_f64_est *est, lvec_f64_est_out *out);
lvec_status lvec_f64_est_state(const lvec_f64_est *est, const lvec_f64_state *st_in,
                               lvec_f64_state *st_out);
#endif
lvec_status lvec_f64_predict_attitude(const lvec_f64_state *st, lvec_time_t t, lvec_f64_att *att);
lvec_status lvec_f64_illum(const lvec_f64_state *st, lvec_time_t t, lvec_f64_illum_stat *ill);
lvec_status lvec_f64_reanchor_attitude(lvec_f64_state *st, lvec_time_t t, const double q_BO[4],
                                       const double omega_B[3]);

#ifdef __cplusplus
}
#endif

#endif /* LVEC_H */
