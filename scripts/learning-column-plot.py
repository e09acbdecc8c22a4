#!/usr/bin/env python3
"""One column of several `star train` learning curves (OUT/learning.csv) against the episode,
one line per training, as a plain SVG (no plotting library needed):

    scripts/learning-column-plot.py OUT.svg COLUMN "TITLE" LABEL=LEARNING_CSV [LABEL=…]

e.g. COLUMN mean_forecast_mae: how far each joint training moved its encoder's forecasts.
Episodes whose COLUMN is empty are left out of their line.
"""
import csv
import sys

W, H, M = 720, 440, 70
COLOURS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#17becf"]


def series(path, column):
    points = []
    try:
        f = open(path, newline="")
    except OSError as e:
        sys.exit(f"{path}: {e.strerror}")
    with f:
        reader = csv.DictReader(f)
        if column not in (reader.fieldnames or []):
            sys.exit(f"{path}: no column '{column}' (columns: {reader.fieldnames})")
        for line, row in enumerate(reader, start=2):
            value = row[column].strip()
            if not value:
                continue
            try:
                points.append((int(row["episode"]), float(value)))
            except ValueError:
                sys.exit(f"{path}:{line}: '{value}' is not a number")
    return points


def main(argv):
    if len(argv) < 5:
        sys.exit(__doc__)
    out, column, title = argv[1], argv[2], argv[3]
    lines = []
    for arg in argv[4:]:
        label, sep, path = arg.rpartition("=")  # a label may hold "="
        if not sep or not label or not path:
            sys.exit(f"need LABEL=LEARNING_CSV, got '{arg}'")
        points = series(path, column)
        if not points:
            sys.exit(f"{path}: column '{column}' is empty")
        lines.append((label, points))
    xs = [x for _, p in lines for x, _ in p]
    ys = [y for _, p in lines for _, y in p]
    x0, x1 = min(xs), max(max(xs), min(xs) + 1)
    y0, y1 = 0.0, max(ys) * 1.1 or 1.0
    sx = lambda x: M + (x - x0) / (x1 - x0) * (W - 2 * M)
    sy = lambda y: H - M - (y - y0) / (y1 - y0) * (H - 2 * M)
    svg = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" font-family="sans-serif" font-size="12">',
           f'<rect width="{W}" height="{H}" fill="white"/>',
           f'<text x="{W / 2}" y="24" text-anchor="middle" font-size="15">{title}</text>',
           f'<line x1="{M}" y1="{H - M}" x2="{W - M}" y2="{H - M}" stroke="black"/>',
           f'<line x1="{M}" y1="{M}" x2="{M}" y2="{H - M}" stroke="black"/>',
           f'<text x="{W / 2}" y="{H - 25}" text-anchor="middle">episode</text>',
           f'<text x="18" y="{H / 2}" text-anchor="middle" transform="rotate(-90 18 {H / 2})">{column}</text>']
    for i in range(6):
        y = y0 + (y1 - y0) * i / 5
        svg.append(f'<text x="{M - 6}" y="{sy(y) + 4:.1f}" text-anchor="end">{y:.2f}</text>')
        svg.append(f'<line x1="{M}" y1="{sy(y):.1f}" x2="{W - M}" y2="{sy(y):.1f}" stroke="#ddd"/>')
    for x in range(x0, x1 + 1):
        svg.append(f'<text x="{sx(x):.1f}" y="{H - M + 16}" text-anchor="middle">{x}</text>')
    for i, (label, points) in enumerate(lines):
        colour = COLOURS[i % len(COLOURS)]
        path = " ".join(f"{sx(x):.1f},{sy(y):.1f}" for x, y in points)
        svg.append(f'<polyline points="{path}" fill="none" stroke="{colour}" stroke-width="2"/>')
        for x, y in points:
            svg.append(f'<circle cx="{sx(x):.1f}" cy="{sy(y):.1f}" r="3" fill="{colour}"/>')
        svg.append(f'<rect x="{W - M - 150}" y="{M + 18 * i - 9}" width="12" height="4" fill="{colour}"/>')
        svg.append(f'<text x="{W - M - 132}" y="{M + 18 * i - 4}">{label}</text>')
    svg.append("</svg>")
    with open(out, "w") as f:
        f.write("\n".join(svg) + "\n")


if __name__ == "__main__":
    main(sys.argv)
