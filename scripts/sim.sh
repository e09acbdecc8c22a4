#!/usr/bin/env bash
# The run command of the README: installs SUMO (and cmake/libclang for HiGHS) if missing, builds, runs `star sim` on the
# built-in default scenario (extra arguments go to `star sim`). STAR_FEATURES=torch also
# fetches libtorch and builds the learned policies (--policy star|qmix|dqn|td3|deeppool).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
FEATURES=()
if [ -n "${STAR_FEATURES:-}" ]; then
    FEATURES=(--features "$STAR_FEATURES")
    scripts/bootstrap.sh sumo libtorch build-deps
else
    scripts/bootstrap.sh sumo build-deps
fi
# shellcheck source=/dev/null
source .star-env
# -p star-cli: from the workspace root every member is built with its features unified, and
# the trainer's own libtorch dependency would pull libtorch into a build without the feature.
cargo run --release --locked -p star-cli "${FEATURES[@]}" --bin star -- sim "$@"
