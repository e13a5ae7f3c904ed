#!/usr/bin/env bash
# Freestanding checks of a cross-built flight library.
# Usage: tools/cross-check-lib.sh TARGET PREC LIB    (TARGET m4f|rv32, PREC f32|f64)
# Fails (exit 1) if LIB
#   - needs a symbol that neither LIB nor libgcc defines, other than
#     memcpy/memset/memmove/memcmp and, in the double build, sqrt (the port
#     provides those: port/common/tgt_libc.c, tgt_sqrt.c): e.g. another libm
#     function;
#   - has writable data (.data/.bss/.sdata/.sbss): mutable static state;
#   - for f32: calls a double-precision helper (a double operation slipped
#     into the float build) or a soft single-precision arithmetic helper
#     (the FPU should do it).
set -euo pipefail
[ $# -eq 3 ] || { echo "usage: $0 m4f|rv32 f32|f64 LIB" >&2; exit 2; }
t=$1; p=$2; lib=$3
case $t in
  m4f)  pre=arm-none-eabi; arch="-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard" ;;
  rv32) pre=riscv64-unknown-elf; arch="-march=rv32imf -mabi=ilp32f" ;;
  *) echo "unknown target $t" >&2; exit 2 ;;
esac
# shellcheck disable=SC2086
libgcc=$($pre-gcc $arch -print-libgcc-file-name)
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
$pre-nm -g --defined-only "$lib" 2>/dev/null | awk 'NF==3{print $3}' | sort -u >"$tmp/def"
$pre-nm -g --defined-only "$libgcc" | awk 'NF==3{print $3}' | sort -u >"$tmp/gcc"
printf '%s\n' memcpy memset memmove memcmp >>"$tmp/gcc"
[ "$p" = f64 ] && echo sqrt >>"$tmp/gcc"   # port/common/tgt_sqrt.c
sort -u -o "$tmp/gcc" "$tmp/gcc"
$pre-nm -u "$lib" 2>/dev/null | awk 'NF==2{print $2}' | sort -u >"$tmp/und"
comm -23 "$tmp/und" "$tmp/def" >"$tmp/ext"           # needed from outside
bad=0
missing=$(comm -23 "$tmp/ext" "$tmp/gcc" | tr '\n' ' ')
if [ -n "$missing" ]; then
  echo "cross-check $t/$p: undefined outside the library and libgcc: $missing" >&2; bad=1
fi
rw=$($pre-size -A "$lib" 2>/dev/null | awk '$1 ~ /^\.(s?data|s?bss)/ && $2 > 0 {s += $2} END {print s+0}')
if [ "$rw" -ne 0 ]; then
  echo "cross-check $t/$p: $rw bytes of writable data (mutable static state):" >&2
  $pre-size -A "$lib" | awk '/^[^ ]+ *\(ex/ {o=$1} $1 ~ /^\.(s?data|s?bss)/ && $2 > 0 {print "  " o " " $1 " " $2}' >&2
  bad=1
fi
if [ "$p" = f32 ]; then
  soft=$(grep -E '^__aeabi_(d|f(add|sub|rsub|mul|div|cmp))|^__aeabi_[a-z0-9]*2d$|^__[a-z]*df[0-9]?$|^__[a-z]*df[a-z]*[0-9]$|^__(add|sub|mul|div|neg)sf3$|^__(eq|ne|lt|le|gt|ge|unord|cmp)sf2$' "$tmp/ext" | tr '\n' ' ' || true)
  if [ -n "$soft" ]; then
    echo "cross-check $t/$p: soft-float helpers in the float build: $soft" >&2; bad=1
  fi
fi
helpers=$(comm -12 "$tmp/ext" "$tmp/gcc" | tr '\n' ' ')
nobj=$($pre-ar t "$lib" | wc -l)
echo "cross-check $t/$p: $nobj objects; helpers used: ${helpers:-none}$([ $bad -eq 0 ] && echo '; ok' || echo '; FAILED')"
exit $bad
