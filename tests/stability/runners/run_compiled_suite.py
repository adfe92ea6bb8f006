#!/usr/bin/env python3
"""The stability suite through the real compiler (issue 6): for every tests/stability/*.py,
`vboxc --check` must give the verdict of its `# STABILITY-EXPECT:` header (stable: no
time-step diagnostic; warned: a time-step warning; refused: a time-step error), and every
scene that is not refused is compiled and run (`vboxc --run`): it must end normally (exit 0)
or, for a warned scene only, be stopped by the instability guard (exit 3 and its message).
No file a run writes may hold NaN or Inf. Prints one table row per script. Benchmark-size
scenes (SHORT_RUNS: million.py) run from a copy with every CYC cut to a few steps.

Then every scene that runs is run again with each `SET DT x` replaced by `SET FRAC 0.4`
(a copy under --work; the script stays as it is): the automatic time step must keep it
stable (exit 0, |energy residual| below --frac-residual-limit, no NaN or Inf written), and
the program must report the time steps it used (time_step_min_s/max_s/last_s of summary.json
and the summary's `time step` line). A scene the checker refuses at any DT (a wall driving
through particles) is listed in FRAC_REFUSED_EXPECTED: its FRAC copy must be refused too.

Known disagreements (a checker or compiler gap another area owns) are listed, with the
reason, in known_disagreements.txt, like lit's XFAIL: such a script is still run and its row
says FAIL; the test fails if any other script disagrees. A listed script that now agrees is
reported as XPASS (delete its line) without failing, so that the owner's fix merges cleanly.
Nothing is skipped silently.

usage: run_compiled_suite.py --vboxc build/bin/vboxc --work DIR [--only NAME ...] [--no-frac]
"""
import argparse
import json
import math
import os
import re
import subprocess
import sys
import time

SUITE_DIR = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SEVERITY = {"stable": 0, "warned": 1, "refused": 2}
KNOWN_FILE = os.path.join(SUITE_DIR, "known_disagreements.txt")
# Benchmark-size scenes run at the suite's size: every CYC cut to this many steps (a copy).
SHORT_RUNS = {"million.py": 100}  # 10^6 particles: 100 steps here (about 20 s, 0.6 GB), 2000 in bench/engine
CYC = re.compile(r"^(\s*CYC\s+)\d+", re.IGNORECASE | re.MULTILINE)
# The checker's stability verdicts: the time step against the scene's critical step, and a
# moving wall's advance per step against the smallest radius (classifyWallSpeed).
STABILITY_ERRORS = ("err_time_step_unstable", "err_wall_too_fast", "err_wall_impact_through")
STABILITY_WARNINGS = ("warn_time_step_large", "warn_wall_fast", "warn_wall_impact_deep")
FRAC = 0.4
SET_DT = re.compile(r"^(\s*SET\b.*?\b)DT\s+[-+0-9.eE]+", re.IGNORECASE | re.MULTILINE)
# Scenes the checker refuses whatever DT, so at SET FRAC 0.4 too, with the reason
# (docs/stability.md §4): their FRAC copies must be refused by `vboxc --check`, and are not run.
FRAC_REFUSED_EXPECTED = {
    name: "the wall drives a resting 60 m sphere past R/2 (Johnson; a backed one twice as deep): it "
          "passes particle centres whatever DT (err_wall_impact_through)"
    for name in ("fast_wall.py", "fast_wall_fine_dt.py", "fast_wall_250.py")
}
GUARD_EXIT = 3
GUARD_TEXT = "instability at step"
NON_FINITE = re.compile(rb"(?<![A-Za-z])[-+]?(nan|inf|infinity)(?![A-Za-z])", re.IGNORECASE)


def expected_verdict(path):
    """The most severe verdict named in the header (phases in parentheses are comments)."""
    with open(path) as f:
        for line in f:
            if line.startswith("# STABILITY-EXPECT:"):
                text = re.sub(r"\([^)]*\)", "", line.split(":", 1)[1])
                words = [w for w in re.findall(r"[a-z]+", text) if w in SEVERITY]
                if words:
                    return max(words, key=SEVERITY.get)
    return None


