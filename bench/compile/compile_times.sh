#!/usr/bin/env bash
# compile_times.sh: wall time of `vboxc x.py -o x` and of `--run` start-up (check, Scene IR,
# lowering, O3, JIT, then the program's --help exits at once) for every example, median of 3.
# Targets (issue 4): -o under 3 s, --run start-up under 1 s. Usage: compile_times.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/../.."
VBOXC="${1:-build}/bin/vboxc"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

median3() { sort -n | sed -n 2p; }
seconds() { local s e; s=$(date +%s.%N); "$@" >/dev/null 2>&1 || return 1; e=$(date +%s.%N); echo "$e - $s" | bc; }

printf "%-20s %10s %10s %10s\n" example "-o (s)" "--run (s)" "size (KB)"
for script in examples/*.py; do
  name="$(basename "$script" .py)"
  if ! "$VBOXC" "$script" -o "$work/$name" >/dev/null 2>&1; then
    printf "%-20s %10s\n" "$name" "not compiled: $("$VBOXC" "$script" -o "$work/$name" 2>&1 | grep -m1 -o 'error: .*')"
    continue
  fi
  aot=$(for i in 1 2 3; do seconds "$VBOXC" "$script" -o "$work/$name"; done | median3)
  jit=$(for i in 1 2 3; do seconds "$VBOXC" --run "$script" -- --help; done | median3)
  size=$(( $(stat -c %s "$work/$name") / 1024 ))
  printf "%-20s %10.2f %10.2f %10d\n" "$name" "$aot" "$jit" "$size"
done
