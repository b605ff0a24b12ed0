# The two commands of the README:
#   make run   installs what the psd binary needs (scripts/deps.sh run), builds it
#              alone, and runs the main job on built-in data (the Lava World
#              experiment of Section 4.2: Table 1, Figures 4-6)
#   make test  installs what is missing, builds, and runs the whole test suite:
#              ctest in build/, then the unit tests under ASan + UBSan
#              (make sanitize, build-asan/) and the fuzzers of every file reader,
#              $(FUZZ_SECONDS) s in all (make fuzz, build-fuzz/, scripts/fuzz.sh)
BUILD ?= build
JOBS ?= 2
# Debian's Python (numpy, pytest, PyTorch, POT from deps.sh), not a python3
# that happens to be first on PATH
PYTHON ?= /usr/bin/python3
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release -DPSD_WERROR=ON -DPython3_EXECUTABLE=$(PYTHON)

SAN_BUILD ?= build-asan
FUZZ_BUILD ?= build-fuzz
FUZZ_SECONDS ?= 60
# the unit tests that run under the sanitizers: the numerical core (sample
# sets, transport, dominance, CSV, statistics). The policy and experiment suites train
# networks and would take most of CI's time there. -Werror is off in that
# build only: GCC's uninitialized-use warnings fire inside Eigen's AVX-512
# intrinsics under ASan (false positives; the normal build keeps -Werror).
# Both sanitizer builds are built without MPI, which also keeps the
# one-process build (a machine without OpenMPI) compiling and tested.
SAN_TESTS ?= core_test ot_test dominance_test io_test stats_test

# make run's build: the psd binary alone, without the test suite, the
# benchmarks and the Python module (make build turns them on again in the same
# folder; the libraries already compiled are reused)
RUN_FLAGS ?= -DCMAKE_BUILD_TYPE=Release -DPSD_WERROR=ON -DPSD_BUILD_TESTS=OFF -DPSD_BUILD_BENCH=OFF -DPSD_BUILD_PYTHON=OFF \
  -DCMAKE_POSITION_INDEPENDENT_CODE=ON

.PHONY: deps deps-run build build-psd run test unit-test sanitize fuzz bench clean

deps:
	bash scripts/deps.sh

deps-run:
	bash scripts/deps.sh run

build: deps
	cmake -S . -B $(BUILD) -G Ninja $(CMAKE_FLAGS) -DPSD_BUILD_TESTS=ON -DPSD_BUILD_BENCH=ON -DPSD_BUILD_PYTHON=ON
	cmake --build $(BUILD) -j $(JOBS)

build-psd: deps-run
	cmake -S . -B $(BUILD) -G Ninja $(RUN_FLAGS)
	cmake --build $(BUILD) -j $(JOBS) --target psd

run: build-psd
	$(BUILD)/bin/psd reproduce lava-world

test: unit-test sanitize fuzz

unit-test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

sanitize: deps
	cmake -S . -B $(SAN_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPSD_WERROR=OFF \
	  -DPSD_SANITIZE=address,undefined -DPSD_BUILD_PYTHON=OFF -DPSD_BUILD_BENCH=OFF -DPSD_WITH_MPI=OFF
	cmake --build $(SAN_BUILD) -j $(JOBS) --target $(SAN_TESTS)
	for t in $(SAN_TESTS); do echo "== $$t (ASan + UBSan)"; $(SAN_BUILD)/tests/$$t --gtest_brief=1 || exit 1; done

fuzz: deps
	CC=clang-14 CXX=clang++-14 cmake -S . -B $(FUZZ_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DPSD_FUZZ=ON -DPSD_SANITIZE=address,undefined -DPSD_BUILD_PYTHON=OFF -DPSD_BUILD_TESTS=OFF -DPSD_BUILD_BENCH=OFF -DPSD_WITH_MPI=OFF
	cmake --build $(FUZZ_BUILD) -j $(JOBS) --target psd_fuzzers
	bash scripts/fuzz.sh $(FUZZ_BUILD) $(FUZZ_SECONDS)

bench: build
	$(BUILD)/bin/psd_bench --benchmark_min_time=1

clean:
	rm -rf $(BUILD) $(SAN_BUILD) $(FUZZ_BUILD)
