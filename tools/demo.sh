#!/usr/bin/env bash
# Sets up hypark on a fresh Debian 12 machine and runs the main job: the
# default SUMO scenario (a perpendicular parking lot with traffic), in which
# hypark takes the ego over, plans its reverse-in maneuver and drives it.
# Prints the outcome line and where the log, the picture and SUMO's FCD
# trace are.
set -euo pipefail
source "$(dirname "$0")/setup.sh"
hypark_install_dependencies
hypark_build "$HYPARK_ROOT/build"
export SUMO_HOME="${SUMO_HOME:-/usr/share/sumo}"
out="$HYPARK_ROOT/out"
mkdir -p "$out"
scenario="${1:-$HYPARK_ROOT/sumo_scenarios/perpendicular_lot}"
name="$(basename "$scenario" .pbtxt)"
"$HYPARK_ROOT/build/hypark" run "$scenario" --json \
  --log "$out/$name.log" --svg "$out/$name.svg" --fcd "$out/$name.fcd.xml"
echo "log: $out/$name.log (read it with: build/hypark inspect $out/$name.log)"
echo "svg: $out/$name.svg"
echo "fcd: $out/$name.fcd.xml"
