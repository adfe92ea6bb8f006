#!/usr/bin/env python3
"""Times `vboxc --check` on a generated 100,000-line script (ISSUE 2: the parser and the
checker are linear in the script's size). A benchmark, not a test: it prints the numbers
that docs/diagnostics.md reports.

  check_100k.py VBOXC [--lines N] [--repeat R] [--shape manual|many-groups|late-materials]

Shapes: `manual` repeats the manual's erosion/deposition cycle (ten recurring group names);
`many-groups` gives every cycle new group names (P4 faults, GEN layers); `late-materials`
makes every GEN first and gives the materials, one group at a time, only afterwards.
"""
import argparse
import os
import resource
import subprocess
import tempfile
import time

HEADER = """START
SET disk off
BOX left 0.0 right 41000.0 bottom 0.0 height 11000.0 kn=0e10 ks=0e10 fric 0.00
WALL ID 0, NODES ( 0.0 , 10.0 ) ( 40000.0 , 10.0 ), kn=0e10 ks=0e10 fric 0.0 COLOR black
WALL ID 1, NODES ( 10.0 , 10000.0 ) ( 10.0 , 10.0 ), kn=0e10 ks=0e10 fric 0.0 COLOR blue
WALL ID 2, NODES ( 40000.0 , 10.0 ) ( 40000.0 , 10000.0 ), kn=0e10 ks=0e10 fric 0.0 COLOR red
GEN NUM 100000 rad discrete 60.0 80.0, x ( 10.0, 40000.0 ), y ( 10.0, 10000.0 ), COLOR black GROUP ball_rand
PROP density 2.5e3, fric 0.0, shear 2.9e9, poiss 0.2, damp 0.4, hertz
SET DT 5e-2, GRAVITY 0.0, -9.8
"""

# One erosion-deposition cycle of the manual's scenes: 20 lines.
BLOCK = """# cycle {i}: squeeze, erode, deposit
SET print 1000 ps 1000 vtk -1
WALL id 1 xv 2.0
IMPLE wall id 1 xmove 100.0 save 2000.0 print 1000.0 ps 1000.0
DEL RANGE y 4000.0 999000.0
WALL id 1 xv 0.0
GEN NUM 1000 rad discrete 60.0 80.0, x ( 12000.0, 40000.0), y ( {{top}}, {{top}}+2000.0), COLOR red GROUP sed{g}
PROP DENSITY 2.5e3, fric 0.3, shear 2.9e9, poiss 0.2, damp 0.4, hertz range GROUP sed{g}
CYC 20
PROP COLOR lg range y 0.0 500.0
PROP COLOR green range y 500.0 1000.0 AND GROUP ball_rand
PROP GROUP fault{g} RANGE P4 (4000.0, 0.0) (4500.0, 0.0) (10500.0 4000.0) (10000.0 4000.0)
BOND break RANGE GROUP fault{g}
PROP COLOR red FRIC 0.0 RANGE GROUP fault{g} OR ellipse (2000.0 0.0) 2000.0 1000.0
FIX x y spin RANGE GROUP fault{g}
FREE spin RANGE GROUP fault{g}
INI XV 0.0 RANGE GROUP fault{g}
PROP ebmod 2e8 gbmod 2e8 tstrength 2e7 sstrength 4e7 fric 0.3 range GROUP sed{g}
EXP cycle.dat GROUP RANGE x 0 40000 y 0 {{top}}
SAV cycle.sav
"""


def make_script(lines):
    text = [HEADER]
    count = HEADER.count("\n")
    i = 0
    while count + 21 <= lines - 1:
        # Ten group names recur, as a long real script reuses its layer names.
        text.append(BLOCK.format(i=i, g=i % 10))
        count += 20
        i += 1
    while count < lines - 1:
        text.append("# padding\n")
        count += 1
    text.append("STOP\n")
    return "".join(text)


def make_many_groups(lines):
    out = HEADER.splitlines()
    i = 0
    while len(out) < lines - 6:
        x = i % 400 * 100
        out.append("PROP GROUP fault%d RANGE P4 (%d.0 0.0) (%d.0 0.0) (%d.0 4000.0) (%d.0 4000.0)" % (i, x, x + 50, x + 50, x))
        out.append("PROP FRIC 0.%d RANGE GROUP fault%d" % (i % 10, i))
        out.append("GEN NUM 10 RAD DISCRETE %d.0 X (10 40000) Y ({top} {top}+100) GROUP sed%d" % (60 + i % 7, i))
        out.append("PROP DENSITY 2500 SHEAR 2.9e9 POISS 0.2 HERTZ RANGE GROUP sed%d" % i)
        out.append("CYC 10")
        i += 1
    out.append("STOP")
    return "\n".join(out) + "\n"


def make_late_materials(lines):
    out = ["START", "BOX left 0.0 right 41000.0 bottom 0.0 height 11000.0", "SET DT 1e-2"]
    n = (lines - 4) // 4
    out += ["GEN NUM 10 RAD DISCRETE %d.0 X (10 40000) Y (10 4000) GROUP g%d" % (60 + i % 7, i) for i in range(n)]
    out += ["PROP DENSITY 2500 SHEAR 2.9e9 POISS 0.2 HERTZ RANGE GROUP g%d" % i for i in range(n)]
    out += ["CYC 10"] * (lines - 4 - 2 * n)
    out.append("STOP")
    return "\n".join(out) + "\n"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("vboxc")
    ap.add_argument("--lines", type=int, default=100000)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--shape", choices=["manual", "many-groups", "late-materials"], default="manual")
    args = ap.parse_args()
    script = {"manual": make_script, "many-groups": make_many_groups,
              "late-materials": make_late_materials}[args.shape](args.lines)
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "bench.py")
        with open(path, "w") as f:
            f.write(script)
        times, cpus = [], []
        for _ in range(args.repeat):
            before = resource.getrusage(resource.RUSAGE_CHILDREN)
            t0 = time.perf_counter()
            r = subprocess.run([args.vboxc, "--check", path], capture_output=True, text=True)
            times.append(time.perf_counter() - t0)
            after = resource.getrusage(resource.RUSAGE_CHILDREN)
            cpus.append(after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime)
        errors = [l for l in r.stderr.splitlines() if ": error: " in l]
        n = script.count("\n")
        best = min(times)
        print("shape %s  lines %d  bytes %d  exit %d  errors %d"
              % (args.shape, n, len(script), r.returncode, len(errors)))
        if errors:
            print("first error: " + errors[0])
        print("vboxc --check: wall best %.3f s of %d (%.0f lines/s); all: %s"
              % (best, args.repeat, n / best, " ".join("%.3f" % t for t in times)))
        print("vboxc --check: CPU (user+sys) best %.3f s; all: %s"
              % (min(cpus), " ".join("%.3f" % t for t in cpus)))


if __name__ == "__main__":
    main()
