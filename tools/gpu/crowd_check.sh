#!/usr/bin/env bash
# Crowd figures on a machine with an NVIDIA GPU, through headless EGL: the draw benchmark at the
# usual sizes plus 1,000 and 10,000 robots (goal: 10,000 at 60 fps), the CPU update benchmark, and
# the game itself with 10,000 characters in view, with culling and levels of detail and without.
#
# Usage: tools/gpu/crowd_check.sh [BUILD_DIR]
#   BUILD_DIR    an existing build to use (default: build-gpu, configured and built here, after
#                tools/setup.sh installs whatever Debian packages are missing).
#   CROWD_SIZES  the draw benchmark's crowd sizes (default 10,50,100,200,1000,10000); a small
#                list such as CROWD_SIZES=10 makes a quick run of the whole script on any machine.
#   GAME_CROWD   the game's crowd (default 10000); GAME_CROWD=100 for a quick run.
# It needs the shared test assets (robot.glb) next to the repository, as the tests do. The NVIDIA
# EGL vendor library is preferred when installed, so Mesa's software renderer is not picked by
# mistake; the renderer actually used is printed in each benchmark's context ("renderer").
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${1:-$root/build-gpu}"

if [[ ! -x "$build/bin/bench_crowd_draw" || ! -x "$build/bin/bench_crowd_update" ||
      ! -x "$build/bin/walker" ]]; then
  # The project's Debian packages, as for every build; a machine without a package mirror may
  # still have what the benchmarks and the game need, so a failed install does not stop the build.
  bash "$root/tools/setup.sh" || echo "crowd_check: tools/setup.sh failed; building anyway" >&2
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DWALKER_BUILD_BENCHMARKS=ON >/dev/null
  cmake --build "$build" -j"$(nproc)" --target bench_crowd_draw bench_crowd_update walker content
fi

for vendor in /usr/share/glvnd/egl_vendor.d/10_nvidia.json /etc/glvnd/egl_vendor.d/10_nvidia.json; do
  if [[ -f "$vendor" && -z "${__EGL_VENDOR_LIBRARY_FILENAMES:-}" ]]; then
    export __EGL_VENDOR_LIBRARY_FILENAMES="$vendor"
  fi
done
command -v nvidia-smi >/dev/null && nvidia-smi --query-gpu=name,driver_version --format=csv,noheader

echo "== draw: instanced vs one draw per character, skinning vs pass-through (EGL, 1280x720)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
draw_log="$work/draw.log"
"$build/bin/bench_crowd_draw" --crowd_sizes="${CROWD_SIZES:-10,50,100,200,1000,10000}" \
  --benchmark_repetitions=3 --benchmark_report_aggregates_only=true --benchmark_min_time=0.5 2>&1 |
  tee "$draw_log"

echo "== CPU update: 1,000 and 10,000 robots on 1 and 2 threads"
"$build/bin/bench_crowd_update" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

# The goal, read from the instanced draw's median frame time at the largest crowd size. The time
# column is plain milliseconds (the benchmark's unit), unlike counters, which carry SI prefixes.
largest="$( { grep -o 'BM_CrowdDraw/instanced/N:[0-9]*/real_time_median' "$draw_log" || true; } |
  sed 's/.*N:\([0-9]*\).*/\1/' | sort -n | tail -n 1)"
if [[ -n "$largest" ]]; then
  ms="$(grep -F "BM_CrowdDraw/instanced/N:$largest/real_time_median" "$draw_log" |
    awk '$3 == "ms" { print $2 }' | head -n 1 || true)"
  verdict="$(awk -v ms="$ms" -v n="$largest" 'BEGIN {
    if (ms == "" || ms <= 0) { print "no frame time found"; exit }
    fps = 1000 / ms
    printf "%.1f fps; ", fps
    if (n < 10000) print "the goal is for 10,000 characters";
    else print (fps >= 60 ? "meets" : "misses") " the goal of 10,000 at 60 fps" }')"
  echo "== $largest characters drawn instanced: ${ms:-?} ms per frame, $verdict"
else
  echo "== no instanced draw figure in the output (skipped? see above)"
fi
grep -m1 '^renderer' "$draw_log" || true
echo "check the 'renderer' line: it must name the NVIDIA GPU, not llvmpipe"

# The game as a player runs it, headless through EGL at 1280x720: the camera turns to face the
# crowd in the first 1.75 s, so most of the 300 frames draw it in view.
crowd="${GAME_CROWD:-10000}"
echo "== the game: walker --crowd $crowd, facing the crowd, 300 frames (EGL, 1280x720)"
for mode in "culling and LOD" "neither"; do
  flags=()
  [[ $mode == neither ]] && flags=(--no-cull --no-lod)
  "$build/bin/walker" --backend egl --crowd "$crowd" --frames 300 --input E:0-1.75 \
    "${flags[@]}" --stats "$work/game.json" >/dev/null
  python3 - "$work/game.json" "$mode" <<'PY'
import json, sys
stats, mode = json.load(open(sys.argv[1])), sys.argv[2]
frame = stats["frame_ms"]
print(f"{mode}: median frame {frame['median']:.2f} ms ({1000 / frame['median']:.1f} fps), "
      f"mean {frame['mean']:.2f} ms; crowd in the main pass {stats['culling']['crowd_main']}, "
      f"by level {stats['lod']['crowd_main']}; renderer {stats['renderer']['name']}")
PY
done
