# Sourced by every experiment's run.sh (experiments/QUESTION/run.sh): the repository root as
# working directory, the bootstrap's environment (.star-env) and the shared data.
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
cd "$ROOT"
# shellcheck source=/dev/null
source .star-env
export STAR_DATA_DIR="${STAR_DATA_DIR:-$ROOT/../shared/data}"
STAR="${STAR:-target/release/star}"
