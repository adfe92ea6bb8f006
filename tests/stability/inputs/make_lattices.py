#!/usr/bin/env python3
"""Writes the LOAD files of the stability suite (*.dat beside it): compressed triangular
lattices, `x y r [group]` per line, so that every particle starts with six loaded contacts
(the stiff scenes then show their instability within a few hundred steps instead of after a
long settling). Also prints the wall nodes that just touch the lattice.

Usage: make_lattices.py   (rewrites the .dat files here; deterministic)
"""
import math
import os
import random

HERE = os.path.dirname(os.path.abspath(__file__))


def lattice(radius, overlap_ratio, nx, ny, groups=None, seed=4711):
    """nx x ny triangular lattice of spacing 2R(1 - overlap/2), lower-left centre at (2R, 2R)."""
    a = 2.0 * radius * (1.0 - overlap_ratio / 2.0)
    rng = random.Random(seed)
    rows = []
    for j in range(ny):
        for i in range(nx):
            x = 2.0 * radius + a * (i + 0.5 * (j % 2))
            y = 2.0 * radius + a * math.sqrt(3.0) / 2.0 * j
            group = rng.choice(groups) if groups else None
            rows.append((x, y, radius, group))
    return rows


def write(name, rows):
    with open(os.path.join(HERE, name), "w") as f:
        for x, y, r, g in rows:
            f.write(f"{x:.12g} {y:.12g} {r:.12g}" + (f" {g}\n" if g else "\n"))
    xs = [x for x, _, _, _ in rows]
    ys = [y for _, y, _, _ in rows]
    r = rows[0][2]
    print(f"{name}: {len(rows)} particles, walls touching at x {min(xs) - r:.9g} "
          f"{max(xs) + r:.9g}, y {min(ys) - r:.9g} {max(ys) + r:.9g}")


def main():
    write("lattice_r1e-3_u1e-3.dat", lattice(1e-3, 1e-3, 12, 12))
    write("lattice_r1e-3_u1e-3_mixed.dat", lattice(1e-3, 1e-3, 12, 12, ["heavy", "light"]))
    write("lattice_r1e-3_u1e-2.dat", lattice(1e-3, 1e-2, 12, 12))
    write("lattice_r1e3_u1e-2.dat", lattice(1e3, 1e-2, 12, 12))
    write("lattice_r60_u1e-1.dat", lattice(60.0, 1e-1, 12, 12))


if __name__ == "__main__":
    main()
