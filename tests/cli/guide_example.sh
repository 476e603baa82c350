#!/usr/bin/env bash
# docs/guide.md's generated figures are the output of their documented commands: the worked
# example of section 8 is exactly what `contentc pose --explain-vertex` prints for the committed
# two-bone model, its v' is the vertex the pose report's JSON gives and the one worked out here by
# hand, and the clip counts of section 2 are what `contentc dump` prints for the built hero.
# Regenerate both with tools/guide_figures.sh.
set -u
rm -rf "$WORK" && mkdir -p "$WORK" && cd "$WORK"
fail() { echo "FAIL: $*"; exit 1; }
command -v python3 >/dev/null || { echo "skip: no python3"; exit 77; }
model="$SRC/tests/data/two_bone.gltf"

# The block between the guide's markers, without its code fence.
block() {
  python3 - "$SRC/docs/guide.md" "$1" <<'PY'
import re, sys
text = open(sys.argv[1], encoding="utf-8").read()
m = re.search(r"<!-- generated: %s -->\n```\n(.*?)```\n<!-- end: %s -->" % (sys.argv[2], sys.argv[2]), text, re.S)
if not m:
    sys.exit("docs/guide.md has no generated block '%s'" % sys.argv[2])
sys.stdout.write(m.group(1))
PY
}

"$BIN/contentc" pose "$model" --clip Bend --time 1 --explain-vertex 3 >example.txt 2>err.txt ||
  fail "contentc pose --explain-vertex failed: $(cat err.txt)"
block example >guide_example.txt || fail "$(cat guide_example.txt)"
diff -u guide_example.txt example.txt >example.diff ||
  fail "the guide's worked example is not the command's output (run tools/guide_figures.sh): $(cat example.diff)"

"$BIN/contentc" pose "$model" --clip Bend --time 1 >pose.json || fail "contentc pose failed"
python3 - example.txt pose.json <<'PY' || fail "the worked example's v' is wrong"
import json, math, re, sys
text = open(sys.argv[1]).read()
v = [float(x) for x in re.search(r"^v' = M v = \(([^)]*)\)", text, re.M).group(1).split(",")]
json_v = json.load(open(sys.argv[2]))["poses"][0]["vertices"][3]
assert all(abs(a - b) < 6e-4 for a, b in zip(v, json_v)), (v, json_v)
# By hand: Upper turns 30 degrees about z at its joint (0, 1, 0); Lower's joint, one unit up the
# turned Upper, turns 90 degrees in all. Vertex (0.25, 2, 0) is 0.4 Upper, 0.6 Lower.
def rz(deg, p):
    c, s = math.cos(math.radians(deg)), math.sin(math.radians(deg))
    return (c * p[0] - s * p[1], s * p[0] + c * p[1])
up = rz(30, (0.25, 1.0)); up = (up[0], up[1] + 1.0)
joint = rz(30, (0.0, 1.0)); joint = (joint[0], joint[1] + 1.0)
lo = rz(90, (0.25, 0.0)); lo = (lo[0] + joint[0], lo[1] + joint[1])
want = (0.4 * up[0] + 0.6 * lo[0], 0.4 * up[1] + 0.6 * lo[1], 0.0)
assert all(abs(a - b) < 6e-4 for a, b in zip(v, want)), (v, want)
# Every weight printed is one the vertex has, and they sum to 1.
weights = [float(w) for w in re.findall(r"weight w = ([0-9.]+)", text)]
assert sorted(weights) == [0.4, 0.6], weights
PY

"$BIN/contentc" pose "$model" --clip Bend --time 1 --explain-vertex 6 >/dev/null 2>range.txt &&
  fail "an out-of-range vertex was accepted"
grep -q "out of range (6 vertices)" range.txt || fail "unclear range error: $(cat range.txt)"

if [ -f "$CONTENT/hero.model" ]; then
  { "$BIN/contentc" dump "$CONTENT/hero.model" | sed -n '/^clips:/,/^meshes:/p' | sed '$d'; } >clips.txt
  block clips >guide_clips.txt || fail "$(cat guide_clips.txt)"
  diff -u guide_clips.txt clips.txt >clips.diff ||
    fail "the guide's clip counts are not contentc dump's (run tools/guide_figures.sh): $(cat clips.diff)"
fi
echo "ok"
