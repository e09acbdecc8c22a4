# Sourced by every experiment's run.sh (experiments/QUESTION/run.sh): the repository root as
# working directory, the bootstrap's environment (.star-env) and the shared data.
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
cd "$ROOT"
# shellcheck source=/dev/null
source .star-env
export STAR_DATA_DIR="${STAR_DATA_DIR:-$ROOT/../shared/data}"
STAR="${STAR:-target/release/star}"

# Copies the checkpoint SRC_STEM (.safetensors and .json) to DST_STEM as it was trained, without
# the move guard a shipped checkpoint is served with (`move_guard` in its JSON): an
# experiment's STAR makes the moves it learned unless its entry names a guard (`+guard=RULE`),
# as every experiment registered before the shipped checkpoint carried one assumed.
copy_unguarded() { # SRC_STEM DST_STEM
    cp "$1.safetensors" "$2.safetensors"
    python3 - "$1.json" "$2.json" <<'PY'
import json, sys
meta = json.load(open(sys.argv[1]))
meta.pop("move_guard", None)
with open(sys.argv[2], "w") as out:
    json.dump(meta, out, indent=2)
    out.write("\n")
PY
}
