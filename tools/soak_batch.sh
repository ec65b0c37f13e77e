#!/usr/bin/env bash
# Soak benchmark: 1,000 consecutive runs in one `hypark batch`, each on a
# freshly generated lot (tools/soak_batch.pbtxt: 4 families, 20 combinations
# x 50 seeds). While the batch runs, the batch process's resident memory is
# sampled every second; each run's peak RSS comes from the batch itself
# (results.csv column max_rss_kb, getrusage of the child). The report:
#   runs and statuses; crashes (rows "crashed", i.e. killed by a signal, and
#   "timeout"); runs lost (planned runs without a row, and rows twice);
#   batch parent RSS first / last / max; child peak RSS median, and the
#   median of the first 100 runs against the last 100.
# It is a benchmark, not a test: it prints figures and exits 0 unless the
# batch itself could not run.
#
#   tools/soak_batch.sh [--jobs N] [--output DIR] [--hypark PATH] [--spec FILE]
#   (defaults: 2 jobs, a fresh temporary folder that is removed afterwards,
#    build/hypark, tools/soak_batch.pbtxt)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
jobs=2
out=""
hypark="$root/build/hypark"
spec="$root/tools/soak_batch.pbtxt"
while [[ $# -gt 0 ]]; do
  case "$1" in
    --jobs) jobs=$2; shift 2 ;;
    --output) out=$2; shift 2 ;;
    --hypark) hypark=$2; shift 2 ;;
    --spec) spec=$2; shift 2 ;;
    *) echo "soak_batch.sh: unknown argument $1" >&2; exit 1 ;;
  esac
done
[[ -x "$hypark" ]] || { echo "soak_batch.sh: $hypark is not built" >&2; exit 1; }
keep=1
if [[ -z "$out" ]]; then
  out=$(mktemp -d)/soak
  keep=0
fi
mkdir -p "$out"
rss_log="$out/parent_rss.tsv"
: > "$rss_log"

echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), load $(cut -d' ' -f1-3 /proc/loadavg)"
echo "spec: $spec, jobs: $jobs, output: $out"
start=$(date +%s.%N)
"$hypark" batch "$spec" --jobs "$jobs" --output "$out" 2> "$out/batch.err" > /dev/null &
batch=$!
# The batch parent's RSS once a second, until it exits.
while kill -0 "$batch" 2> /dev/null; do
  rss=$(awk '/^VmRSS:/ { print $2 }' "/proc/$batch/status" 2> /dev/null || true)
  [[ -n "$rss" ]] && printf '%s\t%s\n' "$(awk -v s="$start" -v n="$(date +%s.%N)" 'BEGIN { printf "%.1f", n - s }')" "$rss" >> "$rss_log"
  sleep 1
done
status=0
wait "$batch" || status=$?
end=$(date +%s.%N)
echo "batch exit status: $status"
# The planned number of runs: the batch's own progress lines say "batch: N/TOTAL ...".
planned=$(grep -m1 -o '^batch: [0-9]*/[0-9]*' "$out/batch.err" | cut -d/ -f2 || true)

/usr/bin/python3 - "$out/results.csv" "$rss_log" "$start" "$end" "${planned:-0}" <<'EOF'
import csv, statistics, sys
from collections import Counter

csv_path, rss_path, start, end, planned = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4]), int(sys.argv[5])
with open(csv_path, newline="") as f:
    rows = list(csv.DictReader(f))
rows.sort(key=lambda r: int(r["index"]))
ids = Counter(r["run_id"] for r in rows)
statuses = Counter(r["status"] for r in rows)
crashes = [r for r in rows if r["status"] in ("crashed", "timeout")]
twice = sum(n - 1 for n in ids.values() if n > 1)
lost = max(0, planned - len(ids)) if planned else 0
wall = end - start
print(f"runs: {len(rows)} rows of {planned or '?'} planned in {wall:.0f} s ({len(rows) / wall * 60:.0f} runs/min)")
print("statuses: " + ", ".join(f"{s} {n}" for s, n in statuses.most_common()))
print(f"crashes: {len(crashes)} (crashed {statuses['crashed']}, timeout {statuses['timeout']})")
for r in crashes[:10]:
    print(f"  {r['index']} {r['run_id']}: {r['status']} {r['reason']}")
print(f"runs lost: {lost}, rows twice: {twice}")
unexpected = [r for r in rows if r["expected_solvable"] == "true" and r["status"] not in ("parked", "exited")]
print(f"solvable by construction but not parked/exited: {len(unexpected)}")
for r in unexpected[:10]:
    print(f"  {r['index']} {r['scenario']}: {r['status']} {r['reason'][:160]}")

rss = []
with open(rss_path) as f:
    for line in f:
        t, kb = line.split()
        rss.append((float(t), int(kb)))
# The first samples can catch the process before its libraries are mapped:
# "first" is the first sample from 1 s on.
rss = [(t, kb) for t, kb in rss if t >= 1.0] or rss
if rss:
    mb = [kb / 1024 for _, kb in rss]
    print(f"batch parent RSS: first {mb[0]:.1f} MiB, last {mb[-1]:.1f} MiB, max {max(mb):.1f} MiB "
          f"({len(rss)} samples about 1 s apart; the last ones include writing the report)")
    n = max(1, len(mb) // 10)
    a, b = statistics.median(mb[:n]), statistics.median(mb[-n:])
    print(f"  median of the first 10% of samples {a:.1f} MiB, of the last 10% {b:.1f} MiB: growth {b - a:+.1f} MiB"
          + (f" ({(b - a) * 1024 / len(rows):.2f} KiB per run)" if rows else ""))
child = [int(r["max_rss_kb"]) / 1024 for r in rows if r.get("max_rss_kb") not in (None, "", "0")]
if child:
    first, last = child[:100], child[-100:]
    print(f"child peak RSS: median {statistics.median(child):.1f} MiB, max {max(child):.1f} MiB; "
          f"first 100 runs median {statistics.median(first):.1f} MiB, last 100 runs median {statistics.median(last):.1f} MiB")
EOF
if [[ $keep -eq 0 ]]; then rm -rf "$(dirname "$out")"; else echo "kept: $out"; fi
exit "$status"
