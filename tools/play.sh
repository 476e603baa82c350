#!/usr/bin/env bash
# README command 1: install what is missing, build, and play. With a display the demo opens in a
# window; without one it renders a short scripted headless run to PNG files and says where.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)" --target walker
if [[ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]]; then
  exec build/bin/walker "$@"
fi
mkdir -p out
echo "no display: rendering a headless run instead (set DISPLAY to play in a window)"
for seconds in 1 3 5; do
  frames=$((seconds * 60))
  build/bin/walker --headless --frames "$frames" --input "W:0.5-3.5,D:2.0-3.0,Shift:2.5-3.5" \
    --screenshot "out/play-${seconds}s.png" "$@" >/dev/null
  echo "wrote $(pwd)/out/play-${seconds}s.png"
done
