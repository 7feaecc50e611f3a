#!/usr/bin/env bash
# Bounded libFuzzer run of every target in tests/fuzz (CI and by hand).
#
#   tests/fuzz/run.sh [SECONDS_PER_TARGET] [TARGET...]    (default 45 s, all targets)
#
# Builds build-fuzz/ with clang (TENDON_BUILD_FUZZERS=ON) if needed, copies the
# committed seed corpus into build-fuzz/corpus/<target> (so new inputs never
# dirty the checkout), runs each target for the given time and prints one
# summary line per target: executions, coverage (cov) and features (ft).
# A crash, sanitizer report, invariant violation, leak or 10 s timeout fails
# the run; the reproducer is left in build-fuzz/artifacts/<target>/.
#
# FUZZ_DETERMINISTIC=1 (used by .ci/run): seed 1, a fixed number of runs per
# target (about 20-60 s each here) from the committed seeds only, fed in name
# order and with address-space randomisation off (libFuzzer's comparison
# tracing sees pointer values), so a checkout gives the same run, and the same
# verdict, every time; time-bounded exploration is for `make fuzz`.
set -euo pipefail
cd "$(dirname "$0")/../.."
SECONDS_PER_TARGET=${1:-45}
shift || true
BUILD=${FUZZ_BUILD:-build-fuzz}
TARGETS=("$@")
if [ ${#TARGETS[@]} -eq 0 ]; then
  TARGETS=($(sed -n 's/^set(TENDON_FUZZ_TARGETS \(.*\))$/\1/p' tests/fuzz/CMakeLists.txt))
fi

if [ ! -f "$BUILD/build.ninja" ]; then
  CC=clang CXX=clang++ cmake -S . -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DTENDON_BUILD_FUZZERS=ON -DTENDON_BUILD_TESTS=OFF -DTENDON_BUILD_BENCHMARKS=OFF >/dev/null
fi
cmake --build "$BUILD" -j "${JOBS:-2}" >/dev/null

# Leaks inside third-party libraries (MUMPS) are suppressed, ours are not.
export LSAN_OPTIONS="suppressions=$PWD/tests/fuzz/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}"

norandom=(env)
if [ "${FUZZ_DETERMINISTIC:-0}" = 1 ] && setarch -R true 2>/dev/null; then norandom=(setarch -R); fi

# One target: its replay, its mutation run and its summary lines; returns
# non-zero when the target fails.
run_target() {
  local t=$1 status=0
  corpus="$BUILD/corpus/$t" art="$BUILD/artifacts/$t"
  if [ "${FUZZ_DETERMINISTIC:-0}" = 1 ]; then
    corpus="$BUILD/corpus-ci/$t"
    rm -rf "$corpus" "$corpus.seeds"
    case $t in
      structure) runs=40000 ;; kinematics) runs=400000 ;; ellipsoid) runs=200000 ;;
      polytope) runs=15000 ;; force) runs=8000 ;; map) runs=10000 ;; design) runs=15000 ;; *) runs=20000 ;;
    esac
    budget=(-seed=1 -runs="$runs")
  else
    budget=(-max_total_time="$SECONDS_PER_TARGET")
  fi
  mkdir -p "$corpus" "$art"
  cp -n tests/fuzz/corpus/"$t"/* "$corpus"/ 2>/dev/null || true
  log="$BUILD/fuzz-$t.log"
  start=$(date +%s)
  if [ "${FUZZ_DETERMINISTIC:-0}" = 1 ]; then
    # Replay every committed input once (the paper's examples and every
    # regression input): deterministic, and always gating.
    if ! "$BUILD/tests/fuzz/fuzz_$t" tests/fuzz/corpus/"$t"/* >"$log.replay" 2>&1; then
      echo "fuzz_$t: committed corpus replay FAILED"
      grep -E 'INVARIANT|ERROR|runtime error|SUMMARY|Running' "$log.replay" | tail -5
      return 1
    fi
    echo "fuzz_$t: committed corpus replay ok ($(ls tests/fuzz/corpus/"$t" | wc -l) inputs)"
  fi
  dirs=("$corpus")
  if [ "${FUZZ_DETERMINISTIC:-0}" = 1 ]; then
    # libFuzzer reads a corpus directory in readdir order, which differs
    # between file systems, and that order steers every mutation after it:
    # one seed per directory, the directories in name order, makes the run
    # the same on every machine. New inputs go to the first (empty) one.
    rm -f "$corpus"/*
    for f in $(ls tests/fuzz/corpus/"$t" | LC_ALL=C sort); do
      mkdir -p "$corpus.seeds/$f" && cp tests/fuzz/corpus/"$t/$f" "$corpus.seeds/$f/"
      dirs+=("$corpus.seeds/$f")
    done
    budget+=(-reload=0)
  fi
  if "${norandom[@]}" "$BUILD/tests/fuzz/fuzz_$t" "${dirs[@]}" "${budget[@]}" -timeout=10 \
       -rss_limit_mb=2048 -max_len=1024 -print_final_stats=1 -artifact_prefix="$art/" >"$log" 2>&1; then
    res=ok
  elif [[ " ${FUZZ_NONGATING:-} " == *" $t "* ]]; then
    # Mutation runs of this target still find open numerical edge cases
    # (tests/fuzz/open/README.md), and which ones depends on the run: report
    # them, keep the reproducer, but do not fail (the replay above gates).
    res="FOUND AN OPEN CASE (not gating; reproducer in $art)"
  else
    res=FAILED; status=1
  fi
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  last=$(grep -E '^#[0-9]+' "$log" | tail -1 | grep -oE 'cov: [0-9]+ ft: [0-9]+' || true)
  echo "fuzz_$t: $res, ${execs:-?} executions in $(( $(date +%s) - start ))s, ${last:-cov ?}, corpus $(ls "$corpus" | wc -l)"
  if [ "$res" != ok ]; then
    grep -E 'INVARIANT|ERROR|runtime error|SUMMARY|Test unit written' "$log" | head -20
  fi
  return $status
}

# The targets run side by side, JOBS at a time (each is one process, and each
# deterministic run is independent of the others); their summaries are
# printed in target order once all are done.
jobs_max=${JOBS:-$(nproc)}
for t in "${TARGETS[@]}"; do
  while [ "$(jobs -rp | wc -l)" -ge "$jobs_max" ]; do wait -n || true; done
  ( rc=0; run_target "$t" >"$BUILD/fuzz-$t.summary" 2>&1 || rc=$?; echo "$rc" >"$BUILD/fuzz-$t.rc" ) &
done
wait
status=0
for t in "${TARGETS[@]}"; do
  cat "$BUILD/fuzz-$t.summary"
  [ "$(cat "$BUILD/fuzz-$t.rc")" = 0 ] || status=1
done
exit $status
