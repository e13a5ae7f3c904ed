/*
 * accuracy.c - lvec-accuracy: measure the flight module's accuracy.
 *   1. double build vs the exact averaged solution (long double, explicit
 *      rotation matrices, kappa0 formed independently from the body's known
 *      F: axisymmetric F = cos(theta0), triaxial F from the reference vectors);
 *   2. float build vs double build over 10 and 100 orbits, at epochs up to 30
 *      years after perihelion.
 * Usage: lvec-accuracy [--check] [--md FILE]
 *   --check  exit 1 when a bar is missed (bars: double 1e-10 rad; float vs
 *            double 1e-5 rad over 10 orbits, 1e-4 rad over 100 orbits, for the
 *            cases marked "bar": |kappa0| <= KAPPA_BAR)
 *   --md     also write the page docs/accuracy.md (Markdown) to FILE
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "avg_run.h"
#include "module_init.h"
#include "ref_avg.h"
#include "scenario.h"

#define AU 1.495978707e11
#define MU_SUN 1.32712440018e20
#define YEAR_S 31557600.0
#define KAPPA_BAR 0.5 /* float bars apply up to this |kappa0| (see the page) */

typedef struct {
    const char *name;
    double I[3], LB[3]; /* body, L in body frame */
    double F;           /* known <l.k> (independent reference) */
} body_t;

static const body_t bodies[] = {
    /* axisymmetric about z: F = L_z / |L| exactly */
    {"axisymmetric", {1500.0, 1500.0, 2000.0}, {90.0, -45.0, 900.0}, 0.0},
    /* triaxial rows of shared/vectors/polhode.csv (scipy reference), z circulating */
    {"triaxial z=min", {3.0, 2.0, 1.5}, {-6.1266809921701562, 1.8583554952499524, -14.648666460658553}, -0.87560065319498492},
    {"triaxial z=max", {2.0, 1.5, 3.0}, {16.936911781881406, -6.3284972869051996, 19.853238537485144}, 0.77998906068630425},
};

typedef struct {
    avg_row_t *rows;
    long n, cap;
} rows_t;

static int keep(const avg_row_t *r, void *ctx)
{
    rows_t *v = ctx;
    if (v->n == v->cap) {
        v->cap = v->cap ? 2 * v->cap : 1024;
        v->rows = realloc(v->rows, (size_t)v->cap * sizeof *v->rows);
        if (v->rows == NULL) {
            return 1;
        }
    }
    v->rows[v->n++] = *r;
    return 0;
}

static void qrot(const double q[4], const double vB[3], long double vO[3])
{
    long double w = q[0], x = q[1], y = q[2], z = q[3];
    vO[0] = (1 - 2 * (y * y + z * z)) * vB[0] + 2 * (x * y - w * z) * vB[1] + 2 * (x * z + w * y) * vB[2];
    vO[1] = 2 * (x * y + w * z) * vB[0] + (1 - 2 * (x * x + z * z)) * vB[1] + 2 * (y * z - w * x) * vB[2];
    vO[2] = 2 * (x * z - w * y) * vB[0] + 2 * (y * z + w * x) * vB[1] + (1 - 2 * (x * x + y * y)) * vB[2];
}

