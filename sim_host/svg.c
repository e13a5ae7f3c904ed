/*
 * svg.c - see svg.h. Ticks: linear axes get 1, 2 or 5 x 10^k steps (4 to 10
 * ticks), log axes one tick per decade.
 */
#include "svg.h"

#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

static void put(svg_doc *d, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

static void put(svg_doc *d, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    if (vfprintf(d->f, fmt, ap) < 0) {
        d->failed = 1;
    }
    va_end(ap);
}

/* XML-escaped text */
static void put_text(svg_doc *d, const char *s)
{
    for (; *s != '\0'; s++) {
        switch (*s) {
        case '&': put(d, "&amp;"); break;
        case '<': put(d, "&lt;"); break;
        case '>': put(d, "&gt;"); break;
        default: put(d, "%c", *s); break;
        }
    }
}

int svg_begin(svg_doc *d, const char *path, double width, double height)
{
    d->f = fopen(path, "w");
    d->width = width;
    d->height = height;
    d->failed = 0;
    if (d->f == NULL) {
        return -1;
    }
    put(d, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
           "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" "
           "viewBox=\"0 0 %.0f %.0f\" font-family=\"DejaVu Sans, Arial, sans-serif\">\n"
           "<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n",
        width, height, width, height);
    return 0;
}

int svg_end(svg_doc *d)
{
    put(d, "</svg>\n");
    if (fclose(d->f) != 0) {
        d->failed = 1;
    }
    d->f = NULL;
    return d->failed ? -1 : 0;
}

static double tx(double v, int lg) { return lg ? log10(v) : v; }

double svg_px(const svg_panel *p, double x)
{
    double a = tx(p->x0, p->xlog), b = tx(p->x1, p->xlog);
    return p->x + (tx(x, p->xlog) - a) / (b - a) * p->w;
}

double svg_py(const svg_panel *p, double y)
{
    double a = tx(p->y0, p->ylog), b = tx(p->y1, p->ylog);
    return p->y + p->h - (tx(y, p->ylog) - a) / (b - a) * p->h;
}

static int usable(const svg_panel *p, double x, double y)
{
    return isfinite(x) && isfinite(y) && (!p->xlog || x > 0.0) && (!p->ylog || y > 0.0);
}

static double nice_step(double range)
{
    double raw = range / 6.0, mag = pow(10.0, floor(log10(raw))), f = raw / mag;
    return mag * (f < 1.5 ? 1.0 : f < 3.5 ? 2.0 : f < 7.5 ? 5.0 : 10.0);
}

static void fmt_tick(char *buf, size_t n, double v, int lg)
{
    if (lg) {
        snprintf(buf, n, "1e%d", (int)lround(log10(v)));
    } else if (v == 0.0 || (fabs(v) >= 1e-4 && fabs(v) < 1e5)) {
        snprintf(buf, n, "%g", v);
    } else {
        snprintf(buf, n, "%.0e", v);
    }
}

/* ticks of one axis: calls back with the data value of each tick */
static int ticks(double lo, double hi, int lg, double *out, int max)
{
    int n = 0;
    if (lg) {
        double a = ceil(log10(lo) - 1e-9), b = floor(log10(hi) + 1e-9), st = 1.0;
        while ((b - a) / st > 8.0) st += 1.0;
        for (double k = a; k <= b + 1e-9 && n < max; k += st) out[n++] = pow(10.0, k);
    } else {
        double st = nice_step(hi - lo), v = ceil(lo / st - 1e-9) * st;
        for (; v <= hi + 1e-9 * st && n < max; v += st) out[n++] = (fabs(v) < 1e-12 * st) ? 0.0 : v;
    }
    return n;
}

void svg_frame(svg_doc *d, const svg_panel *p, const char *title)
{
    put(d, "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"none\" stroke=\"#444\" "
           "stroke-width=\"1\"/>\n", p->x, p->y, p->w, p->h);
    if (title != NULL) {
        svg_text(d, p->x + 0.5 * p->w, p->y - 8.0, 14.0, "middle", "#000", title);
    }
}

void svg_axes(svg_doc *d, const svg_panel *p, const char *title, const char *xlabel,
              const char *ylabel)
{
    double tv[64];
    char buf[32];
    int n, i;
    n = ticks(p->x0, p->x1, p->xlog, tv, 64);
    for (i = 0; i < n; i++) {
        double X = svg_px(p, tv[i]);
        put(d, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#ddd\"/>\n", X, p->y, X,
            p->y + p->h);
        fmt_tick(buf, sizeof buf, tv[i], p->xlog);
        svg_text(d, X, p->y + p->h + 15.0, 11.0, "middle", "#333", buf);
    }
    n = ticks(p->y0, p->y1, p->ylog, tv, 64);
    for (i = 0; i < n; i++) {
        double Y = svg_py(p, tv[i]);
        put(d, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#ddd\"/>\n", p->x, Y,
            p->x + p->w, Y);
        fmt_tick(buf, sizeof buf, tv[i], p->ylog);
        svg_text(d, p->x - 5.0, Y + 4.0, 11.0, "end", "#333", buf);
    }
    svg_frame(d, p, title);
    if (xlabel != NULL) {
        svg_text(d, p->x + 0.5 * p->w, p->y + p->h + 34.0, 12.0, "middle", "#000", xlabel);
    }
    if (ylabel != NULL) {
        double X = p->x - 48.0, Y = p->y + 0.5 * p->h;
        put(d, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"12\" text-anchor=\"middle\" "
               "transform=\"rotate(-90 %.1f %.1f)\">", X, Y, X, Y);
        put_text(d, ylabel);
        put(d, "</text>\n");
    }
}

static void clip_open(svg_doc *d, const svg_panel *p)
{
    put(d, "<svg x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" viewBox=\"%.1f %.1f %.1f %.1f\" "
           "overflow=\"hidden\">\n", p->x, p->y, p->w, p->h, p->x, p->y, p->w, p->h);
}

void svg_line(svg_doc *d, const svg_panel *p, const double *x, const double *y, long n,
              const char *color, double width, const char *dash)
{
    double lx = 0.0, ly = 0.0;
    int open = 0;
    long i;
    clip_open(d, p);
    for (i = 0; i < n; i++) {
        double X, Y;
        if (!usable(p, x[i], y[i])) {
            if (open) put(d, "\"/>\n");
            open = 0;
            continue;
        }
        X = svg_px(p, x[i]);
        Y = svg_py(p, y[i]);
        if (!open) {
            put(d, "<polyline fill=\"none\" stroke=\"%s\" stroke-width=\"%.2f\" stroke-linejoin=\"round\"%s%s%s "
                   "points=\"%.1f,%.1f", color, width, dash ? " stroke-dasharray=\"" : "", dash ? dash : "",
                dash ? "\"" : "", X, Y);
            open = 1;
            lx = X;
            ly = Y;
        } else if (fabs(X - lx) + fabs(Y - ly) > 0.8 || i == n - 1) {
            put(d, " %.1f,%.1f", X, Y);
            lx = X;
            ly = Y;
        }
    }
    if (open) put(d, "\"/>\n");
    put(d, "</svg>\n");
}

void svg_band(svg_doc *d, const svg_panel *p, const double *x, const double *lo, const double *hi,
              long n, const char *color, double opacity)
{
    long ncol = (long)p->w + 1, i, c, m = 0;
    double *bx = malloc((size_t)ncol * 3 * sizeof(double)), *bl, *bh;
    if (bx == NULL) return;
    bl = bx + ncol;
    bh = bl + ncol;
    for (c = 0; c < ncol; c++) bx[c] = NAN;
    for (i = 0; i < n; i++) {
        double X;
        if (!usable(p, x[i], lo[i]) || !usable(p, x[i], hi[i])) continue;
        X = svg_px(p, x[i]) - p->x;
        c = (long)floor(X);
        if (c < 0 || c >= ncol) continue;
        if (isnan(bx[c])) {
            bx[c] = X;
            bl[c] = lo[i];
            bh[c] = hi[i];
        } else {
            bl[c] = fmin(bl[c], lo[i]);
            bh[c] = fmax(bh[c], hi[i]);
        }
    }
    clip_open(d, p);
    put(d, "<polygon fill=\"%s\" fill-opacity=\"%.2f\" stroke=\"%s\" stroke-width=\"0.6\" points=\"", color,
        opacity, color);
    for (c = 0; c < ncol; c++) {
        if (isnan(bx[c])) continue;
        put(d, "%s%.1f,%.1f", m++ ? " " : "", p->x + bx[c], svg_py(p, bh[c]));
    }
    for (c = ncol - 1; c >= 0; c--) {
        if (isnan(bx[c])) continue;
        put(d, " %.1f,%.1f", p->x + bx[c], svg_py(p, bl[c]));
    }
    put(d, "\"/>\n</svg>\n");
    free(bx);
}

void svg_dots(svg_doc *d, const svg_panel *p, const double *x, const double *y, long n,
              const char *color, double r)
{
    long i;
    put(d, "<g fill=\"%s\">\n", color);
    for (i = 0; i < n; i++) {
        double X, Y;
        if (!usable(p, x[i], y[i])) continue;
        X = svg_px(p, x[i]);
        Y = svg_py(p, y[i]);
        if (X < p->x || X > p->x + p->w || Y < p->y || Y > p->y + p->h) continue;
        put(d, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"%.2f\"/>\n", X, Y, r);
    }
    put(d, "</g>\n");
}

void svg_circle(svg_doc *d, const svg_panel *p, double cx, double cy, double rad,
                const char *color, double width, const char *dash)
{
    double R = fabs(svg_px(p, cx + rad) - svg_px(p, cx));
    clip_open(d, p);
    put(d, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"%.1f\" fill=\"none\" stroke=\"%s\" stroke-width=\"%.2f\"%s%s%s/>\n",
        svg_px(p, cx), svg_py(p, cy), R, color, width, dash ? " stroke-dasharray=\"" : "",
        dash ? dash : "", dash ? "\"" : "");
    put(d, "</svg>\n");
}

void svg_text(svg_doc *d, double x, double y, double size, const char *anchor,
              const char *color, const char *text)
{
    put(d, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"%.1f\" text-anchor=\"%s\" fill=\"%s\">", x, y, size,
        anchor, color);
    put_text(d, text);
    put(d, "</text>\n");
}

void svg_legend(svg_doc *d, const svg_panel *p, int corner, int n, const char *const *labels,
                const char *const *colors, const char *const *dashes, const int *dot)
{
    double w = 0.0, h = 18.0 * n + 8.0, x, y;
    int i;
    for (i = 0; i < n; i++) {
        double lw = 6.5 * (double)strlen(labels[i]) + 40.0;
        if (lw > w) w = lw;
    }
    x = corner ? p->x + p->w - w - 8.0 : p->x + 8.0;
    y = p->y + 8.0;
    put(d, "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"white\" fill-opacity=\"0.85\" "
           "stroke=\"#999\"/>\n", x, y, w, h);
    for (i = 0; i < n; i++) {
        double Y = y + 14.0 + 18.0 * i;
        if (dot != NULL && dot[i]) {
            put(d, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"2.5\" fill=\"%s\"/>\n", x + 18.0, Y - 4.0, colors[i]);
        } else {
            put(d, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"%s\" stroke-width=\"2\"%s%s%s/>\n",
                x + 6.0, Y - 4.0, x + 30.0, Y - 4.0, colors[i], (dashes && dashes[i]) ? " stroke-dasharray=\"" : "",
                (dashes && dashes[i]) ? dashes[i] : "", (dashes && dashes[i]) ? "\"" : "");
        }
        svg_text(d, x + 36.0, Y, 11.0, "start", "#000", labels[i]);
    }
}
