/*
 * bench_kern.c - the module's internal kernels for the benches, and the RK4
 * of the averaged equation they are compared with (see bench_case.h).
 *
 * This file includes the flight module of its precision (fsw/lvec_module.c)
 * to reach its static kernels, compiled with the library's flags; its copy of
 * the public calls is renamed (LVEC_API below) so that the benches time the
 * library's own lvec_f32_* / lvec_f64_* and this copy only lends its kernels.
 * Compiled per precision (-DLVEC_DOUBLE); the names of bench_case.h carry it.
 */
#define LVEC_API(name) LVEC_PREC_(probe_##name)
#include "lvec_module.c"

#include "bench_case.h"

static void rhs(lvec_real k0, lvec_real s, lvec_real c, const lvec_real l[3], lvec_real d[3])
{
    /* kappa0 (s, 0, c) x l */
    d[0] = -k0 * c * l[1];
    d[1] = k0 * (c * l[0] - s * l[2]);
    d[2] = k0 * s * l[1];
}

void rk4_avg(lvec_real kappa0, const lvec_real l_a[3], lvec_real nu_a, lvec_real nu_b,
             uint32_t n, lvec_real l_b[3])
{
    lvec_real h = (nu_b - nu_a) / (lvec_real)n, l[3], s0, c0, sm, cm, s1, c1;
    lvec_real k1[3], k2[3], k3[3], k4[3], y[3];
    int i;
    l[0] = l_a[0];
    l[1] = l_a[1];
    l[2] = l_a[2];
    lvec_sincos(nu_a, &s0, &c0);
    for (uint32_t j = 0; j < n; j++) { /* bound: n */
        lvec_real nu = nu_a + h * (lvec_real)j;
        lvec_sincos(nu + LVEC_R(0.5) * h, &sm, &cm);
        lvec_sincos(nu + h, &s1, &c1);
        rhs(kappa0, s0, c0, l, k1);
        for (i = 0; i < 3; i++) {
            y[i] = l[i] + LVEC_R(0.5) * h * k1[i];
        }
        rhs(kappa0, sm, cm, y, k2);
        for (i = 0; i < 3; i++) {
            y[i] = l[i] + LVEC_R(0.5) * h * k2[i];
        }
        rhs(kappa0, sm, cm, y, k3);
        for (i = 0; i < 3; i++) {
            y[i] = l[i] + h * k3[i];
        }
        rhs(kappa0, s1, c1, y, k4);
        for (i = 0; i < 3; i++) {
            l[i] += h / LVEC_R(6.0) * (k1[i] + LVEC_R(2.0) * (k2[i] + k3[i]) + k4[i]);
        }
        s0 = s1;
        c0 = c1;
    }
    l_b[0] = l[0];
    l_b[1] = l[1];
    l_b[2] = l[2];
}

void BENCH_NAME(kern_sincos)(lvec_real x, lvec_real *s, lvec_real *c) { lvec_sincos(x, s, c); }
lvec_real BENCH_NAME(kern_atan2)(lvec_real y, lvec_real x) { return lvec_atan2(y, x); }
lvec_real BENCH_NAME(kern_kepler)(lvec_real M, lvec_real e, lvec_real *c, lvec_real *s)
{
    return lvec_kepler_nu(M, e, c, s);
}
int BENCH_NAME(kern_polhode)(const lvec_real I[3], lvec_real L, lvec_real D, lvec_real cz)
{
    lvec_polhode ph;
    static const lvec_real k_z[3] = {LVEC_R(0.0), LVEC_R(0.0), LVEC_R(1.0)};
    return (int)lvec_polhode_avg(I, k_z, L, D, cz, LVEC_R(1.0e-3), &ph);
}
void BENCH_NAME(kern_agm)(lvec_real m, lvec_real *agm, lvec_real *s) { lvec_ellip_agm(m, LVEC_R(1.0) - m, agm, s); }
int BENCH_NAME(kern_period)(uint64_t period_ns)
{
    uint64_t hi, lo;
    return lvec_phase_rate_period(period_ns, &hi, &lo) ? 1 : 0;
}
/* The validity step of a build alone (lvec_validity_of, model/validity.c): its inputs formed
 * from a state as the build forms them (the principal frame, the polhode, kappa),
 * kern_validity_prep, then kern_validity writes the indicators, class and bound into the
 * blocks of a scratch state (not sealed) - the call the build makes, with the same arguments. */
static struct {
    lvec_cfg cfg;
    lvec_prim pr;
    lvec_build_in b;
} vk;
int BENCH_NAME(kern_validity_prep)(const lvec_state *st)
{
    const lvec_model *m = &lvec_cimpl(st)->model;
    vk.cfg = m->cfg;
    vk.pr = m->prim;
    if (lvec_principal_of(&vk.cfg, vk.b.I_P, vk.b.k_P, NULL) != LVEC_OK ||
        lvec_polhode_avg(vk.b.I_P, vk.b.k_P, vk.pr.L, vk.pr.D, vk.pr.cos_lk, vk.cfg.sep_tol, &vk.b.ph) != LVEC_OK) {
        return 1;
    }
    vk.b.a0 = vk.cfg.a0;
    vk.b.a1 = vk.cfg.a1;
    vk.b.kap.k0 = m->kappa0;
    vk.b.kap.k1 = m->kappa1;
    return 0;
}
void BENCH_NAME(kern_validity)(lvec_state *scratch)
{
    lvec_validity_of(&vk.cfg, &vk.pr, &vk.b, lvec_impl(scratch));
}
/* 1 if the scratch state's validity (c0, c1, class, reasons) differs from st's. */
int BENCH_NAME(kern_validity_differs)(const lvec_state *scratch, const lvec_state *st)
{
    const lvec_state_impl *a = lvec_cimpl(scratch), *b = lvec_cimpl(st);
    return a->core.c0 != b->core.c0 || a->core.c1 != b->core.c1 || a->model.validity != b->model.validity ||
           a->model.reasons != b->model.reasons;
}
/* The orbit phase of a state at t: fixed-point product and the angle. */
lvec_real BENCH_NAME(kern_phase)(const lvec_state *st, lvec_time_t t)
{
    const lvec_orbit *o = &lvec_cimpl(st)->core.orb;
    int64_t rev;
    uint64_t fr;
    lvec_phase_at(o->rate_hi, o->rate_lo, t - o->t_peri, &rev, &fr);
    return lvec_phase_angle(fr);
}
/* The integrity check a prediction runs on the blocks it reads. */
int BENCH_NAME(kern_state_check)(const lvec_state *st) { return (int)lvec_check_predict(lvec_cimpl(st)); }
/* The bytes of the state's blocks (state/layout.h): the core that every
 * prediction reads, the a1 block (0 in a build without it), the model block. */
uint32_t BENCH_NAME(kern_core_bytes)(void) { return (uint32_t)sizeof(lvec_core); }
uint32_t BENCH_NAME(kern_a1_bytes)(void)
{
#if LVEC_WITH_A1
    return (uint32_t)sizeof(lvec_a1blk);
#else
    return 0u;
#endif
}
uint32_t BENCH_NAME(kern_model_bytes)(void) { return (uint32_t)sizeof(lvec_model); }
/* The orbital period [ms] of a state, from its fixed-point mean motion. */
lvec_real BENCH_NAME(kern_period_ms)(const lvec_state *st)
{
    return LVEC_R(1.0) / ((lvec_real)lvec_cimpl(st)->core.orb.rate_hi * LVEC_R(5.42101086242752217e-20));
}
