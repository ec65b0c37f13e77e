#!/usr/bin/env bash
# Batch throughput: runs tools/bench_batch.pbtxt (100 runs) at 1 and at 2
# parallel jobs into fresh folders and prints runs per minute for each.
#   tools/bench_batch.sh [JOBS...]   (default: 1 2)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
jobs=("$@")
[[ ${#jobs[@]} -gt 0 ]] || jobs=(1 2)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
for j in "${jobs[@]}"; do
  start=$(date +%s.%N)
  "$root/build/hypark" batch "$root/tools/bench_batch.pbtxt" --jobs "$j" --output "$work/jobs$j" 2> /dev/null > /dev/null
  end=$(date +%s.%N)
  runs=$(($(wc -l < "$work/jobs$j/results.csv") - 1))
  ok=$(grep -c ',parked,\|,exited,' "$work/jobs$j/results.csv" || true)
  awk -v j="$j" -v r="$runs" -v ok="$ok" -v s="$start" -v e="$end" \
    'BEGIN { t = e - s; printf "jobs %d: %d runs (%d parked) in %.1f s = %.1f runs/min\n", j, r, ok, t, r / t * 60 }'
done
