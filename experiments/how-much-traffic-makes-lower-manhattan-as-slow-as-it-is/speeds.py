#!/usr/bin/env python3
"""Mean background trip speed per half hour at each traffic scale, from run.sh's output:

    speeds.py OUT > speeds.md     (OUT/trips-xK.xml, OUT/stats-xK.xml)

Speed of a half hour = total route length / total duration of the trips departing in it
(so long trips weigh by their length); travel-time index = duration / (duration − time loss).
The target: NYC DOT's Manhattan-below-60th-Street speed of about 8 mph, ±15 % (6.8–9.2 mph).
"""
import re
import sys
import xml.etree.ElementTree as ET
from collections import defaultdict
from pathlib import Path

BEGIN_S = 28_800
TARGET_MPH = 8.0
BAND = 0.15
MPS_TO_MPH = 2.236936


def _text(path):
    return path.read_text() if path.exists() else ""


def half_hours(trips):
    by = defaultdict(lambda: [0.0, 0.0, 0.0, 0])
    for _, e in ET.iterparse(trips):
        if e.tag != "tripinfo":
            continue
        slot = int((float(e.get("depart")) - BEGIN_S) // 1800)
        b = by[slot]
        b[0] += float(e.get("routeLength"))
        b[1] += float(e.get("duration"))
        b[2] += float(e.get("timeLoss"))
        b[3] += 1
        e.clear()
    return by


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    root = Path(sys.argv[1])
    # A run is complete once SUMO wrote its statistics (at its end).
    runs = sorted((p for p in root.glob("trips-x*.xml")
                   if "vehicleTripStatistics" in _text(root / p.name.replace("trips-", "stats-"))),
                  key=lambda p: float(p.stem.split("x")[1]))
    if not runs:
        sys.exit(f"{root}: no trips-xK.xml (run.sh's output?)")
    lo, hi = TARGET_MPH * (1 - BAND), TARGET_MPH * (1 + BAND)
    print(f"Mean trip speed (mph) of background trips by half hour of departure; target "
          f"{TARGET_MPH} mph ± {BAND:.0%} ({lo:.1f}–{hi:.1f}).\n")
    slots = sorted({s for p in runs for s in half_hours(p)})
    print("| scale | trips | " + " | ".join(f"{8 + s // 2:02d}:{30 * (s % 2):02d}" for s in slots)
          + " | travel-time index | teleports (jam) | in the band |")
    print("|---" * (len(slots) + 5) + "|")
    for p in runs:
        k = p.stem.split("x")[1]
        by = half_hours(p)
        mph = {s: by[s][0] / by[s][1] * MPS_TO_MPH for s in by if by[s][1] > 0}
        length = sum(b[0] for b in by.values())
        duration = sum(b[1] for b in by.values())
        loss = sum(b[2] for b in by.values())
        stats = (root / f"stats-x{k}.xml").read_text()
        tele = re.search(r'teleports total="(\d+)" jam="(\d+)"', stats)
        inside = all(lo <= v <= hi for v in mph.values())
        print(f"| × {k} | {sum(b[3] for b in by.values())} | "
              + " | ".join(f"{mph[s]:.1f}" if s in mph else "–" for s in slots)
              + f" | {duration / (duration - loss):.2f} | "
              + (f"{tele.group(1)} ({tele.group(2)})" if tele else "–")
              + f" | {'yes' if inside else 'no'} |")


if __name__ == "__main__":
    main()
