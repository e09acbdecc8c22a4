#!/usr/bin/env python3
"""The robustness table of experiments/star-outside-its-envelope/README.md, from `star eval`
folders (run.sh's `times`, `evening` and `morning-100` stages):

    experiments/star-outside-its-envelope/robustness.py EVAL_DIR... > robustness.md

Every EVAL_DIR/fleet-F/POLICY/seed-S/metrics.json is one run; a cell is one EVAL_DIR and
fleet, named by EVAL_DIR's last two path parts. Each policy is paired with `none` by seed:
the service-rate difference with its 95 % t-interval (* where it excludes 0), and CO2 per
served passenger relative to `none`'s mean. A cell passes the issue's bar when the policy's
service is not below `none`'s by more than the paired interval (the interval's upper end is
not below 0) and its mean CO2 per passenger is not more than 10 % above `none`'s. The last
table is each policy's worst cell.
"""
import json
import statistics
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "lib"))
from tinterval import fmt, interval  # noqa: E402

CO2_MARGIN = 0.10


def runs(folder):
    """{policy: {seed: metrics}} of one fleet folder."""
    out = {}
    for path in sorted(folder.glob("*/seed-*/metrics.json")):
        metrics = json.loads(path.read_text())["metrics"]
        out.setdefault(path.parent.parent.name, {})[int(path.parent.name.split("-")[1])] = metrics
    return out


def cell_rows(name, by_policy):
    base = by_policy.get("none")
    if not base:
        sys.exit(f"{name}: no `none` runs to pair with")
    base_co2 = statistics.fmean(m["co2_per_passenger_kg"] for m in base.values()
                                if m.get("co2_per_passenger_kg") is not None)
    rows = []
    for policy, seeds in by_policy.items():
        paired = sorted(set(seeds) & set(base))
        service = interval(seeds[s]["service_rate"] - base[s]["service_rate"] for s in paired)
        co2 = [seeds[s]["co2_per_passenger_kg"] for s in paired
               if seeds[s].get("co2_per_passenger_kg") is not None]
        co2_rel = statistics.fmean(co2) / base_co2 - 1 if co2 else None
        moves = statistics.fmean(seeds[s].get("rebalancing_moves_per_vehicle", 0) for s in paired)
        passes = (service is not None and (service[2] is None or service[2] >= 0)
                  and co2_rel is not None and co2_rel <= CO2_MARGIN)
        rows.append(dict(cell=name, policy=policy, n=len(paired),
                         service_mean=statistics.fmean(seeds[s]["service_rate"] for s in paired),
                         service=service, co2=statistics.fmean(co2) if co2 else None,
                         co2_rel=co2_rel, moves=moves, passes=passes))
    return rows


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    rows = []
    for arg in sys.argv[1:]:
        root = Path(arg)
        fleets = sorted(root.glob("fleet-*"), key=lambda p: int(p.name.split("-")[1]))
        if not fleets:
            sys.exit(f"{root}: no fleet-*/ folders (a `star eval --out` folder?)")
        for folder in fleets:
            name = f"{root.parent.name}/{root.name} {folder.name}"
            by_policy = runs(folder)
            if by_policy:
                rows += cell_rows(name, by_policy)
    print("| cell | policy | seeds | service | − none (paired) | CO2 / passenger (kg) | vs none | moves / vehicle | passes |")
    print("|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        co2 = "–" if r["co2"] is None else f"{r['co2']:.3f}"
        rel = "–" if r["co2_rel"] is None else f"{100 * r['co2_rel']:+.0f} %"
        diff = "" if r["policy"] == "none" else fmt(r["service"], 3, mark=True)
        verdict = "" if r["policy"] == "none" else ("yes" if r["passes"] else "**no**")
        print(f"| {r['cell']} | {r['policy']} | {r['n']} | {r['service_mean']:.3f} | {diff} | {co2} | "
              f"{'' if r['policy'] == 'none' else rel} | {r['moves']:.1f} | {verdict} |")
    print()
    print("Worst cell per policy (lowest paired service difference; highest CO2 per passenger against `none`):")
    print()
    print("| policy | cells passed | worst service − none | in | worst CO2 vs none | in |")
    print("|---|---|---|---|---|---|")
    for policy in dict.fromkeys(r["policy"] for r in rows if r["policy"] != "none"):
        mine = [r for r in rows if r["policy"] == policy]
        low = min(mine, key=lambda r: r["service"][0])
        high = max(mine, key=lambda r: -1e9 if r["co2_rel"] is None else r["co2_rel"])
        rel = "–" if high["co2_rel"] is None else f"{100 * high['co2_rel']:+.0f} %"
        print(f"| {policy} | {sum(r['passes'] for r in mine)} of {len(mine)} | {fmt(low['service'], 3, mark=True)} | "
              f"{low['cell']} | {rel} | {high['cell']} |")


if __name__ == "__main__":
    main()
