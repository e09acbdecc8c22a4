#!/usr/bin/env bash
# The full simulation in containers, checked end to end on the Docker engine: builds every
# image (scripts/docker-images.sh), runs the same docker-compose.yml a user runs for a short
# window, and asserts what `docker compose up` promises:
#   - each sim run wrote its metrics.json under out/compose/;
#   - the sim's transitions are in the Postgres container;
#   - the trainer published a checkpoint and the policy reloaded it: the sim saw the
#     policy's model version change;
#   - one decision step's trace spans sim → dispatcher and sim → policy → forecast in the
#     trace store;
#   - `docker compose down -v` leaves no container, volume or network of the project;
#   - with the shared data (STAR_DATA_DIR, default ../shared/data), a second scenario picked
#     by the environment alone: lower-manhattan-weekday's test split, its shipped STAR
#     checkpoint, every service on the network and regions the `scenario` service
#     materialized — the run finishes with no failed dispatch and no rebalancing fallback.
# Prints timings, the trace id, the model versions and the image sizes, and writes them to
# out/compose-test/summary.md.
#
#   scripts/compose-test.sh            (STAR_DIST_PROFILE=debug: stage the tests' debug build)
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
export COMPOSE_PROJECT_NAME="${COMPOSE_PROJECT_NAME:-star-compose-test}"
export STAR_FLEET="${STAR_FLEET:-10}"
export STAR_BEGIN_S="${STAR_BEGIN_S:-28800}" STAR_END_S="${STAR_END_S:-30600}"
export STAR_TRAINER_GRADIENT_STEPS="${STAR_TRAINER_GRADIENT_STEPS:-200}"
export STAR_TRACES_PORT="${STAR_TRACES_PORT:-16686}"
TIMEOUT_S="${STAR_COMPOSE_TIMEOUT_S:-1200}"
SUMMARY_DIR="$ROOT/out/compose-test"

log() { printf '\033[1mcompose-test:\033[0m %s\n' "$*" >&2; }
fail() { log "FAILED: $*"; compose ps >&2 || true; compose logs --tail 40 >&2 || true; exit 1; }
# GET a URL to a file (python3: a fresh Debian has no curl).
fetch() { python3 -c 'import sys, urllib.request; open(sys.argv[2], "wb").write(urllib.request.urlopen(sys.argv[1], timeout=10).read())' "$1" "$2"; }
compose() {
    if docker compose version >/dev/null 2>&1; then docker compose "$@"; else docker-compose "$@"; fi
}
cleanup() { compose --profile eval down -v --remove-orphans >/dev/null 2>&1 || true; }
trap cleanup EXIT

t0=$(date +%s)
scripts/docker-images.sh
t_images=$(( $(date +%s) - t0 ))

cleanup
rm -rf out/compose "$SUMMARY_DIR"
# The services run as uid 10001: the bind-mounted output folder must be theirs to write.
mkdir -p out/compose "$SUMMARY_DIR"
chmod 0777 out/compose

t1=$(date +%s)
log "docker compose up (fleet=$STAR_FLEET window=$STAR_BEGIN_S..$STAR_END_S s)"
compose up -d || fail "docker compose up"
sim="$(compose ps -q sim)"
[ -n "$sim" ] || fail "no sim container"
t_started=$(( $(date +%s) - t1 ))
# The sim exits when its run is done; bounded in time like every test here.
code="$(timeout "$TIMEOUT_S" docker wait "$sim" || echo timeout)"
t_sim=$(( $(date +%s) - t1 ))
compose logs --no-color sim > "$SUMMARY_DIR/sim-1.log" 2>&1 || true
[ "$code" = 0 ] || fail "the sim exited with $code after ${t_sim}s (log: $SUMMARY_DIR/sim-1.log)"

