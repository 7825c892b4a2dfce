# SPDX-License-Identifier: MIT
# The README's commands. Each target bootstraps first, so a fresh Debian 12 machine needs nothing else.
BUILD_DIR ?= build
OUT_DIR   ?= out
JOBS      ?= $(shell nproc)

.PHONY: all bootstrap configure build run test bench clean

all: build

bootstrap:
	@scripts/bootstrap

configure: bootstrap
	@cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release >/dev/null

build: configure
	@cmake --build $(BUILD_DIR) -j $(JOBS)

# The main job: calibrate the rig from the rendered calibration scene, then survey the built-in
# default room (the thesis' lab) into $(OUT_DIR)/.
run: build
	@$(BUILD_DIR)/omnihouse survey --out $(OUT_DIR)

test: build
	@cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

bench: build
	@$(BUILD_DIR)/bench/omnihouse_bench

clean:
	@rm -rf $(BUILD_DIR) $(OUT_DIR)
