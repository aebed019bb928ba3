#!/usr/bin/env bash
# Screenshot of the Rerun viewer showing a recording, on a headless machine: the native viewer
# under Xvfb, rendering through Mesa's Vulkan (lavapipe). Needs: apt-get install xvfb xauth
# mesa-vulkan-drivers libvulkan1. Usage: scripts/screenshot.sh FILE.rrd OUT.png
set -euo pipefail
rrd=$(realpath "$1"); out=$(realpath -m "$2")
cd "$(dirname "$0")/.."
xvfb-run -a -s "-screen 0 1500x900x24" .venv/bin/python -m rerun "$rrd" \
  --screenshot-to "$out" --window-size 1400x800 --renderer vulkan
echo "$out"
