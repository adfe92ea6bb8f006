#!/usr/bin/env python3
"""Measure the largest stable time step of small stiff scenes with LAMMPS, by bisection, and
compare it with vboxc's a-priori estimate (runtime/stability/CriticalTimeStep.h).

Writes one LAMMPS input per scene into this folder (<scene>.in, plus <scene>.settle.in for
gravity piles), runs `lmp` with one process, and prints a table (docs/stability.md).

Usage: bisect.py --estimator BUILD/tests/stability/stability_estimate [--scene NAME ...]
       [--write-only] [--out results.json] [--inputs DIR] [--dt DT ...] [--verify]
--verify (the ctest): each scene must be stable at the estimator's guaranteed step and
diverge at 1.5x its critical step; exit status 1 otherwise.

Conventions, and how they map onto VBOX (PHYSICS.md):
* LAMMPS `hertz/material` takes Young's modulus E and uses E_eff = E/(2(1-nu^2)) for like
  particles and R_eff = R1R2/(R1+R2); with E = 2G(1+nu) this is exactly the PFC 4.0 law
  F = hn*U^1.5, hn = 2G sqrt(2 R~)/(3(1-nu)) (checked: 2.64733e10 N at U = 1 m, R = 60 m).
  `tangential mindlin NULL` uses 8 G_eff a = 4G/(2-nu) sqrt(R* U), the PFC k^s.
* `hooke k` is the contact stiffness itself: VBOX ball stiffness kn gives k = kn/2 (series).
* LAMMPS `set density` would use sphere volume even in 2D, so every mass is set explicitly
  (`set type N mass`); `fix nve/sphere disc` gives I = mR^2/2, the default I = 2mR^2/5.
* Velocity Verlet and VBOX's leapfrog are the same central-difference scheme: same limit.
* Walls: a floor of frozen particles (same law as ball-ball) stands in for VBOX walls; with
  equal radii this is the option-A Hertz wall (R~ = R). Sides are periodic.
* LAMMPS 2021 has no Cundall local damping; runs are undamped (settling uses viscous drag,
  removed before the measurement).
"""
import argparse
import json
import math
import os
import re
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))

PI = math.pi


def mass(radius, density, convention):
    if convention == "disk":
        return density * PI * radius * radius
    return density * 4.0 / 3.0 * PI * radius ** 3


