#!/usr/bin/env bash
# Size and stack report of the cross-built flight module (run `make size`).
# Usage: tools/size-report.sh [BUILD_DIR]     (default build; needs `make cross` objects)
# For each target (m4f, rv32) and precision (f32, f64), at -Os (fsw-Os/) and
# -O2 (fsw/): .text/.rodata/.data/.bss bytes per fsw object and in total
# (from `size -A`, sections summed by prefix; -ffunction-sections names
# them .text.<fn> etc.), then the worst-case stack of every lvec_* function
# (tools/stack-report.py on the -fcallgraph-info=su graphs, libgcc and the
# port's memcpy/memset taken from their disassembly).
set -euo pipefail
b=${1:-build}
here=$(dirname "$0")
for t in m4f rv32; do
  case $t in
    m4f)  pre=arm-none-eabi; arch="-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard" ;;
    rv32) pre=riscv64-unknown-elf; arch="-march=rv32imf -mabi=ilp32f" ;;
  esac
  # shellcheck disable=SC2086
  libgcc=$($pre-gcc $arch -print-libgcc-file-name)
  for p in f32 f64; do
    for o in Os O2; do
      d=$b/$t/$p/fsw; [ $o = Os ] && d=$b/$t/$p/fsw-Os
      objs=("$d"/*.o)
      [ -e "${objs[0]}" ] || { echo "== $t $p -$o: no objects in $d (run make cross)"; continue; }
      echo "== $t $p -$o: section bytes"
      printf '  %-24s %7s %7s %7s %7s\n' object text rodata data bss
      for f in "${objs[@]}"; do
        $pre-size -A "$f" | awk -v n="$(basename "$f" .o)" '
          $1 ~ /^\.text/ {t += $2} $1 ~ /^\.s?rodata/ {r += $2}
          $1 ~ /^\.s?data/ {d += $2} $1 ~ /^\.s?bss/ {b += $2}
          END {printf "  %-24s %7d %7d %7d %7d\n", n, t, r, d, b}'
      done | tee "$d/.sizes" 
      awk '{t += $2; r += $3; d += $4; s += $5}
           END {printf "  %-24s %7d %7d %7d %7d\n", "TOTAL", t, r, d, s}' "$d/.sizes"
      rm -f "$d/.sizes"
      echo "== $t $p -$o: worst-case stack [bytes] ('+': lower bound, see list)"
      lib=(); [ -f "$b/$t/$p/libport.a" ] && lib=(--lib "$b/$t/$p/libport.a")
      python3 "$here/stack-report.py" --objdump $pre-objdump --lib "$libgcc" "${lib[@]}" "$d"/*.ci
    done
  done
done
