"""Reader of the `make size` report (build/size.txt, tools/size-report.sh).

Used by tools/bench-csv.py and tools/footprint.py:

    rep = size_txt.read("build/size.txt")
    rep.sect[(t, p, build)]        {object: (text, rodata, data, bss)}, "TOTAL" included
    rep.stat[(t, p, build, fn)]    (bytes, exact, path) of the static worst case
    rep.paint[(t, p, fn)]          bytes measured by painting (-O2 library)

t in m4f/rv32, p in f32/f64, build in Os/O2/Os-noa1/Os-a1; fn is the short name
of a public function (lvec_predict for lvec_f32_predict, lvec_crc32 as is).
"""
import re

HEADER = re.compile(r"== (\w+) (\w+) -([\w-]+): (section bytes|worst-case stack|stack measured)")
STATIC = re.compile(r"\s+(\S+)\s+(\d+)(\+?)\s+(.*)$")

# The public functions in the order of lvec.h; the predict family of the bars.
PUBLIC = ["lvec_cfg_defaults", "lvec_init_omega", "lvec_init_lt", "lvec_predict",
          "lvec_predict_batch", "lvec_predict_angles", "lvec_predict_sun", "lvec_sun_check", "lvec_reanchor_epoch",
          "lvec_reanchor_l", "lvec_diag", "lvec_checkpoint", "lvec_restore", "lvec_predict_jac",
          "lvec_est_cfg_defaults", "lvec_est_init", "lvec_est_update", "lvec_est_get",
          "lvec_est_state", "lvec_predict_attitude", "lvec_illum", "lvec_reanchor_attitude",
          "lvec_status_name", "lvec_crc32"]
PREDICT_FAMILY = ["lvec_predict", "lvec_predict_angles", "lvec_predict_sun", "lvec_sun_check"]
TARGETS = [("m4f", "f32"), ("m4f", "f64"), ("rv32", "f32"), ("rv32", "f64")]
BUILDS = ["Os", "O2", "Os-noa1", "Os-a1"]


def short(name):
    """lvec_f32_predict -> lvec_predict (names without a precision unchanged)."""
    return re.sub(r"^lvec_f(32|64)_", "lvec_", name)


class Report:
    def __init__(self):
        self.sect, self.stat, self.paint = {}, {}, {}

    def functions(self):
        """The public functions the report lists, in the order of lvec.h."""
        seen = {k[3] for k in self.stat} | {k[2] for k in self.paint}
        return [f for f in PUBLIC if f in seen] + sorted(seen - set(PUBLIC))

    def worst(self, t, p, build, fns=None):
        """(bytes, exact, function) of the deepest static stack over fns (default: all)."""
        rows = [(self.stat[k][0], self.stat[k][1], k[3]) for k in self.stat
                if k[:3] == (t, p, build) and (fns is None or k[3] in fns)]
        if not rows:
            return None
        b = max(r[0] for r in rows)
        hit = [r for r in rows if r[0] == b]
        return (b, all(r[1] for r in rows), hit[0][2])

    def worst_painted(self, t, p, fns=None):
        """(bytes, function) of the deepest painted stack over fns (default: all)."""
        rows = [(v, k[2]) for k, v in self.paint.items()
                if k[:2] == (t, p) and (fns is None or k[2] in fns)]
        return max(rows) if rows else None


def read(path):
    rep = Report()
    cur = None
    with open(path, encoding="utf-8") as f:
        for line in f:
            m = HEADER.match(line)
            if m:
                cur = (m.group(1), m.group(2), m.group(3), m.group(4))
                continue
            if cur is None or not line.startswith("  "):
                continue
            t, p, build, kind = cur
            fl = line.split()
            if kind == "section bytes" and len(fl) == 5 and fl[0] != "object":
                rep.sect.setdefault((t, p, build), {})[fl[0]] = tuple(int(x) for x in fl[1:5])
            elif kind == "worst-case stack":
                m = STATIC.match(line)
                if m:
                    rep.stat[(t, p, build, short(m.group(1)))] = (int(m.group(2)), m.group(3) != "+",
                                                                   m.group(4))
            elif kind == "stack measured" and len(fl) == 2:
                rep.paint[(t, p, short(fl[0]))] = int(fl[1])
    return rep
