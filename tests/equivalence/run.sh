#!/usr/bin/env bash
# Equivalence check: the outputs of the C API at BASE (a git ref) and at this
# checkout's working tree (or at a second ref HEAD), compared bit for bit.
#
#   tests/equivalence/run.sh BASE [HEAD]        (or: make equivalence BASE=main)
#
# Builds the library of BASE from its tree (git archive, cached by commit in
# build-equivalence/), and the library of this checkout (in $BUILD, build/ as
# make test-cpp; or of HEAD, from its tree), then
# compiles the one driver tests/equivalence/equivalence.cpp of this checkout
# against each, runs both on the same cases (EQUIVALENCE_CASES random ones,
# 100000 by default, and every file of tests/fuzz/corpus), and compares their
# digests line by line. A case that differs and is listed in
# tests/equivalence/allowed.txt (case, then the reason) is reported as allowed;
# any other difference fails, printing the first such case's outputs field by
# field on both sides.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
base_ref="${1:?usage: tests/equivalence/run.sh BASE [HEAD]}"
head_ref="${2:-}"
cases="${EQUIVALENCE_CASES:-100000}"
out="${EQUIVALENCE_BUILD:-$root/build-equivalence}"
mkdir -p "$out"

# build_lib SRC_DIR BUILD_DIR: the shared library only, Release.
build_lib() {
    cmake -S "$1" -B "$2" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
    cmake --build "$2" --target tendon -j2 >/dev/null
}

# checkout REF DIR: the tree of REF at DIR (git archive: no worktree to prune).
checkout() {
    rm -rf "$2" "$2.tmp"
    mkdir -p "$2.tmp"
    git -C "$root" archive "$1" | tar -x -C "$2.tmp"
    mv "$2.tmp" "$2"
}

# driver SRC_DIR BUILD_DIR EXE: this checkout's driver against that library.
driver() {
    c++ -O2 -std=c++17 -I"$1/libtendon/include" -I"$root/tests/fuzz" -I"$root/tests/common" \
        "$here/equivalence.cpp" -o "$3" -L"$2" -ltendon -Wl,-rpath,"$2"
}

side() {  # side NAME REF -> builds, prints the driver's path
    local name="$1" ref="$2" src bld
    if [ -z "$ref" ]; then
        src="$root"
        bld="${BUILD:-$root/build}"  # the build tree of make test-cpp (Release)
    else
        local sha
        sha="$(git -C "$root" rev-parse --verify "$ref^{commit}")"
        src="$out/src-$sha"
        bld="$out/lib-$sha"
        [ -d "$src" ] || checkout "$sha" "$src"
    fi
    echo "equivalence: building $name (${ref:-working tree}) in $bld" >&2
    build_lib "$src" "$bld"
    driver "$src" "$bld" "$out/driver-$name"
}

side base "$base_ref"
side head "$head_ref"

mapfile -t corpus < <(find "$root/tests/fuzz/corpus" -type f | sort)
echo "equivalence: running $cases random cases and ${#corpus[@]} corpus files on both sides" >&2
start=$(date +%s)
"$out/driver-base" --cases "$cases" --corpus "${corpus[@]}" >"$out/base.txt" &
pid=$!
"$out/driver-head" --cases "$cases" --corpus "${corpus[@]}" >"$out/head.txt"
wait "$pid"
echo "equivalence: ran in $(( $(date +%s) - start )) s" >&2

total=$(wc -l <"$out/head.txt")
[ "$total" -eq "$(wc -l <"$out/base.txt")" ] || { echo "equivalence: case counts differ"; exit 1; }
allowed="$here/allowed.txt"
paste -d' ' "$out/base.txt" "$out/head.txt" | awk '$2 != $4 { print $1 }' >"$out/differ.txt"
n_differ=$(wc -l <"$out/differ.txt")
n_allowed=0
unexpected=()
while read -r c; do
    if [ -f "$allowed" ] && grep -q "^$c " "$allowed"; then
        n_allowed=$((n_allowed + 1))
    else
        unexpected+=("$c")
    fi
done <"$out/differ.txt"
echo "equivalence: $total cases compared: $((total - n_differ)) identical, $n_allowed allow-listed, ${#unexpected[@]} differ"
if [ "${#unexpected[@]}" -gt 0 ]; then
    c="${unexpected[0]}"
    echo "equivalence: first differing case $c (base < > head):"
    dcase="$c"
    "$out/driver-base" --cases "$cases" --corpus "${corpus[@]}" --dump "$dcase" >"$out/base-case.txt"
    "$out/driver-head" --cases "$cases" --corpus "${corpus[@]}" --dump "$dcase" >"$out/head-case.txt"
    diff "$out/base-case.txt" "$out/head-case.txt" | head -40 || true
    exit 1
fi
