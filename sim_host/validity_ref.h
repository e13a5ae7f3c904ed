/*
 * validity_ref.h - validity indicators, class and error bound of the averaged
 * prediction (docs/validity.md), written to be ported into the flight module:
 * no libm beyond sqrt, no allocation, bounded loops, a few hundred operations
 * at init and a per-prediction bound c0 + c1 |nu - nu0|.
 *
 * Reference implementation in double on the host; inputs are what the flight
 * module knows at init or re-anchoring.
 */
#ifndef LVEC_VALIDITY_REF_H
#define LVEC_VALIDITY_REF_H

/* Precision: double on the host (the reference); VR_FLOAT=1 compiles the same code in
 * float, as the flight module's float build would (used to count its instructions on
 * Cortex-M4F, test/target/validity_bench.c). */
#ifndef VR_FLOAT
#define VR_FLOAT 0
#endif
#ifndef VR_TRUSTED_INPUTS
#define VR_TRUSTED_INPUTS 0 /* 1: skip the domain checks (inputs already checked by the module) */
#endif
#if VR_FLOAT
typedef float vr_real;
#define VR_SQRT(x) __builtin_sqrtf(x)
#define VR_FABS(x) __builtin_fabsf(x)
#define VR_MEANTOL ((vr_real)3e-8)   /* vr_mean_inv: stop when a term is below this x the sum */
#else
typedef double vr_real;
#define VR_SQRT(x) sqrt(x)
#define VR_FABS(x) fabs(x)
#define VR_MEANTOL ((vr_real)1e-17)
#endif
#define VR_R(x) ((vr_real)(x))
#define VR_BIG ((vr_real)1e30)       /* "no limit" (fits float) */
#define VR_TINY ((vr_real)1e-30)     /* smallest divisor */
#define VR_TINY2 ((vr_real)1e-30)

/* Constants (docs/validity.md gives the evidence for each). */
/* axial wobble per unit amplitude (docs/validity.md, measured by fastspec):
 * dn: w_ax omega_n / (a (1 - sqrt(1-k^2))) in [0.45, 0.54] (median 0.50, max 1.2 near the separatrix);
 * cn: w_ax omega_n / a in [0.75, 1]; sn: [1, 1.32] */
#define VR_DN_AX 0.55
#define VR_CN_AX 1.0
/* bound coefficients: c0 = VR_C0 W, c1 = VR_C1 S */
#define VR_C0 1.5
#define VR_C1 0.25
#define VR_LAG 2.0      /* weight of the lag term in S (purespin family: rate / (kappa_a rate_p/omega_p) <= 0.31) */
#define VR_NUM0 16.0     /* c0 floor: VR_NUM0 u */
#define VR_NUM1 4.0      /* c1 floor: VR_NUM1 u (|kappa0| + |kappa1|)^2 */
/* class thresholds (docs/validity.md) */
#define VR_H_REF 5.0     /* [orbits] horizon the class speaks for */
#define VR_B_EPS 20.0    /* VALID: bound over VR_H_REF <= VR_B_EPS eps ... */
#define VR_B_ABS 0.05    /* ... and <= VR_B_ABS [rad] */
#define VR_EPS_DEG 0.02  /* eps_torque, eps_orbit */
#define VR_EPS_INV 0.1
#define VR_NUT_DEG 0.05  /* eps_nut */
#define VR_NUT_INV 0.5
#define VR_SEP_DEG 3.0   /* sep_margin */
#define VR_SEP_INV 1.0
#define VR_W_INV 0.3     /* [rad] wobble estimate */

/* Validity classes. */
enum { VR_VALID = 0, VR_DEGRADED = 1, VR_INVALID = 2 };

/* Reason bits: one per failed (or marginal) assumption. */
#define VR_R_TORQUE 0x01u    /* torque not small against the spin (eps_torque) */
#define VR_R_ORBIT 0x02u     /* orbit not slow against the spin (eps_orbit) */
#define VR_R_NUTATION 0x04u  /* orbit not slow against the nutation (eps_nut) */
#define VR_R_SLOWNUT 0x08u   /* torque not small against the nutation (eps_ax) */
#define VR_R_RESONANCE 0x10u /* precession near a multiple of the nutation (eps_res) */
#define VR_R_SEPARATRIX 0x20u /* the torque's wobble of D can reach the separatrix */
#define VR_R_SECULAR 0x40u   /* second-order drift per orbit too large (c1) */
#define VR_R_INPUT 0x80u     /* inputs out of the indicators' domain */

