#!/usr/bin/env bash
# The test command of the README: installs what is missing, then runs the whole suite.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
# Each step says how long the one before it took, so a slow CI run names its slow step.
STEP_NAME="" STEP_START=$SECONDS
step() {
    if [ -n "$STEP_NAME" ]; then echo "test.sh: [$((SECONDS - STEP_START)) s] $STEP_NAME (at $SECONDS s)"; fi
    STEP_NAME="$1" STEP_START=$SECONDS
    echo "test.sh: $1"
}
trap 'step done' EXIT
step "bootstrap"
scripts/bootstrap.sh
# shellcheck source=/dev/null
source .star-env
# Tests that load the real data (../shared/data or $STAR_DATA_DIR) fail rather than skip when
# it is absent and STAR_REQUIRE_DATA is set; CI sets it, a user's machine need not.
export STAR_DATA_DIR="${STAR_DATA_DIR:-$ROOT/../shared/data}"
export DATABASE_URL="${DATABASE_URL:-postgres://$(id -un)@127.0.0.1:5432/postgres}"
export REDIS_URL="${REDIS_URL:-redis://127.0.0.1:6379}"
step "Kubernetes manifests"
scripts/validate-k8s.sh
# Every link and repository path the Markdown pages name resolves (pages move; commands in
# them must keep pointing at something).
step "doc links"
python3 scripts/check-doc-links.py
step "cargo test"
cargo test --workspace --locked --all-features "$@"
# The benches the README and ARCHITECTURE.md name are built (not run: they measure, they do
# not assert), so none of them rots. Built with the tests' profile and features, they reuse
# every crate the tests just built (seconds); `cargo build --benches` would compile the whole
# workspace a second time with optimisation (the bench profile: minutes, for no more checking).
step "benches build"
cargo test --workspace --locked --all-features --benches --no-run
# The containers end to end (docker-compose.yml on images built here), on the test build's
# binary (before the light build below replaces target/debug/star); opt-in: with the image
# builds it does not fit CI's budget.
if [ "${STAR_TEST_COMPOSE:-0}" = 1 ]; then
    step "compose"
    STAR_DIST_PROFILE=debug scripts/compose-test.sh
fi
# Every feature set a user builds, and the README's run command as a newcomer runs it. The
# tests build everything with libtorch; the light build (STAR_FEATURES= scripts/sim.sh) is
# another one, and once it broke with nobody noticing.
step "the light build of star (no libtorch)"
cargo build --locked -p star-cli --bin star
check_run() { # OUT POLICY: the run's metrics.json holds the paper's metrics for POLICY
    "$STAR_PYTHON" - "$1" "$2" <<'PY'
import json, sys
out, policy = sys.argv[1], sys.argv[2]
run = json.load(open(f"{out}/metrics.json"))
assert run["policy"] == policy, f"{out}: policy {run['policy']}, not {policy}"
m = run["metrics"]
assert m["requests_received"] > 0 and m["requests_served"] > 0, f"{out}: nothing served"
# The travel delay is over delivered passengers: none yet in a short run is no number.
for key in ("co2_per_passenger_kg", "service_rate", "average_travel_distance_km",
            "average_waiting_time_s") + (("average_travel_delay_s",) if m["passengers_delivered"] else ()):
    assert isinstance(m[key], (int, float)), f"{out}: {key} is {m[key]!r}"
print(f"test.sh: {out}: {policy} served {m['requests_served']} of {m['requests_received']}")
PY
}
# The run command with no arguments (STAR beside none), on the test build's profile.
step "scripts/sim.sh, as a newcomer runs it"
rm -rf out/sim
STAR_PROFILE=dev scripts/sim.sh
check_run out/sim star
check_run out/sim/none none
step "scripts/sim.sh on the light build, half a simulated hour"
STAR_FEATURES= STAR_PROFILE=dev scripts/sim.sh --end 30600 --compare none --out out/ci-sim-light
check_run out/ci-sim-light ha
check_run out/ci-sim-light/none none
