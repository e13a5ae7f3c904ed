/*
 * state/layout.h - the layout of a state, in one table per block. Internal.
 *
 * A state is up to five blocks, split by who reads them:
 *   core   what lvec_*_predict, _predict_sun and _sun_check read: the orbit
 *          phase, the anchor, the rotation constants, the flags. Checked by
 *          every call.
 *   a1     the elliptic-function solution of the a1 cos(eps) term: present
 *          with LVEC_WITH_A1, in use (and checked) only with LVEC_FLAG_A1.
 *   illum  the polhode's range of l.k for the illumination statistics
 *          (LVEC_WITH_ATTITUDE): read and checked by lvec_*_illum.
 *   att    the body's attitude (LVEC_WITH_ATTITUDE): read and checked by
 *          lvec_*_predict_attitude; its status says whether one is known.
 *   model  the configuration and the anchor's primary quantities that every
 *          re-anchor and restore rebuilds the state from, and the telemetry.
 *          Checked by re-anchoring, lvec_*_diag and lvec_*_checkpoint.
 * Each block begins with its identity word (LVEC_BLOCK_ID: block, state
 * version, precision) and its integrity check (state/state.c), and has no
 * padding (asserted in state/state.c), so the check covers every byte.
 *
 * Columns: X(type, name, count, unit, meaning); Real is the real. The primary
 * quantities carry a range and a status like the configuration's fields
 * (lvec_fields.h), checked by the one build path (state/build.c) for init,
 * re-anchor and restore alike. These tables generate the block structs,
 * their padding assertions and the state tables of docs/interface.md
 * (tools/gen_layout.c).
 */
#ifndef LVEC_LAYOUT_H
#define LVEC_LAYOUT_H

/** Version of the state's block layout, in every block's identity word
 *  (LVEC_BLOCK_ID): bumped when a block's fields change, so that a state of
 *  another layout (kept in RAM across a software update) is refused with
 *  LVEC_E_STATE rather than read with the wrong fields. 5: the attitude
 *  block's Landen and theta counts and folded frame constants. */
#define LVEC_STATE_VERSION 5u
/** Version of the checkpoint format (fsw/ckpt/ckpt.c: the primary
 *  quantities' table): bumped only when the checkpoint's fields change, so
 *  that a software update that re-lays out the state still restores the
 *  checkpoints the previous one wrote. */
#define LVEC_CKPT_VERSION 4u

#define LVEC_CORE_FIELDS(X, Real)                                                                     \
    X(uint32_t, id, 1, "-", "LVEC_BLOCK_ID('C')")                                                  \
    X(uint32_t, check, 1, "-", "integrity sum over the block's other words")                       \
    X(uint32_t, flags, 1, "-", "LVEC_FLAG_*")                                                      \
    X(int32_t, rev0, 1, "rev", "revolution number at the anchor")                                  \
    X(lvec_orbit, orb, 1, "-", "the orbit: perihelion epoch, mean motion, e, p")                 \
    X(uint64_t, turn_q64, 1, "2^-64 turn", "frac(|Omega| - 1): turns of the rotation per orbit, beyond one") \
    X(Real, w_m1, 1, "-", "|Omega| - 1 = kappa0^2 / (1 + |Omega|): rotation rate per radian of nu, beyond one") \
    X(Real, nu0, 1, "rad", "true anomaly at the anchor, [-pi, pi)")                                   \
    X(Real, cA_nr, 2, "-", "l(phi) = cA + cB cos phi + cC sin phi in (tau, n, e_r); cA = (0, cA_nr)") \
    X(Real, cB, 3, "-", "")                                                                           \
    X(Real, cC, 3, "-", "")                                                                           \
    X(Real, sun_nu_tol, 1, "rad", "cfg.sun_nu_tol")                                                   \
    X(Real, sun_unit_tol, 1, "-", "cfg.sun_unit_tol")                                                \
    X(Real, c0, 1, "rad", "err_bound = c0 + c1 |nu - nu_anchor| (model/validity.c)")                \
    X(Real, c1, 1, "rad/rad", "")

