#!/usr/bin/env bash
# The C library as a package, installed as a user would: a Release build
# configured with the default prefix, then `cmake --install --prefix DIR` into
# a fresh directory (and a plain configuration checked to build no tests or
# benchmarks); a separate project
# built against it with find_package(tendon CONFIG) and with pkg-config, and
# both programs run. The prefix is then moved, and the pkg-config consumer
# built again from the moved copy: the installed files must not name the
# prefix they were installed into.
set -euo pipefail
cd "$(dirname "$0")/../.."
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix
expected="12 vertices, 8 facets, v_a = 7.698004, v_max = 16.329932"

# A plain configuration must not build the tests or benchmarks (configured
# only: its targets are listed, nothing is compiled).
cmake -S . -B "$work/plain" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
if ninja -C "$work/plain" -t targets all | grep -qE '^(tests/)?(tendon_tests|bench_[a-z_]*):'; then
  echo "package: a plain configuration builds the tests or benchmarks" >&2; exit 1
fi
# PACKAGE_BUILD: an existing Release tree to install from (make test-package
# passes the tree of make test-cpp: the same library, compiled once); without
# it, the plain tree is built.
tree=${PACKAGE_BUILD:-$work/plain}
echo "package: install from $tree into a fresh prefix"
cmake --build "$tree" --target tendon -j2 >/dev/null
cmake --install "$tree" --prefix "$prefix" >/dev/null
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

pc_consumer() {  # prefix, program
  # shellcheck disable=SC2046
  PKG_CONFIG_PATH="$1/lib/pkgconfig" cc -o "$2" libtendon/examples/01_velocity_polytope.c \
    $(PKG_CONFIG_PATH="$1/lib/pkgconfig" pkg-config --cflags --libs tendon) \
    -Wl,-rpath,"$(PKG_CONFIG_PATH="$1/lib/pkgconfig" pkg-config --variable=libdir tendon)" -lm
}
pc_consumer "$prefix" "$work/pc_consumer"
check pkg-config "$work/pc_consumer"

if grep -rl --include='*.pc' --include='*.cmake' -e "$prefix" -e /usr/local "$prefix" >/dev/null; then
  echo "package: an installed file names an absolute prefix: $(grep -rl -e "$prefix" -e /usr/local "$prefix")" >&2
  exit 1
fi
mv "$prefix" "$work/moved"
pc_consumer "$work/moved" "$work/pc_moved"
check "pkg-config (moved prefix)" "$work/pc_moved"
