/*
 * est_report.c - writes docs/estimation.md and docs/fig/est/predict.svg
 * (make est-report, mk/est.mk). Every figure on the page is computed: the
 * validation lines are those test/test_jac.c and test/test_est.c print
 * (copied verbatim from their f32 and f64 runs, which assert the bars), the
 * costs come from build/bench.csv (make bench) and the stack from
 * build/size.txt (make size); the year-ahead prediction and its plot are
 * computed here, through the float module (built with LVEC_DOUBLE=0) and
 * the harness of the tests (test/support/est_sim.c).
 * Usage: est-report --md FILE --svg FILE --test32 FILE --test64 FILE
 *                   --bench build/bench.csv --size build/size.txt
 */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "est_sim.h"
#include "svg.h"

#define NDAY 366

static long long T2[2 * NDAY - 1];
static double TR2[2 * NDAY - 1][3], ef[NDAY], sf[NDAY], ep[NDAY];

static int fig_predict(const char *path, double a0_rel_fit)
{
    svg_doc d;
    svg_panel A = {90, 60, 760, 380, 0.0, 365.0, 1e-6, 1.0, 0, 1};
    double x[NDAY], s3[NDAY], noise[2] = {1e-3, 1e-3}, xn[2] = {0.0, 365.0};
    static const char *labs[] = {"a priori a0 (+30 %), same anchor", "fitted a0 (lvec_est_state)",
                                 "3 x predicted sigma of the fitted", "measurement noise sigma"};
    static const char *cols[] = {"#d62728", "#1f77b4", "#1f77b4", "#777777"};
    static const char *dash[] = {NULL, NULL, "5,4", "2,4"};
    char note[200];
    long k;
    for (k = 0; k < NDAY - 1; k++) {
        x[k] = (double)(k + 1);
        s3[k] = 3.0 * sf[k];
    }
    if (svg_begin(&d, path, 940, 520) != 0) {
        return -1;
    }
    svg_text(&d, 470, 26, 15, "middle", "#000",
             "Prediction error over the year after a year of daily measurements (demo scenario, float)");
    svg_axes(&d, &A, NULL, "days after the last measurement", "angle to the truth [rad]");
    svg_line(&d, &A, x, ep, NDAY - 1, cols[0], 1.8, NULL);
    svg_line(&d, &A, x, ef, NDAY - 1, cols[1], 1.8, NULL);
    svg_line(&d, &A, x, s3, NDAY - 1, cols[2], 1.2, dash[2]);
    svg_line(&d, &A, xn, noise, 2, cols[3], 1.0, dash[3]);
    svg_legend(&d, &A, 1, 4, labs, cols, dash, NULL);
    snprintf(note, sizeof note,
             "Fit: seed 11, sigma 1 mrad, 365 measurements, a priori a0 +30 %%; fitted a0 off by %+.1e "
             "(relative). Truth: test/support/ref_avg.c (long double).",
             a0_rel_fit);
    svg_text(&d, 90, 490, 12, "start", "#000", note);
    svg_text(&d, 90, 508, 12, "start", "#000",
             "Both predictions start from the estimated l at the last measurement; only a0 differs.");
    return svg_end(&d);
}

/* Copy a text file into a code block: the lines the tests printed (not
 * cmocka's own "[ ... ]" lines). */
static int copy_block(FILE *out, const char *path)
{
    FILE *f = fopen(path, "r");
    char line[2048];
    if (f == NULL) {
        return -1;
    }
    fputs("```\n", out);
    while (fgets(line, sizeof line, f) != NULL) {
        if (line[0] != '[') {
            fputs(line, out);
        }
    }
    fputs("```\n", out);
    fclose(f);
    return 0;
}