# The trainer learns from the finished run and publishes; the policy reloads it.
t2=$(date +%s)
waited=0
until compose logs --no-color policy 2>&1 | grep 'checkpoint reloaded' > /dev/null; do
    [ "$waited" -lt 300 ] || fail "no checkpoint reloaded by the policy in 300 s (trainer: $(compose logs --no-color --tail 3 trainer 2>&1 | tr '\n' ' '))"
    sleep 2
    waited=$((waited + 2))
done
t_reload=$(( $(date +%s) - t2 ))
# The user's next run meets it.
STAR_FIRST_SEED=2 STAR_RUNS=1 compose run --rm -T sim > "$SUMMARY_DIR/sim-2.log" 2>&1 \
    || fail "the second run failed: $(tail -5 "$SUMMARY_DIR/sim-2.log")"
t_sim2=$(( $(date +%s) - t2 - t_reload ))
compose logs --no-color policy > "$SUMMARY_DIR/policy.log" 2>&1 || true
compose logs --no-color trainer > "$SUMMARY_DIR/trainer.log" 2>&1 || true

for seed in 1 2; do
    [ -s "out/compose/sim-$seed/metrics.json" ] || fail "run $seed wrote no out/compose/sim-$seed/metrics.json"
done
transitions="$(compose exec -T postgres psql -U postgres -tAc 'SELECT count(*) FROM transitions')"
runs="$(compose exec -T postgres psql -U postgres -tAc 'SELECT count(*) FROM runs WHERE completed_at IS NOT NULL')"
[ "${transitions:-0}" -gt 0 ] || fail "no transitions in the Postgres container"
[ "${runs:-0}" -eq 2 ] || fail "$runs completed runs in Postgres, expected 2"

# The model version each run met (the bridge logs it when it changes).
version_of() { sed -e 's/\x1b\[[0-9;]*m//g' -n -e 's/.*model_version=\([^ ]*\).*/\1/p' "$1" | tail -n1; }
first_version="$(version_of "$SUMMARY_DIR/sim-1.log")"
second_version="$(version_of "$SUMMARY_DIR/sim-2.log")"
published="$(grep -a 'new runs' "$SUMMARY_DIR/trainer.log" | sed 's/^[^|]*| //' | head -n1)"
[ -n "$first_version" ] && [ -n "$second_version" ] && [ "$first_version" != "$second_version" ] \
    || fail "the runs met model versions '$first_version' and '$second_version': no reload seen"

# One decision step's trace: sim → dispatcher, sim → policy → forecast.
sleep 6 # the services' span batches go out every 5 s
traces_json="$SUMMARY_DIR/traces.json"
fetch "http://127.0.0.1:$STAR_TRACES_PORT/api/traces?service=star-sim&limit=1000" "$traces_json" \
    || fail "the trace store did not answer"
trace_id="$(python3 - "$traces_json" <<'PY'
import json, sys
traces = json.load(open(sys.argv[1]))["traces"]
for trace in traces:
    spans = {s["span_id"]: s for s in trace["spans"]}
    def parent_service(span):
        parent = spans.get(span.get("parent_span_id") or "")
        return parent and parent["service"]
    # Server spans: the rpc span of each service, parented on its caller's span.
    rpc = [s for s in trace["spans"] if s["name"] == "rpc"]
    dispatch = any(s["service"] == "star-dispatcher" and parent_service(s) == "star-sim" for s in rpc)
    policy = any(s["service"] == "star-policy" and parent_service(s) == "star-sim" for s in rpc)
    forecast = any(s["service"] == "star-forecast" and parent_service(s) == "star-policy" for s in rpc)
    if dispatch and policy and forecast:
        print(trace["trace_id"]); break
PY
)"
[ -n "$trace_id" ] || fail "no trace spans sim → dispatcher and sim → policy → forecast (of $(python3 -c 'import json,sys; print(len(json.load(open(sys.argv[1]))["traces"]))' "$traces_json") traces; $traces_json)"
fetch "http://127.0.0.1:$STAR_TRACES_PORT/api/traces/$trace_id" "$SUMMARY_DIR/trace.json"

