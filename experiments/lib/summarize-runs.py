#!/usr/bin/env python3
"""Tables of `star sim` runs: mean ± std over seeds per (scenario, policy, fleet).

    experiments/lib/summarize-runs.py DIR [DIR ...] > table.md

Each DIR holds run folders named SCENARIO-POLICY-fFLEET-sSEED with metrics.json, steps.csv
and trips.csv. Figures missing from older runs' metrics.json (rebalancing moves, the
planner's bias) are recomputed from steps.csv/trips.csv where those files allow it, so runs
of an older binary can stand beside new ones; a figure that cannot be recovered shows "–".
"""
import csv
import json
import math
import re
import statistics
import sys
from pathlib import Path

NAME = re.compile(r"^(?P<scenario>.+)-(?P<policy>[a-z0-9]+)-f(?P<fleet>\d+)-s(?P<seed>\d+)$")


def median(values):
    return statistics.median(values) if values else None


def run_figures(run):
    m = json.loads((run / "metrics.json").read_text())
    metrics = m["metrics"]
    hours = (m["end_s"] - m["begin_s"]) / 3600
    trips = list(csv.DictReader((run / "trips.csv").open())) if (run / "trips.csv").exists() else []
    steps = list(csv.DictReader((run / "steps.csv").open())) if (run / "steps.csv").exists() else []
    waits = [float(t["wait_s"]) for t in trips]
    # Planned / actual wait since the request (both runs' trips.csv have it).
    ratio = [float(t["planned_wait_s"]) / float(t["wait_s"]) for t in trips
             if t["planned_wait_s"] and float(t["wait_s"]) >= 30]
    fleet = metrics.get("fleet_size") or 1
    moves = metrics.get("rebalancing_moves_per_vehicle")
    if moves is None and steps and m["policy"] in ("ha", "random"):
        # Older runs log decisions, not moves; for these policies every decision was a move
        # (to the target region's one representative edge).
        moves = sum(int(s["rebalanced"]) for s in steps) / fleet
    received = metrics["requests_received"] or 1
    within = metrics.get("service_rate_within_wait")
    if within is None and waits:
        within = sum(1 for w in waits if w <= 180.0) / received
    return {
        "co2": metrics.get("co2_per_passenger_kg"),
        "sr": metrics.get("service_rate"),
        "sr_w": within,
        "km": metrics.get("average_travel_distance_km"),
        "delay": metrics.get("average_travel_delay_s"),
        "wait": metrics.get("average_waiting_time_s"),
        "moves": moves,
        "reb_km": metrics.get("rebalancing_km_per_vehicle"),
        "edges": metrics.get("distinct_edges_occupied"),
        "max_edge": metrics.get("max_vehicles_per_target_edge"),
        "teleports": metrics.get("teleports"),
        "stuck": metrics.get("stuck_vehicle_s"),
        "pa_pickup": metrics.get("planned_over_actual_pickup_median"),
        "pa_pickup90": metrics.get("planned_over_actual_pickup_p90"),
        "pa_wait": median(ratio),
        "wall_h": m["timing"]["total_s"] / hours,
        "requests_h": metrics["requests_received"] / hours,
    }


COLUMNS = [
    ("co2", "CO2/pax kg", 3), ("sr", "service", 3), ("sr_w", "within W", 3), ("km", "km/veh", 2),
    ("delay", "delay s", 1), ("wait", "wait s", 1), ("moves", "moves/veh", 2), ("reb_km", "reb km/veh", 2),
    ("edges", "edges occ.", 0), ("max_edge", "max/edge", 0), ("teleports", "teleports", 1),
    ("stuck", "stuck s", 0), ("pa_pickup", "plan/act pickup", 3), ("pa_pickup90", "p90", 3),
    ("pa_wait", "plan/act wait", 3), ("wall_h", "wall s/sim h", 0), ("requests_h", "req/h", 0),
]


def cell(values, digits):
    values = [v for v in values if v is not None and not (isinstance(v, float) and math.isnan(v))]
    if not values:
        return "–"
    mean = statistics.fmean(values)
    if len(values) == 1:
        return f"{mean:.{digits}f}"
    return f"{mean:.{digits}f} ± {statistics.stdev(values):.{digits}f}"


def main(dirs):
    groups = {}
    for d in dirs:
        label = Path(d).name
        for run in sorted(Path(d).iterdir()):
            match = NAME.match(run.name)
            if not (run.is_dir() and match and (run / "metrics.json").exists()):
                continue
            key = (match["scenario"], int(match["fleet"]), match["policy"], label)
            groups.setdefault(key, []).append(run_figures(run))
    print("| scenario | fleet | policy | runs | seeds | " + " | ".join(c[1] for c in COLUMNS) + " |")
    print("|" + "---|" * (len(COLUMNS) + 5))
    for (scenario, fleet, policy, label), runs in sorted(groups.items()):
        cells = [cell([r[k] for r in runs], digits) for k, _, digits in COLUMNS]
        print(f"| {scenario} | {fleet} | {policy} | {label} | {len(runs)} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
