"""The ground library (liblvec_ground.so) through ctypes: loading, the public
records built from the library's own field tables, and the exceptions.

Nothing of the C side is copied here. The library describes every public
record (lvec_f32_cfg, lvec_f64_out, ..., the opaque states) field by field from
the tables of fsw/lvec_fields.h (sim_host/ground.h); the ctypes structures and
numpy dtypes are built from that description at import, and checked against
the sizeof, alignment and offsetof the library was compiled with: any
difference stops the import with LayoutError.
"""
import ctypes
import os

import numpy as np

ABI = 1  # LVEC_GROUND_ABI of sim_host/ground.h

_LIB_NAME = "liblvec_ground.so"


class LayoutError(ImportError):
    """The library's records and their ctypes/numpy translation disagree."""


class LvecError(Exception):
    """A call of the flight module returned a status other than LVEC_OK.

    status: the lvec_status value; name: its constant (lvec_status_name, e.g.
    "LVEC_E_TIME"); call: the C function; detail: more context, or None.
    """

    def __init__(self, status, call, detail=None):
        self.status = int(status)
        self.name = status_name(self.status)
        self.call = call
        self.detail = detail
        msg = "%s: %s (%s)" % (call, self.name, status_doc(self.status))
        super().__init__(msg if detail is None else msg + ": " + detail)


class ScenarioError(ValueError):
    """A scenario refused, with the parser's one line "KEY: reason" (what
    lvec-sim prints after "lvec-sim: "); key is the part before the colon."""

    def __init__(self, message):
        self.key = message.split(":", 1)[0]
        super().__init__(message)


class ModelError(RuntimeError):
    """A reference model (full, avgode) failed to integrate."""


def _find():
    env = os.environ.get("LVEC_GROUND_LIB")
    if env:
        return env
    here = os.path.dirname(os.path.realpath(__file__))
    for p in (os.path.join(here, _LIB_NAME),  # make install puts it beside the package
              os.path.join(here, "..", "..", "..", "build", "host", _LIB_NAME)):  # the source tree, after make
        if os.path.exists(p):
            return os.path.normpath(p)
    raise ImportError("lvec: %s not found: run `make` in the lvec repository (or `make install`), "
                      "or set LVEC_GROUND_LIB to its path" % _LIB_NAME)


PATH = _find()
lib = ctypes.CDLL(PATH)

_c = ctypes
_sz = _c.c_size_t
_P = _c.POINTER
_cp = _c.c_char_p
_vp = _c.c_void_p


def _fn(name, restype, *argtypes):
    f = getattr(lib, name)
    f.restype = restype
    f.argtypes = list(argtypes)
    return f


abi = _fn("lvec_ground_abi", _c.c_int)
if abi() != ABI:
    raise ImportError("lvec: %s has interface version %d, this package wants %d (rebuild with make)"
                      % (PATH, abi(), ABI))

_status_name = _fn("lvec_status_name", _cp, _c.c_int)
_status_doc = _fn("lvec_ground_status_doc", _cp, _c.c_int)
status_count = _fn("lvec_ground_status_count", _c.c_int)()


def status_name(s):
    """The constant of a status: lvec_status_name (fsw/lvec_common.c)."""
    return _status_name(int(s)).decode()


def status_doc(s):
    """What a status means (the table of fsw/lvec_fields.h)."""
    return _status_doc(int(s)).decode()


# ---- the records ---------------------------------------------------------------

_CTYPE = {"float": _c.c_float, "double": _c.c_double, "int64_t": _c.c_int64, "uint64_t": _c.c_uint64,
          "int32_t": _c.c_int32, "uint32_t": _c.c_uint32, "bool": _c.c_bool}
_NPTYPE = {"float": "<f4", "double": "<f8", "int64_t": "<i8", "uint64_t": "<u8", "int32_t": "<i4",
           "uint32_t": "<u4", "bool": "?"}


