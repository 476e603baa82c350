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

[[ -f "$ASSETS/robot.glb" ]] || { echo "shared test assets not found in $ASSETS"; exit 77; }
check "$ASSETS/robot.glb" --clip Robot_Walking
check "$ASSETS/robot.glb" --clip Robot_Dance
check "$ASSETS/greenman.glb" --clip 2_move
check "$ASSETS/girl.glb" --clip RunTrack
check "$ASSETS/rigged_figure.glb"  # a single unnamed clip: --clip may be left out

# A compiled file gives the same report as its source, to its quantised keys' error: every number
# within 5e-5 of the largest number in the report (about the model's size).
"$BIN/contentc" build "$ASSETS/greenman.glb" -o greenman.model
"$BIN/contentc" pose greenman.model --clip 2_move --time 0 --time 0.37 --time 0.81 > compiled.json
python3 - compiled.json greenman.glb.json <<'PY' || fail "the compiled .model poses differently from its .glb"
import json, sys
def numbers(node):
    if isinstance(node, dict):
        for key in sorted(node):
            yield from numbers(node[key])
    elif isinstance(node, list):
        for item in node:
            yield from numbers(item)
    elif isinstance(node, (int, float)) and not isinstance(node, bool):
        yield float(node)
    else:
        yield node
a, b = (list(numbers(json.load(open(f)))) for f in sys.argv[1:3])
if len(a) != len(b):
    sys.exit("the reports differ in shape")
scale = max([abs(x) for x in b if isinstance(x, float)] + [1.0])
worst = max([abs(x - y) for x, y in zip(a, b) if isinstance(x, float)] + [0.0])
if any(x != y for x, y in zip(a, b) if not isinstance(x, float)) or worst > 5e-5 * scale:
    sys.exit("worst difference %.3g against a tolerance of %.3g" % (worst, 5e-5 * scale))
print("compiled against source: worst difference %.3g (scale %.3g)" % (worst, scale))
PY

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
