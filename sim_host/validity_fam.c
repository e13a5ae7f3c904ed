/*
 * validity_fam.c - see validity_fam.h.
 */
#include "validity_fam.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "montecarlo.h"



void fam_scenario(const fam_spec *f, scenario_t *sc)
{
    double n2 = 0.0, L, Imax, g, nudp, A, P;
    int j;
    memset(sc, 0, sizeof *sc);
    for (j = 0; j < 3; j++) n2 += f->lB[j] * f->lB[j];
    Imax = fmax(f->I[0], fmax(f->I[1], f->I[2]));
    L = f->w_spin * Imax;
    for (j = 0; j < 3; j++) {
        sc->inertia_B[j] = f->I[j];
        sc->omega_B[j] = L * f->lB[j] / sqrt(n2) / f->I[j];
    }
    {   /* a fixed generic attitude */
        const double q[4] = {0.8, 0.3, -0.4, 0.33};
        double qn = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
        for (j = 0; j < 4; j++) sc->q_BO[j] = q[j] / qn;
    }
    sc->e = f->e;
    sc->p = sc->r0 = 1e7;
    g = 1.0 + sc->e;
    nudp = f->eps * L / Imax;
    sc->mu = pow(nudp * sc->p * sc->p / (g * g), 2) / sc->p;
    A = f->f * L * nudp / (g * g);
    sc->a0 = (1.0 - f->a1share) * A;
    sc->a1 = f->a1share * A;
    P = 2.0 * M_PI / (sqrt(sc->mu / (sc->p * sc->p * sc->p)) * pow(1.0 - sc->e * sc->e, 1.5));
    sc->t_peri = -floor(f->M0 * P * 1000.0) / 1000.0;
    sc->t_start = 0.0;
    sc->dt = floor(P / (double)f->rows_orbit * 1000.0) / 1000.0;
    sc->t_end = ceil(f->orbits * (double)f->rows_orbit) * sc->dt;
}


void fam_run(const scenario_t *sc, fam_res *r, int keep)
{
    char msg[256];
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    long k, n = scenario_rows(sc);
    int j, m = 0;
    vr_in vi;
    memset(r, 0, sizeof *r);
    r->rows = n;
    r->err = malloc((size_t)n * 2 * sizeof(double));
    if (r->err == NULL) {
        r->rc = -1;
        return;
    }
    r->nu = r->err + n;
    r->rc = mc_compare(sc, r->err, r->nu, &r->info, msg, sizeof msg);
    mc_vr_in(sc, &r->info, &vi);
    vr_eval(&vi, &r->vo);
    if (r->rc != 0) {
        fprintf(stderr, "family run failed: %s\n", msg);
    } else {
        for (k = 0; k < n; k++) {
            int o = (int)(fabs(r->nu[k] - r->nu[0]) / (2.0 * M_PI));
            r->err_max = fmax(r->err_max, r->err[k]);
            r->worst = fmax(r->worst, r->err[k] / vr_bound(&r->vo, fabs(r->nu[k] - r->nu[0])));
            if (o < 8) r->err_orb[o] = fmax(r->err_orb[o], r->err[k]);
        }
        r->dnu_end = fabs(r->nu[n - 1] - r->nu[0]);
        /* complete orbits only */
        {
            int no = (int)(fabs(r->nu[n - 1] - r->nu[0]) / (2.0 * M_PI));
            for (j = 1; j < no && j < 8; j++) {
                double x = 2.0 * M_PI * ((double)j + 0.5);
                sx += x;
                sy += r->err_orb[j];
                sxx += x * x;
                sxy += x * r->err_orb[j];
                m++;
            }
            if (m >= 2) {
                r->rate = (sxy - sx * sy / m) / (sxx - sx * sx / m);
                r->c0_fit = (sy - r->rate * sx) / m;
            }
        }
    }
    if (!keep) fam_free(r);
}

void fam_free(fam_res *r)
{
    free(r->err);
    r->err = r->nu = NULL;
}

void fam_print(const char *name, double x, const fam_res *r)
{
    printf("%s\t%.6g\t%d\t%.4e\t%.4e\t%.4e\t%.4e\t%.4e\t%.4e\t%.4e\t%.4e\t%.4e\t%.4e\t%.4e\t%.4e\t%.4e\t%.4e\t%.5g\t%.4g\t%.4g\t%.4g",
           name, x, r->rc, r->err_max, r->err_orb[0], r->err_orb[1], r->err_orb[2], r->err_orb[3], r->rate, r->c0_fit,
           r->vo.eps, r->vo.eps_tr, r->vo.eps_ax, r->vo.eps_res, r->vo.W, r->vo.kappa_a, r->vo.eps_nut, r->vo.res_ratio,
           r->vo.res, r->info.F, r->vo.sep_margin);
    printf("\t%.4g\t%.4g\n", r->vo.S, r->worst);
}

