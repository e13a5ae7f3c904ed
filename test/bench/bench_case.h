/*
 * bench_case.h - the nominal case of the benches (host and targets): the
 * configuration of README's gnc_init example (1 au, e = 0.0167, integer
 * period), a body rate mostly about the largest moment, and the RK4
 * comparison and the kernels (bench_kern.c). Precision-generic: the short
 * names of -DLVEC_DOUBLE.
 */
#ifndef BENCH_CASE_H
#define BENCH_CASE_H

#include "lvec_short.h"

#ifndef LVEC_R
#if LVEC_DOUBLE
#define LVEC_R(x) (x)
#else
#define LVEC_R(x) (x##f)
#endif
#endif

/* Bench helpers of one precision link next to those of the other on the
 * host (bench_host): their names carry it. */
#define BENCH_NAME(name) LVEC_PREC_(name)

/** The nominal configuration; e and period_ns as given (period_ns 0: from mu, p, e). */
static inline void bench_cfg(lvec_cfg *cfg, lvec_real e, uint64_t period_ns)
{
    (void)lvec_cfg_defaults(cfg);
    cfg->inertia_B[0] = LVEC_R(2000.0);
    cfg->inertia_B[1] = LVEC_R(1500.0);
    cfg->inertia_B[2] = LVEC_R(1000.0);
    cfg->a0 = LVEC_R(2.3e-5);
    cfg->r0 = LVEC_R(1.495978707e11);
    cfg->mu = LVEC_R(1.32712440018e20);
    cfg->p = LVEC_R(1.4915e11);
    cfg->e = e;
    cfg->t_peri = 0;
    cfg->period_ns = period_ns;
}
#define BENCH_E LVEC_R(0.0167)
#define BENCH_PERIOD_NS UINT64_C(31429729536913344) /* 2 pi / n of this orbit [ns] */
#define BENCH_T0 INT64_C(10000000000)               /* [ms] epoch of the anchor */
static const lvec_real bench_w[3] = {LVEC_R(0.05), LVEC_R(0.02), LVEC_R(0.3)};
static const lvec_real bench_q[4] = {LVEC_R(0.9238795), LVEC_R(0.0), LVEC_R(0.3826834), LVEC_R(0.0)};

/**
 * RK4 of the averaged equation dl/dnu = kappa0 e_r x l (a1 = 0) in OXYZ,
 * e_r = (sin nu, 0, cos nu), from l_a at nu_a to nu_b in n equal steps;
 * e_r by lvec_sincos, twice per step (the end of a step is the start of
 * the next). What one would write without the closed form. (bench_kern.c)
 */
void BENCH_NAME(rk4_avg)(lvec_real kappa0, const lvec_real l_a[3], lvec_real nu_a, lvec_real nu_b,
                         uint32_t n, lvec_real l_b[3]);
#define rk4_avg BENCH_NAME(rk4_avg)

/* The module's kernels, as the library compiles them (bench_kern.c). */
void BENCH_NAME(kern_sincos)(lvec_real x, lvec_real *s, lvec_real *c);
lvec_real BENCH_NAME(kern_atan2)(lvec_real y, lvec_real x);
lvec_real BENCH_NAME(kern_kepler)(lvec_real M, lvec_real e, lvec_real *c, lvec_real *s);
int BENCH_NAME(kern_polhode)(const lvec_real I[3], lvec_real L, lvec_real D, lvec_real cz);
void BENCH_NAME(kern_agm)(lvec_real m, lvec_real *agm, lvec_real *s);
int BENCH_NAME(kern_period)(uint64_t period_ns);
lvec_real BENCH_NAME(kern_phase)(const lvec_state *st, lvec_time_t t);
int BENCH_NAME(kern_state_check)(const lvec_state *st);
lvec_real BENCH_NAME(kern_period_ms)(const lvec_state *st);
int BENCH_NAME(kern_validity_prep)(const lvec_state *st);
void BENCH_NAME(kern_validity)(lvec_state *scratch);
int BENCH_NAME(kern_validity_differs)(const lvec_state *scratch, const lvec_state *st);
uint32_t BENCH_NAME(kern_core_bytes)(void);
uint32_t BENCH_NAME(kern_a1_bytes)(void);
uint32_t BENCH_NAME(kern_model_bytes)(void);

#endif
