#!/usr/bin/env bash
# specialised_speed.sh: CPU seconds and particle-steps per CPU-second of every run phase, the
# specialised program against --no-specialize (the runtime's generic reference kernels), as
# alternating runs on 1 thread. Scenes: bench/compile/push_10k.py in full (the compiled twin
# of bench/engine's vboxsim scene: settling without bonds, pushing with bonds) and every
# example up to its first run longer than CAP steps or TRAVEL m (shorten, below), with no
# PRINT/PS/VTK/SAV files, so the phases time the step loop rather than the writers.
# CPU time, not the wall clock: on the shared 2-core machine the wall clock mostly measures
# the others' load. Prints one line per phase (best and median
# CPU time of each build over the repeats) and the total per scene. A quicker scene of the
# same kind is bench/compile/push_like.py (1,603 particles): pass it as SCENE.
# Every run is pinned to one CPU (PIN_CPU, default 0; PIN_CPU= to not pin): the two vCPUs of
# a VM can differ in speed by a quarter, and an unpinned best-of-N compares vCPUs, not builds
# (docs/performance.md "The host changed").
# Usage: [PIN_CPU=N] specialised_speed.sh [BUILD_DIR] [REPEATS] [CAP] [TRAVEL] [SCENE...]
set -euo pipefail
cd "$(dirname "$0")/../.."
VBOXC="$(realpath "${1:-build}")/bin/vboxc"
REPEATS="${2:-2}"
CAP="${3:-500}"
TRAVEL="${4:-30.0}"
shift $(( $# < 4 ? $# : 4 ))
PIN=()
if [ -n "${PIN_CPU-0}" ] && command -v taskset >/dev/null; then PIN=(taskset -c "${PIN_CPU-0}"); fi
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cp examples/*.dat examples/*.sav "$work/" 2>/dev/null || true

# The shortened copy of an example (RES/LOAD files sit beside it in $work): the script as it
# is up to the first run it must cut, which runs CAP steps (a CYC) or TRAVEL m of wall travel
# (an IMPLE), and then STOP. So every timed step is a step of the real run: cutting a settling
# CYC and going on would bond and push a pack still falling (extens_rigid: particles at
# hundreds of m/s, deep contacts, particles leaving the box). PRINT/PS/VTK/SAV files are
# dropped (blank lines, so phases keep their script lines).
shorten() {
  awk -v cap="$CAP" -v travel="$TRAVEL" '
    { line = tolower($0) }
    line ~ /^[ \t]*set[ \t]+(print|ps|vtk|save?)[ \t]/ { print ""; next }
    line ~ /^[ \t]*cyc[ \t]+[0-9]+/ {
      match(line, /[0-9]+/); steps = substr(line, RSTART, RLENGTH) + 0
      if (steps > cap) { print "CYC " cap; print "STOP"; exit }
      print; next
    }
    line ~ /^[ \t]*imple[ \t]/ {
      gsub(/[ \t]+(save|print|ps|vtk)[ \t]+[0-9.]+/, "", line)
      cut = 0
      for (axis = 0; axis < 2; ++axis) {
        key = axis ? "ymove" : "xmove"
        if (!match(line, key "[ \t]+-?[0-9.]+")) continue
        value = substr(line, RSTART, RLENGTH); sub(key "[ \t]+", "", value)
        if (value + 0 > travel || value + 0 < -travel) {
          line = substr(line, 1, RSTART - 1) key " " (value < 0 ? -travel : travel) substr(line, RSTART + RLENGTH)
          cut = 1
        }
      }
      print line
      if (cut) { print "STOP"; exit }
      next
    }
    { print }' "$1"
}

# "line cpu particle-steps" per phase of one run (a run the guard stops counts up to there).
phases() {
  { "${PIN[@]}" "$@" -j 1 --out "$work/out" 2>/dev/null || true; } | sed -nE 's/^.*:([0-9]+): ([0-9]+) steps of ([0-9]+) particles in [0-9.]+ s \(CPU ([0-9.]+) s\).*/\1 \4 \2 \3/p' |
    awk '{ printf "%s %s %.0f\n", $1, $2, $3 * $4 }'
}

# Best (smallest) and median CPU time of each phase over the repeats: "line best median steps".
stats() {
  sort -k1,1n -k2,2g "$1" | awk '{ k = $1; v[k, ++n[k]] = $2; s[k] = $3 }
    END { for (k in n) { m = n[k] % 2 ? v[k, (n[k] + 1) / 2] : (v[k, n[k] / 2] + v[k, n[k] / 2 + 1]) / 2
                         print k, v[k, 1], m, s[k] } }' | sort
}

scenes=("$@")
[ ${#scenes[@]} -gt 0 ] || scenes=(bench/compile/push_10k.py examples/*.py)
for script in "${scenes[@]}"; do
  name="$(basename "$script" .py)"
  if [[ "$script" == examples/* ]]; then shorten "$script" > "$work/$name.py"; else cp "$script" "$work/$name.py"; fi
  "$VBOXC" "$work/$name.py" -o "$work/spec" 2>/dev/null || { echo "== $name: not compiled"; continue; }
  "$VBOXC" --no-specialize "$work/$name.py" -o "$work/ref" 2>/dev/null
  : > "$work/spec.txt"; : > "$work/ref.txt"
  for ((r = 0; r < REPEATS; ++r)); do
    phases "$work/spec" >> "$work/spec.txt"
    phases "$work/ref" >> "$work/ref.txt"
  done
  echo "== $name (line: specialised CPU s / reference CPU s = ratio, best and median of $REPEATS; M particle-steps per CPU-s of the best)"
  join <(stats "$work/spec.txt") <(stats "$work/ref.txt") |
    sort -n | awk '{ r = ($5 > 0 && $2 > 0) ? $5 / $2 : 0; q = ($6 > 0 && $3 > 0) ? $6 / $3 : 0
                     s += $2; t += $5; sm += $3; tm += $6
                     a = ($2 > 0) ? $4 / $2 / 1e6 : 0; b = ($5 > 0) ? $4 / $5 / 1e6 : 0
                     printf "  line %-4s best %7.3f / %7.3f = %5.2fx   median %7.3f / %7.3f = %5.2fx   %6.2f / %6.2f M\n", $1, $2, $5, r, $3, $6, q, a, b }
               END { if (s > 0) printf "  total     best %7.3f / %7.3f = %5.2fx   median %7.3f / %7.3f = %5.2fx\n", s, t, t / s, sm, tm, tm / sm }'
done
