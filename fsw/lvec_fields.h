/*
 * lvec_fields.h - the public field tables of lvec: every field of the
 * configuration, of a prediction and of the telemetry record, with its type,
 * count, unit and meaning, and for the configuration its valid range, the
 * status that refuses it and its default. Part of the public interface
 * (included by lvec.h).
 *
 * One table per record, written once. It generates:
 *   - the float and the double structs in lvec.h (LVEC_DECLARE_FIELD);
 *   - lvec_f32_cfg_defaults / lvec_f64_cfg_defaults and the range checks of
 *     every configuration (fsw/api/cfg.c), which lvec_*_restore runs as well;
 *   - the checkpoint layout (fsw/ckpt/ckpt.c);
 *   - the tables of docs/interface.md (tools/gen_layout.c, `make layout-doc`).
 * Adding a configuration field is one line here.
 *
 * Columns
 *   type   the C type; Real stands for the precision's real (float or double)
 *   name   field name; count 1 is a scalar, more an array
 *   lo hi  inclusive valid range of every element (reals; compared in the
 *          build's precision). LVEC_BELOW(x) is the largest real below x.
 *   st     the status that refuses a value outside the range
 *   def    the value lvec_*_cfg_defaults sets
 *
 * Relations between fields (the triangle inequality of the moments, a period
 * that agrees with mu, p, e) are checked in fsw/api/cfg.c after the ranges.
 * This header includes only <stdint.h> and <stdbool.h>.
 */
#ifndef LVEC_FIELDS_H
#define LVEC_FIELDS_H

#include <stdbool.h>
#include <stdint.h>

/* ---- physical domain of the inputs (SI), the same in both builds ---------
 * Checked before any arithmetic: no operation inside the module can then
 * overflow or divide by zero for any finite input (docs/robustness.md). */
#define LVEC_INERTIA_MIN 1.0e-6 /* [kg m^2] principal moment */
#define LVEC_INERTIA_MAX 1.0e9  /* [kg m^2] */
#define LVEC_TORQUE_MAX 1.0e3   /* [N m] |a0|, |a1| */
#define LVEC_DIST_MIN 1.0       /* [m] p and r0 */
#define LVEC_DIST_MAX 1.0e15    /* [m] */
#define LVEC_MU_MIN 1.0e-6      /* [m^3/s^2] */
#define LVEC_MU_MAX 1.0e25      /* [m^3/s^2] */
#define LVEC_OMEGA_MAX 1.0e3    /* [rad/s] per component of omega_B */
#define LVEC_LCOMP_MAX 1.0e12   /* [kg m^2/s] per component of L_O */
#define LVEC_L_MIN 1.0e-9       /* [kg m^2/s] smaller |L| is LVEC_E_L_ZERO */
#define LVEC_UNIT_MAX 2.0       /* [-] per component of q_BO, s_O and k_B */
#define LVEC_AXIS_UNIT_TOL 1.0e-3 /* [-] accepted | |k_B| - 1 | */
#define LVEC_PI_RAD 3.14159265358979323846 /* [rad] */
#define LVEC_EST_SIGMA_MIN 1.0e-9 /* [rad] smallest angular sigma of the estimator */
#define LVEC_EST_SIGMA_MAX 0.1    /* [rad] largest */
#define LVEC_EST_UNIT_TOL 1.0e-3  /* [-] accepted | |l_meas_O| - 1 | of a measurement */
#define LVEC_EST_GATE_MAX 1.0e6   /* [-] largest gate on d^2 */

