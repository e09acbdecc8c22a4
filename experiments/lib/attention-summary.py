#!/usr/bin/env python3
"""The paper's Fig. 5 as numbers: how STAR's attention weight of a vehicle relates to its
region's congestion and to its distance from the nearest open request, over every
attention.csv of an evaluation (`star eval` writes one per STAR run).

    experiments/lib/attention-summary.py EVAL_DIR [POLICY ...]

For each policy directory (default: every `star*` one under EVAL_DIR/fleet-*/), prints the
decisions counted, and Pearson's and Spearman's correlation of the relative weight (α_v · n,
1 = uniform) with relative congestion and with the nearest request's distance. A mixer that
learned credit assignment would show weights that move with them; |r| < 0.1 is no structure.
"""
import csv
import glob
import math
import os
import sys


def ranks(xs):
    order = sorted(range(len(xs)), key=lambda i: xs[i])
    r = [0.0] * len(xs)
    i = 0
    while i < len(order):
        j = i
        while j + 1 < len(order) and xs[order[j + 1]] == xs[order[i]]:
            j += 1
        for k in range(i, j + 1):
            r[order[k]] = (i + j) / 2.0
        i = j + 1
    return r


def pearson(xs, ys):
    n = len(xs)
    if n < 3:
        return float("nan")
    mx, my = sum(xs) / n, sum(ys) / n
    sxy = sum((x - mx) * (y - my) for x, y in zip(xs, ys))
    sxx = sum((x - mx) ** 2 for x in xs)
    syy = sum((y - my) ** 2 for y in ys)
    return sxy / math.sqrt(sxx * syy) if sxx > 0 and syy > 0 else float("nan")


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    root = sys.argv[1]
    wanted = sys.argv[2:]
    dirs = sorted(glob.glob(os.path.join(root, "fleet-*", "*")))
    print("| fleet | policy | decisions (multi-agent steps) | r(weight, congestion) | ρ | r(weight, nearest request m) | ρ |")
    print("|---|---|---|---|---|---|---|")
    for d in dirs:
        policy = os.path.basename(d)
        if (wanted and policy not in wanted) or (not wanted and not policy.startswith("star")):
            continue
        weight, congestion, distance = [], [], []
        for f in glob.glob(os.path.join(d, "seed-*", "attention.csv")):
            with open(f) as fh:
                for row in csv.DictReader(fh):
                    if int(row["agents"]) < 2:
                        continue  # one agent: its weight is 1 whatever it learned
                    try:
                        w, c, m = float(row["relative_weight"]), float(row["relative_congestion"]), float(row["nearest_request_m"])
                    except (ValueError, KeyError):
                        continue
                    if all(map(math.isfinite, (w, c, m))):
                        weight.append(w)
                        congestion.append(c)
                        distance.append(m)
        fleet = os.path.basename(os.path.dirname(d)).removeprefix("fleet-")
        if not weight:
            print(f"| {fleet} | {policy} | 0 | — | — | — | — |")
            continue
        rw = ranks(weight)
        print(
            f"| {fleet} | {policy} | {len(weight)} | {pearson(weight, congestion):+.3f} | "
            f"{pearson(rw, ranks(congestion)):+.3f} | {pearson(weight, distance):+.3f} | "
            f"{pearson(rw, ranks(distance)):+.3f} |"
        )


if __name__ == "__main__":
    main()
