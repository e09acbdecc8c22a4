#!/usr/bin/env python3
"""The wall-time table of experiments/how-fast-does-the-loop-run-at-city-scale/run.sh's output.

Usage: table.py OUT (OUT/fleet-F/{loop,bare}/metrics.json)
"""
import json
import sys
from pathlib import Path

PARTS = [("sumo_step_s", "SUMO stepping"), ("traci_reads_s", "TraCI reads"),
         ("dispatch_s", "dispatch"), ("rebalance_s", "policy"), ("forecast_s", "forecast"),
         ("records_s", "storage")]


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    root = Path(sys.argv[1])
    rows = []
    for loop_file in sorted(root.glob("fleet-*/loop/metrics.json"),
                            key=lambda p: int(p.parts[-3].split("-")[1])):
        loop = json.loads(loop_file.read_text())
        bare_file = loop_file.parent.parent / "bare" / "metrics.json"
        bare = json.loads(bare_file.read_text()) if bare_file.exists() else None
        rows.append((loop, bare))
    if not rows:
        sys.exit(f"{root}: no fleet-*/loop/metrics.json (run.sh's output?)")
    print("| fleet | requests | simulated h | loop wall s per simulated h | × real time | "
          + " | ".join(name for _, name in PARTS)
          + " | bare SUMO s per simulated h | loop ÷ bare | dispatch calls out of time"
          " | peak MiB loop / SUMO | service loop / bare | idle km / vehicle"
          " | parking: spaces held at most / no free place in reach |")
    print("|---" * (12 + len(PARTS)) + "|")
    for loop, bare in rows:
        hours = (loop["end_s"] - loop["begin_s"]) / 3600
        t = loop["timing"]
        per_h = t["total_s"] / hours
        shares = [f"{100 * t[key] / t['total_s']:.0f} %" for key, _ in PARTS]
        bare_per_h = bare["timing"]["total_s"] / hours if bare else None
        mem = loop.get("peak_rss_mib", {})
        m = loop["metrics"]
        print(f"| {m['fleet_size']} | {m['requests_received']} | {hours:.2f} | {per_h:.0f} | "
              f"{3600 / per_h:.1f} | " + " | ".join(shares) + " | "
              + (f"{bare_per_h:.0f} | {per_h / bare_per_h:.2f} | " if bare else "– | – | ")
              + f"{loop['dispatch_timed_out']} | "
              + f"{mem.get('loop_mib') or 0:.0f} / {mem.get('sumo_mib') or 0:.0f} | "
              + f"{m['service_rate']:.3f} / "
              + (f"{bare['metrics']['service_rate']:.3f} |" if bare else "– |")
              + f" {m.get('idle_km_per_vehicle', 0):.2f} | "
              + (f"{m['parking']['peak_spaces_held']}/{m['parking']['spaces']} / "
                 f"{m['parking']['searches_without_space']} |" if m.get("parking") else "– |"))


if __name__ == "__main__":
    main()