/* VALUE of TARGET,PRECISION,NAME in build/bench.csv, or -1. */
static long bench_val(const char *path, const char *tp, const char *name)
{
    FILE *f = fopen(path, "r");
    char line[512], want[256];
    long v = -1;
    size_t n;
    if (f == NULL) {
        return -1;
    }
    snprintf(want, sizeof want, "%s,%s,", tp, name);
    n = strlen(want);
    while (fgets(line, sizeof line, f) != NULL) {
        if (strncmp(line, want, n) == 0) {
            v = strtol(line + n, NULL, 10);
        }
    }
    fclose(f);
    return v;
}

/* Bytes of fn in the section `header` of build/size.txt ("  NAME BYTES ..."), or -1;
 * path (may be NULL) gets the rest of the line. */
static long size_val(const char *file, const char *header, const char *fn, char *path, size_t plen)
{
    FILE *f = fopen(file, "r");
    char line[1024], name[128];
    long v = -1, x;
    int in = 0, off = 0;
    if (f == NULL) {
        return -1;
    }
    while (fgets(line, sizeof line, f) != NULL) {
        if (strncmp(line, "==", 2) == 0) {
            in = strstr(line, header) != NULL;
            continue;
        }
        if (in && sscanf(line, " %127s %ld%n", name, &x, &off) == 2 && strcmp(name, fn) == 0) {
            v = x;
            if (path != NULL) {
                const char *p = line + off;
                while (*p == ' ' || *p == '+') {
                    p++;
                }
                snprintf(path, plen, "%s", p);
                path[strcspn(path, "\n")] = '\0';
            }
        }
    }
    fclose(f);
    return v;
}

static void bar_row(FILE *o, const char *what, long v, long lim, const char *unit, const char *note)
{
    char cell[64], verdict[64];
    if (v < 0) {
        snprintf(cell, sizeof cell, "not measured");
        snprintf(verdict, sizeof verdict, "not measured");
    } else {
        snprintf(cell, sizeof cell, "%ld %s", v, unit);
        if (v <= lim) {
            snprintf(verdict, sizeof verdict, "met");
        } else {
            snprintf(verdict, sizeof verdict, "MISSED by %ld", v - lim);
        }
    }
    fprintf(o, "| %s | %ld %s | %s%s | %s |\n", what, lim, unit, cell, note, verdict);
}

