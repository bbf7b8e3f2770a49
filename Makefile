# Thin wrapper over CMake. On a fresh Debian 12 machine `make run` and `make test` install
# the missing Debian packages first (scripts/install_deps.sh, idempotent).
#
#   make            build (Release; -O3 -march=native locally, portable and -Werror in CI)
#   make run        build otmsoil only and run the default scene, the seismic embankment
#                   (SCENE=input/xyz.json for another)
#   make test       all tests (unit + coarse physics), via ctest
#   make bench      Google Benchmark figures (ns per point-step, per phase, 1 and 2 threads)
#   make scaling    the SCENE on 1 and 2 threads: wall time,
#                   speedup, efficiency, identical probes
#   make validate   validation runs and plots under validation/ (within 30 minutes)
#   make validate-full  the same plus the long runs (fine sweeps, resolved boundary layers)
#   make sanitize   unit tests under AddressSanitizer + UBSan (Debug)

BUILD ?= build
SCENE ?= input/embankment.json
ifeq ($(CI),true)
  CMAKE_FLAGS ?= -DOTMSOIL_NATIVE=OFF -DOTMSOIL_WERROR=ON
else
  CMAKE_FLAGS ?= -DOTMSOIL_NATIVE=ON
endif
CTEST_JOBS ?= 2

.PHONY: all deps configure build run test bench scaling validate validate-full sanitize format clean

all: build

deps:
	@scripts/install_deps.sh

$(BUILD)/build.ninja:
	@scripts/install_deps.sh
	cmake -S . -B $(BUILD) -G Ninja $(CMAKE_FLAGS)

configure: $(BUILD)/build.ninja

build: configure
	cmake --build $(BUILD)

run: configure
	cmake --build $(BUILD) --target otmsoil
	$(BUILD)/bin/otmsoil run $(SCENE)

test: build
	ctest --test-dir $(BUILD) --output-on-failure -j $(CTEST_JOBS) --timeout 900

bench: build
	validation/bench.sh $(BUILD)

scaling: build
	validation/scaling.sh $(BUILD) $(SCENE)

validate: build
	validation/run_validation.sh $(BUILD) validate

validate-full: build
	@start=$$(date +%s); validation/run_validation.sh $(BUILD) full; rc=$$?; \
	  echo "validate-full: $$(( $$(date +%s) - start )) s"; exit $$rc

sanitize:
	@scripts/install_deps.sh
	cmake -S . -B build-sanitize -G Ninja -DCMAKE_BUILD_TYPE=Debug -DOTMSOIL_SANITIZE=ON \
	  -DOTMSOIL_BUILD_BENCH=OFF $(if $(filter true,$(CI)),-DOTMSOIL_WERROR=ON,)
	cmake --build build-sanitize --target otmsoil_unit_tests otmsoil
	ctest --test-dir build-sanitize --output-on-failure -L unit -j $(CTEST_JOBS)

format:
	clang-format -i $$(git ls-files '*.cpp' '*.hpp')

clean:
	rm -rf $(BUILD) build-sanitize
