"""Errors: the parser's message as lvec-sim prints it, the module's status by
name, nothing returned from a refused call."""
import numpy as np
import pytest

import lvec
from conftest import DEMO


def _text(**sub):
    lines = []
    for line in open(DEMO):
        k = line.split("=")[0].strip()
        lines.append("%s = %s\n" % (k, sub.pop(k)) if k in sub and sub[k] is not None else
                     ("" if k in sub else line))
    return "".join(lines) + "".join("%s = %s\n" % kv for kv in sub.items())


@pytest.mark.parametrize("sub", [dict(mu=None), dict(e="1.0"), dict(inertia="1 1 3"), dict(colour="3"),
                                 dict(a0="2.3e-5x"), dict(omega="0 0 0"), dict(a1="5000")])
def test_bad_scenarios_raise_the_clis_message(sim, tmp_path, sub):
    path = tmp_path / "bad.scn"
    path.write_text(_text(**sub))
    rc, cols, err = sim(str(path))
    assert rc == 2 and cols is None
    with pytest.raises(lvec.ScenarioError) as e:
        lvec.Scenario.load(str(path))
    assert "lvec-sim: " + str(e.value) == err.strip()
    assert e.value.key in err


def test_missing_file():
    with pytest.raises(lvec.ScenarioError, match="cannot open"):
        lvec.Scenario.load("/nonexistent/x.scn")


def test_module_statuses_by_name():
    cfg = lvec.Config("double", inertia_B=[1, 1, 3], a0=1e-5, r0=1e11, mu=1.3e20, p=1.5e11, e=0.01)
    with pytest.raises(lvec.LvecError) as e:
        lvec.State.init_omega(cfg, [0.1, 0, 0.2], [1, 0, 0, 0], 0)
    assert e.value.name == "LVEC_E_TRIANGLE" and "lvec_f64_init_omega" in str(e.value)
    assert "triangle inequality" in str(e.value)
    with pytest.raises(lvec.LvecError, match="LVEC_E_QUAT"):
        lvec.State.init_omega(lvec.Config("float", **{k: v for k, v in cfg.as_dict().items() if k != "inertia_B"},
                                          inertia_B=[3, 2, 1]), [0.1, 0, 0.2], [2, 0, 0, 0], 0)
    st = lvec.Scenario.load(DEMO, "float").init()
    far = np.array([0, 2 * 10**6 * 31557600000], dtype=np.int64)
    with pytest.raises(lvec.LvecError) as e:
        st.predict(far)
    assert e.value.name == "LVEC_E_TIME" and e.value.call == "lvec_f32_predict_batch"
    with pytest.raises(lvec.LvecError, match=r"LVEC_E_TIME.*t_ms\[1\]"):
        st.predict_full(far)
    with pytest.raises(lvec.LvecError, match="LVEC_E_STATE"):
        lvec.State("double").predict(0)  # never initialised
    bad = bytearray(lvec.Scenario.load(DEMO).init().checkpoint())
    bad[20] ^= 1
    with pytest.raises(lvec.LvecError, match="LVEC_E_CORRUPT"):
        lvec.State.restore(bytes(bad), "double")


def test_scenario_init_names_status_and_key(tmp_path):
    sc = lvec.Scenario.load(DEMO).replace(a0=1.0)  # kappa0 beyond the module's range
    with pytest.raises(lvec.LvecError) as e:
        sc.init()
    assert e.value.name == "LVEC_E_RANGE" and e.value.detail.startswith("a0:")
    with pytest.raises(lvec.LvecError, match="LVEC_E_RANGE"):
        lvec.averaged(sc)


def test_full_model_step_limit():
    with pytest.raises(lvec.ScenarioError, match="--window DAYS"):
        lvec.full(lvec.Scenario.load(DEMO))
    with pytest.raises(ValueError):
        lvec.full(lvec.Scenario.load(DEMO), window_days=0)


def test_precision_names():
    assert lvec.precision_of("float") == "f32" and lvec.precision_of("f64") == "f64"
    with pytest.raises(ValueError):
        lvec.precision_of("half")
