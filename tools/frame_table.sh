#!/usr/bin/env bash
# Frame time of the walker demo against crowd size, with culling and levels of detail each on and
# off in the same run, and the window against headless at the same size. Prints markdown tables
# (docs/crowds.md, docs/frame-rate.md).
#
# Usage: tools/frame_table.sh [BUILD_DIR]     (default: build)
#   CROWD_SIZES  crowd sizes to time (default "0 10 100 1000 10000")
#   FRAMES       frames per run (default 60; crowds of N run 6000 / N frames, at least 8)
#   ROUNDS       runs per cell, the cells of a row alternating; the table gives min and median
# The hero is spawned facing the crowd (--spawn 0,0,180), so the camera looks along its rows from
# the first frame. The window rows run under xvfb-run when there is no display, and are left out
# when neither exists. Each figure is the median frame time (ms) of one run's --stats.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build}"
walker="$build/bin/walker"
[[ -x "$walker" ]] || { echo "frame_table: $walker not built" >&2; exit 1; }
sizes=(${CROWD_SIZES:-0 10 100 1000 10000})
frames=${FRAMES:-60}
rounds=${ROUNDS:-3}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

median_of_run() {  # args: walker flags; prints the run's median frame time in ms
  "$walker" "$@" --stats "$work/stats.json" >/dev/null 2>&1 || { echo "nan"; return; }
  python3 -c 'import json,sys; print("%.1f" % json.load(open(sys.argv[1]))["frame_ms"]["median"])' \
    "$work/stats.json"
}

summary() {  # args: numbers; prints "min / median"
  python3 -c 'import sys, statistics as s; v=[float(x) for x in sys.argv[1:]]; print("%.1f / %.1f" % (min(v), s.median(v)))' "$@"
}

renderer=$("$walker" --headless --frames 1 --stats "$work/r.json" >/dev/null 2>&1 &&
  python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["renderer"]["name"])' "$work/r.json")
echo "renderer: $renderer; $frames frames per run, $rounds rounds; min / median of the runs' median frame ms"
echo
echo "| crowd | frames | culling + LOD | culling only | LOD only | neither | neither / both |"
echo "|---|---|---|---|---|---|---|"
for n in "${sizes[@]}"; do
  # Fewer frames for the large crowds, whose frames take seconds here; at least 8.
  runFrames=$frames
  if [[ $n -gt 0 ]]; then
    runFrames=$((6000 / n)); ((runFrames > frames)) && runFrames=$frames; ((runFrames < 8)) && runFrames=8
  fi
  args=(--headless --frames "$runFrames" --spawn 0,0,180)
  [[ $n -gt 0 ]] && args+=(--crowd "$n")
  both=() cull=() lod=() none=()
  for ((r = 0; r < rounds; ++r)); do
    both+=("$(median_of_run "${args[@]}")")
    cull+=("$(median_of_run "${args[@]}" --no-lod)")
    lod+=("$(median_of_run "${args[@]}" --no-cull)")
    none+=("$(median_of_run "${args[@]}" --no-cull --no-lod)")
  done
  ratio=$(python3 -c 'import sys, statistics as s; a=[float(x) for x in sys.argv[1].split()]; b=[float(x) for x in sys.argv[2].split()]; print("%.2f" % (s.median(b)/s.median(a)))' "${both[*]}" "${none[*]}")
  echo "| $n | $runFrames | $(summary "${both[@]}") | $(summary "${cull[@]}") | $(summary "${lod[@]}") | $(summary "${none[@]}") | $ratio |"
done

window=()
if [[ -n "${DISPLAY:-}" ]]; then
  window=("$walker")
elif command -v xvfb-run >/dev/null; then
  window=(xvfb-run -a -s "-screen 0 1280x720x24" "$walker")
fi
if [[ ${#window[@]} -gt 0 ]]; then
  echo
  echo "| 1280x720, no crowd | window | headless | window / headless |"
  echo "|---|---|---|---|"
  win=() head=()
  for ((r = 0; r < rounds; ++r)); do
    "${window[@]}" --frames "$frames" --no-vsync --stats "$work/w.json" >/dev/null 2>&1
    win+=("$(python3 -c 'import json,sys; print("%.1f" % json.load(open(sys.argv[1]))["frame_ms"]["median"])' "$work/w.json")")
    head+=("$(median_of_run --headless --frames "$frames")")
  done
  ratio=$(python3 -c 'import sys, statistics as s; a=[float(x) for x in sys.argv[1].split()]; b=[float(x) for x in sys.argv[2].split()]; print("%.2f" % (s.median(a)/s.median(b)))' "${win[*]}" "${head[*]}")
  echo "| median frame ms | $(summary "${win[@]}") | $(summary "${head[@]}") | $ratio |"
fi