#define LVEC_A1_FIELDS(X, Real)                                                                       \
    X(uint32_t, id, 1, "-", "LVEC_BLOCK_ID('A')")                                                  \
    X(uint32_t, check, 1, "-", "integrity sum over the block's other words")                       \
    X(uint32_t, flags, 1, "-", "LVEC_A1_F_*")                                                      \
    X(uint32_t, spare, 1, "-", "0")                                                                \
    X(uint64_t, frac_orbit, 1, "2^-64 turn", "fraction of a turn of the solution's phase per orbit") \
    X(Real, l0, 3, "-", "anchor l in (tau, n, e_r), normalised")                                      \
    X(Real, k1, 1, "-", "kappa1")                                                                     \
    X(Real, w0, 1, "-", "kappa0 + kappa1 z0")                                                         \
    X(Real, za, 1, "-", "z_lo - z0 <= 0")                                                             \
    X(Real, zb, 1, "-", "z_hi - z0 >= 0")                                                             \
    X(Real, A, 1, "-", "sqrt Q(za), Q = P / ((z - za)(zb - z))")                                      \
    X(Real, B, 1, "-", "sqrt Q(zb)")                                                                  \
    X(Real, mc, 1, "-", "1 (two real roots) or m1 (four)")                                            \
    X(Real, xscale, 1, "-", "2 A B (zb - za) rho")                                                    \
    X(Real, t0, 1, "turn", "phase at the anchor, [-1/2, 1/2]")                                        \
    X(Real, turn_per_nu, 1, "turn/rad", "1 / period in nu")                                           \
    X(Real, m1, 1, "-", "1 - m of the native parameter: small near a separatrix of the a1 motion")   \
    X(lvec_jacobi_prep, jp, 1, "-", "Landen moduli of the parameter m")

/* The illumination statistics' constants (LVEC_WITH_ATTITUDE): the
 * polhode's range of l.k, which lvec_*_illum reads with l(t). Always in use. */
#define LVEC_ILLUM_FIELDS(X, Real)                                                                    \
    X(uint32_t, id, 1, "-", "LVEC_BLOCK_ID('I')")                                                  \
    X(uint32_t, check, 1, "-", "integrity sum over the block's other words")                       \
    X(Real, F, 1, "-", "<l.k> over the polhode: the model's F")                                      \
    X(Real, c2, 1, "-", "<(l.k)^2> over the polhode: (2 G + 1) / 3")                                 \
    X(Real, lo, 2, "-", "least l.k over the polhode, and sqrt(1 - lo^2)")                            \
    X(Real, hi, 2, "-", "largest l.k over the polhode, and sqrt(1 - hi^2)")

/* The body's attitude (LVEC_WITH_ATTITUDE): the torque-free Euler-Poinsot
 * motion in the canonical principal frame (a, b, c) and its anchor, and the
 * frame of the averaged L it rides in (model/attitude.c, model/att_frame.c).
 * Always in use: status tells lvec_*_predict_attitude whether an attitude is
 * known (LVEC_OK) or why not; without one the block is zero but for its id,
 * check and status. */
#define LVEC_ATT_FIELDS(X, Real)                                                                      \
    X(uint32_t, id, 1, "-", "LVEC_BLOCK_ID('T')")                                                  \
    X(uint32_t, check, 1, "-", "integrity sum over the block's other words")                       \
    X(uint32_t, status, 1, "-", "what lvec_*_predict_attitude returns: LVEC_OK or why none is known") \
    X(uint32_t, flags, 1, "-", "LVEC_ATT_F_*")                                                     \
    X(uint32_t, n_up, 1, "-", "ascending Landen steps that act: the last n with k_n >= eps/16")      \
    X(uint32_t, n_th, 1, "-", "theta terms that act: the last j with |gam_j| + |del_j| >= eps/16")   \
    X(int64_t, t0, 1, "ms", "epoch of the anchor")                                                 \
    X(uint64_t, x0, 1, "2^-64 turn", "polhode phase x = pi u / (2K) at t0")                        \
    X(uint64_t, wx_hi, 1, "2^-64 turn/ms", "polhode phase rate in fixed point: wx_hi 2^-64 ...")  \
    X(uint64_t, wx_lo, 1, "2^-128 turn/ms", "... + wx_lo 2^-128 turn/ms")                          \
    X(uint64_t, wp_hi, 1, "2^-64 turn/ms", "mean precession rate about L, the same way")          \
    X(uint64_t, wp_lo, 1, "2^-128 turn/ms", "")                                                    \
    X(uint64_t, tw_orbit, 1, "2^-64 turn", "secular twist of the precession phase per orbit")     \
    X(uint64_t, dx_orbit, 1, "2^-64 turn", "secular first-order shift of the polhode phase per orbit") \
    X(Real, q_CB, 4, "-", "body -> canonical frame (a, b, c): c the circulation axis, l . e_c > 0")  \
    X(Real, amp, 3, "-", "l = (A_a cn, A_b sn, A_c dn) on (a, b, c); l itself for a rigid spin")    \
    X(Real, wl, 3, "rad/s", "|L| / I_a, |L| / I_b, |L| / I_c")                                       \
    X(Real, r, 1, "-", "|A_b| / A_a, finite at a pure spin")                                         \
    X(Real, gam, LVEC_THETA_TERMS, "-", "theta series Theta(x + i y): cos 2jx coefficients")         \
    X(Real, del, LVEC_THETA_TERMS, "-", "its sin 2jx coefficients")                                  \
    X(Real, lk, LVEC_JACOBI_ITER, "-", "descending Landen moduli k_1 .. k_N of the polhode's m")     \
    X(Real, lk1m, LVEC_JACOBI_ITER, "-", "1 - k_n")                                                  \
    X(Real, q_NF0, 4, "-", "q_Y(-nu0) (x) q_OF0: the anchor's L frame (z = l at t0, its phases folded in) -> OXYZ, turned by -nu0 about Y") \
    X(Real, q_WF0, 4, "-", "(0, 0, w_n, w_e) (x) q_NF0, w the unit axis l turns about in the turning frame") \
    X(Real, tw_z, 1, "turn", "twist of the precession phase per unit Z = int l.e_r dnu")             \
    X(Real, dx_z, 1, "turn", "first-order shift of the polhode phase per unit Z")                    \
    X(Real, inv_w, 1, "-", "1 / |Omega|")

