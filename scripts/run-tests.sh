#!/usr/bin/env bash
# Install, build, and run every test suite with ctest.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
S2D_WITH_R=0 bash scripts/build.sh
ctest --test-dir build --output-on-failure -j2 --timeout 300
