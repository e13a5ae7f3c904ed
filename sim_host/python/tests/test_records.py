"""The records built from the library's field tables, and the loud failure
when a translation disagrees with the library."""
import ctypes

import numpy as np
import pytest

import lvec
from lvec import _lib


def test_every_record_matches_the_library():
    names = {"cfg", "out", "angles", "sun_chk", "diagnostics", "state"}
    assert set(lvec.records) == {p + "_" + n for p in ("f32", "f64") for n in names}
    for rec in lvec.records.values():
        _lib.check_layout(rec)  # the import did it; again, explicitly
        assert ctypes.sizeof(rec.ctype) == rec.size == rec.dtype.itemsize
    # the tables' own facts: l_O has 3 reals of the precision, the states their public sizes
    assert lvec.records["f32_out"].dtype["l_O"] == np.dtype(("<f4", (3,)))
    assert lvec.records["f64_out"].dtype["l_O"] == np.dtype(("<f8", (3,)))
    assert lvec.records["f32_state"].size % 8 == 0 and lvec.records["f64_state"].align == 8
    cfg = {f.name: f for f in lvec.records["f64_cfg"].fields}
    assert cfg["inertia_B"].count == 3 and cfg["inertia_B"].unit == "kg m^2"
    assert cfg["t_peri"].type == "int64_t" and cfg["period_ns"].type == "uint64_t"


def test_a_wrong_layout_fails_loudly():
    good = lvec.records["f64_out"]
    fields = [_lib.Field(f.name, f.type, f.offset, f.elem_size, f.count, f.unit, f.doc) for f in good.fields]
    fields[1].offset += 8  # nu somewhere else than the library says
    with pytest.raises(lvec.LayoutError, match="nu at offset"):
        _lib.Record("f64_out", good.size, good.align, fields)
    with pytest.raises(lvec.LayoutError, match="sizeof"):
        _lib.Record("f64_out", good.size + 8, good.align, list(good.fields))
    odd = [_lib.Field("x", "long double", 0, 16, 1, "-", "")]
    with pytest.raises(lvec.LayoutError, match="unknown"):
        _lib.Record("odd", 16, 16, odd)


def test_config_defaults_are_the_modules():
    for p in ("float", "double"):
        c = lvec.Config(p)
        assert c.sep_tol == pytest.approx(1e-3) and c.quat_unit_tol == pytest.approx(1e-3)
        assert c.a0 == 0.0 and list(c.inertia_B) == [0.0, 0.0, 0.0]
    c = lvec.Config("double", inertia_B=[3, 2, 1], a0=1e-6)
    assert list(c.inertia_B) == [3.0, 2.0, 1.0] and c.a0 == 1e-6
    with pytest.raises(AttributeError, match="no field"):
        c.inertia = 3
    with pytest.raises(ValueError, match="takes 3 values"):
        c.inertia_B = [1, 2]


def test_status_names_are_the_modules():
    assert lvec.status_name(0) == "LVEC_OK"
    assert lvec.status_name(_lib.status_count) == "LVEC_E_UNKNOWN"
    names = [lvec.status_name(s) for s in range(_lib.status_count)]
    assert "LVEC_E_TIME" in names and "LVEC_E_CORRUPT" in names and len(set(names)) == len(names)
