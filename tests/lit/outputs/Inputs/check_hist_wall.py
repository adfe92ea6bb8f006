"""Checks the HIST and PLOT files of hist-wall.vbox against the physics: the floor's load
equals the pile's weight, the pushing wall's displacement is its velocity times the time, the
pile pushes it back, and the PLOT pictures are drawn. Run with /usr/bin/python3 (python3-vtk9
reads the PNGs). Usage: check_hist_wall.py OUTDIR"""
import math
import os
import sys

import vtk

out = sys.argv[1]
DENSITY, G, V = 2.5e3, 9.8, 1.0


def fail(message):
    sys.exit(f"check_hist_wall: {message}")


def history(hist_id):
    lines = open(os.path.join(out, f"hist_{hist_id}.csv")).read().split()
    return lines[0], [(int(s), float(v)) for s, v in (line.split(",") for line in lines[1:])]


header, floor = history(1)
if header != "step,wall_0_yforce":
    fail(f"hist_1.csv header {header}")
radii = [float(line.split()[2]) for line in open(os.path.join(out, "settled.xyr")) if line.strip()]
weight = sum(DENSITY * math.pi * r * r * G for r in radii)
settled = dict(floor)[20000]
if not math.isclose(-settled, weight, rel_tol=1e-9):
    fail(f"floor load {-settled} N, weight {weight} N")
print(f"floor load {-settled:.6g} N = weight {weight:.6g} N")

_, disp = history(3)
_, force = history(4)
_, time = history(5)
start_time = dict(time)[20000]
if disp[0] != (20000, 0.0):
    fail(f"first displacement record {disp[0]}")
for (step, x), (step_t, t) in zip(disp, time):
    if step != step_t or not math.isclose(x, V * (t - start_time), rel_tol=1e-9, abs_tol=1e-9):
        fail(f"displacement {x} m at step {step}, time {t}")
if abs(disp[-1][1] - 100.0) > 0.011:
    fail(f"the push ended at {disp[-1][1]} m, not 100 m")
if any(f > 0.0 for _, f in force) or force[-1][1] >= 0.0:
    fail(f"the pile does not push the wall back: {force[-5:]}")
print(f"push: {len(disp)} records, displacement 1 m/s x time, wall pushed back")

for name in ("plot_4_3.png", "plot_1_2.png"):
    reader = vtk.vtkPNGReader()
    reader.SetFileName(os.path.join(out, name))
    reader.Update()
    image = reader.GetOutput()
    width, height, _ = image.GetDimensions()
    pixels = image.GetPointData().GetScalars()
    # The curve's blue (0.10, 0.35, 0.75), antialiased edges included.
    curve = 0
    for k in range(pixels.GetNumberOfTuples()):
        r, g, b = pixels.GetTuple(k)[:3]
        curve += b > 150 and r < 80 and g < 130
    if curve < 200:
        fail(f"{name}: only {curve} pixels of the curve colour")
    print(f"{name} {width}x{height}, curve drawn")
