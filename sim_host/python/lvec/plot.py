"""Plots of lvec tracks with matplotlib (imported on first use).

    import lvec, lvec.plot
    ax = lvec.plot.track(l)                  # the L track on a sphere map
    lvec.plot.error(t, l_full, l_avg)        # the angle between two tracks over time

Sphere map: Mollweide projection of the direction of L in OXYZ, longitude the
azimuth from Z (perihelion) towards X, atan2(lx, lz) (sigma of the CSV), and
latitude the elevation above the orbit plane, asin(ly) (90 deg - rho). A track
that crosses longitude +-180 deg is drawn in pieces.
"""
import numpy as np


def _pyplot():
    import matplotlib.pyplot as plt
    return plt


def lonlat(l):
    """(longitude, latitude) [rad] of unit vectors l (..., 3) in OXYZ."""
    l = np.asarray(l, dtype=float)
    return np.arctan2(l[..., 0], l[..., 2]), np.arcsin(np.clip(l[..., 1], -1.0, 1.0))


def track(l, ax=None, label=None, **kw):
    """Draw the track of l (n, 3) on a Mollweide map; returns the axes (a new
    figure's unless ax, which must have projection="mollweide", is given).
    Keyword arguments go to Axes.plot; the first point is marked."""
    if ax is None:
        ax = _pyplot().figure(figsize=(8, 4.5)).add_subplot(projection="mollweide")
        ax.grid(True)
        ax.set_title("L in OXYZ: azimuth from Z towards X, elevation above the orbit plane", fontsize=9, pad=14)
        ax.figure.tight_layout()
    lon, lat = lonlat(l)
    cut = np.flatnonzero(np.abs(np.diff(lon)) > np.pi) + 1  # the seam at +-180 deg
    line = None
    for k, (a, b) in enumerate(zip(np.r_[0, cut], np.r_[cut, lon.size])):
        (seg,) = ax.plot(lon[a:b], lat[a:b], label=label if k == 0 else None,
                         color=None if line is None else line.get_color(), **kw)
        line = line or seg
    if lon.size:
        ax.plot(lon[:1], lat[:1], "o", color=line.get_color(), ms=4)
    if label is not None:
        ax.legend(loc="lower right", fontsize=8)
    return ax


def error(t, l_ref, l, ax=None, label=None, days=True, **kw):
    """Draw the angle between two tracks (rows of unit vectors) against t [s]
    (in days if days), log scale; returns the axes."""
    import lvec

    a = lvec.angle(l_ref, l)
    if ax is None:
        ax = _pyplot().figure(figsize=(8, 3.5)).add_subplot()
        ax.set_xlabel("t [d]" if days else "t [s]")
        ax.set_ylabel("angle [rad]")
        ax.grid(True, which="both", alpha=0.3)
        ax.figure.tight_layout()
    x = np.asarray(t, dtype=float) / (86400.0 if days else 1.0)
    ax.semilogy(x, np.maximum(a, 1e-17), label=label, **kw)
    if label is not None:
        ax.legend(fontsize=8)
    return ax
