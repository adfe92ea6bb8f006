#!/usr/bin/env bash
# compile_times.sh: for every example, `vboxc x.py -o x` and `--run` start-up (check, Scene IR,
# lowering, O3, JIT, then the program's --help exits at once), median of 3, as elapsed (what
# an idle machine takes: the kernels compile on every core, docs/compiler.md "Parallel
# compilation") and as CPU seconds (user + system, summed over the compile threads); the
# executable's size and the shared libraries it names (DT_NEEDED; no libLLVM).
# Targets (issue 4): -o under 3 s, --run start-up under 1 s. Usage: compile_times.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/../.."
VBOXC="${1:-build}/bin/vboxc"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# "elapsed cpu" of a command, its output discarded; non-zero when it fails.
timed() { /usr/bin/time -f "%e %U %S" -o "$work/time" "$@" >/dev/null 2>&1 || return 1; awk '{ printf "%.2f %.2f\n", $1, $2 + $3 }' "$work/time"; }
median3() { sort -n | sed -n 2p; }

printf "%-18s %8s %8s %9s %9s %6s  %s\n" example "-o (s)" "CPU" "--run (s)" "CPU" "KB" "needs"
for script in examples/*.py; do
  name="$(basename "$script" .py)"
  if ! "$VBOXC" "$script" -o "$work/$name" >/dev/null 2>&1; then
    printf "%-18s %s\n" "$name" "not compiled: $("$VBOXC" "$script" -o "$work/$name" 2>&1 | grep -m1 -o 'error: .*')"
    continue
  fi
  read -r aot aotCpu < <(for i in 1 2 3; do timed "$VBOXC" "$script" -o "$work/$name"; done | median3)
  read -r jit jitCpu < <(for i in 1 2 3; do timed "$VBOXC" --run "$script" -- --help; done | median3)
  size=$(( $(stat -c %s "$work/$name") / 1024 ))
  needs=$(readelf -d "$work/$name" | awk -F'[][]' '/NEEDED/ { sub(/\.so.*/, "", $2); printf "%s ", $2 }')
  printf "%-18s %8s %8s %9s %9s %6d  %s\n" "$name" "$aot" "$aotCpu" "$jit" "$jitCpu" "$size" "$needs"
done
