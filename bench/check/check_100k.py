#!/usr/bin/env python3
"""Times `vboxc --check` on a generated 100,000-line script (ISSUE 2: the parser and the
checker are linear in the script's size). A benchmark, not a test: it prints the numbers
that docs/diagnostics.md reports.

  check_100k.py VBOXC [--lines N] [--repeat R]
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


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("vboxc")
    ap.add_argument("--lines", type=int, default=100000)
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    script = make_script(args.lines)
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
        print("lines %d  bytes %d  exit %d  errors %d" % (n, len(script), r.returncode, len(errors)))
        if errors:
            print("first error: " + errors[0])
        print("vboxc --check: wall best %.3f s of %d (%.0f lines/s); all: %s"
              % (best, args.repeat, n / best, " ".join("%.3f" % t for t in times)))
        print("vboxc --check: CPU (user+sys) best %.3f s; all: %s"
              % (min(cpus), " ".join("%.3f" % t for t in cpus)))


if __name__ == "__main__":
    main()
