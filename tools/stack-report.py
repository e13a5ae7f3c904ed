#!/usr/bin/env python3
"""Worst-case stack depth of every lvec_* function of a cross build.

Usage: tools/stack-report.py [--objdump TOOL --lib ARCHIVE ...] CI_FILE ...

Reads the call graphs gcc writes with -fcallgraph-info=su (one .ci file
per object: a node per function with its static frame size, an edge per
call site) and joins them into one graph. Functions the graphs call but do
not define (libgcc helpers, memcpy/memset of the port) are taken from the
disassembly of the --lib archives: the frame is what the prologue pushes
(push/stmdb/vpush/sub sp on ARM, addi sp,sp,-N on RISC-V) and the calls
are bl/blx/b.w/jal/j/call/tail to other functions and call relocations. The worst path of each
function is its frame plus the worst path of its deepest callee.

Printed per lvec_* function: worst bytes, and the path. A '+' after the
bytes means the figure is a lower bound: somewhere on the worst path is a
function with no known frame (not compiled here, e.g. another helper's
kernel not written yet), an indirect call, or a dynamic-size frame.
Recursion (a cycle) is reported and stops the script with status 1.
"""
import re
import subprocess
import sys

NODE = re.compile(r'node: \{ title: "([^"]+)" label: "([^"]*)"(.*)\}')
EDGE = re.compile(r'edge: \{ sourcename: "([^"]+)" targetname: "([^"]+)"')
FRAME = re.compile(r'\\n(\d+) bytes \((static|dynamic[^)]*)\)')


def read_ci(paths, frame, calls, inexact, defined):
    for path in paths:
        with open(path, encoding="utf-8", errors="replace") as f:
            for line in f:
                m = NODE.search(line)
                if m:
                    title, label = m.group(1), m.group(2)
                    fm = FRAME.search(label)
                    if fm:
                        frame[title] = int(fm.group(1))
                        defined.add(title)
                        calls.setdefault(title, set())
                        if fm.group(2) != "static":
                            inexact.add(title)
                    if "__indirect_call" in title or "indirect" in label:
                        inexact.add(title)
                    continue
                m = EDGE.search(line)
                if m:
                    calls.setdefault(m.group(1), set()).add(m.group(2))


ARM_PUSH = re.compile(r'\b(push|stmdb(?:\.w)?\s+sp!,)\s*\{([^}]*)\}')
ARM_VPUSH = re.compile(r'\bvpush\s*\{([^}]*)\}')
ARM_SUBSP = re.compile(r'\bsub(?:\.w|w)?\s+sp,\s*(?:sp,\s*)?#(\d+)')
ARM_STRPRE = re.compile(r'\bstr[bhd]?(?:\.w)?\s+[^\[]*\[sp,\s*#-(\d+)\]!')
RV_ADDISP = re.compile(r'\baddi?\s+sp,\s*sp,\s*-(\d+)')
CALL = re.compile(r'\b(?:bl|blx|b\.w|b|jal|j|call|tail)\s+(?:ra,\s*)?[0-9a-f]+\s+<([^>+]+)>')
RELOC = re.compile(r'R_(?:RISCV_CALL(?:_PLT)?|ARM_THM_CALL|ARM_THM_JUMP24|ARM_CALL|ARM_JUMP24)\s+([A-Za-z_.$][\w.$]*)')
FUNC = re.compile(r'^[0-9a-f]+ <([^>]+)>:$')


def regcount(regs):
    n = 0
    for part in regs.split(","):
        part = part.strip()
        m = re.match(r'([a-z]+)(\d+)-[a-z]+(\d+)$', part)
        n += int(m.group(3)) - int(m.group(2)) + 1 if m else (1 if part else 0)
    return n


