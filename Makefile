# The two commands of the README:
#   make run   installs what is missing, builds, and runs the main job on built-in data
#              (the Lava World experiment of Section 4.2: Table 1, Figures 4-6)
#   make test  installs what is missing, builds, and runs the whole test suite
BUILD ?= build
JOBS ?= 2
# Debian's Python (numpy, pytest, PyTorch, POT from deps.sh), not a python3
# that happens to be first on PATH
PYTHON ?= /usr/bin/python3
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release -DPSD_WERROR=ON -DPython3_EXECUTABLE=$(PYTHON)

.PHONY: deps build run test bench clean

deps:
	bash scripts/deps.sh

build: deps
	cmake -S . -B $(BUILD) -G Ninja $(CMAKE_FLAGS)
	cmake --build $(BUILD) -j $(JOBS)

run: build
	$(BUILD)/bin/psd reproduce lava-world

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

bench: build
	$(BUILD)/bin/psd_bench --benchmark_min_time=1

clean:
	rm -rf $(BUILD)
