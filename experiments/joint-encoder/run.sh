#!/usr/bin/env bash
# Issue 13: the joint encoder's λ sweep on lower-manhattan-weekday, with the forecast MAE
# before and after joint training (experiments/joint-encoder/README.md). Stages:
#   collect   region volumes of $TRAIN_DAYS train-split days (Mon/Wed), 1 validation day (Thu)
#             and $TEST_DAYS test days (Tue/Fri), $COLLECT_BEGIN-$COLLECT_END, fleet 100,
#             policy none, into one database in that order (the forecaster's split is by order);
#   forecast  the STGCN trained on the train days (early stopping on the validation day) and
#             scored on the test days with the baselines: the "before";
#   train     STAR at fleet 100 on the shipped STAR's recipe (eco reward weight 1, 10 episodes
#             x 300 gradient steps, epsilon 1 -> 0.05 over 18 episodes, greedy validation on
#             2 Thursday runs every 5 episodes, the best kept) with --encoder joint from that
#             STGCN for each entry of $LAMBDAS (λ, or λ:LR for an encoder learning rate other
#             than 1e-4), and once with the STGCN frozen (serving ĥ, not tuned; FROZEN=0 skips
#             it); all at once, one SUMO each;
#   score     every tuned encoder (the best validated policy's, TUNED-best) on the same test
#             days: the "after";
#   eval      test split, $SEEDS seeds, 08:00-08:30 at fleet 100: none, the shipped STAR
#             (ĥ = the observed volumes) and each new policy with its own encoder served by
#             `star forecast`; paired against none and the shipped STAR.
#
#   [STAGES="collect forecast train score eval" LAMBDAS="0 1 10 100 10:1e-5" FROZEN=1 \
#    TRAIN_DAYS=6 TEST_DAYS=2 SEEDS=10] experiments/joint-encoder/run.sh [OUT=out/joint-encoder]
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../lib/env.sh"
OUT="${1:-out/joint-encoder}"
STAGES="${STAGES:-collect forecast train score eval}"
LAMBDAS="${LAMBDAS:-0 1 10 100 10:1e-5}"
FROZEN="${FROZEN:-1}"
# The policy name of a $LAMBDAS entry: star@joint-λ, or star@joint-λ-lrLR.
joint_name() { # λ[:LR]
    local lambda="${1%%:*}"
    if [[ "$1" == *:* ]]; then echo "star@joint-$lambda-lr${1#*:}"; else echo "star@joint-$lambda"; fi
}
TRAIN_DAYS="${TRAIN_DAYS:-6}"
TEST_DAYS="${TEST_DAYS:-2}"
SCENARIO=(--scenario lower-manhattan-weekday)
WINDOW=("${SCENARIO[@]}" --begin 28800 --end 30600)
DB="sqlite://$ROOT/$OUT/collect/star.sqlite"
STGCN="$OUT/forecast/stgcn"
has() { [[ " $STAGES " == *" $1 "* ]]; }
mkdir -p "$OUT/models"

"$STAR" scenario materialize "${WINDOW[@]}" --out "$OUT/scenario" > "$OUT/scenario.log"

if has collect; then
    rm -rf "$OUT/collect"
    collect() { # SPLIT FIRST-DAY DAYS
        "$STAR" forecast collect "${SCENARIO[@]}" --split "$1" --first-day "$2" --days "$3" \
            --begin "${COLLECT_BEGIN:-27900}" --end "${COLLECT_END:-31500}" --fleet 100 \
            --policy none --seed 0 --out "$OUT/collect" >> "$OUT/collect.log" 2>&1
    }
    : > "$OUT/collect.log"
    collect train 0 "$TRAIN_DAYS"
    collect validation "$TRAIN_DAYS" 1
    collect test $((TRAIN_DAYS + 1)) "$TEST_DAYS"
fi

