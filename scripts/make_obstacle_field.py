#!/usr/bin/env python3
"""Writes a generated obstacle field as a map file (docs/map-format.md).

A WIDTH x HEIGHT rectangle with a ROWS x COLS grid of convex SIDES-gons, one per grid cell,
with seeded radius (30-40 % of the cell's smaller side), rotation and centre jitter (at most
5 % of that side), the rules of the engine's make_obstacle_field (maps/generated_maps.h).
Obstacles never touch: at least 10 % of a cell's smaller side lies between neighbours and
5 % between an obstacle and the boundary, so the free space is connected. Coordinates are rounded to 1 mm.

  scripts/make_obstacle_field.py --width 15 --height 10 --rows 2 --cols 3 --sides 6 \\
      --seed 1 --name obstacle_field_15x10 > maps/library/obstacle_field_15x10.json

Then `discoverage validate` checks the file.
"""
import argparse
import json
import math
import random


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--width", type=float, default=15.0)
    ap.add_argument("--height", type=float, default=10.0)
    ap.add_argument("--rows", type=int, default=2)
    ap.add_argument("--cols", type=int, default=3)
    ap.add_argument("--sides", type=int, default=6)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--name", default="obstacle_field")
    a = ap.parse_args()
    if a.width <= 0 or a.height <= 0 or a.rows < 1 or a.cols < 1 or a.sides < 3:
        ap.error("width, height > 0, rows, cols >= 1 and sides >= 3 are required")
    rng = random.Random(a.seed)
    cw, ch = a.width / a.cols, a.height / a.rows
    cell = min(cw, ch)
    obstacles = []
    for r in range(a.rows):
        for c in range(a.cols):
            radius = cell * rng.uniform(0.30, 0.40)
            cx = (c + 0.5) * cw + rng.uniform(-0.05, 0.05) * cell
            cy = (r + 0.5) * ch + rng.uniform(-0.05, 0.05) * cell
            phase = rng.uniform(0.0, 2.0 * math.pi)
            ring = [[round(cx + radius * math.cos(phase + 2 * math.pi * k / a.sides), 3),
                     round(cy + radius * math.sin(phase + 2 * math.pi * k / a.sides), 3)]
                    for k in range(a.sides)]
            obstacles.append(ring)
    doc = {
        "name": a.name,
        "description": f"{a.width:g} m x {a.height:g} m rectangle with a {a.rows} x {a.cols} grid "
                       f"of {a.sides}-gon obstacles (generated, seed {a.seed}): the obstacle field "
                       "of the scaling study (results/scaling/).",
        "source": "scripts/make_obstacle_field.py " + " ".join(
            f"--{k} {v}" for k, v in [("width", f"{a.width:g}"), ("height", f"{a.height:g}"),
                                      ("rows", a.rows), ("cols", a.cols), ("sides", a.sides),
                                      ("seed", a.seed), ("name", a.name)]),
        "boundary": [[0.0, 0.0], [a.width, 0.0], [a.width, a.height], [0.0, a.height]],
        "obstacles": obstacles,
        "start": [[round(0.05 * cell, 3), round(0.05 * cell, 3)]],
    }
    print(json.dumps(doc, indent=2))


if __name__ == "__main__":
    main()
