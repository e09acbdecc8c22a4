#!/usr/bin/env bash
# A `star eval` sweep on Slurm: the sweep's runs split into CELLS array tasks (`star eval …
# --cell $SLURM_ARRAY_TASK_ID --of CELLS`), then `star eval … --aggregate` once every task has
# succeeded; waits for the aggregation and exits with its status.
#
#   [STAR=target/release/star CPUS_PER_CELL=1] scripts/slurm-sweep.sh CELLS EVAL_ARGS…
#
# EVAL_ARGS are `star eval`'s, the same for every cell and the aggregation; they must name
# --out, on a filesystem every node sees (the cells' metrics.json files are what the
# aggregation reads), or add --database-url to record results in a shared database. Slurm
# logs go to OUT/slurm/. Runs wherever sbatch reaches a cluster: on a login node, or on one
# machine with scripts/slurm-cluster.sh. A failed cell cancels the aggregation.
set -euo pipefail
CELLS="${1:?usage: slurm-sweep.sh CELLS EVAL_ARGS…}"
shift
[[ "$CELLS" =~ ^[1-9][0-9]*$ ]] || { echo "slurm-sweep.sh: CELLS must be a positive number, got '$CELLS'" >&2; exit 64; }
STAR="$(realpath "${STAR:-target/release/star}")"
[ -x "$STAR" ] || { echo "slurm-sweep.sh: no star binary at $STAR (set STAR)" >&2; exit 1; }
out=""
prev=""
for arg in "$@"; do
    [ "$prev" = --out ] && out="$arg"
    case "$arg" in --out=*) out="${arg#--out=}" ;; esac
    prev="$arg"
done
[ -n "$out" ] || { echo "slurm-sweep.sh: EVAL_ARGS must name --out" >&2; exit 64; }
logs="$(mkdir -p "$out/slurm" && cd "$out/slurm" && pwd)"
quoted="$(printf ' %q' "$@")"
# Each job records its exit status: sbatch --wait says nothing useful about a job that Slurm
# cancelled because a cell it depended on failed.
rm -f "$logs"/*.status
cat > "$logs/cell.sh" <<EOF
#!/usr/bin/env bash
$(printf '%q' "$STAR") eval$quoted --cell "\$SLURM_ARRAY_TASK_ID" --of $CELLS
status=\$?
echo "\$status" > "$logs/cell-\$SLURM_ARRAY_TASK_ID.status"
exit "\$status"
EOF
cat > "$logs/aggregate.sh" <<EOF
#!/usr/bin/env bash
$(printf '%q' "$STAR") eval$quoted --aggregate
status=\$?
echo "\$status" > "$logs/aggregate.status"
exit "\$status"
EOF
chmod +x "$logs/cell.sh" "$logs/aggregate.sh"
# sbatch passes this environment on (SUMO_HOME, LD_LIBRARY_PATH, STAR_DATA_DIR, …).
cells="$(sbatch --parsable --job-name=star-eval --array="0-$((CELLS - 1))" \
    --cpus-per-task="${CPUS_PER_CELL:-1}" --chdir="$PWD" --output="$logs/cell-%a.log" "$logs/cell.sh")"
cells="${cells%%;*}"
echo "slurm-sweep.sh: cells: job $cells (array 0-$((CELLS - 1))), logs in $logs"
sbatch --wait --job-name=star-eval-aggregate --dependency="afterok:$cells" --kill-on-invalid-dep=yes \
    --chdir="$PWD" --output="$logs/aggregate.log" "$logs/aggregate.sh" > /dev/null || true
if [ "$(cat "$logs/aggregate.status" 2>/dev/null)" != 0 ]; then
    failed=()
    for cell in $(seq 0 $((CELLS - 1))); do
        [ "$(cat "$logs/cell-$cell.status" 2>/dev/null)" = 0 ] || failed+=("$cell")
    done
    if [ ${#failed[@]} -gt 0 ]; then
        echo "slurm-sweep.sh: the aggregation did not succeed: cell(s) ${failed[*]} failed (logs: $logs/cell-N.log)" >&2
        tail -n 3 "$logs/cell-${failed[0]}.log" >&2 || true
    else
        echo "slurm-sweep.sh: the aggregation did not succeed (log: $logs/aggregate.log)" >&2
        tail -n 3 "$logs/aggregate.log" >&2 || true
    fi
    exit 1
fi
cat "$logs/aggregate.log"
