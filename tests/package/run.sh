#!/usr/bin/env bash
# The C library as a package: a plain build (no tests, no benchmarks) installed
# into a fresh prefix, then a separate project built against it twice, with
# find_package(tendon CONFIG) and with pkg-config, and both programs run.
set -euo pipefail
cd "$(dirname "$0")/../.."
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix
expected="12 vertices, 8 facets, v_a = 7.698004, v_max = 16.329932"

echo "package: plain build and install into a fresh prefix"
cmake -S . -B "$work/build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX="$prefix" >/dev/null
cmake --build "$work/build" -j2 >/dev/null
if find "$work/build" -name 'tendon_tests' -o -name 'bench_*' -type f | grep -q .; then
  echo "package: a plain build compiled the tests or benchmarks" >&2; exit 1
fi
cmake --install "$work/build" >/dev/null
for f in include/tendon/tendon.h lib/cmake/tendon/tendonConfig.cmake \
         lib/cmake/tendon/tendonConfigVersion.cmake lib/pkgconfig/tendon.pc; do
  [ -f "$prefix/$f" ] || { echo "package: $f was not installed" >&2; exit 1; }
done
soname=$(objdump -p "$prefix/lib/libtendon.so" | awk '/SONAME/ {print $2}')
[ "$soname" = "libtendon.so.0" ] || { echo "package: SONAME is '$soname', expected libtendon.so.0" >&2; exit 1; }

check() {  # name, program
  out=$("$2")
  [ "$out" = "$expected" ] || { echo "package: $1 printed '$out', expected '$expected'" >&2; exit 1; }
  echo "package: $1 consumer ok: $out"
}

cmake -S libtendon/examples/consumer -B "$work/consumer" -G Ninja \
  -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$work/consumer" >/dev/null
check find_package "$work/consumer/velocity_polytope"

export PKG_CONFIG_PATH="$prefix/lib/pkgconfig"
# shellcheck disable=SC2046
cc -o "$work/pc_consumer" libtendon/examples/01_velocity_polytope.c $(pkg-config --cflags --libs tendon) \
  -Wl,-rpath,"$(pkg-config --variable=libdir tendon)" -lm
check pkg-config "$work/pc_consumer"
