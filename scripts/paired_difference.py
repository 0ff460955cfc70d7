#!/usr/bin/env python3
"""Paired differences between two batches run from the same starts (docs/batch.md).

Runs are paired by (map, strategy, replicate): a batch's run seed depends only on the batch
seed and the replicate, so two batches with the same seed start the same replicate from the
same positions. For every pair that reached a milestone in both, the difference B − A of
the time to it; printed per map and strategy as mean ± standard error (σ/√n), with the
share of pairs where B is slower, as a markdown table.

  scripts/paired_difference.py build/chapter5/discrete.jsonl build/chapter5/grid_mindist.jsonl \\
      --b-strategy mindist --label-a "exact frontier" --label-b "0.2 m grid frontier"
"""
import argparse
import json
import math
import sys

MILESTONES = ["0.9", "0.95", "0.98", "1.0"]


def load(path):
    runs = {}
    with open(path) as f:
        for line in f:
            r = json.loads(line)
            p = r["params"]
            key = (p.get("map", r.get("map", "")), p.get("strategy", ""), r["replicate"])
            runs[key] = r
    return runs


def short(path):
    return path.rsplit("/", 1)[-1].removesuffix(".json")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("a")
    ap.add_argument("b")
    ap.add_argument("--label-a", default="A")
    ap.add_argument("--label-b", default="B")
    ap.add_argument("--b-strategy", default="",
                    help="B's strategy when its batch fixes it in `base` (not in params)")
    args = ap.parse_args()
    a, b = load(args.a), load(args.b)
    cells = {}
    for (m, s, rep), rb in b.items():
        s = s or args.b_strategy  # a batch that fixes the strategy in its base
        if not s:
            print(f"paired_difference.py: {args.b}: runs without a strategy parameter: give "
                  "--b-strategy", file=sys.stderr)
            return 2
        ra = a.get((m, s, rep))
        if ra is None or ra["seed"] != rb["seed"]:
            continue
        cells.setdefault((m, s), []).append((ra, rb))
    if not cells:
        print("paired_difference.py: no pairs (same map, strategy, replicate and seed)",
              file=sys.stderr)
        return 2
    print(f"B − A: {args.label_b} − {args.label_a}, iterations (or s); mean ± standard error "
          "over the pairs that reached the fraction in both; (slower: share of pairs with B > A)")
    print()
    print("| map | strategy | pairs | " + " | ".join(f"Δ {float(k):.0%}" for k in MILESTONES) + " |")
    print("| --- | --- | ---: |" + " ---: |" * len(MILESTONES))
    for (m, s), pairs in sorted(cells.items()):
        row = []
        for k in MILESTONES:
            d = [rb["milestones"][k] - ra["milestones"][k] for ra, rb in pairs
                 if ra["milestones"].get(k) is not None and rb["milestones"].get(k) is not None]
            if len(d) < 2:
                row.append("—")
                continue
            mean = sum(d) / len(d)
            sd = math.sqrt(sum((x - mean) ** 2 for x in d) / (len(d) - 1))
            slower = sum(1 for x in d if x > 0) / len(d)
            row.append(f"{mean:+.2f} ± {sd / math.sqrt(len(d)):.2f} ({slower:.0%})")
        print(f"| {short(m)} | {s} | {len(pairs)} | " + " | ".join(row) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
