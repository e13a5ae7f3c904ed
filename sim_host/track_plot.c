/*
 * track_plot.c - see track_plot.h. The axis fit diagonalises the 3x3
 * covariance of the points by cyclic Jacobi rotations (at most 50 sweeps).
 */
#include "track_plot.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "svg.h"

static double dot3(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

static void cross3(const double a[3], const double b[3], double r[3])
{
    r[0] = a[1] * b[2] - a[2] * b[1];
    r[1] = a[2] * b[0] - a[0] * b[2];
    r[2] = a[0] * b[1] - a[1] * b[0];
}

static void unit3(double v[3])
{
    double n = sqrt(dot3(v, v));
    v[0] /= n;
    v[1] /= n;
    v[2] /= n;
}

void track_turning(const double l_O[3], double nu, double c[3])
{
    double s = sin(nu), co = cos(nu);
    c[0] = l_O[0] * co - l_O[2] * s; /* tau = (cos nu, 0, -sin nu) */
    c[1] = l_O[1];                   /* n = Y */
    c[2] = l_O[0] * s + l_O[2] * co; /* e_r = (sin nu, 0, cos nu) */
}

void track_fit_axis(const double *c, long n, double axis[3])
{
    double m[3] = {0, 0, 0}, A[3][3] = {{0}}, V[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    long k;
    int i, j, sweep, best = 0;
    for (k = 0; k < n; k++)
        for (i = 0; i < 3; i++) m[i] += c[3 * k + i] / (double)n;
    for (k = 0; k < n; k++)
        for (i = 0; i < 3; i++)
            for (j = 0; j < 3; j++) A[i][j] += (c[3 * k + i] - m[i]) * (c[3 * k + j] - m[j]);
    for (sweep = 0; sweep < 50; sweep++) {
        double off = fabs(A[0][1]) + fabs(A[0][2]) + fabs(A[1][2]);
        if (off <= 1e-300 || off <= 1e-15 * (fabs(A[0][0]) + fabs(A[1][1]) + fabs(A[2][2]))) break;
        for (i = 0; i < 2; i++) {
            for (j = i + 1; j < 3; j++) {
                double th, t, cs, sn;
                int r;
                if (A[i][j] == 0.0) continue;
                th = (A[j][j] - A[i][i]) / (2.0 * A[i][j]);
                t = (th >= 0 ? 1.0 : -1.0) / (fabs(th) + sqrt(th * th + 1.0));
                cs = 1.0 / sqrt(t * t + 1.0);
                sn = t * cs;
                for (r = 0; r < 3; r++) { /* A <- A J (columns i, j) */
                    double a = A[r][i], b = A[r][j];
                    A[r][i] = cs * a - sn * b;
                    A[r][j] = sn * a + cs * b;
                }
                for (r = 0; r < 3; r++) { /* A <- J^T A (rows i, j) */
                    double a = A[i][r], b = A[j][r];
                    A[i][r] = cs * a - sn * b;
                    A[j][r] = sn * a + cs * b;
                }
                for (r = 0; r < 3; r++) {
                    double a = V[r][i], b = V[r][j];
                    V[r][i] = cs * a - sn * b;
                    V[r][j] = sn * a + cs * b;
                }
            }
        }
    }
    for (i = 1; i < 3; i++)
        if (A[i][i] < A[best][best]) best = i;
    axis[0] = V[0][best];
    axis[1] = V[1][best];
    axis[2] = V[2][best];
    /* the points must span a plane: the two other eigenvalues clearly larger */
    {
        double lo = A[best][best], hi = fmax(fmax(A[0][0], A[1][1]), A[2][2]);
        if (!(hi > 0.0) || !(lo < 1e-6 * hi) || !(dot3(axis, axis) > 0.5)) {
            axis[0] = 0.0;
            axis[1] = 1.0;
            axis[2] = 0.0;
            return;
        }
    }
    if (dot3(axis, m) < 0.0) {
        axis[0] = -axis[0];
        axis[1] = -axis[1];
        axis[2] = -axis[2];
    }
}

/* projection basis: centre w, up = ref made orthogonal, right = up x w */
typedef struct {
    double w[3], up[3], rt[3];
} proj_t;

static void proj_init(proj_t *p, const double w[3], const double ref[3], const double alt[3])
{
    double d;
    int i;
    for (i = 0; i < 3; i++) p->w[i] = w[i];
    unit3(p->w);
    d = dot3(ref, p->w);
    for (i = 0; i < 3; i++) p->up[i] = ref[i] - d * p->w[i];
    if (dot3(p->up, p->up) < 1e-6) {
        d = dot3(alt, p->w);
        for (i = 0; i < 3; i++) p->up[i] = alt[i] - d * p->w[i];
    }
    unit3(p->up);
    cross3(p->up, p->w, p->rt);
}

/* Lambert azimuthal equal-area: r = 2 sin(theta/2) */
static void proj(const proj_t *p, const double v[3], double *x, double *y)
{
    double a = dot3(v, p->rt), b = dot3(v, p->up), s = sqrt(a * a + b * b);
    double c = dot3(v, p->w), r = sqrt(fmax(0.0, 2.0 * (1.0 - c)));
    if (s > 0.0) {
        *x = r * a / s;
        *y = r * b / s;
    } else {
        *x = 0.0;
        *y = (c < 0.0) ? 2.0 : 0.0;
    }
}

/* rings of equal angle from the centre, labelled */
static void rings(svg_doc *d, const svg_panel *P, double rmax, const char *what)
{
    static const int deg[] = {5, 10, 20, 30, 45, 60, 90, 120, 150};
    char buf[48];
    int i, drawn = 0;
    for (i = 0; i < (int)(sizeof deg / sizeof deg[0]); i++) {
        double r = 2.0 * sin(0.5 * deg[i] * M_PI / 180.0);
        if (r > rmax * 1.35) break;
        if (r < 0.12 * rmax) continue;
        svg_circle(d, P, 0.0, 0.0, r, "#ccc", 0.8, "2,3");
        snprintf(buf, sizeof buf, "%d\xc2\xb0%s", deg[i], drawn == 0 ? what : "");
        if (r < rmax) svg_text(d, svg_px(P, 0.7071 * r) + 2.0, svg_py(P, -0.7071 * r) + 11.0, 10.0, "start", "#888", buf);
        drawn++;
    }
}

static void mark(svg_doc *d, const svg_panel *P, double x, double y, const char *label, const char *color)
{
    double X = svg_px(P, x), Y = svg_py(P, y);
    if (X < P->x || X > P->x + P->w || Y < P->y || Y > P->y + P->h) return;
    fprintf(d->f, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"4\" fill=\"none\" stroke=\"%s\" stroke-width=\"1.5\"/>\n",
            X, Y, color);
    svg_text(d, X + 6.0, Y - 5.0, 12.0, "start", color, label);
}

static void panel_map(svg_doc *d, svg_panel *P, const proj_t *pr, long n, const double *nu, const double *va,
                      const double *vf, const double *vaxis, double cone_r, const char *title,
                      const char *ring_what, const char *up_lbl, const char *side_lbl, int side_right)
{
    double *xa = malloc((size_t)n * 4 * sizeof(double)), *ya, *xf, *yf, rmax = 0.0;
    long k;
    if (xa == NULL) return;
    ya = xa + n;
    xf = ya + n;
    yf = xf + n;
    for (k = 0; k < n; k++) {
        proj(pr, va + 3 * k, &xa[k], &ya[k]);
        rmax = fmax(rmax, hypot(xa[k], ya[k]));
        if (vf != NULL) {
            proj(pr, vf + 3 * k, &xf[k], &yf[k]);
            rmax = fmax(rmax, hypot(xf[k], yf[k]));
        }
    }
    if (vaxis != NULL) { /* the path of the cone axis (OXYZ panel) */
        for (k = 0; k < n; k++) {
            double x, y;
            proj(pr, vaxis + 3 * k, &x, &y);
            rmax = fmax(rmax, hypot(x, y));
        }
    }
    rmax = fmin(2.0, fmax(1.12 * rmax, 0.05));
    P->x0 = -rmax;
    P->x1 = rmax;
    P->y0 = -rmax;
    P->y1 = rmax;
    svg_frame(d, P, title);
    rings(d, P, rmax, ring_what);
    if (cone_r > 0.0) svg_circle(d, P, 0.0, 0.0, cone_r, "#555", 1.2, "6,4");
    if (vaxis != NULL) { /* one revolution of the axis is enough: it repeats */
        double *xw = malloc((size_t)n * 2 * sizeof(double));
        long na = 1;
        while (na < n && fabs(nu[na] - nu[0]) <= 2.0 * M_PI) na++;
        if (na < n) na++;
        if (xw != NULL) {
            for (k = 0; k < na; k++) proj(pr, vaxis + 3 * k, &xw[k], &xw[n + k]);
            svg_line(d, P, xw, xw + n, na, "#555", 1.2, "6,4");
            free(xw);
        }
    }
    if (vf != NULL) svg_line(d, P, xf, yf, n, "#e8474a", 3.2, NULL);
    svg_line(d, P, xa, ya, n, "#1f4fb4", 1.2, NULL);
    mark(d, P, xa[0], ya[0], "start", "#000");
    mark(d, P, xa[n - 1], ya[n - 1], "end", "#000");
    svg_text(d, P->x + 0.5 * P->w, P->y + 14.0, 11.0, "middle", "#555", up_lbl);
    if (side_right) {
        svg_text(d, P->x + P->w - 4.0, P->y + 0.5 * P->h, 11.0, "end", "#555", side_lbl);
    } else {
        svg_text(d, P->x + 4.0, P->y + 0.5 * P->h, 11.0, "start", "#555", side_lbl);
    }
    free(xa);
}

int track_plot_svg(const char *path, const track_plot_t *tp)
{
    svg_doc d;
    svg_panel L = {60, 70, 430, 430, -1, 1, -1, 1, 0, 0}, R = {560, 70, 430, 430, -1, 1, -1, 1, 0, 0};
    double *ca, *cf = NULL, *wax, w[3], c0, cone_r;
    const double er_T[3] = {0, 0, 1}, tau_T[3] = {1, 0, 0}, Z[3] = {0, 0, 1}, X[3] = {1, 0, 0};
    double Yc[3] = {0, 1, 0};
    const char *ylab = "OXYZ (inertial), centred on the orbit normal Y", *ring = " from Y";
    proj_t pt, po;
    long n = tp->n, k;
    int rc;
    if (n < 1) return -1;
    ca = malloc((size_t)n * 3 * sizeof(double) * (tp->l_full ? 3 : 2));
    if (ca == NULL) return -1;
    wax = ca + 3 * n;
    if (tp->l_full) cf = wax + 3 * n;
    for (k = 0; k < n; k++) {
        track_turning(tp->l_avg + 3 * k, tp->nu[k], ca + 3 * k);
        if (cf) track_turning(tp->l_full + 3 * k, tp->nu[k], cf + 3 * k);
    }
    if (dot3(tp->axis_T, tp->axis_T) > 0.0) {
        w[0] = tp->axis_T[0];
        w[1] = tp->axis_T[1];
        w[2] = tp->axis_T[2];
        unit3(w);
        if (dot3(w, ca) < 0.0) {
            w[0] = -w[0];
            w[1] = -w[1];
            w[2] = -w[2];
        }
    } else {
        track_fit_axis(ca, n, w);
    }
    /* the cone axis in OXYZ along the track: R_Y(nu) w */
    for (k = 0; k < n; k++) {
        double s = sin(tp->nu[k]), c = cos(tp->nu[k]);
        wax[3 * k] = w[0] * c + w[2] * s;
        wax[3 * k + 1] = w[1];
        wax[3 * k + 2] = -w[0] * s + w[2] * c;
    }
    c0 = fmax(-1.0, fmin(1.0, dot3(w, ca)));
    cone_r = sqrt(2.0 * (1.0 - c0));
    {   /* OXYZ map: centred on the pole (+Y or -Y) of the hemisphere the track is in */
        double my = 0.0;
        for (k = 0; k < n; k++) my += tp->l_avg[3 * k + 1];
        if (my < 0.0) {
            Yc[1] = -1.0;
            ylab = "OXYZ (inertial), centred on -Y (anti-normal)";
            ring = " from -Y";
        }
    }
    if (svg_begin(&d, path, 1040, 700) != 0) {
        free(ca);
        return -1;
    }
    svg_text(&d, 520, 24, 16, "middle", "#000", tp->title);
    proj_init(&pt, w, er_T, tau_T);
    proj_init(&po, Yc, Z, X);
    panel_map(&d, &L, &pt, n, tp->nu, ca, cf, NULL, cone_r, "frame turning with the Sun line, centred on the cone axis OP",
              " from OP", "up: Sun line e_r", "", 0);
    panel_map(&d, &R, &po, n, tp->nu, tp->l_avg, tp->l_full, wax, 0.0, ylab, ring, "up: Z (perihelion)",
              Yc[1] > 0.0 ? "\xe2\x86\x90 X" : "X \xe2\x86\x92", Yc[1] < 0.0);
    {
        const char *lab[3] = {"averaged (flight module)", "full (DOP853)", "cone about OP (left) / path of its axis (right)"};
        const char *col[3] = {"#1f4fb4", "#d62728", "#555"};
        const char *dsh[3] = {NULL, NULL, "6,4"};
        const int dot[3] = {0, 0, 0};
        svg_panel G = {60, 505, 430, 60, 0, 1, 0, 1, 0, 0};
        svg_legend(&d, &G, 0, tp->l_full ? 3 : 2, tp->l_full ? lab : (const char *const[]){lab[0], lab[2]},
                   tp->l_full ? col : (const char *const[]){col[0], col[2]},
                   tp->l_full ? dsh : (const char *const[]){dsh[0], dsh[2]},
                   tp->l_full ? dot : (const int[]){0, 0});
    }
    svg_text(&d, 60, 600, 12, "start", "#000",
             "Both maps: Lambert azimuthal equal-area projections of the unit sphere, seen from outside; rings: angle from the centre.");
    svg_text(&d, 60, 618, 12, "start", "#000",
             "Left: in the frame (tau, n, e_r) that turns with the Sun line the averaged l turns rigidly about the fixed axis OP,");
    svg_text(&d, 60, 636, 12, "start", "#000",
             "so its track is the dashed circle (the cone). Right: the same tracks in OXYZ; the dashed curve is the cone axis,");
    svg_text(&d, 60, 654, 12, "start", "#000", "which turns about Y with the Sun line (at the angle rho* from Y, tan rho* = -kappa0).");
    if (tp->note != NULL) svg_text(&d, 60, 676, 12, "start", "#333", tp->note);
    rc = svg_end(&d);
    free(ca);
    return rc;
}