static const char *const intro =
    "# Learning the torque in flight: a0 (and a1) and the L direction from measurements\n\n"
    "*Generated by `make est-report` (tools/est_report.c) from the runs of test/test_jac.c and "
    "test/test_est.c (float and double), build/bench.csv of `make bench` (QEMU, Cortex-M4F) and "
    "build/size.txt of `make size`; do not edit.*\n\n"
    "The prediction is only as good as a0, and a0 is known before flight to tens of percent at best. "
    "The module learns it from what every spacecraft measures: the direction of L. An "
    "error-state Kalman filter in a caller-owned struct (fsw/est/, fsw/api/est.c) estimates the "
    "direction `l` and `kappa0` (and `kappa1`) from measured unit vectors `l_meas_O` with their "
    "angular noise, over the closed-form propagation with its derivatives (fsw/model/jac.c); `a0`, "
    "`a1` follow through `d kappa0 / d a0 = F kscale / |L|`, `d kappa1 / d a1 = G kscale / |L|`, "
    "`kscale = r0^2 / sqrt(mu p)`. The same code runs on the ground: `lvec-sim --fit` (docs/cli.md).\n\n"
    "## The calls\n\n"
    "| call | what |\n|---|---|\n"
    "| `lvec_*_predict_jac(st, t, out, jac)` | the prediction at t and `d l(t) / d(d1, d2, kappa0, kappa1)`: "
    "d1, d2 [rad] along `jac.b1_O`, `jac.b2_O` on the tangent plane of the anchor's `l0`; "
    "`jac.dk0_da0`, `dk1_da1` convert to N m |\n"
    "| `lvec_*_est_cfg_defaults(ecfg)` | a priori a0, a1 and their sigmas, `sigma_l0`, `gate` (25), process "
    "noise `q_l`, `q_k0`, `q_k1` (0), `estimate_a1` |\n"
    "| `lvec_*_est_init(est, st, ecfg)` | from an initialised predictor state: a copy of its orbit, its F, "
    "G, kscale, \\|L\\| and its anchor (the a priori `l` at t0, sigma `sigma_l0`) |\n"
    "| `lvec_*_est_update(est, t, l_meas_O, sigma)` | one measurement at t >= the epoch: `LVEC_OK` "
    "accepted, `LVEC_REJECTED` refused by the gate and counted, an error status with the estimator "
    "byte-identical |\n"
    "| `lvec_*_est_get(est, out)` | the epoch, `l`, its error axes, a0, a1, kappa0, kappa1, the 4 x 4 "
    "covariance of (d1, d2, a0, a1), sigmas, counters, flags |\n"
    "| `lvec_*_est_state(est, st_in, st_out)` | the predictor state with the estimate: `st_in`'s "
    "configuration with a0, a1 replaced, anchored on the estimated `l` at the epoch, built through "
    "the one build path (state/build.c), for the normal prediction calls |\n\n"
    "`LVEC_REJECTED` is not an error and the one status other than `LVEC_OK` that writes the "
    "caller's object: a refused measurement is counted (`n_rejected`, `rej_run`, "
    "`LVEC_EST_F_REJ_RUN` after 8 in a row), not swallowed, and nothing else changes. Flags: "
    "`LVEC_EST_F_A1` (kappa1 estimated), `LVEC_EST_F_A0_UNOBS` (F = 0, or d kappa0 / d a0 below 1e-12 "
    "per N m: a0 does not act and is not estimated; `est_get` reports a0 = sigma_a0 = 0, "
    "`est_state` keeps the state's a0), `LVEC_EST_F_A1_UNOBS`, `LVEC_EST_F_COARSE` (the splitting's "
    "substeps were capped). In a build with `LVEC_WITH_A1` 0, `estimate_a1` or an a priori a1 != 0 "
    "is `LVEC_E_UNSUPPORTED` (test/test_noa1.c). The estimator's layout (one block with an identity "
    "word and the state's integrity sum, 152 B in float, 248 B in double) is tabled in "
    "docs/interface.md.\n\n";