void fam_level_point(const double I[3], double sep, double frac, double lB[3])
{
    double Is[3] = {I[0], I[1], I[2]}, ls[3], t;
    int ord[3] = {0, 1, 2}, i, j;
    for (i = 0; i < 2; i++)
        for (j = 0; j < 2 - i; j++)
            if (Is[j] > Is[j + 1]) {
                int k = ord[j];
                t = Is[j];
                Is[j] = Is[j + 1];
                Is[j + 1] = t;
                ord[j] = ord[j + 1];
                ord[j + 1] = k;
            }
    mc_level_point(Is, Is[1] + sep * (Is[2] - Is[0]), frac, ls);
    for (i = 0; i < 3; i++) lB[ord[i]] = ls[i];
}

const char *const fam_names[] = {"slownut", "slownut_eps", "fzero_eps", "sep_mid", "sep_circ", "resonance", "epsnut",
                                 "axisym", "axisym_pair", "purespin", "purespin_a0", "secular_a0", "secular_orb", NULL};
const char *const fam_doc[] = {
    "axisymmetric, symmetry axis x (moment Is), z in the equal pair 2 (F = 0), L at cos 0.6 from x: the nutation slows as Is -> 2; x = Is",
    "the slownut body at Is = 1.9, eps halved twice (spin and a0 doubled: kappa fixed); x = eps",
    "triaxial 1, 3, 2 (z the middle moment: F = 0), sep = -0.25, eps halved twice; x = eps",
    "triaxial 1, 3, 2 (z the middle moment: F = 0), approaching the separatrix from below; x = |sep|",
    "triaxial 2, 3, 1 (z the smallest moment, circulating: F != 0), approaching the separatrix from below; x = |sep|",
    "axisymmetric prolate, symmetry axis x = 0.8, z in the pair 2 (F = 0): omega_p / omega_n = 0.8 / (1.2 cos) crosses 1 at cos = 2/3; x = cos of L from x",
    "the slownut body at Is = 1.9, torque rate fixed, the orbit rate raised (eps_nut = orbit rate / omega_n up to 1); x = eps (orbit)",
    "z the symmetry axis (F != 0), moments 2(1 +- delta/2), 2(1 -+ delta/2), 1; x = delta",
    "z in the pair of a near-axisymmetric body (symmetry axis x = 1, pair 2(1 +- delta/2)): F = 0; x = delta",
    "near a pure spin about z = the smallest moment (2, 1.6, 1), at an angle th; x = th [rad]",
    "the purespin body at th = 0.01, torque scaled (f = kappa_a); x = f",
    "a triaxial F = 0 body with secular growth (MC calib seed 1 sample 67), torque scaled; x = f = kappa_a",
    "the same body, orbit rate scaled at fixed torque rate; x = eps (orbit)",
    NULL};

static const double sample67_I[3] = {2.32875, 2.44039, 1.50424};
static const double sample67_w[3] = {0.140419, 0.262334, 0.0921528};

static void fam_base(fam_spec *f)
{
    memset(f, 0, sizeof *f);
    f->w_spin = 0.3;
    f->e = 0.0;
    f->eps = 4e-3;
    f->f = 0.5;
    f->orbits = 4.0;
    f->rows_orbit = 200;
    f->M0 = 0.1;
}

static void set3(double v[3], double a, double b, double c)
{
    v[0] = a;
    v[1] = b;
    v[2] = c;
}

#define PICK(arr) do { if (k >= (int)(sizeof arr / sizeof arr[0])) return -1; *x = arr[k]; } while (0)

