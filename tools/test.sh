#!/usr/bin/env bash
# Sets up hypark on a fresh Debian 12 machine, builds it and runs the whole
# test suite; exits non-zero on any failure.
#   tools/test.sh              Release build in build/
#   tools/test.sh --sanitize   AddressSanitizer + UndefinedBehaviorSanitizer build in build-sanitize/
# Both first check that every C++ file is as clang-format makes it (tools/check_format.sh).
set -euo pipefail
source "$(dirname "$0")/setup.sh"
hypark_install_dependencies "${HYPARK_PACKAGES[@]}" "${HYPARK_BENCH_PACKAGES[@]}"
# Formatting first: a difference fails in seconds, before the build.
"$HYPARK_ROOT/tools/check_format.sh"
build="$HYPARK_ROOT/build"
if [ "${1:-}" = "--sanitize" ]; then
  build="$HYPARK_ROOT/build-sanitize"
  hypark_build "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
  export UBSAN_OPTIONS=print_stacktrace=1
  # print_suppressions=0: the summary would add lines to every one-line error the tests check.
  export LSAN_OPTIONS="suppressions=$HYPARK_ROOT/tools/lsan.supp:print_suppressions=0"
else
  hypark_build "$build"
fi
cd "$build"
ctest --output-on-failure -j "$(nproc)"
