#!/usr/bin/env bash
# Builds hypark's libFuzzer targets with clang (build-fuzz/, AddressSanitizer +
# UndefinedBehaviorSanitizer) and runs each for a bounded time on a scratch
# copy of its seed corpus; exits non-zero if any target crashed, hung, ran out
# of memory or broke a property, and prints the path of each failing input.
#   tools/fuzz.sh [--seconds N] [--targets a,b,...]
#     --seconds N   run time per target (default 30)
#     --targets     a subset of: log tpcap scenario batch_spec lot_outcome_json local_planner escape_maneuver
# Failing inputs are kept in build-fuzz/fuzz-out/<target>/; to keep one as a
# regression test, fix the bug and copy it to tests/fuzz/regressions/<target>/.
set -euo pipefail
source "$(dirname "$0")/setup.sh"

seconds=30
targets=(log tpcap scenario batch_spec lot_outcome_json local_planner escape_maneuver)
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds) seconds=$2; shift 2 ;;
    --targets) IFS=, read -r -a targets <<<"$2"; shift 2 ;;
    *) echo "usage: tools/fuzz.sh [--seconds N] [--targets a,b,...]" >&2; exit 2 ;;
  esac
done

# clang and libFuzzer's runtime (libclang_rt.fuzzer-x86_64.a is in libclang-rt-14-dev).
HYPARK_PACKAGES+=(clang libclang-rt-14-dev)
hypark_install_dependencies

build="$HYPARK_ROOT/build-fuzz"
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
# -O1 -g: fast enough to fuzz, readable stack traces. The hypark libraries get
# libFuzzer's coverage instrumentation and the sanitizers; the fuzz binaries
# add -fsanitize=fuzzer at link time (tests/fuzz/fuzz.cmake).
CC=clang CXX=clang++ cmake -S "$HYPARK_ROOT" -B "$build" -DHYPARK_FUZZ=ON "${launcher[@]}" \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" \
  -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer" \
  >/dev/null
cmake --build "$build" --target hypark_fuzzers -j "$(nproc)"

out="$build/fuzz-out"
rm -rf "$out"
mkdir -p "$out"
# The text readers parse protobuf text format: their field names as a
# dictionary let mutations produce fields the reader knows.
dict="$out/protobuf_text.dict"
grep -oE '^\s+(optional |repeated )?[A-Za-z0-9_.]+ [a-z_0-9]+ = [0-9]+' "$HYPARK_ROOT/proto/hypark.proto" |
  awk '{print $(NF-2)}' | sort -u | sed 's/.*/"&"/' >"$dict"
tpcap_dir="${HYPARK_TPCAP_DIR:-$HYPARK_ROOT/../shared/benchmarks/tpcap}"

export ASAN_OPTIONS="abort_on_error=1:detect_leaks=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# Runs one target; its verdict goes to $out/<target>.result.
fuzz_one() {
  local t=$1 bin="$build/fuzz_$1" corpus="$out/corpus/$1" artifacts="$out/$1" rc=0 runs rate f extra=()
  mkdir -p "$corpus" "$artifacts"
  cp -r "$HYPARK_ROOT/tests/fuzz/corpus/$t/." "$corpus/"
  if [ -d "$HYPARK_ROOT/tests/fuzz/regressions/$t" ]; then cp -r "$HYPARK_ROOT/tests/fuzz/regressions/$t/." "$corpus/"; fi
  # The public TPCAP cases seed the TPCAP reader at run time; they are never copied into the repository.
  if [ "$t" = tpcap ] && [ -d "$tpcap_dir" ]; then cp "$tpcap_dir"/*.csv "$corpus/" 2>/dev/null || true; fi
  case "$t" in scenario | batch_spec) extra=(-dict="$dict") ;; esac
  "$bin" "$corpus" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 -print_final_stats=1 \
    -artifact_prefix="$artifacts/" "${extra[@]}" >"$out/$t.log" 2>&1 || rc=$?
  runs=$(grep -oE 'stat::number_of_executed_units: [0-9]+' "$out/$t.log" | awk '{print $2}' || true)
  rate=$(grep -oE 'stat::average_exec_per_sec: +[0-9]+' "$out/$t.log" | awk '{print $2}' || true)
  {
    if [ "$rc" -ne 0 ]; then
      echo "$t: FAILED (exit $rc), log $out/$t.log"
      grep -m1 -E 'ERROR: |fuzz: |terminate called|what\(\)' "$out/$t.log" | sed 's/^/  /' || true
      for f in "$artifacts"/*; do [ -e "$f" ] && echo "  failing input: $f"; done
    else
      echo "$t: ok, ${runs:-?} runs in ${seconds}s, ${rate:-?} exec/s"
    fi
  } >"$out/$t.result"
  return "$rc"
}

for t in "${targets[@]}"; do
  [ -x "$build/fuzz_$t" ] || { echo "fuzz: no target $t" >&2; exit 2; }
done
# One target per core at a time.
parallel=$(nproc)
running=0
for t in "${targets[@]}"; do
  if [ "$running" -ge "$parallel" ]; then
    wait -n || true
    running=$((running - 1))
  fi
  echo "fuzz: $t for ${seconds}s" >&2
  fuzz_one "$t" &
  running=$((running + 1))
done
wait || true
failed=0
for t in "${targets[@]}"; do
  sed 's/^/fuzz: /' "$out/$t.result"
  grep -q FAILED "$out/$t.result" && failed=1
done
exit "$failed"
