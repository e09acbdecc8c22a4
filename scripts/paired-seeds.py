#!/usr/bin/env python3
"""Paired differences POLICY − BASELINE on the seeds both have run, for when one of them has
fewer seeds than `star eval` was asked for (an evaluation stopped early: `star eval` writes its
tables only when every run has finished).

    scripts/paired-seeds.py EVAL_DIR FLEET POLICY BASELINE [METRIC ...] > paired-partial.md

EVAL_DIR is a `star eval --out` folder (EVAL_DIR/fleet-F/POLICY/seed-S/metrics.json). METRIC
names keys of metrics.json's `metrics` (default: co2_per_passenger_kg service_rate). Prints
a Markdown table: per metric the seeds paired, each side's mean, and the mean difference with
its 95 % t-interval (`*` when it excludes 0).
"""
import json
import sys
from pathlib import Path

from tinterval import fmt, interval

DEFAULT_METRICS = ["co2_per_passenger_kg", "service_rate"]


def seeds_of(policy_dir):
    """{seed: metrics} of one policy's finished runs."""
    found = {}
    for path in sorted(policy_dir.glob("seed-*/metrics.json")):
        try:
            found[int(path.parent.name.split("-")[1])] = json.loads(path.read_text())["metrics"]
        except (ValueError, KeyError, json.JSONDecodeError) as e:
            sys.exit(f"{path}: not a finished run's metrics.json ({e})")
    return found


def main():
    if len(sys.argv) < 5:
        sys.exit(__doc__)
    root, fleet, policy, baseline = Path(sys.argv[1]), sys.argv[2], sys.argv[3], sys.argv[4]
    metrics = sys.argv[5:] or DEFAULT_METRICS
    sides = {}
    for name in (policy, baseline):
        folder = root / f"fleet-{fleet}" / name
        sides[name] = seeds_of(folder)
        if not sides[name]:
            sys.exit(f"{folder}: no finished runs")
    paired = sorted(set(sides[policy]) & set(sides[baseline]))
    if len(paired) < 2:
        sys.exit(f"{policy} and {baseline} share {len(paired)} seed(s) at fleet {fleet}: "
                 "a paired interval needs 2")
    print(f"Fleet {fleet}, {policy} − {baseline}, paired on seeds "
          f"{', '.join(str(s) for s in paired)}.\n")
    print(f"| metric | seeds | {policy} | {baseline} | − {baseline} |")
    print("|---|---|---|---|---|")
    for metric in metrics:
        try:
            a = [float(sides[policy][s][metric]) for s in paired]
            b = [float(sides[baseline][s][metric]) for s in paired]
        except (KeyError, TypeError):
            sys.exit(f"metric '{metric}' is missing from some run of {policy} or {baseline}")
        diff = interval(x - y for x, y in zip(a, b))
        print(f"| {metric} | {len(paired)} | {sum(a) / len(a):.3f} | {sum(b) / len(b):.3f} "
              f"| {fmt(diff, 3, mark=True)} |")


if __name__ == "__main__":
    main()
