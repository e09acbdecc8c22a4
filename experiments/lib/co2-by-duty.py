#!/usr/bin/env python3
"""Where each policy's CO2 per passenger goes: with a passenger on board, empty on the way to
a pickup, on rebalancing trips, and idle, each in kg per served passenger, and the paired
difference of each part against `none` on the same seeds.

    experiments/lib/co2-by-duty.py EVAL_DIR [FLEET] > co2-by-duty.md

EVAL_DIR is a `star eval --out` folder (EVAL_DIR/fleet-F/POLICY/seed-S/metrics.json) whose
runs recorded `occupied_co2_share` (the bridge books every gram to a duty). The occupied part
is what the served passengers' own rides cost: rebalancing can only ever remove the other
parts, so `none`'s empty-pickup and idle parts bound what any positioning can save for the
same rides. The last column, where the runs recorded it, is the share of served passengers
who were pooled (shared their vehicle with another passenger for part of the ride): the part
of the occupied CO2 that pooling splits. Means with 95 % t-intervals over seeds.
"""
import json
import sys

from evaldir import folder_and_fleets
from tinterval import fmt, interval

DUTIES = [("occupied", "occupied_co2_share"), ("to pickup", "to_pickup_co2_share"),
          ("rebalancing", "rebalancing_co2_share"), ("idle", "idle_co2_share")]


def runs(fleet_dir):
    """{policy: {seed: {duty: kg per served passenger}}}, from runs that served someone."""
    out, skipped = {}, []
    for path in sorted(fleet_dir.glob("*/seed-*/metrics.json")):
        policy, seed = path.parent.parent.name, int(path.parent.name.split("-")[1])
        m = json.loads(path.read_text())["metrics"]
        if "occupied_co2_share" not in m:
            skipped.append(path)
            continue
        cpp = m.get("co2_per_passenger_kg")
        if cpp is None:
            continue
        parts = {duty: cpp * m.get(key, 0.0) for duty, key in DUTIES}
        parts["total"] = cpp
        if "pooled_share" in m:
            parts["pooled share"] = m["pooled_share"]
        out.setdefault(policy, {})[seed] = parts
    if skipped:
        print(f"{len(skipped)} runs under {fleet_dir} predate the CO2-by-duty shares "
              f"(first: {skipped[0]}); left out", file=sys.stderr)
    return out


def level(iv):
    """'m [lo, hi]' of a quantity that is never negative."""
    m, lo, hi = iv
    return f"{m:.3f}" if lo is None else f"{m:.3f} [{lo:.3f}, {hi:.3f}]"


def main():
    root, fleets = folder_and_fleets(__doc__)
    for fleet in fleets:
        by_policy = runs(root / f"fleet-{fleet}")
        if not by_policy:
            sys.exit(f"{root}/fleet-{fleet}: no runs with CO2-by-duty shares")
        names = [d for d, _ in DUTIES] + ["total"]
        if all("pooled share" in s for seeds in by_policy.values() for s in seeds.values()):
            names.append("pooled share")
        print(f"## Fleet {fleet}: CO2 per served passenger by duty (kg)\n")
        print("| policy | seeds | " + " | ".join(names) + " |")
        print("|---|---|" + "---|" * len(names))
        for policy, seeds in sorted(by_policy.items()):
            cells = [level(interval(s[d] for s in seeds.values())) for d in names]
            print(f"| {policy} | {len(seeds)} | " + " | ".join(cells) + " |")
        base = by_policy.get("none")
        if not base:
            print("\n(no `none` runs to pair with)\n")
            continue
        print(f"\n### Fleet {fleet}: − none, paired by seed (kg per passenger; * the "
              "interval excludes 0)\n")
        print("| policy | seeds | " + " | ".join(names) + " |")
        print("|---|---|" + "---|" * len(names))
        for policy, seeds in sorted(by_policy.items()):
            if policy == "none":
                continue
            paired = sorted(set(seeds) & set(base))
            cells = [fmt(interval(seeds[s][d] - base[s][d] for s in paired), 3, mark=True)
                     for d in names]
            print(f"| {policy} | {len(paired)} | " + " | ".join(cells) + " |")
        print()


if __name__ == "__main__":
    main()
