#!/usr/bin/env bash
# Regenerates the level-of-detail close-ups of docs/frame-rate.md ("Culling and levels of
# detail"): for the hero, girl.glb and greenman.glb, one close-up PNG of levels 0, 1 and 2,
# textured, then the same levels as dominant-bone regions in flat colours with their triangles'
# edges.
# Run from the repository root after building:
#   cmake --build build -j2 --target contentc content && bash tools/lod_figures.sh
# girl.glb and greenman.glb come from ../shared/assets (compiled with contentc build into a
# temporary folder); a model that is not there is skipped with a message.
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${BIN:-build/bin}
CONTENT=${CONTENT:-build/content}
ASSETS=${ASSETS:-../shared/assets}
OUT=${OUT:-docs/images/lod}
[ -x "$BIN/contentc" ] || { echo "lod_figures: $BIN/contentc is missing; build it first" >&2; exit 1; }
[ -f "$CONTENT/hero.model" ] || { echo "lod_figures: $CONTENT/hero.model is missing" >&2; exit 1; }
mkdir -p "$OUT"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# sheet MODEL NAME CAMERA...: levels 0, 1, 2 textured on the top row, as regions below, in cells
# of 320x180 (a 960x360 picture); CAMERA picks the close-up.
sheet() {
  local model=$1 name=$2
  shift 2
  "$BIN/contentc" contact-sheet "$model" --lod --columns 3 --size 320x180 "$@" -o "$OUT/$name.png"
  # Smaller files: 256 colours, no alpha or metadata, the strongest zlib level.
  if command -v convert >/dev/null; then
    convert "$OUT/$name.png" -strip -alpha off -colors 256 -define png:compression-level=9 \
      "PNG8:$work/small.png"
    mv "$work/small.png" "$OUT/$name.png"
  fi
}

# The hero's shoulders and chest; girl.glb's head, arms and chest; greenman.glb whole.
sheet "$CONTENT/hero.model" hero --view front --zoom 4.5 --focus-height 0.79
for model in girl greenman; do
  if [ ! -f "$ASSETS/$model.glb" ]; then
    echo "lod_figures: $ASSETS/$model.glb is not there; skipping it" >&2
    continue
  fi
  "$BIN/contentc" build "$ASSETS/$model.glb" -o "$work/$model.model" >/dev/null
  case $model in
    girl) sheet "$work/$model.model" "$model" --view front --zoom 2.1 --focus-height 0.7 ;;
    greenman) sheet "$work/$model.model" "$model" --view front --zoom 1.5 --focus-height 0.5 ;;
  esac
done
echo "lod_figures: pictures in $OUT"
