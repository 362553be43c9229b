#!/usr/bin/env bash
# Installs the build dependencies (Debian packages) and builds the team into build/.
#   scripts/setup.sh [extra cmake options]
set -eu
here="$(cd "$(dirname "$0")/.." && pwd)"
packages=(cmake g++ make libeigen3-dev libboost-program-options-dev libgtest-dev libgmock-dev
          libbenchmark-dev python3-numpy python3-matplotlib parallel)
missing=()
for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
    sudo_cmd=""
    [ "$(id -u)" = 0 ] || sudo_cmd="sudo"
    $sudo_cmd apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq "${missing[@]}"
fi
cmake -S "$here" -B "$here/build" -DCMAKE_BUILD_TYPE=Release "$@"
cmake --build "$here/build" -j "$(nproc)"
