#!/usr/bin/env bash
# Interleaved A/B of two builds on the bonded push (docs/performance.md "Chunks placed by
# work"): runs A and B alternately ROUNDS times each on THREADS threads and prints every run,
# then per binary the median and the best push rate (particle-steps per wall second) and the
# lowest push CPU time. On a shared machine only alternating pairs compare: the others' load
# moves both alike, and it only ever adds time, so the best runs are the steadiest figure.
# A and B are either two vboxsim binaries (settle 4,000 + push 2,000 steps) or two programs of
# bench/compile/push_10k.py made by `vboxc -o` (its IMPLE phase is the push).
# Usage: bench/engine/ab_push.sh A B [ROUNDS=6] [THREADS=2]
set -euo pipefail
A="$1"; B="$2"; ROUNDS="${3:-6}"; THREADS="${4:-2}"
OUT="$(mktemp -d)"; trap 'rm -rf "$OUT"' EXIT

# One run: "PUSH_RATE PUSH_CPU_S SETTLE_RATE" on stdout.
run() {
  local bin="$1" help
  help="$("$bin" --help 2>&1 || true)"
  if [[ $help == *--settle* ]]; then
    "$bin" --threads "$THREADS" --settle 4000 --push 2000 --json 2>/dev/null | head -1 |
      python3 -c 'import json,sys; r=json.load(sys.stdin); print(r["push_pss"], r["push_cpu_s"], r["settle_pss"])'
  else
    "$bin" -j "$THREADS" --out "$OUT" 2>/dev/null | python3 -c '
import re, sys
rows = [l for l in sys.stdin if " steps of " in l]
rate = lambda l: float(re.search(r"s\), ([0-9.e+]+) particle-steps/s", l).group(1))
cpu = lambda l: float(re.search(r"\(CPU ([0-9.]+) s\)", l).group(1))
print(rate(rows[-1]), cpu(rows[-1]), rate(rows[0]))'
  fi
}

for ((k = 1; k <= ROUNDS; ++k)); do
  for side in A B; do
    bin="$A"; [[ $side == B ]] && bin="$B"
    read -r push cpu settle < <(run "$bin")
    echo "$side $k push_pss $push push_cpu_s $cpu settle_pss $settle load $(cut -d' ' -f1 /proc/loadavg)"
  done
done | tee "$OUT/runs.txt"
python3 - "$OUT/runs.txt" <<'EOF'
import statistics, sys
runs = [l.split() for l in open(sys.argv[1])]
for side in "AB":
    r = [x for x in runs if x[0] == side]
    push = [float(x[3]) for x in r]; cpu = [float(x[5]) for x in r]; settle = [float(x[7]) for x in r]
    print(f"{side}: push median {statistics.median(push):.3e} best {max(push):.3e}, "
          f"push CPU min {min(cpu):.3f} s, settling median {statistics.median(settle):.3e} best {max(settle):.3e}")
EOF
