#!/usr/bin/env python3
"""The world × policy table of experiments/does-rebalancing-pay-when-idling-is-not-free/README.md,
from the runs of experiments/does-rebalancing-pay-when-idling-is-not-free/run.sh:

    experiments/does-rebalancing-pay-when-idling-is-not-free/tables.py OUT > worlds.md

Every OUT/*/fleet-*/POLICY/seed-S/metrics.json is one run; its world is the `idle_mode` it
records, with "(calibrated congestion)" when its scenario is `lower-manhattan-realistic`. `none`'s curb-idling runs, where the bridge did not run them (stage 4 does), are its
park-anywhere runs with the hours it stood booked at the curb-idling rate (the same motion:
only the engine differs); OUT/check holds a real
curb-idling `none` run to compare with that. Means with 95 % t-intervals over seeds, and every
policy − none paired by seed (* where the interval excludes 0).
"""
import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "lib"))
from tinterval import fmt, interval  # noqa: E402

# IdleMode::CURB_IDLE_CO2_G_PER_S: 0.275 gal/h × 8.887 kg/gal.
CURB_IDLE_CO2_G_PER_S = 0.275 * 8887.0 / 3600.0
IDLE_MODES = ["park-anywhere", "parking", "curb-idling", "cruise"]
CONGESTED_SCENARIO = "lower-manhattan-realistic"
CONGESTED = " (calibrated congestion)"
WORLDS = IDLE_MODES + [mode + CONGESTED for mode in IDLE_MODES]
COLUMNS = [
    ("co2_pax", "CO2 / passenger (kg)", 3),
    ("system", "system CO2 / request (kg)", 3),
    ("pax_km", "CO2 / passenger-km (kg)", 4),
    ("service", "service rate", 3),
    ("moves", "moves / vehicle", 2),
    ("idle_km", "idle km / vehicle", 1),
    ("standing_h", "standing h / vehicle", 2),
]
DUTIES = [("occupied", "occupied_co2_share"), ("to pickup", "to_pickup_co2_share"),
          ("rebalancing", "rebalancing_co2_share"), ("idle", "idle_co2_share")]


def figures(m):
    """The table's figures of one run's metrics, with the CO2 by duty in kg per passenger."""
    cpp = m.get("co2_per_passenger_kg")
    f = {
        "co2_pax": cpp,
        "system": m.get("system_co2_per_request_kg"),
        "pax_km": m.get("co2_per_passenger_km_kg"),
        "service": m.get("service_rate"),
        "moves": m.get("rebalancing_moves_per_vehicle"),
        "idle_km": m.get("idle_km_per_vehicle"),
        "standing_h": m.get("idle_standing_h_per_vehicle"),
    }
    for duty, key in DUTIES:
        f[duty] = cpp * m.get(key, 0.0) if cpp is not None else None
    return f


def at_the_curb(m):
    """`m` (a park-anywhere run) with every hour stood booked at the curb-idling rate."""
    fleet = m["fleet_size"]
    extra_kg = CURB_IDLE_CO2_G_PER_S * m["idle_standing_h_per_vehicle"] * fleet * 3600 / 1000
    old = m["fleet_co2_kg"]
    new = old + extra_kg
    c = dict(m)
    c["fleet_co2_kg"] = new
    served = m["requests_served"]
    c["co2_per_passenger_kg"] = new / served if served else None
    if m.get("system_co2_per_request_kg") is not None:
        c["system_co2_per_request_kg"] = (m["system_co2_per_request_kg"]
                                          + extra_kg / m["requests_received"])
    if m.get("co2_per_passenger_km_kg"):
        c["co2_per_passenger_km_kg"] = m["co2_per_passenger_km_kg"] * new / old
    for _, key in DUTIES:
        c[key] = m.get(key, 0.0) * old / new
    c["idle_co2_share"] = (m.get("idle_co2_share", 0.0) * old + extra_kg) / new
    return c


def load(root):
    """{world: {policy: {seed: metrics}}} and the check runs {seed: metrics}."""
    runs, check = {}, {}
    for path in sorted(root.glob("*/fleet-*/*/seed-*/metrics.json")):
        report = json.loads(path.read_text())
        world = report.get("idle_mode", "park-anywhere")
        if report.get("scenario") == CONGESTED_SCENARIO:
            world += CONGESTED
        policy = path.parent.parent.name
        seed = int(path.parent.name.split("-")[1])
        if path.parents[3].name == "check":
            check[seed] = report["metrics"]
            continue
        metrics = dict(report["metrics"])
        hours = (report["end_s"] - report["begin_s"]) / 3600
        metrics["_wall_s_per_hour"] = report["timing"]["total_s"] / hours
        metrics["_sumo_share"] = report["timing"]["sumo_step_s"] / report["timing"]["total_s"]
        runs.setdefault(world, {}).setdefault(policy, {})[seed] = metrics
    # Without a `none` run by the bridge at the curb (stage 4 has one), it is derived.
    none = runs.get("park-anywhere", {}).get("none")
    if none and "none" not in runs.get("curb-idling", {}):
        runs.setdefault("curb-idling", {})["none"] = {
            s: dict(at_the_curb(m), _derived=True) for s, m in none.items()}
    return runs, check


