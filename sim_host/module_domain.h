/*
 * module_domain.h - the flight module's input domain, as host-side constants,
 * so that lvec-sim's scenario loader can refuse a value by its key, with the
 * real reason, before the flight module is called.
 *
 * The domain is documented in docs/interface.md ("Inputs are also checked
 * against a physical domain", and LVEC_E_RANGE, LVEC_E_QUAT in the status
 * table). The module enforces it itself (its own constants are internal to
 * fsw/); these copies must follow that page. A scenario outside this domain
 * is refused for every model, so that a scenario that runs in one model runs
 * in all of them.
 */
#ifndef LVEC_MODULE_DOMAIN_H
#define LVEC_MODULE_DOMAIN_H

#define DOM_INERTIA_MIN 1.0e-6 /* [kg m^2] principal moments */
#define DOM_INERTIA_MAX 1.0e9  /* [kg m^2] */
#define DOM_OMEGA_MAX 1.0e3    /* [rad/s] |omega_B[i]| */
#define DOM_LCOMP_MAX 1.0e12   /* [kg m^2/s] |L_O[i]| */
#define DOM_L_MIN 1.0e-9       /* [kg m^2/s] |L| */
#define DOM_MU_MIN 1.0e-6      /* [m^3/s^2] */
#define DOM_MU_MAX 1.0e25      /* [m^3/s^2] */
#define DOM_DIST_MIN 1.0       /* [m] p and r0 */
#define DOM_DIST_MAX 1.0e15    /* [m] p and r0 */
#define DOM_TORQUE_MAX 1.0e3   /* [N m] |a0|, |a1| */
#define DOM_KAPPA_MAX 1.0e3    /* [-] |kappa0|, |kappa1| (LVEC_E_RANGE) */
#define DOM_PERIOD_MIN 1.0e-3  /* [s] orbital period: mean motion below 1 rev/ms (LVEC_E_RANGE) */
#define DOM_QUAT_TOL 1.0e-3    /* [-] default cfg.quat_unit_tol: | |q| - 1 | the module accepts */

#endif /* LVEC_MODULE_DOMAIN_H */
