#!/usr/bin/env bash
# Dev-time: smallest LVEC_AGM_ITER for which lvec_ellip_agm's output (agm, s)
# over m1 in [smallest normal, 1] is bit-identical to 40 steps, per precision.
set -eu
cd "$(dirname "$0")/.."
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
for d in 0 1; do
  build() { gcc -std=c99 -O2 -Ifsw -DLVEC_DOUBLE=$d -DLVEC_AGM_ITER=$1 tools/agm_iter.c fsw/lvec_ellip.c -lm -o "$tmp/a$1"; "$tmp/a$1" > "$tmp/o$1"; }
  build 40
  for n in $(seq 1 39); do
    build "$n"
    bad=$(diff "$tmp/o$n" "$tmp/o40" | grep -c '^<' || true)
    if [ "$bad" -eq 0 ]; then echo "LVEC_DOUBLE=$d: $n steps suffice ($(wc -l < "$tmp/o40") values of m1)"; break; fi
    echo "LVEC_DOUBLE=$d: $n steps: $bad of $(wc -l < "$tmp/o40") differ"
  done
done
