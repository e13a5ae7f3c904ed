/*
 * track_plot.h - the figure of the track of l = L/|L|, averaged against full
 * (host side, SVG through svg.h). Two maps, both Lambert azimuthal
 * equal-area projections seen from outside the unit sphere:
 *   left:  the frame that turns with the Sun line (tau, n, e_r), centred on
 *          the cone axis OP; there the averaged l runs on a fixed circle (the
 *          cone, drawn dashed) and the full l wiggles about it;
 *   right: OXYZ, centred on the orbit normal Y (up: Z); the cone axis turns
 *          with the Sun line and its path is drawn dashed.
 */
#ifndef LVEC_TRACK_PLOT_H
#define LVEC_TRACK_PLOT_H

typedef struct {
    long n;               /* number of samples */
    const double *nu;     /* [rad] true anomaly of each sample */
    const double *l_avg;  /* [-] 3n: unit l in OXYZ, averaged model */
    const double *l_full; /* [-] 3n: unit l in OXYZ, full model, or NULL */
    double axis_T[3];     /* [-] cone axis in (tau, n, e_r); all zero: fitted to l_avg */
    const char *title;    /* figure title */
    const char *note;     /* extra caption line, or NULL */
} track_plot_t;

/* Write the figure to path. Returns 0, or -1 if the file cannot be written
 * or n < 1. */
int track_plot_svg(const char *path, const track_plot_t *tp);

/* l in the turning frame at anomaly nu: c = (l.tau, l.n, l.e_r). */
void track_turning(const double l_O[3], double nu, double c[3]);

/* Unit normal of the plane that best fits n points c (3n), i.e. the axis of
 * the circle they lie on, oriented towards their mean; (0, 1, 0) if the
 * points do not span a plane. */
void track_fit_axis(const double *c, long n, double axis[3]);

#endif
