#!/usr/bin/env python3
"""One column of several `star train` learning curves (OUT/learning.csv) against the episode,
one line per training, as a plain SVG (no plotting library needed):

    experiments/lib/learning-column-plot.py OUT.svg COLUMN "TITLE" LABEL=LEARNING_CSV [LABEL=…]

e.g. COLUMN mean_forecast_mae: how far each joint training moved its encoder's forecasts.
Episodes whose COLUMN is empty are left out of their line.
"""
import csv
import sys

from svgplot import COLOURS, Axes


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
    axes = Axes((x0, x1), (y0, y1), title, "episode", column, height=440)
    axes.y_ticks(axes.even_ticks(y0, y1, 6), label=lambda v: f"{v:.2f}", grid=True)
    axes.x_ticks(range(x0, x1 + 1), label=str)
    for i, (label, points) in enumerate(lines):
        colour = COLOURS[i % len(COLOURS)]
        axes.line(points, colour)
        axes.legend(label, colour)
    axes.save(out)

if __name__ == "__main__":
    main(sys.argv)