forecast_table() { # OUT-STEM FLAGS...
    local stem="$1"
    shift
    "$STAR" trainer forecast --database-url "$DB" --scenario lower-manhattan-weekday \
        --scenario-from "$OUT/scenario" --validation-days 1 --test-days "$TEST_DAYS" \
        --out "$stem" "$@"
}
if has forecast; then
    forecast_table "$STGCN" --epochs "${EPOCHS:-100}" > "$OUT/forecast.log" 2>&1
fi

BUDGET=(--episodes 10 --epsilon-decay-episodes 18 --gradient-steps 300 --validate-every 5
    --validation-seeds 2 --reward eco --eco-weight 1)
train() { # NAME FLAGS...
    local name="$1"
    shift
    /usr/bin/time -v "$STAR" train --policy star "${WINDOW[@]}" --fleet 100 --split train \
        "${BUDGET[@]}" --forecast-checkpoint "$STGCN" "$@" \
        --checkpoint "$OUT/train-$name/star" --out "$OUT/train-$name" \
        > "$OUT/train-$name.log" 2>&1
    for ext in safetensors json; do
        cp "$OUT/train-$name/star-best.$ext" "$OUT/models/$name.$ext"
    done
}
if has train; then
    pids=()
    for entry in $LAMBDAS; do
        rate=1e-4
        [[ "$entry" == *:* ]] && rate="${entry#*:}"
        train "$(joint_name "$entry")" --encoder joint --mae-weight "${entry%%:*}" \
            --encoder-learning-rate "$rate" &
        pids+=($!)
    done
    if [ "$FROZEN" = 1 ]; then
        train star@frozen --encoder frozen &
        pids+=($!)
    fi
    for pid in "${pids[@]}"; do wait "$pid"; done # a failed training stops the script
fi

# The encoder each new policy is served with: its training's TUNED-best, or the STGCN.
encoder_of() { # NAME
    case "$1" in
        star@frozen) echo "$STGCN" ;;
        *) echo "$OUT/train-$1/star-encoder-best" ;;
    esac
}
if has score; then
    compared=(--compare "before=$STGCN")
    for entry in $LAMBDAS; do
        name="$(joint_name "$entry")"
        compared+=(--compare "${name#star@}=$(encoder_of "$name")")
    done
    forecast_table "$OUT/forecast/tuned" --score-only "${compared[@]}" > "$OUT/score.log" 2>&1
fi
has eval || exit 0

copy_unguarded models/star-lower-manhattan-weekday "$OUT/models/star@eco-1"
EVAL=("${WINDOW[@]}" --split test --fleets 100 --seeds "${SEEDS:-10}" --jobs 2
    --checkpoints "$OUT/models" --out "$OUT/eval" --baselines none,star@eco-1)
"$STAR" eval --resume --policies none,star@eco-1 "${EVAL[@]}" > "$OUT/eval.log" 2>&1
new=""
[ "$FROZEN" = 1 ] && new="star@frozen"
for entry in $LAMBDAS; do new="$new $(joint_name "$entry")"; done
port=50070
for name in $new; do
    port=$((port + 1))
    "$STAR" forecast --listen "127.0.0.1:$port" --checkpoint "$(encoder_of "$name")" \
        --scenario-from "$OUT/scenario" > "$OUT/forecast-$name.log" 2>&1 &
    server=$!
    until grep -q "listening" "$OUT/forecast-$name.log"; do
        kill -0 "$server" || { cat "$OUT/forecast-$name.log"; exit 1; }
        sleep 1
    done
    "$STAR" eval --resume --policies "$name" "${EVAL[@]}" \
        --forecast-addr "http://127.0.0.1:$port" >> "$OUT/eval.log" 2>&1
    kill "$server"
    wait "$server" || true
done
all="none,star@eco-1"
for name in $new; do all="$all,$name"; done
"$STAR" eval --aggregate --policies "$all" "${EVAL[@]}" >> "$OUT/eval.log" 2>&1
"$STAR" report moves "$OUT/eval" --fleet 100 > "$OUT/eval/moves.md"
echo "done: $OUT/forecast/{stgcn,tuned}.errors.md, $OUT/eval (table3.md, paired.md, moves.md)"
