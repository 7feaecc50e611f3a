# The project's commands. Each target first runs the idempotent set-up
# (Debian packages, .venv, libtendon built into it), so on a fresh Debian 12
# machine `make report` and `make test` are all there is to type.
.PHONY: setup report review nightly test test-cpp test-python bench bench-map bench-design bench-sweep bench-kernels bench-mujoco clean \
        test-asan test-valgrind fuzz fuzz-ci test-hardening test-package lint equivalence

BUILD ?= build
PY := .venv/bin/python

setup:
	@bash libtendon/scripts/setup.sh

# The main job: the paper report, reports/out/paper.html and paper.pdf
# (prints where each file went and the render time).
report: setup
	@.venv/bin/tendon report paper --out reports/out

# The design review of one design: make review DESIGN=finger4 (file or shipped name).
DESIGN ?= paper_example2
review: setup
	@.venv/bin/tendon report review $(DESIGN) --out reports/out

# Nightly regression report; exits non-zero on any regression.
nightly: setup
	@.venv/bin/tendon report nightly --out reports/out

$(BUILD)/build.ninja: CMakeLists.txt tests/CMakeLists.txt
	@cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release \
	  -DTENDON_BUILD_TESTS=ON -DTENDON_BUILD_BENCHMARKS=ON >/dev/null

test-cpp: setup $(BUILD)/build.ninja
	@echo "test-cpp: building the library and the C++ tests (ninja prints each step)"
	@cmake --build $(BUILD) -j2
	@cd $(BUILD) && ctest --output-on-failure

# Test files run side by side, one worker per core (pytest-xdist); a file's
# tests stay together on one worker, so module fixtures are built once.
test-python: setup
	@$(PY) -m pytest -q -n auto --dist loadfile

test: test-cpp test-python

# The installed C package: the library of $(BUILD) (the tree of test-cpp)
# installed into a fresh prefix, and a separate project built against it with
# find_package and with pkg-config; a plain configuration builds no tests.
test-package: $(BUILD)/build.ninja
	@PACKAGE_BUILD=$(BUILD) bash tests/package/run.sh

# No function over 80 lines in the library's C++ and Python (lizard measures both).
lint: setup
	@.venv/bin/lizard --length 80 --CCN 1000 --arguments 100 --warnings_only libtendon/src libtendon/python \
	  && echo "lint: no function in libtendon/src or libtendon/python is over 80 lines"

bench: setup $(BUILD)/build.ninja
	@echo "bench: building the library and the benchmarks (ninja prints each step)"
	@cmake --build $(BUILD) -j2
	@$(PY) tests/bench/bench_polytope.py

# The hand-written kernels against the libraries that could replace them:
# SupportOracle against CLP, GLPK and HiGHS (highspy) on the same support
# queries, point_hull's enumeration against qhull, dense.hpp's LU against
# Eigen's. Installs coinor-libclp-dev, libglpk-dev and highspy first (only
# this target needs them; the library, make test and CI do not).
bench-kernels:
	@TENDON_SETUP_BENCH=1 bash libtendon/scripts/setup.sh
	@cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release \
	  -DTENDON_BUILD_TESTS=ON -DTENDON_BUILD_BENCHMARKS=ON >/dev/null
	@cmake --build $(BUILD) --target bench_kernels -j2 >/dev/null
	@mkdir -p $(BUILD)/lp-cases
	@TENDON_LP_DUMP=$(BUILD)/lp-cases $(BUILD)/tests/bench/bench_kernels lp hull lu
	@$(PY) tests/bench/bench_lp_highs.py $(BUILD)/lp-cases

# Sweep throughput on a local Dask cluster of 1 and 2 workers.
bench-sweep: setup
	@$(PY) tests/bench/bench_sweep.py

# Workspace-map throughput vs a hand-written loop, k = 1e3..1e7, 1 vs 2 threads
# (BENCH_MAX_K=1000000 for a quicker run). Build type Release, as $(BUILD).
BENCH_MAX_K ?= 10000000
bench-map: $(BUILD)/build.ninja
	@cmake --build $(BUILD) --target bench_map -j2 >/dev/null
	@$(BUILD)/tests/bench/bench_map $(BENCH_MAX_K)

# A posture map of the MuJoCo index finger (7 tendons, 4 joints, 10^4 postures):
# MuJoCo alone, evaluate_many + tendon_posture_map, the constant-A map.
bench-mujoco: setup
	@$(PY) tests/bench/bench_mujoco.py

# Solve times of the Ipopt / NLopt design tools on the paper's examples.
bench-design: setup
	@$(PY) tests/bench/bench_design.py

# --- Hardening -------------------------------------------------------------
# The C/C++ suite under ASan + UBSan (GCC, TENDON_SANITIZE=ON, own build tree),
# with the maps one configuration at a time (TENDON_SCALAR_LANES, as on a
# target without SSE2); test-valgrind runs the Release build with the pairs.
ASAN_BUILD ?= build-asan
test-asan: setup
	@[ -f $(ASAN_BUILD)/build.ninja ] || cmake -S . -B $(ASAN_BUILD) -G Ninja \
	  -DCMAKE_BUILD_TYPE=Debug -DTENDON_SANITIZE=ON -DTENDON_SCALAR_LANES=ON -DTENDON_BUILD_TESTS=ON \
	  -DTENDON_BUILD_BENCHMARKS=OFF >/dev/null
	@cmake --build $(ASAN_BUILD) -j2 --target tendon_tests >/dev/null
	@ASAN_OPTIONS=detect_leaks=1:halt_on_error=1:abort_on_error=1 \
	  UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
	  $(ASAN_BUILD)/tests/tendon_tests --gtest_brief=1

# The same suite (the Release build of test-cpp) under valgrind memcheck; any
# error or definite/indirect leak fails. VALGRIND_TESTS narrows it (a
# GoogleTest filter): CI runs the maps, whose SSE2 lanes only this build has.
VALGRIND_TESTS ?= *
test-valgrind: setup $(BUILD)/build.ninja
	@cmake --build $(BUILD) --target tendon_tests >/dev/null
	@valgrind --quiet --error-exitcode=1 --leak-check=full \
	  --errors-for-leak-kinds=definite,indirect --show-leak-kinds=definite,indirect \
	  $(BUILD)/tests/tendon_tests --gtest_brief=1 --gtest_filter='$(VALGRIND_TESTS)'

# Bounded libFuzzer run of every target (clang; build-fuzz/), FUZZ_SECONDS each.
FUZZ_SECONDS ?= 45
fuzz: setup
	@tests/fuzz/run.sh $(FUZZ_SECONDS)

# The CI variant: seed 1 and fixed run counts (same verdict every time).
fuzz-ci: setup
	@FUZZ_DETERMINISTIC=1 FUZZ_NONGATING="polytope design" tests/fuzz/run.sh

test-hardening: test-asan test-valgrind fuzz

# Bit-identical outputs of the C API against another commit: make equivalence
# BASE=main (1e5 random cases and the fuzz corpus; a few minutes, not in CI).
BASE ?= main
equivalence:
	@bash tests/equivalence/run.sh $(BASE)

clean:
	rm -rf $(BUILD) $(ASAN_BUILD) build-fuzz build-equivalence reports/out
