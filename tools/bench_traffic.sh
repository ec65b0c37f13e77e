#!/usr/bin/env bash
# Parking in living traffic (issue 15): runs tools/bench_traffic.pbtxt
# (roadside parallel parking with 0-1200 veh/h in the adjacent lane, same and
# opposite direction; a perpendicular lot with 0-600 veh/h on its aisle;
# 5 seeds each, the default planner) and prints a table per family, traffic
# direction and rate from results.csv: runs, parked, collisions (hypark's
# checker and SUMO's), median yield and lane-blocked time, and what parking
# costs the traffic (median delay caused and vehicles delayed, the longest
# queue, the longest time in a live lane, the deepest reach into one).
# Columns are read by their header name; one that results.csv does not have
# (yet) prints "—". It is a benchmark, not a test: it prints figures and
# exits 0 unless the batch itself could not run.
#
#   tools/bench_traffic.sh [--jobs N] [--output DIR] [--hypark PATH] [--spec FILE]
#   tools/bench_traffic.sh --report DIR   (only the table, of a finished batch in DIR)
#   (defaults: 2 jobs, a fresh temporary folder that is removed afterwards,
#    build/hypark, tools/bench_traffic.pbtxt)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
jobs=2
out=""
report=""
hypark="$root/build/hypark"
spec="$root/tools/bench_traffic.pbtxt"
while [[ $# -gt 0 ]]; do
  case "$1" in
    --jobs) jobs=$2; shift 2 ;;
    --output) out=$2; shift 2 ;;
    --hypark) hypark=$2; shift 2 ;;
    --spec) spec=$2; shift 2 ;;
    --report) report=$2; shift 2 ;;
    *) echo "bench_traffic.sh: unknown argument $1" >&2; exit 1 ;;
  esac
done

table() {
  /usr/bin/python3 - "$1" <<'EOF'
import csv, statistics, sys
from collections import Counter, OrderedDict

with open(sys.argv[1], newline="") as f:
    reader = csv.DictReader(f)
    header = reader.fieldnames or []
    rows = sorted(reader, key=lambda r: int(r["index"]))

def values(group, column):
    """The numbers of a column in a group of rows; None when the CSV has no such column."""
    if column not in header:
        return None
    return [float(r[column]) for r in group if r[column] not in ("", None)]

def median(group, column, digits=1):
    v = values(group, column)
    return "—" if v is None else f"{statistics.median(v):.{digits}f}" if v else "—"

def largest(group, column, digits=1):
    v = values(group, column)
    return "—" if v is None else f"{max(v):.{digits}f}" if v else "—"

def total(group, column):
    v = values(group, column)
    return "—" if v is None else str(int(sum(v)))

# Groups by family, direction (aisle layouts have one: the traffic comes up
# the aisle behind the ego) and rate, printed in that order.
groups = OrderedDict()
for r in rows:
    direction = r.get("traffic_direction", "") if r.get("layout") == "parallel" else "aisle"
    rate = float(r["traffic_per_hour"] or 0)
    groups.setdefault((r["family"], direction or "—", rate), []).append(r)

columns = ["family", "direction", "veh/h", "runs", "parked", "other statuses", "collisions hypark",
           "collisions SUMO", "yield s p50", "lane blocked s p50", "delay s p50", "vehicles delayed p50",
           "max queue", "longest live lane s", "live lane intrusion m"]
print("| " + " | ".join(columns) + " |")
print("|" + "|".join([":--", ":--"] + ["--:"] * (len(columns) - 2)) + "|")
for (family, direction, rate), g in sorted(groups.items(), key=lambda kv: (kv[0][0], kv[0][1], kv[0][2])):
    ok = sum(r["status"] in ("parked", "exited") for r in g)
    other = Counter(r["status"] for r in g if r["status"] not in ("parked", "exited"))
    cells = [family, direction, f"{rate:g}", str(len(g)), f"{ok}/{len(g)} ({100.0 * ok / len(g):.0f} %)",
             ", ".join(f"{s} {n}" for s, n in sorted(other.items())) or "—",
             total(g, "collisions_hypark"), total(g, "collisions_sumo"),
             median(g, "yield_s"), median(g, "lane_blocked_s"),
             median(g, "traffic_delay_s"), median(g, "vehicles_delayed"),
             largest(g, "max_queue", 0), largest(g, "longest_live_lane_s"), largest(g, "live_lane_intrusion_m", 2)]
    print("| " + " | ".join(cells) + " |")
EOF
}

if [[ -n "$report" ]]; then
  [[ -f "$report/results.csv" ]] || { echo "bench_traffic.sh: $report/results.csv does not exist" >&2; exit 1; }
  table "$report/results.csv"
  exit 0
fi

[[ -x "$hypark" ]] || { echo "bench_traffic.sh: $hypark is not built" >&2; exit 1; }
keep=1
if [[ -z "$out" ]]; then
  out=$(mktemp -d)/traffic
  keep=0
fi
mkdir -p "$out"
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), load $(cut -d' ' -f1-3 /proc/loadavg)"
echo "spec: $spec, jobs: $jobs, output: $out"
start=$(date +%s.%N)
status=0
"$hypark" batch "$spec" --jobs "$jobs" --output "$out" 2> "$out/batch.err" > /dev/null || status=$?
end=$(date +%s.%N)
if [[ ! -f "$out/results.csv" ]]; then
  echo "bench_traffic.sh: the batch wrote no results (exit $status):" >&2
  tail -n 5 "$out/batch.err" >&2
  exit 1
fi
runs=$(($(wc -l < "$out/results.csv") - 1))
awk -v r="$runs" -v s="$start" -v e="$end" -v st="$status" \
  'BEGIN { printf "batch exit status %d: %d runs in %.0f s\n\n", st, r, e - s }'
table "$out/results.csv"
if [[ $keep -eq 0 ]]; then rm -rf "$(dirname "$out")"; else echo; echo "kept: $out"; fi
