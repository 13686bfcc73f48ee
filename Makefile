# Thin front end over CMake. `make test` and `make demo` are the two commands a new user needs.
JOBS   ?= $(shell nproc 2>/dev/null || echo 2)
BUILD  ?= build
SUSANO := $(BUILD)/bin/susano

.PHONY: all deps configure build test demo bench format asan asan-test clean

all: build

deps:
	@scripts/install-deps

configure:
	@cmake --preset release >/dev/null

build: configure
	@cmake --build --preset release -j $(JOBS)

test: deps build
	@ctest --preset release -j $(JOBS)

demo: deps build
	@scripts/demo $(SUSANO)

bench: deps build
	@scripts/bench $(BUILD)

format:
	@git ls-files '*.h' '*.cpp' | xargs clang-format -i

# The test suites under AddressSanitizer and UndefinedBehaviorSanitizer (build-asan/).
asan-test: deps
	@cmake --preset asan >/dev/null
	@cmake --build --preset asan -j $(JOBS)
	@ctest --preset asan -j $(JOBS)

clean:
	@rm -rf build build-debug build-asan out
