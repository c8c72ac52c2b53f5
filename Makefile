# The two newcomer commands are `make demo` and `make test`; both install what they need.
BUILD_DIR ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release

.PHONY: setup configure build demo test bench clean

setup:
	bash scripts/setup.sh

configure: setup
	cmake -S . -B $(BUILD_DIR) $(CMAKE_FLAGS)

build: configure
	cmake --build $(BUILD_DIR) -j$(JOBS)

# The main job: the shipped DQN keeps the default scene's held-out satellite at r* (the
# default scene with position actuation, which the model was trained for).
demo: build
	$(BUILD_DIR)/bin/avt run scenes/examples/demo_dqn.json --agent dqn:assets/models/convnet_rgbd.avtdqn --seed 1 --out out/demo

test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j$(JOBS)

bench: build
	$(BUILD_DIR)/bin/avt bench

clean:
	rm -rf $(BUILD_DIR)
