/*
 * est/layout.h - the estimator behind the caller's lvec_f32_est /
 * lvec_f64_est storage, in one table. Internal.
 *
 * The table generates the struct, its size and no-padding assertions
 * (est/est.c), the extent of its integrity check (the sum of state/state.c
 * over every word, with identity LVEC_BLOCK_ID('E')) and its table in
 * docs/interface.md (tools/gen_layout.c). Like a state block it begins with
 * its identity word and its check, and is whole 64-bit words without
 * padding, so the check covers every byte. The orbit is a copy of the
 * predictor state's (lvec_*_est_init), so that an update needs no state.
 * Columns: X(type, name, count, unit, meaning); Real is the real.
 */
#ifndef LVEC_EST_LAYOUT_H
#define LVEC_EST_LAYOUT_H

#define LVEC_EST_LAYOUT_FIELDS(X, Real)                                                               \
    X(uint32_t, id, 1, "-", "LVEC_BLOCK_ID('E')")                                                  \
    X(uint32_t, check, 1, "-", "integrity sum over the other words")                               \
    X(uint16_t, flags, 1, "-", "LVEC_EST_F_*")                                                     \
    X(uint16_t, rej_run, 1, "-", "refusals since the last accepted measurement (saturating)")      \
    X(uint32_t, n_used, 1, "-", "measurements accepted (saturating)")                              \
    X(uint32_t, n_rejected, 1, "-", "measurements refused by the gate (saturating)")               \
    X(int32_t, rev, 1, "rev", "revolution number at t")                                            \
    X(int64_t, t, 1, "ms", "epoch of the estimate")                                                \
    X(lvec_orbit, orb, 1, "-", "the predictor state's orbit (a copy)")                             \
    X(Real, nu, 1, "rad", "true anomaly at t, [-pi, pi)")                                             \
    X(Real, c, 3, "-", "unit l at t in (tau, n, e_r)")                                                \
    X(Real, kappa, 2, "-", "kappa0, kappa1")                                                          \
    X(Real, kf, 2, "1/(N m)", "d kappa / d a: F kscale / |L|, G kscale / |L|")                        \
    X(Real, P, 10, "-", "covariance of (d1, d2 [rad], kappa0, kappa1), upper triangle by rows")       \
    X(Real, gate, 1, "-", "threshold on d^2")                                                         \
    X(Real, q, 3, "-", "process noise per radian of nu: q_l, q_k0, q_k1")

typedef struct LVEC_MAY_ALIAS {
    LVEC_EST_LAYOUT_FIELDS(LVEC_DECLARE_FIELD, lvec_real)
} lvec_est_impl;

#define LVEC_EST_ID LVEC_BLOCK_ID('E')

#endif /* LVEC_EST_LAYOUT_H */
