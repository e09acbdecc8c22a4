#!/usr/bin/env bash
# Issue 13: the Table 3 analogue at fleets 5 and 10 (experiments/small-fleets/README.md,
# and on the 3-hour window experiments/three-hour-small-fleets/README.md).
# lower-manhattan-weekday, 08:00-08:30, the same budget as every fleet-100 training
# (experiments/larger-training-budget/README.md), stopped after $EPISODES episodes (default 10: the shipped STAR's best
# validation was after episode 10 of that schedule): $GRADIENT_STEPS (300) gradient steps after
# each episode on the train split (Mon/Wed), epsilon 1 -> 0.05 over $EPSILON_DECAY_EPISODES (18)
# episodes, greedy validation on 2 runs of the validation split (Thu) every $VALIDATE_EVERY (5)
# episodes, the best validation's checkpoint kept. BEGIN/END set the training window (a window
# other than the default half hour is named in the models, as in star@f100-180min-eco-1-s0).
# Trained at fleet $TRAIN_FLEET, the ones named in $TRAINED (default all three):
#   star-eco    star@f10-eco-1-sS  STAR with the eco reward (weight 1), training seed S for S
#                                  in $SEEDS_TRAIN (one row per training: the spread between
#                                  them is the training noise);
#   star-paper  star@f10-paper     STAR with the paper's reward;
#   deeppool    deeppool           DeepPool with its paper reward (the baseline name of the
#                                  paired tables).
# The trainings run at once (one SUMO each). Stage `eval`: at each fleet of $FLEETS, on the
# test split (Tue/Fri) from $EVAL_BEGIN to $EVAL_END (default: the training window), the same
# $SEEDS seeds for every policy, paired against none, gr, ha and deeppool: none, gr, ha, the
# shipped STAR (star@eco-1, trained at fleet 100) and the trainings.
# A training that is still running when the sweep reaches it must end first: its
# checkpoint is copied to $OUT/models when it does. POLICIES replaces the sweep's policies
# (the default is the list above); JOBS sets how many runs go at once (default 2).
#
#   [STAGES="train eval" EPISODES=10 GRADIENT_STEPS=300 EPSILON_DECAY_EPISODES=18 VALIDATE_EVERY=5 \
#    BEGIN=28800 END=30600 TRAIN_FLEET=10 TRAINED="star-eco star-paper deeppool" \
#    SEEDS_TRAIN="1 2" FLEETS=5,10 SEEDS=10 EVAL_BEGIN=28800 EVAL_END=39600 \
#    POLICIES=none,star@eco-1,deeppool JOBS=2] experiments/small-fleets/run.sh [OUT=out/small-fleets]
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../lib/env.sh"
OUT="${1:-out/small-fleets}"
TRAIN_FLEET="${TRAIN_FLEET:-10}"
SEEDS_TRAIN="${SEEDS_TRAIN:-1 2}"
TRAINED="${TRAINED-star-eco star-paper deeppool}" # empty: none, eval the baselines only
BEGIN="${BEGIN:-28800}"
END="${END:-30600}"
WINDOW=(--scenario lower-manhattan-weekday --begin "$BEGIN" --end "$END")
EVAL_WINDOW=(--scenario lower-manhattan-weekday --begin "${EVAL_BEGIN:-$BEGIN}" --end "${EVAL_END:-$END}")
BUDGET=(--episodes "${EPISODES:-10}" --epsilon-decay-episodes "${EPSILON_DECAY_EPISODES:-18}"
    --gradient-steps "${GRADIENT_STEPS:-300}" --validate-every "${VALIDATE_EVERY:-5}" --validation-seeds 2)
mkdir -p "$OUT/models"
copy_unguarded models/star-lower-manhattan-weekday "$OUT/models/star@eco-1"
STAGES="${STAGES:-train eval}"
F="f$TRAIN_FLEET"
# A training window other than the default half hour is named in its models: f100-180min.
(( END - BEGIN == 1800 )) || F="$F-$(( (END - BEGIN) / 60 ))min"
for kind in $TRAINED; do
    case "$kind" in
        star-eco | star-paper | deeppool) ;;
        *) echo "TRAINED: unknown training '$kind' (star-eco, star-paper, deeppool)" >&2; exit 2 ;;
    esac
done

train() { # NAME KIND FLAGS...
    local name="$1" kind="$2"
    shift 2
    /usr/bin/time -v "$STAR" train --policy "$kind" "${WINDOW[@]}" --fleet "$TRAIN_FLEET" \
        --split train "${BUDGET[@]}" "$@" --checkpoint "$OUT/train-$name/$kind" \
        --out "$OUT/train-$name" > "$OUT/train-$name.log" 2>&1
    for ext in safetensors json; do
        cp "$OUT/train-$name/$kind-best.$ext" "$OUT/models/$name.$ext"
    done
}

trained=""
pids=()
# NAME KIND FLAGS...: NAME joins the sweep, and is trained now when the train stage runs.
training() {
    trained="$trained,$1"
    if [[ " $STAGES " == *" train "* ]]; then
        train "$@" &
        pids+=($!)
    fi
}
for kind in $TRAINED; do
    case "$kind" in
        star-eco) for s in $SEEDS_TRAIN; do
            training "star@$F-eco-1-s$s" star --reward eco --eco-weight 1 --seed "$s"
        done ;;
        star-paper) training "star@$F-paper" star --reward paper ;;
        deeppool) training deeppool deeppool --reward paper ;;
    esac
done
for pid in "${pids[@]}"; do wait "$pid"; done # a failed training stops the script
[[ " $STAGES " == *" eval "* ]] || exit 0

FLEETS="${FLEETS:-5,10}"
# STAR and the trainings before ha and gr, so that a stopped sweep has them. Paired against
# star eval's default baselines (none, gr, ha, deeppool), those of them that ran.
"$STAR" eval --resume --policies "${POLICIES:-none,star@eco-1$trained,ha,gr}" \
    "${EVAL_WINDOW[@]}" --split test --fleets "$FLEETS" \
    --seeds "${SEEDS:-10}" --jobs "${JOBS:-2}" --checkpoints "$OUT/models" --out "$OUT/eval" \
    > "$OUT/eval.log" 2>&1
: > "$OUT/eval/moves.md"
: > "$OUT/eval/co2-by-duty.md"
for fleet in ${FLEETS//,/ }; do
    "$STAR" report moves "$OUT/eval" --fleet "$fleet" >> "$OUT/eval/moves.md"
    "$STAR" report duties "$OUT/eval" --fleet "$fleet" >> "$OUT/eval/co2-by-duty.md"
done
echo "done: $OUT/eval (table3.md, paired.md, moves.md, co2-by-duty.md)"
