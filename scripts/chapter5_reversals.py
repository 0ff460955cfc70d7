#!/usr/bin/env python3
"""Direction reversals of the robots in a traced batch (results/chapter5/README.md).

A reversal is an iteration whose step points back along the previous one (cosine of the angle
between Δp_k and Δp_{k+1} below −0.9): a robot bouncing across an equilibrium of its law. For
each group (map, strategy, and the grid options frontier_cell / grid_metric when they vary) it
prints the share of robot steps that reverse (before the map is explored), the mean turning
angle between successive steps (the zig-zag of §5.4), the share of steps in fallback mode,
and the places with the most reversals (rounded to 0.5 m).

    scripts/chapter5_reversals.py build/chapter5/traced.jsonl
"""
import collections
import json
import math
import pathlib
import sys


def main():
    results = pathlib.Path(sys.argv[1])
    steps = collections.Counter()
    reversals = collections.Counter()
    fallback = collections.Counter()
    places = collections.defaultdict(collections.Counter)
    turning = collections.Counter()  # sum of turning angles, degrees
    for line in results.read_text().splitlines():
        if not line.strip():
            continue
        r = json.loads(line)
        if "trace" not in r:
            sys.exit("chapter5_reversals: the batch kept no traces (keep: \"trace\")")
        p = r["params"]
        grid = ""
        if "frontier_cell" in p:
            grid = "exact" if not p["frontier_cell"] else \
                f"cells {p['frontier_cell']:g} m, {p.get('grid_metric', 'geodesic')}"
        key = (p["map"].rsplit("/", 1)[-1].removesuffix(".json"), p.get("strategy", "mindist"), grid)
        samples = json.loads((results.parent / r["trace"]).read_text())["samples"]
        for i in range(len(samples[0]["robots"])):
            p = [s["robots"][i]["position"] for s in samples]
            for k in range(1, len(p) - 1):
                if samples[k]["explored_fraction"] >= 1.0 - 1e-6:
                    break
                a = (p[k][0] - p[k - 1][0], p[k][1] - p[k - 1][1])
                b = (p[k + 1][0] - p[k][0], p[k + 1][1] - p[k][1])
                la, lb = math.hypot(*a), math.hypot(*b)
                if la < 1e-9 or lb < 1e-9:
                    continue
                steps[key] += 1
                cosine = max(-1.0, min(1.0, (a[0] * b[0] + a[1] * b[1]) / (la * lb)))
                turning[key] += math.degrees(math.acos(cosine))
                fallback[key] += samples[k]["robots"][i]["mode"] == "fallback"
                if (a[0] * b[0] + a[1] * b[1]) / (la * lb) < -0.9:
                    reversals[key] += 1
                    places[key][(round(p[k][0] * 2) / 2, round(p[k][1] * 2) / 2)] += 1
    with_grid = any(key[2] for key in steps)
    print("| map | strategy |" + (" frontier |" if with_grid else "") +
          " robot steps | reversals | mean turn (°) | in fallback | most reversals at (x, y): count |")
    print("| --- | --- |" + (" --- |" if with_grid else "") + " ---: | ---: | ---: | ---: | --- |")
    for key in sorted(steps):
        top = ", ".join(f"({x:g}, {y:g}): {n}" for (x, y), n in places[key].most_common(4))
        grid = f" {key[2]} |" if with_grid else ""
        print(f"| {key[0]} | {key[1]} |{grid} {steps[key]} | {reversals[key] / steps[key]:.3f} | "
              f"{turning[key] / steps[key]:.1f} | {fallback[key] / steps[key]:.3f} | {top} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
