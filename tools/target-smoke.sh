#!/usr/bin/env bash
# Run the infrastructure smoke images of one target/precision and check them.
# Usage: tools/target-smoke.sh TARGET DIR   (DIR holds smoke.elf, smoke_fail.elf, smoke_trap.elf)
# Checks: smoke exits 0 and prints "smoke: PASS", twice, with identical
# output (instruction counts repeat exactly); smoke_fail exits with 3;
# smoke_trap exits with 126 (the port's fault handler).
set -uo pipefail
t=$1; d=$2; run="bash tools/qemu-run.sh $t"
fail() { echo "target-smoke $t $d: FAIL: $*" >&2; exit 1; }
out1=$($run "$d/smoke.elf" 30); rc1=$?
out2=$($run "$d/smoke.elf" 30); rc2=$?
[ $rc1 -eq 0 ] && [ $rc2 -eq 0 ] || { echo "$out1"; fail "smoke exit status $rc1, $rc2"; }
grep -qx 'smoke: PASS' <<<"$out1" || { echo "$out1"; fail "no PASS line"; }
[ "$out1" = "$out2" ] || { diff <(echo "$out1") <(echo "$out2"); fail "two runs differ"; }
$run "$d/smoke_fail.elf" 30 >/dev/null; rc=$?
[ $rc -eq 3 ] || fail "smoke_fail exit status $rc, expected 3"
tout=$($run "$d/smoke_trap.elf" 30); rc=$?
[ $rc -eq 126 ] || { echo "$tout"; fail "smoke_trap exit status $rc, expected 126"; }
echo "$out1" | sed "s|^|  |"
echo "  $(grep FAULT <<<"$tout")"
echo "target-smoke $t $d: ok (2 identical runs, fail path 3, trap path 126)"
