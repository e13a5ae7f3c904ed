/*
 * dop853.c - Dormand-Prince 8(5,3) with step-size control (see dop853.h).
 *
 * Coefficients: the DOP853 tableau of Hairer, Norsett & Wanner, "Solving
 * Ordinary Differential Equations I" (2nd ed., 1993, Sec. II.10, Table 10.4
 * and the accompanying code DOP853), typed in as 30-digit decimals, or as the
 * exact rationals where the tableau's value is rational. Stage numbering here
 * is 0-based (stage i of the book is index i-1). Transcription checked with
 * mpmath at development time: row sums equal c_i and sum b_i c_i^k = 1/(k+1),
 * k = 0..7, to < 1e-28; sum of the error weights = 0.
 *
 * Error estimate (as in DOP853): e5 = sum er_i k_i (5th order), e3 = sum
 * (b_i - bhh_i) k_i (3rd order); per component scaled by
 * sk = atol + rtol max(|y0|, |y1|);
 *   err = |h| S5 / sqrt(n (S5 + 0.01 S3)),  S5 = sum (e5/sk)^2, S3 = sum (e3/sk)^2,
 * which behaves like h^8. Step accepted if err <= 1; new step
 * h * min(6, max(1/3, 0.9 err^(-1/8))), no growth right after a rejection.
 * The update y1 = y0 + h sum b_i k_i is summed with Kahan compensation kept
 * across steps, so roundoff does not accumulate linearly over long runs.
 *
 * Measured (test_full): observed fixed-step order 7.8-8.4 on y' = 1 + y^2 and
 * y' = -2 t y^2; adaptive runs reach 0.2-0.6 x rtol. Torque-free rigid body,
 * 1e4 spin periods, rtol 1e-14 with hmax = period/100: L in OXYZ and T drift
 * by 1.5e-13 .. 4.5e-13 (relative); with the error control alone (no hmax) the
 * drift is ~1e-11, since the controller bounds the local, not the global, error.
 */
#include "dop853.h"

#include <math.h>
#include <stddef.h>

#define NS 12 /* stages */

static const double C[NS] = {
    0.0,
    0.526001519587677318785587544488e-01,
    0.789002279381515978178381316732e-01,
    0.118350341907227396726757197510e+00,
    0.281649658092772603273242802490e+00,
    1.0 / 3.0,
    1.0 / 4.0,
    4.0 / 13.0,
    127.0 / 195.0,
    3.0 / 5.0,
    6.0 / 7.0,
    1.0,
};

/* A[i][j], j < i; zero entries omitted by the initialiser. */
static const double A[NS][NS] = {
    {0.0},
    {5.26001519587677318785587544488e-2},
    {1.97250569845378994544595329183e-2, 5.91751709536136983633785987549e-2},
    {2.95875854768068491816892993775e-2, 0.0, 8.87627564304205475450678981324e-2},
    {2.41365134159266685502369798665e-1, 0.0, -8.84549479328286085344864962717e-1,
     9.24834003261792003115737966543e-1},
    {1.0 / 27.0, 0.0, 0.0, 1.70828608729473871279604482173e-1,
     1.25467687566822425016691814123e-1},
    {19.0 / 512.0, 0.0, 0.0, 1.70252211019544039314978060272e-1,
     6.02165389804559606850219397283e-2, -9.0 / 512.0},
    {3.70920001185047927108779319836e-2, 0.0, 0.0, 1.70383925712239993810214054705e-1,
     1.07262030446373284651809199168e-1, -1.53194377486244017527936158236e-2,
     8.27378916381402288758473766002e-3},
    {6.24110958716075717114429577812e-1, 0.0, 0.0, -3.36089262944694129406857109825e0,
     -8.68219346841726006818189891453e-1, 2.75920996994467083049415600797e1,
     2.01540675504778934086186788979e1, -4.34898841810699588477366255144e1},
    {4.77662536438264365890433908527e-1, 0.0, 0.0, -2.48811461997166764192642586468e0,
     -5.90290826836842996371446475743e-1, 2.12300514481811942347288949897e1,
     1.52792336328824235832596922938e1, -3.32882109689848629194453265587e1,
     -2.03312017085086261358222928593e-2},
    {-9.3714243008598732571704021658e-1, 0.0, 0.0, 5.18637242884406370830023853209e0,
     1.09143734899672957818500254654e0, -8.14978701074692612513997267357e0,
     -1.85200656599969598641566180701e1, 2.27394870993505042818970056734e1,
     2.49360555267965238987089396762e0, -3.0467644718982195003823669022e0},
    {2.27331014751653820792359768449e0, 0.0, 0.0, -1.05344954667372501984066689879e1,
     -2.00087205822486249909675718444e0, -1.79589318631187989172765950534e1,
     2.79488845294199600508499808837e1, -2.85899827713502369474065508674e0,
     -8.87285693353062954433549289258e0, 1.23605671757943030647266201528e1,
     6.43392746015763530355970484046e-1},
};

