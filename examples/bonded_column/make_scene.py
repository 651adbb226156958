#!/usr/bin/env python3
"""Writes scene.toml beside this file with the Python scene API (python/dem2d/scene.py): a column of
twelve bonded 0.3 mm discs, six rows of two in a triangular lattice, every touching pair bonded.

    PYTHONPATH=python python3 examples/bonded_column/make_scene.py [--check]

Row m (0 = bottom): x = 0, d for m even, d/2, 3d/2 for m odd; y = r + m h d; d = 0.3 mm, h = sqrt(3)/2.
The positions are written to 12 significant digits, as the scene first written by hand had them (a
bond needs its discs touching within 1e-6 of their radius, docs/scene_reference.md "[[bond]]").
CTest examples.bonded_column_scene checks that the committed scene is what this script writes.
Standard library only.
"""

import math
import sys
from pathlib import Path

from dem2d.scene import Scene

D, R, ROWS = 0.3e-3, 0.15e-3, 6
H = math.sqrt(3) / 2


def digits12(v):
    return float(f"{v:.12g}")


def scene():
    s = Scene(["A column of twelve bonded 0.3 mm discs, six rows of two in a triangular lattice (every touching",
               "pair bonded), standing on a flat floor under gravity. The bonds (linear normal and tangential springs, tension",
               "allowed; docs/design.md section 2.3) hold it upright; the damping brings it to rest, and then the",
               "floor carries the column's weight: floor_fy_N -> -12 m g = -12 (2650 pi 0.15e-3^2 1e-3) 9.81 N.",
               "Written by make_scene.py beside this file (the Python scene API); edit that script, not this file."])
    s.table("scene", name="bonded_column", description="a bonded column settles on a floor under gravity")
    s.table("time", dt_fraction=0.2, duration_s=5.0e-3)
    s.table("domain", gravity_m_s2=[0.0, -9.81])
    s.table("material", density_kg_m3=2650.0, thickness_m=1.0e-3, kn_N_m=1.2e6, kt_N_m=1.2e6, friction=0.4) \
        .note("heavily damped, so that the column is at rest within the run").set(damping_ratio=0.7)
    s.table("bond_material", damping_ratio=0.7)
    s.add("wall", name="floor", shape="flat", point_m=[0.0, 0.0], normal=[0.0, 1.0])
    centres = []
    for m in range(ROWS):
        for x in ((0.0, D) if m % 2 == 0 else (D / 2, 3 * D / 2)):
            centres.append((digits12(x), digits12(R + m * H * D)))
    for x, y in centres:
        s.add("disc", x_m=x, y_m=y, radius_m=R)
    for i in range(len(centres)):
        for j in range(i + 1, len(centres)):
            if abs(math.dist(centres[i], centres[j]) - 2 * R) <= 1e-6 * R:   # touching: bonded
                s.add("bond", discs=[i, j])
    s.table("output", interval_steps=200, vtk_interval_steps=10000)
    return s


def main():
    path = Path(__file__).with_name("scene.toml")
    text = scene().to_toml()
    if "--check" in sys.argv[1:]:
        if path.read_text() != text:
            print(f"{path} is not what {Path(__file__).name} writes: run it", file=sys.stderr)
            return 1
        return 0
    path.write_text(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
