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