def read_libs(objdump, libs, frame, calls):
    for lib in libs:
        out = subprocess.run([objdump, "-dr", "--no-show-raw-insn", lib], check=True,
                             capture_output=True, text=True).stdout
        cur = None
        for line in out.splitlines():
            m = FUNC.match(line.strip())
            if m:
                cur = m.group(1)
                if cur in frame:  # first definition wins (the .ci ones)
                    cur = None
                else:
                    frame[cur] = 0
                    calls[cur] = set()
                continue
            if cur is None:
                continue
            f = 0
            m = ARM_PUSH.search(line)
            if m:
                f = 4 * regcount(m.group(2))
            m = ARM_VPUSH.search(line)
            if m:
                regs = m.group(1)
                f = (8 if "d" in regs else 4) * regcount(regs)
            m = ARM_SUBSP.search(line) or ARM_STRPRE.search(line) or RV_ADDISP.search(line)
            if m:
                f = int(m.group(1))
            frame[cur] += f
            m = CALL.search(line) or RELOC.search(line)
            if m and m.group(1) != cur:
                calls[cur].add(m.group(1))
        # objdump names a function by one of its aliases only (__adddf3 /
        # __aeabi_dadd): give the other names at the same address the same entry.
        nm = objdump[:-len("objdump")] + "nm"
        groups = {}
        for line in subprocess.run([nm, "-A", "--defined-only", lib], check=True,
                                   capture_output=True, text=True).stdout.splitlines():
            parts = line.split()
            # T/t functions, W/w weak ones (__aeabi_ldiv0 is a weak alias of __aeabi_idiv0)
            if len(parts) == 3 and parts[1] in "TtWw":
                member = parts[0].rsplit(":", 1)[0]
                groups.setdefault((member, parts[0].rsplit(":", 1)[1]), []).append(parts[2])
        for names in groups.values():
            known = [n for n in names if n in frame]
            for n in names:
                if n not in frame and known:
                    frame[n] = frame[known[0]]
                    calls[n] = calls[known[0]]


def worst(fn, frame, calls, inexact, memo, stack):
    """(bytes, exact, path) of the deepest call chain from fn."""
    if fn in memo:
        return memo[fn]
    if fn in stack:
        sys.exit("stack-report: recursion: " + " > ".join(stack[stack.index(fn):] + [fn]))
    if fn not in frame:
        return (0, False, [fn + "(?)"])
    stack.append(fn)
    best = (0, True, [])
    for c in sorted(calls.get(fn, ())):
        r = worst(c, frame, calls, inexact, memo, stack)
        if r[0] > best[0] or (r[0] == best[0] and not r[1]):
            best = r
    stack.pop()
    exact = best[1] and fn not in inexact and all(
        worst(c, frame, calls, inexact, memo, stack)[1] for c in calls.get(fn, ()))
    name = fn.split(":")[-1]
    res = (frame[fn] + best[0], exact, ["%s(%d)" % (name, frame[fn])] + best[2])
    memo[fn] = res
    return res


def reachable(fn, calls):
    seen, todo = set(), [fn]
    while todo:
        f = todo.pop()
        if f not in seen:
            seen.add(f)
            todo.extend(calls.get(f, ()))
    return seen


def main(argv):
    objdump, libs, cis = None, [], []
    i = 0
    while i < len(argv):
        if argv[i] == "--objdump":
            objdump = argv[i + 1]
            i += 2
        elif argv[i] == "--lib":
            libs.append(argv[i + 1])
            i += 2
        else:
            cis.append(argv[i])
            i += 1
    frame, calls, inexact, defined = {}, {}, set(), set()
    read_ci(cis, frame, calls, inexact, defined)
    if objdump and libs:
        read_libs(objdump, libs, frame, calls)
    memo = {}
    names = sorted(t for t in defined if t.startswith("lvec_"))
    for fn in names:
        b, exact, path = worst(fn, frame, calls, inexact, memo, [])
        line = "  %-28s %5d%s  %s" % (fn, b, " " if exact else "+", " > ".join(path))
        if not exact:
            unknown = sorted(u for u in reachable(fn, calls) if u not in frame or u in inexact)
            line += "   [not counted: " + " ".join(u.split(":")[-1] for u in unknown) + "]"
        print(line)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