static const char *const deriv =
    "## The derivatives\n\n"
    "In the frame turning with the Sun line, basis `(tau, n, e_r)`, `c = R_Y(-nu) l` obeys "
    "`dc/dnu = Omega x c`, `Omega = (0, -1, kappa0 + kappa1 c_z)`. The error of the direction is "
    "`(d1, d2)` on the tangent plane of `c0` along `(b1, b2) = lvec_tangent_basis(c0)` (b1 from the "
    "axis of the smallest `|c0_i|`, `b2 = c0 x b1`); `J_j = d c1 / d x_j`, `x = (d1, d2, kappa0, "
    "kappa1)`, and `d l1_O = R_Y(nu1) d c1` (the frames do not depend on x).\n\n"
    "**Closed form (kappa1 = 0), any horizon.** `W = sqrt(1 + kappa0^2)`, `w = (0, wy, wz) = "
    "(0, -1, kappa0)/W`, `K = [w]x`, `Delta nu = 2 pi dN + d` (whole orbits dN), phase "
    "`phi = d + (W - 1) d + 2 pi frac((W - 1) dN)`, the fraction in exact fixed point "
    "(lvec_turn_q64, lvec_turn_frac: the prediction's own phase), `s = sin phi`, `C = 1 - cos phi` "
    "(as `s^2 / (1 + cos phi)`: no cancellation at small phi). Then\n\n"
    "    R = I + s K + C K^2,   c1 = R c0,   J_1 = R b1,   J_2 = R b2,\n"
    "    J_3 = D c0,  D = phi' (cos phi K + s K^2) + s [u]x + C (u w^T + w u^T),\n"
    "         u = d w / d kappa0 = (0, kappa0, 1) / W^3,  phi' = kappa0 Delta nu / W,\n"
    "    J_4 = R g / W,  g = int_0^Phi (q.c0) (q x c0) dpsi,  Phi = W Delta nu,\n"
    "         q(psi) = R(-psi) e_z = qA + qB cos psi - qC sin psi.\n\n"
    "`phi'` takes the whole `Delta nu`: the kappa0 column grows secularly, which is what makes kappa0 "
    "observable. `J_4` is the variational equation of kappa1 at kappa1 = 0, `z' = Omega x z + c_z "
    "(e_z x c)`, solved in the frame that turns with R: the integrand is a trigonometric polynomial "
    "of degree 2, so g has six terms (the integrals of 1, cos, sin, cos^2, cos sin, sin^2 over "
    "[0, Phi]). So on a state without a1 every column is closed-form at every t the prediction "
    "accepts, the kappa1 column included: it tells how observable a1 is from there.\n\n"
    "**With kappa1 != 0 (splitting).** `Omega x c = Omega0 x c + kappa1 c_z (e_z x c)`, both parts "
    "exact rotations: `A(h)` the rotation above, `B(h)` about `e_z` by `alpha = kappa1 h c_z` (`c_z` "
    "is constant under B). Strang: `S(h) = A(h/2) B(h) A(h/2)`, n substeps of `h = Delta nu / n` "
    "(the two half steps that meet between substeps taken as one `A(h)`); exact for kappa1 = 0, "
    "second order, `|c|` kept. The derivatives are those of the discrete map "
    "(the chain rule through every factor), so the filter linearises exactly the propagation it "
    "uses:\n\n"
    "    A:  J_j <- R J_j,   J_3 <- R J_3 + D c   (c before the rotation)\n"
    "    B:  J_j <- Rz(alpha) J_j + dalpha_j (e_z x B c),   dalpha_j = kappa1 h (J_j)_z  (+ h c_z for J_4)\n\n";
/* The derivation goes on (C99 literals hold at most 4095 characters). */
static const char *const deriv2 =
    "The substep rule: n is the smallest count with `0.1 |kappa1| (1 + kappa0^2 + kappa1^2) h^3 <= "
    "6e-8` (half an ulp of 1 in float; a step's error over `|kappa1| (1 + kappa0^2 + kappa1^2) h^3` "
    "stays below 0.1, its largest values with kappa0 and kappa1 near 0: test/test_jac.c measures the "
    "ratio on random cases up to |kappa| = 1000, the figures below), `|kappa1| h <= pi/4` and, with "
    "the kappa1 column, `W1 h <= 0.04` (W1 = 1 + "
    "|kappa0| + |kappa1|; that column's relative error ~1e-4), at most 64 (`LVEC_JAC_F_COARSE`, "
    "`LVEC_EST_F_COARSE` beyond), `|Delta nu| <= 64 rad`. "
    "`lvec_*_predict_jac` on a state with a1 in use returns the exact elliptic prediction in `out` "
    "and the splitting's derivatives, within 64 rad of nu of the anchor (`LVEC_E_RANGE` beyond).\n\n"
    "**Why not the variational equations of the elliptic solution.** The a1 solution (model/a1.c) "
    "finds the quartic's roots by bisection and builds Jacobi functions of a parameter m; its setup "
    "alone is several thousand instructions (`lvec_init_omega_a1` in docs/footprint.md), and a "
    "filter would need it at every update, since kappa changes every time. Its derivatives add the "
    "roots' (implicit function theorem), `dK/dm` (E(m)) and `d sn/dm` (the incomplete E), and are "
    "singular at the separatrices. The splitting is the variational equation of the averaged ODE "
    "integrated by a geometric integrator that is exact in the a0 case; its error is set by n.\n\n"
    "**Checked** (test/test_jac.c, lines below) against central differences of the kernel and of "
    "`lvec_predict` itself (the kappa1 column of an a0 state against differences of the module's "
    "exact a1 solution about a1 = 0), and against the variational equations integrated by DOP853 in "
    "OXYZ (sim_host/avg_var.c, no code shared with fsw/: `l' = k e_r x l`, `v' = k e_r x v + kappa1 "
    "(e_r.v) e_r x l`, `z0' = ... + e_r x l`, `z1' = ... + (e_r.l) e_r x l`, rtol 1e-13).\n\n";

