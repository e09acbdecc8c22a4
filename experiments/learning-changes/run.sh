#!/usr/bin/env bash
# Issue 13: three learning changes, each against STAR trained without it at the same budget
# (experiments/learning-changes/README.md). All are STAR with the eco reward (weight 1) at fleet 100
# on the train split of lower-manhattan-weekday (Mon/Wed), 08:00-08:30, $EPISODES episodes x
# 300 gradient steps, epsilon 1 -> 0.05 over 18 episodes, greedy validation on 2 seeds of the
# validation split (Thu) every 5 episodes, the best validation's checkpoint kept:
#   star@mask-$REACH  trained (and served) under --reach-mask $REACH: exploration, the greedy
#                     choice and the double-DQN target's best next action all range over the
#                     regions a vehicle reaches within $REACH s at free flow, and its own;
#   star@nstep-$N     --n-step $N: each sample's return runs over N decision steps;
#   star@scale-$SCALE --reward-scale $SCALE: every reward times SCALE before the learner sees
#                     it (the team reward is about -100 per step, Q-values about -2,000);
#   star@eco-W        (variant eco-W, e.g. eco-4) the eco reward at weight W instead of 1: the
#                     far end of the trade-off curve (experiments/eco-reward-weights/README.md);
#   star@credit-K     (variant credit-K, e.g. credit-0.786) eco weight 1 with --passenger-credit K:
#                     each pickup credited K kg against the CO2 price (K: none's CO2 per
#                     passenger on the validation split, never the test split's).
#   star@dropoffs     (variant dropoffs) eco weight 1, every episode and validation with the
#                     fleet starting at drop-offs (--fleet-start dropoffs), where a fleet that
#                     has served without rebalancing stands; evaluate it with the same flag
#                     (experiments/fleet-start/README.md).
# The yardstick star@eco-1 is the shipped models/star-lower-manhattan-weekday, trained the same
# way without these changes for 30 episodes; its best validation was after episode 10 (of
# validations at 5, 10, ..., 30), so it is also its best at a budget of 20 episodes.
# The trainings run at once (one SUMO each). Stage `eval`: none, star@eco-1 and the unmasked
# variants of $VARIANTS on the test split (Tue/Fri), the same 10
# seeds for every policy, paired against none and star@eco-1 (OUT/eval); star@mask-$REACH
# served with its mask, with the same none and star@eco-1 runs linked in (OUT/mask).
#
#   [STAGES="train eval" VARIANTS="mask nstep scale" EPISODES=20 REACH=300 N=3 SCALE=0.01 \
#    SEEDS=10 FLEET=100] \
#       experiments/learning-changes/run.sh [OUT=out/learning-changes]
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../lib/env.sh"
OUT="${1:-out/learning-changes}"
FLEET="${FLEET:-100}"
REACH="${REACH:-300}"
N="${N:-3}"
SCALE="${SCALE:-0.01}"
WINDOW=(--scenario lower-manhattan-weekday --begin "${BEGIN:-28800}" --end "${END:-30600}")
BUDGET=(--episodes "${EPISODES:-20}" --epsilon-decay-episodes 18 --gradient-steps 300
    --validate-every 5 --validation-seeds 2 --reward eco)
mkdir -p "$OUT/models"
copy_unguarded models/star-lower-manhattan-weekday "$OUT/models/star@eco-1"
STAGES="${STAGES:-train eval}"

train() { # NAME ECO_WEIGHT FLAGS...
    local name="$1" weight="$2"
    shift 2
    /usr/bin/time -v "$STAR" train --policy star "${WINDOW[@]}" --fleet "$FLEET" --split train \
        "${BUDGET[@]}" --eco-weight "$weight" "$@" --checkpoint "$OUT/train-$name/star" --out "$OUT/train-$name" \
        > "$OUT/train-$name.log" 2>&1
    for ext in safetensors json; do
        cp "$OUT/train-$name/star-best.$ext" "$OUT/models/$name.$ext"
    done
}

if [[ " $STAGES " == *" train "* ]]; then
    pids=()
    for variant in ${VARIANTS:-mask nstep scale}; do
        case "$variant" in
        mask) train "star@mask-$REACH" 1 --reach-mask "$REACH" & ;;
        nstep) train "star@nstep-$N" 1 --n-step "$N" & ;;
        scale) train "star@scale-$SCALE" 1 --reward-scale "$SCALE" & ;;
        eco-*) train "star@$variant" "${variant#eco-}" & ;;
        credit-*) train "star@$variant" 1 --passenger-credit "${variant#credit-}" & ;;
        dropoffs) train "star@dropoffs" 1 --fleet-start dropoffs & ;;
        *) echo "unknown variant $variant (mask, nstep, scale, eco-W, credit-K, dropoffs)" >&2; exit 2 ;;
        esac
        pids+=($!)
    done
    for pid in "${pids[@]}"; do wait "$pid"; done # a failed training stops the script
fi
[[ " $STAGES " == *" eval "* ]] || exit 0

COMMON=("${WINDOW[@]}" --split test --fleets "$FLEET" --seeds "${SEEDS:-10}" --jobs 2
    --checkpoints "$OUT/models" --baselines none,star@eco-1)
unmasked="none,star@eco-1"
[[ " ${VARIANTS:-mask nstep scale} " == *" nstep "* ]] && unmasked="$unmasked,star@nstep-$N"
[[ " ${VARIANTS:-mask nstep scale} " == *" scale "* ]] && unmasked="$unmasked,star@scale-$SCALE"
for variant in ${VARIANTS:-}; do
    if [[ "$variant" == eco-* || "$variant" == credit-* ]]; then
        unmasked="$unmasked,star@$variant"
    fi
done
"$STAR" eval --resume --policies "$unmasked" "${COMMON[@]}" --out "$OUT/eval" > "$OUT/eval.log" 2>&1
"$STAR" report moves "$OUT/eval" --fleet "$FLEET" > "$OUT/eval/moves.md"
if [[ " ${VARIANTS:-mask nstep scale} " == *" mask "* ]]; then
    mkdir -p "$OUT/mask/fleet-$FLEET"
    for policy in none star@eco-1; do
        ln -sfn "$(realpath "$OUT/eval/fleet-$FLEET/$policy")" "$OUT/mask/fleet-$FLEET/$policy"
    done
    "$STAR" eval --resume --policies "none,star@eco-1,star@mask-$REACH" --reach-mask "$REACH" \
        "${COMMON[@]}" --out "$OUT/mask" > "$OUT/mask.log" 2>&1
    "$STAR" report moves "$OUT/mask" --fleet "$FLEET" > "$OUT/mask/moves.md"
fi
echo "done: $OUT/eval and $OUT/mask (table3.md, paired.md, moves.md)"