/* Array bounds of the attitude block (LVEC_DIM_##count pastes the name). */
#define LVEC_DIM_LVEC_THETA_TERMS [LVEC_THETA_TERMS]
#define LVEC_DIM_LVEC_JACOBI_ITER [LVEC_JACOBI_ITER]


/* The orbit as a prediction reads it (a sub-block of the core). */
#define LVEC_ORBIT_FIELDS(X, Real)                                                                    \
    X(int64_t, t_peri, 1, "ms", "mission time of a perihelion")                                    \
    X(uint64_t, rate_hi, 1, "2^-64 rev/ms", "mean motion in fixed point: rate_hi 2^-64 ...")      \
    X(uint64_t, rate_lo, 1, "2^-128 rev/ms", "... + rate_lo 2^-128 rev/ms")                        \
    X(Real, e, 1, "-", "eccentricity")                                                                \
    X(Real, p, 1, "m", "semi-latus rectum")

/* the primary quantities of an anchor: X(type, name, count, lo, hi, st, unit, meaning) */
#define LVEC_PRIM_INT_FIELDS(X)                                                                    \
    X(int64_t, t0, 1, 0, 0, LVEC_OK, "ms", "epoch of the anchor")
#define LVEC_PRIM_REAL_FIELDS(X, Real)                                                                \
    X(Real, l_in, 3, -LVEC_LCOMP_MAX, LVEC_LCOMP_MAX, LVEC_E_RANGE, "-",                             \
      "direction of L at the anchor as given (init: L_O; re-anchor: the propagated l)")          \
    X(Real, L, 1, LVEC_L_MIN, LVEC_L_NORM_MAX, LVEC_E_L_ZERO, "kg m^2/s", "|L|")                     \
    X(Real, D, 1, 0.5 * LVEC_INERTIA_MIN, 2.0 * LVEC_INERTIA_MAX, LVEC_E_ENERGY, "kg m^2",         \
      "|L|^2 / (2 T); the polhode holds it to [Imin, Imax] but for rounding")                   \
    X(Real, cos_lk, 1, -1.0, 1.0, LVEC_E_COS_LK, "-", "l.k at the first anchor; where l circulates, its sign is F's") \
    LVEC_PRIM_ATT_FIELDS(X, Real)

/* The anchor's attitude (LVEC_WITH_ATTITUDE): all zero when none is known
 * (init_lt; a1 != 0). att_L and att_D are the actions of the attitude's
 * torque-free motion, averaged over the fast motion (model/att_mean.c):
 * a build from a measured attitude converts the measured ones and stores
 * these, so that a restore rebuilds the same state without converting. */
#if LVEC_WITH_ATTITUDE
#define LVEC_PRIM_ATT_FIELDS(X, Real)                                                                 \
    X(Real, att_q, 4, -LVEC_UNIT_MAX, LVEC_UNIT_MAX, LVEC_E_QUAT, "-",                              \
      "attitude q_BO at the anchor, unit within cfg.quat_unit_tol (normalised); 0 0 0 0: none known") \
    X(Real, att_L, 1, 0.0, LVEC_L_NORM_MAX, LVEC_E_L_ZERO, "kg m^2/s",                               \
      "|L| of the attitude's torque-free motion, mean over the fast motion (0: none)")             \
    X(Real, att_D, 1, 0.0, 2.0 * LVEC_INERTIA_MAX, LVEC_E_ENERGY, "kg m^2",                          \
      "D of that motion, mean (0: none); within the principal moments but for rounding")
#else
#define LVEC_PRIM_ATT_FIELDS(X, Real)
#endif

/* largest |L| of an accepted L_O: sqrt(3) LVEC_LCOMP_MAX */
#define LVEC_L_NORM_MAX 1.7320508075688773e12

