#!/usr/bin/env bash
# Sets up hypark on a fresh Debian 12 machine, builds it and runs the whole
# test suite; exits non-zero on any failure.
set -euo pipefail
source "$(dirname "$0")/setup.sh"
hypark_install_dependencies
hypark_build "$HYPARK_ROOT/build"
cd "$HYPARK_ROOT/build"
ctest --output-on-failure -j "$(nproc)"
