#!/usr/bin/env bash
# Installs a build into a temporary prefix (cmake --install), builds the
# consumer project tests/consumer against the installed CMake package and runs
# it, and runs the installed command line: the consumer's plan is the plan of
# `hypark plan` (same seed, same path), and the installed `hypark` finds its
# SUMO commands (a shipped scenario runs through libexec/hypark/hypark-sumo).
#   tests/package/install_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$(cd "$1" && pwd)
source=$(cd "$2" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() {
  echo "install_test: $*" >&2
  exit 1
}

prefix="$work/prefix"
cmake --install "$build" --prefix "$prefix" >"$work/install.log" || fail "cmake --install failed: $(tail -3 "$work/install.log")"
for f in bin/hypark libexec/hypark/hypark-sumo lib/libhypark_plan.a lib/libhypark_core.a \
  include/hypark/plan/maneuver_planner.h include/hypark/core/pose2.h lib/cmake/hypark/hyparkConfig.cmake \
  lib/cmake/hypark/hyparkTargets.cmake; do
  [ -e "$prefix/$f" ] || fail "not installed: $f"
done
# Nothing of SUMO or protobuf in the planner's headers.
if grep -rlE '#include [<"](libsumo|google/protobuf|proto/)' "$prefix/include/hypark"; then
  fail "an installed header includes libsumo or protobuf"
fi

# The build's compiler and flags: a sanitizer build's libraries need its runtime.
cached() { sed -n "s/^$1:[A-Z]*=//p" "$build/CMakeCache.txt"; }
cmake -S "$source/tests/consumer" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_COMPILER="$(cached CMAKE_CXX_COMPILER)" -DCMAKE_CXX_FLAGS="$(cached CMAKE_CXX_FLAGS)" \
  >"$work/consumer.log" 2>&1 || fail "configuring the consumer failed: $(tail -5 "$work/consumer.log")"
cmake --build "$work/consumer" >"$work/consumer_build.log" 2>&1 ||
  fail "building the consumer failed: $(tail -5 "$work/consumer_build.log")"
consumer_out=$("$work/consumer/plan_example") || fail "the consumer failed: $consumer_out"
echo "consumer: $consumer_out"
[[ $consumer_out =~ ^reverse-in:\ solved,\ length\ ([0-9.e+-]+)\ m,\ ([0-9]+)\ cusps$ ]] ||
  fail "unexpected consumer output: $consumer_out"
consumer_length=${BASH_REMATCH[1]}

cli_json=$("$prefix/bin/hypark" plan --example reverse-in --seed 1 --json) || fail "installed hypark plan failed"
cli_length=$(python3 -c 'import json, sys; print(repr(json.loads(sys.argv[1])["length_m"]))' "$cli_json")
python3 -c 'import sys; sys.exit(float(sys.argv[1]) != float(sys.argv[2]))' "$consumer_length" "$cli_length" ||
  fail "the consumer's length $consumer_length differs from hypark plan's $cli_length"

# The installed front hands run over to the installed hypark-sumo (garage: the ego drives out).
run_json=$(cd "$work" && SUMO_HOME=${SUMO_HOME:-/usr/share/sumo} "$prefix/bin/hypark" run \
  "$source/sumo_scenarios/garage" --json) || fail "installed hypark run failed: $run_json"
python3 -c 'import json, sys; o = json.loads(sys.argv[1]); sys.exit(o["status"] != "exited")' "$run_json" ||
  fail "installed hypark run did not drive out: $run_json"
echo "install_test: ok"
