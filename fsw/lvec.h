/*
 * lvec.h - public interface of the lvec flight module.
 *
 * lvec predicts where a spacecraft's angular-momentum direction l = L/|L|
 * points, as solar-radiation-pressure torque turns it slowly, from the
 * first-order averaged theory (see docs/theory.md). The fast torque-free
 * tumbling of the triaxial body is averaged out; l then turns in closed form
 * about a fixed axis of the frame that turns with the Sun line.
 *
 * Conventions
 *   OXYZ   orbit frame, inertially fixed: Z to perihelion, X along the
 *          velocity at perihelion, Y = Z x X (orbit normal).
 *   e_r    Sun -> spacecraft unit vector = (sin nu, 0, cos nu) in OXYZ.
 *   q_BO   attitude quaternion, scalar first, body -> OXYZ: v_O = q v_B q*.
 *   Time   lvec_time_t, integer milliseconds of mission time.
 *   Units  SI throughout.
 *
 * Usage: the caller owns every object. lvec_cfg_defaults(), fill the body,
 * torque and orbit fields, then one of the lvec_init_* functions, then
 * lvec_predict() (or lvec_predict_sun()) as often as needed. Every function
 * returns an lvec_status; on any status other than LVEC_OK the objects the
 * caller passed in are left exactly as they were.
 *
 * Both precisions can be linked into one program: every name below is a
 * macro for the precision-suffixed symbol (lvec_predict -> lvec_predict_f32
 * when LVEC_DOUBLE is 0, lvec_predict_f64 when it is 1).
 */
#ifndef LVEC_H
#define LVEC_H

#include "lvec_config.h"
#include "lvec_status.h"
#include "lvec_a1.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Mission time [ms]. int64 ms covers +-2.9e8 years at 1 ms resolution. */
typedef int64_t lvec_time_t;

/* Precision-suffixed names (see LVEC_SYM in lvec_config.h). */
#define lvec_cfg_defaults LVEC_SYM(lvec_cfg_defaults)
#define lvec_init_lt LVEC_SYM(lvec_init_lt)
#define lvec_init_omega LVEC_SYM(lvec_init_omega)
#define lvec_predict LVEC_SYM(lvec_predict)
#define lvec_predict_sun LVEC_SYM(lvec_predict_sun)
#define lvec_sun_check LVEC_SYM(lvec_sun_check)
#define lvec_reanchor_epoch LVEC_SYM(lvec_reanchor_epoch)
#define lvec_reanchor_l LVEC_SYM(lvec_reanchor_l)
#define lvec_cfg LVEC_SYM(lvec_cfg)
#define lvec_state LVEC_SYM(lvec_state)
#define lvec_out LVEC_SYM(lvec_out)
#define lvec_sun_chk LVEC_SYM(lvec_sun_chk)
#define lvec_status_name LVEC_SYM(lvec_status_name)
#define lvec_checkpoint LVEC_SYM(lvec_checkpoint)
#define lvec_restore LVEC_SYM(lvec_restore)


/** Regime of the torque-free motion (which principal axis the polhode circulates about). */
typedef enum {
    LVEC_REGIME_AXIS_MAX = 0, /**< circulation about the axis of largest moment (D > I2) */
    LVEC_REGIME_AXIS_MIN = 1, /**< circulation about the axis of smallest moment (D < I2) */
    LVEC_REGIME_SEPARATRIX = 2, /**< D == I2: outside the theory, averages are the limits */
    LVEC_REGIME_SPHERE = 3    /**< all moments equal: rigid spin about l, F = cos(l, z) */
} lvec_regime;

/** Flag bits of lvec_state.flags. */
#define LVEC_FLAG_NEAR_SEPARATRIX 0x01u /**< |sep| < cfg.sep_tol: averaging unreliable */
#define LVEC_FLAG_EQUAL_MOMENTS 0x02u   /**< two moments equal (axisymmetric inertia) */
#define LVEC_FLAG_PURE_SPIN 0x04u       /**< L along a principal axis: no nutation */
#define LVEC_FLAG_Z_CIRCULATES 0x08u    /**< body z is the circulation axis: F != 0 */
#define LVEC_FLAG_A1 0x10u              /**< kappa1 != 0: the a1 (cos eps) solution is in use */
#define LVEC_FLAG_A1_ROOTS4 0x20u       /**< a1: the quartic has four real roots */
#define LVEC_FLAG_A1_EQUILIBRIUM 0x40u  /**< a1: l sits at a relative equilibrium */
#define LVEC_FLAG_A1_NEAR_SEP 0x80u     /**< a1: near a separatrix of the averaged motion */

