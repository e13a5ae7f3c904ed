#!/usr/bin/env python3
"""Write build/bench.csv (run `make bench`).

Usage: tools/bench-csv.py SIZE_TXT HOST_CSV T:P:BENCH_LOG ... > build/bench.csv

Rows TARGET,PRECISION,NAME,VALUE (header line first), integers:
  - every "bench NAME VALUE" line of each target's bench log
    (test/bench/bench.c: instruction counts, NAME:max the worst case of the
    sweep; size:core_bytes etc. the state's blocks);
  - the host rows (build/bench/host.csv: throughput, RK4 step counts);
  - from the `make size` report (SIZE_TXT), per target and precision:
      size:text_os        .text of fsw/lvec_<p>.o + fsw/lvec_common.o, -Os
      size:text_os_noa1   the same built with every LVEC_WITH_* option of fsw/lvec_config.h 0
      size:text_os_a1     the same with LVEC_WITH_A1 1 and the other options 0 (a1 in)
      size:text_o2        the same at -O2 (the library that is linked)
      size:rodata_os, size:rodata_os_noa1, size:data_bss_os   likewise
      stack:max_public    worst static stack over every public function, -O2
                          (the library that is linked and benched)
      stack:max_predict   the same over lvec_*_predict, _predict_angles,
                          _predict_sun, _sun_check
      stack:max_public_os, stack:max_predict_os   the same at -Os
      stack:max_public_painted, stack:max_predict_painted   measured by
                          painting in QEMU (-O2; includes the probe's call)
A static figure that is only a lower bound (tools/stack-report.py '+') stops
the script with status 1.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import size_txt  # noqa: E402


def main(argv):
    if len(argv) < 4:
        sys.exit(__doc__.split("\n\n")[1])
    rep = size_txt.read(argv[1])
    rows = []
    for spec in argv[3:]:
        t, p, log = spec.split(":", 2)
        n = 0
        with open(log, encoding="utf-8") as f:
            for line in f:
                fl = line.split()
                if len(fl) == 3 and fl[0] == "bench" and fl[1] != "target":
                    rows.append((t, p, fl[1], int(fl[2])))
                    n += 1
        if n == 0:
            sys.exit("bench-csv: no bench lines in " + log)
    with open(argv[2], encoding="utf-8") as f:
        for line in f:
            fl = line.strip().split(",")
            if len(fl) == 4:
                rows.append((fl[0], fl[1], fl[2], int(fl[3])))
    for t, p in size_txt.TARGETS:
        for build, sfx in (("Os", "_os"), ("Os-noa1", "_os_noa1"), ("Os-a1", "_os_a1"), ("O2", "_o2")):
            tot = rep.sect.get((t, p, build), {}).get("TOTAL")
            if tot is None:
                sys.exit("bench-csv: no section sizes for %s %s -%s in %s" % (t, p, build, argv[1]))
            rows.append((t, p, "size:text" + sfx, tot[0]))
            if build != "O2":
                rows.append((t, p, "size:rodata" + sfx, tot[1]))
        tot = rep.sect[(t, p, "Os")]["TOTAL"]
        rows.append((t, p, "size:data_bss_os", tot[2] + tot[3]))
        for build, sfx in (("O2", ""), ("Os", "_os")):
            for name, fns in (("public", None), ("predict", size_txt.PREDICT_FAMILY)):
                w = rep.worst(t, p, build, fns)
                if w is None:
                    sys.exit("bench-csv: no static stack for %s %s -%s" % (t, p, build))
                if not w[1]:
                    sys.exit("bench-csv: static stack of %s %s -%s is a lower bound (see make size)"
                             % (t, p, build))
                rows.append((t, p, "stack:max_%s%s" % (name, sfx), w[0]))
        for name, fns in (("public", None), ("predict", size_txt.PREDICT_FAMILY)):
            w = rep.worst_painted(t, p, fns)
            if w is None:
                sys.exit("bench-csv: no painted stack for %s %s" % (t, p))
            rows.append((t, p, "stack:max_%s_painted" % name, w[0]))
    print("TARGET,PRECISION,NAME,VALUE")
    for r in rows:
        print("%s,%s,%s,%d" % r)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
