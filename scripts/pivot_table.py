#!/usr/bin/env python3
"""Pivot tables of `discoverage stats --json` output (docs/stats.md) as markdown.

One table per explored fraction (mean ± σ of the time to it, with the number of runs that
reached it when not all did), rows and columns two of the batch's varied parameters; with
--wall one more table of the mean wall time per run (s). Groups that differ in a third
parameter are split into one set of tables per value of the others.

  scripts/pivot_table.py results/failures/stats.json --rows failures --cols strategy
  scripts/pivot_table.py results/scaling/stats.json --rows robots --cols strategy --wall

A `failures` value (a list of {"robot", "t"}) is labelled "k at t = T" ("none" if empty).
"""
import argparse
import json
import sys


def label(key, value):
    if key == "failures":
        if not value:
            return "none"
        times = sorted({f["t"] for f in value})
        return f"{len(value)} at t = " + ", ".join(f"{t:g}" for t in times)
    if key == "map" and isinstance(value, str):
        return value.rsplit("/", 1)[-1].removesuffix(".json")
    return str(value)


def cell(group, fraction):
    m = group["milestones"].get(fraction)
    if not m or m["n"] == 0:
        return "—"
    text = f"{m['mean']:.1f} ± {m['std']:.1f}" if m["n"] > 1 else f"{m['mean']:.1f}"
    return text + ("" if m["n"] == group["runs"] else f" (n={m['n']})")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("stats")
    ap.add_argument("--rows", required=True)
    ap.add_argument("--cols", required=True)
    ap.add_argument("--fractions", default="0.9,1.0")
    ap.add_argument("--wall", action="store_true", help="also a table of the mean wall time")
    ap.add_argument("--title", default="")
    a = ap.parse_args()
    with open(a.stats) as f:
        groups = json.load(f)
    for g in groups:
        for key in (a.rows, a.cols):
            if key not in g["params"]:
                print(f"pivot_table.py: {a.stats}: a group has no parameter '{key}'",
                      file=sys.stderr)
                return 2
    others = {}
    for g in groups:
        rest = json.dumps({k: v for k, v in g["params"].items() if k not in (a.rows, a.cols)},
                          sort_keys=True)
        others.setdefault(rest, []).append(g)
    out = [f"# {a.title}", ""] if a.title else []
    for rest, members in others.items():
        rows, cols = [], []
        for g in members:
            r, c = json.dumps(g["params"][a.rows]), json.dumps(g["params"][a.cols])
            rows += [r] if r not in rows else []
            cols += [c] if c not in cols else []
        at = {(json.dumps(g["params"][a.rows]), json.dumps(g["params"][a.cols])): g
              for g in members}
        fixed = json.loads(rest)
        heading = ", ".join(f"{k} {label(k, v)}" for k, v in fixed.items())
        tables = [(f, f"time to {float(f):.0%}") for f in a.fractions.split(",")]
        if a.wall:
            tables.append(("wall", "wall time per run (s)"))
        for key, what in tables:
            out.append(f"## {what}" + (f", {heading}" if heading else ""))
            out.append("")
            out.append(f"| {a.rows} | " + " | ".join(label(a.cols, json.loads(c)) for c in cols)
                       + " |")
            out.append("| --- |" + " ---: |" * len(cols))
            for r in rows:
                values = []
                for c in cols:
                    g = at.get((r, c))
                    if g is None:
                        values.append("")
                    elif key == "wall":
                        values.append(f"{g['wall_seconds']['mean']:.2f}")
                    else:
                        values.append(cell(g, key))
                out.append(f"| {label(a.rows, json.loads(r))} | " + " | ".join(values) + " |")
            out.append("")
    runs = sorted({g["runs"] for g in groups})
    out.append(f"Mean ± σ over the runs of each cell ({', '.join(map(str, runs))} runs; (n=k): "
               "k runs reached the fraction), in the runs' time unit (iterations in discrete "
               "time).")
    print("\n".join(out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
