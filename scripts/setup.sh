#!/usr/bin/env bash
# Installs the system packages pencil needs (when missing), then configures and builds.
# Idempotent: a second run only rebuilds what changed. The one place that installs packages.
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev libcgal-dev libgmp-dev libmpfr-dev
  libopenmesh-dev libopenexr-dev libimath-dev libpng-dev libisal-dev
  libtbb-dev catch2
  clang libclang-rt-14-dev
  povray povray-includes povray-examples
  python3 python3-matplotlib python3-numpy parallel
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}" >&2
  SUDO=""
  [[ $(id -u) -ne 0 ]] && SUDO="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

BUILD_DIR="${PENCIL_BUILD_DIR:-build}"
BUILD_TYPE="${PENCIL_BUILD_TYPE:-Release}"
if [[ ! -f "$BUILD_DIR/build.ninja" ]]; then
  cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE="$BUILD_TYPE" >/dev/null
fi
cmake --build "$BUILD_DIR" -j "$(nproc)"