/* ---- status codes: X(name, meaning) in numeric order from 0 -------------- */
#define LVEC_STATUS_LIST(X)                                                                        \
    X(LVEC_OK, "success")                                                                          \
    X(LVEC_E_NULL, "a required pointer is NULL")                                                   \
    X(LVEC_E_NONFINITE, "NaN or +-Inf in an input")                                                \
    X(LVEC_E_INERTIA, "a principal moment outside [1e-6, 1e9] kg m^2, or a tensor entry out of range")                             \
    X(LVEC_E_TRIANGLE, "the moments violate the triangle inequality")                              \
    X(LVEC_E_L_ZERO, "angular momentum below 1e-9 kg m^2/s")                                       \
    X(LVEC_E_ENERGY, "kinetic energy outside [L^2/(2 Imax), L^2/(2 Imin)]")                        \
    X(LVEC_E_ECC, "eccentricity outside [0, 1)")                                                   \
    X(LVEC_E_P, "semi-latus rectum outside [1, 1e15] m")                                           \
    X(LVEC_E_MU, "gravitational parameter outside [1e-6, 1e25] m^3/s^2")                          \
    X(LVEC_E_R0, "reference distance outside [1, 1e15] m")                                         \
    X(LVEC_E_SUN, "sun vector not unit, or more than 60 deg out of the orbit plane")               \
    X(LVEC_E_TIME, "time arithmetic would overflow, or too many revolutions from the anchor")      \
    X(LVEC_E_UNSUPPORTED, "a1 != 0 without LVEC_WITH_A1, a tensor or oblique k_B without LVEC_WITH_TENSOR, or an attitude call without LVEC_WITH_ATTITUDE")           \
    X(LVEC_E_QUAT, "quaternion not unit")                                                          \
    X(LVEC_E_STATE, "state not initialised, of another precision or state version; checkpoint of another version") \
    X(LVEC_E_RANGE, "a value or a derived quantity outside the module's range")                    \
    X(LVEC_E_TOL, "a tolerance outside its range")                                                 \
    X(LVEC_E_COS_LK, "cos(L, k) outside [-1, 1]")                                               \
    X(LVEC_E_PERIOD, "period_ns outside (1 ms, 2^62 ns] or not the orbit of mu, p, e")              \
    X(LVEC_E_CORRUPT, "integrity check failed, or checkpoint truncated, corrupt or implausible")    \
    X(LVEC_E_AXIS, "torque axis k_B neither zero nor unit within 1e-3")                            \
    X(LVEC_REJECTED, "not an error: lvec_*_est_update refused the measurement (gate) and counted it") \
    X(LVEC_E_NUMERIC, "the estimator's update would leave a covariance that is not finite or not positive") \
    X(LVEC_E_NO_ATTITUDE, "the state knows no attitude: initialised by init_lt (lvec_*_reanchor_attitude gives it one)") \
    X(LVEC_E_ATT_A1, "no attitude prediction with a1 != 0: the frame of L along the a1 solution is not modelled")

/* ---- configuration --------------------------------------------------------
 * X(type, name, count, lo, hi, st, def, unit, doc). Integers first, then the
 * reals, so the struct has no padding between fields. Integer fields have no
 * range (0 0); their relations are checked in cfg.c. */
#define LVEC_CFG_INT_FIELDS(X)                                                                     \
    X(int64_t, t_peri, 1, 0, 0, LVEC_OK, 0, "ms", "mission time of a perihelion passage")         \
    X(uint64_t, period_ns, 1, 0, 0, LVEC_E_PERIOD, 0, "ns",                                       \
      "anomalistic period, optional (0: from mu, p, e); exact integer timing of the orbit phase")

