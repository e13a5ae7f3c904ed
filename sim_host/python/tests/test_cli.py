"""The package against lvec-sim's CSV: the same scenario gives the same
numbers, bit for bit (the CSV prints %.17g, which reads back exactly)."""
import numpy as np
import pytest

import lvec
from conftest import DEMO, SHORT

AVG_COLS = ["t", "nu", "lx", "ly", "lz", "rho", "sigma", "chi", "eps_L", "R", "rev", "validity", "err_bound"]


@pytest.mark.parametrize("precision", ["double", "float"])
def test_averaged_and_batch_equal_the_cli(sim, precision):
    rc, cli, err = sim("--precision", precision, DEMO)
    assert rc == 0, err
    sc = lvec.Scenario.load(DEMO, precision)
    assert sc.rows == cli["t"].size and np.array_equal(sc.t, cli["t"])
    avg = lvec.averaged(sc)
    for c in AVG_COLS:
        assert np.array_equal(avg[c], cli[c]), c
    # the batch call over the grid: the CLI's l, bit for bit, in the module's precision
    l = sc.init().predict(sc.t_ms)
    assert l.dtype == (np.float32 if precision == "float" else np.float64)
    assert np.array_equal(l.astype(np.float64), np.column_stack([cli["lx"], cli["ly"], cli["lz"]]))
    # and every output of predict_angles
    f = sc.init().predict_full(sc.t_ms)
    for c in ("nu", "R", "rho", "sigma", "chi", "eps_L", "err_bound"):
        assert np.array_equal(f[c].astype(np.float64), cli[c]), c
    assert np.array_equal(f["rev"], cli["rev"].astype(np.int32))


def test_predict_shapes_and_scalar():
    st = lvec.Scenario.load(DEMO).init()
    t = np.arange(12, dtype=np.int64).reshape(3, 4) * 86400000
    l = st.predict(t)
    assert l.shape == (3, 4, 3) and np.allclose(np.linalg.norm(l, axis=-1), 1.0)
    assert np.array_equal(st.predict(t[1, 2]), l[1, 2])
    assert st.predict(np.array([], dtype=np.int64)).shape == (0, 3)


def test_full_and_avgode_equal_the_cli(sim):
    sc = lvec.Scenario.load(SHORT)
    for model, run in (("full", lambda: lvec.full(sc)), ("avgode", lambda: lvec.avgode(sc))):
        rc, cli, err = sim("--model", model, SHORT)
        assert rc == 0, err
        got = run()
        for c in ("t", "nu", "lx", "ly", "lz"):
            assert np.array_equal(got[c], cli[c]), (model, c)
    # --window: the first day only, the same rows
    rc, cli, err = sim("--model", "full", "--window", "1", SHORT)
    got = lvec.full(sc, window_days=1)
    assert rc == 0 and got["t"].size == cli["t"].size == 9
    assert np.array_equal(got["l"], np.column_stack([cli["lx"], cli["ly"], cli["lz"]]))


def test_compare_angle_and_eps_equal_the_cli(sim):
    rc, cli, err = sim("--model", "compare", SHORT)
    assert rc == 0, err
    sc = lvec.Scenario.load(SHORT)
    a = lvec.angle(lvec.averaged(sc)["l"], lvec.full(sc)["l"])
    assert np.allclose(a, cli["angle"], rtol=1e-6, atol=1e-18)  # the CLI prints %.6e
    eps = np.array([sc.eps(t) for t in sc.t])
    assert np.allclose(eps[:, 0], cli["eps_torque"], rtol=1e-6) and np.allclose(eps[:, 1], cli["eps_orbit"], rtol=1e-6)


def test_scenario_values_and_rebuild():
    sc = lvec.Scenario.load(DEMO)
    assert sc["a0"] == 2.3e-5 and sc["omega"].shape == (3,) and "inertia_tensor" in sc.keys()
    again = lvec.Scenario.from_dict(sc.to_dict())
    assert np.array_equal(again.t_ms, sc.t_ms)
    assert np.array_equal(again.init().predict(sc.t_ms), sc.init().predict(sc.t_ms))
    b = sc.replace(a0=4.6e-5, t_end=86400.0 * 10)
    assert b["a0"] == 4.6e-5 and b.rows == 6 and sc["a0"] == 2.3e-5
    cfg, w, q, t0 = sc.config("float")
    assert cfg.precision == "f32" and w.dtype == np.float32 and t0 == 0
    assert cfg.period_ns > 0 and list(cfg.inertia_B) == list(sc["inertia"].astype(np.float32))


def test_state_calls():
    sc = lvec.Scenario.load(DEMO)
    st = sc.init()
    d = st.diag()
    assert d["regime"] == 1 and abs(d["kappa0"] - 0.1198487) < 1e-6 and d["l0_O"].shape == (3,)
    ck = st.checkpoint()
    back = lvec.State.restore(ck, "double")
    assert np.array_equal(back.predict(sc.t_ms), st.predict(sc.t_ms))
    st.reanchor_epoch(int(sc.t_ms[100]))
    assert lvec.angle(st.predict(sc.t_ms[-1]), back.predict(sc.t_ms[-1])) < 1e-12
    cfg, w, q, t0 = sc.config()
    st2 = lvec.State.init_omega(cfg, w, q, t0)
    assert np.array_equal(st2.predict(sc.t_ms), back.predict(sc.t_ms))
