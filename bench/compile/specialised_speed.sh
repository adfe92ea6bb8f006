#!/usr/bin/env bash
# specialised_speed.sh: particle-steps per second of each run phase, specialised program
# against --no-specialize (the runtime's generic reference kernels), on a push-like scene
# (Hertz, sphere masses, settling without bonds, then pushing with bonds).
# Usage: specialised_speed.sh [BUILD_DIR] [THREADS]
set -euo pipefail
cd "$(dirname "$0")/../.."
VBOXC="${1:-build}/bin/vboxc"
THREADS="${2:-1}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
"$VBOXC" bench/compile/push_like.py -o "$work/spec" 2>/dev/null
"$VBOXC" --no-specialize bench/compile/push_like.py -o "$work/ref" 2>/dev/null
for build in spec ref; do
  echo "== $build (-j $THREADS)"
  "$work/$build" -j "$THREADS" --out "$work/out_$build" | grep 'particle-steps/s'
done
