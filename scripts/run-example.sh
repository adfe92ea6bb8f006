#!/usr/bin/env bash
# The main job (README.md): build vboxc, check every example scene, then compile the scaled
# push scene (examples/push_ci.py) to a native program, run it end to end, and draw its frames.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/prepare-build.sh
cmake --build "$BUILD_DIR" -j "$(nproc)" --target vboxc vboxplot
"$BUILD_DIR/bin/vboxc" --check examples/*.py
"$BUILD_DIR/bin/vboxc" examples/push_ci.py -o "$BUILD_DIR/push_ci"
"$BUILD_DIR/push_ci" --out "$BUILD_DIR/push_ci_data"
"$BUILD_DIR/bin/vboxplot" --dir "$BUILD_DIR/push_ci_data" --format png --dpi 150 \
  --major_locator 2000 --minor_locator 500
echo "outputs of the run (data, ParaView files, pictures): $BUILD_DIR/push_ci_data/"
