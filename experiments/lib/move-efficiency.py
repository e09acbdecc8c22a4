#!/usr/bin/env python3
"""What each rebalancing move buys, paired against `none` on the same seeds: the arithmetic
behind "does rebalancing pay here at all".

    experiments/lib/move-efficiency.py EVAL_DIR [FLEET] > moves.md

EVAL_DIR is a `star eval --out` folder (EVAL_DIR/fleet-F/POLICY/seed-S/metrics.json). For
each policy and seed it takes the difference to `none` in passengers served and in fleet
CO2, and the number of rebalancing moves. CO2 per passenger falls below `none`'s exactly when
the extra CO2 per extra passenger is below `none`'s CO2 per passenger, so the table shows
both, and how many extra passengers 100 moves bought. Means with 95 % t-intervals over seeds.
"""
import json
import statistics
import sys

from evaldir import folder_and_fleets
from tinterval import fmt, interval


def runs(fleet_dir):
    out = {}
    for metrics in sorted(fleet_dir.glob("*/seed-*/metrics.json")):
        policy, seed = metrics.parent.parent.name, int(metrics.parent.name.split("-")[1])
        m = json.loads(metrics.read_text())["metrics"]
        out.setdefault(policy, {})[seed] = {
            "served": m["requests_served"],
            "co2": m["fleet_co2_kg"],
            "moves": m.get("rebalancing_moves_per_vehicle", 0.0) * m["fleet_size"],
        }
    return out


def main():
    root, fleets = folder_and_fleets(__doc__)
    for fleet in fleets:
        by_policy = runs(root / f"fleet-{fleet}")
        base = by_policy.get("none")
        if not base:
            sys.exit(f"{root}/fleet-{fleet}: no runs of `none` to pair with")
        base_cpp = statistics.fmean(r["co2"] / r["served"] for r in base.values() if r["served"])
        print(f"## Fleet {fleet}: what the moves bought, paired against `none`\n")
        print(f"`none` emits {base_cpp:.3f} kg CO2 per passenger; a policy's CO2 per passenger "
              "is lower exactly when its extra CO2 per extra passenger is below that.\n")
        print("| policy | seeds | moves per run | extra passengers per run | extra CO2 per run (kg) "
              "| extra passengers per 100 moves | extra CO2 per extra passenger (kg) |")
        print("|---|---|---|---|---|---|---|")
        for policy, seeds in sorted(by_policy.items()):
            if policy == "none":
                continue
            paired = sorted(set(seeds) & set(base))
            d_served = [seeds[s]["served"] - base[s]["served"] for s in paired]
            d_co2 = [seeds[s]["co2"] - base[s]["co2"] for s in paired]
            moves = [seeds[s]["moves"] for s in paired]
            total_moves, total_served = sum(moves), sum(d_served)
            per_100 = 100 * total_served / total_moves if total_moves else None
            per_pax = sum(d_co2) / total_served if total_served > 0 else None
            print(f"| {policy} | {len(paired)} | {statistics.fmean(moves):.1f} | {fmt(interval(d_served), 1)} "
                  f"| {fmt(interval(d_co2))} | {'–' if per_100 is None else f'{per_100:+.1f}'} "
                  f"| {'– (no extra passenger)' if per_pax is None else f'{per_pax:.2f}'} |")
        print()


if __name__ == "__main__":
    main()