# Scene table. Lattice scenes: periodic triangular lattice (coordination 6) compressed to a
# stated overlap, random initial velocities, no gravity. Pile scenes: a gravity pile on a
# frozen floor, settled with drag, then released undamped.
SCENES = {
    # Very stiff linear contacts, light 1 mm discs (m = 7.9e-3 kg): K = kn/2 = 5e11 N/m.
    "linear_stiff": dict(kind="lattice", model="linear", mass="disk", radius=1e-3,
                         density=2500.0, kn=1e12, ks=0.0, fric=0.0, overlap=1e-3,
                         nx=12, ny=12, v0=1e-3, steps=3000),
    "linear_stiff_fric": dict(kind="lattice", model="linear", mass="disk", radius=1e-3,
                              density=2500.0, kn=1e12, ks=1e12, fric=0.5, overlap=1e-3,
                              nx=12, ny=12, v0=1e-3, steps=3000),
    # Neighbours whose masses differ by 1e4: half the particles 1e4 lighter (same radius).
    "linear_mass_ratio": dict(kind="lattice", model="linear", mass="disk", radius=1e-3,
                              density=2500.0, density2=0.25, fraction2=0.5, kn=1e12,
                              ks=0.0, fric=0.0, overlap=1e-3, nx=12, ny=12, v0=1e-3,
                              steps=3000),
    # Hertz with tiny and huge particles at the same overlap ratio, G 2.9e9, nu 0.2, spheres.
    "hertz_tiny": dict(kind="lattice", model="hertz", mass="sphere", radius=1e-3,
                       density=2500.0, shear=2.9e9, poiss=0.2, fric=0.0, overlap=1e-2,
                       nx=12, ny=12, v0=1e-3, steps=3000),
    "hertz_tiny_fric": dict(kind="lattice", model="hertz", mass="sphere", radius=1e-3,
                            density=2500.0, shear=2.9e9, poiss=0.2, fric=0.5, overlap=1e-2,
                            nx=12, ny=12, v0=1e-3, steps=3000),
    "hertz_huge": dict(kind="lattice", model="hertz", mass="sphere", radius=1e3,
                       density=2500.0, shear=2.9e9, poiss=0.2, fric=0.0, overlap=1e-2,
                       nx=12, ny=12, v0=1e-3, steps=3000),
    "hertz_overlap": dict(kind="lattice", model="hertz", mass="sphere", radius=60.0,
                          density=2500.0, shear=2.9e9, poiss=0.2, fric=0.0, overlap=0.1,
                          nx=12, ny=12, v0=1e-3, steps=3000),
    "hertz_disk_fric": dict(kind="lattice", model="hertz", mass="disk", radius=60.0,
                            density=2500.0, shear=2.9e9, poiss=0.2, fric=0.3, overlap=1e-2,
                            nx=12, ny=12, v0=1e-3, steps=3000),
    # A 60 m Hertz sphere hitting a frozen one at 2 m/s and 200 m/s (a fast wall): only
    # the impact overlap stiffens the contact. Diverged: rebound faster than 2x the approach.
    "hertz_impact_2": dict(kind="impact", model="hertz", mass="sphere", radius=60.0,
                           density=2500.0, shear=2.9e9, poiss=0.2, fric=0.0, v0=2.0),
    "hertz_impact_200": dict(kind="impact", model="hertz", mass="sphere", radius=60.0,
                             density=2500.0, shear=2.9e9, poiss=0.2, fric=0.0, v0=200.0),
    # A linear gravity pile (kn 1e9, 0.4/0.5 m discs): random pack, Z about 4. (With kn 1e7
    # the bottom overlaps reach 30 % of R and small discs squeeze through the floor.)
    "linear_pile": dict(kind="pile", model="linear", mass="disk", radii=(0.4, 0.5),
                        density=2500.0, kn=1e9, ks=1e9, fric=0.0, nx=24, ny=36, steps=1000,
                        settle_time=15.0, tau=1.0),
    "linear_pile_fric": dict(kind="pile", model="linear", mass="disk", radii=(0.4, 0.5),
                             density=2500.0, kn=1e9, ks=1e9, fric=0.3, nx=24, ny=36,
                             steps=1000, settle_time=15.0, tau=1.0),
    # The push scene at small size: 60/80 m Hertz, ~1500 particles, pile ~5 km.
    "push_sphere": dict(kind="pile", model="hertz", mass="sphere", radii=(60.0, 80.0),
                        density=2500.0, shear=2.9e9, poiss=0.2, fric=0.0, nx=24, ny=36,
                        steps=1000, settle_time=600.0),
    "push_disk": dict(kind="pile", model="hertz", mass="disk", radii=(60.0, 80.0),
                      density=2500.0, shear=2.9e9, poiss=0.2, fric=0.0, nx=24, ny=36,
                      steps=1000, settle_time=600.0),
    "push_sphere_fric": dict(kind="pile", model="hertz", mass="sphere", radii=(60.0, 80.0),
                             density=2500.0, shear=2.9e9, poiss=0.2, fric=0.3, nx=24,
                             ny=36, steps=1000, settle_time=600.0),
    "push_disk_fric": dict(kind="pile", model="hertz", mass="disk", radii=(60.0, 80.0),
                           density=2500.0, shear=2.9e9, poiss=0.2, fric=0.3, nx=24, ny=36,
                           steps=1000, settle_time=600.0),
}


