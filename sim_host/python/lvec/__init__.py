"""lvec for the ground: the flight module (both precisions) and the host
references of lvec-sim, from Python, over the ground library
build/host/liblvec_ground.so (ctypes; numpy arrays in and out).

    import lvec
    sc = lvec.Scenario.load("sim_host/scenarios/demo.scn")
    st = sc.init("double")                 # the flight module's state, as lvec-sim makes it
    l = st.predict(sc.t_ms)                # (n, 3) unit L in OXYZ, lvec_f64_predict_batch
    full = lvec.full(sc, window_days=30)   # the unaveraged reference (DOP853)

Precisions are "float"/"f32" and "double"/"f64". Times of the flight module
are integer mission milliseconds (int64); scenario times are seconds.
Errors: LvecError (a status of the module, named by lvec_status_name),
ScenarioError (the parser's "KEY: reason"), ModelError (an integration
failed). Plotting: lvec.plot (matplotlib).
"""
import ctypes
import os
import tempfile

import numpy as np

from . import _lib
from ._lib import LayoutError, LvecError, ModelError, ScenarioError, records, status_doc, status_name

__all__ = ["Config", "State", "Scenario", "averaged", "full", "avgode", "angle", "LvecError", "ScenarioError",
           "ModelError", "LayoutError", "status_name", "status_doc", "records", "precision_of"]

_ERRLEN = 512


def precision_of(p):
    """"f32" or "f64" for "float"/"f32"/"single" or "double"/"f64"."""
    q = {"float": "f32", "f32": "f32", "single": "f32", "double": "f64", "f64": "f64"}.get(str(p))
    if q is None:
        raise ValueError("lvec: precision must be 'float' or 'double' (or 'f32', 'f64'), not %r" % (p,))
    return q


def _check(rc, call, detail=None):
    if rc != 0:
        raise LvecError(rc, call, detail)


def _ptr(a, ctype):
    return a.ctypes.data_as(ctypes.POINTER(ctype))


def _struct_dict(rec, s):
    """A record instance as a dict: numpy arrays for vectors."""
    return {f.name: (np.array(getattr(s, f.name)[:]) if f.count > 1 else getattr(s, f.name)) for f in rec.fields}


# ---- configuration and state ----------------------------------------------------

class Config:
    """lvec_f32_cfg / lvec_f64_cfg: the fields of fsw/lvec_fields.h as
    attributes, set to the defaults of lvec_*_cfg_defaults, then to the
    keyword arguments. Vectors read as numpy arrays and take any sequence."""

    def __init__(self, precision="double", **fields):
        p = precision_of(precision)
        object.__setattr__(self, "precision", p)
        object.__setattr__(self, "record", records[p + "_cfg"])
        object.__setattr__(self, "c", self.record.ctype())
        _check(_lib.flight[p]["cfg_defaults"](ctypes.byref(self.c)), "lvec_%s_cfg_defaults" % p)
        for k, v in fields.items():
            setattr(self, k, v)

    def _field(self, name):
        for f in self.record.fields:
            if f.name == name:
                return f
        raise AttributeError("lvec: %s has no field %r (fields: %s)" % (
            self.record.name, name, ", ".join(f.name for f in self.record.fields)))

    def __getattr__(self, name):
        f = self._field(name)
        v = getattr(self.c, name)
        return np.array(v[:]) if f.count > 1 else v

    def __setattr__(self, name, value):
        f = self._field(name)
        if f.count > 1:
            v = np.asarray(value, dtype=float).ravel()
            if v.size != f.count:
                raise ValueError("lvec: %s.%s takes %d values, not %d" % (self.record.name, name, f.count, v.size))
            arr = getattr(self.c, name)
            for i in range(f.count):
                arr[i] = v[i]
        else:
            setattr(self.c, name, value)

    def as_dict(self):
        return _struct_dict(self.record, self.c)

    def __repr__(self):
        return "lvec.Config(%r, %s)" % (self.precision, ", ".join("%s=%r" % kv for kv in self.as_dict().items()))