/* 8th-order weights. */
static const double B[NS] = {
    5.42937341165687622380535766363e-2, 0.0, 0.0, 0.0, 0.0,
    4.45031289275240888144113950566e0,
    1.89151789931450038304281599044e0,
    -5.8012039600105847814672114227e0,
    3.1116436695781989440891606237e-1,
    -1.52160949662516078556178806805e-1,
    2.01365400804030348374776537501e-1,
    4.47106157277725905176885569043e-2,
};

/* 3rd-order embedded weights bhh (stages 1, 9, 12 of the book). */
static const double BHH1 = 31.0 / 127.0; /* 0.244094488188976377952755905512 */
static const double BHH2 = 0.733846688281611857341361741547e+00;
static const double BHH3 = 3.0 / 136.0; /* 0.0220588235294117647058823529412 */

/* 5th-order error weights er (stages 1, 6..12 of the book). */
static const double ER[NS] = {
    0.1312004499419488073250102996e-01, 0.0, 0.0, 0.0, 0.0,
    -0.1225156446376204440720569753e+01,
    -0.4957589496572501915214079952e+00,
    0.1664377182454986536961530415e+01,
    -0.3503288487499736816886487290e+00,
    0.3341791187130174790297318841e+00,
    0.8192320648511571246570742613e-01,
    -0.2235530786388629525884427845e-01,
};

/*
 * One step of size h from (t, y) with k[0] = f(t, y) already set.
 * Fills y1 (8th order, uncompensated sum in incr), and if e3/e5 are non-NULL
 * the two error vectors (multiplied by h). incr[i] = h * sum b_i k_i.
 */
static void rk_stages(dop853_rhs f, void *ctx, int n, double t, const double *y, double h,
                      double k[NS][DOP853_NMAX], double *incr, double *e3, double *e5)
{
    double ys[DOP853_NMAX];
    for (int s = 1; s < NS; s++) { /* bound: 11 stages */
        for (int i = 0; i < n; i++) {
            double acc = 0.0;
            for (int j = 0; j < s; j++) acc += A[s][j] * k[j][i];
            ys[i] = y[i] + h * acc;
        }
        f(t + C[s] * h, ys, k[s], ctx);
    }
    for (int i = 0; i < n; i++) {
        double acc = 0.0, er = 0.0;
        for (int j = 0; j < NS; j++) {
            acc += B[j] * k[j][i];
            er += ER[j] * k[j][i];
        }
        incr[i] = h * acc;
        if (e3 != NULL) e3[i] = h * (acc - BHH1 * k[0][i] - BHH2 * k[8][i] - BHH3 * k[11][i]);
        if (e5 != NULL) e5[i] = h * er;
    }
}

static int all_finite(int n, const double *v)
{
    for (int i = 0; i < n; i++)
        if (!isfinite(v[i])) return 0;
    return 1;
}

