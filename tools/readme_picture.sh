#!/usr/bin/env bash
# Regenerates the README's pictures: the reverse-in example (k = 6, seed 1) and a run.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/build/hypark" plan --example reverse-in --k 6 --seed 1 --svg "$root/tools/pictures/reverse-in.svg"
# The run picture: the default SUMO scenario at t = 15 s.
log=$(mktemp)
trap 'rm -f "$log"' EXIT
SUMO_HOME=${SUMO_HOME:-/usr/share/sumo} "$root/build/hypark" run "$root/sumo_scenarios/perpendicular_lot" --log "$log" > /dev/null
"$root/build/hypark" render "$log" --svg "$root/tools/pictures/perpendicular_lot.svg" --at 15 > /dev/null
# The default preset next to `shortest` on the first planning query of every
# shipped scenario (the snapshots bench_ompl takes, k = 6, seed 1).
snapshots=$(mktemp -d)
trap 'rm -f "$log"; rm -rf "$snapshots"' EXIT
"$root/build/bench_ompl" --family scenario --planner hypark_cprm --seeds 1 --output "$snapshots" > /dev/null 2>&1
for problem in "$snapshots"/problems/*.pbtxt; do
  name=$(basename "$problem" .pbtxt)
  for objective in fewest-reversals shortest; do
    "$root/build/hypark" plan --problem "$problem" --k 6 --seed 1 --objective "$objective" \
      --svg "$root/tools/pictures/preset_${name}_${objective}.svg" > /dev/null
  done
done
