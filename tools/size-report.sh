#!/usr/bin/env bash
# Size and stack report of the cross-built flight module (run `make size`).
# Usage: tools/size-report.sh [BUILD_DIR]     (default build; needs `make cross` objects)
# For each target (m4f, rv32) and precision (f32, f64), and each build of the
# module - -Os (fsw-Os/), -O2 (fsw/, the library that is linked and benched)
# -Os with every LVEC_WITH_* option of fsw/lvec_config.h 0 (fsw-Os-noa1/, the smallest module)
# and -Os with a1 but the other options 0 (fsw-Os-a1/; mk/cross.mk builds both) - the objects of that precision's
# library, fsw/lvec_<p>.o (the unity translation unit) and fsw/lvec_common.o:
#   - .text/.rodata/.data/.bss bytes per object and in total (from `size -A`,
#     sections summed by prefix; -ffunction-sections names them .text.<fn>);
#   - the static worst-case stack of every public function (tools/stack-report.py
#     on the -fcallgraph-info=su graphs; libgcc and the port's memcpy/memset/sqrt
#     taken from their disassembly).
# Then, where test/bench/stack_probe.c has run (build/<t>/<p>/run/test/bench/
# stack_probe.log, `make size` runs it), the stack of every public function
# measured by painting in QEMU, -O2 library.
# Header lines: "== <t> <p> -<build>: section bytes",
# "== <t> <p> -<build>: worst-case stack [bytes]" and
# "== <t> <p> -O2: stack measured by painting"; tools/size_txt.py reads them.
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
    for o in Os O2 Os-noa1 Os-a1; do
      case $o in
        Os) d=$b/$t/$p/fsw-Os ;;
        O2) d=$b/$t/$p/fsw ;;
        Os-noa1) d=$b/$t/$p/fsw-Os-noa1 ;;
        Os-a1) d=$b/$t/$p/fsw-Os-a1 ;;
      esac
      objs=("$d/lvec_$p.o" "$d/lvec_common.o")
      for f in "${objs[@]}"; do
        [ -e "$f" ] || { echo "size-report: $f missing (run make cross)" >&2; exit 1; }
      done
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
      python3 "$here/stack-report.py" --objdump $pre-objdump --lib "$libgcc" "${lib[@]}" \
        "$d/lvec_$p.ci" "$d/lvec_common.ci"
    done
  done
done
for t in m4f rv32; do
  for p in f32 f64; do
    log=$b/$t/$p/run/test/bench/stack_probe.log
    [ -f "$log" ] || continue
    echo "== $t $p -O2: stack measured by painting in QEMU [bytes] (test/bench/stack_probe.c)"
    awk '$1 == "stack" && $2 ~ /^lvec_/ {printf "  %-28s %5s\n", $2, $3}' "$log"
  done
done
