#!/usr/bin/python3
"""mutate.py - mutation testing of fsw/ (docs/robustness.md, "Mutation testing").

Every mutant of the table (tools/mutants.txt) is one exact text replacement in
one file of fsw/. For each, in a scratch copy of the tree (build/mutate/<id>/;
the real tree is never edited), the host tests of f32 and f64 and the CLI
suite are built and run, and docs/interface.md's generated tables checked
(make layout-check); a mutant is killed when one of them fails (or runs
past its timeout), and survives when all pass.

  tools/mutate.py --bins "BIN ..."   run (the Makefile passes the test binaries:
                                     `make mutate`)
  tools/mutate.py --check            only check the table: every original text
                                     occurs exactly once in its file
options: --only ID[,ID...]  --jobs N (default 2)  --all-tests (run every test
of every mutant, not only up to the first failure)  --keep (keep scratch copies)

The scratch copies share one baseline (build/mutate/base): the tree's files,
built once and tested unmutated (every test must pass there; the baseline's
durations order the tests, fastest first, and set their timeouts). A mutant's
copy is the baseline with the one file replaced: make rebuilds the flight
module's objects and the tests that include the module (their -MMD
dependencies), and relinks; nothing else.

Order of a mutant's tests: the table's `expect` tests first (the test that is
meant to kill it), then all the others by baseline duration, `--jobs` at a time;
the first failure stops the mutant (unless --all-tests).

Output: a score table on stdout, build/mutate.csv, the failing test's output
in build/mutate/logs/<id>.log. Exit status 0 only if every mutant is killed or
listed as equivalent (and an equivalent one survives), every expected killer
kills, and the table is consistent with the tree; 1 otherwise; 2 for a table
or baseline error.
"""
import argparse
import csv
import hashlib
import os
import shutil
import signal
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TABLE = os.path.join(ROOT, "tools", "mutants.txt")
WORK = os.path.join(ROOT, "build", "mutate")
BASE = os.path.join(WORK, "base")
CLI = "cli"  # the CLI suite, run like one test
LIBS = ["build/host/f32/liblvec.a", "build/host/f64/liblvec.a"]
LAYOUT = "layout"  # make layout-check: docs/interface.md's tables against the field tables
# files that neither the build nor the tests read: changing them keeps the baseline
NOT_TESTED = ("tools/mutate.py", "tools/mutants.txt", "mk/mutate.mk")
KEYS = ("id", "file", "what", "from", "to", "expect", "equivalent", "note")


def die(msg):
    print("mutate: " + msg, file=sys.stderr)
    sys.exit(2)


# ---- the table ----------------------------------------------------------------
def parse_table(path):
    """Blocks of `key: value` lines separated by blank lines; `from+:` and
    `to+:` continue the text on a new line. Lines starting with # are comments."""
    muts, cur, errs = [], {}, []

    def close(lineno):
        if not cur:
            return
        missing = [k for k in ("id", "file", "what", "from", "to") if k not in cur]
        if missing:
            errs.append("%s:%d: mutant %s lacks %s" % (path, lineno, cur.get("id", "?"),
                                                       ", ".join(missing)))
        muts.append(dict(cur))
        cur.clear()

    with open(path, encoding="utf-8") as f:
        lines = f.read().split("\n")
    for n, line in enumerate(lines, 1):
        if line.startswith("#"):
            continue
        if line.strip() == "":
            close(n)
            continue
        key, sep, val = line.partition(":")
        if not sep:
            errs.append("%s:%d: not `key: value`: %s" % (path, n, line))
            continue
        val = val[1:] if val.startswith(" ") else val
        if key in ("from+", "to+"):
            k = key[:-1]
            if k not in cur:
                errs.append("%s:%d: %s before %s" % (path, n, key, k))
            else:
                cur[k] += "\n" + val
            continue
        if key not in KEYS:
            errs.append("%s:%d: unknown key %s" % (path, n, key))
            continue
        if key in cur:
            errs.append("%s:%d: %s given twice in mutant %s" % (path, n, key, cur.get("id", "?")))
        cur[key] = val
    close(len(lines))
    ids = [m.get("id") for m in muts]
    for i in set(ids):
        if ids.count(i) > 1:
            errs.append("%s: id %s used %d times" % (path, i, ids.count(i)))
    return muts, errs


def check_table(muts, root):
    """Every original occurs exactly once in its file (of fsw/), and the
    replacement differs from it."""
    errs = []
    for m in muts:
        rel = m.get("file", "")
        if not rel.startswith("fsw/"):
            errs.append("%s: %s is not a file of fsw/" % (m.get("id"), rel))
            continue
        p = os.path.join(root, rel)
        if not os.path.isfile(p):
            errs.append("%s: %s does not exist" % (m["id"], rel))
            continue
        with open(p, encoding="utf-8") as f:
            text = f.read()
        n = text.count(m["from"])
        if n != 1:
            errs.append("%s: the original text occurs %d times in %s (must be exactly once): %r"
                        % (m["id"], n, rel, m["from"]))
        if m["from"] == m["to"]:
            errs.append("%s: replacement equals the original" % m["id"])
    return errs


