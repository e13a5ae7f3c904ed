#!/usr/bin/env bash
# Dev-time: smallest LVEC_AGM_ITER for which lvec_ellip_agm's output (agm, s)
# over m1 in [smallest normal, 1] is bit-identical to 40 steps, per precision.
set -eu
cd "$(dirname "$0")/.."
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
for d in 0 1; do
  build() {
    rm -rf "$tmp/fsw" && cp -r fsw "$tmp/fsw"
    sed -i "s/^#define LVEC_AGM_ITER_F32 .*/#define LVEC_AGM_ITER_F32 $1/; s/^#define LVEC_AGM_ITER_F64 .*/#define LVEC_AGM_ITER_F64 $1/" "$tmp/fsw/lvec_config.h"
    gcc -std=c99 -O2 -I"$tmp/fsw" -DLVEC_DOUBLE=$d tools/agm_iter.c "$tmp/fsw/lvec_common.c" -lm -o "$tmp/a$1"
    "$tmp/a$1" > "$tmp/o$1"
  }
  build 40
  for n in $(seq 1 39); do
    build "$n"
    bad=$(diff "$tmp/o$n" "$tmp/o40" | grep -c '^<' || true)
    if [ "$bad" -eq 0 ]; then echo "LVEC_DOUBLE=$d: $n steps suffice ($(wc -l < "$tmp/o40") values of m1)"; break; fi
    echo "LVEC_DOUBLE=$d: $n steps: $bad of $(wc -l < "$tmp/o40") differ"
  done
done
