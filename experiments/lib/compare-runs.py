#!/usr/bin/env python3
"""Are two `star eval --out` folders the same runs? For every fleet/policy/seed both hold,
compares metrics.json (wall times and run ids aside) and trips.csv, and prints a Markdown
table: identical or not, the first metrics that differ, CO2 per passenger and requests
served in each, and the dispatch calls the clock stopped (`dispatch_timed_out`).

    experiments/lib/compare-runs.py EVAL_DIR_A EVAL_DIR_B
"""
import json
import sys
from pathlib import Path

CLOCK_FIELDS = {"run", "timing"}


def runs(root):
    """{(fleet, policy, seed): run folder} of an eval folder."""
    found = {}
    for metrics in sorted(root.glob("fleet-*/*/seed-*/metrics.json")):
        seed_dir = metrics.parent
        key = (seed_dir.parent.parent.name, seed_dir.parent.name, seed_dir.name)
        found[key] = seed_dir
    return found


def flatten(value, prefix=""):
    """{"a.b": leaf} of a JSON value, so differences can be named."""
    if isinstance(value, dict):
        out = {}
        for k, v in value.items():
            out.update(flatten(v, f"{prefix}{k}."))
        return out
    return {prefix.rstrip("."): value}


def load(run_dir):
    report = json.loads((run_dir / "metrics.json").read_text())
    for field in CLOCK_FIELDS:
        report.pop(field, None)
    trips = (run_dir / "trips.csv").read_text() if (run_dir / "trips.csv").exists() else ""
    return report, trips


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    a_root, b_root = Path(sys.argv[1]), Path(sys.argv[2])
    a_runs, b_runs = runs(a_root), runs(b_root)
    common = sorted(set(a_runs) & set(b_runs))
    if not common:
        sys.exit(f"{a_root} and {b_root} share no fleet-*/POLICY/seed-*/metrics.json")
    print(f"A = {a_root}, B = {b_root}\n")
    print("| run | identical | CO2/pax A (kg) | CO2/pax B (kg) | served A | served B "
          "| clock-stopped dispatches A / B | first differing fields |")
    print("|---|---|---|---|---|---|---|---|")
    same = 0
    for key in common:
        (a, a_trips), (b, b_trips) = load(a_runs[key]), load(b_runs[key])
        fa, fb = flatten(a), flatten(b)
        differing = sorted(k for k in set(fa) | set(fb) if fa.get(k) != fb.get(k))
        if a_trips != b_trips:
            differing.append("trips.csv")
        same += not differing
        m_a, m_b = a["metrics"], b["metrics"]
        print(f"| {'/'.join(key)} | {'yes' if not differing else 'no'} "
              f"| {m_a['co2_per_passenger_kg']:.4f} | {m_b['co2_per_passenger_kg']:.4f} "
              f"| {m_a['requests_served']} | {m_b['requests_served']} "
              f"| {a.get('dispatch_timed_out', '?')} / {b.get('dispatch_timed_out', '?')} "
              f"| {', '.join(differing[:4]) or '—'} |")
    print(f"\n{same} of {len(common)} runs identical.")


if __name__ == "__main__":
    main()
