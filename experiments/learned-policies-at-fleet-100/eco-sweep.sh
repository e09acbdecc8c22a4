#!/usr/bin/env bash
# Issue 13's eco-weight sweep at fleet 100 (experiments/learned-policies-at-fleet-100/README.md): STAR
# trained with --reward eco at each weight in $WEIGHTS (same budget as experiments/learned-policies-at-fleet-100/f100.sh,
# whose star@paper, star@eco and deeppool checkpoints it reuses from $FIRST/models), then one
# evaluation of every policy on the test split, 10 paired seeds: Table 3, the paired
# comparisons and the trade-off plot (eval/tradeoff.svg: one point per weight, baselines
# beside them).
#
#   [WEIGHTS="0.1 0.25 1 2" EPISODES=10 SEEDS=10 FIRST=out/learned-policies-at-fleet-100] \
#       experiments/learned-policies-at-fleet-100/eco-sweep.sh [OUT=out/eco-weight-sweep]
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../lib/env.sh"
OUT="${1:-out/eco-weight-sweep}"
FIRST="${FIRST:-out/learned-policies-at-fleet-100}"
WINDOW=(--scenario lower-manhattan-weekday --begin "${BEGIN:-28800}" --end "${END:-30600}")
BUDGET=(--episodes "${EPISODES:-10}" --gradient-steps "${GRADIENT_STEPS:-300}"
    --validate-every "${VALIDATE_EVERY:-5}" --validation-seeds 2)
mkdir -p "$OUT/models"
for name in star@paper star@eco deeppool; do
    for ext in safetensors json; do cp "$FIRST/models/$name.$ext" "$OUT/models/"; done
done
# The first run's eco weight, under the sweep's naming.
for ext in safetensors json; do cp "$FIRST/models/star@eco.$ext" "$OUT/models/star@eco-0.5.$ext"; done

pids=()
for w in ${WEIGHTS:-0.1 0.25 1 2}; do
    (
        "$STAR" train --policy star "${WINDOW[@]}" --fleet 100 --split train "${BUDGET[@]}" \
            --reward eco --eco-weight "$w" --checkpoint "$OUT/train-eco-$w/star" \
            --out "$OUT/train-eco-$w" > "$OUT/train-eco-$w.log" 2>&1
        for ext in safetensors json; do
            cp "$OUT/train-eco-$w/star-best.$ext" "$OUT/models/star@eco-$w.$ext"
        done
    ) &
    pids+=($!)
done
for pid in "${pids[@]}"; do wait "$pid"; done

policies="none,gr,ha,deeppool,star@paper"
for w in $(printf '%s\n' 0.1 0.25 0.5 1 2 ${WEIGHTS:-} | sort -gu); do
    [ -f "$OUT/models/star@eco-$w.json" ] && policies="$policies,star@eco-$w"
done
"$STAR" eval --policies "$policies" --fleets "${FLEETS:-100}" --seeds "${SEEDS:-10}" --jobs 2 \
    "${WINDOW[@]}" --split test --checkpoints "$OUT/models" --out "$OUT/eval" > "$OUT/eval.log" 2>&1
echo "done: $OUT/eval/table3.md, $OUT/eval/paired.md, $OUT/eval/tradeoff.svg"
