#!/usr/bin/env bash
# Fails (exit 1) when a C++ file of the tree differs from what clang-format
# makes of it (.clang-format: Google style, 120 columns), and names each file.
#   tools/check_format.sh          check
#   tools/check_format.sh --fix    rewrite the files in place
# The files are those git tracks plus new ones not ignored (the tree as
# changed, not as committed); outside a git checkout, every file under src/,
# tests/ and tools/.
set -euo pipefail
source "$(dirname "$0")/setup.sh"
hypark_install_dependencies clang-format
cd "$HYPARK_ROOT"
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  mapfile -t files < <(git ls-files --cached --others --exclude-standard -- 'src/*.cpp' 'src/*.h' \
    'tests/*.cpp' 'tests/*.h' 'tools/*.cpp' 'tools/*.h' | while read -r f; do [ -f "$f" ] && echo "$f"; done)
else
  mapfile -t files < <(find src tests tools -name '*.cpp' -o -name '*.h' | sort)
fi
if [ "${1:-}" = "--fix" ]; then
  clang-format -i "${files[@]}"
  exit 0
fi
# One call for all files; each difference is reported as "FILE:LINE:COL: error: ...".
mapfile -t differ < <(clang-format --dry-run -Werror "${files[@]}" 2>&1 | sed -n 's/^\([^:]*\):[0-9]*:[0-9]*: error.*/\1/p' | sort -u)
if [ ${#differ[@]} -gt 0 ]; then
  echo "hypark: ${#differ[@]} file(s) differ from clang-format (tools/check_format.sh --fix rewrites them):" >&2
  printf '  %s\n' "${differ[@]}" >&2
  exit 1
fi
echo "clang-format: ${#files[@]} files formatted"
