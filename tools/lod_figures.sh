#!/usr/bin/env bash
# Regenerates the level-of-detail close-ups of docs/frame-rate.md ("Culling and levels of
# detail"): for the hero, girl.glb and greenman.glb, one PNG of levels 0, 1 and 2, textured, then
# the same levels as dominant-bone regions in flat colours with their triangles' edges.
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
SIZE=${SIZE:-160x360}
[ -x "$BIN/contentc" ] || { echo "lod_figures: $BIN/contentc is missing; build it first" >&2; exit 1; }
[ -f "$CONTENT/hero.model" ] || { echo "lod_figures: $CONTENT/hero.model is missing" >&2; exit 1; }
mkdir -p "$OUT"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

sheet() {  # sheet MODEL NAME: the six cells in one row
  "$BIN/contentc" contact-sheet "$1" --lod --view front --size "$SIZE" -o "$OUT/$2.png"
  # Smaller files: no metadata, the strongest zlib level.
  if command -v convert >/dev/null; then
    convert "$OUT/$2.png" -strip -define png:compression-level=9 "$work/small.png"
    mv "$work/small.png" "$OUT/$2.png"
  fi
}

sheet "$CONTENT/hero.model" hero
for model in girl greenman; do
  if [ ! -f "$ASSETS/$model.glb" ]; then
    echo "lod_figures: $ASSETS/$model.glb is not there; skipping it" >&2
    continue
  fi
  "$BIN/contentc" build "$ASSETS/$model.glb" -o "$work/$model.model" >/dev/null
  sheet "$work/$model.model" "$model"
done
echo "lod_figures: pictures in $OUT"
