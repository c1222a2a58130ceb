# Thin wrapper around CMake: `make demo` and `make test` work on a fresh Debian 12 machine.
BUILD_DIR ?= build
BUILD_TYPE ?= Release
# make test's second build: the same tests under ASan + UBSan (docs/testing.md).
SANITIZE_BUILD_DIR ?= build-asan
JOBS ?= $(shell nproc)
# make fuzz's build: clang, libFuzzer, ASan + UBSan, only the fuzz targets (docs/fuzzing.md).
FUZZ_BUILD_DIR ?= build-fuzz
# Executions per target, a time limit per target (0: none), and the targets (default: all).
FUZZ_RUNS ?= 10000000
FUZZ_SECONDS ?= 0
FUZZ_TARGETS ?=

.PHONY: all deps configure build test configure-sanitize build-sanitize test-sanitize demo bench \
        fuzz format clean

all: build

deps:
	@./scripts/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) >/dev/null

build: configure
	@cmake --build $(BUILD_DIR) -j $(JOBS)

# Every test in the normal build, then every test again in the sanitizer build.
test: build
	@cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)
	@$(MAKE) --no-print-directory test-sanitize

configure-sanitize: deps
	@cmake -S . -B $(SANITIZE_BUILD_DIR) -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) -DVSSS_SANITIZE=ON >/dev/null

build-sanitize: configure-sanitize
	@cmake --build $(SANITIZE_BUILD_DIR) -j $(JOBS)

test-sanitize: build-sanitize
	@cd $(SANITIZE_BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

# Each fuzz target run long, one after the other: new corpus and crash inputs under
# $(FUZZ_BUILD_DIR)/fuzz-work (scripts/fuzz.sh), never in the committed fuzz/corpus.
fuzz:
	@./scripts/install-deps.sh --fuzz
	@cmake -S . -B $(FUZZ_BUILD_DIR) -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) \
	  -DVSSS_FUZZ=ON >/dev/null
	@cmake --build $(FUZZ_BUILD_DIR) -j $(JOBS)
	@FUZZ_RUNS=$(FUZZ_RUNS) FUZZ_SECONDS=$(FUZZ_SECONDS) ./scripts/fuzz.sh $(FUZZ_BUILD_DIR) $(FUZZ_TARGETS)

demo: build
	@./scripts/demo.sh $(BUILD_DIR)

bench: build
	@$(BUILD_DIR)/bench/vsss_benchmarks

format:
	@git ls-files '*.cpp' '*.h' | xargs clang-format -i

clean:
	@rm -rf $(BUILD_DIR) $(SANITIZE_BUILD_DIR) $(FUZZ_BUILD_DIR)
