#!/usr/bin/env bash
# contentc pose against an independent glTF evaluator (pose_reference.py, pure Python): joint
# matrices and skinned vertices of real exported files at several times, from the .glb and from a
# compiled .model, plus clear errors for bad arguments. Skips without python3 or the shared assets.
set -euo pipefail
command -v python3 >/dev/null || { echo "python3 not found"; exit 77; }
mkdir -p "$WORK" && cd "$WORK"
fail() { echo "FAIL: $*" >&2; exit 1; }
check() {  # PATH CLIP-ARGS... : pose at three times and compare
  local path=$1 file; file=$(basename "$1"); shift
  "$BIN/contentc" pose "$path" "$@" --time 0 --time 0.37 --time 0.81 > "$file.json" ||
    fail "contentc pose $file $*"
  python3 "$SRC/tests/cli/pose_reference.py" "$path" "$file.json" || fail "$file $*: pose differs"
}

# Rotation keys 30 and 60 degrees apart, a second long: the sampler must follow slerp.
check "$SRC/tests/data/two_bone.gltf" --clip Bend
# A Step translation, a skinned node's own transform (ignored, as glTF says) and weights that do
# not sum to 1 (normalised, as three.js's loader does).
check "$SRC/tests/data/three_joint.gltf" --clip Bend

[[ -f "$ASSETS/robot.glb" ]] || { echo "shared test assets not found in $ASSETS"; exit 77; }
check "$ASSETS/robot.glb" --clip Robot_Walking
check "$ASSETS/robot.glb" --clip Robot_Dance
check "$ASSETS/greenman.glb" --clip 2_move
check "$ASSETS/girl.glb" --clip RunTrack
check "$ASSETS/rigged_figure.glb"  # a single unnamed clip: --clip may be left out

# A compiled file (its vertices and keys quantised) poses as its source, within the same budget;
# built in the source's vertex order, since the reference matches vertices by index.
"$BIN/contentc" build "$ASSETS/greenman.glb" -o greenman.model --source-vertex-order
"$BIN/contentc" pose greenman.model --clip 2_move --time 0 --time 0.37 --time 0.81 > compiled.json
python3 "$SRC/tests/cli/pose_reference.py" "$ASSETS/greenman.glb" compiled.json ||
  fail "the compiled .model poses differently from its .glb"

# Bad arguments fail with a message naming the problem.
if "$BIN/contentc" pose "$ASSETS/robot.glb" --clip NoSuchClip --time 0 > /dev/null 2> err.txt; then
  fail "an unknown clip was accepted"
fi
grep -q "NoSuchClip" err.txt || fail "the unknown-clip message does not name the clip: $(cat err.txt)"
grep -q "Robot_Walking" err.txt || fail "the unknown-clip message does not list the clips"
if "$BIN/contentc" pose "$ASSETS/robot.glb" --clip Robot_Walking --time x > /dev/null 2>&1; then
  fail "a non-numeric time was accepted"
fi
if "$BIN/contentc" pose missing.glb --clip A --time 0 > /dev/null 2> err.txt; then
  fail "a missing file was accepted"
fi
grep -q "missing.glb" err.txt || fail "the missing-file message does not name the file"
echo "contentc pose: all checks passed"
