"""Shared fixtures: the repository, lvec-sim (LVEC_SIM, default
build/host/lvec-sim) and its CSV as numpy columns."""
import csv
import os
import subprocess

import numpy as np
import pytest

ROOT = os.path.normpath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))
DEMO = os.path.join(ROOT, "sim_host", "scenarios", "demo.scn")
SHORT = os.path.join(ROOT, "test", "cli", "short.scn")


@pytest.fixture(scope="session")
def sim():
    path = os.environ.get("LVEC_SIM", os.path.join(ROOT, "build", "host", "lvec-sim"))
    if not os.access(path, os.X_OK):
        pytest.fail("lvec-sim not found at %s (make build/host/lvec-sim, or set LVEC_SIM)" % path)

    def run(*args):
        """(exit code, CSV columns or None, stderr) of lvec-sim ARGS."""
        p = subprocess.run([path, *args], capture_output=True, text=True)
        cols = None
        if p.returncode == 0 and p.stdout:
            rows = list(csv.reader(p.stdout.splitlines()))
            cols = {h: np.array([float(r[i]) for r in rows[1:]]) for i, h in enumerate(rows[0])}
        return p.returncode, cols, p.stderr
    return run
