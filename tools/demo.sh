#!/usr/bin/env bash
# Sets up hypark on a fresh Debian 12 machine and runs the main job: plan the
# built-in reverse-in example and write its picture and log.
set -euo pipefail
source "$(dirname "$0")/setup.sh"
hypark_install_dependencies
hypark_build "$HYPARK_ROOT/build"
out="$HYPARK_ROOT/out"
mkdir -p "$out"
"$HYPARK_ROOT/build/hypark" plan --example reverse-in --seed 1 \
  --svg "$out/reverse-in.svg" --log "$out/reverse-in.log"
echo "read the log with: build/hypark inspect $out/reverse-in.log"
