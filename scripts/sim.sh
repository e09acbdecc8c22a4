#!/usr/bin/env bash
# The run command of the README: installs SUMO (and cmake/libclang for HiGHS) if missing, builds, runs `star sim` on the
# built-in default scenario (extra arguments go to `star sim`).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
scripts/bootstrap.sh sumo build-deps
# shellcheck source=/dev/null
source .star-env
cargo run --release --locked --bin star -- sim "$@"
