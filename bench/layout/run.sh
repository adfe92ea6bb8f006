#!/usr/bin/env bash
# bench/layout/run.sh [BUILD_DIR] [RUNS] [REPS] [CACHE] [ONLY]: the pair-list layout study's timings
# (docs/performance.md, "The pair list sliced by rows (study)"). Each run captures vboxsim's
# 10,000-particle settling and push states, checks every pass bit for bit against the engine
# kernel and times all of them interleaved on one core (taskset -c 1), each run from an L2
# swept clean (CACHE cold, the default) or after a run of its own (warm); the JSON lines go to
# stdout, then per run and phase each pass's median over csr_clang's (the CSR pass as the
# specialised path's clang builds it). ONLY (e.g. clang) times only the engine kernel and the
# passes whose names contain it.
set -euo pipefail
build=${1:-build}
runs=${2:-3}
reps=${3:-300}
cache=${4:-cold}
only=${5:-}
for r in $(seq "$runs"); do
  echo "# run $r ($cache) at $(date -u +%H:%M:%S) UTC, load $(cut -d' ' -f1-3 /proc/loadavg)"
  out=$(taskset -c 1 "$build/bin/layout_study" --reps "$reps" --cache "$cache" \
        --sigmas 64,1024 ${only:+--only "$only"})
  echo "$out"
  echo "$out" | python3 -c '
import json, sys
median = {}
for line in sys.stdin:
    j = json.loads(line)
    if "variant" in j:
        median[(j["phase"], j["variant"])] = j["median_us"]
for phase in ("settling", "push"):
    base = median.get((phase, "csr_clang")) or median[(phase, "engine_gcc")]
    print("# %s, median over csr_clang: " % phase + ", ".join(
        "%s %.3f" % (v, t / base) for (p, v), t in median.items() if p == phase))
'
done
