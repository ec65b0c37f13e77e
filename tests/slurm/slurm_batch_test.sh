#!/usr/bin/env bash
# tools/slurm_batch.sh on a real one-node Slurm (one_node_slurm.sh): what it
# refuses before submitting (a missing or broken binary, a bad spec, a folder
# another submission is using), that each shard gets $SLURM_CPUS_PER_TASK as
# --jobs and the merge the exact shard list, that a cancelled shard makes the
# merge fail naming its runs, and that rerunning the same command resumes to
# the complete result.
#
#   tests/slurm/slurm_batch_test.sh HYPARK_BINARY
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
export HYPARK=$1
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
script="$root/tools/slurm_batch.sh"
source "$here/one_node_slurm.sh"

work=$(mktemp -d /tmp/hypark_slurm_test.XXXXXX)
failures=0
cleanup() {
  scancel --quiet --user=root 2> /dev/null || true
  one_node_slurm_stop
  if [[ $failures -eq 0 ]]; then rm -rf "$work"; else echo "kept $work for a look" >&2; fi
}
trap cleanup EXIT

fail() {
  echo "FAIL: $*" >&2
  failures=$((failures + 1))
}
# expect_refused STATUS STDERR_FILE PATTERN...: a non-zero exit, one line on stderr holding each pattern.
expect_refused() {
  local status=$1 err=$2
  shift 2
  [[ $status -ne 0 ]] || fail "exit 0, expected a refusal: $(cat "$err")"
  [[ $(wc -l < "$err") -eq 1 ]] || fail "not one line: $(cat "$err")"
  local p
  for p in "$@"; do grep -qF -- "$p" "$err" || fail "the message lacks '$p': $(cat "$err")"; done
}
# Waits until none of the jobs is queued or running.
wait_jobs() {
  local i
  for ((i = 0; i < 600; ++i)); do
    [[ -z "$(squeue --noheader --jobs="$1" --format=%i 2> /dev/null)" ]] && return 0
    sleep 0.5
  done
  fail "jobs $1 did not end within 300 s"
}
# The job ids of a submission, from its output "submitted ID: shards job A ..., merge job M -> ...".
jobs_of() { sed -n 's/^submitted .*: shards job \([0-9]*\) .*merge job \([0-9]*\) .*/\1,\2/p' "$1"; }
rows() { if [[ -f "$1" ]]; then tail -n +2 "$1" | grep -c .; else echo 0; fi; }

one_node_slurm_start "$work/slurm" || { fail "the one-node Slurm did not start"; exit 1; }

spec="$work/spec.pbtxt"
cat > "$spec" << EOF
scenarios: "$root/sumo_scenarios/angled_lot"
seeds: 1 seeds: 2 seeds: 3 seeds: 4
configs { name: "cprm" planner { k: 1 } }
time_limit_s: 120
EOF
out="$work/out"

# ---- refused before anything is submitted ---------------------------------
HYPARK="$work/no_such_hypark" "$script" "$spec" "$out" 2 > /dev/null 2> "$work/err"
expect_refused $? "$work/err" "$work/no_such_hypark does not exist"
touch "$work/not_executable"
HYPARK="$work/not_executable" "$script" "$spec" "$out" 2 > /dev/null 2> "$work/err"
expect_refused $? "$work/err" "$work/not_executable is not an executable file"
printf '#!/bin/sh\necho "cannot run here" >&2\nexit 126\n' > "$work/broken_hypark"
chmod +x "$work/broken_hypark"
HYPARK="$work/broken_hypark" "$script" "$spec" "$out" 2 > /dev/null 2> "$work/err"
expect_refused $? "$work/err" "--version failed" "cannot run here"
echo 'scenarios: "/nonexistent/lot" seeds: 1' > "$work/bad_spec.pbtxt"
"$script" "$work/bad_spec.pbtxt" "$out" 2 > /dev/null 2> "$work/err"
expect_refused $? "$work/err" "the spec is refused" "bad_spec.pbtxt"
[[ -z "$(squeue --noheader 2> /dev/null)" ]] || fail "a refused submission left jobs: $(squeue --noheader)"

# ---- a submission, a second one refused, one shard cancelled --------------
"$script" "$spec" "$out" 2 --cpus-per-task=2 > "$work/first.out" 2> "$work/first.err" ||
  fail "the first submission failed: $(cat "$work/first.err")"
first=$(jobs_of "$work/first.out")
[[ -n "$first" ]] || fail "no job ids in: $(cat "$work/first.out")"
grep -qF "follow: squeue --jobs=$first" "$work/first.out" || fail "no squeue line: $(cat "$work/first.out")"
"$script" "$spec" "$out" 2 --cpus-per-task=2 > /dev/null 2> "$work/err"
expect_refused $? "$work/err" "$out is in use by submission" "jobs $first still queued or running"
# The node has $(nproc) CPUs and each shard asks for 2: shard 1 waits behind shard 0, and is cancelled.
scancel "${first%%,*}_1"
wait_jobs "$first"
merge_log=$(ls "$out"/slurm_merge_"${first##*,}".out)
grep -qF -- "--jobs 2 " "$out/slurm_${first%%,*}_0.out" || fail "shard 0 did not get --jobs 2: $(cat "$out/slurm_${first%%,*}_0.out")"
grep -qF "merge --spec $spec $out/shard_0 $out/shard_1 --output $out/merged" "$merge_log" ||
  fail "the merge was not given the exact shard list: $(cat "$merge_log")"
grep -qF "hypark merge: 2 of 4 runs are missing: shard 1/2 (no folder of it): runs 1, 3; folders that do not exist: $out/shard_1" \
  "$merge_log" || fail "the merge did not name the missing shard: $(cat "$merge_log")"
[[ ! -f "$out/merged/results.csv" ]] || fail "an incomplete merge wrote $out/merged/results.csv"
[[ $(rows "$out/shard_0/results.csv") -eq 2 ]] || fail "shard 0 has not its 2 rows"

# ---- the same command again resumes ---------------------------------------
"$script" "$spec" "$out" 2 --cpus-per-task=2 > "$work/again.out" 2> "$work/again.err" ||
  fail "the second submission (after the first ended) was refused: $(cat "$work/again.err")"
again=$(jobs_of "$work/again.out")
wait_jobs "$again"
grep -q "batch: 2/2" "$out/slurm_${again%%,*}_0.out" && fail "shard 0 ran its finished runs again"
[[ $(rows "$out/merged/results.csv") -eq 4 ]] || fail "the merged result has not 4 rows: $(cat "$out"/slurm_merge_"${again##*,}".out)"
grep -qF "merge: 4 runs in $out/merged/results.csv" "$out/slurm_merge_${again##*,}.out" ||
  fail "the merge did not say 4 runs: $(cat "$out"/slurm_merge_"${again##*,}".out)"
grep -q "partial" "$out/merged/summary.md" && fail "the complete merge's summary says partial"

if [[ $failures -eq 0 ]]; then echo "slurm_batch_test: all passed"; else echo "slurm_batch_test: $failures failure(s)" >&2; fi
exit $((failures > 0))
