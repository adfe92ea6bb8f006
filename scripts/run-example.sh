#!/usr/bin/env bash
# The main job (README.md): build vboxc and check every example scene.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
BUILD_DIR="${BUILD_DIR:-build}"
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build "$BUILD_DIR" -j "$(nproc)" --target vboxc
"$BUILD_DIR/bin/vboxc" --check examples/*.py
