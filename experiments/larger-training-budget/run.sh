#!/usr/bin/env bash
# Issue 13, a larger training budget (experiments/larger-training-budget/README.md): STAR, QMIX and the
# uniform mixer (dqn) trained alike with the eco reward at fleet 100 on the train split of
# lower-manhattan-weekday (Mon/Wed), three times the episodes of experiments/learned-policies-at-fleet-100/f100.sh,
# each checkpoint chosen on the validation split (Thu); then every policy on the test split
# (Tue/Fri), the same 10 seeds for all, paired. The shipped checkpoint
# (models/star-lower-manhattan-weekday: STAR, eco 0.5, the 10-episode budget) is evaluated
# beside them, so the budget's effect is read off one table.
#
# The three trainings run at once (each one SUMO process); the budget is the same for each:
# $EPISODES episodes × $GRADIENT_STEPS gradient steps, validation every $VALIDATE_EVERY.
# Needs a torch build: `cargo build --release -p star-cli --features torch --bin star`.
#
# `oracle` (the bridge's yardstick told every request in advance) is evaluated beside them:
# how much rebalancing can buy in this world at all. STAGES="train" or "eval" runs one half.
#
# KINDS entries are KIND (eco reward) or KIND:paper (the paper's reward, e.g. deeppool:paper).
#
#   [STAGES="train eval" KINDS="star qmix dqn" EPISODES=30 GRADIENT_STEPS=300 VALIDATE_EVERY=5 SEEDS=10 \
#    FLEET=100 ECO_WEIGHT=1 BEGIN=28800 END=30600] experiments/larger-training-budget/run.sh [OUT=out/larger-training-budget]
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../lib/env.sh"
OUT="${1:-out/larger-training-budget}"
FLEET="${FLEET:-100}"
WEIGHT="${ECO_WEIGHT:-1}"
WINDOW=(--scenario lower-manhattan-weekday --begin "${BEGIN:-28800}" --end "${END:-30600}")
BUDGET=(--episodes "${EPISODES:-30}" --gradient-steps "${GRADIENT_STEPS:-300}"
    --validate-every "${VALIDATE_EVERY:-5}" --validation-seeds 2)
mkdir -p "$OUT/models"
copy_unguarded models/star-lower-manhattan-weekday "$OUT/models/star@shipped"

STAGES="${STAGES:-train eval}"
pids=()
policies="none,gr,ha,oracle,star@shipped"
for spec in ${KINDS:-star qmix dqn}; do
    # KIND trains with the eco reward (KIND@eco-W); KIND:paper with the paper's (KIND@paper).
    kind="${spec%%:*}"
    if [ "${spec#*:}" = paper ]; then
        name="$kind@paper"
        reward=(--reward paper)
    else
        name="$kind@eco-$WEIGHT"
        reward=(--reward eco --eco-weight "$WEIGHT")
    fi
    policies="$policies,$name"
    [[ " $STAGES " == *" train "* ]] || continue
    (
        /usr/bin/time -v "$STAR" train --policy "$kind" "${WINDOW[@]}" --fleet "$FLEET" \
            --split train "${BUDGET[@]}" "${reward[@]}" \
            --checkpoint "$OUT/train-$name/$kind" --out "$OUT/train-$name" \
            > "$OUT/train-$name.log" 2>&1
        for ext in safetensors json; do
            cp "$OUT/train-$name/$kind-best.$ext" "$OUT/models/$name.$ext"
        done
    ) &
    pids+=($!)
done
for pid in "${pids[@]}"; do wait "$pid"; done # a failed training stops the script
[[ " $STAGES " == *" eval "* ]] || exit 0
"$STAR" eval --policies "$policies" --fleets "$FLEET" --seeds "${SEEDS:-10}" --jobs 2 \
    "${WINDOW[@]}" --split test --checkpoints "$OUT/models" --out "$OUT/eval" \
    > "$OUT/eval.log" 2>&1
"$STAR" report moves "$OUT/eval" --fleet "$FLEET" > "$OUT/eval/moves.md"
echo "done: $OUT/eval/table3.md, $OUT/eval/paired.md, $OUT/eval/moves.md"
