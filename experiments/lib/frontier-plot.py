#!/usr/bin/env python3
"""CO2 per passenger against service rate for policies of several `star eval` runs on one
plot (mean with 95 % intervals over seeds): the trade-off that the yardsticks trace.

    experiments/lib/frontier-plot.py OUT.svg FLEET LABEL=TABLE3_CSV:POLICY [LABEL=…]

TABLE3_CSV is a `star eval` table3.csv; POLICY the policy's name in it. Plain SVG, no
plotting library needed.
"""
import csv
import sys
from pathlib import Path

from svgplot import Axes, padded


def point(table, fleet, policy):
    rows = {}
    with open(table, newline="") as f:
        for r in csv.DictReader(f):
            if r["fleet"] == fleet and r["policy"] == policy:
                rows[r["metric"]] = r
    try:
        c, s = rows["co2_per_passenger_kg"], rows["service_rate"]
    except KeyError:
        sys.exit(f"{table}: no fleet {fleet} policy '{policy}' rows")
    f = lambda r, k: float(r[k])
    return (f(s, "mean"), f(s, "ci95_low"), f(s, "ci95_high"),
            f(c, "mean"), f(c, "ci95_low"), f(c, "ci95_high"))


def main():
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    out, fleet = Path(sys.argv[1]), sys.argv[2]
    points = []
    for arg in sys.argv[3:]:
        label, _, rest = arg.partition("=")
        table, _, policy = rest.rpartition(":")
        if not label or not table or not policy:
            sys.exit(f"'{arg}': expected LABEL=TABLE3_CSV:POLICY")
        points.append((label, point(table, fleet, policy)))
    xs = [v for _, p in points for v in p[1:3]]
    ys = [v for _, p in points for v in p[4:6]]
    (x0, x1), (y0, y1) = padded(min(xs), max(xs)), padded(min(ys), max(ys))
    axes = Axes((x0, x1), (y0, y1), f"Fleet {fleet}: mean and 95 % interval over seeds",
                "service rate (higher is better)", "CO2 per passenger, kg (lower is better)")
    axes.x_ticks(axes.even_ticks(x0, x1, 5))
    axes.y_ticks(axes.even_ticks(y0, y1, 5))
    for label, (s, slo, shi, c, clo, chi) in points:
        colour = "#c0392b" if label.startswith("none") else "#2c3e50"
        axes.error_bars(s, c, slo, shi, clo, chi, colour)
        axes.dot(s, c, colour, label=label)
    axes.save(out)
    print(f"wrote {out} ({len(points)} points)")


if __name__ == "__main__":
    main()
