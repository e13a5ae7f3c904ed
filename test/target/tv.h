/*
 * tv.h - target test vectors: one operation on the flight API, its inputs
 * and its results, in a form that does not depend on the build's precision
 * (doubles and integers). The same executor (tv_exec.c, compiled per
 * precision) runs an operation on the host, where test/target/gen_vectors.c
 * records the expected results into build/tv/tv_vectors.h, and on the
 * targets, where test/target/target_test.c compares against them.
 *
 * Only the public API is used: a state is opaque storage, its contents are
 * reported through lvec_*_diag, and its bytes through their CRC-32 (the
 * same bytes on host and target of one precision: the layout has no
 * padding and every target is little-endian).
 */
#ifndef TV_H
#define TV_H

#include <stdint.h>

/* Operations. The state they act on is the executor's current state; the
 * checkpoint ones use the executor's checkpoint buffer. */
enum {
    TV_INIT_OMEGA = 0,     /* lvec_init_omega(st, cfg, v[0..2], v[3..6], t) */
    TV_INIT_LT = 1,        /* lvec_init_lt(st, cfg, v[0..2], v[3], v[4], t) */
    TV_PREDICT = 2,        /* lvec_predict(st, t, out) */
    TV_PREDICT_ANGLES = 3, /* lvec_predict_angles(st, t, out, ang) */
    TV_PREDICT_SUN = 4,    /* lvec_predict_sun(st, v[0..2], rev, out) */
    TV_SUN_CHECK = 5,      /* lvec_sun_check(st, v[0..2], t, chk) */
    TV_REANCHOR_EPOCH = 6, /* lvec_reanchor_epoch(st, t) */
    TV_REANCHOR_L = 7,     /* lvec_reanchor_l(st, v[0..2], t) */
    TV_DIAG = 8,           /* lvec_diag(st, diag) */
    TV_CHECKPOINT = 9,     /* lvec_checkpoint(st, buf, rev ? rev : LVEC_CKPT_SIZE, used) */
    TV_RESTORE = 10,       /* lvec_restore(st, buf', rev ? rev : used): buf' = the last
                            * checkpoint with byte v[0] xor v[1], and with v[2] != 0
                            * its CRC recomputed (a well-formed checkpoint of other
                            * contents) */
    TV_FLIP = 11,          /* xor byte v[0] of the current state with v[1] (no call) */
                           /* (byte indices: v < 0 counts from the end) */
    TV_FORGET = 12,        /* zero the current state (never initialised) */
    TV_SQRT = 13,          /* the port's double sqrt(v[0]) (port/common/tgt_sqrt.c) */
    TV_NOPS = 14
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
    int32_t rev;       /* lvec_predict_sun: rev; checkpoint, restore: the length (0: full) */
    int64_t t;         /* t0 or t [ms] */
    double v[7];
} tv_in;

/* Real results, by operation:
 *   init, re-anchor, diag, restore: the telemetry (lvec_*_diag), TV_D_* slots;
 *   predict, predict_sun: l_O[3] nu nu_frac R (TV_O_*);
 *   predict_angles: those and rho sigma chi eps_L;
 *   sun_check: nu_sun nu_kepler dnu;   sqrt: the root. */
enum {
    TV_D_NU0, TV_D_L0, /* 3 */
    TV_D_L = TV_D_L0 + 3, TV_D_D, TV_D_COSLZ, TV_D_F, TV_D_G, TV_D_K2, TV_D_SEP, TV_D_TNUT,
    TV_D_KAPPA0, TV_D_KAPPA1, TV_D_PERIOD, TV_D_END
};
enum { TV_O_L = 0, TV_O_NU = 3, TV_O_NUFRAC, TV_O_R, TV_O_RHO, TV_O_SIGMA, TV_O_CHI, TV_O_EPS, TV_O_END };
#define TV_NR TV_D_END

typedef struct {
    int32_t status;    /* lvec_status */
    int32_t unchanged; /* on error: 1 if every object passed in is byte-for-byte as before */
    int32_t rev;       /* out.rev, chk.rev, diag.rev0 */
    uint32_t regime, flags, mismatch; /* diag.regime, diag.flags; chk.mismatch */
    int64_t t0;        /* diag.t0 */
    uint32_t crc;      /* state ops: CRC-32 of the state's bytes; checkpoint: of the bytes written */
    uint32_t used;     /* checkpoint: *used */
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
    TV_C_UNIT = 0,  /* dimensionless O(1) (unit vectors, F, G, kappa, ...): absolute */
    TV_C_ANGLE = 1, /* angle in [-pi, pi]: absolute, compared modulo 2 pi */
    TV_C_NU = 2,    /* continuous true anomaly: absolute */
    TV_C_REL = 3,   /* dimensional (L, D, R, period_nu): relative */
    TV_C_NONE = 4   /* never compared with double: k2, sep, t_nut inherit the
                     * conditioning of D - I2 (bit-for-bit with the host float only) */
};

/** True for the operations whose results are the state's telemetry. */
static inline int tv_state_op(unsigned op)
{
    return op == TV_INIT_OMEGA || op == TV_INIT_LT || op == TV_REANCHOR_EPOCH ||
           op == TV_REANCHOR_L || op == TV_DIAG || op == TV_RESTORE;
}

/** True for the predictions (out, and the angles). */
static inline int tv_out_op(unsigned op)
{
    return op == TV_PREDICT || op == TV_PREDICT_ANGLES || op == TV_PREDICT_SUN;
}

/** Class of result slot k of operation op. */
static inline int tv_class(unsigned op, unsigned k)
{
    if (tv_state_op(op)) {
        if (k == TV_D_NU0) {
            return TV_C_ANGLE;
        }
        if (k == TV_D_K2 || k == TV_D_SEP || k == TV_D_TNUT) {
            return TV_C_NONE;
        }
        return (k == TV_D_L || k == TV_D_D || k == TV_D_PERIOD) ? TV_C_REL : TV_C_UNIT;
    }
    if (tv_out_op(op)) {
        if (k < TV_O_NU) {
            return TV_C_UNIT;
        }
        return (k == TV_O_NU) ? TV_C_NU : (k == TV_O_R) ? TV_C_REL : TV_C_ANGLE;
    }
    if (op == TV_SUN_CHECK) {
        return TV_C_ANGLE;
    }
    return TV_C_REL;
}

/** Float-vs-double deviation of a (this build) against b (double), by class
 *  (azimuths are scaled to a displacement on the sphere by the caller). */
static inline double tv_dev(unsigned op, unsigned k, double a, double b)
{
    double d = a > b ? a - b : b - a;
    switch (tv_class(op, k)) {
    case TV_C_ANGLE: {
        double w = d > 6.283185307179586 ? d - 6.283185307179586 : 6.283185307179586 - d;
        return d < w ? d : w;
    }
    case TV_C_REL:
        return b == 0.0 ? d : d / (b < 0.0 ? -b : b);
    default:
        return d;
    }
}

/* The executor of each precision (the host generator links both). */
int tv_exec_f32(const tv_in *in, const tv_cfg *cfgs, tv_res *res);
int tv_exec_f64(const tv_in *in, const tv_cfg *cfgs, tv_res *res);
#if defined(LVEC_DOUBLE) && LVEC_DOUBLE
#define tv_exec tv_exec_f64
#else
#define tv_exec tv_exec_f32
#endif

#endif
