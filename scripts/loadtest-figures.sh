#!/usr/bin/env bash
# The decision-latency figures of docs/results/loadtest.md: each service on loopback, loaded
# by `star loadtest` on the same machine (client and server share its cores).
#
#   scripts/loadtest-figures.sh [STAR_BIN]     (default: target/release/star)
#
#   1. Rebalance, policy star (the shipped checkpoint), 100 idle vehicles: --ramp from
#      50/s ×1.5 until p99 passes 5 ms, then one load at twice the last sustained rate.
#   2. Dispatch with 100 vehicles and 20 open requests: --ramp from 2/s ×1.5 until p99
#      passes 250 ms; with 1,000 vehicles and 200 requests (each solve takes about its
#      1 s budget): from 1/s until p99 passes 2.5 s; each then at twice the sustained rate.
# Every load lasts LOAD_S seconds (default 10). PAYLOAD_FROM=RUN_DIR loads a moment of that
# `star sim` run (`star loadtest --payload-from`) instead of random grid positions. Reports
# land in out/loadtest/*; the table in out/loadtest/summary.md.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
# shellcheck source=/dev/null
[ -f .star-env ] && source .star-env
STAR="${1:-$ROOT/target/release/star}"
LOAD_S="${LOAD_S:-10}"
OUT="$ROOT/out/loadtest"
rm -rf "$OUT"
mkdir -p "$OUT"
PAYLOAD=()
[ -n "${PAYLOAD_FROM:-}" ] && PAYLOAD=(--payload-from "$PAYLOAD_FROM")
PIDS=()
trap 'kill "${PIDS[@]}" 2>/dev/null || true' EXIT

# star SERVICE ARGS…: starts it on a free loopback port; prints its URL.
serve() {
    local name="$1"; shift
    local fifo="$OUT/$name.addr"
    "$STAR" "$name" --listen 127.0.0.1:0 --scenario-dir "$OUT/scenario-$name" "$@" \
        > "$fifo" 2> "$OUT/$name.log" &
    PIDS+=($!)
    for _ in $(seq 1 600); do
        if grep -q 'listening on' "$fifo" 2>/dev/null; then
            echo "http://$(head -n1 "$fifo" | awk '{print $NF}')"
            return
        fi
        sleep 0.1
    done
    echo "star $name did not start: $(tail -3 "$OUT/$name.log")" >&2
    exit 1
}

# ramp NAME TARGET RPC FLEET REQUESTS BOUND_MS START_RATE [ARGS…]
ramp() {
    local name="$1" target="$2" rpc="$3" fleet="$4" requests="$5" bound="$6" start="$7"
    shift 7
    echo "== $name: --ramp from $start/s, p99 bound $bound ms" >&2
    "$STAR" loadtest --target "$target" --rpc "$rpc" --fleet "$fleet" --requests "$requests" \
        --ramp --rate "$start" --ramp-factor 1.5 --p99-bound-ms "$bound" \
        --duration "${LOAD_S}s" --scenario-dir "$OUT/scenario-loadtest" --out "$OUT/$name" \
        "${PAYLOAD[@]}" "$@" \
        | tee "$OUT/$name.txt" >&2
    local sustained
    local sustained twice
    sustained="$(sed -n 's/^highest rate .*: \([0-9.]*\)\/s$/\1/p' "$OUT/$name.txt")"
    if [ -n "$sustained" ]; then
        twice="$(awk -v r="$sustained" 'BEGIN { print 2 * r }')"
        echo "== $name: twice the sustained rate, $twice/s" >&2
        "$STAR" loadtest --target "$target" --rpc "$rpc" --fleet "$fleet" --requests "$requests" \
            --rate "$twice" --duration "${LOAD_S}s" \
            --scenario-dir "$OUT/scenario-loadtest" --out "$OUT/$name-overload" "${PAYLOAD[@]}" "$@" \
            | tee "$OUT/$name-overload.txt" >&2
    fi
}

policy="$(serve policy --checkpoint "$ROOT/models/star-grid-8x24")"
ramp rebalance-star-100 "$policy" rebalance 100 20 5 50 --policy star
dispatcher="$(serve dispatcher)"
ramp dispatch-100 "$dispatcher" dispatch 100 20 250 2
ramp dispatch-1000 "$dispatcher" dispatch 1000 200 2500 1

python3 - "$OUT" <<'PY' | tee "$OUT/summary.md"
import json, os, sys
out = sys.argv[1]
print("| load | rate (/s) | answered/s | p50 ms | p90 ms | p99 ms | p99.9 ms | max ms | statuses |")
print("|---|---|---|---|---|---|---|---|---|")
for name in ["rebalance-star-100", "rebalance-star-100-overload", "dispatch-100", "dispatch-100-overload",
             "dispatch-1000", "dispatch-1000-overload"]:
    path = os.path.join(out, name, "report.json")
    if not os.path.exists(path):
        continue
    for load in json.load(open(path))["loads"]:
        statuses = ", ".join(f"{k} {v}" for k, v in sorted(load["statuses"].items()))
        if load.get("client_overloaded"):
            statuses += f", {load['client_overloaded']} not sent (client overloaded)"
        print(f"| {name} | {load['rate_per_s']:.4g} | {load['throughput_per_s']:.4g} | {load['p50_ms']:.2f} | "
              f"{load['p90_ms']:.2f} | {load['p99_ms']:.2f} | {load['p999_ms']:.2f} | {load['max_ms']:.2f} | {statuses} |")
for name in ["rebalance-star-100", "dispatch-100", "dispatch-1000"]:
    txt = open(os.path.join(out, name + ".txt")).read()
    line = [l for l in txt.splitlines() if l.startswith("highest rate")]
    print(f"\n{name}: {line[0] if line else 'no result'}")
PY
