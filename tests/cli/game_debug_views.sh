#!/usr/bin/env bash
# The debug views are usable from the command line: each --view gives its own picture of the same
# posed frame, and a bad view or bone name is refused with a message.
set -euo pipefail
rm -rf "$WORK" && mkdir -p "$WORK" && cd "$WORK"
fail() { echo "FAIL: $*" >&2; exit 1; }
pose=(--headless --frames 10 --size 240x180 --clip walk --time 0.3)
"$BIN/walker" "${pose[@]}" --screenshot plain.png >/dev/null
for view in skeleton weights bind wireframe; do
  "$BIN/walker" "${pose[@]}" --view "$view" --bone upper_arm_l --screenshot "$view.png" >/dev/null
  ! cmp -s plain.png "$view.png" || fail "--view $view looks like the plain view"
done
! cmp -s skeleton.png weights.png || fail "skeleton and weights views are identical"
# The skeleton's bones are drawn (as quads, yellow over a dark edge), not only its joints; the
# weights view shows the heatmap's colour key (its top, weight 1, is viridis yellow).
python3 - skeleton.png weights.png plain.png <<'PY' || fail "skeleton lines or heatmap key missing"
import os, sys
sys.path.insert(0, os.path.join(os.environ["SRC"], "tests", "cli"))
from png_pixels import read_png
def load(path):
    return read_png(path)[2]
def near(p, rgb, tolerance=30):
    return all(abs(p[k] - rgb[k]) <= tolerance for k in range(3))
skeleton, weights, plain = (load(path) for path in sys.argv[1:4])
bones = sum(near(p, (255, 230, 51)) for row in skeleton for p in row)
assert bones > 150, "only %d bone-coloured pixels in the skeleton view" % bones
w = len(weights[0])
key = sum(near(p, (253, 231, 37)) for row in weights[-100:] for p in row[w - 40:])
assert key > 10, "no heatmap key in the weights view: %d key-top pixels" % key
PY
"$BIN/walker" "${pose[@]}" --view weights --bone head --screenshot head.png >/dev/null
! cmp -s weights.png head.png || fail "--bone does not change the heatmap"
set +e
message=$("$BIN/walker" "${pose[@]}" --view weights --bone no_such_bone 2>&1); code=$?
set -e
[[ $code -eq 1 ]] && grep -q "no_such_bone" <<<"$message" || fail "bad --bone: $code $message"
set +e
"$BIN/walker" --view xray >/dev/null 2>&1; code=$?
set -e
[[ $code -eq 2 ]] || fail "bad --view accepted (exit $code)"
echo "debug views ok"
