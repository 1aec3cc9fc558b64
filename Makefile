# The README's two set-up commands: `make demo` and `make test`. Both install what they need.
BUILD_DIR ?= build
BUILD_TYPE ?= RelWithDebInfo
JOBS ?= 2
# ccache keys on paths relative to the checkout (and not on the build directory), so a fresh
# clone on the same machine (CI's) reuses what an earlier build compiled.
export CCACHE_BASEDIR ?= $(CURDIR)
export CCACHE_NOHASHDIR ?= 1

.PHONY: deps configure build test demo bench fuzz format clean

deps:
	bash deploy/install-deps.sh

configure: deps
	cmake -S . -B $(BUILD_DIR) -G Ninja -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) \
	  -DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache

build: configure
	cmake --build $(BUILD_DIR) -j$(JOBS)

test: build
	ctest --test-dir $(BUILD_DIR) --output-on-failure -j$(JOBS)

demo: build
	bash tools/demo.sh $(BUILD_DIR)

bench: build
	bash deploy/install-deps.sh --bench
	bash bench/run.sh $(BUILD_DIR)

# libFuzzer targets of every reader, built with clang in build-fuzz, FUZZ_SECONDS each.
FUZZ_SECONDS ?= 60
fuzz: deps
	cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSCANFORGE_FUZZ=ON \
	  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_CXX_COMPILER_LAUNCHER=ccache
	cmake --build build-fuzz -j$(JOBS) --target e57_fuzz las_fuzz ply_fuzz pcd_fuzz ptx_fuzz xyz_fuzz \
	  flatness_input_fuzz
	bash tests/fuzz/run_fuzzers.sh build-fuzz $(FUZZ_SECONDS)

format:
	git ls-files '*.cc' '*.h' | xargs clang-format -i

clean:
	rm -rf $(BUILD_DIR)
