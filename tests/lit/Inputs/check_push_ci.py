"""Checks what the main job's scaled push scene (examples/push_ci.py) leaves in its output
folder: the summary, the data frames, the ParaView files read back by VTK's own reader, the
pictures, and that the strata stay in order away from the wedge. Run with /usr/bin/python3
(python3-vtk9). Usage: check_push_ci.py OUTDIR"""
import glob
import json
import math
import os
import re
import sys

import vtk

out = sys.argv[1]


def fail(message):
    sys.exit(f"check_push_ci: {message}")


summary = json.load(open(os.path.join(out, "summary.json")))
if summary["exit_code"] != 0 or summary["steps"] != 35000:
    fail(f"run did not finish its 35000 steps: {summary}")
if not (1000 <= summary["particles"] <= 3000):
    fail(f"particle count {summary['particles']} outside what GEN fills in this box")
if summary["bonds_intact"] <= 0 or summary["bonds_broken"] <= 0:
    fail("the push should leave intact bonds and break some (faults)")
if not (math.isfinite(summary["energy_residual"]) and abs(summary["energy_residual"]) < 1e-2):
    fail(f"energy residual {summary['energy_residual']}")

frames = sorted(glob.glob(os.path.join(out, "all_*.dat")))
names = [os.path.basename(f) for f in frames]
if not all(re.fullmatch(r"all_\d{10}\.dat", n) for n in names):
    fail(f"frame names are not 10-digit steps: {names}")
if names[-1] != "all_0000035000.dat":
    fail(f"last frame {names[-1]}")

columns, rows = None, []
for line in open(frames[-1]):
    if line.startswith("# columns"):
        columns = line.split()[2:]
    elif not line.startswith("#") and line.strip():
        rows.append(dict(zip(columns, map(float, line.split()))))
if len(rows) != summary["particles"]:
    fail(f"{len(rows)} particles in the last frame, summary says {summary['particles']}")

# Away from the wedge (x 8-11 km) the strata keep their order: lg, green, yellow, red upwards.
far = [r for r in rows if 8000.0 <= r["x"] <= 11000.0]
mean_y = {}
for colour in (0, 1, 2, 3):
    ys = [r["y"] for r in far if r["colour"] == colour]
    if len(ys) < 20:
        fail(f"colour {colour} has only {len(ys)} particles in x 8-11 km")
    mean_y[colour] = sum(ys) / len(ys)
if not mean_y[0] < mean_y[1] < mean_y[2] < mean_y[3]:
    fail(f"strata out of order away from the wedge: {mean_y}")
# Near the pushing wall the pile has thickened: the top stands higher than far away.
near_top = max(r["y"] + r["r"] for r in rows if r["x"] <= 6000.0)
far_top = max(r["y"] + r["r"] for r in far)
if not near_top > far_top + 500.0:
    fail(f"no thickened wedge: top {near_top:.0f} m near the wall, {far_top:.0f} m far away")

reader = vtk.vtkXMLUnstructuredGridReader()
reader.SetFileName(os.path.join(out, "particles_0000035000.vtu"))
reader.Update()
grid = reader.GetOutput()
if grid.GetNumberOfPoints() != summary["particles"]:
    fail(f"VTK has {grid.GetNumberOfPoints()} points")
radius = grid.GetPointData().GetArray("radius")
if radius is None or {radius.GetValue(i) for i in range(radius.GetNumberOfTuples())} != {60.0, 80.0}:
    fail("VTK radius array is not the scene's 60/80 m")
pvd = open(os.path.join(out, "vbox.pvd")).read()
times = [float(t) for t in re.findall(r'timestep="([^"]+)" part="0"', pvd)]
if len(times) < 6 or times != sorted(times):
    fail(f"vbox.pvd frames {times}")

checkpoints = sorted(os.path.basename(f) for f in glob.glob(os.path.join(out, "*.sav")))
if checkpoints != ["0000020000.sav", "0000035000.sav"]:
    fail(f"IMPLE SAVE 1500 m should checkpoint at steps 20000 and 35000: {checkpoints}")

pictures = glob.glob(os.path.join(out, "all_*.png"))
if len(pictures) != len(frames):
    fail(f"{len(pictures)} pictures for {len(frames)} frames")
print(f"push_ci: {summary['particles']} particles, {len(frames)} frames, "
      f"{summary['bonds_broken']} bonds broken, wedge top {near_top:.0f} m vs {far_top:.0f} m")
