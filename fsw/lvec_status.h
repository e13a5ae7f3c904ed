/*
 * lvec_status.h - the status codes every lvec function returns.
 * Included by lvec.h; separate so that internal solvers whose types the
 * state embeds (lvec_a1.h, lvec_jacobi.h) need not include lvec.h.
 */
#ifndef LVEC_STATUS_H
#define LVEC_STATUS_H

/** Status codes. Each bad-input class has its own code. */
typedef enum {
    LVEC_OK = 0,
    LVEC_E_NULL = 1,          /**< a required pointer is NULL */
    LVEC_E_NONFINITE = 2,     /**< NaN or +-Inf in an input */
    LVEC_E_INERTIA = 3,       /**< a principal moment <= 0 */
    LVEC_E_TRIANGLE = 4,      /**< moments violate the triangle inequality */
    LVEC_E_L_ZERO = 5,        /**< angular momentum is zero */
    LVEC_E_ENERGY = 6,        /**< T outside [L^2/(2 Imax), L^2/(2 Imin)] */
    LVEC_E_ECC = 7,           /**< eccentricity < 0 or >= 1 */
    LVEC_E_P = 8,             /**< semi-latus rectum <= 0 */
    LVEC_E_MU = 9,            /**< gravitational parameter <= 0 */
    LVEC_E_R0 = 10,           /**< reference distance <= 0 */
    LVEC_E_SUN = 11,          /**< sun vector zero or not unit */
    LVEC_E_TIME = 12,         /**< time arithmetic would overflow */
    LVEC_E_UNSUPPORTED = 13,  /**< reserved (was: a1 != 0 before the a1 solution) */
    LVEC_E_QUAT = 14,         /**< quaternion zero or not unit */
    LVEC_E_STATE = 15,        /**< state not initialised, other precision or other version */
    LVEC_E_AMBIGUOUS = 16,    /**< averages need the body attitude: use lvec_init_omega */
    LVEC_E_RANGE = 17,        /**< a derived quantity outside the module's range */
    LVEC_E_TOL = 18,          /**< a tolerance in lvec_cfg is negative or too large */
    LVEC_E_COSZ = 19,         /**< cos(L, body z) outside [-1, 1] */
    LVEC_E_PERIOD = 20,       /**< period_ns outside (1 ms, 2^62 ns) or inconsistent with mu, p, e */
    LVEC_E_CORRUPT = 21       /**< state integrity check failed, or checkpoint buffer corrupt or truncated */
} lvec_status;

#endif /* LVEC_STATUS_H */
