#!/usr/bin/env bash
# The main job: install, build, then run one simulated trial of the full course on the simulated Go2
# and print what happened (trial summary and every event).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
bash scripts/build.sh
./build/bin/s2d run --trial e2e --seed "${S2D_SEED:-1}" --events || true