#define LVEC_CFG_REAL_FIELDS(X, Real)                                                                 \
    X(Real, inertia_B, 3, LVEC_INERTIA_MIN, LVEC_INERTIA_MAX, LVEC_E_INERTIA, 0, "kg m^2",           \
      "diagonal Jxx, Jyy, Jzz of the inertia tensor J (L_B = J omega_B); with inertia_off_B zero, the principal moments, any order") \
    X(Real, inertia_off_B, 3, -LVEC_INERTIA_MAX, LVEC_INERTIA_MAX, LVEC_E_INERTIA, 0, "kg m^2",      \
      "off-diagonal Jxy, Jxz, Jyz of J: minus the products of inertia; 0 0 0 for principal body axes") \
    X(Real, k_B, 3, -LVEC_UNIT_MAX, LVEC_UNIT_MAX, LVEC_E_AXIS, 0, "-",                              \
      "torque axis k in the body frame, unit within 1e-3 (normalised); 0 0 0 for body z")            \
    X(Real, a0, 1, -LVEC_TORQUE_MAX, LVEC_TORQUE_MAX, LVEC_E_RANGE, 0, "N m",                        \
      "SRP torque coefficient at r0, constant term")                                              \
    X(Real, a1, 1, -LVEC_TORQUE_MAX, LVEC_TORQUE_MAX, LVEC_E_RANGE, 0, "N m",                        \
      "SRP torque coefficient at r0, cos(eps) term")                                              \
    X(Real, r0, 1, LVEC_DIST_MIN, LVEC_DIST_MAX, LVEC_E_R0, 0, "m", "reference Sun distance of a0, a1") \
    X(Real, mu, 1, LVEC_MU_MIN, LVEC_MU_MAX, LVEC_E_MU, 0, "m^3/s^2", "Sun's gravitational parameter") \
    X(Real, p, 1, LVEC_DIST_MIN, LVEC_DIST_MAX, LVEC_E_P, 0, "m", "semi-latus rectum of the orbit")  \
    X(Real, e, 1, 0.0, LVEC_BELOW(1.0), LVEC_E_ECC, 0, "-", "eccentricity")                          \
    X(Real, sep_tol, 1, 0.0, 1.0, LVEC_E_TOL, 1.0e-3, "-",                                           \
      "near-separatrix flag threshold on |sep|")                                                   \
    X(Real, sun_nu_tol, 1, 0.0, LVEC_PI_RAD, LVEC_E_TOL, 0.01, "rad",                                \
      "sun-vector vs Kepler anomaly mismatch threshold")                                          \
    X(Real, sun_unit_tol, 1, 0.0, 0.5, LVEC_E_TOL, 1.0e-3, "-", "accepted | |s| - 1 | of a sun vector") \
    X(Real, quat_unit_tol, 1, 0.0, 0.5, LVEC_E_TOL, 1.0e-3, "-", "accepted | |q| - 1 | of a quaternion")

/* ---- one prediction: X(type, name, count, unit, doc) ---------------------- */
#define LVEC_OUT_FIELDS(X, Real)                                                                      \
    X(Real, l_O, 3, "-", "unit angular-momentum direction in OXYZ")                                   \
    X(Real, nu, 1, "rad", "true anomaly, continuous: 2 pi rev + nu_frac")                            \
    X(Real, nu_frac, 1, "rad", "true anomaly in [-pi, pi)")                                           \
    X(Real, R, 1, "m", "Sun distance")                                                                \
    X(Real, err_bound, 1, "rad", "estimated bound on |l_O - l_true|: c0 + c1 |nu - nu at the anchor| (docs/validity.md)") \
    X(int32_t, rev, 1, "rev", "revolution number: nu = 2 pi rev + nu_frac")

/* ---- the angles of a prediction (lvec_*_predict_angles) ------------------- */
#define LVEC_ANGLES_FIELDS(X, Real)                                                                   \
    X(Real, rho, 1, "rad", "angle of l from Y (orbit normal), [0, pi]")                               \
    X(Real, sigma, 1, "rad", "azimuth of l from Z towards X, [-pi, pi)")                              \
    X(Real, chi, 1, "rad", "sigma - nu, [-pi, pi)")                                                   \
    X(Real, eps_L, 1, "rad", "angle between l and e_r (Sun -> spacecraft), [0, pi]")

/* ---- a sun-vector consistency check (lvec_*_sun_check) -------------------- */
#define LVEC_SUNCHK_FIELDS(X, Real)                                                                   \
    X(Real, nu_sun, 1, "rad", "true anomaly from the sun vector, [-pi, pi)")                          \
    X(Real, nu_kepler, 1, "rad", "true anomaly from Kepler at t, [-pi, pi)")                          \
    X(Real, dnu, 1, "rad", "nu_sun - nu_kepler wrapped to [-pi, pi)")                                 \
    X(int32_t, rev, 1, "rev", "revolution number that goes with nu_sun at t")                      \
    X(bool, mismatch, 1, "-", "|dnu| > cfg.sun_nu_tol")