/* Build a scenario with the wanted kappa0 (|L| = 100, a0 scaled). */
static void make_scn(scenario_t *sc, const body_t *b, double kappa0, double e, double t0_years,
                     double orbits, long double *kappa_exact, long double l0[3])
{
    double q[4] = {0.8, -0.2, 0.5, 0.25}, qn = 0.0, L = 0.0, F = b->F, s;
    long double LO[3];
    int i;
    memset(sc, 0, sizeof *sc);
    for (i = 0; i < 4; i++) qn += q[i] * q[i];
    for (i = 0; i < 4; i++) sc->q_BO[i] = q[i] / sqrt(qn);
    for (i = 0; i < 3; i++) L += b->LB[i] * b->LB[i];
    L = sqrt(L);
    if (F == 0.0) {
        F = b->LB[2] / L;
    }
    sc->a0 = 2.3e-5;
    sc->r0 = AU;
    sc->mu = MU_SUN;
    sc->e = e;
    sc->p = AU * (1.0 - e * e);
    /* kappa0 = a0 F r0^2 / (|L| sqrt(mu p)): choose the scale s of L */
    /* the body's own rate (scaled to |L| = 100 kg m^2/s); a0 chosen for the wanted
     * |kappa0| = |a0 F| r0^2 / (|L| sqrt(mu p)) (kappa0 takes the sign of F) */
    s = 100.0 / L;
    sc->a0 = fabs(kappa0 * 100.0 * sqrt(MU_SUN * sc->p) / (F * AU * AU));
    for (i = 0; i < 3; i++) {
        sc->inertia_B[i] = b->I[i];
        sc->omega_B[i] = s * b->LB[i] / b->I[i];
    }
    {
        double LBs[3];
        long double Ls = 0.0L;
        for (i = 0; i < 3; i++) {
            LBs[i] = b->I[i] * sc->omega_B[i];
            Ls += (long double)LBs[i] * LBs[i];
        }
        Ls = sqrtl(Ls);
        qrot(sc->q_BO, LBs, LO);
        for (i = 0; i < 3; i++) l0[i] = LO[i] / Ls;
        *kappa_exact = (long double)sc->a0 * (long double)F * (long double)AU * (long double)AU /
                       (Ls * sqrtl((long double)MU_SUN * (long double)sc->p));
    }
    sc->t_peri = 0.0;
    sc->t_start = t0_years * YEAR_S;
    {
        double period = 2.0 * M_PI / (sqrt(MU_SUN / (sc->p * sc->p * sc->p)) * pow(1.0 - e * e, 1.5));
        sc->t_end = sc->t_start + orbits * period;
        sc->dt = period / 97.0;
    }
}

static double max_angle(const rows_t *a, const rows_t *b)
{
    double w = 0.0;
    long k;
    for (k = 0; k < a->n && k < b->n; k++) {
        w = fmax(w, ref_angle(a->rows[k].l_O, b->rows[k].l_O));
    }
    return w;
}

