/*
 * state/build_in.h - what the checks of a build produce for its writes
 * (state/build.c): the orbit, the principal frame, the polhode averages,
 * the torque and its kappa, and the anchor's revolution, anomaly and l in the turning frame.
 * A header of its own so that the validity step (model/validity.c), which
 * the build calls with it, comes before the build in the module. Internal:
 * included by lvec_module.c only.
 */
#ifndef LVEC_BUILD_IN_H
#define LVEC_BUILD_IN_H

typedef struct {
    lvec_orbit orb;
    lvec_polhode ph;
    lvec_kappa kap;
    lvec_real I_P[3]; /* [kg m^2] principal moments (model/principal.c), formed once per build */
    lvec_real k_P[3]; /* [-] unit torque axis on those axes */
#if LVEC_WITH_ATTITUDE
    lvec_real V_P[3][3]; /* [-] V_P[r][i]: body component r of principal axis i (the attitude's) */
#endif
    lvec_real a0, a1; /* [N m] the torque the build uses: cfg's, or the estimator's in its place */
    int32_t rev0;     /* [rev] revolution of t0 */
    lvec_real nu0;    /* [rad] true anomaly at t0 */
    lvec_real sc0[2]; /* [-] its sine and cosine (the anomaly's) */
    lvec_real c0[3];  /* [-] unit l at t0 in (tau, n, e_r) */
} lvec_build_in;

#endif /* LVEC_BUILD_IN_H */
