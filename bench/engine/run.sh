#!/usr/bin/env bash
# Engine benchmark (issue 3 "Speed"; results in docs/performance.md): the push-like scene of
# tools/vboxsim on 1 and 2 threads, the same lattice in LAMMPS (push.lmp) on 1 and 2 MPI
# ranks, and the scaling of vboxsim from 10^4 to 10^6 particles.
# Usage: bench/engine/run.sh [BUILD_DIR]   (SETTLE, PUSH, SCALING=0 to skip, WAIT=passive|active)
set -euo pipefail
cd "$(dirname "$0")/../.."
BUILD="${1:-build}"
SETTLE="${SETTLE:-4000}"
PUSH="${PUSH:-2000}"
SCALING="${SCALING:-1}"
export OMP_WAIT_POLICY="${WAIT:-passive}"
cmake --build "$BUILD" --target vboxsim >/dev/null
SIM="$BUILD/bin/vboxsim"
TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT

echo "# machine: $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg), OMP_WAIT_POLICY=$OMP_WAIT_POLICY"
echo "## vboxsim push-like scene (10,000 particles), $SETTLE settling + $PUSH push steps"
for t in 1 2; do
  "$SIM" --threads "$t" --settle "$SETTLE" --push "$PUSH" --json
done

if command -v lmp >/dev/null; then
  echo "## LAMMPS (pair granular hertz/material + mindlin, unbonded), same lattice"
  "$SIM" --lammps-data "$TMP/push.data"
  for np in 1 2; do
    (cd "$TMP" && mpirun --allow-run-as-root --oversubscribe -np "$np" lmp -in "$OLDPWD/bench/engine/push.lmp" \
        -var data "$TMP/push.data" -var width 41415 -var settle "$SETTLE" -var push "$PUSH" \
        -log none -screen "$TMP/lmp$np.txt" >/dev/null)
    # Loop time (wall) and "%CPU use" per run: pss by wall clock and by CPU time used.
    awk -v np="$np" '
      /^Loop time/ { n++; wall = $4; steps = $9; atoms = $12 }
      /CPU use with/ { cpu = $1; sub("%", "", cpu);
        printf("{\"lammps_ranks\": %d, \"phase\": \"%s\", \"steps\": %d, \"pss\": %.0f, \"wall_s\": %.3f, \"cpu_s\": %.3f}\n",
               np, n == 1 ? "settle" : "push", steps, atoms * steps / wall, wall, wall * np * cpu / 100) }' "$TMP/lmp$np.txt"
  done
fi

if [ "$SCALING" != 0 ]; then
  echo "## scaling (200 settling + 100 push steps from the lattice), 2 threads"
  for shape in "250 40" "1000 100" "2500 400"; do
    set -- $shape
    "$SIM" --threads 2 --columns "$1" --rows "$2" --settle 200 --push 100 --json
  done
fi
