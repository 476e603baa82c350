#!/usr/bin/env bash
# contentc contact-sheet: a labelled PNG of N frames of a clip, its size set by the cell size and
# the column count (with --lod, six cells a frame), and clear errors for bad arguments. Skipped (77) without a headless GL.
set -u
CONTENTC="$BIN/contentc"
rm -rf "$WORK" && mkdir -p "$WORK"
fail() { echo "FAIL: $*"; exit 1; }
png_size() { python3 -c 'import struct,sys; d=open(sys.argv[1],"rb").read(24); assert d[:8]==b"\x89PNG\r\n\x1a\n"; print("%dx%d" % struct.unpack(">II", d[16:24]))' "$1"; }

"$CONTENTC" build "$SRC/tests/data/three_joint.gltf" -o "$WORK/three.model" || fail "build failed"
if ! "$CONTENTC" contact-sheet "$WORK/three.model" --clip Bend --frames 4 --size 96x80 \
    -o "$WORK/sheet.png" >"$WORK/out.txt" 2>"$WORK/err.txt"; then
  if grep -qi "egl\|osmesa\|context" "$WORK/err.txt"; then echo "skip: no headless GL"; exit 77; fi
  fail "contact-sheet failed: $(cat "$WORK/err.txt")"
fi
[ "$(png_size "$WORK/sheet.png")" = "384x80" ] || fail "4 frames in a row: $(png_size "$WORK/sheet.png")"
grep -q "4 frames" "$WORK/out.txt" || fail "summary line: $(cat "$WORK/out.txt")"

# Explicit times, a bind frame first, wrapped into two columns: 3 cells -> 2x2 grid.
"$CONTENTC" contact-sheet "$WORK/three.model" --clip Bend --bind --time 0.25 --time 0.5 \
  --columns 2 --size 64x64 -o "$WORK/grid.png" >/dev/null || fail "grid sheet failed"
[ "$(png_size "$WORK/grid.png")" = "128x128" ] || fail "grid size: $(png_size "$WORK/grid.png")"

# Straight from a glTF source, with the skeleton and a heatmap.
"$CONTENTC" contact-sheet "$SRC/tests/data/three_joint.gltf" --skeleton --heatmap Knee \
  --size 64x64 -o "$WORK/heat.png" >/dev/null || fail "source file sheet failed"
[ "$(png_size "$WORK/heat.png")" = "64x64" ] || fail "bind-only sheet size"

# Levels of detail: two frames, each at every level textured and then as regions -> 2 x 6 cells,
# here wrapped into rows of three; a close-up camera is accepted.
"$CONTENTC" contact-sheet "$WORK/three.model" --clip Bend --time 0 --time 0.5 --lod --columns 3 \
  --zoom 2 --focus-height 0.7 --size 48x40 -o "$WORK/lod.png" >"$WORK/out.txt" ||
  fail "level-of-detail sheet failed"
[ "$(png_size "$WORK/lod.png")" = "144x160" ] || fail "lod sheet size: $(png_size "$WORK/lod.png")"
grep -q "12 frames" "$WORK/out.txt" || fail "lod summary line: $(cat "$WORK/out.txt")"

# Bad arguments: non-zero exit, a message naming the problem, no PNG left behind.
check_error() {
  local want="$1"; shift
  rm -f "$WORK/bad.png"
  if "$CONTENTC" contact-sheet "$@" -o "$WORK/bad.png" 2>"$WORK/err.txt" >/dev/null; then
    fail "'$*' gave exit 0"
  fi
  grep -q -e "$want" "$WORK/err.txt" || fail "'$*': message lacks '$want': $(cat "$WORK/err.txt")"
  [ ! -e "$WORK/bad.png" ] || fail "'$*' left a PNG"
}
check_error "no clip 'Nope'" "$WORK/three.model" --clip Nope
check_error "no bone 'Nope'" "$WORK/three.model" --heatmap Nope
check_error "--frames" "$WORK/three.model" --clip Bend --frames 0
check_error "--size" "$WORK/three.model" --size 10x10
check_error "--zoom" "$WORK/three.model" --zoom 0.5
check_error "--focus-height" "$WORK/three.model" --focus-height 2
check_error "nothing.model" "$WORK/nothing.model"
echo "ok"
