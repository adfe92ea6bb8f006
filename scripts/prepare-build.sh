#!/usr/bin/env bash
# Sourced by test.sh and run-example.sh: install what is missing, then configure the build
# tree in $BUILD_DIR (default build/). Callers build the targets they need.
bash scripts/setup.sh
BUILD_DIR="${BUILD_DIR:-build}"
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release
