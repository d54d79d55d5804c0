#!/usr/bin/env bash
# Installs the Debian 12 packages s2d builds and tests with; installs only what is missing (idempotent).
set -euo pipefail
pkgs=(
  build-essential cmake ninja-build pkg-config git
  cyclonedds-dev cyclonedds-tools
  libopencv-dev libeigen3-dev
  libimgui-dev libglfw3-dev
  libegl-dev libgles-dev libegl1-mesa-dev libgl-dev libgl1-mesa-dri
  libsqlite3-dev sqlite3
  libgtest-dev libgmock-dev libbenchmark-dev
  libboost-math-dev
  libcli11-dev nlohmann-json3-dev libspdlog-dev libfmt-dev
  xvfb xdotool x11-apps imagemagick iproute2
)
if [[ "${S2D_WITH_R:-0}" == 1 ]]; then pkgs+=(r-base-core); fi
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# Node.js and npm (the MCAP test reads files with Foxglove's @mcap/core): by command, not by package, since
# a machine's Node.js may come with its own npm (e.g. NodeSource's nodejs), which Debian's npm conflicts with.
if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then missing+=(nodejs npm); fi
if ((${#missing[@]})); then
  echo "s2d: installing ${#missing[@]} missing package(s): ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get -o DPkg::Lock::Timeout=900 update -qq
  apt-get -o DPkg::Lock::Timeout=900 install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "s2d: all build packages present"
fi
