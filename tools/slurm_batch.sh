#!/usr/bin/env bash
# Runs a hypark batch on a Slurm cluster: a job array of N shards (each
# `hypark batch SPEC --shard I/N`), then one job that merges them once the
# array is done. Every shard resumes if it is started again.
#
#   tools/slurm_batch.sh SPEC.pbtxt OUTPUT_DIR N [sbatch options, e.g. --time=02:00:00 --cpus-per-task=2]
#
# Shard I writes OUTPUT_DIR/shard_I; the merged result is OUTPUT_DIR/merged
# (results.csv, results.pb, summary.md, plots, logs).
set -euo pipefail
if [[ $# -lt 3 ]]; then
  echo "usage: $0 SPEC.pbtxt OUTPUT_DIR N [sbatch options...]" >&2
  exit 1
fi
spec=$(realpath "$1")
out=$(realpath -m "$2")
n=$3
shift 3
if ! [[ "$n" =~ ^[1-9][0-9]*$ ]]; then
  echo "$0: N must be a whole number >= 1, got '$n'" >&2
  exit 1
fi
command -v sbatch > /dev/null || { echo "$0: sbatch not found (this script is for Slurm clusters)" >&2; exit 1; }
root=$(cd "$(dirname "$0")/.." && pwd)
hypark="$root/build/hypark"
[[ -x "$hypark" ]] || { echo "$0: $hypark not built (run tools/test.sh or cmake --build build)" >&2; exit 1; }
mkdir -p "$out"
# \$SLURM_ARRAY_TASK_ID is expanded by the job's shell, not here.
array=$(sbatch --parsable --job-name=hypark-batch --array="0-$((n - 1))" --output="$out/slurm_%A_%a.out" "$@" \
  --wrap "SUMO_HOME=\${SUMO_HOME:-/usr/share/sumo} '$hypark' batch '$spec' --shard \$SLURM_ARRAY_TASK_ID/$n --output '$out/shard_'\$SLURM_ARRAY_TASK_ID")
merge=$(sbatch --parsable --job-name=hypark-merge --dependency="afterany:$array" --output="$out/slurm_merge_%j.out" "$@" \
  --wrap "'$hypark' merge '$out'/shard_* --output '$out/merged'")
echo "submitted: shards job $array (0..$((n - 1))), merge job $merge -> $out/merged"