/* ---- the body's attitude at a time (lvec_*_predict_attitude) -------------- */
#define LVEC_ATT_OUT_FIELDS(X, Real)                                                                  \
    X(Real, q_BO, 4, "-", "attitude, body -> OXYZ, unit, scalar first")                               \
    X(Real, omega_B, 3, "rad/s", "body rate in the body frame")                                        \
    X(Real, phase, 1, "rad", "polhode phase x = pi u / (2 K) in [-pi, pi) (0: l fixed in the body)")

/* ---- illumination of the torque axis over the tumbling cycle (lvec_*_illum) */
#define LVEC_ILLUM_OUT_FIELDS(X, Real)                                                                \
    X(Real, cos_eps_mean, 1, "-", "mean of cos eps = k . e_r over the polhode and the precession: F (l . e_r)") \
    X(Real, cos_eps_min, 1, "-", "least cos eps over the cycle")                                       \
    X(Real, cos_eps_max, 1, "-", "largest cos eps over the cycle")                                     \
    X(Real, cos2_eps_mean, 1, "-", "mean of cos^2 eps over the cycle")

/* ---- telemetry (lvec_*_diag) ---------------------------------------------- */
#define LVEC_DIAG_FIELDS(X, Real)                                                                     \
    X(int64_t, t0, 1, "ms", "epoch of the anchor")                                                 \
    X(int32_t, rev0, 1, "rev", "revolution number at the anchor")                                  \
    X(uint32_t, regime, 1, "-", "lvec_regime: which axis the polhode circulates about")            \
    X(uint32_t, flags, 1, "-", "LVEC_FLAG_* bits")                                                 \
    X(uint32_t, validity, 1, "-", "lvec_validity_class: LVEC_VALID, LVEC_DEGRADED, LVEC_INVALID (docs/validity.md)") \
    X(uint32_t, reasons, 1, "-", "LVEC_VAL_R_* bits: the assumptions that fail or are marginal")   \
    X(Real, nu0, 1, "rad", "true anomaly at the anchor, [-pi, pi)")                                   \
    X(Real, l0_O, 3, "-", "unit l at the anchor in OXYZ")                                             \
    X(Real, L, 1, "kg m^2/s", "|L|")                                                                  \
    X(Real, D, 1, "kg m^2", "|L|^2 / (2 T): the polhode invariant")                                   \
    X(Real, cos_lk, 1, "-", "l.k at the first anchor; where l circulates, its sign is F's")                                     \
    X(Real, F, 1, "-", "<l.k> over the polhode, signed")                                              \
    X(Real, G, 1, "-", "(3 <(l.k)^2> - 1) / 2 over the polhode")                                      \
    X(Real, k2, 1, "-", "elliptic parameter of the polhode")                                          \
    X(Real, sep, 1, "-", "(D - I2) / (Imax - Imin): signed distance to the separatrix")               \
    X(Real, t_nut, 1, "s", "nutation period of l.k in the body frame (0: none)")                      \
    X(Real, kappa0, 1, "-", "a0 F r0^2 / (|L| sqrt(mu p)): rate of the a0 motion per radian of nu")  \
    X(Real, kappa1, 1, "-", "a1 G r0^2 / (|L| sqrt(mu p))")                                           \
    X(Real, period_nu, 1, "rad", "period of l in the frame turning with the Sun line (0: at rest)") \
    X(Real, c0, 1, "rad", "err_bound = c0 + c1 |nu - nu0 - 2 pi rev0|: its constant part")       \
    X(Real, c1, 1, "rad/rad", "its growth per radian of true anomaly from the anchor")             \
    X(Real, eps_torque, 1, "-", "torque turning rate at perihelion / spin rate |L|/Imax")          \
    X(Real, eps_orbit, 1, "-", "orbit rate at perihelion / spin rate")                             \
    X(Real, eps_nut, 1, "-", "orbit rate at perihelion x nutation period / 2 pi (0: no nutation)")  \
    X(Real, eps_res, 1, "rad", "wobble of the nearest resonant line (torque rate / detuning)")     \
    X(Real, res, 1, "-", "resonance proximity: smallest detuning |n w_p - j w_n| / w_p (1: none)") \
    X(Real, sep_margin, 1, "-", "distance to the separatrix / the torque's excursion of D (1e30: none)") \
    X(Real, W, 1, "rad", "periodic wobble estimate (c0 = 1.5 W + rounding)")                       \
    X(Real, S, 1, "rad/rad", "secular strength (c1 = 0.25 S + rounding)") \
    X(Real, omega_x, 1, "rad/s", "polhode phase rate of the attitude (0: none known, or l fixed in the body)") \
    X(Real, omega_psi, 1, "rad/s", "mean precession rate of the attitude about L (0: none known)")   \
    X(Real, att_L, 1, "kg m^2/s", "|L| of the attitude's motion, mean over the fast motion (0: none known)") \
    X(Real, att_D, 1, "kg m^2", "D of the attitude's motion, mean (0: none known)")                  \
    X(uint32_t, att_status, 1, "-", "lvec_status lvec_*_predict_attitude returns: LVEC_OK if an attitude is known") \
    X(uint32_t, att_flags, 1, "-", "LVEC_ATT_F_* bits of the attitude")

