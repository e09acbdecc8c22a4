#!/usr/bin/env bash
# The first run of the evaluation protocol (experiments/first-weekday-protocol/README.md): STAR
# trained on the train split of lower-manhattan-weekday (Mon/Wed), its checkpoint chosen on
# the validation split (Thu), then compared on the test split (Tue/Fri) with none, gr and ha
# over 10 seeds, paired. 30-minute windows (08:00–08:30) and fleet 10 keep it to about an
# hour on two cores; the budget is far from what the issue asks (curves that flatten).
#
# Needs a torch build: `cargo build --release -p star-cli --features torch --bin star`.
#
#   [EPISODES=16 SEEDS=10] experiments/first-weekday-protocol/run.sh [OUT=out/first-weekday-protocol]
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../lib/env.sh"
OUT="${1:-out/first-weekday-protocol}"
WINDOW=(--scenario lower-manhattan-weekday --begin 28800 --end 30600 --fleet 10)
"$STAR" train --policy star "${WINDOW[@]}" --split train --episodes "${EPISODES:-16}" \
    --gradient-steps 300 --validate-every 4 --validation-seeds 2 \
    --checkpoint "$OUT/train/star" --out "$OUT/train"
mkdir -p "$OUT/models"
for ext in safetensors json; do cp "$OUT/train/star-best.$ext" "$OUT/models/star.$ext"; done
"$STAR" eval --policies none,gr,ha,star --fleets 10 --seeds "${SEEDS:-10}" --jobs 2 \
    "${WINDOW[@]}" --split test --checkpoints "$OUT/models" --out "$OUT/eval"
