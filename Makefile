# The two newcomer commands are `make demo` and `make test`; both install what they need.
BUILD_DIR ?= build
JOBS ?= $(shell nproc)
# Warnings are errors in first-party code (CMakeLists.txt, AVT_WERROR): CI runs `make test`.
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release -DAVT_WERROR=ON

.PHONY: setup setup-demo configure configure-demo build build-demo demo test test-sanitize fuzz bench clean

setup:
	bash scripts/setup.sh

# The demo needs neither the test tools (Xvfb, xdotool) nor Slurm.
setup-demo:
	bash scripts/setup.sh --demo

configure: setup
	cmake -S . -B $(BUILD_DIR) $(CMAKE_FLAGS)

configure-demo: setup-demo
	cmake -S . -B $(BUILD_DIR) $(CMAKE_FLAGS)

build: configure
	cmake --build $(BUILD_DIR) -j$(JOBS)

# Only the avt binary and the LibTorch module it opens for the DQN; no tests.
build-demo: configure-demo
	cmake --build $(BUILD_DIR) -j$(JOBS) --target avt avt_torch

# The main job: the shipped DQN keeps the default scene's held-out satellite at r* (the
# default scene with position actuation, which the model was trained for).
demo: build-demo
	$(BUILD_DIR)/bin/avt run scenes/examples/demo_dqn.json --agent dqn:assets/models/convnet_rgbd_ensemble.json --seed 1 --out out/demo

# The whole suite, then the engine and agent tests again under ASan and UBSan (clang, in
# build-sanitize) and a 60 s smoke of every fuzzer (scripts/sanitize.sh).
test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j$(JOBS)
	JOBS=$(JOBS) bash scripts/sanitize.sh core

# Every test module under ASan and UBSan.
test-sanitize: setup
	JOBS=$(JOBS) bash scripts/sanitize.sh all

# Each fuzzer for FUZZ_SECONDS (default 600) over its seed corpus (tests/fuzz).
FUZZ_SECONDS ?= 600
fuzz: setup
	JOBS=$(JOBS) bash scripts/sanitize.sh build-only
	bash scripts/fuzz.sh build-sanitize $(FUZZ_SECONDS)

bench: build
	$(BUILD_DIR)/bin/avt bench

clean:
	rm -rf $(BUILD_DIR) build-sanitize build-sanitize.configure.log