/* ---- the estimator's configuration (lvec_*_est_init): the a priori torque
 * and its sigmas, the a priori sigma of l at the predictor state's anchor,
 * the gate, the process noise. X(type, name, count, lo, hi, st, def, unit,
 * doc) as the configuration's. estimate_a1 is 0 or 1 (LVEC_E_RANGE), and 0
 * with a1 = 0 in a build with LVEC_WITH_A1 0 (LVEC_E_UNSUPPORTED). */
#define LVEC_EST_CFG_INT_FIELDS(X)                                                                 \
    X(uint32_t, estimate_a1, 1, 0, 1, LVEC_E_RANGE, 0, "-",                                       \
      "1: estimate a1 (kappa1) as well; 0: a1 is held at its a priori value")
#define LVEC_EST_CFG_REAL_FIELDS(X, Real)                                                             \
    X(Real, a0, 1, -LVEC_TORQUE_MAX, LVEC_TORQUE_MAX, LVEC_E_RANGE, 0, "N m", "a priori a0")         \
    X(Real, sigma_a0, 1, 0.0, LVEC_TORQUE_MAX, LVEC_E_RANGE, 0, "N m",                               \
      "its standard deviation (0: a0 held at the a priori value)")                                \
    X(Real, a1, 1, -LVEC_TORQUE_MAX, LVEC_TORQUE_MAX, LVEC_E_RANGE, 0, "N m", "a priori a1")         \
    X(Real, sigma_a1, 1, 0.0, LVEC_TORQUE_MAX, LVEC_E_RANGE, 0, "N m",                               \
      "its standard deviation (read with estimate_a1 only)")                                      \
    X(Real, sigma_l0, 1, LVEC_EST_SIGMA_MIN, LVEC_EST_SIGMA_MAX, LVEC_E_RANGE, 1.0e-2, "rad",        \
      "a priori sigma of l at the predictor state's anchor, per tangent axis")                    \
    X(Real, gate, 1, 1.0, LVEC_EST_GATE_MAX, LVEC_E_RANGE, 25.0, "-",                                \
      "refusal threshold on a measurement's squared Mahalanobis distance (2 dof; 25: 3.7e-6 false)") \
    X(Real, q_l, 1, 0.0, 1.0, LVEC_E_RANGE, 0, "rad^2/rad", "random walk of l per radian of nu")    \
    X(Real, q_k0, 1, 0.0, 1.0, LVEC_E_RANGE, 0, "1/rad", "random walk of kappa0 per radian of nu")  \
    X(Real, q_k1, 1, 0.0, 1.0, LVEC_E_RANGE, 0, "1/rad", "random walk of kappa1 per radian of nu")

