#!/usr/bin/env python3
"""Tables 5.1/5.2 of the thesis beside the engine's (results/chapter5/README.md).

Reads the output of `discoverage stats --json` and prints, per map, the mean ± σ of the
iterations (or seconds) to 90/95/98/100 % for MinDist, centroidal and orientation DisCoverage
next to the thesis's values, with the difference of the means in units of the thesis's σ.

    scripts/chapter5_tables.py results/chapter5/stats.json [--title "discrete time"]
        [--override results/chapter5/stats_grid_mindist.json --override-strategy mindist]

--override: the groups of a second stats file replace those of the same map and strategy
(e.g. MinDist on the grid frontier, frontier_cell 0.2, in place of the exact MinDist).
"""
import argparse
import json
import sys

# Thesis, Tables 5.1 (convex) and 5.2 (four rooms): (mean, σ) per milestone and strategy.
THESIS = {
    "convex_15x10": {
        "mindist": [(87.27, 11.83), (99.34, 13.24), (109.43, 14.66), (132.36, 15.46)],
        "centroidal": [(74.00, 11.75), (86.79, 13.48), (98.81, 14.93), (122.51, 15.25)],
        "orientation": [(79.17, 12.55), (93.97, 13.57), (107.58, 14.61), (132.33, 15.16)],
    },
    "four_rooms_15x10": {
        "mindist": [(107.91, 22.45), (122.42, 23.35), (135.50, 23.35), (160.16, 22.73)],
        "centroidal": [(98.72, 21.07), (114.46, 21.61), (129.82, 20.56), (158.29, 19.69)],
        "orientation": [(91.53, 21.25), (106.37, 21.37), (124.74, 19.27), (159.13, 19.40)],
    },
}
MILESTONES = ["0.9", "0.95", "0.98", "1.0"]
STRATEGIES = ["mindist", "centroidal", "orientation"]


def map_key(path):
    return path.rsplit("/", 1)[-1].removesuffix(".json")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("stats")
    parser.add_argument("--title", default="")
    parser.add_argument("--override", default="")
    parser.add_argument("--override-strategy", default="",
                        help="the override's strategy when its batch fixes it in `base`")
    args = parser.parse_args()
    groups = json.load(open(args.stats))
    if args.override:
        extra = json.load(open(args.override))
        for g in extra:
            if "strategy" not in g["params"] and args.override_strategy:
                g["params"]["strategy"] = args.override_strategy
        groups += extra  # later groups win below
    ours = {}
    for g in groups:
        m, s = map_key(g["params"].get("map", "")), g["params"].get("strategy", "")
        ours[(m, s)] = g
    for m, table in THESIS.items():
        print(f"### {m}{' — ' + args.title if args.title else ''}\n")
        runs = {s: ours[(m, s)]["runs"] for s in STRATEGIES if (m, s) in ours}
        print("| explored | " + " | ".join(f"{s} thesis | {s} engine (n = {runs.get(s, 0)})"
                                          for s in STRATEGIES) + " |")
        print("| --- |" + " ---: | ---: |" * len(STRATEGIES))
        for k, key in enumerate(MILESTONES):
            cells = []
            for s in STRATEGIES:
                tm, ts = table[s][k]
                cells.append(f"{tm:.2f} ± {ts:.2f}")
                g = ours.get((m, s))
                if g is None or g["milestones"][key]["mean"] is None:
                    cells.append("-")
                    continue
                mean, std = g["milestones"][key]["mean"], g["milestones"][key]["std"] or 0.0
                cells.append(f"{mean:.2f} ± {std:.2f} ({(mean - tm) / ts:+.2f} σ)")
            print(f"| {float(key) * 100:.0f} % | " + " | ".join(cells) + " |")
        order = lambda means: " < ".join(s for s, _ in sorted(means.items(), key=lambda x: x[1]))
        thesis90 = {s: table[s][0][0] for s in STRATEGIES}
        ours90 = {s: ours[(m, s)]["milestones"]["0.9"]["mean"] for s in STRATEGIES if (m, s) in ours}
        print(f"\nOrder at 90 %: thesis {order(thesis90)}; engine {order(ours90)}.\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
