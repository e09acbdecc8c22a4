#!/usr/bin/env bash
# Can street friction make the Lower Manhattan scenario as slow as Lower Manhattan is, without
# gridlock (experiments/can-street-friction-make-lower-manhattan-as-slow-as-it-is/README.md)?
# The weekday background driven alone in SUMO with every vehicle's desired speed at F times the
# speed limit (vType speedFactor F: the signals-to-pedestrians-to-double-parking friction the
# network model lacks) and its volume scaled by K (SUMO's --scale). Calibrated on a train-split
# day, the chosen (K, F) then checked on both test-split days, and last the shipped
# `lower-manhattan-realistic` scenario as built (its own network, every lane's speed limit
# times the friction, and its own repeated background, vehicles at their default speed
# factor) on the same test days.
#
#   [FRICTIONS="0.4 0.5 0.6"] [SCALES="1 2"] [JOBS=1] [STAGES="calibrate test scenario"] experiments/can-street-friction-make-lower-manhattan-as-slow-as-it-is/run.sh [OUT=out/street-friction]
#
# STAGES picks what runs: `calibrate` (the grid on the train day, the registered pick),
# `test` (the pick on both test days; needs the calibration's chosen.txt) and `scenario` (the
# shipped scenario as built, which needs neither).
# JOBS SUMO runs at once (a bare SUMO run's figures do not depend on the machine's load). A
# finished run (its statistics written) is not run again.
# Layout: OUT/calibration/{trips,stats,summary}-xK-fF.xml + speeds.md/.svg + chosen.txt;
# OUT/test-SEED/ the chosen run on each test day, the same files; OUT/scenario-SEED/ the
# scenario as built (trips-lower-manhattan-realistic.xml, ...).
set -euo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$HERE/../lib/env.sh"
OUT="${1:-out/street-friction}"
# Mean trip speed per half hour against NYC DOT's 8 mph for Manhattan below 60th Street
# (`star report speeds`); NET: the network the runs drove.
speeds() { # DIR [--pick]
    "$STAR" report speeds "$1" --net "${NET:-$STAR_DATA_DIR/lower-manhattan/osm.net.xml.gz}" \
        --target-mph 8 "${@:2}"
}
SUMO="$(dirname "$STAR_PYTHON")/sumo"
mkdir -p "$OUT"

background_of() { # SPLIT SEED DIR: the window's background file, generated into the scenario cache
    "$STAR" scenario materialize --scenario lower-manhattan-weekday --split "$1" --seed "$2" \
        --begin 28800 --end 39600 --fleet 1 --out "$3/scenario" > "$3/materialize.log" 2>&1
    local file
    file="$(ls "${STAR_CACHE_DIR:-$HOME/.cache/star}"/scenarios/lower-manhattan-weekday/share0.15-"$1"-day*-s"$2"-28800-39600/demand.background.rou.xml 2>/dev/null | head -1)"
    [ -n "$file" ] || { echo "no background file for $1 seed $2 (see $3/materialize.log)" >&2; exit 1; }
    echo "$file"
}

JOBS="${JOBS:-1}"
drive() { # DIR BACKGROUND K F, in the background once JOBS are running
    while [ "$(jobs -rp | wc -l)" -ge "$JOBS" ]; do wait -n; done
    drive_now "$@" &
}

drive_now() { # DIR BACKGROUND K F: the background × K, every vehicle at F times the limit
    local name="x$3-f$4"
    sed "s|<vType id=\"hdv\" |<vType id=\"hdv\" speedFactor=\"$4\" |" "$2" > "$1/background-x$3-f$4.rou.xml"
    grep -q "speedFactor=\"$4\"" "$1/background-x$3-f$4.rou.xml" || { echo "no hdv vType in $2" >&2; exit 1; }
    sumo_run "$1" "$name" "$STAR_DATA_DIR/lower-manhattan/osm.net.xml.gz" "$1/background-x$3-f$4.rou.xml" "$3"
}

