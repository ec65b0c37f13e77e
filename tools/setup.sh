#!/usr/bin/env bash
# Installs hypark's build and run dependencies from Debian 12 packages when
# any is missing (apt-get, with sudo when not root). Sourced by demo.sh and test.sh.
set -euo pipefail

HYPARK_PACKAGES=(cmake make g++ pkg-config sumo libeigen3-dev libfcl-dev libprotobuf-dev protobuf-compiler
                 libgtest-dev libcli11-dev libpugixml-dev nlohmann-json3-dev zlib1g-dev python3-protobuf
                 python3-dev pybind11-dev python3-numpy python3-pandas  # the Python module (sumo ships traci)
                 librsvg2-bin  # rsvg-convert: hypark render --png
                 dpkg-dev      # dpkg-shlibdeps: the .deb's dependencies (cpack -G DEB)
                 libssl-dev    # the SHA-256 of batch specs and roadmap keys
                 slurm-wlm)    # the test of tools/slurm_batch.sh runs a real one-node Slurm

# Not needed by hypark itself: the peer tools/ompl_bench measures against
# (installed by tools/test.sh, so that CI builds and tests the benchmark).
HYPARK_BENCH_PACKAGES=(libompl-dev)

# Prints the packages of "$@" (default: HYPARK_PACKAGES) that are not installed.
hypark_missing_packages() {
  local p missing=()
  local wanted=("$@")
  [ ${#wanted[@]} -eq 0 ] && wanted=("${HYPARK_PACKAGES[@]}")
  for p in "${wanted[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  echo "${missing[@]:-}"
}

# Installs what is missing of "$@" (default: HYPARK_PACKAGES).
hypark_install_dependencies() {
  local missing
  missing=$(hypark_missing_packages "$@")
  [ -z "$missing" ] && return 0
  local sudo=""
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "hypark: need root or sudo to install: $missing" >&2; exit 1; }
    sudo="sudo"
  fi
  echo "hypark: installing $missing" >&2
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get update -qq
  # shellcheck disable=SC2086
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $missing >/dev/null
}

hypark_build() {
  local build_dir=$1
  shift
  cmake -S "$HYPARK_ROOT" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
  cmake --build "$build_dir" -j "$(nproc)"
}

HYPARK_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
