#!/usr/bin/env bash
# Installs what is missing, then configures and builds s2d into ./build (Release, 2 jobs).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
bash scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DS2D_BUILD_TESTS=ON -DS2D_BUILD_BENCHMARKS=ON
cmake --build build -j"${S2D_JOBS:-2}"