class Field:
    __slots__ = ("name", "type", "offset", "elem_size", "count", "unit", "doc")

    def __init__(self, *a):
        for k, v in zip(self.__slots__, a):
            setattr(self, k, v)


class Record:
    """One public record: name ("f64_cfg"), size, align, fields (in order),
    ctype (a ctypes.Structure) and dtype (a numpy structured dtype)."""

    def __init__(self, name, size, align, fields):
        self.name, self.size, self.align, self.fields = name, size, align, fields
        bad = [f.type for f in fields if f.type not in _CTYPE]
        if bad:
            raise LayoutError("lvec: record %s: field types %s unknown to the package" % (name, bad))
        cfields = [(f.name, _CTYPE[f.type] * f.count if f.count > 1 else _CTYPE[f.type]) for f in fields]
        self.ctype = type("lvec_" + name, (ctypes.Structure,), {"_fields_": cfields})
        self.dtype = np.dtype({"names": [f.name for f in fields],
                               "formats": [(_NPTYPE[f.type], (f.count,)) if f.count > 1 else _NPTYPE[f.type]
                                           for f in fields],
                               "offsets": [f.offset for f in fields], "itemsize": size})
        check_layout(self)


def check_layout(rec):
    """Raise LayoutError unless rec.ctype and rec.dtype have the library's
    sizeof, alignment and offsets (and element sizes)."""
    errs = []
    if ctypes.sizeof(rec.ctype) != rec.size:
        errs.append("sizeof %d, the library's %d" % (ctypes.sizeof(rec.ctype), rec.size))
    if ctypes.alignment(rec.ctype) != rec.align:
        errs.append("alignment %d, the library's %d" % (ctypes.alignment(rec.ctype), rec.align))
    if rec.dtype.itemsize != rec.size:
        errs.append("numpy itemsize %d, the library's %d" % (rec.dtype.itemsize, rec.size))
    for f in rec.fields:
        off = getattr(rec.ctype, f.name).offset
        if off != f.offset:
            errs.append("%s at offset %d, the library's %d" % (f.name, off, f.offset))
        if ctypes.sizeof(_CTYPE[f.type]) != f.elem_size:
            errs.append("%s: %s of %d bytes, the library's %d" % (f.name, f.type, ctypes.sizeof(_CTYPE[f.type]),
                                                                   f.elem_size))
        if rec.dtype.fields[f.name][1] != f.offset:
            errs.append("%s at numpy offset %d, the library's %d" % (f.name, rec.dtype.fields[f.name][1], f.offset))
    if errs:
        raise LayoutError("lvec: record %s disagrees with %s: %s" % (rec.name, PATH, "; ".join(errs)))


def _load_records():
    nrec = _fn("lvec_ground_nrecords", _sz)()
    rec_f = _fn("lvec_ground_record", _c.c_int, _sz, _P(_cp), _P(_sz), _P(_sz), _P(_sz))
    fld_f = _fn("lvec_ground_field", _c.c_int, _sz, _sz, _P(_cp), _P(_cp), _P(_sz), _P(_sz), _P(_sz), _P(_cp),
                _P(_cp))
    out = {}
    for r in range(nrec):
        name, size, align, nf = _cp(), _sz(), _sz(), _sz()
        if not rec_f(r, name, size, align, nf):
            raise LayoutError("lvec: record %d missing" % r)
        fields = []
        for i in range(nf.value):
            v = [_cp(), _cp(), _sz(), _sz(), _sz(), _cp(), _cp()]
            if not fld_f(r, i, *v):
                raise LayoutError("lvec: field %d of record %s missing" % (i, name.value.decode()))
            fields.append(Field(v[0].value.decode(), v[1].value.decode(), v[2].value, v[3].value, v[4].value,
                                v[5].value.decode(), v[6].value.decode()))
        out[name.value.decode()] = Record(name.value.decode(), size.value, align.value, fields)
    return out


records = _load_records()

# ---- the calls the package makes ---------------------------------------------------

_i64p = _P(_c.c_int64)
_dp = _P(_c.c_double)


