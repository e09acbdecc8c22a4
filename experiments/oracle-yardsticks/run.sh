#!/usr/bin/env bash
# Issue 13, can any rebalancing beat doing nothing on CO2 per passenger here
# (experiments/oracle-yardsticks/README.md)? At each fleet size, on the test split of
# lower-manhattan-weekday (Tue/Fri), the same 10 seeds for every policy, paired:
#   none, gr, the shipped STAR checkpoint, `oracle` (told every request in advance, moves
#   only to requests no idle vehicle could reach within W) and `oracle-eco` (the same, but a
#   move must bring a passenger whose move + trip CO2 is below the run's CO2 per passenger
#   so far: the only passengers that lower the metric).
# Needs a torch build: `cargo build --release -p star-cli --features torch --bin star`.
#
# RESUME=1 reuses the runs of OUT that finished (star eval --resume).
#
#   [FLEETS="100 10 5" SEEDS=10 BEGIN=28800 END=30600 POLICIES=… RESUME=1] experiments/oracle-yardsticks/run.sh [OUT=out/oracle-yardsticks]
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../lib/env.sh"
OUT="${1:-out/oracle-yardsticks}"
WINDOW=(--scenario lower-manhattan-weekday --begin "${BEGIN:-28800}" --end "${END:-30600}")
POLICIES="${POLICIES:-none,gr,oracle,oracle-eco,star@shipped}"
mkdir -p "$OUT/models"
copy_unguarded models/star-lower-manhattan-weekday "$OUT/models/star@shipped"
for fleet in ${FLEETS:-100 10 5}; do
    "$STAR" eval --policies "$POLICIES" --fleets "$fleet" --seeds "${SEEDS:-10}" --jobs 2 \
        "${WINDOW[@]}" --split test --checkpoints "$OUT/models" --out "$OUT/f$fleet" ${RESUME:+--resume} \
        > "$OUT/f$fleet.log" 2>&1
    "$STAR" report moves "$OUT/f$fleet" --fleet "$fleet" > "$OUT/f$fleet/moves.md"
    "$STAR" report duties "$OUT/f$fleet" --fleet "$fleet" > "$OUT/f$fleet/co2-by-duty.md"
    echo "fleet $fleet: $OUT/f$fleet/table3.md, paired.md, moves.md, co2-by-duty.md"
done
