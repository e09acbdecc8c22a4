#!/usr/bin/env bash
# The before/after runs of issue 11 (experiments/fleet-mechanics/README.md): none, gr and ha at fleets 10
# and 100 × seeds 0–2 on the paper's window and on lower-manhattan-weekday (test split,
# 08:00–09:00), two simulations at a time. BEFORE names a `star` binary built from the commit
# before the change (its runs use the same request files; it cannot read background files).
#
#   [FLEETS="10 100"] experiments/fleet-mechanics/run.sh after|before|interval [OUT=out/fleet-mechanics]
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../lib/env.sh"
KIND="${1:?after, before or interval}"
OUT="${2:-out/fleet-mechanics}"
BEFORE="${BEFORE:-out/star-before}"
D="$STAR_DATA_DIR/lower-manhattan"
CACHE="${STAR_CACHE_DIR:-$HOME/.cache/star}/scenarios/lower-manhattan-weekday"
jobs=()
for fleet in ${FLEETS:-10 100}; do for policy in none gr ha; do for seed in 0 1 2; do
  case "$KIND" in
    after)
      jobs+=("$STAR sim --scenario lower-manhattan-paper --split test --begin 28800 --end 39600 --fleet $fleet --policy $policy --seed $seed --out $OUT/after/paper-$policy-f$fleet-s$seed")
      jobs+=("$STAR sim --scenario lower-manhattan-weekday --split test --fleet $fleet --policy $policy --seed $seed --out $OUT/after/weekday-$policy-f$fleet-s$seed") ;;
    before)
      day=$([ $((seed % 2)) -eq 0 ] && echo 1 || echo 4)
      req="$CACHE/share0.15-test-day$day-s$seed-28800-32400/demand.person.xml"
      jobs+=("$BEFORE sim --net $D/osm.net.xml.gz --requests $req --begin 28800 --end 32400 --fleet $fleet --policy $policy --seed $seed --out $OUT/before/weekday-$policy-f$fleet-s$seed") ;;
    interval)
      [ "$policy" = none ] && [ "$fleet" = 100 ] && \
        jobs+=("$STAR sim --scenario lower-manhattan-weekday --split test --fleet $fleet --policy $policy --seed $seed --dispatch-interval 90 --out $OUT/interval90/weekday-$policy-f$fleet-s$seed") ;;
  esac
done; done; done
# REVERSE=1 takes the jobs last first: a second invocation then works towards the first one.
order=cat; [ "${REVERSE:-0}" = 1 ] && order=tac
printf '%s\n' "${jobs[@]}" | $order | xargs -P "${JOBS:-2}" -I CMD bash -c 'o=$(echo "CMD" | sed "s/.*--out //"); [ -f "$o/metrics.json" ] || { mkdir -p "$o"; CMD > "$o.log" 2>&1 || echo "FAILED: CMD"; }'
echo "done: $KIND"
