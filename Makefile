# Thin wrapper over CMake so that set-up is two commands (see README.md):
#   make run    installs what is missing, builds, runs the default case
#   make test   installs what is missing, builds, runs the default test suite
#   make sanitize   the default suite built with AddressSanitizer and UBSan (in build-asan)
#   make format     rewrites the C++ files to .clang-format (the test Format.TreeFollowsClangFormat checks)
# Everything here is also reachable with cmake/ctest directly.
BUILD ?= build
JOBS  ?= 2
CASE  ?= cases/slosh_box.toml
OUT   ?= output/$(basename $(notdir $(CASE)))
# The Python of the scripts (SLOSHWING_PYTHON, as the build and the sloshwing command take it).
PYTHON ?= $(or $(SLOSHWING_PYTHON),/usr/bin/python3)
# Default suite: everything but the runs labelled "slow" (those run with `make validation`).
CTEST_ARGS ?= -LE slow

.PHONY: all deps configure build run test validation sanitize bench format install clean

all: build

deps:
	bash core/scripts/install-deps.sh

configure: deps
	cmake --preset release -B $(BUILD)

build: configure
	cmake --build $(BUILD) -j $(JOBS)

run: build
	$(BUILD)/bin/sloshwing run $(CASE) --out $(OUT)

test: build
	ctest --test-dir $(BUILD) -j $(JOBS) --output-on-failure $(CTEST_ARGS)

validation: build
	ctest --test-dir $(BUILD) -j $(JOBS) --output-on-failure -L validation  # with validation-slow

sanitize: deps
	cmake --preset asan
	cmake --build --preset asan
	ctest --preset asan

bench: build
	cmake --build $(BUILD) --target benchmarks -j $(JOBS)
	for b in $(BUILD)/bin/*_bench; do echo "== $$b"; $$b; done
	echo "== tests/bench/sharing.py"; $(PYTHON) tests/bench/sharing.py --sloshwing $(BUILD)/bin/sloshwing
	echo "== tests/bench/dam_break_race.py"; $(PYTHON) tests/bench/dam_break_race.py --sloshwing $(BUILD)/bin/sloshwing
	echo "== tests/bench/time_to_answer.py"; $(PYTHON) tests/bench/time_to_answer.py --sloshwing $(BUILD)/bin/sloshwing
	echo "== tests/bench/speed_goals.py"; $(PYTHON) tests/bench/speed_goals.py --sloshwing $(BUILD)/bin/sloshwing --sph-bench $(BUILD)/bin/sph_bench

format: deps
	bash core/scripts/format.sh

install: build
	cmake --install $(BUILD) --prefix $(PREFIX)

clean:
	rm -rf $(BUILD)