/* Hairer's starting-step heuristic (one explicit Euler probe). */
static double initial_step(dop853_rhs f, void *ctx, int n, double t, const double *y,
                           const double *f0, const dop853_opts *o, double span, long *n_rhs)
{
    double d0 = 0.0, d1 = 0.0, d2 = 0.0, y1[DOP853_NMAX], f1[DOP853_NMAX];
    for (int i = 0; i < n; i++) {
        double sk = o->atol + o->rtol * fabs(y[i]);
        d0 += (y[i] / sk) * (y[i] / sk);
        d1 += (f0[i] / sk) * (f0[i] / sk);
    }
    d0 = sqrt(d0 / n);
    d1 = sqrt(d1 / n);
    double h = (d0 <= 1e-10 || d1 <= 1e-10) ? 1e-6 : 0.01 * d0 / d1;
    if (h > span) h = span;
    for (int i = 0; i < n; i++) y1[i] = y[i] + h * f0[i];
    f(t + h, y1, f1, ctx);
    (*n_rhs)++;
    for (int i = 0; i < n; i++) {
        double sk = o->atol + o->rtol * fabs(y[i]);
        double d = (f1[i] - f0[i]) / sk;
        d2 += d * d;
    }
    d2 = sqrt(d2 / n) / h;
    double dm = d1 > d2 ? d1 : d2;
    double h1 = dm <= 1e-15 ? fmax(1e-6, h * 1e-3) : pow(0.01 / dm, 1.0 / 8.0);
    h = fmin(100.0 * h, h1);
    if (h > span) h = span;
    return h;
}

dop853_opts dop853_default_opts(void)
{
    dop853_opts o;
    o.rtol = 1e-10;
    o.atol = 1e-12;
    o.h0 = 0.0;
    o.hmax = 0.0;
    o.max_steps = 100000000L;
    o.proj = NULL;
    return o;
}

static double grid_t(const dop853_grid *g, long k)
{
    return g->t != NULL ? g->t[k] : g->t_first + (double)k * g->dt;
}

