#!/usr/bin/env bash
# Is the shipped STAR safe outside the conditions it was trained in, and does a move guard make
# it so (experiments/star-outside-its-envelope/README.md)? Stages, each a `star eval` folder
# under OUT, paired by seed (test seeds 1000…):
#   evening     the held-out evening (day 10 of the paper's requests, 17:00–20:00, given
#               with --net/--requests as a user would), fleet 10: none, gr, ha, the shipped
#               STAR, and STAR under each guard rule;
#   morning-100 the 3-hour morning window STAR gains in (08:00–11:00, test split of
#               lower-manhattan-weekday, fleet 100): none, STAR, STAR under the `unserved`
#               rule (the guard must not take the gain away);
#   times       the robustness table: one hour at each of four times of day on the test
#               split of each named scenario, at FLEETS (default 10): none, gr, ha, STAR,
#               STAR under the `unserved` rule.
# Needs a torch build: `cargo build --release -p star-cli --features torch --bin star`.
#
#   [SEEDS=10 STAGES="evening morning-100 times" FLEETS=10 JOBS=2 POLICIES=… RESUME=1
#    SCENARIOS="lower-manhattan-weekday lower-manhattan-paper" TIMES="night morning midday evening"]
#   experiments/star-outside-its-envelope/run.sh [OUT=out/envelope]
# POLICIES replaces the stage's list, SCENARIOS and TIMES narrow the `times` stage (a subset
# when time is short; the rest can follow with RESUME=1, which keeps every finished run).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../lib/env.sh"
OUT="${1:-out/envelope}"
SEEDS="${SEEDS:-10}"
FLEETS="${FLEETS:-10}"
mkdir -p "$OUT/models"
copy_unguarded models/star-lower-manhattan-weekday "$OUT/models/star"
evaluate() { # OUTDIR POLICIES FLEETS [window and extra flags]
    local dir="$1" policies="$2" fleets="$3"
    shift 3
    mkdir -p "$(dirname "$dir")"
    echo "$(date -u +%H:%M) $policies × fleets $fleets × $SEEDS seeds → $dir"
    "$STAR" eval --policies "$policies" --fleets "$fleets" --seeds "$SEEDS" --jobs "${JOBS:-2}" --baselines none \
        --checkpoints "$OUT/models" --out "$dir" ${RESUME:+--resume} "$@" > "$dir.log" 2>&1
}
D="$STAR_DATA_DIR/lower-manhattan"
# Four times of day, one hour each (seconds since the scenario day's midnight).
WINDOWS=("night 7200 10800" "morning 28800 32400" "midday 43200 46800" "evening 64800 68400")
for stage in ${STAGES:-evening morning-100 times}; do
    case "$stage" in
        evening)
            # The network given by path is calibrated on first use: once, before runs in parallel.
            [ -f "$OUT/evening-first-run/metrics.json" ] || "$STAR" sim --net "$D/osm.net.xml.gz" --requests "$D/requests-days00-20.person.xml" \
                --begin 925200 --end 936000 --fleet 10 --policy none --seed 1000 \
                --out "$OUT/evening-first-run" > "$OUT/evening-first-run.log" 2>&1
            evaluate "$OUT/evening" "${POLICIES:-none,gr,ha,star,star+guard,star+guard=unserved}" 10 \
                --net "$D/osm.net.xml.gz" --requests "$D/requests-days00-20.person.xml" \
                --begin 925200 --end 936000
            ;;
        morning-100)
            evaluate "$OUT/morning-100" "${POLICIES:-none,star,star+guard=unserved}" 100 \
                --scenario lower-manhattan-weekday --split test --begin 28800 --end 39600
            ;;
        times)
            for scenario in ${SCENARIOS:-lower-manhattan-weekday lower-manhattan-paper}; do
                for w in "${WINDOWS[@]}"; do
                    read -r name begin end <<< "$w"
                    [[ " ${TIMES:-night morning midday evening} " == *" $name "* ]] || continue
                    evaluate "$OUT/times/$scenario/$name" "${POLICIES:-none,gr,ha,star,star+guard=unserved}" "$FLEETS" \
                        --scenario "$scenario" --split test --begin "$begin" --end "$end"
                done
            done
            ;;
        *) echo "unknown stage $stage (evening, morning-100, times)" >&2; exit 2 ;;
    esac
done
