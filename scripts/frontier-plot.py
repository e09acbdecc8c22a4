#!/usr/bin/env python3
"""CO2 per passenger against service rate for policies of several `star eval` runs on one
plot (mean with 95 % intervals over seeds): the trade-off that the yardsticks trace.

    scripts/frontier-plot.py OUT.svg FLEET LABEL=TABLE3_CSV:POLICY [LABEL=…]

TABLE3_CSV is a `star eval` table3.csv; POLICY the policy's name in it. Plain SVG, no
plotting library needed.
"""
import csv
import sys
from pathlib import Path

W, H, M = 720, 480, 70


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
    pad = lambda lo, hi: (lo - 0.08 * (hi - lo), hi + 0.08 * (hi - lo))
    (x0, x1), (y0, y1) = pad(min(xs), max(xs)), pad(min(ys), max(ys))
    sx = lambda x: M + (x - x0) / (x1 - x0) * (W - 2 * M)
    sy = lambda y: H - M - (y - y0) / (y1 - y0) * (H - 2 * M)
    svg = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" font-family="sans-serif" font-size="12">',
           f'<rect width="{W}" height="{H}" fill="white"/>',
           f'<line x1="{M}" y1="{H - M}" x2="{W - M}" y2="{H - M}" stroke="black"/>',
           f'<line x1="{M}" y1="{M}" x2="{M}" y2="{H - M}" stroke="black"/>',
           f'<text x="{W / 2}" y="{H - 25}" text-anchor="middle">service rate (higher is better)</text>',
           f'<text x="20" y="{H / 2}" text-anchor="middle" transform="rotate(-90 20 {H / 2})">CO2 per passenger, kg (lower is better)</text>',
           f'<text x="{W / 2}" y="30" text-anchor="middle" font-size="14">Fleet {fleet}: mean and 95 % interval over seeds</text>']
    for i in range(5):
        x, y = x0 + (x1 - x0) * i / 4, y0 + (y1 - y0) * i / 4
        svg.append(f'<text x="{sx(x):.1f}" y="{H - M + 16}" text-anchor="middle">{x:.3f}</text>')
        svg.append(f'<text x="{M - 6}" y="{sy(y) + 4:.1f}" text-anchor="end">{y:.3f}</text>')
    for label, (s, slo, shi, c, clo, chi) in points:
        colour = "#c0392b" if label.startswith("none") else "#2c3e50"
        svg += [f'<line x1="{sx(slo):.1f}" y1="{sy(c):.1f}" x2="{sx(shi):.1f}" y2="{sy(c):.1f}" stroke="{colour}" stroke-opacity="0.5"/>',
                f'<line x1="{sx(s):.1f}" y1="{sy(clo):.1f}" x2="{sx(s):.1f}" y2="{sy(chi):.1f}" stroke="{colour}" stroke-opacity="0.5"/>',
                f'<circle cx="{sx(s):.1f}" cy="{sy(c):.1f}" r="4" fill="{colour}"/>',
                f'<text x="{sx(s) + 7:.1f}" y="{sy(c) - 7:.1f}" fill="{colour}">{label}</text>']
    svg.append("</svg>")
    out.write_text("\n".join(svg) + "\n")
    print(f"wrote {out} ({len(points)} points)")


if __name__ == "__main__":
    main()