class State:
    """A state of the flight module (lvec_f32_state / lvec_f64_state: opaque
    caller-owned storage). Make one with State.init_omega, State.init_lt,
    State.restore or Scenario.init. Every call raises LvecError on a status
    other than LVEC_OK (and then, as the module guarantees, leaves the state
    as it was)."""

    def __init__(self, precision="double"):
        self.precision = precision_of(precision)
        self._f = _lib.flight[self.precision]
        self.c = records[self.precision + "_state"].ctype()  # zeroed: LVEC_E_STATE until initialised
        self._real = np.float32 if self.precision == "f32" else np.float64

    def _vec(self, v, n):
        a = np.ascontiguousarray(v, dtype=self._real).ravel()
        if a.size != n:
            raise ValueError("lvec: expected %d values, got %d" % (n, a.size))
        return a

    def _name(self, call):
        return "lvec_%s_%s" % (self.precision, call)

    @classmethod
    def init_omega(cls, cfg, omega_B, q_BO, t0_ms):
        """lvec_*_init_omega: from the body rate [rad/s] and q_BO (scalar first) at t0 [ms]."""
        s = cls(cfg.precision)
        w, q = s._vec(omega_B, 3), s._vec(q_BO, 4)
        _check(s._f["init_omega"](ctypes.byref(s.c), ctypes.byref(cfg.c), _ptr(w, s._f["real"]),
                                  _ptr(q, s._f["real"]), int(t0_ms)), s._name("init_omega"))
        return s

    @classmethod
    def init_lt(cls, cfg, L_O, T, cos_lz, t0_ms):
        """lvec_*_init_lt: from L in OXYZ [kg m^2/s], the kinetic energy T [J] and l.k at t0 [ms]."""
        s = cls(cfg.precision)
        L = s._vec(L_O, 3)
        _check(s._f["init_lt"](ctypes.byref(s.c), ctypes.byref(cfg.c), _ptr(L, s._f["real"]), T, cos_lz,
                               int(t0_ms)), s._name("init_lt"))
        return s

    @classmethod
    def restore(cls, buf, precision="double"):
        """lvec_*_restore from checkpoint bytes."""
        s = cls(precision)
        b = (ctypes.c_uint8 * len(buf)).from_buffer_copy(bytes(buf))
        _check(s._f["restore"](ctypes.byref(s.c), b, len(buf)), s._name("restore"))
        return s

    def predict(self, t_ms):
        """Unit L in OXYZ at mission times t_ms [ms] (int64; a scalar or any
        shape): an array of shape t_ms.shape + (3,), in the state's precision,
        from lvec_*_predict_batch (bit for bit lvec_*_predict at each time)."""
        t = np.asarray(t_ms, dtype=np.int64)
        flat = np.ascontiguousarray(t.ravel())
        out = np.empty((flat.size, 3), dtype=self._real)
        _check(self._f["predict_batch"](ctypes.byref(self.c), _ptr(flat, ctypes.c_int64), flat.size,
                                        _ptr(out, self._f["real"])), self._name("predict_batch"))
        return out.reshape(t.shape + (3,))

    def predict_full(self, t_ms):
        """Every output of lvec_*_predict_angles at t_ms [ms] (1-D): a dict of
        arrays, the fields of the out record (l_O (n, 3), nu, nu_frac, R, rev)
        and of the angles record (rho, sigma, chi, eps_L)."""
        t = np.ascontiguousarray(t_ms, dtype=np.int64).ravel()
        ro, ra = records[self.precision + "_out"], records[self.precision + "_angles"]
        out, ang = np.zeros(t.size, dtype=ro.dtype), np.zeros(t.size, dtype=ra.dtype)
        bad = ctypes.c_size_t(0)
        rc = self._f["predict_rows"](ctypes.byref(self.c), _ptr(t, ctypes.c_int64), t.size,
                                     out.ctypes.data_as(ctypes.POINTER(ro.ctype)),
                                     ang.ctypes.data_as(ctypes.POINTER(ra.ctype)), ctypes.byref(bad))
        _check(rc, self._name("predict_angles"), None if rc == 0 else "at t_ms[%d] = %d" % (bad.value, t[bad.value]))
        d = {n: out[n] for n in ro.dtype.names}
        d.update({n: ang[n] for n in ra.dtype.names})
        return d

    def diag(self):
        """lvec_*_diag: the telemetry as a dict."""
        rec = records[self.precision + "_diagnostics"]
        d = rec.ctype()
        _check(self._f["diag"](ctypes.byref(self.c), ctypes.byref(d)), self._name("diag"))
        return _struct_dict(rec, d)

    def reanchor_epoch(self, t_ms):
        """lvec_*_reanchor_epoch (in place)."""
        _check(self._f["reanchor_epoch"](ctypes.byref(self.c), int(t_ms)), self._name("reanchor_epoch"))

    def reanchor_l(self, L_O, t_ms):
        """lvec_*_reanchor_l (in place)."""
        L = self._vec(L_O, 3)
        _check(self._f["reanchor_l"](ctypes.byref(self.c), _ptr(L, self._f["real"]), int(t_ms)),
               self._name("reanchor_l"))

    def checkpoint(self):
        """lvec_*_checkpoint: the checkpoint's bytes."""
        buf = (ctypes.c_uint8 * 1024)()
        used = ctypes.c_size_t(0)
        _check(self._f["checkpoint"](ctypes.byref(self.c), buf, len(buf), ctypes.byref(used)),
               self._name("checkpoint"))
        return bytes(buf[:used.value])


