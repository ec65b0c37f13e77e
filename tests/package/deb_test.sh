#!/usr/bin/env bash
# Makes the .deb of a build (cpack -G DEB, into a temporary folder) and checks
# with dpkg-deb what it holds: the command line, the SUMO commands, the C++
# package, and the Debian packages it depends on (found by dpkg-shlibdeps).
#   tests/package/deb_test.sh BUILD_DIR
set -euo pipefail
build=$(cd "$1" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() {
  echo "deb_test: $*" >&2
  exit 1
}

cpack -G DEB --config "$build/CPackConfig.cmake" -B "$work" >"$work/cpack.log" 2>&1 ||
  fail "cpack failed: $(tail -5 "$work/cpack.log")"
debs=("$work"/hypark_*.deb)
[ -f "${debs[0]}" ] || fail "no hypark_*.deb in the cpack output: $(ls "$work")"
deb=${debs[0]}
echo "deb: $(basename "$deb")"

info=$(dpkg-deb --info "$deb")
field() { dpkg-deb --field "$deb" "$1"; }
[ "$(field Package)" = hypark ] || fail "Package is '$(field Package)'"
[ "$(field Architecture)" = "$(dpkg --print-architecture)" ] || fail "Architecture is '$(field Architecture)'"
depends=$(field Depends)
echo "Depends: $depends"
# libsumocpp.so is in `sumo`, libfcl.so.0.7 in `libfcl0.7`, libprotobuf.so.32 in `libprotobuf32`.
depended_on=$(sed 's/ ([^)]*)//g; s/, */\n/g' <<<"$depends")
for package in sumo libfcl0.7 libprotobuf32 libc6 libstdc++6; do
  grep -qxF "$package" <<<"$depended_on" || fail "Depends lacks $package: $depends"
done
grep -q "^ Recommends: .*libfcl-dev" <<<"$info" || fail "Recommends lacks libfcl-dev: $info"

contents=$(dpkg-deb --contents "$deb")
for f in ./usr/bin/hypark ./usr/libexec/hypark/hypark-sumo ./usr/lib/cmake/hypark/hyparkConfig.cmake \
  ./usr/lib/cmake/hypark/hyparkTargets.cmake ./usr/lib/libhypark_plan.a ./usr/include/hypark/plan/maneuver_planner.h; do
  grep -q " $f\$" <<<"$contents" || fail "$f is not in the package"
done
# The executables are executable.
grep -E "^-rwxr-xr-x .* \./usr/bin/hypark$" <<<"$contents" >/dev/null || fail "usr/bin/hypark is not executable"
echo "deb_test: ok"
