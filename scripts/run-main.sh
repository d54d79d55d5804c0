#!/usr/bin/env bash
# The main job: install, build, then the console on the simulated Go2. It starts s2d-sim (the Go2 on
# DDS, stair course), s2d-agent --robot go2 and s2d-console --domain N on one machine (loopback).
# With a DISPLAY the console's window opens (launch trials from it; close it to end). Without one it
# runs a short scripted session headless (assets/actions/run-main-*.actions: a climb-settle and a
# continuous stair trial at 15 Hz; s2d-sim and the agent are started afresh for each, since a robot
# on DDS stays where its last trial left it), records both into the store and writes screenshots, then prints
# where they are. Every process it starts is stopped when it ends.
#   S2D_DOMAIN (default 77), S2D_OUT (default build/run-main), S2D_HEADLESS=1 forces headless.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
bash scripts/build.sh

domain="${S2D_DOMAIN:-77}"
out="${S2D_OUT:-$here/build/run-main}"
mkdir -p "$out"
store="$out/trials.sqlite"
export CYCLONEDDS_URI="file://$here/assets/cyclonedds-loopback.xml"
bin="$here/build/bin"

pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  for p in "${pids[@]}"; do wait "$p" 2>/dev/null || true; done
}
trap cleanup EXIT INT TERM

robot_pids=()
start_robot() {  # the simulated Go2 and the agent driving it
  "$bin/s2d-sim" --domain "$domain" --course stair --seed 3 >>"$out/s2d-sim.log" 2>&1 &
  robot_pids=($!)
  "$bin/s2d-agent" --robot go2 --domain "$domain" --agent-id run-main-agent >>"$out/s2d-agent.log" 2>&1 &
  robot_pids+=($!)
  pids+=("${robot_pids[@]}")
}
stop_robot() {
  for p in "${robot_pids[@]}"; do kill "$p" 2>/dev/null || true; done
  for p in "${robot_pids[@]}"; do wait "$p" 2>/dev/null || true; done
}

start_robot
echo "s2d-sim and s2d-agent --robot go2 on DDS domain $domain (logs in $out)"

if [[ -n "${DISPLAY:-}" && "${S2D_HEADLESS:-0}" != 1 ]]; then
  echo "opening the console (store $store): Start launches the launcher's trial; Esc is E-STOP"
  "$bin/s2d-console" --db "$store" --domain "$domain" --layout-dir "$here/assets/layouts"
else
  echo "no display: a scripted headless session (assets/actions/run-main-*.actions)"
  rm -f "$out"/*.png
  for cadence in settle continuous; do
    if [[ "$cadence" != settle ]]; then stop_robot; start_robot; fi
    (cd "$out" && "$bin/s2d-console" --db "$store" --domain "$domain" --headless --size 1600x900 \
        --layout-dir "$here/assets/layouts" --actions "$here/assets/actions/run-main-$cadence.actions")
  done
  echo "store: $store"
  echo "screenshots: $(ls "$out"/*.png | tr '\n' ' ')"
  "$bin/s2d" db list --db "$store" || true
fi
