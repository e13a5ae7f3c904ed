/*
 * tv.h - target test vectors: one operation on the flight API, its inputs
 * and its results, in a form that does not depend on the build's precision
 * (doubles and integers). The same executor (tv_exec.c, compiled per
 * precision) runs an operation on the host, where test/target/gen_vectors.c
 * records the expected results into build/tv/tv_vectors.h, and on the
 * targets, where test/target/target_test.c compares against them.
 */
#ifndef TV_H
#define TV_H

#include <stdint.h>

#include "lvec_config.h"

/* Operations. The state they act on is the executor's current state. */
enum {
    TV_INIT_OMEGA = 0,   /* lvec_init_omega(st, cfg, v[0..2], v[3..6], t) */
    TV_INIT_LT = 1,      /* lvec_init_lt(st, cfg, v[0..2], v[3], v[4], t) */
    TV_PREDICT = 2,      /* lvec_predict(st, t, out) */
    TV_PREDICT_SUN = 3,  /* lvec_predict_sun(st, v[0..2], rev, out) */
    TV_SUN_CHECK = 4,    /* lvec_sun_check(st, v[0..2], t, chk) */
    TV_REANCHOR_EPOCH = 5, /* lvec_reanchor_epoch(st, t) */
    TV_REANCHOR_L = 6,   /* lvec_reanchor_l(st, v[0..2], t) */
    TV_FORGET = 7,       /* zero the current state (never initialised) */
    TV_SQRT = 8,         /* the port's double sqrt(v[0]) (port/common/tgt_sqrt.c) */
    TV_NOPS = 9
};

/* in.nulls bit k: pass NULL as the k-th pointer argument (0 = st). */

/** A configuration (lvec_cfg in doubles). */
typedef struct {
    double inertia_B[3], a0, a1, r0, mu, p, e;
    double sep_tol, sun_nu_tol, sun_unit_tol, quat_unit_tol;
    int64_t t_peri;
    uint64_t period_ns;
} tv_cfg;

/** One operation. */
typedef struct {
    uint8_t op;
    uint8_t nulls;
    uint8_t cfg;       /* index into the configuration table (init) */
    uint8_t cat;       /* TV_CAT_*: which float-vs-double tolerance applies */
    int32_t rev;       /* lvec_predict_sun */
    int64_t t;         /* t0 or t [ms] */
    double v[7];
} tv_in;

/* Real results, by operation:
 *   init, re-anchor: the state, TV_ST_* slots below;
 *   predict, predict_sun: l_O[3] rho sigma chi eps_L nu nu_frac R;
 *   sun_check: nu_sun nu_kepler dnu;   sqrt: the root. */
#define TV_NR 26
enum {
    TV_ST_F, TV_ST_G, TV_ST_K2, TV_ST_SEP, TV_ST_TNUT, TV_ST_KAPPA0, TV_ST_WMAG, TV_ST_WM1,
    TV_ST_WHAT, /* 3 */
    TV_ST_L = TV_ST_WHAT + 3, TV_ST_D, TV_ST_KSCALE, TV_ST_SQ1PE, TV_ST_SQ1ME, TV_ST_NU0,
    TV_ST_CA, /* 3 */
    TV_ST_CB = TV_ST_CA + 3, TV_ST_CC = TV_ST_CB + 3, TV_ST_END = TV_ST_CC + 3
};
enum { TV_O_L = 0, TV_O_RHO = 3, TV_O_SIGMA, TV_O_CHI, TV_O_EPS, TV_O_NU, TV_O_NUFRAC, TV_O_R, TV_O_END };

typedef struct {
    int32_t status;    /* lvec_status */
    int32_t unchanged; /* on error: 1 if every object passed in is byte-for-byte as before */
    int32_t rev;       /* out.rev, chk.rev, st.rev0 */
    uint32_t regime, flags, mismatch;
    int64_t t0;
    uint64_t rate_hi, rate_lo;
    uint32_t nr;       /* number of valid r[] */
    double r[TV_NR];
} tv_res;

/* Float-vs-double category of an operation, set by the generator from the
 * case (double state and configuration): nominal, stressed (e > 0.6, or
 * |kappa0| > 1, or more than 2 revolutions from the anchor with a float
 * mean motion), or not compared (m > 0.99: the float inputs alone move
 * D - I2, so the averages differ by the conditioning, not the arithmetic). */
enum { TV_CAT_NOMINAL = 0, TV_CAT_STRESSED = 1, TV_CAT_NONE = 2 };

/* Comparison class of a real result (tolerances in target_test.c). */
enum {
    TV_C_UNIT = 0,  /* dimensionless O(1) (unit vectors, F, G, ...): absolute */
    TV_C_ANGLE = 1, /* angle in [-pi, pi]: absolute, compared modulo 2 pi */
    TV_C_NU = 2,    /* continuous true anomaly: absolute */
    TV_C_REL = 3    /* dimensional (L, D, R, t_nut, ...): relative */
};
/** Class of result slot k of operation op. */
static inline int tv_class(unsigned op, unsigned k)
{
    switch (op) {
    case TV_INIT_OMEGA:
    case TV_INIT_LT:
    case TV_REANCHOR_EPOCH:
    case TV_REANCHOR_L:
        if (k == TV_ST_NU0) {
            return TV_C_ANGLE;
        }
        return (k == TV_ST_TNUT || k == TV_ST_WM1 || k == TV_ST_L || k == TV_ST_D ||
                k == TV_ST_KSCALE) ? TV_C_REL : TV_C_UNIT;
    case TV_PREDICT:
    case TV_PREDICT_SUN:
        if (k < TV_O_RHO) {
            return TV_C_UNIT;
        }
        return (k == TV_O_NU) ? TV_C_NU : (k == TV_O_R) ? TV_C_REL : TV_C_ANGLE;
    case TV_SUN_CHECK:
        return TV_C_ANGLE;
    default:
        return TV_C_REL;
    }
}

#define tv_exec LVEC_SYM(tv_exec)
int tv_exec_f32(const tv_in *in, const tv_cfg *cfgs, tv_res *res);
int tv_exec_f64(const tv_in *in, const tv_cfg *cfgs, tv_res *res);

#endif