# ---- scenarios ----------------------------------------------------------------------

class Scenario:
    """A scenario of lvec-sim, parsed and checked by its own C parser
    (sim_host/scenario.c) for a precision: the same files, the same errors
    (ScenarioError with the parser's "KEY: reason"). Values by key: sc["a0"],
    sc["omega"] (numpy arrays for vectors); sc.t [s] and sc.t_ms [ms] are the
    output grid as lvec-sim computes it."""

    def __init__(self, path, precision="double"):
        self.precision = precision_of(precision)
        self.path = path
        self.c = (ctypes.c_double * (_lib.scenario_size // 8 + 1))()
        err = ctypes.create_string_buffer(_ERRLEN)
        rc = _lib.scenario_load_prec(os.fsencode(path), 1 if self.precision == "f32" else 0, self.c, err, _ERRLEN)
        if rc != 0:
            raise ScenarioError(err.value.decode())
        n = _lib.scenario_rows(self.c)
        self.t = np.empty(n)
        self.t_ms = np.empty(n, dtype=np.int64)
        _lib.grid(self.c, _ptr(self.t, ctypes.c_double), _ptr(self.t_ms, ctypes.c_int64), n)

    @classmethod
    def load(cls, path, precision="double"):
        """The scenario file at path (the same as Scenario(path, precision))."""
        return cls(path, precision)

    @classmethod
    def from_text(cls, text, precision="double"):
        """A scenario from the text of a file."""
        fd, path = tempfile.mkstemp(suffix=".scn", text=True)
        try:
            with os.fdopen(fd, "w") as f:
                f.write(text)
            sc = cls(path, precision)
        finally:
            os.unlink(path)
        sc.path = None
        return sc

    @classmethod
    def from_dict(cls, d, precision="double"):
        """A scenario from {key: value or sequence} (the keys of the file format)."""
        lines = ["%s = %s" % (k, " ".join(repr(float(x)) for x in np.atleast_1d(v))) for k, v in d.items()]
        return cls.from_text("\n".join(lines) + "\n", precision)

    @staticmethod
    def keys():
        """The keys of the file format, in the parser's order."""
        return [k for k, _, _ in _keys()]

    def __getitem__(self, key):
        for k, n, off in _keys():
            if k == key:
                v = np.frombuffer(self.c, dtype=np.float64, count=n, offset=off).copy()
                return v if n > 1 else float(v[0])
        raise KeyError("lvec: no scenario key %r (keys: %s)" % (key, ", ".join(self.keys())))

    def to_dict(self):
        """The values by key, valid input for from_dict: `inertia` for a
        diagonal tensor, `inertia_tensor` otherwise (the file takes one)."""
        d = {k: self[k] for k in self.keys()}
        if np.any(d["inertia_tensor"][3:] != 0.0):
            del d["inertia"]
        else:
            del d["inertia_tensor"]
        return d

    def replace(self, **kv):
        """A new scenario with some values changed (parsed and checked again)."""
        d = self.to_dict()
        if "inertia_tensor" in kv:
            d.pop("inertia", None)
        if "inertia" in kv:
            d.pop("inertia_tensor", None)
        d.update(kv)
        return Scenario.from_dict(d, self.precision)

    @property
    def rows(self):
        return self.t.size

    def config(self, precision=None):
        """The flight module's inputs, as lvec-sim passes them (avg_cfg_*):
        (Config, omega_B, q_BO, t0_ms)."""
        p = precision_of(precision or self.precision)
        cfg = Config(p)
        real = np.float32 if p == "f32" else np.float64
        w, q = np.zeros(3, dtype=real), np.zeros(4, dtype=real)
        f = _lib.flight[p]
        f["avg_cfg"](self.c, ctypes.byref(cfg.c), _ptr(w, f["real"]), _ptr(q, f["real"]))
        return cfg, w, q, int(_lib.avg_time_ms(self["t_start"]))

    def init(self, precision=None):
        """The flight module's state at t_start (lvec_*_init_omega), as lvec-sim
        makes it; LvecError names the status and the scenario key it concerns."""
        cfg, w, q, t0 = self.config(precision)
        try:
            return State.init_omega(cfg, w, q, t0)
        except LvecError as e:
            raise LvecError(e.status, e.call, _lib.avg_status_key(e.status).decode()) from None

    def eps(self, t=None):
        """The epsilon estimates (eps_torque, eps_orbit) at t [s] (default t_start)."""
        t = self["t_start"] if t is None else t
        return _lib.eps_torque(self.c, t), _lib.eps_orbit(self.c, t)


def _keys():
    out, i = [], 0
    k, n, off = ctypes.c_char_p(), ctypes.c_int(), ctypes.c_size_t()
    while _lib.scenario_key_at(i, ctypes.byref(k), ctypes.byref(n), ctypes.byref(off)):
        out.append((k.value.decode(), n.value, off.value))
        i += 1
    return out


# ---- the models of lvec-sim ------------------------------------------------------

def _columns(rows, header):
    d = {h: rows[:, i] for i, h in enumerate(header)}
    d["l"] = rows[:, 2:5]
    return d


def averaged(sc, precision=None):
    """lvec-sim --model averaged: the flight module over the scenario's grid.
    A dict of the CSV's columns (t, nu, lx, ly, lz, rho, sigma, chi, eps_L, R,
    rev; doubles), l (n, 3), and info (F, G, kappa0, k2, sep, t_nut, regime,
    flags)."""
    p = precision_of(precision or sc.precision)
    st = sc.init(p)
    st.predict(np.array([sc.t_ms[-1], _lib.avg_time_ms(sc["t_end"])]))  # both ends, as lvec-sim checks
    rows = np.empty((sc.rows, len(_lib.avg_header)))
    info = np.zeros(8)
    err = ctypes.create_string_buffer(_ERRLEN)
    rc = _lib.averaged(sc.c, 1 if p == "f64" else 0, sc.rows, _ptr(rows, ctypes.c_double),
                       _ptr(info, ctypes.c_double), err, _ERRLEN)
    if rc != 0:
        raise ScenarioError(err.value.decode())
    d = _columns(rows, _lib.avg_header)
    d["info"] = dict(zip(("F", "G", "kappa0", "k2", "sep", "t_nut", "regime", "flags"), info.tolist()))
    return d


def _run(what, sc, n, call):
    rows = np.empty((max(n, 1), len(_lib.l_header)))
    got = ctypes.c_long(0)
    err = ctypes.create_string_buffer(_ERRLEN)
    rc = call(rows, ctypes.byref(got), err)
    if rc == 2:
        raise ScenarioError(err.value.decode())
    if rc != 0:
        raise ModelError("lvec: %s: %s" % (what, err.value.decode()))
    return _columns(rows[:got.value], _lib.l_header)


def full(sc, rtol=1e-12, window_days=None):
    """lvec-sim --model full [--rtol R] [--window DAYS]: the unaveraged
    rigid-body and orbit equations (DOP853). A dict t [s], nu [rad], lx, ly,
    lz and l (n, 3). The step limit of docs/cli.md applies (ScenarioError
    naming the largest window that fits)."""
    w = 0.0 if window_days is None else float(window_days)
    if window_days is not None and not w > 0.0:
        raise ValueError("lvec: window_days must be > 0")
    err = ctypes.create_string_buffer(_ERRLEN)
    n = _lib.full_rows(sc.c, w, err, _ERRLEN)
    if n < 0:
        raise ScenarioError(err.value.decode())
    return _run("full model", sc, n, lambda rows, got, e: _lib.full(sc.c, rtol, w, n, _ptr(rows, ctypes.c_double),
                                                                   got, e, _ERRLEN))


def avgode(sc, rtol=1e-12):
    """lvec-sim --model avgode: the averaged equations integrated numerically
    (F, G by quadrature; no code shared with fsw/). A dict as full(), and
    F, G, kappa0, kappa1. lvec-sim passes max(--rtol, 1e-13)."""
    kap = np.zeros(4)
    d = _run("avgode", sc, sc.rows, lambda rows, got, e: _lib.avgode(sc.c, rtol, sc.rows, _ptr(rows, ctypes.c_double),
                                                                     got, _ptr(kap, ctypes.c_double), e, _ERRLEN))
    d.update(zip(("F", "G", "kappa0", "kappa1"), kap.tolist()))
    return d


def angle(a, b):
    """The angle [rad] between the rows of two arrays of unit vectors (..., 3)."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    return np.arctan2(np.linalg.norm(np.cross(a, b), axis=-1), np.sum(a * b, axis=-1))
