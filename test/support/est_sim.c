/*
 * est_sim.c - the host-side harness of the estimator (see est_sim.h).
 */
#include "est_sim.h"

#include <math.h>
#include <string.h>

#include "avg_ode.h"
#include "full_model.h"
#include "full_run.h"
#include "module_init.h"
#include "ref_avg.h"

#if LVEC_DOUBLE
#define MODULE_INIT module_init_f64
#else
#define MODULE_INIT module_init_f32
#endif

static const double PI_D = 3.14159265358979323846;

void sim_case_kappa(sim_case *c)
{
    c->k0 = c->a0 * c->F * c->kscale / c->L;
    c->k1 = c->a1 * c->G * c->kscale / c->L;
}

int sim_case_load(const char *path, sim_case *c)
{
    char err[256];
    double LB[3], L = 0.0;
    int i;
    memset(c, 0, sizeof *c);
    if (scenario_load(path, &c->sc, err, sizeof err) != 0 || avgode_FG(&c->sc, &c->F, &c->G) != 0) {
        return -1;
    }
    scenario_L_B(&c->sc, LB); /* J omega_B: any tensor */
    for (i = 0; i < 3; i++) {
        L += LB[i] * LB[i];
    }
    L = sqrt(L);
    full_quat_rotate(c->sc.q_BO, LB, c->l0);
    for (i = 0; i < 3; i++) {
        c->l0[i] /= L;
    }
    c->L = L;
    c->kscale = c->sc.r0 * c->sc.r0 / sqrt(c->sc.mu * c->sc.p);
    c->a0 = c->sc.a0;
    c->a1 = c->sc.a1;
    c->t_peri_ms = module_time_ms(c->sc.t_peri);
    c->t0_ms = module_time_ms(c->sc.t_start);
    sim_case_kappa(c);
    return 0;
}

double sim_nu(const sim_case *c, long long t_ms)
{
    return (double)ref_nu_at(t_ms, c->t_peri_ms, (long double)c->sc.mu, (long double)c->sc.p,
                             (long double)c->sc.e);
}

void sim_truth(const sim_case *c, const long long *t, long n, double (*l)[3])
{
    long double l0[3], lk[3], lp[3], nu0 = (long double)sim_nu(c, t[0]), nup = nu0;
    long k;
    int i;
    for (i = 0; i < 3; i++) {
        l0[i] = (long double)c->l0[i];
        lp[i] = l0[i];
    }
    for (k = 0; k < n; k++) {
        long double nu = (long double)sim_nu(c, t[k]);
        if (c->k1 == 0.0) {
            ref_closed(l0, nu0, nu, (long double)c->k0, lk);
        } else {
            ref_rk4_a1(lp, nup, nu, (long double)c->k0, (long double)c->k1, 1.0e-3L, lk);
        }
        for (i = 0; i < 3; i++) {
            l[k][i] = (double)lk[i];
            lp[i] = lk[i];
        }
        nup = nu;
    }
}

void sim_rng_seed(sim_rng *r, uint64_t seed)
{
    r->s = seed;
    r->have = 0;
    r->spare = 0.0;
}

