# The two commands of the README: `make demo` and `make test`. Both install what they need.
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=
CCACHE := $(shell command -v ccache 2>/dev/null)
ifneq ($(CCACHE),)
  LAUNCHER := -DCMAKE_CXX_COMPILER_LAUNCHER=ccache
endif
PY := /usr/bin/python3
# ccache caches compiles that use the precompiled <Eigen/Geometry> (CMakeLists.txt, TCC_PCH)
# only with this sloppiness; it replaces the one in ccache's own configuration.
BUILD_ENV := CCACHE_SLOPPINESS=pch_defines,time_macros
FUZZ_SECONDS ?= 180

.PHONY: all setup build test demo golden-update sanitize fuzz bench format tidy clean

all: build

setup:
	@scripts/setup.sh

$(BUILD)/build.ninja:
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release $(LAUNCHER) $(CMAKE_FLAGS)

build: $(BUILD)/build.ninja
	@$(BUILD_ENV) cmake --build $(BUILD) -j $(JOBS)

# Everything through CTest; its summary line is the last thing printed.
test: setup
	@$(MAKE) --no-print-directory build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

demo: setup
	@$(MAKE) --no-print-directory build
	@scripts/demo.sh $(BUILD)/bin

# Rewrites golden/ from the current outputs; review the diff like code.
golden-update: build
	@$(PY) tests/scripts/run_golden.py --tcc $(BUILD)/bin/tcc --root . --update

sanitize: setup
	@cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTCC_SANITIZE=ON -DTCC_BENCH=OFF $(LAUNCHER)
	@$(BUILD_ENV) cmake --build build-asan -j $(JOBS)
	@cd build-asan && TCC_SANITIZED=1 ASAN_OPTIONS=detect_leaks=1 \
	  LSAN_OPTIONS=suppressions=$(CURDIR)/tests/sanitizer/lsan.supp:print_suppressions=0 UBSAN_OPTIONS=print_stacktrace=1 \
	  ctest --output-on-failure -j $(JOBS)

fuzz: setup
	@cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTCC_FUZZ=ON -DTCC_TESTS=OFF \
	  -DCMAKE_CXX_COMPILER=clang++-14 $(LAUNCHER)
	@$(BUILD_ENV) cmake --build build-fuzz -j $(JOBS)
	@tests/fuzz/run.sh build-fuzz/bin $(FUZZ_SECONDS)

bench: setup
	@$(MAKE) --no-print-directory build
	@$(PY) bench/run.py --bin $(BUILD)/bin

# The files `make test` checks (tests/scripts/check_format.py): tracked and new .cpp/.h files.
format:
	@$(PY) tests/scripts/check_format.py --root . --fix

tidy: $(BUILD)/build.ninja
	@git ls-files 'lib/*.cpp' 'tools/*.cpp' | xargs clang-tidy -p $(BUILD) --quiet

clean:
	rm -rf $(BUILD) build-asan build-fuzz