/* ---- the estimate (lvec_*_est_get): X(type, name, count, unit, doc) ------- */
#define LVEC_EST_OUT_FIELDS(X, Real)                                                                  \
    X(int64_t, t, 1, "ms", "epoch: the last accepted measurement (the state's anchor before one)") \
    X(uint32_t, n_used, 1, "-", "measurements accepted")                                           \
    X(uint32_t, n_rejected, 1, "-", "measurements refused by the gate")                            \
    X(uint32_t, flags, 1, "-", "LVEC_EST_F_* bits")                                                \
    X(uint32_t, rej_run, 1, "-", "refusals since the last accepted measurement")                   \
    X(Real, l_O, 3, "-", "estimated unit l at t in OXYZ")                                             \
    X(Real, b1_O, 3, "-", "direction of the error d1 (tangent at l_O), OXYZ")                          \
    X(Real, b2_O, 3, "-", "direction of the error d2: l_O x b1_O")                                    \
    X(Real, a0, 1, "N m", "estimated a0 (the configuration's where F = 0: LVEC_EST_F_A0_UNOBS)")     \
    X(Real, a1, 1, "N m", "estimated a1 (the a priori a1 unless estimate_a1)")                       \
    X(Real, kappa0, 1, "-", "a0 F r0^2 / (|L| sqrt(mu p))")                                            \
    X(Real, kappa1, 1, "-", "a1 G r0^2 / (|L| sqrt(mu p))")                                            \
    X(Real, sigma_l, 1, "rad", "sqrt of the larger eigenvalue of the direction's covariance")         \
    X(Real, sigma_a0, 1, "N m", "sqrt cov[10]")                                                       \
    X(Real, sigma_a1, 1, "N m", "sqrt cov[15]")                                                       \
    X(Real, cov, 16, "rad, N m", "covariance of (d1 [rad], d2 [rad], a0 [N m], a1 [N m]), 4 x 4 by rows")

/* ---- a prediction's derivatives (lvec_*_predict_jac) ---------------------- */
#define LVEC_JAC_FIELDS(X, Real)                                                                      \
    X(uint32_t, flags, 1, "-", "LVEC_JAC_F_* bits")                                                \
    X(uint32_t, nsub, 1, "-", "substeps of the splitting (LVEC_JAC_F_SPLIT), else 0")              \
    X(Real, b1_O, 3, "-", "direction of d1 at the anchor's l0 (tangent), OXYZ")                       \
    X(Real, b2_O, 3, "-", "direction of d2: l0 x b1_O")                                               \
    X(Real, dl_d1, 3, "-", "d l_O(t) / d d1: the anchor's l0 turned by d1 [rad] towards b1_O")        \
    X(Real, dl_d2, 3, "-", "d l_O(t) / d d2")                                                         \
    X(Real, dl_dk0, 3, "-", "d l_O(t) / d kappa0")                                                    \
    X(Real, dl_dk1, 3, "-", "d l_O(t) / d kappa1")                                                    \
    X(Real, dk0_da0, 1, "1/(N m)", "d kappa0 / d a0 = F r0^2 / (|L| sqrt(mu p))")                     \
    X(Real, dk1_da1, 1, "1/(N m)", "d kappa1 / d a1 = G r0^2 / (|L| sqrt(mu p))")

/* Declares one field of a record: `type name;` (count 1) or `type name[count];`. */
#define LVEC_DECLARE_FIELD(type, name, count, ...) type name LVEC_DIM_##count;
#define LVEC_DIM_1
#define LVEC_DIM_2 [2]
#define LVEC_DIM_3 [3]
#define LVEC_DIM_4 [4]
#define LVEC_DIM_6 [6]
#define LVEC_DIM_10 [10]
#define LVEC_DIM_16 [16]

#endif /* LVEC_FIELDS_H */
