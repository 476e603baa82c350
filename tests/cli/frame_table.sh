#!/usr/bin/env bash
# tools/frame_table.sh, the frame-time table of docs/crowds.md, on a tiny crowd: it prints a row
# per crowd size with four columns of "min / median" figures, and the window row when it can.
set -euo pipefail
mkdir -p "$WORK" && cd "$WORK"
out=$(CROWD_SIZES="0 10" ROUNDS=1 FRAMES=8 bash "$SRC/tools/frame_table.sh" "$(dirname "$BIN")")
echo "$out"
echo "$out" | grep -q '^renderer: ' || { echo "FAIL: no renderer line"; exit 1; }
rows=$(echo "$out" | grep -cE '^\| (0|10) \| [0-9]+ \| [0-9.]+ / [0-9.]+ \| [0-9.]+ / [0-9.]+ \| [0-9.]+ / [0-9.]+ \| [0-9.]+ / [0-9.]+ \| [0-9.]+ \|$')
[[ $rows -eq 2 ]] || { echo "FAIL: expected 2 crowd rows, got $rows"; exit 1; }
if command -v xvfb-run >/dev/null; then
  echo "$out" | grep -qE '^\| median frame ms \| [0-9.]+ / [0-9.]+ \| [0-9.]+ / [0-9.]+ \| [0-9.]+ \|$' ||
    { echo "FAIL: no window row"; exit 1; }
fi
echo "frame_table: ok"