def level(iv, digits):
    if iv is None:
        return "–"
    m, lo, hi = iv
    return f"{m:.{digits}f}" if lo is None else f"{m:.{digits}f} ± {(hi - lo) / 2:.{digits}f}"


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    root = Path(sys.argv[1])
    runs, check = load(root)
    if not runs:
        sys.exit(f"{root}: no */fleet-*/POLICY/seed-S/metrics.json (experiments/does-rebalancing-pay-when-idling-is-not-free/run.sh's output?)")
    print("Means ± 95 % CI half-width over seeds (n = seeds).\n")
    print("| world | policy | n | " + " | ".join(t for _, t, _ in COLUMNS) + " |")
    print("|---|---|---|" + "---|" * len(COLUMNS))
    for world in WORLDS:
        for policy, seeds in sorted(runs.get(world, {}).items()):
            f = [figures(m) for m in seeds.values()]
            cells = [level(interval(x[k] for x in f if x[k] is not None), d) for k, _, d in COLUMNS]
            print(f"| {world} | {policy} | {len(f)} | " + " | ".join(cells) + " |")
    print("\n## − none, paired by seed\n")
    print("| world | policy | n | " + " | ".join(t for _, t, _ in COLUMNS) + " |")
    print("|---|---|---|" + "---|" * len(COLUMNS))
    for world in WORLDS:
        by_policy = runs.get(world, {})
        base = by_policy.get("none", {})
        for policy, seeds in sorted(by_policy.items()):
            if policy == "none":
                continue
            common = sorted(set(seeds) & set(base))
            cells = []
            for k, _, d in COLUMNS:
                diffs = [figures(seeds[s])[k] - figures(base[s])[k] for s in common
                         if figures(seeds[s])[k] is not None and figures(base[s])[k] is not None]
                cells.append(fmt(interval(diffs), d, mark=True))
            print(f"| {world} | {policy} | {len(common)} | " + " | ".join(cells) + " |")
    print("\n## CO2 per served passenger by duty (kg)\n")
    names = [d for d, _ in DUTIES]
    print("| world | policy | " + " | ".join(names) + " |")
    print("|---|---|" + "---|" * len(names))
    for world in WORLDS:
        for policy, seeds in sorted(runs.get(world, {}).items()):
            f = [figures(m) for m in seeds.values()]
            cells = [level(interval(x[k] for x in f if x[k] is not None), 3) for k in names]
            print(f"| {world} | {policy} | " + " | ".join(cells) + " |")
    print("\n## Cost: wall time per simulated hour (two runs at once on 2 cores)\n")
    print("| world | policy | runs | s per simulated hour | SUMO stepping share |")
    print("|---|---|---|---|---|")
    for world in WORLDS:
        for policy, seeds in sorted(runs.get(world, {}).items()):
            walls = [m["_wall_s_per_hour"] for m in seeds.values() if "_wall_s_per_hour" in m]
            if not walls or any(m.get("_derived") for m in seeds.values()):
                continue  # derived runs cost nothing of their own
            share = [m["_sumo_share"] for m in seeds.values()]
            print(f"| {world} | {policy} | {len(walls)} | {sum(walls) / len(walls):.0f} "
                  f"({min(walls):.0f}–{max(walls):.0f}) | {100 * sum(share) / len(share):.0f} % |")
    for world in (w for w in WORLDS if w.startswith("parking") and runs.get(w)):
        print(f"\n## {world}: how the fleet used its legal places (`metrics.parking`)\n")
        print("| policy | runs | spaces | most spaces held at once | fullest place (share) | searches with no free place in reach |")
        print("|---|---|---|---|---|---|")
        for policy, seeds in sorted(runs[world].items()):
            use = [m["parking"] for m in seeds.values() if m.get("parking")]
            if not use:
                continue
            spaces = use[0]["spaces"]
            print(f"| {policy} | {len(use)} | {spaces} | {max(u['peak_spaces_held'] for u in use)} | "
                  f"{max(u['peak_place_fill'] for u in use):.2f} | "
                  f"{sum(u['searches_without_space'] for u in use) / len(use):.1f} (mean) |")
    if check:
        print("\n## Check: `none` in curb-idling, run by the bridge, against its park-anywhere "
              "run with the standing hours booked\n")
        print("| seed | fleet CO2 booked by the bridge (kg) | park-anywhere + standing (kg) | service (bridge / derived) |")
        print("|---|---|---|---|")
        derived = runs.get("curb-idling", {}).get("none", {})
        for seed, m in sorted(check.items()):
            d = derived.get(seed)
            print(f"| {seed} | {m['fleet_co2_kg']:.3f} | "
                  + (f"{d['fleet_co2_kg']:.3f} | {m['service_rate']:.4f} / {d['service_rate']:.4f} |"
                     if d else "– | – |"))


if __name__ == "__main__":
    main()
