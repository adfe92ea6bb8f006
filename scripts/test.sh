#!/usr/bin/env bash
# The test command (README.md, .ci/run): install what is missing, build, run every test.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/prepare-build.sh
cmake --build "$BUILD_DIR" -j "$(nproc)"
# The tests run side by side on every core: OpenMP threads must not spin (docs/performance.md).
export OMP_WAIT_POLICY="${OMP_WAIT_POLICY:-passive}"
ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$(nproc)"
