#!/usr/bin/env python3
"""Mean background trip speed per half hour at each traffic scale, from run.sh's output:

    speeds.py OUT > speeds.md     (OUT/trips-RUN.xml, OUT/stats-RUN.xml; plot OUT/speeds.svg)
    speeds.py --pick OUT          (the run the calibration rule chooses, see pick())

A run is named `xK` (background scaled by K) or `xK-fF` (and every background vehicle driving
at F times the speed limit: `../can-street-friction-make-lower-manhattan-as-slow-as-it-is/`),
or after a named scenario whose own network and background it drove (`lower-manhattan-realistic`).
Where OUT/summary-RUN.xml (SUMO's --summary-output) is there, a second table gives the mean
number of vehicles on the network in each half hour.

Speed of a half hour = total route length / total duration of the trips departing in it
(so long trips weigh by their length); travel-time index = duration / (duration − time loss).
The target: NYC DOT's Manhattan-below-60th-Street speed of about 8 mph, ±15 % (6.8–9.2 mph).
The "L1" columns measure the simulated trips as real-speeds.py measures the real ones: the
Manhattan distance between departure and arrival on the grid rotated by 29° over the
duration, as a trip-weighted harmonic mean (needs the network: NET, default the shared
Lower Manhattan one). Only trips that arrived by the window's end count, so where many are still on the network at
its end (the "still driving" and "not yet in" columns), the late half hours are too fast.
"""
import gzip
import math
import os
import re
import sys
import xml.etree.ElementTree as ET
from collections import defaultdict
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "lib"))
from svgplot import COLOURS, Axes  # noqa: E402

BEGIN_S = 28_800
END_S = 39_600
TARGET_MPH = 8.0
BAND = 0.15
MPS_TO_MPH = 2.236936


def _text(path):
    return path.read_text() if path.exists() else ""


MANHATTAN_ANGLE_DEG = 29  # pyhailing's rotation of the street grid


def lane_ends(net):
    """Each lane's first and last shape point, rotated so that the avenues run north."""
    a = math.radians(MANHATTAN_ANGLE_DEG)
    cos, sin = math.cos(a), math.sin(a)
    ends = {}
    opener = gzip.open if str(net).endswith(".gz") else open
    with opener(net, "rb") as f:
        for _, e in ET.iterparse(f):
            if e.tag == "lane" and e.get("shape"):
                pts = [tuple(map(float, p.split(",")[:2])) for p in e.get("shape").split()]
                ends[e.get("id")] = [(x * cos - y * sin, x * sin + y * cos) for x, y in (pts[0], pts[-1])]
            elif e.tag == "edge":
                e.clear()
    return ends