# The eval sweep as containers sharing the Postgres container (the Kubernetes Indexed Job's
# way): every cell at once, then the tables from the database.
t_eval0=$(date +%s)
cells="${STAR_EVAL_CELLS:-2}"
pids=()
for i in $(seq 0 $((cells - 1))); do
    compose --profile eval run --rm -T -e JOB_COMPLETION_INDEX="$i" eval-cell \
        > "$SUMMARY_DIR/eval-cell-$i.log" 2>&1 &
    pids+=($!)
done
for i in "${!pids[@]}"; do
    wait "${pids[$i]}" || fail "eval cell $i failed: $(tail -5 "$SUMMARY_DIR/eval-cell-$i.log")"
done
compose --profile eval run --rm -T eval-aggregate > "$SUMMARY_DIR/eval-aggregate.log" 2>&1 \
    || fail "the eval aggregate failed: $(tail -5 "$SUMMARY_DIR/eval-aggregate.log")"
[ -s out/compose/eval/table3.md ] || fail "the aggregate wrote no out/compose/eval/table3.md"
eval_rows="$(compose exec -T postgres psql -U postgres -tAc "SELECT count(*) FROM eval_results WHERE evaluation = 'eval'")"
t_eval=$(( $(date +%s) - t_eval0 ))
cp out/compose/eval/table3.md "$SUMMARY_DIR/eval-table3.md"

# A second scenario, picked by the environment as a user picks it.
data_dir="${STAR_DATA_DIR:-$ROOT/../shared/data}"
scenario2="skipped: no $data_dir/lower-manhattan/osm.net.xml.gz"
if [ -f "$data_dir/lower-manhattan/osm.net.xml.gz" ]; then
    cleanup
    t4=$(date +%s)
    log "docker compose up on lower-manhattan-weekday (test split)"
    STAR_DATA_DIR="$data_dir" STAR_SCENARIO_ARGS="--scenario lower-manhattan-weekday --split test" \
        STAR_POLICY_MODEL=star-lower-manhattan-weekday STAR_FORECAST_MODEL=none \
        STAR_FLEET="${STAR_LM_FLEET:-50}" STAR_FIRST_SEED=1000 compose up -d \
        || fail "docker compose up (lower-manhattan-weekday)"
    sim="$(compose ps -q sim)"
    code="$(timeout "$TIMEOUT_S" docker wait "$sim" || echo timeout)"
    t_lm=$(( $(date +%s) - t4 ))
    compose logs --no-color sim > "$SUMMARY_DIR/sim-lm.log" 2>&1 || true
    compose logs --no-color scenario > "$SUMMARY_DIR/scenario-lm.log" 2>&1 || true
    [ "$code" = 0 ] || fail "the lower-manhattan-weekday sim exited with $code (log: $SUMMARY_DIR/sim-lm.log)"
    metrics=out/compose/sim-1000/metrics.json
    [ -s "$metrics" ] || fail "the lower-manhattan-weekday run wrote no $metrics"
    # The policy served the scenario's own shipped checkpoint, and the sim met it.
    lm_version="$(python3 -c 'import json; print(json.load(open("models/star-lower-manhattan-weekday.json"))["version"])')"
    met="$(version_of "$SUMMARY_DIR/sim-lm.log")"
    [ "$met" = "$lm_version" ] || fail "the lower-manhattan-weekday run met model version '$met', not $lm_version"
    scenario2="$(python3 - "$metrics" "$met" <<'PY'
import json, sys
m = json.load(open(sys.argv[1]))
def find(d, key):
    if isinstance(d, dict):
        for k, v in d.items():
            if k == key:
                return v
            found = find(v, key)
            if found is not None:
                return found
    return None
failures, fallbacks = find(m, "dispatch_failures"), find(m, "rebalance_fallbacks")
if failures != 0 or fallbacks != 0:
    sys.exit(f"dispatch_failures={failures} rebalance_fallbacks={fallbacks}: services and sim disagree")
