#!/usr/bin/env bash
# The test command of the README: installs what is missing, then runs the whole suite.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
scripts/bootstrap.sh
# shellcheck source=/dev/null
source .star-env
# Tests that load the real data (../shared/data or $STAR_DATA_DIR) fail rather than skip when
# it is absent and STAR_REQUIRE_DATA is set; CI sets it, a user's machine need not.
export STAR_DATA_DIR="${STAR_DATA_DIR:-$ROOT/../shared/data}"
export DATABASE_URL="${DATABASE_URL:-postgres://$(id -un)@127.0.0.1:5432/postgres}"
export REDIS_URL="${REDIS_URL:-redis://127.0.0.1:6379}"
scripts/validate-k8s.sh
cargo test --workspace --locked --all-features "$@"
# The containers end to end (docker-compose.yml on images built here), on the test build's
# binary; opt-in: with the image builds it does not fit CI's budget.
if [ "${STAR_TEST_COMPOSE:-0}" = 1 ]; then
    STAR_DIST_PROFILE=debug scripts/compose-test.sh
fi
