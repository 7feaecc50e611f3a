# The project's commands. Each target first runs the idempotent set-up
# (Debian packages, .venv, libtendon built into it), so on a fresh Debian 12
# machine `make report` and `make test` are all there is to type.
.PHONY: setup report review nightly test test-cpp test-python bench clean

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

clean:
	rm -rf $(BUILD) reports/out
