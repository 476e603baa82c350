#!/usr/bin/env bash
# The windowed backend: walker opens a real GLFW window (under a virtual X server here), runs,
# and writes a screenshot of the drawable size it asked for.
set -euo pipefail
command -v xvfb-run >/dev/null || { echo "SKIP: xvfb-run not installed"; exit 77; }
mkdir -p "$WORK" && cd "$WORK"
xvfb-run -a -s "-screen 0 1280x720x24" "$BIN/walker" --frames 30 --size 640x360 --no-vsync \
  --screenshot window.png >/dev/null
od -An -tx1 -j16 -N8 window.png | tr -d ' \n' | grep -q '^0000028000000168$' || { echo "FAIL: window size"; exit 1; }
echo "window run ok"