def pair_coeff(s, damping):
    """The pair_coeff line; damping is the mass_velocity prefactor (1/s) or 0."""
    if s["model"] == "linear":
        k = s["kn"] / 2.0  # VBOX ball springs in series
        kt = s["ks"] / 2.0
        return (f"pair_coeff * * hooke {k:.9g} {damping:.9g} tangential linear_history "
                f"{kt:.9g} 0.0 {s['fric']:.9g} damping mass_velocity")
    young = 2.0 * s["shear"] * (1.0 + s["poiss"])
    return (f"pair_coeff * * hertz/material {young:.9g} {damping:.9g} {s['poiss']:.9g} "
            f"tangential mindlin NULL 0.0 {s['fric']:.9g} damping mass_velocity")


def integrator(s, group):
    disc = " disc" if s["mass"] == "disk" else ""
    return f"fix move {group} nve/sphere{disc}\nfix plane {group} enforce2d\n"


HEADER = """units si
dimension 2
atom_style sphere
atom_modify map array
comm_modify vel yes
neighbor {skin:.9g} bin
neigh_modify every 1 delay 0 check yes
"""

SPEED = """variable speed atom sqrt(vx*vx+vy*vy)
compute vmax all reduce max v_speed
thermo_style custom step c_vmax ke
thermo_modify lost ignore norm no flush yes
thermo {every}
"""


