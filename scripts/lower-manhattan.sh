#!/usr/bin/env bash
# The paper's scenario: Lower Manhattan, the 3-hour window 806400-817200 s, 10 taxis, for the
# policies none, ha and gr, with and without generated background traffic, plus bare SUMO on
# the same files for the bridge's overhead. Needs the real data (../shared/data or
# $STAR_DATA_DIR). Prints one line per run; outputs go to out/lower-manhattan/.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
DATA="${STAR_DATA_DIR:-$ROOT/../shared/data}/lower-manhattan"
[ -f "$DATA/osm.net.xml.gz" ] || { echo "no Lower Manhattan data in $DATA (set STAR_DATA_DIR)" >&2; exit 1; }
scripts/bootstrap.sh sumo build-deps
# shellcheck source=/dev/null
source .star-env
cargo build --release --locked -p star-cli --bin star
STAR=target/release/star
OUT=out/lower-manhattan
mkdir -p "$OUT"
COMMON=(--net "$DATA/osm.net.xml.gz" --requests "$DATA/requests-days00-20.person.xml"
        --begin 806400 --end 817200 --fleet "${FLEET:-10}" --seed "${SEED:-0}")
summary() {
    python3 - "$1" "$2" <<'PY'
import json, sys
m = json.load(open(sys.argv[1] + "/metrics.json"))
k, t = m["metrics"], m["timing"]
f = lambda v, d: "-" if v is None else f"{v:.{d}f}"
hours = (m["end_s"] - m["begin_s"]) / 3600
print(f"{sys.argv[2]:<22} CO2/pax {f(k['co2_per_passenger_kg'], 3)} kg  service {f(k['service_rate'], 3)}  "
      f"dist {k['average_travel_distance_km']:.2f} km  delay {f(k['average_travel_delay_s'], 1)} s  "
      f"wait {f(k['average_waiting_time_s'], 1)} s  ({k['requests_served']}/{k['requests_received']} served, "
      f"{k['requests_rejected']} rejected)  wall {t['total_s']:.1f} s = {t['total_s'] / hours:.1f} s/sim-h")
PY
}
for background in "${BACKGROUND:-600}" 0; do
    for policy in none ha gr; do
        dir="$OUT/$policy-bg$background"
        "$STAR" sim "${COMMON[@]}" --policy "$policy" --background-per-hour "$background" --out "$dir" > "$dir.log" 2>&1 \
            || { cat "$dir.log"; exit 1; }
        summary "$dir" "$policy bg=$background/h"
    done
    bare="$OUT/bare-bg$background"
    "$STAR" sim "${COMMON[@]}" --bare --background-per-hour "$background" --out "$bare" | grep "bare sumo"
done