# ---- the scratch trees ----------------------------------------------------------
def tree_files(root):
    out = subprocess.run(["git", "-C", root, "ls-files", "-z", "-c", "-o", "--exclude-standard"],
                         check=True, capture_output=True).stdout
    return sorted(p for p in out.decode().split("\0") if p and os.path.isfile(os.path.join(root, p)))


def sync_base(root, base):
    """Copy the tree's files into the baseline copy, only those whose content
    differs (so the baseline's objects stay valid); remove files that are gone.
    Returns a hash of the tree's contents."""
    files = tree_files(root)
    h = hashlib.sha256()
    keep = set(files)
    for rel in files:
        src, dst = os.path.join(root, rel), os.path.join(base, rel)
        with open(src, "rb") as f:
            data = f.read()
        if rel not in NOT_TESTED:
            h.update(rel.encode() + b"\0" + hashlib.sha256(data).digest())
        old = None
        if os.path.isfile(dst):
            with open(dst, "rb") as f:
                old = f.read()
        if old != data:
            os.makedirs(os.path.dirname(dst), exist_ok=True)
            with open(dst, "wb") as f:
                f.write(data)
            shutil.copymode(src, dst)
    for dirpath, dirnames, filenames in os.walk(base):
        rel_dir = os.path.relpath(dirpath, base)
        if rel_dir == "build" or rel_dir.startswith("build" + os.sep):
            continue
        for fn in filenames:
            rel = os.path.normpath(os.path.join(rel_dir, fn))
            if rel not in keep:
                os.remove(os.path.join(dirpath, fn))
    # the Debian packages are the caller's (make mutate depends on make deps)
    os.makedirs(os.path.join(base, "build"), exist_ok=True)
    with open(os.path.join(base, "build", ".deps"), "w"):
        pass
    return h.hexdigest()


def make_env():
    env = dict(os.environ)
    for k in ("MAKEFLAGS", "MFLAGS", "MAKELEVEL", "MAKEOVERRIDES", "LVEC_TEST_LONG"):
        env.pop(k, None)
    return env


def run_make(tree, targets, jobs, extra, log):
    cmd = ["make", "--no-print-directory", "-C", tree, "-j%d" % jobs] + extra + targets
    with open(log, "w") as f:
        r = subprocess.run(cmd, stdout=f, stderr=subprocess.STDOUT, env=make_env())
    return r.returncode == 0


# ---- running the tests ------------------------------------------------------------
def test_cmd(tree, name):
    if name == CLI:
        return ["bash", "test/cli/test_cli.sh", "build/host/lvec-sim"]
    if name == LAYOUT:
        return ["make", "--no-print-directory", "layout-check"]
    return [os.path.join(tree, "build", "host", name)]


def run_tests(tree, names, jobs, timeouts, stop_first, logdir, tag):
    """Run the tests in order, `jobs` at a time. Returns {name: (status, seconds)}
    with status 'pass', 'FAIL' or 'TIMEOUT'; the output of failures goes to
    logdir/<tag>.<name>.log. With stop_first, the first failure stops the run
    (tests still running are ended: their process groups, started here)."""
    results, running, queue = {}, {}, list(names)
    env = make_env()
    failed = False
    while queue or running:
        while queue and len(running) < jobs and not (stop_first and failed):
            name = queue.pop(0)
            out = open(os.path.join(logdir, "%s.%s.log" % (tag, name.replace("/", "_"))), "w+")
            p = subprocess.Popen(test_cmd(tree, name), cwd=tree, stdout=out,
                                 stderr=subprocess.STDOUT, env=env, start_new_session=True)
            running[name] = (p, out, time.time())
        if stop_first and failed and not running:
            break
        time.sleep(0.05)
        for name in list(running):
            p, out, t0 = running[name]
            dt = time.time() - t0
            rc = p.poll()
            if rc is None and dt > timeouts.get(name, 600.0):
                os.killpg(p.pid, signal.SIGKILL)
                p.wait()
                rc = "timeout"
            if rc is None:
                if stop_first and failed:
                    os.killpg(p.pid, signal.SIGKILL)
                    p.wait()
                    out.close()
                    del running[name]
                continue
            out.close()
            del running[name]
            if rc == 0:
                results[name] = ("pass", dt)
                os.remove(out.name)
            else:
                results[name] = ("TIMEOUT" if rc == "timeout" else "FAIL", dt)
                failed = True
    return results


