#!/usr/bin/env bash
# Does rebalancing pay for its CO2 when idling is not free
# (experiments/does-rebalancing-pay-when-idling-is-not-free/README.md)? `none` and the `oracle-eco`
# yardstick in each idle world, fleet 100, 08:00–11:00 of the test split of
# lower-manhattan-weekday, the same seeds in every world, paired. Then the shipped STAR
# (trained in park-anywhere) in every world, served outside its idle mode knowingly. Stage 2
# (train-cruise, eval-cruise): STAR and DeepPool trained in `cruise`, then tested there. Stage 3
# (train-cruise-paper, eval-cruise-paper): STAR with the paper reward, two training seeds. Stage 4
# (curb-idling): `none` and the yardstick with engines idling at the curb. Stage 5
# (train-curb-idling, eval-curb-idling, and -1 for training seed 1): STAR and DeepPool trained
# and tested at the curb. Stage 6 (parking): `none`, the yardstick, `gr` and `ha` where idle
# vehicles may stand only at legal curb places with a free space. Stage 7 (congestion, or its
# halves congestion-parking and congestion-cruise; congestion-heuristics): the yardstick in
# calibrated congestion (lower-manhattan-realistic), with finite parking and cruising. Stage 8
# (train-congested-cruise, eval-congested-cruise): STAR and DeepPool trained and tested in
# calibrated congestion with cruising.
# Needs a torch build: `cargo build --release -p star-cli --features torch --bin star`.
#
#   [SEEDS=10 STAGES="yardstick star train-cruise eval-cruise" RESUME=1] experiments/does-rebalancing-pay-when-idling-is-not-free/run.sh [OUT=out/idle-worlds]
#
# Layout: OUT/WORLD/fleet-100/POLICY/seed-S/metrics.json (WORLD an --idle mode); OUT/check
# holds one `none` run in curb-idling, the check that its motion is park-anywhere's.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../lib/env.sh"
OUT="${1:-out/idle-worlds}"
SEEDS="${SEEDS:-10}"
WINDOW=(--scenario lower-manhattan-weekday --split test --begin 28800 --end 39600 --fleets 100)
mkdir -p "$OUT/models"
copy_unguarded models/star-lower-manhattan-weekday "$OUT/models/star@shipped"
evaluate() { # WORLD OUTDIR POLICIES SEEDS [extra flags]
    local world="$1" dir="$2" policies="$3" seeds="$4"
    shift 4
    echo "$(date -u +%H:%M) $world: $policies × $seeds seeds → $dir"
    "$STAR" eval --policies "$policies" --seeds "$seeds" --jobs 2 --baselines "${BASELINES:-none}" --idle "$world" \
        "${WINDOW[@]}" --checkpoints "$OUT/models" --out "$dir" ${RESUME:+--resume} "$@" \
        > "$dir.log" 2>&1
}
train_in() { # WORLD NAME KIND FLAGS...: trains KIND in WORLD, its best checkpoint → OUT/models/NAME
    local world="$1" name="$2" kind="$3"
    shift 3
    echo "$(date -u +%H:%M) training $name in $world"
    "$STAR" train --policy "$kind" --idle "$world" --scenario "${TRAIN_SCENARIO:-lower-manhattan-weekday}" \
        --begin 28800 --end 30600 --fleet 100 --split train --episodes 10 \
        --epsilon-decay-episodes 18 --gradient-steps 300 --validate-every 5 --validation-seeds 2 \
        "$@" --checkpoint "$OUT/train-$name/$kind" --out "$OUT/train-$name" \
        > "$OUT/train-$name.log" 2>&1
    for ext in safetensors json; do
        cp "$OUT/train-$name/$kind-best.$ext" "$OUT/models/$name.$ext"
    done
}
for stage in ${STAGES:-yardstick star}; do
    case "$stage" in
        yardstick)
            # Most informative first: park-anywhere's oracle-eco was measured before
            # (../three-hour-window/README.md), so it runs last; `none` in park-anywhere serves curb-idling too.
            evaluate cruise "$OUT/cruise" none,oracle-eco "$SEEDS"
            evaluate park-anywhere "$OUT/park-anywhere" none "$SEEDS"
            evaluate curb-idling "$OUT/check" none 1
            evaluate curb-idling "$OUT/curb-idling" oracle-eco "$SEEDS"
            evaluate park-anywhere "$OUT/park-anywhere-oracle" oracle-eco "$SEEDS"
            ;;
        star)
            evaluate park-anywhere "$OUT/park-anywhere-star" star@shipped "$SEEDS"
            evaluate cruise "$OUT/cruise-star" star@shipped "$SEEDS" --allow-idle-mismatch
            evaluate curb-idling "$OUT/curb-idling-star" star@shipped "$SEEDS" --allow-idle-mismatch
            ;;
        train-cruise)
            # Stage 2 of the README: the shipped checkpoint's training protocol, in `cruise`.
            pids=()
            train_in cruise star@cruise-eco-1 star --reward eco --eco-weight 1 --seed 0 &
            pids+=($!)
            train_in cruise deeppool@cruise deeppool --reward paper &
            pids+=($!)
            for pid in "${pids[@]}"; do wait "$pid"; done # a failed training stops the script
            ;;
        eval-cruise)
            BASELINES=none,deeppool@cruise evaluate cruise "$OUT/cruise-trained" \
                none,star@cruise-eco-1,deeppool@cruise,star@shipped "$SEEDS" --allow-idle-mismatch
            ;;
        train-cruise-paper)
            # Stage 3: is the eco reward why STAR missed? STAR with the paper reward, two seeds.
            pids=()
            for seed in 0 1; do
                train_in cruise "star@cruise-paper-$seed" star --reward paper --seed "$seed" &
                pids+=($!)
            done
            for pid in "${pids[@]}"; do wait "$pid"; done
            ;;
        eval-cruise-paper)
            evaluate cruise "$OUT/cruise-paper" none,star@cruise-paper-0,star@cruise-paper-1 "$SEEDS"
            ;;
        curb-idling)
            # Stage 4: the yardstick with idle engines running at the curb, `none` beside it.
            evaluate curb-idling "$OUT/curb-idling-yardstick" none,oracle-eco "$SEEDS"
            ;;
        train-curb-idling)
            # Stage 5: STAR (paper reward, stage 3's better STAR) and DeepPool, trained at the curb.
            pids=()
            train_in curb-idling star@curb-paper-0 star --reward paper --seed 0 &
            pids+=($!)
            train_in curb-idling deeppool@curb deeppool --reward paper &
            pids+=($!)
            for pid in "${pids[@]}"; do wait "$pid"; done
            ;;
        eval-curb-idling)
            BASELINES=none,deeppool@curb evaluate curb-idling "$OUT/curb-idling-trained" \
                none,star@curb-paper-0,deeppool@curb "$SEEDS"
            ;;
        train-curb-idling-1)
            # Stage 5, training seed 1 of both methods.
            pids=()
            train_in curb-idling star@curb-paper-1 star --reward paper --seed 1 &
            pids+=($!)
            train_in curb-idling deeppool@curb-1 deeppool --reward paper --seed 1 &
            pids+=($!)
            for pid in "${pids[@]}"; do wait "$pid"; done
            ;;
        eval-curb-idling-1)
            # Paired with the seed-0 sweep's `none` runs, copied in and resumed over.
            mkdir -p "$OUT/curb-idling-trained-1/fleet-100"
            cp -rn "$OUT/curb-idling-trained/fleet-100/none" "$OUT/curb-idling-trained-1/fleet-100/"
            BASELINES=none,deeppool@curb-1 RESUME=1 evaluate curb-idling "$OUT/curb-idling-trained-1" \
                none,star@curb-paper-1,deeppool@curb-1 "$SEEDS"
            ;;
        parking)
            # Stage 6: finite legal parking; `none` first, the yardstick, then the heuristics.
            evaluate parking "$OUT/parking" none,oracle-eco,gr,ha "$SEEDS"
            ;;
        parking-star)
            # Not part of stage 6's decision (added after it): the shipped STAR, trained in
            # park-anywhere, with and without its shipped guard, served knowingly in `parking`;
            # paired with stage 6's `none` runs, copied in and resumed over.
            mkdir -p "$OUT/parking-star/fleet-100"
            cp -rn "$OUT/parking/fleet-100/none" "$OUT/parking-star/fleet-100/"
            RESUME=1 evaluate parking "$OUT/parking-star" none,star@shipped,star@shipped+guard=demand \
                "$SEEDS" --allow-idle-mismatch
            ;;
        congestion | congestion-parking | congestion-cruise)
            # Stage 7: calibrated congestion, the same window, seeds and fleet; parking first
            # (the honest world), then cruising (where the yardstick paid in light traffic).
            # `congestion` runs both; either half alone when the other's runs are on record.
            WINDOW=(--scenario lower-manhattan-realistic --split test --begin 28800 --end 39600 --fleets 100)
            if [ "$stage" != congestion-cruise ]; then
                evaluate parking "$OUT/congested-parking" none,oracle-eco "$SEEDS"
            fi
            if [ "$stage" != congestion-parking ]; then
                evaluate cruise "$OUT/congested-cruise" none,oracle-eco "$SEEDS"
            fi
            ;;
        congestion-heuristics)
            # Stage 7, after the yardstick: gr and ha in calibrated congestion with parking,
            # paired with the stage's `none` runs, copied in and resumed over.
            WINDOW=(--scenario lower-manhattan-realistic --split test --begin 28800 --end 39600 --fleets 100)
            mkdir -p "$OUT/congested-parking-heuristics/fleet-100"
            cp -rn "$OUT/congested-parking/fleet-100/none" "$OUT/congested-parking-heuristics/fleet-100/"
            RESUME=1 evaluate parking "$OUT/congested-parking-heuristics" none,gr,ha "$SEEDS"
            ;;
        train-congested-cruise)
            # Stage 8: stage 5's protocol in calibrated congestion with cruising, where stage 7's
            # yardstick paid: STAR (paper reward) and DeepPool, one training seed each.
            pids=()
            TRAIN_SCENARIO=lower-manhattan-realistic train_in cruise star@congested-cruise-paper-0 star \
                --reward paper --seed 0 &
            pids+=($!)
            TRAIN_SCENARIO=lower-manhattan-realistic train_in cruise deeppool@congested-cruise deeppool \
                --reward paper &
            pids+=($!)
            for pid in "${pids[@]}"; do wait "$pid"; done
            ;;
        eval-congested-cruise)
            WINDOW=(--scenario lower-manhattan-realistic --split test --begin 28800 --end 39600 --fleets 100)
            BASELINES=none,deeppool@congested-cruise evaluate cruise "$OUT/congested-cruise-trained" \
                none,star@congested-cruise-paper-0,deeppool@congested-cruise "$SEEDS"
            ;;
        *) echo "unknown stage $stage (yardstick, star, train-cruise, eval-cruise, train-cruise-paper, eval-cruise-paper, curb-idling, train-curb-idling, eval-curb-idling, train-curb-idling-1, eval-curb-idling-1, parking, parking-star, congestion, congestion-parking, congestion-cruise, congestion-heuristics, train-congested-cruise, eval-congested-cruise)" >&2; exit 2 ;;
    esac
done
echo "tables: $STAR report worlds $OUT"
