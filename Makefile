# Shoal: the two commands are `make run` and `make test`; both install what is missing first.
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE := .venv/bin/cmake
CTEST := .venv/bin/ctest
CMAKE_FLAGS ?=
RUN_DIR ?= runs/PistonWaves
RUN_TIME ?= 16

.PHONY: setup configure build run run-dambreak test test-all bench docs clean

setup:
	@tools/setup.sh

$(BUILD)/CMakeCache.txt: | setup
	$(CMAKE) -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

configure: setup $(BUILD)/CMakeCache.txt

build: configure
	$(CMAKE) --build $(BUILD) -j $(JOBS)

# The main job: piston waves at dp = 0.03 (H/dp = 5) for 16 s (about 6 minutes on 2 cores), then the
# gauges against second-order Stokes theory.
run: build
	$(BUILD)/shoal run cases/PistonWaves.xml -o $(RUN_DIR) --set TimeMax=$(RUN_TIME)
	.venv/bin/python3 tools/waves.py $(RUN_DIR) --plot $(RUN_DIR)/waves.png

run-dambreak: build
	$(BUILD)/shoal run cases/DamBreak2D.xml -o runs/DamBreak2D
	.venv/bin/python3 tools/dambreak_front.py runs/DamBreak2D --plot runs/DamBreak2D/front.png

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
