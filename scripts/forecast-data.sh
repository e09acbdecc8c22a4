#!/usr/bin/env bash
# The forecaster's data and its table (issue #5): simulated days on the default grid and on
# Lower Manhattan (real requests of days 0-20, 08:00-11:00 each), then the STGCN trained on
# each and compared with the baselines on held-out days. Lower Manhattan needs the real data
# (../shared/data or $STAR_DATA_DIR); without it only the grid runs.
# Knobs: GRID_DAYS (24), LM_DAYS (21), EPOCHS (60). Outputs: out/forecast/{grid,lower-manhattan}.*
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
scripts/bootstrap.sh sumo libtorch build-deps
# shellcheck source=/dev/null
source .star-env
cargo build --release --locked -p star-cli --features torch --bin star
STAR=target/release/star
EPOCHS="${EPOCHS:-60}"
collect_and_train() { # NAME SCENARIO DAYS COLLECT-ARGS...
    local name="$1" scenario="$2" days="$3"
    shift 3
    local dir="out/collect/$name"
    if [ ! -f "$dir/complete" ]; then
        rm -rf "$dir"
        "$STAR" forecast collect --days "$days" --policy none --out "$dir" "$@" > "$dir.log" 2>&1 \
            || { tail -30 "$dir.log"; exit 1; }
        touch "$dir/complete"
    fi
    local net=()
    [ "$name" = grid ] || net=(--net "$DATA/osm.net.xml.gz")
    "$STAR" trainer forecast --database-url "sqlite://$ROOT/$dir/star.sqlite" --scenario "$scenario" "${net[@]}" \
        --validation-days 3 --test-days 3 --epochs "$EPOCHS" --out "out/forecast/$name"
}
mkdir -p out/collect
# 06:00-12:00 of each day: the morning ramp of the hourly profile.
collect_and_train grid grid-8x24 "${GRID_DAYS:-24}" --begin 21600 --end 43200
DATA="${STAR_DATA_DIR:-$ROOT/../shared/data}/lower-manhattan"
if [ -f "$DATA/osm.net.xml.gz" ]; then
    collect_and_train lower-manhattan osm.net.xml.gz "${LM_DAYS:-21}" \
        --net "$DATA/osm.net.xml.gz" --requests "$DATA/requests-days00-20.person.xml" --begin 28800 --end 39600
else
    echo "no Lower Manhattan data in $DATA (set STAR_DATA_DIR): grid only" >&2
fi