int fam_point(const char *name, int k, fam_spec *f, double *x)
{
    fam_base(f);
    if (k < 0) return -1;
    if (strcmp(name, "slownut") == 0) {
        static const double v[] = {1.0, 1.3, 1.6, 1.8, 1.9, 1.95, 1.975};
        PICK(v);
        set3(f->I, *x, 2.0, 2.0);
        set3(f->lB, 0.6, 0.48, 0.64);
    } else if (strcmp(name, "slownut_eps") == 0) {
        static const double v[] = {4e-3, 2e-3, 1e-3};
        PICK(v);
        set3(f->I, 1.9, 2.0, 2.0);
        set3(f->lB, 0.6, 0.48, 0.64);
        f->w_spin = 0.3 * 4e-3 / *x;
        f->eps = *x;
    } else if (strcmp(name, "fzero_eps") == 0) {
        static const double v[] = {4e-3, 2e-3, 1e-3};
        PICK(v);
        set3(f->I, 1.0, 3.0, 2.0);
        fam_level_point(f->I, -0.25, 0.5, f->lB);
        f->w_spin = 0.3 * 4e-3 / *x;
        f->eps = *x;
    } else if (strcmp(name, "sep_mid") == 0 || strcmp(name, "sep_circ") == 0) {
        static const double v[] = {1e-1, 3e-2, 1e-2, 3e-3, 1e-3, 3e-4, 1e-4, 3e-5};
        int mid = strcmp(name, "sep_mid") == 0;
        PICK(v);
        set3(f->I, mid ? 1.0 : 2.0, 3.0, mid ? 2.0 : 1.0);
        fam_level_point(f->I, -*x, 0.5, f->lB);
    } else if (strcmp(name, "resonance") == 0) {
        static const double v[] = {0.5, 0.6, 0.64, 0.66, 0.665, 0.6667, 0.668, 0.67, 0.69, 0.75};
        double s;
        PICK(v);
        s = sqrt(1.0 - *x * *x);
        set3(f->I, 0.8, 2.0, 2.0);
        set3(f->lB, *x, 0.6 * s, 0.8 * s);
    } else if (strcmp(name, "epsnut") == 0) {
        static const double v[] = {5e-4, 1e-3, 2e-3, 4e-3, 8e-3, 1.6e-2, 3.2e-2};
        PICK(v);
        set3(f->I, 1.9, 2.0, 2.0);
        set3(f->lB, 0.6, 0.48, 0.64);
        f->eps = *x;
        f->f = 0.5 * 4e-3 / *x;
        f->orbits = *x >= 4e-3 ? 4.0 : 2.0;
    } else if (strcmp(name, "axisym") == 0 || strcmp(name, "axisym_pair") == 0) {
        static const double v[] = {0.3, 0.1, 0.03, 0.01, 1e-3, 1e-4, 0.0};
        PICK(v);
        if (name[6] == '\0') {
            set3(f->I, 2.0 * (1.0 + 0.5 * *x), 2.0 * (1.0 - 0.5 * *x), 1.0);
            set3(f->lB, 0.3, 0.4, 0.866);
        } else {
            set3(f->I, 1.0, 2.0 * (1.0 + 0.5 * *x), 2.0 * (1.0 - 0.5 * *x));
            set3(f->lB, 0.8, 0.36, 0.48);
        }
    } else if (strcmp(name, "purespin") == 0) {
        static const double v[] = {1e-1, 3e-2, 1e-2, 3e-3, 1e-3};
        PICK(v);
        set3(f->I, 2.0, 1.6, 1.0);
        set3(f->lB, sin(*x) * 0.6, sin(*x) * 0.8, cos(*x));
    } else if (strcmp(name, "purespin_a0") == 0) {
        static const double v[] = {0.125, 0.25, 0.5, 1.0, 2.0};
        PICK(v);
        set3(f->I, 2.0, 1.6, 1.0);
        set3(f->lB, 0.006, 0.008, 1.0);
        f->f = *x;
    } else if (strcmp(name, "secular_a0") == 0 || strcmp(name, "secular_orb") == 0) {
        static const double va[] = {0.36, 0.72, 1.43, 2.86};
        static const double vo[] = {2.8e-3, 1.4e-3, 7e-4};
        int j;
        if (name[8] == 'a') {
            PICK(va);
            f->f = *x;
            f->eps = 2.8e-3;
        } else {
            PICK(vo);
            f->eps = *x;
            f->f = 1.43 * 2.8e-3 / *x; /* torque rate fixed */
        }
        for (j = 0; j < 3; j++) {
            f->I[j] = sample67_I[j];
            f->lB[j] = sample67_I[j] * sample67_w[j];
        }
    } else {
        return -1;
    }
    return 0;
}

void fam_print_header(void)
{
    printf("family\tx\trc\terr\teo0\teo1\teo2\teo3\trate\tc0fit\teps\teps_tr\teps_ax\teps_res\tW\tkappa_a\teps_nut\tratio\tres\tF\tsepm\tS\tworst\n");
}