int main(int argc, char **argv)
{
    static const double kappas[] = {0.01, 0.12, 0.5, 1.0, 5.0};
    static const double eccs[] = {0.0, 0.0167, 0.3, 0.9};
    static const double epochs[] = {0.0, 10.0, 30.0};
    int check = 0, fails = 0, i;
    FILE *md = NULL;
    double worst_d = 0.0, worst_f10 = 0.0, worst_f100 = 0.0;
    for (i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--check") == 0) {
            check = 1;
        } else if (strcmp(argv[i], "--md") == 0 && i + 1 < argc) {
            md = fopen(argv[++i], "w");
            if (md == NULL) {
                perror(argv[i]);
                return 2;
            }
        } else {
            fprintf(stderr, "usage: lvec-accuracy [--check] [--md FILE]\n");
            return 2;
        }
    }
    printf("%-16s %6s %6s %5s | %11s | %11s %11s\n", "body", "kappa0", "e", "t0[y]", "f64-exact",
           "f32-f64 10", "f32-f64 100");
    if (md != NULL) {
        fprintf(md,
                "# Accuracy of the flight module\n\n"
                "Generated by `make accuracy` (build/host/lvec-accuracy, sim_host/accuracy.c); do not edit.\n\n"
                "Each case runs the flight module through `lvec-sim`'s driver (`lvec_init_omega` at the epoch,\n"
                "`lvec_predict` on a grid of 97 points per orbit, 100 orbits) in both builds, and compares:\n\n"
                "- **f64 vs exact**: the double build against the exact averaged solution, evaluated in long\n"
                "  double by a separate implementation (explicit rotation matrices in OXYZ, Newton-Kepler to\n"
                "  convergence, test/support/ref_avg.c) with kappa0 formed from the body's *known* F\n"
                "  (axisymmetric: F = cos theta0; triaxial: F from the scipy reference vectors).\n"
                "- **f32 vs f64**: the float build against the double build, over the first 10 and all 100\n"
                "  orbits, at epochs 0, 10 and 30 years after perihelion (mission times up to 130 years).\n\n"
                "The orbit's period is passed as an integer (`lvec_cfg.period_ns`), as ground would upload it.\n"
                "Angles in radians; the largest over the grid.\n\n"
                "Why the float error grows with kappa0: the rotation phase is |Omega| (nu - nu0) with\n"
                "|Omega| = sqrt(1 + kappa0^2). kappa0 is known to the float build only to its inputs' rounding\n"
                "(a0, r0, mu, p, |L|, F: about 2e-7 relative together), so after N orbits the phase differs by\n"
                "about 2 pi N (kappa0^2/|Omega|) 2e-7: 1e-4 rad after 100 orbits at kappa0 = 1. The bars below\n"
                "are therefore checked for |kappa0| <= %.1f (kappa0 is about 0.12 F for a 10 m^2 sail 0.5 m off\n"
                "the centre of mass with |L| = 1000 kg m^2/s at 1 au); the larger kappa0 rows show the law.\n\n",
                KAPPA_BAR);
        fprintf(md, "| body | kappa0 | e | epoch [y] | f64 vs exact, 100 orbits [rad] | f32 vs f64, 10 orbits [rad] | f32 vs f64, 100 orbits [rad] | bar |\n|---|---|---|---|---|---|---|---|\n");
    }
    for (size_t ib = 0; ib < sizeof bodies / sizeof bodies[0]; ib++) {
        for (size_t ik = 0; ik < sizeof kappas / sizeof kappas[0]; ik++) {
            for (size_t ie = 0; ie < sizeof eccs / sizeof eccs[0]; ie++) {
                for (size_t ip = 0; ip < sizeof epochs / sizeof epochs[0]; ip++) {
                    scenario_t sc;
                    long double kx, l0[3], nu0;
                    rows_t d = {0}, f = {0};
                    char err[256];
                    double ed = 0.0, e10 = 0.0, e100 = 0.0;
                    long k, n10;
                    int bar = fabs(kappas[ik]) <= KAPPA_BAR;
                    make_scn(&sc, &bodies[ib], kappas[ik], eccs[ie], epochs[ip], 100.0, &kx, l0);
                    if (avg_run_f64(&sc, keep, &d, NULL, err, sizeof err) != 0 ||
                        avg_run_f32(&sc, keep, &f, NULL, err, sizeof err) != 0) {
                        fprintf(stderr, "lvec-accuracy: %s\n", err);
                        return 2;
                    }
                    nu0 = ref_nu_at(module_time_ms(sc.t_start), 0, MU_SUN, sc.p, sc.e);
                    for (k = 0; k < d.n; k++) {
                        long double nu = ref_nu_at(module_time_ms(d.rows[k].t), 0, MU_SUN, sc.p, sc.e), lx[3];
                        double lxd[3];
                        ref_closed(l0, nu0, nu, kx, lx);
                        lxd[0] = (double)lx[0];
                        lxd[1] = (double)lx[1];
                        lxd[2] = (double)lx[2];
                        ed = fmax(ed, ref_angle(d.rows[k].l_O, lxd));
                    }
                    n10 = d.n / 10;
                    for (k = 0; k < d.n; k++) {
                        double a = ref_angle(d.rows[k].l_O, f.rows[k].l_O);
                        e100 = fmax(e100, a);
                        if (k <= n10) {
                            e10 = fmax(e10, a);
                        }
                    }
                    (void)max_angle;
                    printf("%-16s %6.2f %6.4f %5.0f | %11.3e | %11.3e %11.3e%s\n", bodies[ib].name,
                           kappas[ik], eccs[ie], epochs[ip], ed, e10, e100, bar ? "" : "   (no bar)");
                    if (md != NULL) {
                        fprintf(md, "| %s | %.2f | %.4f | %.0f | %.2e | %.2e | %.2e | %s |\n",
                                bodies[ib].name, kappas[ik], eccs[ie], epochs[ip], ed, e10, e100,
                                bar ? "yes" : "no");
                    }
                    worst_d = fmax(worst_d, ed);
                    if (bar) {
                        worst_f10 = fmax(worst_f10, e10);
                        worst_f100 = fmax(worst_f100, e100);
                    }
                    if (ed > 1e-10 || (bar && (e10 > 1e-5 || e100 > 1e-4))) {
                        fails++;
                    }
                    free(d.rows);
                    free(f.rows);
                }
            }
        }
    }
    printf("worst: f64 vs exact %.3e rad (bar 1e-10); f32 vs f64 %.3e rad over 10 orbits (bar 1e-5), "
           "%.3e rad over 100 orbits (bar 1e-4), |kappa0| <= %.1f\n",
           worst_d, worst_f10, worst_f100, KAPPA_BAR);
    if (md != NULL) {
        fprintf(md, "\nWorst: f64 vs exact %.2e rad (bar 1e-10); f32 vs f64 %.2e rad over 10 orbits (bar 1e-5), %.2e rad over 100 orbits (bar 1e-4), over the cases with |kappa0| <= %.1f.\n",
                worst_d, worst_f10, worst_f100, KAPPA_BAR);
        fclose(md);
    }
    if (check && fails > 0) {
        printf("accuracy: %d case(s) miss a bar\n", fails);
        return 1;
    }
    return 0;
}
