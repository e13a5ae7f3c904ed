/*
 * dop853.h - adaptive explicit Runge-Kutta integrator, Dormand-Prince 8(5,3)
 * (host side, double). In-house implementation of the method of
 * E. Hairer, S.P. Norsett, G. Wanner, "Solving Ordinary Differential
 * Equations I", 2nd ed., Springer 1993, Sec. II.10 (the DOP853 pair of
 * Dormand & Prince): 12 stages, 8th-order solution, a combined 5th/3rd-order
 * error estimate, step-size control on rtol/atol.
 *
 * Output: the integrator lands exactly on every requested output time (a step
 * that would pass the next output time is shortened to end on it; the step
 * size proposed by the controller is kept for the step after). There is no
 * dense output.
 *
 * Dimension n <= DOP853_NMAX; all work arrays live on the stack.
 */
#ifndef LVEC_DOP853_H
#define LVEC_DOP853_H

#define DOP853_NMAX 16

/* Right-hand side: dy = f(t, y). */
typedef void (*dop853_rhs)(double t, const double *y, double *dy, void *ctx);
/* Called at every output time. A non-zero return stops the run (DOP853_STOPPED). */
typedef int (*dop853_out)(double t, const double *y, void *ctx);
/* Optional projection after every accepted step (e.g. renormalise a quaternion). */
typedef void (*dop853_proj)(double t, double *y, void *ctx);

enum {
    DOP853_OK = 0,
    DOP853_E_ARG = 1,       /* bad argument: n, tolerances, grid not ascending or before t0 */
    DOP853_E_STEPS = 2,     /* max_steps attempted steps exceeded */
    DOP853_E_STEPSIZE = 3,  /* step size underflow (|h| below 1e-14 |t|) */
    DOP853_E_NONFINITE = 4, /* the state or its derivative became NaN/Inf */
    DOP853_STOPPED = 5      /* the output callback asked to stop */
};

typedef struct {
    double rtol;      /* [-] relative tolerance, > 0 */
    double atol;      /* [units of y] absolute tolerance, >= 0 (rtol and atol not both tiny) */
    double h0;        /* [units of t] initial step; 0 = automatic choice */
    double hmax;      /* [units of t] largest step; 0 = no limit */
    long max_steps;   /* bound on attempted steps (accepted + rejected), > 0 */
    dop853_proj proj; /* may be NULL */
} dop853_opts;

/* Output grid: t[k] if t != NULL, else t_first + k * dt; k = 0 .. n-1, ascending, >= t0. */
typedef struct {
    const double *t;  /* [units of t] or NULL */
    double t_first;   /* [units of t] */
    double dt;        /* [units of t] > 0 when t == NULL */
    long n;           /* number of output points, >= 0 */
} dop853_grid;

typedef struct {
    long n_accept;    /* accepted steps */
    long n_reject;    /* rejected steps */
    long n_rhs;       /* right-hand-side evaluations */
    double h_last;    /* [units of t] last step size proposed by the controller */
    double t_reached; /* [units of t] time of the last accepted step */
} dop853_stats;

/* Sensible defaults: rtol 1e-10, atol 1e-12, automatic h0, no hmax, 1e8 steps, no projection. */
dop853_opts dop853_default_opts(void);

/*
 * Integrate y' = f(t, y) from t0 (y holds y(t0) on entry, the state at the last
 * output time on return), calling on_out (may be NULL) at every grid time.
 * stats may be NULL. Returns a DOP853_* code; on an error y is the state at the
 * last accepted step.
 */
int dop853_run(dop853_rhs f, void *ctx, int n, double t0, double *y,
               const dop853_grid *grid, const dop853_opts *opt,
               dop853_out on_out, dop853_stats *stats);

/*
 * Fixed-step mode (no error control), n_steps equal steps from t0 to t1:
 * for convergence-order checks. Returns DOP853_OK or DOP853_E_ARG.
 */
int dop853_fixed(dop853_rhs f, void *ctx, int n, double t0, double *y,
                 double t1, long n_steps);

#endif /* LVEC_DOP853_H */
