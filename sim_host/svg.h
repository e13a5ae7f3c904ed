/*
 * svg.h - a small SVG writer for the validation figures (host side, no
 * dependency beyond stdio): a document, rectangular panels with linear or
 * logarithmic axes, polylines, dots, circles, text and a legend.
 * Coordinates: a panel maps its data range onto a pixel rectangle of the
 * document (y up in data, down in SVG). Non-finite points (and, on a log
 * axis, values <= 0) break a polyline and are skipped by dots.
 */
#ifndef LVEC_SVG_H
#define LVEC_SVG_H

#include <stdio.h>

typedef struct {
    FILE *f;
    double width, height; /* [px] */
    int failed;           /* a write failed */
} svg_doc;

typedef struct {
    double x, y, w, h;     /* [px] plot rectangle in the document (x, y: top left) */
    double x0, x1, y0, y1; /* data range shown */
    int xlog, ylog;        /* logarithmic axes (range > 0) */
} svg_panel;

/* Open path and write the header. Returns 0, or -1 if the file cannot be opened. */
int svg_begin(svg_doc *d, const char *path, double width, double height);
/* Close the document. Returns 0, or -1 if any write failed. */
int svg_end(svg_doc *d);

/* Pixel position of a data point (no clipping). */
double svg_px(const svg_panel *p, double x);
double svg_py(const svg_panel *p, double y);

/* Frame, grid, tick labels, axis labels and a title (any label may be NULL). */
void svg_axes(svg_doc *d, const svg_panel *p, const char *title, const char *xlabel,
              const char *ylabel);
/* Frame and title only (for map projections). */
void svg_frame(svg_doc *d, const svg_panel *p, const char *title);

/* Polyline through (x[i], y[i]), clipped to the panel; points closer than
 * ~0.8 px to the last one drawn are dropped. dash: SVG dash array or NULL. */
void svg_line(svg_doc *d, const svg_panel *p, const double *x, const double *y, long n,
              const char *color, double width, const char *dash);
/* Band between lo[i] and hi[i] over x[i] (x ascending), filled with colour
 * at the given opacity: for signals that oscillate faster than a pixel. The
 * points are binned into ~1 px columns (min of lo, max of hi per column). */
void svg_band(svg_doc *d, const svg_panel *p, const double *x, const double *lo, const double *hi,
              long n, const char *color, double opacity);
/* Dots of radius r [px] at the points inside the panel. */
void svg_dots(svg_doc *d, const svg_panel *p, const double *x, const double *y, long n,
              const char *color, double r);
/* Circle of data radius rad about (cx, cy); uses the x scale (equal-aspect panels). */
void svg_circle(svg_doc *d, const svg_panel *p, double cx, double cy, double rad,
                const char *color, double width, const char *dash);
/* Text at a pixel position; anchor "start", "middle" or "end". */
void svg_text(svg_doc *d, double x, double y, double size, const char *anchor,
              const char *color, const char *text);
/* Legend box at the panel's top-left (corner 0) or top-right (corner 1):
 * n entries, a short line in each colour (dash may be NULL; dot != 0 draws a dot). */
void svg_legend(svg_doc *d, const svg_panel *p, int corner, int n, const char *const *labels,
                const char *const *colors, const char *const *dashes, const int *dot);

#endif