print(f"scenario {find(m, 'scenario')}, model version {sys.argv[2]}, service rate "
      f"{find(m, 'service_rate'):.3f}, CO2/passenger {find(m, 'co2_per_passenger_kg'):.3f} kg, "
      f"0 failed dispatches, 0 rebalancing fallbacks")
PY
)" || fail "lower-manhattan-weekday: $scenario2"
    scenario2="$scenario2; up to the sim's exit ${t_lm} s; $(tail -n1 "$SUMMARY_DIR/scenario-lm.log" | sed 's/^[^|]*| //')"
    log "lower-manhattan-weekday: $scenario2"
fi

images="$(docker images --format '{{.Repository}}:{{.Tag}} {{.Size}}' | grep -E '^(star|star-postgres|star-redis|debian):' | sort)"
t3=$(date +%s)
cleanup
left="$(docker ps -a --filter "label=com.docker.compose.project=$COMPOSE_PROJECT_NAME" -q | wc -l) containers, $(docker volume ls --filter "label=com.docker.compose.project=$COMPOSE_PROJECT_NAME" -q | wc -l) volumes, $(docker network ls --filter "label=com.docker.compose.project=$COMPOSE_PROJECT_NAME" -q | wc -l) networks"
[ "$left" = "0 containers, 0 volumes, 0 networks" ] || fail "docker compose down -v left $left"
t_down=$(( $(date +%s) - t3 ))

{
    echo "# docker compose test ($(date -u +%FT%TZ))"
    echo
    echo "Command: \`scripts/compose-test.sh\` (fleet $STAR_FLEET, window $STAR_BEGIN_S–$STAR_END_S s, trainer gradient steps $STAR_TRAINER_GRADIENT_STEPS, binary: ${STAR_DIST_PROFILE:-release} build)."
    echo
    echo "| step | seconds |"
    echo "|---|---|"
    echo "| build the images (scripts/docker-images.sh) | $t_images |"
    echo "| compose up -d until every service started (health-gated) | $t_started |"
    echo "| until the first run's sim exited | $t_sim |"
    echo "| until the trainer's checkpoint was reloaded by the policy | $t_reload |"
    echo "| second run (\`STAR_FIRST_SEED=2 docker compose run --rm sim\`) | $t_sim2 |"
    echo "| eval sweep: $cells cell containers at once + aggregate | $t_eval |"
    echo "| compose down -v | $t_down |"
    echo
    echo "- metrics.json of runs 1 and 2 written; $transitions transitions and $runs completed runs in the Postgres container."
    echo "- the trainer published: \`$published\`; run 1 met model version \`$first_version\`, run 2 \`$second_version\`."
    echo "- trace $trace_id spans sim → dispatcher and sim → policy → forecast ($(python3 -c 'import json,sys; t=json.load(open(sys.argv[1])); print(len(t["spans"]), "spans:", ", ".join(t["services"]))' "$SUMMARY_DIR/trace.json"))."
    echo "- eval sweep: $eval_rows runs recorded in the Postgres container by $cells cell containers; the aggregate's Table 3 from the database:"
    echo
    sed 's/^/    /' "$SUMMARY_DIR/eval-table3.md"
    echo
    echo "- after \`docker compose down -v\`: $left."
    echo "- second scenario (\`STAR_SCENARIO_ARGS=\"--scenario lower-manhattan-weekday --split test\" STAR_POLICY_MODEL=star-lower-manhattan-weekday STAR_FORECAST_MODEL=none STAR_FLEET=${STAR_LM_FLEET:-50}\`, seed 1000): $scenario2."
    echo
    echo "Images:"
    echo
    printf '%s\n' "$images" | sed 's/^/    /'
} > "$SUMMARY_DIR/summary.md"
cat "$SUMMARY_DIR/summary.md"
log "passed"
