#!/usr/bin/env bash
# Does a seed fix a run? The same `star eval` seeds run twice, once on a quiet machine and
# once with two CPU hogs beside it, with the dispatcher's work limits (the default) and with
# them lifted so that only the clock stops a solve (the behaviour before the limits). Each
# pair of runs is compared field by field (`star report compare`).
#
#   experiments/dispatch-reproducibility/run.sh OUT_DIR
#
# Settings by environment: SEEDS (default 2), FLEET (100), BEGIN/END (28800/30600), POLICY
# (none), SCENARIO (lower-manhattan-weekday), LIMITS ("work clock": which of the two
# settings to run) and EXTRA (more `star eval` arguments for every run, e.g.
# "--dispatch-budget-ms 150").
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../lib/env.sh"
out="${1:?usage: $0 OUT_DIR}"
SEEDS="${SEEDS:-2}" FLEET="${FLEET:-100}" BEGIN="${BEGIN:-28800}" END="${END:-30600}"
POLICY="${POLICY:-none}" SCENARIO="${SCENARIO:-lower-manhattan-weekday}"
LIMITS="${LIMITS:-work clock}"
read -ra EXTRA <<< "${EXTRA:-}"
mkdir -p "$out"
# One debug line per solve: how often each limit, work or clock, ended one.
export RUST_LOG="${RUST_LOG:-warn,star_dispatcher=debug}"

run() { # NAME EXTRA_ARGS...
  local name="$1"; shift
  "$STAR" eval --resume --policies "$POLICY" --fleets "$FLEET" --seeds "$SEEDS" --jobs 1 \
    --scenario "$SCENARIO" --begin "$BEGIN" --end "$END" --split test \
    --out "$out/$name" "${EXTRA[@]}" "$@" > "$out/$name.log" 2>&1
}

hogs=()
start_hogs() { for _ in 1 2; do (exec yes > /dev/null) & hogs+=($!); done; }
stop_hogs() { kill "${hogs[@]}" 2>/dev/null || true; hogs=(); }
trap stop_hogs EXIT

unlimited=(--shared-trips-per-vehicle 4000000000 --ilp-max-nodes 2000000000)
for limits in $LIMITS; do
  extra=()
  [[ "$limits" == clock ]] && extra=("${unlimited[@]}")
  run "$limits-quiet" "${extra[@]}"
  start_hogs
  run "$limits-loaded" "${extra[@]}"
  stop_hogs
done

{
  echo "# Same seeds, quiet machine against two CPU hogs"
  echo
  echo "\`$0 $out\` (SEEDS=$SEEDS FLEET=$FLEET BEGIN=$BEGIN END=$END POLICY=$POLICY EXTRA=\"${EXTRA[*]}\")"
  for limits in $LIMITS; do
    echo
    echo "## $limits limits"
    echo
    "$STAR" report compare "$out/$limits-quiet" "$out/$limits-loaded"
    for load in quiet loaded; do
      log="$out/$limits-$load.log"
      solves() { sed 's/\x1b\[[0-9;]*m//g' "$log" | grep 'dispatch phases'; }
      echo
      echo "$limits-$load: $(solves | wc -l) solves," \
        "$(solves | grep -c 'work_capped=true') stopped by a work limit," \
        "$(solves | grep -c 'timed_out=true') by the clock"
    done
  done
} > "$out/summary.md"
cat "$out/summary.md"
