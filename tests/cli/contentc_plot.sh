#!/usr/bin/env bash
# contentc plot: one bone's angle over a clip as a PNG, interpolated (blue) against the chapter's
# snapped steps (orange), keys marked, and with --teach-keys the authored curve in grey. On the
# two-bone model the angles are known: Lower turns 0 to 60 degrees about z, Upper 0 to 30.
set -u
rm -rf "$WORK" && mkdir -p "$WORK" && cd "$WORK"
fail() { echo "FAIL: $*"; exit 1; }
command -v python3 >/dev/null || { echo "skip: no python3"; exit 77; }
model="$SRC/tests/data/two_bone.gltf"

"$BIN/contentc" plot "$model" --clip Bend --bone Lower -o lower.png >lower.txt 2>&1 ||
  fail "plot failed: $(cat lower.txt)"
grep -q "Lower about z, 2 keys, 0.0 to 60.0 degrees" lower.txt || fail "Lower's angles: $(cat lower.txt)"
"$BIN/contentc" plot "$model" --clip Bend --bone Upper --teach-keys 3 --size 400x200 -o upper.png \
  >upper.txt 2>&1 || fail "plot --teach-keys failed: $(cat upper.txt)"
grep -q "Upper about z, 3 keys, 0.0 to 30.0 degrees" upper.txt || fail "Upper's angles: $(cat upper.txt)"

# The hero's 31-key walk thinned to 5: the authored curve shows in grey beside the thinned one.
hero=none
if [ -f "$CONTENT/hero.model" ]; then
  "$BIN/contentc" plot "$CONTENT/hero.model" --clip walk --bone upper_leg_l --teach-keys 5 -o hero.png \
    >hero.txt 2>&1 || fail "plot of the hero failed: $(cat hero.txt)"
  hero=hero.png
fi
python3 - lower.png upper.png "$hero" <<'PY' || fail "plot pictures"
import os, sys
sys.path.insert(0, os.path.join(os.environ["SRC"], "tests", "cli"))
from png_pixels import read_png
def load(path):
    width, height, rows = read_png(path)
    return width, height, [p for row in rows for p in row]
def count(pixels, rgb):
    return sum(1 for p in pixels if all(abs(p[k] - rgb[k]) < 12 for k in range(3)))
w, h, lower = load(sys.argv[1])
assert (w, h) == (900, 400), (w, h)
blue, orange, grey = (0, 114, 178), (230, 159, 0), (158, 158, 158)
assert count(lower, blue) > 800, "no interpolated curve"
assert count(lower, orange) > 800, "no snapped steps"
assert count(lower, grey) < 50, "an authored curve without --teach-keys"
w, h, upper = load(sys.argv[2])
assert (w, h) == (400, 200), (w, h)
if sys.argv[3] != "none":
    w, h, hero = load(sys.argv[3])
    assert count(hero, grey) > 300, "no authored curve with --teach-keys"
    assert count(hero, orange) > 800 and count(hero, blue) > 800, "no curve or steps for the hero"
PY

"$BIN/contentc" plot "$model" --clip Bend --bone Nobody -o x.png 2>err.txt && fail "unknown bone accepted"
grep -q "no bone 'Nobody'" err.txt || fail "unclear error: $(cat err.txt)"
"$BIN/contentc" plot "$model" --clip Bend --bone Lower --teach-keys 1 -o x.png 2>err.txt &&
  fail "--teach-keys 1 accepted"
grep -q "teach-keys" err.txt || fail "unclear error: $(cat err.txt)"
[ -e x.png ] && fail "a failed plot wrote a file"
echo "ok"