static const char *const filt =
    "## The filter\n\n"
    "Error-state (multiplicative) extended Kalman filter (fsw/est/est.c).\n\n"
    "- **State** at the epoch (the last accepted measurement): unit `c` (l in the turning frame at "
    "its anomaly), `kappa0`, `kappa1`. **Error state** `dx = (d1, d2, dkappa0, dkappa1)`, `c_true = "
    "normalise(c + d1 b1 + d2 b2)`. **Covariance** P, 4 x 4, upper triangle; kappa1's row and column "
    "stay zero unless a1 is estimated, kappa0's where F = 0.\n"
    "- **Init** (`lvec_*_est_init`): `c` from the state's anchor, `P = diag(sigma_l0^2, sigma_l0^2, "
    "(sigma_a0 kf0)^2, (sigma_a1 kf1)^2 or 0)`, `kf0 = F kscale/|L|`, `kf1 = G kscale/|L|` from the "
    "state's model block; the state's orbit copied (an update needs no state).\n"
    "- **Propagation** to the measurement's anomaly (Kepler by `lvec_anomaly_at`): the closed form, or "
    "the splitting when a1 is estimated or kappa1 != 0; `p` the epoch's basis carried by the "
    "rotation (closed form: an orthonormal basis at `c-`, so Phi's direction block is I) or "
    "`lvec_tangent_basis(c-)` (splitting), `Phi = [[p_i . J_j]; [0, I]]`, `P- = Phi P Phi^T + |Delta nu| diag(q_l, q_l, q_k0, q_k1)`. The "
    "process noise defaults to zero (the model is deterministic).\n"
    "- **Measurement**: `y_c = R_Y(-nu) y`; residual in gnomonic coordinates `r_i = (p_i . y_c) / "
    "(c- . y_c)`, `H = [I2 0]`, `S = P-_ll + sigma^2 I2`. For `y = normalise(l + sigma (g1 u1 + g2 "
    "u2))`, g Gaussian, the gnomonic coordinates of y at the true l are exactly `sigma g`.\n"
    "- **Gate**: refused if `c- . y_c <= 1/2` or `d^2 = r^T S^-1 r > gate` (default 25: with 2 degrees "
    "of freedom a good measurement is refused with probability `exp(-12.5) = 3.7e-6`).\n"
    "- **Update**: `K = P- H^T S^-1`, `dx = K r`, `P+ = P- - K H P-`, `c+ = normalise(c- + dx1 p1 + "
    "dx2 p2)`, `kappa+ = kappa + dx_kappa`. **Reset**: the direction block carried from `p` (at "
    "`c-`) to `c+` along the shortest arc and re-expressed in `lvec_tangent_basis(c+)`.\n"
    "- **Checks**: NULL, the identity and integrity of the estimator, NaN/Inf (by bits), "
    "`| |y| - 1 | > 1e-3`, `sigma` outside [1e-9, 0.1], t before the epoch or more than 1000 orbits on, a "
    "gap beyond the splitting's range, a posterior that is not finite or not positive or beyond "
    "its bounds (`LVEC_E_NUMERIC`): a status, nothing written.\n"
    "- **Output** (`lvec_*_est_get`): `a = kappa / kf`, the covariance scaled by "
    "`diag(1, 1, 1/kf0, 1/kf1)`.\n\n";

