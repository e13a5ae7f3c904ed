"""The plotting helpers draw (Agg backend, no display)."""
import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402

import lvec  # noqa: E402
import lvec.plot  # noqa: E402
from conftest import SHORT  # noqa: E402


def test_track_and_error(tmp_path):
    sc = lvec.Scenario.load(SHORT)
    avg, full = lvec.averaged(sc), lvec.full(sc)
    ax = lvec.plot.track(avg["l"], label="averaged")
    lvec.plot.track(full["l"], ax=ax, label="full")
    ax.figure.savefig(tmp_path / "track.png")
    ax = lvec.plot.error(sc.t, full["l"], avg["l"], label="averaged vs full")
    ax.figure.savefig(tmp_path / "err.png")
    assert (tmp_path / "track.png").stat().st_size > 1000 and (tmp_path / "err.png").stat().st_size > 1000


def test_lonlat_and_seam():
    lon, lat = lvec.plot.lonlat(np.array([[0, 0, 1], [1, 0, 0], [0, 1, 0], [0, 0, -1]], dtype=float))
    assert np.allclose(lon[:2], [0, np.pi / 2]) and np.allclose(lat, [0, 0, np.pi / 2, 0])
    # a track across longitude 180 deg is drawn in two pieces
    a = np.linspace(2.5, 3.8, 50)
    ax = lvec.plot.track(np.column_stack([np.sin(a), 0.1 * np.ones_like(a), np.cos(a)]))
    assert len(ax.lines) == 3  # two pieces and the start marker