def half_hours(trips, ends):
    """Per half hour of departure: route length, duration, time loss, trips, and the sum of
    duration / L1 distance and the trips it counts (L1 > 50 m)."""
    by = defaultdict(lambda: [0.0, 0.0, 0.0, 0, 0.0, 0])
    for _, e in ET.iterparse(trips):
        if e.tag != "tripinfo":
            continue
        slot = int((float(e.get("depart")) - BEGIN_S) // 1800)
        b = by[slot]
        duration = float(e.get("duration"))
        b[0] += float(e.get("routeLength"))
        b[1] += duration
        b[2] += float(e.get("timeLoss"))
        b[3] += 1
        start, end = ends.get(e.get("departLane")), ends.get(e.get("arrivalLane"))
        if start and end and duration > 0:
            (x0, y0), (x1, y1) = start[0], end[1]
            l1 = abs(x1 - x0) + abs(y1 - y0)
            if l1 > 50:
                b[4] += duration / l1
                b[5] += 1
        e.clear()
    return by


RUN_NAME = re.compile(r"x(?P<k>[\d.]+)(?:-f(?P<f>[\d.]+))?$|(?P<scenario>lower-manhattan-[a-z]+)$")


def run_of(path):
    """(scale, friction or None) of OUT/trips-RUN.xml — (1, None) for a run of a named
    scenario's own files, `trips-SCENARIO.xml` — or None for a file of another name."""
    m = RUN_NAME.match(path.stem.removeprefix("trips-"))
    if not m:
        return None
    if m["scenario"]:
        return (1.0, None)
    return (float(m["k"]), float(m["f"]) if m["f"] else None)


def label(path):
    name = path.stem.removeprefix("trips-")
    if name.startswith("lower-manhattan-"):
        return f"{name} as built"
    k, f = run_of(path)
    return f"× {k:g}" + (f", friction {f:g}" if f is not None else "")


def on_network(summary):
    """Mean vehicles running per half hour (SUMO's summary: one <step> per simulated second)."""
    sums = defaultdict(lambda: [0, 0])
    for _, e in ET.iterparse(summary):
        if e.tag == "step":
            slot = int((float(e.get("time")) - BEGIN_S) // 1800)
            sums[slot][0] += int(e.get("running"))
            sums[slot][1] += 1
            e.clear()
    return {s: r / n for s, (r, n) in sums.items() if n and 0 <= s < (END_S - BEGIN_S) // 1800}


def pick(root, runs, tables):
    """The calibration rule registered in ../can-street-friction-make-lower-manhattan-as-slow-as-it-is/:
    among the runs in the band in every half hour with no teleport out of a jam, the one
    nearest the target (mean absolute difference over the half hours), the smaller scale on a
    tie. Prints its name (e.g. x1-f0.5), or exits 1 when no run qualifies."""
    lo, hi = TARGET_MPH * (1 - BAND), TARGET_MPH * (1 + BAND)
    best = None
    for p in runs:
        by = tables[p]
        mph = [by[s][0] / by[s][1] * MPS_TO_MPH for s in by if by[s][1] > 0]
        stats = (root / p.name.replace("trips-", "stats-")).read_text()
        tele = re.search(r'teleports total="(\d+)" jam="(\d+)"', stats)
        if not mph or not all(lo <= v <= hi for v in mph) or not tele or int(tele.group(2)) > 0:
            continue
        key = (sum(abs(v - TARGET_MPH) for v in mph) / len(mph), run_of(p)[0])
        if best is None or key < best[0]:
            best = (key, p.stem.removeprefix("trips-"))
    if best is None:
        sys.exit(f"{root}: no run is in {lo:.1f}–{hi:.1f} mph in every half hour without jam teleports")
    print(best[1])


def main():
    choose = sys.argv[1:2] == ["--pick"]
    args = sys.argv[2:] if choose else sys.argv[1:]
    if len(args) < 1:
        sys.exit(__doc__)
    root = Path(args[0])
    # A run is complete once SUMO wrote its statistics (at its end).
    runs = sorted((p for p in root.glob("trips-*.xml")
                   if run_of(p) and "vehicleTripStatistics"
                   in _text(root / p.name.replace("trips-", "stats-"))),
                  key=lambda p: (run_of(p)[1] or 1.0, run_of(p)[0]))
    if not runs:
        sys.exit(f"{root}: no trips-xK.xml or trips-xK-fF.xml (run.sh's output?)")
    net = os.environ.get("NET") or str(Path(os.environ.get("STAR_DATA_DIR", "../shared/data"))
                                       / "lower-manhattan/osm.net.xml.gz")
    ends = lane_ends(net)
    tables = {p: half_hours(p, ends) for p in runs}
    if choose:
        return pick(root, runs, tables)
    lo, hi = TARGET_MPH * (1 - BAND), TARGET_MPH * (1 + BAND)
    print(f"Mean trip speed (mph) of background trips by half hour of departure; target "
          f"{TARGET_MPH} mph ± {BAND:.0%} ({lo:.1f}–{hi:.1f}).\n")
    slots = sorted({s for by in tables.values() for s in by})
    print("| run | trips | " + " | ".join(f"{8 + s // 2:02d}:{30 * (s % 2):02d}" for s in slots)
          + " | L1 " + " | L1 ".join(f"{8 + s // 2:02d}:{30 * (s % 2):02d}" for s in slots)
          + " | travel-time index | teleports (jam) | still driving at the end | not yet in | in the band |")
    print("|---" * (2 * len(slots) + 7) + "|")
    curves = []
    for p in runs:
        name = p.stem.removeprefix("trips-")
        by = tables[p]
        mph = {s: by[s][0] / by[s][1] * MPS_TO_MPH for s in by if by[s][1] > 0}
        l1_mph = {s: by[s][5] / by[s][4] * MPS_TO_MPH for s in by if by[s][4] > 0}
        length = sum(b[0] for b in by.values())
        duration = sum(b[1] for b in by.values())
        loss = sum(b[2] for b in by.values())
        stats = (root / f"stats-{name}.xml").read_text()
        tele = re.search(r'teleports total="(\d+)" jam="(\d+)"', stats)
        vehicles = re.search(r'<vehicles loaded="(\d+)" inserted="(\d+)" running="(\d+)" waiting="(\d+)"', stats)
        ended = re.search(r'<performance [^>]*\bend="([\d.]+)"', stats)
        stopped = ""
        if ended and float(ended.group(1)) < END_S - 1:
            # A run stopped before the window's end (SIGINT: SUMO still writes its outputs).
            at = float(ended.group(1))
            stopped = f" (stopped at {int(at // 3600):02d}:{int(at % 3600 // 60):02d})"
        inside = all(lo <= v <= hi for v in mph.values()) and not stopped
        curves.append((label(p), [(s, mph[s]) for s in slots if s in mph]))
        print(f"| {label(p)}{stopped} | {sum(b[3] for b in by.values())} | "
              + " | ".join(f"{mph[s]:.1f}" if s in mph else "–" for s in slots)
              + " | " + " | ".join(f"{l1_mph[s]:.1f}" if s in l1_mph else "–" for s in slots)
              + f" | {duration / (duration - loss):.2f} | "
              + (f"{tele.group(1)} ({tele.group(2)})" if tele else "–")
              + (f" | {vehicles.group(3)} | {vehicles.group(4)}" if vehicles else " | – | –")
              + f" | {'yes' if inside else 'no'} |")
    running = {p: on_network(root / p.name.replace("trips-", "summary-"))
               for p in runs if (root / p.name.replace("trips-", "summary-")).exists()}
    if running:
        print("\nMean vehicles on the network in each half hour (SUMO's summary output).\n")
        print("| run | " + " | ".join(f"{8 + s // 2:02d}:{30 * (s % 2):02d}" for s in slots) + " |")
        print("|---" * (len(slots) + 1) + "|")
        for p, by in running.items():
            print(f"| {label(p)} | " + " | ".join(f"{by[s]:,.0f}" if s in by else "–" for s in slots) + " |")
    plot(root / "speeds.svg", slots, curves, lo, hi)


def plot(path, slots, curves, lo, hi):
    """Speed per half hour of departure, one line per scale, the target band dashed."""
    top = 4 * math.ceil(max([hi] + [v for _, c in curves for _, v in c]) * 1.05 / 4)
    ax = Axes((min(slots) - 0.3, max(slots) + 0.3), (0, top),
              "Background trip speed by half hour of departure, 08:00–11:00",
              "half hour of departure", "mean trip speed (mph)", right=170)
    ax.x_ticks(slots, label=lambda s: f"{8 + s // 2:02d}:{30 * (s % 2):02d}")
    ax.y_ticks(range(0, top + 1, 4), label=lambda v: f"{v:.0f}", grid=True)
    for y in (lo, hi):
        ax.parts.append(f'<line x1="{ax.sx(ax.x0):.1f}" y1="{ax.sy(y):.1f}" x2="{ax.sx(ax.x1):.1f}" '
                        f'y2="{ax.sy(y):.1f}" stroke="black" stroke-dasharray="5,4"/>')
    ax.legend("target 8 mph ± 15 %", "black")
    for i, (name, points) in enumerate(curves):
        colour = COLOURS[i % len(COLOURS)]
        ax.line(points, colour)
        ax.legend(f"background {name}", colour)
    ax.save(path)


if __name__ == "__main__":
    main()
