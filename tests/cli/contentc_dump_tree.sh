#!/usr/bin/env bash
# contentc dump: the bone hierarchy as an indented tree in the text listing and nested in --json.
set -u
CONTENTC="$BIN/contentc"
rm -rf "$WORK" && mkdir -p "$WORK"
fail() { echo "FAIL: $*"; exit 1; }

"$CONTENTC" build "$SRC/tests/data/three_joint.gltf" -o "$WORK/three.model" || fail "build failed"
"$CONTENTC" dump "$WORK/three.model" >"$WORK/dump.txt" || fail "dump failed"
# The chain Rig > Hip > Knee > Ankle: two more spaces of indent per level, joints marked '*'.
sed -n '/^hierarchy:/,/^clips:/p' "$WORK/dump.txt" >"$WORK/tree.txt"
expected=$(printf '%s\n' "hierarchy:" "  - Rig" "    * Hip" "      * Knee" "        * Ankle" "clips: 1")
[ "$(cat "$WORK/tree.txt")" = "$expected" ] || fail "tree differs:
$(cat "$WORK/tree.txt")"

"$CONTENTC" dump "$WORK/three.model" --json >"$WORK/dump.json" || fail "json dump failed"
python3 - "$WORK/dump.json" <<'PY' || fail "json hierarchy"
import json, sys
d = json.load(open(sys.argv[1]))
roots = d["hierarchy"]
assert len(roots) == 1 and roots[0]["name"] == "Rig" and roots[0]["joint"] is False, roots
chain, node = [], roots[0]
while True:
    chain.append((node["name"], node["index"]))
    if not node["children"]:
        break
    assert len(node["children"]) == 1
    node = node["children"][0]
assert chain == [("Rig", 0), ("Hip", 1), ("Knee", 2), ("Ankle", 3)], chain
assert [b["name"] for b in d["bones"]] == ["Rig", "Hip", "Knee", "Ankle"]  # flat list kept
PY

# A branching skeleton: the hero's tree has both legs under the hips and both arms under the chest.
if [ -f "$CONTENT/hero.model" ]; then
  "$CONTENTC" dump "$CONTENT/hero.model" >"$WORK/hero.txt" || fail "hero dump failed"
  grep -q '^  \* hips$' "$WORK/hero.txt" || fail "hips is not the hero's root"
  grep -q '^      \* chest$' "$WORK/hero.txt" || fail "chest is not two levels under hips"
  grep -q '^    \* upper_leg_l$' "$WORK/hero.txt" || fail "upper_leg_l is not a child of hips"
  grep -q '^          \* upper_arm_r$' "$WORK/hero.txt" || fail "upper_arm_r depth"
  "$CONTENTC" dump "$CONTENT/hero.model" --json >"$WORK/hero.json" || fail "hero json failed"
  python3 - "$WORK/hero.json" <<'PY' || fail "hero json hierarchy"
import json, sys
d = json.load(open(sys.argv[1]))
def count(n): return 1 + sum(count(c) for c in n["children"])
assert sum(count(r) for r in d["hierarchy"]) == len(d["bones"])
hips = d["hierarchy"][0]
assert hips["name"] == "hips"
assert sorted(c["name"] for c in hips["children"]) == ["spine", "upper_leg_l", "upper_leg_r"], hips["children"]
PY
fi
echo "ok"
