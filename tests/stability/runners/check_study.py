#!/usr/bin/env python3
"""Test of `vboxc --study dt --levels 2` (issue 6) on tests/stability/study/tiny_pile.py: the
table (study_dt.json) holds real numbers: both levels ran (exit 0), run time and
particle-steps/s positive, the energy residual (the study's HIST) finite and small, the
finest level's differences exactly zero, the coarse level's RMS displacement positive and
finite, and the plot PNG exists.

With --residual-converges: `--levels 3` on tests/stability/damp0_fric0.py (no damping, no
friction: the ledger residual is the integration error alone) and the residual must fall
at least 2x per halving of DT (measured: 0.0228, 0.00236, 0.000276).

usage: check_study.py --vboxc build/bin/vboxc --work DIR [--residual-converges]
"""
import argparse
import json
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def residual_converges(vboxc, study_dir):
    done = subprocess.run([vboxc, "--study", "dt", "--levels", "3", "--study-dir", study_dir,
                           os.path.join(HERE, "damp0_fric0.py")],
                          capture_output=True, text=True, timeout=300)
    print(done.stdout)
    with open(os.path.join(study_dir, "study_dt.json")) as f:
        residuals = [level["energy_residual"] for level in json.load(f)["levels"]]
    failures = [] if done.returncode == 0 else [f"vboxc --study exit {done.returncode}"]
    if any(r is None or not math.isfinite(r) for r in residuals):
        failures.append(f"residuals {residuals} are not all finite")
    else:
        for coarse, fine in zip(residuals, residuals[1:]):
            if not abs(fine) * 2 <= abs(coarse):
                failures.append(f"residual {coarse:.3g} -> {fine:.3g}: not halved when DT halves")
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--vboxc", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--residual-converges", action="store_true")
    args = ap.parse_args()
    study_dir = os.path.abspath(args.work)
    if args.residual_converges:
        return residual_converges(os.path.abspath(args.vboxc), study_dir)
    done = subprocess.run([os.path.abspath(args.vboxc), "--study", "dt", "--levels", "2",
                           "--study-dir", study_dir, os.path.join(HERE, "study", "tiny_pile.py")],
                          capture_output=True, text=True, timeout=300)
    print(done.stdout)
    print(done.stderr, file=sys.stderr)
    failures = []
    if done.returncode != 0:
        failures.append(f"vboxc --study exit {done.returncode}")
    with open(os.path.join(study_dir, "study_dt.json")) as f:
        levels = json.load(f)["levels"]
    if len(levels) != 2:
        failures.append(f"{len(levels)} levels, not 2")
    coarse, finest = levels[0], levels[-1]
    if not math.isclose(coarse["dt"], 2 * finest["dt"], rel_tol=1e-12):
        failures.append(f"DT {coarse['dt']} is not twice {finest['dt']}")
    for i, level in enumerate(levels):
        if level["exit_code"] != 0:
            failures.append(f"level {i} exit {level['exit_code']}")
        for key in ("run_time_s", "particle_steps_per_s", "particle_steps"):
            if not (level[key] is not None and level[key] > 0 and math.isfinite(level[key])):
                failures.append(f"level {i} {key} = {level[key]}")
        residual = level["energy_residual"]
        if not (residual is not None and math.isfinite(residual) and abs(residual) < 0.05):
            failures.append(f"level {i} energy residual {residual}, not a small finite number")
        if level["unmatched"] != 0:
            failures.append(f"level {i}: {level['unmatched']} particles unmatched")
    if coarse["particle_steps"] >= finest["particle_steps"]:
        failures.append("the finer level did not take more particle-steps")
    if finest["rms_displacement_over_mean_radius"] != 0 or finest["top_profile_max_diff_m"] != 0:
        failures.append("the finest level differs from itself")
    rms = coarse["rms_displacement_over_mean_radius"]
    if not (rms is not None and rms > 0 and math.isfinite(rms)):
        failures.append(f"coarse RMS displacement {rms}, not positive")
    top = coarse["top_profile_max_diff_m"]
    if not (top is not None and top >= 0 and math.isfinite(top)):
        failures.append(f"coarse top profile difference {top}")
    if not os.path.getsize(os.path.join(study_dir, "study_dt.png")) > 1000:
        failures.append("no plot")
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
