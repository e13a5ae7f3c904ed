#!/usr/bin/env bash
# Run a bare-metal lvec test image in QEMU and pass its exit status on.
# Usage: tools/qemu-run.sh TARGET ELF [TIMEOUT_S]
#   TARGET     m4f  (Cortex-M4F, qemu-system-arm -M mps2-an386, semihosting)
#              rv32 (RV32IMF, qemu-system-riscv32 -M virt -bios none, UART)
#   TIMEOUT_S  wall-clock limit, default 60; on expiry the exit status is 124.
# The image's console output (semihosting, and on rv32 also the UART) goes
# to this script's stdout. QEMU always runs with -icount shift=0: one
# instruction = 1 ns of virtual time, so instruction counts and all timer
# readings are repeatable from run to run. QEMU_EXTRA adds options.
# Exit status: the program's (main's return value, or 126 after a CPU fault),
# 124 on timeout, 2 on bad usage.
set -uo pipefail
if [ $# -lt 2 ] || [ $# -gt 3 ]; then
  echo "usage: $0 m4f|rv32 ELF [TIMEOUT_S]" >&2; exit 2
fi
target=$1; elf=$2; tmo=${3:-60}
[ -f "$elf" ] || { echo "qemu-run: no such image: $elf" >&2; exit 2; }
common=(-icount shift=0,sleep=off -display none -monitor none -semihosting-config enable=on,target=native
        -kernel "$elf")
case $target in
  m4f)  cmd=(qemu-system-arm -M mps2-an386 -serial null "${common[@]}") ;;
  rv32) cmd=(qemu-system-riscv32 -M virt -bios none -serial stdio "${common[@]}") ;;
  *)    echo "qemu-run: unknown target '$target' (m4f, rv32)" >&2; exit 2 ;;
esac
# shellcheck disable=SC2086
timeout --foreground -k 5 "$tmo" "${cmd[@]}" ${QEMU_EXTRA:-} 2>&1 </dev/null
rc=$?
[ $rc -eq 124 ] && echo "qemu-run: $elf: timeout after ${tmo}s" >&2
exit $rc
