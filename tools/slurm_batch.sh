#!/usr/bin/env bash
# Runs a hypark batch on a Slurm cluster: a job array of N shards (each
# `hypark batch SPEC --shard I/N --jobs $SLURM_CPUS_PER_TASK`), then one job
# that merges exactly those N shard folders once the array is done.
#
#   tools/slurm_batch.sh SPEC.pbtxt OUTPUT_DIR N [sbatch options, e.g. --time=02:00:00 --cpus-per-task=2]
#
# Shard I writes OUTPUT_DIR/shard_I; the merged result is OUTPUT_DIR/merged
# (results.csv, results.pb, summary.md, plots, logs). The compute nodes must
# see the same files as this machine (a shared file system): the hypark
# binary (build/hypark, or $HYPARK), the spec, its scenarios and OUTPUT_DIR.
# Running the same command again, once the jobs have ended, resumes: each
# shard skips its finished runs and the merge runs again. While a
# submission's jobs are queued or running, OUTPUT_DIR/submission names them
# and a second submission into the same folder is refused.
set -euo pipefail
me=$(basename "$0")
if [[ $# -lt 3 ]]; then
  echo "usage: $me SPEC.pbtxt OUTPUT_DIR N [sbatch options...]" >&2
  exit 1
fi
spec=$(realpath -m "$1")
out=$(realpath -m "$2")
n=$3
shift 3
if ! [[ "$n" =~ ^[1-9][0-9]*$ ]]; then
  echo "$me: N must be a whole number >= 1, got '$n'" >&2
  exit 1
fi
for tool in sbatch squeue; do
  command -v "$tool" > /dev/null || { echo "$me: $tool not found (this script is for Slurm clusters)" >&2; exit 1; }
done
root=$(cd "$(dirname "$0")/.." && pwd)
hypark=$(realpath -m "${HYPARK:-$root/build/hypark}")

# Everything a job would find broken only after the queue wait is checked here.
[[ -e "$hypark" ]] || { echo "$me: $hypark does not exist (build it: cmake --build build, or set HYPARK)" >&2; exit 1; }
[[ -f "$hypark" && -x "$hypark" ]] || { echo "$me: $hypark is not an executable file" >&2; exit 1; }
version=$("$hypark" --version 2>&1) || { echo "$me: $hypark --version failed: ${version//$'\n'/ }" >&2; exit 1; }
check=$(SUMO_HOME=${SUMO_HOME:-/usr/share/sumo} "$hypark" batch "$spec" --check 2>&1) ||
  { echo "$me: the spec is refused: ${check//$'\n'/ }" >&2; exit 1; }

mkdir -p "$out"
# The lock: one submission at a time per folder. flock keeps two scripts
# started at once apart; the submission file keeps a later one out while the
# jobs it names are still queued or running.
exec 9>> "$out/submission.lock"
flock -n 9 || { echo "$me: $out is being submitted into by another $me right now" >&2; exit 1; }
submission="$out/submission"
if [[ -s "$submission" ]]; then
  read -r before_id before_jobs < <(sed -n 's/^submission \([^ ]*\) jobs \(.*\)$/\1 \2/p' "$submission") || true
  if [[ -n "${before_jobs:-}" ]] && [[ -n "$(squeue --noheader --jobs="$before_jobs" --format=%i 2> /dev/null)" ]]; then
    echo "$me: $out is in use by submission $before_id (jobs $before_jobs still queued or running): wait for them or scancel $before_jobs" >&2
    exit 1
  fi
fi
id="$(date -u +%Y%m%dT%H%M%SZ)-$$"

shards=()
for ((i = 0; i < n; ++i)); do shards+=("'$out/shard_$i'"); done
# \$SLURM_ARRAY_TASK_ID and \$SLURM_CPUS_PER_TASK are expanded by the job's shell, not here.
array=$(sbatch --parsable --job-name=hypark-batch --array="0-$((n - 1))" --output="$out/slurm_%A_%a.out" "$@" \
  --wrap "[ -x '$hypark' ] || { echo '$hypark is not on this node: $me needs a shared file system' >&2; exit 127; }
set -x
SUMO_HOME=\${SUMO_HOME:-/usr/share/sumo} '$hypark' batch '$spec' --shard \$SLURM_ARRAY_TASK_ID/$n --jobs \${SLURM_CPUS_PER_TASK:-1} --output '$out/shard_'\$SLURM_ARRAY_TASK_ID")
array=${array%%;*}
merge=$(sbatch --parsable --job-name=hypark-merge --dependency="afterany:$array" --output="$out/slurm_merge_%j.out" "$@" \
  --wrap "set -x
'$hypark' merge --spec '$spec' ${shards[*]} --output '$out/merged'")
merge=${merge%%;*}
echo "submission $id jobs $array,$merge" > "$submission"
echo "submitted $id: shards job $array (0..$((n - 1))), merge job $merge -> $out/merged"
echo "follow: squeue --jobs=$array,$merge; afterwards: sacct --jobs=$array,$merge --format=JobID,State,ExitCode,Elapsed"
