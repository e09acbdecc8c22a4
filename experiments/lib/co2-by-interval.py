#!/usr/bin/env python3
"""CO2 per passenger and service, interval by interval through a run, paired against `none`:
does the value of rebalancing change as the fleet drifts away from where it started?

    experiments/lib/co2-by-interval.py EVAL_DIR FLEET [INTERVAL_S=1800] [--svg OUT.svg] > by-interval.md

EVAL_DIR is a `star eval --out` folder (EVAL_DIR/fleet-F/POLICY/seed-S/steps.csv). steps.csv
holds, per 90 s decision step, the run's cumulative requests received and served and the
fleet's cumulative CO2; each interval's figures are the differences of those totals across
it (CO2 by when it was emitted, passengers by when they were served); idle vehicles are the
mean over the interval's decision steps. For every policy and
interval: mean over seeds, and the paired difference to `none` with a 95 % t-interval.
With --svg, also a plot of each policy's service rate and CO2 per passenger by interval.
"""
import csv
import json
import math
import statistics
import sys
from pathlib import Path

from svgplot import COLOURS, Axes, padded
from tinterval import fmt, interval


def fmt_marked(iv):
    return fmt(iv, digits=3, mark=True)


def read_steps(path):
    """(time_s, received, served, co2_kg, idle vehicles) per row (all but the last
    cumulative); a clear error on a bad row."""
    rows = []
    with path.open(newline="") as f:
        for line, row in enumerate(csv.DictReader(f), start=2):
            try:
                rows.append((float(row["time_s"]), int(row["requests_received"]),
                             int(row["requests_served"]), float(row["fleet_co2_kg"]),
                             int(row["idle_vehicles"])))
            except (KeyError, TypeError, ValueError) as e:
                sys.exit(f"{path}:{line}: not a steps.csv row ({e})")
    if not rows:
        sys.exit(f"{path}: no steps")
    return rows


def per_interval(rows, begin_s, width_s):
    """{interval index: (received, served, co2_kg, mean idle vehicles)} from the rows; a row
    is the step that ends at its time_s, so it belongs to the interval that time closes."""
    totals = {}
    idle = {}
    previous = (0, 0, 0.0)
    for time_s, received, served, co2, idle_vehicles in rows:
        k = max(0, math.ceil((time_s - begin_s) / width_s) - 1)
        r, s, c = totals.get(k, (0, 0, 0.0))
        totals[k] = (r + received - previous[0], s + served - previous[1], c + co2 - previous[2])
        idle.setdefault(k, []).append(idle_vehicles)
        previous = (received, served, co2)
    return {k: (*t, statistics.fmean(idle[k])) for k, t in totals.items()}


def main():
    args = sys.argv[1:]
    svg = None
    if "--svg" in args:
        at = args.index("--svg")
        if at + 1 >= len(args):
            sys.exit("--svg needs a file name")
        svg = Path(args[at + 1])
        del args[at:at + 2]
    if len(args) < 2:
        sys.exit(__doc__)
    root, fleet = Path(args[0]), args[1]
    try:
        width_s = float(args[2]) if len(args) > 2 else 1800.0
    except ValueError:
        sys.exit(f"INTERVAL_S: '{args[2]}' is not a number of seconds")
    if width_s <= 0:
        sys.exit(f"INTERVAL_S: {width_s} must be positive")
    fleet_dir = root / f"fleet-{fleet}"
    runs = {}
    start = None
    for steps in sorted(fleet_dir.glob("*/seed-*/steps.csv")):
        policy, seed = steps.parent.parent.name, int(steps.parent.name.split("-")[1])
        metrics = steps.parent / "metrics.json"
        try:
            start = float(json.loads(metrics.read_text())["begin_s"])
        except (OSError, KeyError, TypeError, ValueError) as e:
            sys.exit(f"{metrics}: no begin_s ({e})")
        totals = per_interval(read_steps(steps), start, width_s)
        runs.setdefault(policy, {})[seed] = totals
    if "none" not in runs:
        sys.exit(f"{fleet_dir}: no `none` runs to pair against")
    intervals = sorted({k for by_seed in runs.values() for t in by_seed.values() for k in t})
    policies = ["none"] + sorted(p for p in runs if p != "none")

    def clock(k):
        s = start + k * width_s
        return f"{int(s // 3600) % 24:02d}:{int(s % 3600 // 60):02d}"

    print(f"Fleet {fleet}, intervals of {width_s / 60:.0f} min (`{Path(sys.argv[0]).name} {root} {fleet}`).\n")
    means = {}  # policy -> [(interval, service, co2 per passenger)]
    print("| interval | policy | seeds | requests | idle vehicles | CO2 / passenger (kg) | service | − none: CO2/pax | − none: service |")
    print("|---|---|---|---|---|---|---|---|---|")
    for k in intervals:
        for policy in policies:
            seeds = sorted(s for s, t in runs[policy].items() if k in t and t[k][1] > 0)
            if not seeds:
                continue
            co2_pax = {s: runs[policy][s][k][2] / runs[policy][s][k][1] for s in seeds}
            service = {s: runs[policy][s][k][1] / max(runs[policy][s][k][0], 1) for s in seeds}
            requests = statistics.fmean(runs[policy][s][k][0] for s in seeds)
            idle = statistics.fmean(runs[policy][s][k][3] for s in seeds)
            row = [clock(k), policy, str(len(seeds)), f"{requests:.0f}", f"{idle:.0f}",
                   f"{statistics.fmean(co2_pax.values()):.3f}", f"{statistics.fmean(service.values()):.3f}"]
            means.setdefault(policy, []).append(
                (k, statistics.fmean(service.values()), statistics.fmean(co2_pax.values())))
            if policy == "none":
                row += ["", ""]
            else:
                paired = [s for s in seeds if k in runs["none"].get(s, {}) and runs["none"][s][k][1] > 0]
                if paired:
                    none = runs["none"]
                    row.append(fmt_marked(interval([co2_pax[s] - none[s][k][2] / none[s][k][1] for s in paired])))
                    row.append(fmt_marked(interval([service[s] - none[s][k][1] / max(none[s][k][0], 1) for s in paired])))
                else:
                    row += ["–", "–"]
            print("| " + " | ".join(row) + " |")
    if svg:
        plot(svg, fleet, means, clock)


def plot(path, fleet, means, clock):
    """Service rate (top) and CO2 per passenger (bottom) by interval, a line per policy."""
    ks = [k for series in means.values() for k, _, _ in series]
    x_range = (min(ks) - 0.2, max(ks) + 0.2)
    panels = [(1, "service rate (higher is better)", f"Fleet {fleet}: service rate by interval (mean over seeds)"),
              (2, "CO2 per passenger, kg (lower is better)", f"Fleet {fleet}: CO2 per passenger by interval")]
    first = None
    for i, (column, y_label, title) in enumerate(panels):
        ys = [row[column] for series in means.values() for row in series]
        y_range = padded(min(ys), max(ys))
        axes = Axes(x_range, y_range, title, "interval starting at", y_label, width=860, height=400, top=400 * i,
                    parent=first, canvas=(860, 800), right=200)
        first = first or axes
        axes.x_ticks(range(min(ks), max(ks) + 1), label=clock)
        axes.y_ticks(axes.even_ticks(*y_range, 5), grid=True)
        for j, (policy, series) in enumerate(means.items()):
            colour = COLOURS[j % len(COLOURS)]
            axes.line([(r[0], r[column]) for r in series], colour)
            axes.legend(policy, colour)
    first.save(path)


if __name__ == "__main__":
    main()
