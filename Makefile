# Shoal: the two commands are `make run` and `make test`; both install what is missing first.
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE := .venv/bin/cmake
CTEST := .venv/bin/ctest
CMAKE_FLAGS ?=
RUN_DIR ?= runs/DamBreak2D

.PHONY: setup configure build run test test-all bench docs clean

setup:
	@tools/setup.sh

$(BUILD)/CMakeCache.txt: | setup
	$(CMAKE) -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

configure: setup $(BUILD)/CMakeCache.txt

build: configure
	$(CMAKE) --build $(BUILD) -j $(JOBS)

# The main job: until the waves issue lands this is the 2D dam break, compared with Koshizuka & Oka.
run: build
	$(BUILD)/shoal run cases/DamBreak2D.xml -o $(RUN_DIR)
	.venv/bin/python3 tools/dambreak_front.py $(RUN_DIR)

# Everything but the `slow` and `cuda` labels (what CI runs).
test: build
	cd $(BUILD) && OMP_NUM_THREADS=2 ../$(CTEST) --output-on-failure -LE "slow|cuda" -j 1

test-all: build
	cd $(BUILD) && ../$(CTEST) --output-on-failure

bench: build
	OMP_NUM_THREADS=2 $(BUILD)/bench/bench_forces

docs: build
	{ cat docs/xml-elements.md; echo "## Parameters"; echo; $(BUILD)/shoal params --markdown; } > docs/xml-reference.md

clean:
	rm -rf $(BUILD)