static const char *const valid =
    "## Validation\n\n"
    "The demo scenario (sim_host/scenarios/demo.scn: |L| = 957 kg m^2/s, 1 au, e = 0.0167, a0 = 2.3e-5 "
    "N m, kappa0 = 0.12) with one measurement a day for a year, noise 0.3, 1 and 3 mrad, the a priori "
    "a0 off by +-30 %; the truth is the averaged motion from test/support/ref_avg.c (long double, "
    "independent of fsw/), nu(t) from its long-double Kepler solve; the noise is the measurement "
    "model above (splitmix64 + Box-Muller, seeds printed). Each run starts from a state anchored on "
    "the first (noisy) row with `sigma_l0` = the noise. The full-dynamics case is "
    "sim_host/scenarios/scaled.scn (the demo body on a 2 h orbit, eps ~ 2e-3) integrated by "
    "sim_host's `full_run` (the code of `lvec-sim --model full`), rtol 1e-11, 361 rows over one "
    "orbit, fitted with the averaged theory; a run on the noise-free full-model l shows the bias "
    "that the averaging error leaves in a0. The NEES band is the two-sided 95 % band of the mean of "
    "N chi^2(dim) values, `chi2_{0.025, 0.975}(N dim) / N` (Wilson-Hilferty), checked for the final "
    "estimate and after days 1, 10, 30, 91 and 182 of the same runs. sigma_a0 falls as 1/sqrt(n) "
    "with the sampling density on a fixed arc (4 a day against 1 a day: ratio 2), and faster than "
    "1/sqrt(n) along a growing arc (`phi' = kappa0 Delta nu / W` grows with the arc). Outliers: 1 % of "
    "the rows replaced by directions 100 sigma off. All of it runs in `make test` (both precisions, "
    "also under the sanitizers, FP traps and coverage).\n\n";

static const char *const limits =
    "## Limits\n\n"
    "- Bodies: any the build accepts. The estimator takes F, G, kscale and |L| from the state's "
    "model block and `lvec_*_est_state` builds with the state's kept configuration, so a tensor "
    "with products of inertia and a torque axis off the principal axes (`cfg.inertia_off_B`, "
    "`cfg.k_B`) need nothing of their own (the general-body lines above: a tensor with an oblique "
    "k_B, noise-free daily measurements of the module's own prediction, so they check the "
    "plumbing, not the theory; the validation against independent truth is on the demo and scaled "
    "bodies, principal axes and k on body z).\n"
    "- What is observable is kappa: a0 comes out through `F kscale / |L|`, so a relative error in F "
    "(the body's energy) or in |L| is the same relative error in a0.\n"
    "- The averaged theory's own error biases a0 by O(eps) (the noise-free full-dynamics line above).\n"
    "- With no process noise sigma_a0 keeps falling along the arc; unmodelled torques then make the "
    "filter overconfident and the gate refuses good data: set `q_l`, `q_k0`. Refused measurements do "
    "not move the estimate; after 8 in a row `LVEC_EST_F_REJ_RUN` asks for a re-init, nothing is done "
    "automatically.\n"
    "- With a1 estimated a gap between measurements is limited to 64 rad of nu (about 10 orbits), "
    "and the splitting's substeps grow with the gap (the cost table); the closed form (a1 not "
    "estimated, kappa1 = 0) takes up to 1000 orbits.\n"
    "- `lvec_*_est_state` anchors the predictor on the estimated `l` and the estimated a0, a1; its "
    "prediction of a state with a1 in use is the exact elliptic solution.\n\n";

