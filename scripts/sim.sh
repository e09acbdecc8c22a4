#!/usr/bin/env bash
# The run command of the README: installs what is missing (SUMO, libtorch, cmake/libclang for
# HiGHS), builds `star` and runs `star sim` on the built-in default scenario; extra arguments
# go to `star sim` as they are. With no arguments it runs the STAR policy (its shipped
# checkpoint and STGCN) and `none` on the same seed, and prints their metrics side by side.
#
#   STAR_FEATURES=    (set, empty) the light build: no libtorch, heuristic policies only
#                     (none, ha, random, gr), and `ha` is the default policy
#   STAR_PROFILE=dev  a debug build (what the tests build) instead of the release one
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
FEATURES_WANTED="${STAR_FEATURES-torch}"
FEATURES=()
if [ -n "$FEATURES_WANTED" ]; then
    FEATURES=(--features "$FEATURES_WANTED")
    scripts/bootstrap.sh sumo libtorch build-deps
else
    scripts/bootstrap.sh sumo build-deps
fi
PROFILE="${STAR_PROFILE:-release}"
case "$PROFILE" in
    release) PROFILE_FLAG=(--release) ;;
    dev) PROFILE_FLAG=() ;;
    *) echo "sim.sh: STAR_PROFILE must be release or dev, not '$PROFILE'" >&2; exit 64 ;;
esac
ARGS=("$@")
if [ ${#ARGS[@]} -eq 0 ]; then
    if [ -n "$FEATURES_WANTED" ]; then ARGS=(--policy star --compare none); else ARGS=(--compare none); fi
fi
# shellcheck source=/dev/null
source .star-env
# -p star-cli: from the workspace root every member is built with its features unified, and
# the trainer's own libtorch dependency would pull libtorch into a build without the feature.
cargo run "${PROFILE_FLAG[@]}" --locked -p star-cli "${FEATURES[@]}" --bin star -- sim "${ARGS[@]}"