def expand_expect(expect, names):
    """`test_api` -> f32/test_api, f64/test_api (those that exist); `f64/test_x`
    and `cli` as given."""
    out = []
    for e in expect.split():
        if e in (CLI, LAYOUT) or "/" in e:
            if e not in names:
                die("expected killer %s is not a test of this run" % e)
            out.append(e)
        else:
            hit = [n for n in names if n.split("/")[-1] == e]
            if not hit:
                die("expected killer %s is not a test of this run" % e)
            out.extend(hit)
    return out


def apply(tree, m):
    p = os.path.join(tree, m["file"])
    with open(p, encoding="utf-8") as f:
        text = f.read()
    if text.count(m["from"]) != 1:
        die("%s: original text not found exactly once in the scratch copy" % m["id"])
    with open(p, "w", encoding="utf-8") as f:
        f.write(text.replace(m["from"], m["to"], 1))
    # the flight module's objects have no dependency files (and are secondary
    # files of the Makefile): remove them and their library, so both are rebuilt
    for prec in ("f32", "f64"):
        d = os.path.join(tree, "build", "host", prec)
        if os.path.isdir(os.path.join(d, "fsw")):
            shutil.rmtree(os.path.join(d, "fsw"))
        if os.path.isfile(os.path.join(d, "liblvec.a")):
            os.remove(os.path.join(d, "liblvec.a"))


def bin_of(name):
    """The make target that a test needs built."""
    if name == CLI:
        return ["build/host/lvec-sim"]
    if name == LAYOUT:
        return []  # make layout-check builds its own
    return ["build/host/" + name]


def run_mutant(tree, m, expect, order, targets, timeouts, a, logdir, row):
    """Build and test one mutant (applied in tree); fills row's status,
    killed_by, expect_killed. In two stages: the libraries and the expected
    killers, which run; then, unless they killed it (or with --all-tests),
    everything else. The libraries come first: once rebuilt they are newer
    than every test, so every test is relinked (make treats a missing
    secondary file as up to date when its own prerequisites are old)."""
    blog = os.path.join(logdir, m["id"] + ".build.log")
    stage1 = [b for n in expect for b in bin_of(n)]
    if not (run_make(tree, LIBS, a.jobs, ["FSW_ALL="], blog) and
            (not stage1 or run_make(tree, stage1, a.jobs, ["FSW_ALL="], blog + "1"))):
        row["status"] = "BUILD-ERROR"
        return
    killers = []
    if expect:
        res = run_tests(tree, expect, a.jobs, timeouts, False, logdir, m["id"])
        ek = [n for n in expect if res[n][0] != "pass"]
        row["expect_killed"] = "yes" if ek else "NO"
        killers += ["%s (%s)" % (n, res[n][0].lower()) for n in ek]
    if a.all_tests or not killers:
        if not run_make(tree, targets, a.jobs, ["FSW_ALL="], blog + "2"):
            row["status"] = "BUILD-ERROR"
            return
        rest = [n for n in order if n not in expect]
        res = run_tests(tree, rest, a.jobs, timeouts, not a.all_tests, logdir, m["id"])
        killers += ["%s (%s)" % (n, res[n][0].lower()) for n in rest
                    if n in res and res[n][0] != "pass"]
    row["killed_by"] = "; ".join(killers)
    if killers:
        row["status"] = "killed" if not row["equivalent"] else "KILLED-BUT-LISTED-EQUIVALENT"
    else:
        row["status"] = "equivalent" if row["equivalent"] else "SURVIVED"


