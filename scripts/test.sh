#!/usr/bin/env bash
# The test command (README.md, .ci/run): install what is missing, build, run every test.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/prepare-build.sh
cmake --build "$BUILD_DIR" -j "$(nproc)"
ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$(nproc)"