int main(int argc, char **argv)
{
    const char *md = NULL, *svg = NULL, *t32 = NULL, *t64 = NULL, *bench = NULL, *size = NULL;
    static const char *const stk[] = {"est_update", "predict_jac", "est_state", "est_init", "est_get"};
    sim_case c;
    sim_result r;
    FILE *o;
    double wf = 0.0, wp = 0.0, wz = 0.0;
    long k;
    int i;
    for (i = 1; i + 1 < argc; i += 2) {
        if (strcmp(argv[i], "--md") == 0) md = argv[i + 1];
        else if (strcmp(argv[i], "--svg") == 0) svg = argv[i + 1];
        else if (strcmp(argv[i], "--test32") == 0) t32 = argv[i + 1];
        else if (strcmp(argv[i], "--test64") == 0) t64 = argv[i + 1];
        else if (strcmp(argv[i], "--bench") == 0) bench = argv[i + 1];
        else if (strcmp(argv[i], "--size") == 0) size = argv[i + 1];
    }
    if (md == NULL || svg == NULL || t32 == NULL || t64 == NULL || bench == NULL || size == NULL) {
        fprintf(stderr, "usage: est-report --md F --svg F --test32 F --test64 F --bench F --size F\n");
        return 2;
    }
    if (sim_case_load("sim_host/scenarios/demo.scn", &c) != 0) {
        fprintf(stderr, "est-report: cannot load the demo scenario\n");
        return 1;
    }
    sim_grid(&c, 2 * NDAY - 1, 1, T2);
    sim_truth(&c, T2, 2 * NDAY - 1, TR2);
    if (sim_predict_ahead(&c, T2, TR2, NDAY, 2 * NDAY - 1, 1e-3, 0.3, 11u, ef, sf, ep, &r) != 0 ||
        fig_predict(svg, r.a0 / c.a0 - 1.0) != 0) {
        fprintf(stderr, "est-report: prediction or figure failed\n");
        return 1;
    }
    for (k = 0; k < NDAY - 1; k++) {
        wf = fmax(wf, ef[k]);
        wp = fmax(wp, ep[k]);
        wz = fmax(wz, ef[k] / sf[k]);
    }
    o = fopen(md, "w");
    if (o == NULL) {
        return 1;
    }
    fputs(intro, o);
    fputs(deriv, o);
    fputs(deriv2, o);
    fputs(filt, o);
    fputs(valid, o);
    fputs("### float (f32)\n\n", o);
    if (copy_block(o, t32) != 0) {
        return 1;
    }
    fputs("\n### double (f64)\n\n", o);
    if (copy_block(o, t64) != 0) {
        return 1;
    }
    fprintf(o, "\n## The payoff: the prediction over the following year\n\n"
               "![prediction error](fig/est/predict.svg)\n\n"
               "After the year of daily measurements (seed 11, sigma 1 mrad, a priori a0 +30 %%; float), "
               "the state of `lvec_f32_est_state` predicts the next 365 days with `lvec_f32_predict`, "
               "against the truth; its predicted sigma is the estimate's covariance carried by "
               "`lvec_f32_predict_jac`. The a priori a0 from the same anchor (the estimated `l` at "
               "the last measurement, only a0 differs) is the prediction without the estimator. "
               "Fitted: at most %.2e rad over the year (at most %.2f times its own predicted sigma); "
               "a priori: up to %.2e rad. The fitted a0 is off by %+.1e (relative), sigma_a0/a0 = %.1e.\n\n",
            wf, wz, wp, r.a0 / c.a0 - 1.0, r.sa0 / c.a0);
    fputs("## Cost on Cortex-M4F (float, -O2, the flight library)\n\n"
          "From build/bench.csv (`make bench`, test/bench/bench.c: QEMU `-icount shift=0`, the "
          "harness of docs/footprint.md). The update: the mean of 64 consecutive daily updates on the "
          "benches' nominal case (1 au, e = 0.0167, a priori a0 +30 %, measurements on the prediction "
          "tilted by ~1 mrad); `:max` the largest of 32 daily updates for each eccentricity of the "
          "sweep (0 to 0.99), each timed over 8 calls from the same copy of the estimator, the "
          "copy's cost removed. `lvec_predict_jac`: the prediction times of `lvec_predict`'s bench "
          "(up to 30 orbits from the anchor, e to 0.99). Stack: tools/stack-report.py on the "
          "-fcallgraph-info graphs (static) and test/bench/stack_probe.c in QEMU (painted, "
          "includes the probe's call).\n\n"
          "| bar | limit | measured | verdict |\n|---|---|---|---|\n", o);
    {
        char note[160];
        const char *tp = "m4f,f32";
        snprintf(note, sizeof note, " (mean %ld)", bench_val(bench, tp, "lvec_est_update"));
        bar_row(o, "`lvec_est_update`, a0, worst case", bench_val(bench, tp, "lvec_est_update:max"), 2500,
                "instr", note);
        bar_row(o, "`lvec_est_update` with a1 estimated (mean)", bench_val(bench, tp, "lvec_est_update_a1"),
                2500, "instr", "");
        snprintf(note, sizeof note, " (mean %ld)", bench_val(bench, tp, "lvec_predict_jac"));
        bar_row(o, "`lvec_predict_jac`, a1 = 0, worst case", bench_val(bench, tp, "lvec_predict_jac:max"),
                1500, "instr", note);
        snprintf(note, sizeof note, " (%ld substeps)", bench_val(bench, tp, "lvec_predict_jac_a1_1d:nsub"));
        bar_row(o, "`lvec_predict_jac` with a1 in use, one day from the anchor (mean)",
                bench_val(bench, tp, "lvec_predict_jac_a1_1d"), 1500, "instr", note);
        bar_row(o, "estimator struct `lvec_f32_est`", bench_val(bench, tp, "sizeof_lvec_est"), 160, "B", "");
        for (i = 0; i < (int)(sizeof stk / sizeof stk[0]); i++) {
            char fn[64], what[96], path[512];
            long pt;
            snprintf(fn, sizeof fn, "lvec_f32_%s", stk[i]);
            snprintf(what, sizeof what, "stack of `lvec_%s`, static", stk[i]);
            k = size_val(size, "m4f f32 -O2: worst-case stack", fn, path, sizeof path);
            snprintf(fn, sizeof fn, "lvec_%s", stk[i]);
            pt = size_val(size, "m4f f32 -O2: stack measured", fn, NULL, 0);
            snprintf(note, sizeof note, "; painted %ld B", pt);
            bar_row(o, what, k, 512, "B", note);
        }
        fprintf(o, "\nWith a1 in use the derivatives' cost grows with the span: %ld instructions 30 days "
                   "from the anchor (%ld substeps%s). The other calls (means): `lvec_est_get` "
                   "%ld, `lvec_est_init` %ld, `lvec_est_state` %ld (a build: with a1 in use, the "
                   "elliptic plan). RISC-V rv32imf float: update %ld (max %ld), jac %ld (max %ld). "
                   "docs/footprint.md has every call on every target.\n\n",
                bench_val(bench, tp, "lvec_predict_jac_a1_30d"), bench_val(bench, tp, "lvec_predict_jac_a1_30d:nsub"),
                (bench_val(bench, tp, "lvec_predict_jac_a1_30d:nsub") >= 64) ? ", the cap" : "",
                bench_val(bench, tp, "lvec_est_get"), bench_val(bench, tp, "lvec_est_init"),
                bench_val(bench, tp, "lvec_est_state"), bench_val(bench, "rv32,f32", "lvec_est_update"),
                bench_val(bench, "rv32,f32", "lvec_est_update:max"), bench_val(bench, "rv32,f32", "lvec_predict_jac"),
                bench_val(bench, "rv32,f32", "lvec_predict_jac:max"));
        {
            char path[512];
            k = size_val(size, "m4f f32 -O2: worst-case stack", "lvec_f32_est_update", path, sizeof path);
            fprintf(o, "The update's deepest static path (frames in bytes): %s.\n\n", path);
        }
    }
    fputs(limits, o);
    fclose(o);
    printf("wrote %s and %s\n", md, svg);
    return 0;
}