/** Module configuration. Fill it after lvec_cfg_defaults(). */
typedef struct {
    lvec_real inertia_B[3]; /* [kg m^2] principal moments about body x, y, z, any order */
    lvec_real a0;           /* [N m] SRP torque coefficient at r0, constant term */
    lvec_real a1;           /* [N m] SRP torque coefficient at r0, cos(eps) term */
    lvec_real r0;           /* [m] reference Sun distance of a0, a1 */
    lvec_real mu;           /* [m^3/s^2] Sun's gravitational parameter */
    lvec_real p;            /* [m] semi-latus rectum of the heliocentric orbit */
    lvec_real e;            /* [-] eccentricity, 0 <= e < 1 */
    lvec_time_t t_peri;     /* [ms] mission time of a perihelion passage */
    lvec_real sep_tol;      /* [-] near-separatrix flag threshold on |sep| (default 1e-3) */
    lvec_real sun_nu_tol;   /* [rad] sun-vs-Kepler consistency threshold (default 0.01) */
    lvec_real sun_unit_tol; /* [-] accepted | |s| - 1 | of a sun vector (default 1e-3) */
    lvec_real quat_unit_tol; /* [-] accepted | |q| - 1 | of a quaternion (default 1e-3) */
    uint64_t period_ns;     /* [ns] anomalistic period, optional (0: from mu, p, e). Exact
                               integer timing: the float build then keeps the orbit phase
                               to 1e-16 instead of the ~1e-7 of a float mean motion.
                               Must agree with mu, p, e to 1e-3 (relative). */
} lvec_cfg;

/** Layout version of lvec_state (and of its checkpoint). */
#define LVEC_STATE_VERSION 2u

/**
 * Module state, owned by the caller. Read-only for the caller: fields are
 * public so that telemetry can report them; change them only through the API.
 * The layout has no padding (checked at compile time in lvec_state.c), so the
 * integrity check covers every byte and two equal states compare equal with
 * memcmp. Every function that reads a state verifies it (LVEC_E_STATE,
 * LVEC_E_CORRUPT); every function that writes one re-seals it.
 */
typedef struct {
    /* header: identity and integrity (see docs/robustness.md) */
    uint32_t magic;         /* LVEC_STATE_MAGIC when initialised, else anything */
    uint16_t version;       /* LVEC_STATE_VERSION: layout of this struct */
    uint16_t precision;     /* LVEC_PRECISION_ID of the build that wrote it: 32 or 64 */
    uint32_t check;         /* integrity check over every other byte (lvec_state.c) */
    uint32_t regime;        /* lvec_regime */
    uint32_t flags;         /* LVEC_FLAG_* */
    int32_t rev0;           /* [rev] revolution number at t0 (anchor) */
    /* orbit */
    lvec_time_t t_peri;     /* [ms] */
    uint64_t rate_hi;       /* [rev/ms] mean motion, fixed point: rate_hi 2^-64 ... */
    uint64_t rate_lo;       /* [rev/ms] ... + rate_lo 2^-128 */
    lvec_real e;            /* [-] */
    lvec_real p;            /* [m] */
    lvec_real sq1pe;        /* [-] sqrt(1 + e) */
    lvec_real sq1me;        /* [-] sqrt(1 - e) */
    /* body and torque */
    lvec_real inertia_B[3]; /* [kg m^2] */
    lvec_real a0;           /* [N m] */
    lvec_real a1;           /* [N m] */
    lvec_real kscale;       /* [s m^0 / (kg m^2)]: r0^2 / sqrt(mu p); kappa = a F kscale / |L| */
    lvec_real L;            /* [kg m^2/s] |L| */
    lvec_real D;            /* [kg m^2] |L|^2 / (2 T) */
    lvec_real F;            /* [-] <l.k> over the polhode, signed */
    lvec_real G;            /* [-] (3 <(l.k)^2> - 1) / 2 */
    lvec_real k2;           /* [-] elliptic parameter of the polhode */
    lvec_real sep;          /* [-] (D - I2) / (Imax - Imin), signed distance to the separatrix */
    lvec_real t_nut;        /* [s] nutation period of l in the body frame (0 if none) */
    lvec_real kappa0;       /* [-] a0 F kscale / |L| */
    lvec_real kappa1;       /* [-] a1 G kscale / |L| */
    lvec_real w_mag;        /* [-] |Omega| = sqrt(1 + kappa0^2), rate per radian of nu */
    lvec_real w_m1;         /* [-] |Omega| - 1, without cancellation */
    lvec_real w_hat[3];     /* [-] Omega/|Omega| in the turning frame (tau, n, e_r) */
    lvec_real period_nu;    /* [rad] period of l in the turning frame (0: at rest there) */
    lvec_real sun_nu_tol;   /* [rad] */
    lvec_real sun_unit_tol; /* [-] */
    lvec_real spare;        /* [-] 0: keeps the float layout free of padding */
    /* anchor: l at epoch t0, as l(phi) = cA + cB cos(phi) + cC sin(phi) in (tau, n, e_r) */
    lvec_time_t t0;         /* [ms] epoch */
    lvec_real nu0;          /* [rad] true anomaly at t0, in [-pi, pi) */
    lvec_real cA[3];        /* [-] */
    lvec_real cB[3];        /* [-] */
    lvec_real cC[3];        /* [-] */
    lvec_a1 sol_a1;         /* the a1 solution through the anchor (LVEC_FLAG_A1) */
} lvec_state;

