#!/usr/bin/env bash
# Regenerates the README's picture: the reverse-in example, k = 6, seed 1.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/build/hypark" plan --example reverse-in --k 6 --seed 1 --svg "$root/tools/pictures/reverse-in.svg"