/* splitmix64 */
static uint64_t sim_next(sim_rng *r)
{
    uint64_t z = (r->s += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

double sim_uniform(sim_rng *r) { return ((double)(sim_next(r) >> 11) + 0.5) * 0x1p-53; }

double sim_gauss(sim_rng *r)
{
    double u, v, m;
    if (r->have) {
        r->have = 0;
        return r->spare;
    }
    u = sim_uniform(r);
    v = sim_uniform(r);
    m = sqrt(-2.0 * log(u));
    r->spare = m * sin(2.0 * PI_D * v);
    r->have = 1;
    return m * cos(2.0 * PI_D * v);
}

void sim_tangent(const double l[3], double u[2][3])
{
    double a[3] = {0.0, 0.0, 0.0}, d, n;
    int i, m = (fabs(l[0]) < 0.5) ? 0 : ((fabs(l[1]) < 0.5) ? 1 : 2);
    a[m] = 1.0;
    d = a[0] * l[0] + a[1] * l[1] + a[2] * l[2];
    for (i = 0; i < 3; i++) {
        u[0][i] = a[i] - d * l[i];
    }
    n = sqrt(u[0][0] * u[0][0] + u[0][1] * u[0][1] + u[0][2] * u[0][2]);
    for (i = 0; i < 3; i++) {
        u[0][i] /= n;
    }
    u[1][0] = l[1] * u[0][2] - l[2] * u[0][1];
    u[1][1] = l[2] * u[0][0] - l[0] * u[0][2];
    u[1][2] = l[0] * u[0][1] - l[1] * u[0][0];
}

static void sim_tilt(const double l[3], double a, double b, double y[3])
{
    double u[2][3], n = 0.0;
    int i;
    sim_tangent(l, u);
    for (i = 0; i < 3; i++) {
        y[i] = l[i] + a * u[0][i] + b * u[1][i];
        n += y[i] * y[i];
    }
    n = sqrt(n);
    for (i = 0; i < 3; i++) {
        y[i] /= n;
    }
}

void sim_noisy(const double l[3], double sigma, sim_rng *r, double y[3])
{
    const double a = sigma * sim_gauss(r), b = sigma * sim_gauss(r);
    sim_tilt(l, a, b, y);
}

void sim_off(const double l[3], double ang, sim_rng *r, double y[3])
{
    const double psi = 2.0 * PI_D * sim_uniform(r), t = tan(ang);
    sim_tilt(l, t * cos(psi), t * sin(psi), y);
}

double sim_angle(const double a[3], const double b[3]) { return ref_angle(a, b); }

static void to_real3(const double v[3], lvec_real r[3])
{
    r[0] = (lvec_real)v[0];
    r[1] = (lvec_real)v[1];
    r[2] = (lvec_real)v[2];
}

static void to_double3(const lvec_real v[3], double r[3])
{
    r[0] = (double)v[0];
    r[1] = (double)v[1];
    r[2] = (double)v[2];
}

int sim_state(const sim_case *c, double a0_prior, const double l_dir[3], lvec_state *st)
{
    scenario_t sc = c->sc;
    lvec_cfg cfg;
    lvec_diagnostics d;
    lvec_real L_O[3];
    int i;
    sc.a0 = a0_prior;
    if (MODULE_INIT(&sc, &cfg, st) != LVEC_OK || lvec_diag(st, &d) != LVEC_OK) {
        return -1;
    }
    if (l_dir == NULL) {
        return 0;
    }
    for (i = 0; i < 3; i++) {
        L_O[i] = (lvec_real)((double)d.L * l_dir[i]);
    }
    return lvec_reanchor_l(st, L_O, d.t0) == LVEC_OK ? 0 : -1;
}

void sim_ecfg(double a0_prior, double sa0, double a1_prior, double sa1, int est_a1, double sigma_l0,
              lvec_est_cfg *ec)
{
    (void)lvec_est_cfg_defaults(ec);
    ec->a0 = (lvec_real)a0_prior;
    ec->sigma_a0 = (lvec_real)sa0;
    ec->a1 = (lvec_real)a1_prior;
    ec->sigma_a1 = (lvec_real)sa1;
    ec->estimate_a1 = est_a1 ? 1u : 0u;
    ec->sigma_l0 = (lvec_real)sigma_l0;
}

/* Solve the SPD system A x = b (n <= 4) by Cholesky; returns b^T x, or -1. */
static double spd_quad(double A[4][4], const double b[4], int n)
{
    double Lm[4][4] = {{0.0}}, y[4], q = 0.0;
    int i, j, k;
    for (i = 0; i < n; i++) {
        for (j = 0; j <= i; j++) {
            double s = A[i][j];
            for (k = 0; k < j; k++) {
                s -= Lm[i][k] * Lm[j][k];
            }
            if (i == j) {
                if (!(s > 0.0)) {
                    return -1.0;
                }
                Lm[i][i] = sqrt(s);
            } else {
                Lm[i][j] = s / Lm[j][j];
            }
        }
    }
    for (i = 0; i < n; i++) {
        double s = b[i];
        for (k = 0; k < i; k++) {
            s -= Lm[i][k] * y[k];
        }
        y[i] = s / Lm[i][i];
        q += y[i] * y[i];
    }
    return q;
}

double sim_nees(const lvec_est *e, const sim_case *c, const double l_true[3], int *dim)
{
    lvec_est_out o;
    double l[3], b[2][3], x[4], A[4][4], cl, xs[4];
    int idx[4], n = 0, i, j;
    if (lvec_est_get(e, &o) != LVEC_OK) {
        return -1.0;
    }
    to_double3(o.l_O, l);
    to_double3(o.b1_O, b[0]);
    to_double3(o.b2_O, b[1]);
    cl = l[0] * l_true[0] + l[1] * l_true[1] + l[2] * l_true[2];
    /* the error is true - estimate: the truth's gnomonic coordinates at the estimate */
    x[0] = (b[0][0] * l_true[0] + b[0][1] * l_true[1] + b[0][2] * l_true[2]) / cl;
    x[1] = (b[1][0] * l_true[0] + b[1][1] * l_true[1] + b[1][2] * l_true[2]) / cl;
    x[2] = c->a0 - (double)o.a0;
    x[3] = c->a1 - (double)o.a1;
    idx[n++] = 0;
    idx[n++] = 1;
    if ((o.flags & LVEC_EST_F_A0_UNOBS) == 0u) {
        idx[n++] = 2;
    }
    if ((o.flags & LVEC_EST_F_A1) != 0u) {
        idx[n++] = 3;
    }
    for (i = 0; i < n; i++) {
        xs[i] = x[idx[i]];
        for (j = 0; j < n; j++) {
            A[i][j] = (double)o.cov[4 * idx[i] + idx[j]];
        }
    }
    *dim = n;
    return spd_quad(A, xs, n);
}

int sim_run(const sim_case *c, const lvec_est_cfg *ec, const long long *t, double (*truth)[3], long n,
            double sigma, sim_rng *r, const unsigned char *outlier, lvec_est *est, lvec_state *st_out,
            sim_result *res, double (*hist)[4])
{
    lvec_state st;
    lvec_est_cfg e2 = *ec;
    lvec_est_out o;
    double y[3];
    lvec_real yr[3];
    long k;
    memset(res, 0, sizeof *res);
    sim_noisy(truth[0], sigma, r, y);
    e2.sigma_l0 = (lvec_real)sigma;
    if (sim_state(c, (double)ec->a0, y, &st) != 0 || lvec_est_init(est, &st, &e2) != LVEC_OK) {
        res->errors++;
        return -1;
    }
    if (st_out != NULL) {
        *st_out = st;
    }
    for (k = 0; k < n; k++) {
        if (k > 0) {
            lvec_status rc;
            sim_noisy(truth[k], sigma, r, y);
            if (outlier != NULL && outlier[k]) {
                /* a stream of its own, so that the other rows keep their noise */
                sim_rng ro;
                sim_rng_seed(&ro, 0x5eedu + (uint64_t)k);
                sim_off(truth[k], 100.0 * sigma, &ro, y);
            }
            to_real3(y, yr);
            rc = lvec_est_update(est, t[k], yr, (lvec_real)sigma);
            if (rc != LVEC_OK && rc != LVEC_REJECTED) {
                res->errors++;
            }
        }
        if (hist != NULL) {
            int dim;
            (void)lvec_est_get(est, &o);
            hist[k][0] = (double)o.sigma_a0;
            hist[k][1] = (double)o.a0;
            hist[k][2] = (double)o.sigma_a1;
            hist[k][3] = sim_nees(est, c, truth[k], &dim);
        }
    }
    if (lvec_est_get(est, &o) != LVEC_OK) {
        res->errors++;
        return -1;
    }
    {
        double l[3];
        to_double3(o.l_O, l);
        res->l_err = sim_angle(l, truth[n - 1]);
    }
    res->a0 = (double)o.a0;
    res->sa0 = (double)o.sigma_a0;
    res->a1 = (double)o.a1;
    res->sa1 = (double)o.sigma_a1;
    res->n_acc = o.n_used;
    res->n_rej = o.n_rejected;
    res->nees = sim_nees(est, c, truth[n - 1], &res->dim);
    return 0;
}

double sim_chi2_q(double k, double z)
{
    const double h = 2.0 / (9.0 * k), b = 1.0 - h + z * sqrt(h);
    return k * b * b * b;
}

void sim_grid(const sim_case *c, long n, long per_day, long long *t)
{
    long k;
    for (k = 0; k < n; k++) {
        t[k] = c->t0_ms + (long long)k * 86400000LL / per_day;
    }
}

const long sim_chk[SIM_NCHK] = {1, 10, 30, 91, 182};

void sim_mc(const sim_case *c, const long long *t, double (*truth)[3], long n, int runs, uint64_t seed,
            const double *sigmas, int nsig, double rel_a0, int est_a1, double sa1, sim_mc_out *out)
{
    static double hist[4096][4];
    sim_rng g;
    double s = 0.0, z = 0.0, zz = 0.0, z1 = 0.0, zz1 = 0.0, sc[SIM_NCHK] = {0.0};
    int i, j;
    memset(out, 0, sizeof *out);
    sim_rng_seed(&g, seed);
    for (i = 0; i < runs; i++) {
        lvec_est_cfg ec;
        lvec_est e;
        sim_result r;
        const double a0p = c->a0 * (1.0 + rel_a0 * sim_gauss(&g));
        const double a1p = est_a1 ? c->a1 + sa1 * sim_gauss(&g) : c->a1;
        double zi;
        sim_ecfg(a0p, rel_a0 * fabs(c->a0), a1p, sa1, est_a1, sigmas[i % nsig], &ec);
        if (n > 4096 ||
            sim_run(c, &ec, t, truth, n, sigmas[i % nsig], &g, NULL, &e, NULL, &r, hist) != 0 ||
            r.nees < 0.0) {
            out->errors++;
            continue;
        }
        out->errors += r.errors;
        out->n_rej += r.n_rej;
        out->dim = r.dim;
        s += r.nees;
        for (j = 0; j < SIM_NCHK; j++) {
            sc[j] += (sim_chk[j] < n) ? hist[sim_chk[j]][3] : 0.0;
        }
        zi = (r.a0 - c->a0) / r.sa0;
        z += zi;
        zz += zi * zi;
        if (fabs(zi) > out->z_max) {
            out->z_max = fabs(zi);
        }
        if (est_a1) {
            const double zj = (r.a1 - c->a1) / r.sa1;
            z1 += zj;
            zz1 += zj * zj;
        }
        out->runs++;
    }
    if (out->runs > 0) {
        const double m = (double)out->runs, k = m * (double)out->dim;
        out->nees_mean = s / m;
        for (j = 0; j < SIM_NCHK; j++) {
            out->nees_at[j] = sc[j] / m;
        }
        out->band[0] = sim_chi2_q(k, -1.959963985) / m;
        out->band[1] = sim_chi2_q(k, 1.959963985) / m;
        out->z_mean = z / m;
        out->z_std = sqrt(fmax(zz / m - out->z_mean * out->z_mean, 0.0));
        out->z1_mean = z1 / m;
        out->z1_std = sqrt(fmax(zz1 / m - out->z1_mean * out->z1_mean, 0.0));
    }
}

typedef struct {
    long n, nmax;
    long long *t;
    double (*l)[3];
} full_rows;

static void full_keep(double t, double nu, const double l_O[3], void *ctx)
{
    full_rows *f = ctx;
    (void)nu;
    if (f->n < f->nmax) {
        f->t[f->n] = module_time_ms(t);
        memcpy(f->l[f->n], l_O, sizeof f->l[0]);
        f->n++;
    }
}

long sim_full(const sim_case *c, long nmax, long long *t, double (*l)[3])
{
    char err[256];
    full_rows f;
    f.n = 0;
    f.nmax = nmax;
    f.t = t;
    f.l = l;
    if (full_run(&c->sc, 1e-11, full_keep, &f, err, sizeof err) != 0) {
        return -1;
    }
    return f.n;
}

/* The predicted sigma [rad] at t of the state st2 that lvec_est_state made
 * from the estimate o: the covariance of (d1, d2, a0, a1) through
 * lvec_predict_jac, projected on the tangent plane of the prediction, the
 * sqrt of its larger eigenvalue. Also the prediction into l. 0, or -1. */
static int sim_pred_sigma(const lvec_state *st2, const lvec_est_out *o, long long t, double l[3],
                          double *sig)
{
    lvec_out po;
    lvec_jac j;
    double G[3][4], M[2][2], u[2][3], S[2][2] = {{0.0}}, eb[2][3], jb[2][3];
    const lvec_real *col[4];
    int a, b, i, k;
    if (lvec_predict_jac(st2, t, &po, &j) != LVEC_OK) {
        return -1;
    }
    to_double3(po.l_O, l);
    to_double3(o->b1_O, eb[0]);
    to_double3(o->b2_O, eb[1]);
    to_double3(j.b1_O, jb[0]);
    to_double3(j.b2_O, jb[1]);
    /* the estimate's error axes in the jac's: d_jac = M d_est */
    for (a = 0; a < 2; a++) {
        for (b = 0; b < 2; b++) {
            M[a][b] = jb[a][0] * eb[b][0] + jb[a][1] * eb[b][1] + jb[a][2] * eb[b][2];
        }
    }
    col[0] = j.dl_d1;
    col[1] = j.dl_d2;
    col[2] = j.dl_dk0;
    col[3] = j.dl_dk1;
    for (i = 0; i < 3; i++) {
        for (b = 0; b < 2; b++) {
            G[i][b] = (double)col[0][i] * M[0][b] + (double)col[1][i] * M[1][b];
        }
        G[i][2] = (double)col[2][i] * (double)j.dk0_da0;
        G[i][3] = (double)col[3][i] * (double)j.dk1_da1;
    }
    sim_tangent(l, u);
    for (a = 0; a < 2; a++) {
        for (b = 0; b < 2; b++) {
            for (i = 0; i < 4; i++) {
                for (k = 0; k < 4; k++) {
                    double ga = 0.0, gb = 0.0;
                    int m;
                    for (m = 0; m < 3; m++) {
                        ga += u[a][m] * G[m][i];
                        gb += u[b][m] * G[m][k];
                    }
                    S[a][b] += ga * (double)o->cov[4 * i + k] * gb;
                }
            }
        }
    }
    {
        const double h = 0.5 * (S[0][0] - S[1][1]);
        *sig = sqrt(0.5 * (S[0][0] + S[1][1]) + sqrt(h * h + S[0][1] * S[0][1]));
    }
    return 0;
}

int sim_predict_ahead(const sim_case *c, const long long *t, double (*truth)[3], long nfit, long n,
                      double sigma, double a0_rel, uint64_t seed, double *err_fit, double *sig_fit,
                      double *err_prior, sim_result *res)
{
    lvec_est_cfg ec;
    lvec_est e;
    lvec_est_out o;
    lvec_state st, st2, stp;
    lvec_diagnostics d;
    lvec_cfg cfg;
    sim_rng g;
    long k;
    sim_ecfg(c->a0 * (1.0 + a0_rel), fabs(a0_rel) * c->a0, 0.0, 0.0, 0, sigma, &ec);
    sim_rng_seed(&g, seed);
    if (sim_run(c, &ec, t, truth, nfit, sigma, &g, NULL, &e, &st, res, NULL) != 0 ||
        lvec_est_get(&e, &o) != LVEC_OK || lvec_est_state(&e, &st, &st2) != LVEC_OK ||
        lvec_diag(&st2, &d) != LVEC_OK) {
        return -1;
    }
    /* the same anchor with the a priori a0: init from the same L, T, cos_lk */
    {
        scenario_t sc = c->sc;
        lvec_state tmp;
        lvec_real L_O[3];
        int i;
        sc.a0 = (double)ec.a0;
        if (MODULE_INIT(&sc, &cfg, &tmp) != LVEC_OK) {
            return -1;
        }
        for (i = 0; i < 3; i++) {
            L_O[i] = d.L * d.l0_O[i];
        }
        if (lvec_init_lt(&stp, &cfg, L_O, d.L * d.L / ((lvec_real)2.0 * d.D), d.cos_lk, d.t0) != LVEC_OK) {
            return -1;
        }
    }
    for (k = nfit; k < n; k++) {
        lvec_out p;
        double lp[3], la[3];
        if (sim_pred_sigma(&st2, &o, t[k], lp, &sig_fit[k - nfit]) != 0 ||
            lvec_predict(&stp, t[k], &p) != LVEC_OK) {
            return -1;
        }
        to_double3(p.l_O, la);
        err_fit[k - nfit] = sim_angle(lp, truth[k]);
        err_prior[k - nfit] = sim_angle(la, truth[k]);
    }
    return 0;
}
