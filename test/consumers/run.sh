#!/usr/bin/env bash
# Build and run the consumers of an installed lvec (make consumer-tests).
# Usage: test/consumers/run.sh DESTDIR PREFIX OUTDIR PYTHON
# The install was made with DESTDIR and PREFIX: the files are under DESTDIR/PREFIX
# and name PREFIX. pkg-config sees them through PKG_CONFIG_SYSROOT_DIR, CMake
# through CMAKE_PREFIX_PATH (the package is relocatable), Python through PYTHONPATH.
set -euo pipefail
stage=$1 prefix=$2 out=$3 py=$4
root=$stage$prefix
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$out/pkgconfig" "$out/cmake" "$out/cmake-m4f"
pass=0
ok() { pass=$((pass + 1)); echo "  ok    $*"; }
fail() { echo "  FAIL  $*" >&2; exit 1; }

# the installed tree
for f in include/lvec/lvec.h include/lvec/lvec_fields.h lib/liblvec_f32.a lib/liblvec_f64.so \
         lib/lvec/m4f/liblvec_f32.a lib/lvec/rv32/liblvec_f64.a lib/pkgconfig/lvec-f32.pc \
         lib/cmake/lvec/lvecConfig.cmake lib/cmake/lvec/lvecConfigVersion.cmake bin/lvec-sim \
         lib/python3/dist-packages/lvec/__init__.py lib/python3/dist-packages/lvec/liblvec_ground.so; do
  [ -e "$root/$f" ] || fail "not installed: $prefix/$f"
done
grep -q "^prefix=$prefix\$" "$root/lib/pkgconfig/lvec-f64.pc" || fail "lvec-f64.pc does not name prefix $prefix"
ok "installed tree ($(find "$root" -type f | wc -l) files)"

# 1. pkg-config: shared and static, both precisions in one program
export PKG_CONFIG_PATH=$root/lib/pkgconfig PKG_CONFIG_SYSROOT_DIR=$stage
make -s -C "$here/pkgconfig" O="$out/pkgconfig" >/dev/null
LD_LIBRARY_PATH=$root/lib "$out/pkgconfig/consumer" >"$out/pkgconfig/run.log" || fail "pkg-config consumer: $(cat "$out/pkgconfig/run.log")"
# (grep -c reads all of ldd's output: grep -q would exit at the first match, and
# ldd's SIGPIPE then fails the pipeline under pipefail, at random)
ldd "$out/pkgconfig/consumer" | grep -c 'liblvec_f32.so.0' >/dev/null || fail "pkg-config consumer is not linked to liblvec_f32.so.0"
"$out/pkgconfig/consumer_static" >>"$out/pkgconfig/run.log" || fail "pkg-config static consumer: $(cat "$out/pkgconfig/run.log")"
ok "pkg-config consumer (lvec-f32 lvec-f64, shared and static): $(grep -c 'consumer: ok' "$out/pkgconfig/run.log") runs ok"
unset PKG_CONFIG_PATH PKG_CONFIG_SYSROOT_DIR

# 2. CMake: find_package(lvec), lvec::f32 lvec::f64 static and shared
cmake -S "$here/cmake" -B "$out/cmake" -DCMAKE_PREFIX_PATH="$root" >"$out/cmake/configure.log" 2>&1 ||
  fail "cmake configure: $(tail -5 "$out/cmake/configure.log")"
cmake --build "$out/cmake" >"$out/cmake/build.log" 2>&1 || fail "cmake build: $(tail -5 "$out/cmake/build.log")"
"$out/cmake/consumer" >"$out/cmake/run.log" && "$out/cmake/consumer_shared" >>"$out/cmake/run.log" ||
  fail "cmake consumer: $(cat "$out/cmake/run.log")"
ok "CMake consumer (lvec::f32 lvec::f64, static and shared): $(grep -c 'consumer: ok' "$out/cmake/run.log") runs ok"
# LVEC_TARGET=m4f: the cross libraries as lvec::f32 (configure only: no cross toolchain file here)
cmake -S "$here/cmake" -B "$out/cmake-m4f" -DCMAKE_PREFIX_PATH="$root" -DLVEC_TARGET=m4f >"$out/cmake-m4f/configure.log" 2>&1 ||
  fail "cmake configure LVEC_TARGET=m4f: $(tail -5 "$out/cmake-m4f/configure.log")"
grep -q "lvec::f32 is $root/lib/lvec/m4f/liblvec_f32.a" "$out/cmake-m4f/configure.log" || fail "LVEC_TARGET=m4f: lvec::f32 is not the m4f library"
ok "CMake LVEC_TARGET=m4f: lvec::f32 is lib/lvec/m4f/liblvec_f32.a"

# 3. Python: the installed package with its own ground library
PYTHONPATH=$root/lib/python3/dist-packages PYTHONDONTWRITEBYTECODE=1 "$py" - "$root" <<'PY' || fail "installed Python package"
import sys, lvec
assert lvec._lib.PATH.startswith(sys.argv[1]), lvec._lib.PATH
st = lvec.State.init_omega(lvec.Config("double", inertia_B=[2000, 1500, 1000], a0=2.3e-5, r0=1.495978707e11,
                                       mu=1.32712440018e20, p=1.4915e11, e=0.0167), [0.05, 0.02, 0.3], [1, 0, 0, 0], 0)
l = st.predict([0, 86400000 * 100])
assert abs((l * l).sum(axis=1) - 1).max() < 1e-12
PY
ok "Python package from the install (its own liblvec_ground.so)"
echo "consumers: $pass passed"