int dop853_run(dop853_rhs f, void *ctx, int n, double t0, double *y,
               const dop853_grid *grid, const dop853_opts *opt,
               dop853_out on_out, dop853_stats *stats)
{
    double k[NS][DOP853_NMAX], incr[DOP853_NMAX], e3[DOP853_NMAX], e5[DOP853_NMAX];
    double y1[DOP853_NMAX], comp[DOP853_NMAX];
    dop853_stats st = {0, 0, 0, 0.0, 0.0};
    int rc = DOP853_OK;

    if (n < 1 || n > DOP853_NMAX || y == NULL || grid == NULL || opt == NULL || f == NULL)
        return DOP853_E_ARG;
    if (!(opt->rtol > 0.0) || !(opt->atol >= 0.0) || opt->max_steps < 1 || !(opt->hmax >= 0.0) ||
        !(opt->h0 >= 0.0) || grid->n < 0 || (grid->t == NULL && grid->n > 1 && !(grid->dt > 0.0)))
        return DOP853_E_ARG;
    if (!isfinite(t0) || !all_finite(n, y)) return DOP853_E_ARG;
    for (long j = 0; j < grid->n; j++) { /* bound: grid->n */
        double tj = grid_t(grid, j);
        if (!isfinite(tj) || tj < t0 || (j > 0 && tj < grid_t(grid, j - 1))) return DOP853_E_ARG;
    }

    for (int i = 0; i < n; i++) comp[i] = 0.0;
    double t = t0, tcomp = 0.0, h = opt->h0;
    int have_f = 0, last_rejected = 0;
    long attempts = 0;

    for (long j = 0; j < grid->n && rc == DOP853_OK; j++) { /* bound: grid->n outputs */
        double t_end = grid_t(grid, j);
        /* bound: opt->max_steps attempts in total, checked below */
        while (t < t_end) {
            if (!have_f) {
                f(t, y, k[0], ctx);
                st.n_rhs++;
                if (!all_finite(n, k[0])) { rc = DOP853_E_NONFINITE; break; }
                have_f = 1;
            }
            if (h <= 0.0) h = initial_step(f, ctx, n, t, y, k[0], opt, t_end - t, &st.n_rhs);
            if (opt->hmax > 0.0 && h > opt->hmax) h = opt->hmax;
            if (++attempts > opt->max_steps) { rc = DOP853_E_STEPS; break; }
            if (h < 1e-14 * fabs(t) || h < 1e-300) { rc = DOP853_E_STEPSIZE; break; }

            double hs = h;
            int lands = 0;
            if (t + hs >= t_end || t_end - (t + hs) < 1e-12 * hs) {
                hs = t_end - t;
                lands = 1;
            }
            rk_stages(f, ctx, n, t, y, hs, k, incr, e3, e5);
            st.n_rhs += NS - 1;

            double s3 = 0.0, s5 = 0.0;
            for (int i = 0; i < n; i++) {
                y1[i] = y[i] + incr[i];
                double sk = opt->atol + opt->rtol * fmax(fabs(y[i]), fabs(y1[i]));
                s3 += (e3[i] / sk) * (e3[i] / sk);
                s5 += (e5[i] / sk) * (e5[i] / sk);
            }
            double deno = s5 + 0.01 * s3;
            if (!(deno > 0.0)) deno = 1.0;
            double err = s5 / sqrt((double)n * deno); /* e3, e5 already carry the factor h */
            if (!isfinite(err)) err = 1e10;

            double fac = err > 0.0 ? 0.9 * pow(err, -1.0 / 8.0) : 6.0;
            if (fac > 6.0) fac = 6.0;
            if (fac < 1.0 / 3.0) fac = 1.0 / 3.0;

            if (err <= 1.0) {
                /* Kahan-compensated update */
                for (int i = 0; i < n; i++) {
                    double dyc = incr[i] - comp[i];
                    double ynew = y[i] + dyc;
                    comp[i] = (ynew - y[i]) - dyc;
                    y[i] = ynew;
                }
                if (lands) {
                    t = t_end;
                    tcomp = 0.0;
                } else { /* Kahan-compensated time as well */
                    double dtc = hs - tcomp;
                    double tn = t + dtc;
                    tcomp = (tn - t) - dtc;
                    t = tn;
                }
                if (opt->proj != NULL) {
                    for (int i = 0; i < n; i++) y1[i] = y[i];
                    opt->proj(t, y, ctx);
                    /* where the projection moved y, the compensation term no longer applies */
                    for (int i = 0; i < n; i++)
                        if (y[i] != y1[i]) comp[i] = 0.0;
                }
                if (!all_finite(n, y)) { rc = DOP853_E_NONFINITE; break; }
                have_f = 0; /* k[0] at the new point computed at the top of the loop */
                st.n_accept++;
                double hn = hs * fac;
                if (last_rejected && hn > hs) hn = hs;
                /* a landing step was shortened artificially: keep the controller's h */
                if (lands && hs < h && fac >= 1.0) hn = fmax(hn, h);
                h = hn;
                last_rejected = 0;
            } else {
                st.n_reject++;
                h = hs * fac;
                last_rejected = 1;
            }
        }
        if (rc != DOP853_OK) break;
        if (on_out != NULL && on_out(t, y, ctx) != 0) rc = DOP853_STOPPED;
    }
    st.h_last = h;
    st.t_reached = t;
    if (stats != NULL) *stats = st;
    return rc;
}

int dop853_fixed(dop853_rhs f, void *ctx, int n, double t0, double *y, double t1, long n_steps)
{
    double k[NS][DOP853_NMAX], incr[DOP853_NMAX];
    if (n < 1 || n > DOP853_NMAX || n_steps < 1 || f == NULL || y == NULL) return DOP853_E_ARG;
    double h = (t1 - t0) / (double)n_steps;
    for (long s = 0; s < n_steps; s++) { /* bound: n_steps */
        double t = t0 + (double)s * h;
        f(t, y, k[0], ctx);
        rk_stages(f, ctx, n, t, y, h, k, incr, NULL, NULL);
        for (int i = 0; i < n; i++) y[i] += incr[i];
    }
    return DOP853_OK;
}
