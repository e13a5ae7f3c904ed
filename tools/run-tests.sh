#!/usr/bin/env bash
# Run every test binary given; print each result and one closing line
# "N passed, N failed" (binaries). Exit non-zero if any failed.
set -u
pass=0; fail=0; failed=()
for t in "$@"; do
  name=${t#build/host/}
  if out=$("$t" 2>&1); then
    pass=$((pass+1)); n=$(grep -oE 'PASSED +\] +[0-9]+' <<<"$out" | grep -oE '[0-9]+$' | tail -1)
    printf '  ok    %-40s %s tests\n' "$name" "${n:-?}"
  else
    fail=$((fail+1)); failed+=("$name")
    printf '  FAIL  %s\n' "$name"; echo "$out" | sed 's/^/        /' | tail -40
  fi
done
echo "binaries: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