typedef struct {
    vr_real I[3];    /* [kg m^2] principal moments about body x, y, z, any order */
    vr_real L;       /* [kg m^2/s] |L| */
    vr_real D;       /* [kg m^2] |L|^2 / (2T) */
    vr_real t_nut;   /* [s] period of l.k in the body (the module's t_nut; 0 if none) */
    vr_real F;       /* [-] <l.k> (the module's F; its magnitude is used when l is fixed in the body) */
    vr_real a0, a1;  /* [N m] at r0 */
    vr_real r0, mu, p, e; /* [m], [m^3/s^2], [m], [-] */
    vr_real kappa0, kappa1; /* [-] the module's (only for the numerical floor) */
    vr_real u;       /* [-] unit roundoff of the module's build (2^-24 float, 2^-53 vr_real) */
} vr_in;

typedef struct {
    /* frequencies and rates */
    vr_real omega_p;   /* [rad/s] mean precession rate of the circulation axis about L */
    vr_real omega_n;   /* [rad/s] 2 pi / t_nut (0 if no nutation) */
    vr_real nudot_p;   /* [rad/s] orbit rate at perihelion */
    vr_real rate_p;    /* [rad/s] (|a0| + |a1|) (r0/rp)^2 / |L|: torque turning rate at perihelion */
    vr_real amp;       /* [-] amplitude of the oscillation of l.k (a, or a (1 - sqrt(1-k^2)) for dn) */
    /* indicators (dimensionless) */
    vr_real eps_torque; /* rate_p / (|L|/Imax) */
    vr_real eps_orbit;  /* nudot_p / (|L|/Imax) */
    vr_real eps;        /* max of the two (the first-order scale) */
    vr_real kappa_a;    /* rate_p / nudot_p = (|a0|+|a1|) r0^2 / (|L| sqrt(mu p)) */
    vr_real eps_nut;    /* nudot_p / omega_n */
    vr_real eps_tr;     /* rate_p / omega_p: transverse wobble */
    vr_real eps_ax;     /* rate_p amp / omega_n: axial (nutation) wobble */
    vr_real res;        /* resonance proximity: min |n omega_p - j omega_n| / omega_p over the listed lines */
    vr_real res_ratio;  /* omega_p / omega_n */
    vr_real eps_res;    /* rate_p X / min detuning: wobble of the nearest resonant line */
    vr_real sep_margin; /* |D - I2| / (wobble of D), large is safe */
    vr_real W;          /* [rad] wobble estimate eps_tr + eps_ax + eps_res */
    vr_real S;          /* [rad/rad] secular strength: kappa_a (VR_LAG rate_p/omega_p + eps_res + [F = 0] (eps_ax + rate_p/omega_n)) */
    /* result */
    int cls;           /* VR_VALID, VR_DEGRADED, VR_INVALID */
    unsigned reasons;  /* VR_R_* */
    vr_real c0;         /* [rad] err_bound = c0 + c1 |nu - nu0| */
    vr_real c1;         /* [rad/rad] */
} vr_out;

/* Evaluate the indicators, class, reasons and bound coefficients. Returns 0,
 * or -1 on inputs outside the domain (then cls = VR_INVALID, reasons has
 * VR_R_INPUT). */
int vr_eval(const vr_in *restrict in, vr_out *restrict out);

/* The bound at |nu - nu0| = dnu [rad]: c0 + c1 dnu. */
vr_real vr_bound(const vr_out *o, vr_real dnu);

/* <1/(1 + Q sn^2(u|m))> over a period, m1 = 1 - m > 0, Q >= 0 (exposed for the tests). */
vr_real vr_mean_inv(vr_real Q, vr_real m1, int *iterations);

#endif
