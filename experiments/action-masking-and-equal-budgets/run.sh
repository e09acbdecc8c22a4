#!/usr/bin/env bash
# Issue 13: every learned kind at the same budget, and action masking
# (experiments/action-masking-and-equal-budgets/README.md). On the test split of lower-manhattan-weekday (Tue/Fri),
# fleet 100, 08:00-08:30, the same 10 seeds for every policy, paired:
#   none; the shipped STAR (star@eco-1: eco weight 1, 30 episodes x 300 gradient steps,
#   chosen on the validation split); DeepPool (its paper reward) and TD3 (eco 1) trained at
#   that budget by `STAGES=train KINDS="deeppool:paper td3" experiments/larger-training-budget/run.sh`
#   (their best-on-validation checkpoints in $MODELS); and the shipped STAR served with
#   `--reach-mask $REACH` (star@reach-$REACH: only regions reachable within $REACH s at free
#   flow, by default W: the Q-values pick the best allowed region) and with
#   `--reach-mask $REACH --reach-mask-stays` (star@veto-$REACH: a vehicle whose choice is
#   masked stays).
# Stage `mask` evaluates none, star@eco-1, star@reach-$REACH and star@veto-$REACH (the masked
# runs in OUT/mask and OUT/veto, with the unmasked ones linked in, so paired.md there
# compares each mask with no mask); stage `parity` adds deeppool and td3@eco-1 to OUT/eval. DeepPool is copied in as
# `deeppool`, the baseline name of star eval's paired tables.
#
#   [STAGES="mask parity" MODELS=out/larger-training-budget/models REACH=300 SEEDS=10 FLEET=100] \
#       experiments/action-masking-and-equal-budgets/run.sh [OUT=out/action-masking-and-equal-budgets]
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../lib/env.sh"
OUT="${1:-out/action-masking-and-equal-budgets}"
MODELS="${MODELS:-out/larger-training-budget/models}"
REACH="${REACH:-300}"
FLEET="${FLEET:-100}"
COMMON=(--scenario lower-manhattan-weekday --begin "${BEGIN:-28800}" --end "${END:-30600}"
    --split test --fleets "$FLEET" --seeds "${SEEDS:-10}" --jobs 2 --checkpoints "$OUT/models")
mkdir -p "$OUT/models"
copy_unguarded models/star-lower-manhattan-weekday "$OUT/models/star@eco-1"
copy_unguarded models/star-lower-manhattan-weekday "$OUT/models/star@reach-$REACH"
copy_unguarded models/star-lower-manhattan-weekday "$OUT/models/star@veto-$REACH"
STAGES="${STAGES:-mask parity}"

if [[ " $STAGES " == *" mask "* ]]; then
    "$STAR" eval --resume --policies none,star@eco-1 "${COMMON[@]}" --out "$OUT/eval" \
        > "$OUT/eval-mask.log" 2>&1
    for variant in reach veto; do
        mkdir -p "$OUT/$variant/fleet-$FLEET"
        for policy in none star@eco-1; do
            ln -sfn "$(realpath "$OUT/eval/fleet-$FLEET/$policy")" "$OUT/$variant/fleet-$FLEET/$policy"
        done
        flags=(--reach-mask "$REACH")
        [ "$variant" = veto ] && flags+=(--reach-mask-stays)
        "$STAR" eval --resume --policies "none,star@eco-1,star@$variant-$REACH" "${flags[@]}" \
            --baselines none,star@eco-1 "${COMMON[@]}" --out "$OUT/$variant" > "$OUT/$variant.log" 2>&1
        "$STAR" report moves "$OUT/$variant" --fleet "$FLEET" > "$OUT/$variant/moves.md"
        echo "$variant: $OUT/$variant/table3.md, paired.md, moves.md"
    done
fi

if [[ " $STAGES " == *" parity "* ]]; then
    for ext in safetensors json; do
        cp "$MODELS/deeppool@paper.$ext" "$OUT/models/deeppool.$ext"
        cp "$MODELS/td3@eco-1.$ext" "$OUT/models/td3@eco-1.$ext"
    done
    "$STAR" eval --resume --policies none,star@eco-1,deeppool,td3@eco-1 \
        --baselines none,deeppool,star@eco-1 "${COMMON[@]}" --out "$OUT/eval" \
        > "$OUT/eval.log" 2>&1
    "$STAR" report moves "$OUT/eval" --fleet "$FLEET" > "$OUT/eval/moves.md"
    echo "parity: $OUT/eval/table3.md, paired.md, moves.md"
fi
