#!/usr/bin/env bash
# How fast does the closed loop run at city scale
# (experiments/how-fast-does-the-loop-run-at-city-scale/README.md)? The whole market of
# `lower-manhattan-weekday` (--market-share 1.0), 08:00–09:00 of the test split, seed 1000,
# fleets 500, 1,000 and 2,000: the closed loop (exact dispatch, `none`, services in process)
# and the same scenario in bare SUMO with its own dispatcher, one run at a time.
#
#   [FLEETS="500 1000 2000" END=32400 IDLE=park-anywhere BARE=1] experiments/how-fast-does-the-loop-run-at-city-scale/run.sh [OUT=out/city-scale]
#
# IDLE=parking BARE=0: the loop alone, idle vehicles standing only at the map's legal curb
# places (736 spaces for the fleet: fewer than fleets of 1,000 and 2,000).
#
# Layout: OUT/fleet-F/{loop,bare}/metrics.json (+ bare.json); then the table.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../lib/env.sh"
OUT="${1:-out/city-scale}"
FLEETS="${FLEETS:-500 1000 2000}"
SCENARIO=(--scenario lower-manhattan-weekday --split test --market-share 1.0
    --begin 28800 --end "${END:-32400}" --seed 1000)
for fleet in $FLEETS; do
    dir="$OUT/fleet-$fleet"
    mkdir -p "$dir"
    echo "$(date -u +%H:%M) fleet $fleet: the closed loop"
    "$STAR" sim "${SCENARIO[@]}" --fleet "$fleet" --policy none --idle "${IDLE:-park-anywhere}" \
        --out "$dir/loop" > "$dir/loop.log" 2>&1
    [ "${BARE:-1}" = 1 ] || continue
    echo "$(date -u +%H:%M) fleet $fleet: bare SUMO (greedyClosest)"
    "$STAR" sim "${SCENARIO[@]}" --fleet "$fleet" --bare --bare-dispatch greedyClosest \
        --out "$dir/bare" > "$dir/bare.log" 2>&1
done
"$STAR_PYTHON" "$(dirname "${BASH_SOURCE[0]}")/table.py" "$OUT"