def _flight(p):
    """The flight module's calls of precision p ("f32" or "f64"), typed."""
    R = records
    st, cfg = _P(R[p + "_state"].ctype), _P(R[p + "_cfg"].ctype)
    out, ang, dg = _P(R[p + "_out"].ctype), _P(R[p + "_angles"].ctype), _P(R[p + "_diagnostics"].ctype)
    real = _c.c_float if p == "f32" else _c.c_double
    rp = _P(real)
    f = {}
    f["cfg_defaults"] = _fn("lvec_%s_cfg_defaults" % p, _c.c_int, cfg)
    f["init_omega"] = _fn("lvec_%s_init_omega" % p, _c.c_int, st, cfg, rp, rp, _c.c_int64)
    f["init_lt"] = _fn("lvec_%s_init_lt" % p, _c.c_int, st, cfg, rp, real, real, _c.c_int64)
    f["predict"] = _fn("lvec_%s_predict" % p, _c.c_int, st, _c.c_int64, out)
    f["predict_batch"] = _fn("lvec_%s_predict_batch" % p, _c.c_int, st, _i64p, _sz, rp)
    f["predict_rows"] = _fn("lvec_ground_predict_%s" % p, _c.c_int, st, _i64p, _sz, out, ang, _P(_sz))
    f["reanchor_epoch"] = _fn("lvec_%s_reanchor_epoch" % p, _c.c_int, st, _c.c_int64)
    f["reanchor_l"] = _fn("lvec_%s_reanchor_l" % p, _c.c_int, st, rp, _c.c_int64)
    f["diag"] = _fn("lvec_%s_diag" % p, _c.c_int, st, dg)
    f["checkpoint"] = _fn("lvec_%s_checkpoint" % p, _c.c_int, st, _P(_c.c_uint8), _sz, _P(_sz))
    f["restore"] = _fn("lvec_%s_restore" % p, _c.c_int, st, _P(_c.c_uint8), _sz)
    f["avg_cfg"] = _fn("avg_cfg_%s" % p, None, _vp, cfg, rp, rp)
    f["real"] = real
    return f


flight = {p: _flight(p) for p in ("f32", "f64")}

scenario_size = _fn("lvec_ground_scenario_size", _sz)()
scenario_load_prec = _fn("scenario_load_prec", _c.c_int, _cp, _c.c_int, _vp, _c.c_char_p, _sz)
scenario_key_at = _fn("scenario_key_at", _c.c_int, _sz, _P(_cp), _P(_c.c_int), _P(_sz))
scenario_rows = _fn("scenario_rows", _c.c_long, _vp)
grid = _fn("lvec_ground_grid", _c.c_long, _vp, _dp, _i64p, _c.c_long)
avg_time_ms = _fn("avg_time_ms", _c.c_longlong, _c.c_double)
avg_status_key = _fn("avg_status_key", _cp, _c.c_int)
avg_header = _fn("lvec_ground_avg_header", _cp)().decode().split(",")
l_header = _fn("lvec_ground_l_header", _cp)().decode().split(",")
averaged = _fn("lvec_ground_averaged", _c.c_int, _vp, _c.c_int, _c.c_long, _dp, _dp, _c.c_char_p, _sz)
full_rows = _fn("lvec_ground_full_rows", _c.c_long, _vp, _c.c_double, _c.c_char_p, _sz)
full = _fn("lvec_ground_full", _c.c_int, _vp, _c.c_double, _c.c_double, _c.c_long, _dp, _P(_c.c_long),
           _c.c_char_p, _sz)
avgode = _fn("lvec_ground_avgode", _c.c_int, _vp, _c.c_double, _c.c_long, _dp, _P(_c.c_long), _dp, _c.c_char_p,
             _sz)
eps_torque = _fn("full_eps_torque", _c.c_double, _vp, _c.c_double)
eps_orbit = _fn("full_eps_orbit", _c.c_double, _vp, _c.c_double)