sumo_run() { # DIR NAME NET ROUTES SCALE: bare SUMO, 08:00-11:00, unless NAME already finished
    grep -qs vehicleTripStatistics "$1/stats-$2.xml" && return 0
    echo "$(date -u +%H:%M) $1: $2"
    /usr/bin/time -f "$2 wall %e s, peak %M KB" "$SUMO" -n "$3" -r "$4" \
        --begin 28800 --end 39600 --scale "$5" --time-to-teleport 300 \
        --tripinfo-output "$1/trips-$2.xml" --statistic-output "$1/stats-$2.xml" \
        --summary-output "$1/summary-$2.xml" \
        --ignore-route-errors --no-step-log --no-warnings > "$1/$2.log" 2>&1
    tail -1 "$1/$2.log"
}

STAGES="${STAGES:-calibrate test scenario}"
wants() { [[ " $STAGES " == *" $1 "* ]]; }

# Calibration: a train-split day (seed 0: Monday), every (K, F) of the grid.
CAL="$OUT/calibration"
mkdir -p "$CAL"
if wants calibrate; then
background="$(background_of train 0 "$CAL")"
for f in ${FRICTIONS:-0.4 0.5 0.6}; do
    for k in ${SCALES:-1 2}; do drive "$CAL" "$background" "$k" "$f"; done
done
wait
for f in ${FRICTIONS:-0.4 0.5 0.6}; do
    for k in ${SCALES:-1 2}; do
        grep -qs vehicleTripStatistics "$CAL/stats-x$k-f$f.xml" || { echo "$CAL: run x$k-f$f did not finish (its log: $CAL/x$k-f$f.log)" >&2; exit 1; }
    done
done
speeds "$CAL" --svg "$CAL/speeds.svg" > "$CAL/speeds.md"
cat "$CAL/speeds.md"
speeds "$CAL" --pick > "$CAL/chosen.txt" || echo "no calibrated world: nothing to check on the test days"
fi

# Check: the chosen world on both test-split days (seeds 1000: Tuesday, 1001: Friday).
if wants test; then
chosen="$(cat "$CAL/chosen.txt" 2>/dev/null || true)"
[ -n "$chosen" ] || { echo "$CAL/chosen.txt: no calibrated world picked (run STAGES=calibrate first)" >&2; exit 1; }
k="${chosen#x}"; k="${k%%-f*}"; f="${chosen##*-f}"
echo "chosen: × $k, friction $f"
for seed in 1000 1001; do
    mkdir -p "$OUT/test-$seed"
    drive "$OUT/test-$seed" "$(background_of test "$seed" "$OUT/test-$seed")" "$k" "$f"
done
wait
for seed in 1000 1001; do
    speeds "$OUT/test-$seed" --svg "$OUT/test-$seed/speeds.svg" > "$OUT/test-$seed/speeds.md"
    cat "$OUT/test-$seed/speeds.md"
done
fi

# The scenario as built, on the same test days: what every run of it drives.
scenario_now() { # SEED
    local dir="$OUT/scenario-$1" net background
    "$STAR" scenario materialize --scenario lower-manhattan-realistic --split test --seed "$1" \
        --begin 28800 --end 39600 --fleet 1 --out "$dir/scenario" > "$dir/materialize.log" 2>&1
    net="$(ls "$dir"/scenario/*.net.xml.gz | head -1)"
    background="$(ls "${STAR_CACHE_DIR:-$HOME/.cache/star}"/scenarios/lower-manhattan-realistic/share0.15-test-day*-s"$1"-28800-39600/background-x*.rou.xml | head -1)"
    sumo_run "$dir" lower-manhattan-realistic "$net" "$background" 1
}
wants scenario || exit 0
for seed in 1000 1001; do
    mkdir -p "$OUT/scenario-$seed"
    while [ "$(jobs -rp | wc -l)" -ge "$JOBS" ]; do wait -n; done
    scenario_now "$seed" &
done
wait
for seed in 1000 1001; do
    dir="$OUT/scenario-$seed"
    NET="$(ls "$dir"/scenario/*.net.xml.gz | head -1)" speeds "$dir" --svg "$dir/speeds.svg" > "$dir/speeds.md"
    cat "$dir/speeds.md"
done
