#!/usr/bin/env bash
# Issue 13 at fleet 100 (experiments/learned-policies-at-fleet-100/README.md): the learned kinds trained
# with one budget each on the train split of lower-manhattan-weekday (Mon/Wed), the
# checkpoint of each chosen on the validation split (Thu), then every policy compared on
# the test split (Tue/Fri), the same seeds for all, paired.
#
#   star@paper  STAR, the paper's reward (Eq. 14–16)
#   star@eco    STAR, the eco reward (--reward eco --eco-weight $ECO_WEIGHT)
#   deeppool    DeepPool (independent DQN per vehicle), the paper's reward
#
# The three trainings run at once (each one SUMO process); the budget is the same for each:
# $EPISODES episodes × $GRADIENT_STEPS gradient steps, validation every $VALIDATE_EVERY.
# Needs a torch build: `cargo build --release -p star-cli --features torch --bin star`.
#
#   [EPISODES=10 GRADIENT_STEPS=300 VALIDATE_EVERY=5 SEEDS=10 FLEETS=100 ECO_WEIGHT=0.5 \
#    BEGIN=28800 END=30600] experiments/learned-policies-at-fleet-100/f100.sh [OUT=out/learned-policies-at-fleet-100]
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../lib/env.sh"
OUT="${1:-out/learned-policies-at-fleet-100}"
WINDOW=(--scenario lower-manhattan-weekday --begin "${BEGIN:-28800}" --end "${END:-30600}")
BUDGET=(--episodes "${EPISODES:-10}" --gradient-steps "${GRADIENT_STEPS:-300}"
    --validate-every "${VALIDATE_EVERY:-5}" --validation-seeds 2)
mkdir -p "$OUT/models"

train() { # NAME KIND [REWARD FLAGS...]
    local name="$1" kind="$2"
    shift 2
    "$STAR" train --policy "$kind" "${WINDOW[@]}" --fleet 100 --split train "${BUDGET[@]}" "$@" \
        --checkpoint "$OUT/train-$name/$kind" --out "$OUT/train-$name" > "$OUT/train-$name.log" 2>&1
    for ext in safetensors json; do
        cp "$OUT/train-$name/$kind-best.$ext" "$OUT/models/$name.$ext"
    done
}
pids=()
train star@paper star --reward paper & pids+=($!)
train star@eco star --reward eco --eco-weight "${ECO_WEIGHT:-0.5}" & pids+=($!)
train deeppool deeppool --reward paper & pids+=($!)
for pid in "${pids[@]}"; do wait "$pid"; done # a failed training stops the script
"$STAR" eval --policies none,gr,ha,deeppool,star@paper,star@eco --fleets "${FLEETS:-100}" \
    --seeds "${SEEDS:-10}" --jobs 2 "${WINDOW[@]}" --split test --checkpoints "$OUT/models" \
    --out "$OUT/eval" > "$OUT/eval.log" 2>&1
echo "done: $OUT/eval/table3.md, $OUT/eval/paired.md"