def lattice_input(s):
    r = s["radius"]
    a = 2.0 * r * (1.0 - s["overlap"] / 2.0)  # neighbour distance: overlap U = 2R - a = overlap*R
    lines = [HEADER.format(skin=0.2 * r), "boundary p p p",
             f"lattice hex {a:.12g}",
             f"region box block 0 {s['nx']} 0 {s['ny']} -0.5 0.5",
             "create_box 2 box", "create_atoms 1 box",
             f"set type 1 diameter {2 * r:.12g}"]
    m1 = mass(r, s["density"], s["mass"])
    if "density2" in s:
        lines.append(f"set type 1 type/fraction 2 {s['fraction2']} 4711")
        lines.append(f"set type 2 diameter {2 * r:.12g}")
        lines.append(f"set type 2 mass {mass(r, s['density2'], s['mass']):.12g}")
    lines.append(f"set type 1 mass {m1:.12g}")
    lines += ["pair_style granular", pair_coeff(s, 0.0), integrator(s, "all"),
              f"variable vx atom {s['v0']:.9g}*random(-1,1,1234)",
              f"variable vy atom {s['v0']:.9g}*random(-1,1,5678)",
              "velocity all set v_vx v_vy 0.0",
              SPEED.format(every=max(1, s["steps"] // 20)),
              "timestep ${dt}", f"run {s['steps']}"]
    return "\n".join(lines) + "\n"


def impact_input(s):
    r = s["radius"]
    m = mass(r, s["density"], s["mass"])
    # Starts 0.1 R apart, so the contact begins after 0.1R/v.
    lines = [HEADER.format(skin=0.2 * r), "boundary p p p",
             f"region box block {-4 * r:.12g} {8 * r:.12g} {-4 * r:.12g} {4 * r:.12g} -0.5 0.5 "
             "units box",
             "create_box 2 box", "create_atoms 2 single 0 0 0 units box",
             f"create_atoms 1 single {2.1 * r:.12g} 0 0 units box",
             f"set atom * diameter {2 * r:.12g}", f"set atom * mass {m:.12g}",
             "group target type 2", "group ball type 1",
             "pair_style granular", pair_coeff(s, 0.0), integrator(s, "ball"),
             f"velocity ball set {-s['v0']:.9g} 0 0",
             SPEED.format(every=1),
             "timestep ${dt}",
             # contact time ~ 3 delta_max / v; run 0.2R/v + a few contact times
             f"variable nrun equal ceil(({0.1 * r:.12g}/{s['v0']:.9g}+{s['tc']:.9g})/dt)",
             "run ${nrun}"]
    return "\n".join(lines) + "\n"


def pile_geometry(s):
    r1, r2 = s["radii"]
    spacing = 2.05 * r2
    return r1, r2, spacing


def pile_settle_input(s, restart, dt_settle):
    r1, r2, spacing = pile_geometry(s)
    m1, m2 = mass(r1, s["density"], s["mass"]), mass(r2, s["density"], s["mass"])
    width = s["nx"] * spacing
    top = (s["ny"] + 2) * spacing
    tau = s.get("tau", 5.0)  # s, drag time of the settling phase
    steps = int(s["settle_time"] / dt_settle)
    lines = [HEADER.format(skin=0.3 * r2), "boundary p f p",
             f"lattice sq {spacing:.12g}",
             f"region box block 0 {width:.12g} {-spacing:.12g} {top:.12g} -0.5 0.5 units box",
             "create_box 3 box",
             f"region floor block 0 {width:.12g} {-0.1 * spacing:.12g} {0.1 * spacing:.12g} "
             "-0.5 0.5 units box",
             f"region pile block 0 {width:.12g} {0.9 * spacing:.12g} {top:.12g} -0.5 0.5 "
             "units box",
             "create_atoms 3 region floor", "create_atoms 1 region pile",
             "set type 1 type/fraction 2 0.5 4711",
             f"set type 1 diameter {2 * r1:.12g}", f"set type 2 diameter {2 * r2:.12g}",
             f"set type 3 diameter {2 * r2:.12g}",
             f"set type 1 mass {m1:.12g}", f"set type 2 mass {m2:.12g}",
             f"set type 3 mass {m2:.12g}",
             "group floor type 3", "group mobile subtract all floor",
             # break the square lattice's symmetry: x jitter of 1 % of the spacing
             f"displace_atoms mobile random {0.01 * spacing:.9g} 0.0 0.0 99 units box",
             "pair_style granular", pair_coeff(s, 2.0),
             integrator(s, "mobile"),
             "fix grav mobile gravity 9.8 vector 0 -1 0",
             f"fix drag mobile viscous {m1 / tau:.9g} scale 2 {m2 / m1:.9g}",
             SPEED.format(every=max(1, steps // 10)),
             f"timestep {dt_settle:.9g}", f"run {steps}",
             "compute ytop mobile reduce max y", "thermo_style custom step c_vmax ke c_ytop",
             "run 0", 'print "PILE_TOP $(c_ytop)"',
             f"write_restart {restart}"]
    return "\n".join(lines) + "\n"


def pile_test_input(s, restart):
    _, r2, _ = pile_geometry(s)
    lines = [f"read_restart {restart}", "comm_modify vel yes",
             f"neighbor {0.3 * r2:.9g} bin", "neigh_modify every 1 delay 0 check yes",
             "pair_style granular", pair_coeff(s, 0.0), integrator(s, "mobile"),
             "fix grav mobile gravity 9.8 vector 0 -1 0",
             SPEED.format(every=max(1, s["steps"] // 20)),
             "timestep ${dt}", f"run {s['steps']}"]
    return "\n".join(lines) + "\n"


def run_lammps(path, dt, workdir):
    """Returns the list of (step, vmax) thermo rows, or None if LAMMPS failed."""
    log = os.path.join(workdir, "run.log")
    if os.path.exists(log):
        os.remove(log)
    cmd = ["lmp", "-in", path, "-log", log, "-screen", "none", "-var", "dt", f"{dt:.9g}"]
    proc = subprocess.run(cmd, cwd=workdir, timeout=120, capture_output=True, text=True)
    rows = []
    text = open(log).read() if os.path.exists(log) else ""
    for line in text.splitlines():
        m = re.match(r"^\s*(\d+)\s+(\S+)\s+(\S+)\s*$", line)
        if m:
            try:
                rows.append((int(m.group(1)), float(m.group(2))))
            except ValueError:
                rows.append((int(m.group(1)), float("nan")))
    if proc.returncode != 0 and not rows:
        return None
    return rows


def diverged(rows, v_ref, factor=10.0):
    """Unstable: a non-finite speed, or the fastest particle `factor` x faster than the
    reference (or than it started)."""
    if rows is None or not rows:
        return True
    v_start = max(rows[0][1], v_ref)
    for _, v in rows:
        if not math.isfinite(v) or v > factor * v_start:
            return True
    return False


def estimate(estimator, s, pile_top=None):
    args = [estimator, f"mass={s['mass']}"]
    if s["kind"] == "impact":
        args += ["Z=1", f"v={s['v0']}",
                 f"kind={s['model']},{s['density']},0,0,{s['shear']},{s['poiss']},"
                 f"{s['radius']},{s['fric']}"]
    elif s["kind"] == "lattice":
        args += ["Z=6", f"overlap={s['overlap']}"]
        densities = [s["density"]] + ([s["density2"]] if "density2" in s else [])
        for rho in densities:
            args.append(f"kind={s['model']},{rho},{s.get('kn', 0)},{s.get('ks', 0)},"
                        f"{s.get('shear', 0)},{s.get('poiss', 0)},{s['radius']},{s['fric']}")
    else:
        r1, r2, spacing = pile_geometry(s)
        # Height above the floor: the settled top when known, else the lattice height.
        height = pile_top if pile_top is not None else s["ny"] * spacing
        args += ["g=9.8", f"H={height}"]
        for r in (r1, r2):
            args.append(f"kind={s['model']},{s['density']},{s.get('kn', 0)},{s.get('ks', 0)},"
                        f"{s.get('shear', 0)},{s.get('poiss', 0)},{r},{s['fric']}")
        # The frozen floor: same law as the balls (a Hertz wall of option A; for linear a
        # wall with the ball's kn).
        args.append(f"wall={s.get('kn', 0)},{s.get('ks', 0)},{s['fric']}")
    out = subprocess.run(args, capture_output=True, text=True, check=True).stdout
    result = {}
    for line in out.splitlines():
        key, _, value = line.partition(" ")
        result[key] = value
    return result


def bisect(path, lo, hi, v_ref, workdir, factor, tolerance=1.03):
    """lo must be stable and hi unstable; narrows until hi/lo < tolerance."""
    runs = []
    while hi / lo > tolerance:
        mid = math.sqrt(lo * hi)
        bad = diverged(run_lammps(path, mid, workdir), v_ref, factor)
        runs.append((mid, "diverged" if bad else "stable"))
        if bad:
            hi = mid
        else:
            lo = mid
    return lo, hi, runs


def bracket(path, guess, v_ref, workdir, factor):
    """Finds a stable lo and an unstable hi around guess."""
    runs = []
    lo = guess
    while diverged(run_lammps(path, lo, workdir), v_ref, factor):
        runs.append((lo, "diverged"))
        lo /= 2.0
    runs.append((lo, "stable"))
    hi = lo * 2.0
    while not diverged(run_lammps(path, hi, workdir), v_ref, factor):
        runs.append((hi, "stable"))
        lo, hi = hi, hi * 2.0
    runs.append((hi, "diverged"))
    return lo, hi, runs


def hertz_impact_time(s):
    """Johnson: delta_max = (5 m v^2/(4 hn))^(2/5), t_c = 2.94 delta_max / v (frozen target)."""
    r, v = s["radius"], s["v0"]
    hn = 2.0 * s["shear"] * math.sqrt(2.0 * r) / (3.0 * (1.0 - s["poiss"]))
    delta = (5.0 * mass(r, s["density"], s["mass"]) * v * v / (4.0 * hn)) ** 0.4
    return 2.94 * delta / v


def prepare(name, s, args, workdir):
    """Writes the scene's inputs; settles a pile. Returns (test input, v_ref, factor, top)."""
    path = os.path.join(args.inputs, f"{name}.in")
    if s["kind"] == "lattice":
        open(path, "w").write(lattice_input(s))
        return path, s["v0"], 10.0, None
    if s["kind"] == "impact":
        s = dict(s, tc=hertz_impact_time(s))
        open(path, "w").write(impact_input(s))
        return path, s["v0"], 2.0, None
    settle = os.path.join(args.inputs, f"{name}.settle.in")
    first = estimate(args.estimator, s)
    open(settle, "w").write(pile_settle_input(s, "settled.restart", 0.25 * float(first["pfc"])))
    open(path, "w").write(pile_test_input(s, "settled.restart"))
    v_ref = 0.1 * math.sqrt(9.8 * s["radii"][0])
    top = None
    if not args.write_only:
        log = os.path.join(workdir, "settle.log")
        subprocess.run(["lmp", "-in", settle, "-log", log, "-screen", "none"], cwd=workdir,
                       check=True, timeout=300)
        text = open(log).read()
        top = float(re.findall(r"^PILE_TOP ([-+0-9.eE]+)", text, re.M)[-1])
        created = int(re.findall(r"Created (\d+) atoms", text)[-1]) + \
            int(re.findall(r"Created (\d+) atoms", text)[-2])
        left = int(re.findall(r"steps with (\d+) atoms", text)[-1])
        if left != created:
            raise RuntimeError(f"{name}: {created - left} particles lost while settling")
    return path, v_ref, 10.0, top


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--estimator", required=True)
    ap.add_argument("--scene", action="append")
    ap.add_argument("--write-only", action="store_true")
    ap.add_argument("--dt", type=float, action="append", default=[],
                    help="run the scene(s) at these DT only and report stable/diverged")
    ap.add_argument("--out")
    ap.add_argument("--inputs", default=HERE, help="where to write the LAMMPS inputs")
    ap.add_argument("--verify", action="store_true",
                    help="stable at the guaranteed step, diverged at 1.5x critical")
    args = ap.parse_args()
    os.makedirs(args.inputs, exist_ok=True)
    failures = 0
    names = args.scene or list(SCENES)
    results = {}
    for name in names:
        s = SCENES[name]
        workdir = tempfile.mkdtemp(prefix=f"vbox_{name}_")
        path, v_ref, factor, top = prepare(name, s, args, workdir)
        if args.write_only:
            continue
        est = estimate(args.estimator, s, top)
        critical, safe = float(est["critical"]), float(est["safe"])
        if args.verify:
            for dt, want in ((safe, False), (1.5 * critical, True)):
                bad = diverged(run_lammps(path, dt, workdir), v_ref, factor)
                ok = bad == want
                failures += not ok
                print(f"{name:20s} DT {dt:.4g} s: {'diverged' if bad else 'stable'}, expected "
                      f"{'diverged' if want else 'stable'}: {'ok' if ok else 'MISMATCH'}",
                      flush=True)
            continue
        if args.dt:
            for dt in args.dt:
                bad = diverged(run_lammps(path, dt, workdir), v_ref, factor)
                print(f"{name:20s} DT {dt:.4g} s: {'diverged' if bad else 'stable'} "
                      f"(critical {critical:.4g}, safe {safe:.4g})", flush=True)
            continue
        lo, hi, runs = bracket(path, critical, v_ref, workdir, factor)
        lo, hi, more = bisect(path, lo, hi, v_ref, workdir, factor)
        measured = math.sqrt(lo * hi)
        results[name] = dict(critical=critical, safe=safe, pfc=float(est["pfc"]),
                             measured_lo=lo, measured_hi=hi, pile_top=top,
                             ratio_critical=measured / critical, ratio_safe=measured / safe,
                             label=est["label"], reason=est["reason"], runs=runs + more)
        print(f"{name:20s} critical {critical:.4g} s safe {safe:.4g} s measured {lo:.4g}.."
              f"{hi:.4g} s  measured/critical {measured / critical:.3f} measured/safe "
              f"{measured / safe:.3f}  ({est['label']}: {est['reason']})", flush=True)
    if args.out:
        json.dump(results, open(args.out, "w"), indent=1)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