#define LVEC_MODEL_DERIVED_FIELDS(X, Real)                                                            \
    X(Real, l0_O, 3, "-", "unit l at the anchor in OXYZ")                                             \
    X(Real, sc_nu0, 2, "-", "sin and cos of the true anomaly at the anchor, as the build formed them") \
    X(Real, F, 1, "-", "<l.k> over the polhode, signed")                                              \
    X(Real, G, 1, "-", "(3 <(l.k)^2> - 1) / 2")                                                       \
    X(Real, k2, 1, "-", "elliptic parameter of the polhode")                                          \
    X(Real, sep, 1, "-", "(D - I2) / (Imax - Imin)")                                                  \
    X(Real, t_nut, 1, "s", "nutation period of l.k in the body frame (0: none)")                      \
    X(Real, kappa0, 1, "-", "a0 F kscale / |L|")                                                      \
    X(Real, kappa1, 1, "-", "a1 G kscale / |L|")                                                      \
    X(Real, period_nu, 1, "rad", "period of l in the turning frame (0: at rest there)")               \
    X(Real, eps_torque, 1, "-", "validity indicators (model/validity.c)")                            \
    X(Real, eps_orbit, 1, "-", "")                                                                    \
    X(Real, eps_nut, 1, "-", "")                                                                      \
    X(Real, eps_res, 1, "rad", "")                                                                    \
    X(Real, res, 1, "-", "")                                                                          \
    X(Real, sep_margin, 1, "-", "")                                                                   \
    X(Real, W, 1, "rad", "")                                                                          \
    X(Real, S, 1, "rad/rad", "")                                                                      \
    X(uint32_t, validity, 1, "-", "lvec_validity_class")                                           \
    X(uint32_t, reasons, 1, "-", "LVEC_VAL_R_*")                                                   \
    X(uint32_t, regime, 1, "-", "lvec_regime")                                                     \
    LVEC_MODEL_PAD(X)

/* The double model block ends on a word of zeros, to a multiple of 8 bytes;
 * the float one needs none (its lvec_cfg ends on 4 bytes of padding, zero). */
#if LVEC_DOUBLE
#define LVEC_MODEL_PAD(X) X(uint32_t, spare_u, 1, "-", "0")
#else
#define LVEC_MODEL_PAD(X)
#endif

/* Declaration of one field with a range (the extra columns dropped). */
#define LVEC_DECLARE_RANGED(type, name, count, lo, hi, st, unit, doc) type name LVEC_DIM_##count;

typedef struct {
    LVEC_ORBIT_FIELDS(LVEC_DECLARE_FIELD, lvec_real)
} lvec_orbit;

typedef struct LVEC_MAY_ALIAS {
    LVEC_CORE_FIELDS(LVEC_DECLARE_FIELD, lvec_real)
} lvec_core;

#if LVEC_WITH_A1
typedef struct LVEC_MAY_ALIAS {
    LVEC_A1_FIELDS(LVEC_DECLARE_FIELD, lvec_real)
} lvec_a1blk;
#endif

#if LVEC_WITH_ATTITUDE
typedef struct LVEC_MAY_ALIAS {
    LVEC_ILLUM_FIELDS(LVEC_DECLARE_FIELD, lvec_real)
} lvec_illumblk;

typedef struct LVEC_MAY_ALIAS {
    LVEC_ATT_FIELDS(LVEC_DECLARE_FIELD, lvec_real)
} lvec_attblk;
#endif

/** The primary quantities of an anchor: what a checkpoint holds with the configuration. */
typedef struct {
    LVEC_PRIM_INT_FIELDS(LVEC_DECLARE_RANGED)
    LVEC_PRIM_REAL_FIELDS(LVEC_DECLARE_RANGED, lvec_real)
} lvec_prim;

typedef struct LVEC_MAY_ALIAS {
    uint32_t id;      /* LVEC_BLOCK_ID('M') */
    uint32_t check;   /* integrity sum over the block's other words */
    lvec_prim prim;   /* the anchor's primary quantities */
    lvec_cfg cfg;     /* the configuration, as checked (its padding zero) */
    LVEC_MODEL_DERIVED_FIELDS(LVEC_DECLARE_FIELD, lvec_real)
} lvec_model;

/** The state behind the caller's lvec_f32_state / lvec_f64_state storage. */
typedef struct LVEC_MAY_ALIAS {
    lvec_core core;
#if LVEC_WITH_A1
    lvec_a1blk a1;
#endif
#if LVEC_WITH_ATTITUDE
    lvec_illumblk illum;
    lvec_attblk att;
#endif
    lvec_model model;
} lvec_state_impl;

/** Identity word of a block: 'L', the block's letter, the state version, the precision. */
#define LVEC_BLOCK_ID(tag)                                                                         \
    (((uint32_t)'L' << 24) | ((uint32_t)(tag) << 16) | ((uint32_t)LVEC_STATE_VERSION << 8) |      \
     (uint32_t)LVEC_PRECISION_ID)

#endif /* LVEC_LAYOUT_H */