/** One prediction. */
typedef struct {
    lvec_real l_O[3];       /* [-] unit angular-momentum direction in OXYZ */
    lvec_real rho;          /* [rad] angle of l from Y, [0, pi] */
    lvec_real sigma;        /* [rad] azimuth of l from Z towards X, [-pi, pi) */
    lvec_real chi;          /* [rad] sigma - nu, [-pi, pi) */
    lvec_real eps_L;        /* [rad] angle between l and e_r (Sun -> spacecraft), [0, pi] */
    lvec_real nu;           /* [rad] true anomaly, continuous: 2 pi rev + nu_frac */
    lvec_real nu_frac;      /* [rad] true anomaly in [-pi, pi) */
    int32_t rev;            /* [rev] revolution number: nu = 2 pi rev + nu_frac */
    lvec_real R;            /* [m] Sun distance */
} lvec_out;

/** Result of a sun-vector consistency check. */
typedef struct {
    lvec_real nu_sun;       /* [rad] true anomaly from the sun vector, [-pi, pi) */
    lvec_real nu_kepler;    /* [rad] true anomaly from Kepler at t, [-pi, pi) */
    lvec_real dnu;          /* [rad] nu_sun - nu_kepler wrapped to [-pi, pi) */
    int32_t rev;            /* [rev] revolution number that goes with nu_sun at t */
    bool mismatch;          /* |dnu| > cfg.sun_nu_tol */
} lvec_sun_chk;


/** Fill cfg with zeros and the default tolerances. */
lvec_status lvec_cfg_defaults(lvec_cfg *cfg);

/**
 * Initialise from the angular momentum L_O in OXYZ [kg m^2/s] and the
 * rotational kinetic energy T [J] at epoch t0.
 * cos_lz is l.k at t0 (cosine of the angle between L and body z): its sign
 * sets the sign of F; its value is used only where the averages depend on
 * it (a pure spin about an axis in a plane of equal moments).
 */
lvec_status lvec_init_lt(lvec_state *st, const lvec_cfg *cfg, const lvec_real L_O[3],
                         lvec_real T, lvec_real cos_lz, lvec_time_t t0);

/**
 * Initialise from the body rate omega_B [rad/s] and the attitude q_BO
 * (scalar first, body -> OXYZ) at epoch t0. q_BO must be unit within
 * cfg.quat_unit_tol; it is normalised.
 */
lvec_status lvec_init_omega(lvec_state *st, const lvec_cfg *cfg, const lvec_real omega_B[3],
                            const lvec_real q_BO[4], lvec_time_t t0);

/** Predict at mission time t (the true anomaly comes from Kepler's equation). */
lvec_status lvec_predict(const lvec_state *st, lvec_time_t t, lvec_out *out);

/**
 * Predict from a measured unit vector s_O from the spacecraft to the Sun, in
 * OXYZ. rev is the revolution number (out.rev of a time prediction, or
 * st->rev0): nu = 2 pi rev + atan2(-s_x, -s_z). No Kepler solve.
 */
lvec_status lvec_predict_sun(const lvec_state *st, const lvec_real s_O[3], int32_t rev,
                             lvec_out *out);

/** Compare the sun vector's true anomaly with Kepler's at t. */
lvec_status lvec_sun_check(const lvec_state *st, const lvec_real s_O[3], lvec_time_t t,
                           lvec_sun_chk *chk);

/** Move the anchor to epoch t (l propagated there); the averages are kept.
 *  With a1 the roots of the quartic are found again for the new anchor. */
lvec_status lvec_reanchor_epoch(lvec_state *st, lvec_time_t t);

/**
 * Re-anchor to a newly measured L_O [kg m^2/s] at t. The polhode (D, F, G) is
 * kept; kappa0 is rescaled to the new |L|.
 */
lvec_status lvec_reanchor_l(lvec_state *st, const lvec_real L_O[3], lvec_time_t t);

/** Bytes of a checkpoint of this build: 12-byte header, the fields, 4-byte CRC-32. */
#if LVEC_DOUBLE
#define LVEC_CKPT_SIZE 828u
#else
#define LVEC_CKPT_SIZE 404u
#endif

/**
 * Serialise st into buf[0..len-1] in the endian-independent layout of
 * docs/interface.md (little-endian fields, magic, version, precision, length,
 * CRC-32). *used is set to LVEC_CKPT_SIZE. LVEC_E_RANGE if len is smaller
 * (buf and *used untouched).
 */
lvec_status lvec_checkpoint(const lvec_state *st, uint8_t *buf, size_t len, size_t *used);

/**
 * Rebuild st from a checkpoint. The buffer is refused, and st left as it
 * was, if it is truncated or corrupt (LVEC_E_CORRUPT: length, magic or CRC),
 * of another precision or version (LVEC_E_STATE), or if its contents are
 * not a state this module could have written (LVEC_E_CORRUPT). A restored
 * state predicts bit-identically to the one checkpointed.
 */
lvec_status lvec_restore(lvec_state *st, const uint8_t *buf, size_t len);

/** Short constant name of a status, e.g. "LVEC_E_NULL". Never NULL. */
const char *lvec_status_name(lvec_status s);

#ifdef __cplusplus
}
#endif

#endif /* LVEC_H */
