# The project's commands. Each target first runs the idempotent set-up
# (Debian packages, .venv, libtendon built into it), so on a fresh Debian 12
# machine `make report` and `make test` are all there is to type.
.PHONY: setup report test test-cpp test-python bench bench-map bench-design bench-sweep clean

BUILD ?= build
PY := .venv/bin/python

setup:
	@bash libtendon/scripts/setup.sh

# The main job: the analysis of the paper's Example 2.
report: setup
	@.venv/bin/tendon analyze paper_example2

$(BUILD)/build.ninja: CMakeLists.txt tests/CMakeLists.txt
	@cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null

test-cpp: setup $(BUILD)/build.ninja
	@cmake --build $(BUILD) >/dev/null
	@cd $(BUILD) && ctest --output-on-failure

test-python: setup
	@$(PY) -m pytest -q

test: test-cpp test-python

bench: setup $(BUILD)/build.ninja
	@cmake --build $(BUILD) >/dev/null
	@$(PY) tests/bench/bench_polytope.py

# Sweep throughput on a local Dask cluster of 1 and 2 workers (issue 6).
bench-sweep: setup
	@$(PY) tests/bench/bench_sweep.py

# Workspace-map throughput vs a hand-written loop, k = 1e3..1e7, 1 vs 2 threads
# (BENCH_MAX_K=1000000 for a quicker run). Build type Release, as $(BUILD).
BENCH_MAX_K ?= 10000000
bench-map: $(BUILD)/build.ninja
	@cmake --build $(BUILD) --target bench_map -j2 >/dev/null
	@$(BUILD)/bench_map $(BENCH_MAX_K)

# Solve times of the Ipopt / NLopt design tools on the paper's examples.
bench-design: setup
	@$(PY) tests/bench/bench_design.py

clean:
	rm -rf $(BUILD) reports/out