def fmt_s(x):
    return "%.0f s" % x if x < 120 else "%.1f min" % (x / 60.0)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bins", default="", help="the test binaries (build/host/<prec>/test_*)")
    ap.add_argument("--check", action="store_true")
    ap.add_argument("--only", default="")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--all-tests", action="store_true")
    ap.add_argument("--keep", action="store_true")
    ap.add_argument("--table", default=TABLE)
    a = ap.parse_args()

    muts, errs = parse_table(a.table)
    errs += check_table(muts, ROOT)
    if errs:
        for e in errs:
            print("mutate: table: " + e, file=sys.stderr)
        die("%d problem(s) in %s: fix the table (the code it names has changed)"
            % (len(errs), os.path.relpath(a.table, ROOT)))
    if a.check:
        neq = sum(1 for m in muts if m.get("equivalent"))
        print("mutate-check: %d mutants, every original text found exactly once (%d listed as "
              "equivalent)" % (len(muts), neq))
        return 0
    if a.only:
        want = a.only.split(",")
        unknown = [w for w in want if w not in [m["id"] for m in muts]]
        if unknown:
            die("no mutant " + ", ".join(unknown))
        muts = [m for m in muts if m["id"] in want]
    bins = [b for b in a.bins.split() if b]
    if not bins:
        die("no test binaries given (--bins; run it as `make mutate`)")
    names = [os.path.relpath(b, "build/host") for b in bins] + [CLI, LAYOUT]
    targets = bins + ["build/host/lvec-sim"]

    t_start = time.time()
    os.makedirs(WORK, exist_ok=True)
    logdir = os.path.join(WORK, "logs")
    if os.path.isdir(logdir):
        shutil.rmtree(logdir)
    os.makedirs(logdir)

    # ---- baseline ----
    digest = sync_base(ROOT, BASE)
    stamp = os.path.join(WORK, "base.ok")
    print("mutate: baseline build (build/mutate/base) ...", flush=True)
    if not run_make(BASE, targets, a.jobs, [], os.path.join(logdir, "base.build.log")):
        die("the unmutated tree does not build: build/mutate/logs/base.build.log")
    durations = {}
    if os.path.isfile(stamp):
        with open(stamp) as f:
            lines = f.read().split("\n")
        if lines and lines[0] == digest:
            for ln in lines[1:]:
                if ln:
                    n, s = ln.rsplit(" ", 1)
                    durations[n] = float(s)
    if set(durations) != set(names):
        print("mutate: baseline tests ...", flush=True)
        t0 = time.time()
        res = run_tests(BASE, names, a.jobs, {}, False, logdir, "base")
        bad = [n for n, (st, _) in res.items() if st != "pass"]
        if bad:
            die("the unmutated tree fails %s: build/mutate/logs/base.*.log" % ", ".join(bad))
        durations = {n: s for n, (_, s) in res.items()}
        with open(stamp, "w") as f:
            f.write(digest + "\n" + "".join("%s %.3f\n" % (n, s) for n, s in durations.items()))
        print("mutate: baseline passes (%d tests, %s)" % (len(names), fmt_s(time.time() - t0)))
    else:
        print("mutate: baseline passes (unchanged since its last run)")
    order = sorted(names, key=lambda n: durations[n])
    timeouts = {n: max(60.0, 5.0 * durations[n]) for n in names}

    # ---- the mutants ----
    rows = []
    for i, m in enumerate(muts, 1):
        t0 = time.time()
        tree = os.path.join(WORK, m["id"])
        if os.path.isdir(tree):
            shutil.rmtree(tree)
        subprocess.run(["cp", "-a", BASE, tree], check=True)
        apply(tree, m)
        expect = expand_expect(m.get("expect", ""), names)
        row = {"id": m["id"], "file": m["file"], "what": m["what"],
               "equivalent": m.get("equivalent", ""), "expect": " ".join(expect), "killed_by": "",
               "expect_killed": "", "status": "", "seconds": 0.0}
        print("mutate: [%d/%d] %s %s: %s ..." % (i, len(muts), m["id"], m["file"], m["what"]),
              end="", flush=True)
        run_mutant(tree, m, expect, order, targets, timeouts, a, logdir, row)
        row["seconds"] = time.time() - t0
        print(" %s%s (%s)" % (row["status"], (" by " + row["killed_by"]) if row["killed_by"] else "",
                              fmt_s(row["seconds"])), flush=True)
        if row["expect_killed"] == "NO":
            print("mutate:   expected killer %s did not fail" % row["expect"])
        if not a.keep and row["status"] in ("killed", "equivalent"):
            shutil.rmtree(tree)
        rows.append(row)

    # ---- report ----
    total = time.time() - t_start
    csv_path = os.path.join(ROOT, "build", "mutate.csv")
    with open(csv_path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["id", "file", "what", "status", "killed_by", "expect", "expect_killed",
                    "equivalent", "seconds"])
        for r in rows:
            w.writerow([r["id"], r["file"], r["what"], r["status"], r["killed_by"], r["expect"],
                        r["expect_killed"], r["equivalent"], "%.1f" % r["seconds"]])
    killed = sum(1 for r in rows if r["status"] == "killed")
    equiv = sum(1 for r in rows if r["status"] == "equivalent")
    bad = [r for r in rows if r["status"] not in ("killed", "equivalent") or r["expect_killed"] == "NO"]
    print()
    print("%-5s %-24s %-12s %s" % ("id", "file", "status", "killed by / why equivalent"))
    for r in rows:
        why = r["killed_by"] if r["killed_by"] else r["equivalent"]
        print("%-5s %-24s %-12s %s" % (r["id"], r["file"].replace("fsw/", ""), r["status"], why))
    print()
    print("mutation score: %d killed of %d non-equivalent mutants (%d mutants, %d equivalent); "
          "total %s; build/mutate.csv" % (killed, len(rows) - equiv, len(rows), equiv, fmt_s(total)))
    if bad:
        print("mutate: FAILED: %s" % ", ".join("%s %s%s" % (r["id"], r["status"],
              " (expected killer did not kill)" if r["expect_killed"] == "NO" else "") for r in bad))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
