#!/usr/bin/env bash
# Soak and overload of the services (issue 14), on loopback with the release binary:
#
# 1. soak: a dispatcher and a policy service under `star loadtest` at a steady rate for
#    $SOAK (default 10m) each at once, their RSS, threads and open files sampled every
#    second into OUT/soak-{dispatcher,policy}.csv; the summary says whether they stayed flat.
# 2. overload: a dispatcher with the default concurrency limit, closed-loop load at
#    1/16/64/256 callers: how many calls are shed (RESOURCE_EXHAUSTED) and how fast, and
#    whether health stays SERVING while it is full (OUT/overload.csv).
#
# Both cores are shared between the load generator and the servers.
#
#   [SOAK=10m OVERLOAD=20s DISPATCH_RATE=20 REBALANCE_RATE=200] scripts/soak.sh [OUT=out/soak]
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../experiments/lib/env.sh"
OUT="${1:-out/soak}"
mkdir -p "$OUT"
SOAK="${SOAK:-10m}"

start_service() { # NAME PORT [ARGS...]: prints its pid
    local name="$1" port="$2"
    shift 2
    "$STAR" "$name" --listen "127.0.0.1:$port" --scenario-dir "$OUT/scenario" "$@" \
        > "$OUT/$name-$port.log" 2>&1 &
    local pid=$!
    for _ in $(seq 1 600); do
        grep -q "listening on" "$OUT/$name-$port.log" 2>/dev/null && { echo "$pid"; return; }
        sleep 0.1
    done
    echo "$name did not start: $(cat "$OUT/$name-$port.log")" >&2
    exit 1
}

sample() { # PID CSV: RSS (kB), threads, open fds each second while PID lives
    local pid="$1" csv="$2"
    echo "second,rss_kb,threads,fds" > "$csv"
    local t=0
    while kill -0 "$pid" 2>/dev/null; do
        local rss threads fds
        rss=$(awk '/^VmRSS/ {print $2}' "/proc/$pid/status" 2>/dev/null || echo "")
        threads=$(awk '/^Threads/ {print $2}' "/proc/$pid/status" 2>/dev/null || echo "")
        fds=$(ls "/proc/$pid/fd" 2>/dev/null | wc -l)
        [ -n "$rss" ] && echo "$t,$rss,$threads,$fds" >> "$csv"
        t=$((t + 1))
        sleep 1
    done
}

DISPATCHER=$(start_service dispatcher 50061)
POLICY=$(start_service policy 50063)
trap 'kill $DISPATCHER $POLICY 2>/dev/null || true' EXIT
sample "$DISPATCHER" "$OUT/soak-dispatcher.csv" &
sample "$POLICY" "$OUT/soak-policy.csv" &

echo "soak: $SOAK of Dispatch (100 vehicles) at ${DISPATCH_RATE:-20}/s and Rebalance (ha, 100 idle) at ${REBALANCE_RATE:-200}/s"
"$STAR" loadtest --target http://127.0.0.1:50061 --rpc dispatch --fleet 100 --requests 20 \
    --rate "${DISPATCH_RATE:-20}" --duration "$SOAK" --scenario-dir "$OUT/scenario" \
    --out "$OUT/soak-dispatch" > "$OUT/soak-dispatch.log" 2>&1 &
LOAD1=$!
"$STAR" loadtest --target http://127.0.0.1:50063 --rpc rebalance --fleet 100 --requests 20 \
    --rate "${REBALANCE_RATE:-200}" --duration "$SOAK" --scenario-dir "$OUT/scenario" \
    --out "$OUT/soak-rebalance" > "$OUT/soak-rebalance.log" 2>&1 &
LOAD2=$!
wait $LOAD1 $LOAD2
tail -n 2 "$OUT/soak-dispatch.log" "$OUT/soak-rebalance.log"

flat() { # CSV: first and last minute's median RSS, threads and fds
    python3 - "$1" <<'PY'
import csv, statistics, sys
rows = list(csv.DictReader(open(sys.argv[1])))
head, tail = rows[5:65], rows[-60:]
for key in ("rss_kb", "threads", "fds"):
    a = statistics.median(int(r[key]) for r in head)
    b = statistics.median(int(r[key]) for r in tail)
    print(f"  {key}: first minute {a:.0f}, last minute {b:.0f} ({(b - a) / a * 100:+.1f} %)")
PY
}
echo "dispatcher:"; flat "$OUT/soak-dispatcher.csv"
echo "policy:"; flat "$OUT/soak-policy.csv"

echo "overload: closed loop at 1/16/64/256 callers on a dispatcher with the default limit"
echo "callers,answered,ok,shed,p50_ms,p99_ms,shed_p99_ms,health_checks,health_serving" > "$OUT/overload.csv"
for c in 1 16 64 256; do
    "$STAR" loadtest --target http://127.0.0.1:50061 --rpc dispatch --fleet 100 --requests 20 \
        --concurrency "$c" --duration "${OVERLOAD:-20s}" --scenario-dir "$OUT/scenario" \
        --out "$OUT/overload-$c" > "$OUT/overload-$c.log" 2>&1 &
    load=$!
    checks=0; serving=0
    while kill -0 "$load" 2>/dev/null; do
        checks=$((checks + 1))
        if "$STAR" health --target http://127.0.0.1:50061 --service star.v1.Dispatcher > /dev/null 2>&1; then
            serving=$((serving + 1))
        fi
        sleep 0.5
    done
    wait "$load"
    python3 - "$OUT/overload-$c/report.json" "$c" "$checks" "$serving" >> "$OUT/overload.csv" <<'PY'
import json, sys
load = json.load(open(sys.argv[1]))["loads"][0]
st = load["statuses"]
shed = load["failed_p99_ms"]
print(f'{sys.argv[2]},{load["answered"]},{st.get("OK", 0)},{st.get("ResourceExhausted", 0)},'
      f'{load["p50_ms"]:.2f},{load["p99_ms"]:.2f},{"" if shed is None else f"{shed:.2f}"},{sys.argv[3]},{sys.argv[4]}')
PY
done
cat "$OUT/overload.csv"