def check_verdict(vboxc, script):
    """(verdict, the stability diagnostic lines) from `vboxc --check --diagnostic-ids`."""
    done = subprocess.run([vboxc, "--check", "--diagnostic-ids", script], cwd=SUITE_DIR,
                          capture_output=True, text=True, timeout=120)
    lines = done.stderr.splitlines()
    errors = [l for l in lines if any(d in l for d in STABILITY_ERRORS)]
    warnings = [l for l in lines if any(d in l for d in STABILITY_WARNINGS)]
    other_errors = [l for l in lines if " error: " in l and l not in errors]
    verdict = "refused" if errors else "warned" if warnings else "stable"
    return verdict, (errors or warnings), other_errors, done.returncode


def non_finite_files(out_dir):
    """Files under out_dir holding a NaN or Inf token (text files; binary ones by their bytes)."""
    bad = []
    for root, _, files in os.walk(out_dir):
        for name in files:
            path = os.path.join(root, name)
            with open(path, "rb") as f:
                data = f.read()
            if name.endswith(".json"):
                try:
                    json.loads(data, parse_constant=lambda c: (_ for _ in ()).throw(ValueError(c)))
                except ValueError:
                    bad.append(path)
                continue
            if b"\0" in data[:4096]:
                continue  # binary (SAV): its doubles are checked by the runtime's reader tests
            if NON_FINITE.search(data):
                bad.append(path)
    return bad


def run_residual(out_dir, stdout):
    """The run's energy residual: the largest |value| of the script's `HIST ID 1 INTERVAL 100
    RESIDUAL` (hist_1.csv: every suite script records it, so a residual that grew and fell
    back still counts) and of energy_residual in summary.json (the end of the run), else the
    summary's `energy residual` line; None when there is none."""
    values = []
    hist = os.path.join(out_dir, "hist_1.csv")
    if os.path.exists(hist):
        with open(hist) as f:
            rows = [line.strip().split(",") for line in f][1:]
        values += [float(r[1]) for r in rows if len(r) == 2]
    path = os.path.join(out_dir, "summary.json")
    if os.path.exists(path):
        with open(path) as f:
            values.append(float(json.load(f)["energy_residual"]))
    else:
        m = re.search(r"energy residual\s+([-+0-9.eE]+|nan|inf)", stdout)
        if m:
            values.append(float(m.group(1)))
    if not values:
        return None
    return max(values, key=lambda v: abs(v) if math.isfinite(v) else math.inf)


def known_disagreements():
    """{script: reason} from known_disagreements.txt ("script.py  reason" lines, # comments)."""
    known = {}
    if os.path.exists(KNOWN_FILE):
        with open(KNOWN_FILE) as f:
            for line in f:
                line = line.split("#", 1)[0].strip()
                if line:
                    name, _, reason = line.partition(" ")
                    known[name] = reason.strip()
    return known


def run_scene(vboxc, script, out_dir, timeout):
    start = time.monotonic()
    done = subprocess.run([vboxc, "--run", script, "--", "-j", "1", "--out", out_dir],
                          cwd=os.path.dirname(script), capture_output=True, text=True, timeout=timeout)
    return done, time.monotonic() - start


def scene_copy(script, copy_dir, frac):
    """The script as the suite runs it: itself, or a copy in copy_dir with every `SET ... DT x`
    made `SET ... FRAC 0.4` (frac) and every CYC cut to SHORT_RUNS steps; a copy's relative
    inputs resolve through a link to the suite's inputs/ (LOAD reads inputs/...). None when
    frac and there is no SET DT to replace."""
    name = os.path.basename(script)
    if not frac and name not in SHORT_RUNS:
        return script
    with open(script) as f:
        text = f.read()
    if frac:
        text, count = SET_DT.subn(lambda m: f"{m.group(1)}FRAC {FRAC}", text)
        if count == 0:
            return None
    if name in SHORT_RUNS:
        text = CYC.sub(lambda m: f"{m.group(1)}{SHORT_RUNS[name]}", text)
    os.makedirs(copy_dir, exist_ok=True)
    link = os.path.join(copy_dir, "inputs")
    if not os.path.islink(link):
        os.symlink(os.path.join(SUITE_DIR, "inputs"), link)
    path = os.path.join(copy_dir, name)
    with open(path, "w") as f:
        f.write(text)
    return path


def reported_time_steps(out_dir, stdout):
    """(min, max, last) DT of summary.json, or a problem text when the program did not report
    them, or the summary's `time step` line is missing."""
    path = os.path.join(out_dir, "summary.json")
    if not os.path.exists(path):
        return "no summary.json"
    with open(path) as f:
        summary = json.load(f)
    keys = ("time_step_min_s", "time_step_max_s", "time_step_last_s")
    if any(k not in summary for k in keys):
        return "summary.json has no time_step_min_s/max_s/last_s"
    lo, hi, last = (float(summary[k]) for k in keys)
    if not (all(math.isfinite(v) for v in (lo, hi, last)) and 0 < lo <= last <= hi):
        return f"reported time steps not 0 < min {lo:g} <= last {last:g} <= max {hi:g}"
    if not re.search(r"^\s*time step\s", stdout, re.MULTILINE):
        return "the summary block has no 'time step' line"
    return lo, hi, last


def run_frac(vboxc, name, work, timeout, residual_limit):
    """The scene at SET FRAC 0.4: (row text, problems)."""
    script = scene_copy(os.path.join(SUITE_DIR, name), os.path.join(work, "frac"), frac=True)
    if script is None:
        return "no SET DT to replace", ["no SET DT in the script"]
    verdict, diag, _, _ = check_verdict(vboxc, script)
    if name in FRAC_REFUSED_EXPECTED or verdict == "refused":
        if verdict == "refused" and name in FRAC_REFUSED_EXPECTED:
            return "refused by the check, not run: " + FRAC_REFUSED_EXPECTED[name], []
        return f"--check says {verdict}", [f"the FRAC copy's check says {verdict}: " + " | ".join(diag)[:300]]
    out_dir = os.path.join(work, "frac", name[:-3])
    os.makedirs(out_dir, exist_ok=True)
    try:
        done, seconds = run_scene(vboxc, script, out_dir, timeout)
    except subprocess.TimeoutExpired:
        return "timed out", [f"FRAC run exceeded {timeout:.0f} s"]
    text = done.stdout + done.stderr
    problems = []
    residual = run_residual(out_dir, done.stdout)
    steps = reported_time_steps(out_dir, done.stdout)
    if isinstance(steps, str):
        problems.append(steps)
        dt_text = "DT not reported"
    else:
        dt_text = "DT min {:.3g}, max {:.3g}, last {:.3g} s".format(*steps)
    energy = "no residual" if residual is None else f"residual {residual:.2g}"
    if done.returncode != 0:
        tail = " | ".join(text.strip().splitlines()[-3:])
        problems.append(f"FRAC {FRAC} run exit {done.returncode}: {tail[:300]}")
        note = f"exit {done.returncode}, {dt_text}"
    else:
        note = f"ran in {seconds:.1f} s, {energy}, {dt_text}"
        if not (residual is not None and math.isfinite(residual) and abs(residual) < residual_limit):
            problems.append(f"FRAC {FRAC} run without bounded energy: {energy}")
    bad = non_finite_files(out_dir)
    if bad:
        problems.append("FRAC run wrote NaN/Inf to " + ", ".join(bad))
    return note, problems


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--vboxc", required=True)
    ap.add_argument("--work", required=True, help="directory for the runs' outputs")
    ap.add_argument("--only", action="append", default=[])
    ap.add_argument("--timeout", type=float, default=150)
    ap.add_argument("--residual-limit", type=float, default=0.1,
                    help="largest |energy residual| of a stable run")
    # As for the scripts' own DT: the worst stable residual measured at FRAC 0.4 is 0.034
    # (damp0_fric0: nothing dissipates) and a run that has lost stability sits near 1
    # (docs/accuracy.md §2-3): 0.1 is 3x the one and 10x below the other.
    ap.add_argument("--frac-residual-limit", type=float, default=0.1,
                    help="largest |energy residual| of a SET FRAC 0.4 run")
    ap.add_argument("--no-frac", action="store_true", help="skip the SET FRAC 0.4 runs")
    args = ap.parse_args()
    vboxc = os.path.abspath(args.vboxc)
    scripts = sorted(f for f in os.listdir(SUITE_DIR) if f.endswith(".py"))
    if args.only:
        scripts = [s for s in scripts if s in args.only or s[:-3] in args.only]
    known = known_disagreements()
    failures, agree, unexpected, fixed = [], 0, [], []
    print("| script | predicted | --check | run | exit | observation |")
    print("|---|---|---|---|---|---|")
    for name in scripts:
        script = os.path.join(SUITE_DIR, name)
        expected = expected_verdict(script)
        verdict, diag, other_errors, _ = check_verdict(vboxc, script)
        problems = []
        if expected is None:
            problems.append("no STABILITY-EXPECT header")
        if verdict != expected:
            problems.append(f"--check says {verdict}, header predicts {expected}")
        if other_errors:
            problems.append("other errors: " + " | ".join(other_errors))
        run_note, exit_code = "not run (refused)", "-"
        if verdict != "refused" and not other_errors:
            out_dir = os.path.join(os.path.abspath(args.work), name[:-3])
            os.makedirs(out_dir, exist_ok=True)
            run_script = scene_copy(script, os.path.join(os.path.abspath(args.work), "short"), frac=False)
            try:
                done, seconds = run_scene(vboxc, run_script, out_dir, args.timeout)
            except subprocess.TimeoutExpired:
                problems.append(f"run exceeded {args.timeout:.0f} s")
                done = None
            if done is not None:
                exit_code = str(done.returncode)
                text = done.stdout + done.stderr
                residual = run_residual(out_dir, done.stdout)
                energy = ("residual not reported by the compiled program" if residual is None
                          else f"largest residual {residual:.2g}")
                if done.returncode == 0:
                    run_note = f"ran to the end in {seconds:.1f} s, {energy}"
                    if name in SHORT_RUNS:
                        run_note += f" (every CYC cut to {SHORT_RUNS[name]} steps)"
                    if verdict == "stable" and not (residual is not None and math.isfinite(residual)
                                                    and abs(residual) < args.residual_limit):
                        problems.append(f"stable scene without bounded energy: {energy}")
                elif done.returncode == GUARD_EXIT and GUARD_TEXT in text:
                    guard = next(l for l in text.splitlines() if GUARD_TEXT in l)
                    run_note = "guard stopped it: " + guard.split("error: ", 1)[-1][:110]
                    if verdict != "warned":
                        problems.append("a scene predicted stable blew up")
                else:
                    tail = " | ".join(text.strip().splitlines()[-3:])
                    run_note = "failed: " + tail[:300]
                    problems.append(f"exit {done.returncode}: the compiled path cannot run it: {tail[:300]}")
                bad = non_finite_files(out_dir)
                if bad:
                    problems.append("NaN/Inf written to " + ", ".join(bad))
        status = "FAIL: " + "; ".join(problems) if problems else "agrees"
        if problems:
            failures.append(name)
            if name in known:
                status += f" (known: {known[name]})"
            else:
                unexpected.append(name)
        else:
            agree += 1
            if name in known:
                status += " (XPASS: listed in known_disagreements.txt, delete its line)"
                fixed.append(name)
        print(f"| {name} | {expected} | {verdict} | {run_note} | {exit_code} | {status} |", flush=True)
    print(f"\n{agree} of {len(scripts)} scripts agree with their prediction")
    if failures:
        print("disagreeing or not runnable: " + ", ".join(failures))
    if fixed:
        print("XPASS, now agreeing (delete from known_disagreements.txt): " + ", ".join(fixed))
    if unexpected:
        print("unexpected (not as known_disagreements.txt says): " + ", ".join(unexpected))
    frac_failures = []
    if not args.no_frac:
        refused = 0
        print(f"\n| script | SET FRAC {FRAC} (every SET DT replaced) | observation |")
        print("|---|---|---|")
        for name in scripts:
            note, problems = run_frac(vboxc, name, os.path.abspath(args.work), args.timeout,
                                      args.frac_residual_limit)
            if problems:
                frac_failures.append(name)
            was_refused = not problems and name in FRAC_REFUSED_EXPECTED
            refused += was_refused
            status = "FAIL: " + "; ".join(problems) if problems else "refused, as listed" if was_refused else "stable"
            print(f"| {name} | {note} | {status} |", flush=True)
        stable = len(scripts) - len(frac_failures) - refused
        print(f"\n{stable} of {len(scripts) - refused} scenes stable at SET FRAC {FRAC}; "
              f"{refused} refused by the check at any DT (FRAC_REFUSED_EXPECTED)")
        if frac_failures:
            print(f"not as expected at SET FRAC {FRAC}: " + ", ".join(frac_failures))
    return 1 if unexpected or frac_failures else 0


if __name__ == "__main__":
    sys.exit(main())
