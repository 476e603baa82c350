#!/usr/bin/env bash
# contentc dump: text and --json listings of a compiled file, and a clear error for a bad file.
set -u
CONTENTC="$BIN/contentc"
rm -rf "$WORK" && mkdir -p "$WORK"
fail() { echo "FAIL: $*"; exit 1; }

"$CONTENTC" build "$SRC/tests/data/three_joint.gltf" -o "$WORK/three.model" || fail "build failed"
"$CONTENTC" dump "$WORK/three.model" >"$WORK/dump.txt" || fail "dump failed"
for word in "bones: 4" "Knee" "Bend" "4 keyframes" "material 'Skin'" "materials: 1"; do
  grep -q "$word" "$WORK/dump.txt" || fail "text dump lacks '$word'"
done

"$CONTENTC" dump "$WORK/three.model" --json >"$WORK/dump.json" || fail "json dump failed"
if ! command -v python3 >/dev/null; then
  grep -q '"joint_count": 3' "$WORK/dump.json" || fail "json dump content"
else
python3 - "$WORK/dump.json" <<'PY' || fail "json dump content"
import json, sys
d = json.load(open(sys.argv[1]))
assert [b["name"] for b in d["bones"]] == ["Rig", "Hip", "Knee", "Ankle"], d["bones"]
assert [b["parent"] for b in d["bones"]] == [-1, 0, 1, 2]
assert d["joint_count"] == 3
clip = d["clips"][0]
assert clip["name"] == "Bend" and abs(clip["duration"] - 1.0) < 1e-6 and clip["keyframes"] == 4, clip
assert d["meshes"][0]["vertices"] == 4 and d["meshes"][0]["indices"] == 6
assert d["meshes"][0]["material"] == "Skin"
assert d["materials"][0]["name"] == "Skin"
PY
fi

# A corrupt compiled file: non-zero exit and a message naming the file and a byte offset.
cp "$WORK/three.model" "$WORK/corrupt.model"
printf '\x00\x00\x00\x00' | dd of="$WORK/corrupt.model" bs=1 seek=40 conv=notrunc status=none
if "$CONTENTC" dump "$WORK/corrupt.model" 2>"$WORK/err.txt"; then fail "corrupt file gave exit 0"; fi
grep -q "corrupt.model" "$WORK/err.txt" || fail "error does not name the file"
grep -q "at byte" "$WORK/err.txt" || fail "error has no byte offset: $(cat "$WORK/err.txt")"
if "$CONTENTC" dump "$WORK/nothing.model" 2>/dev/null; then fail "missing file gave exit 0"; fi
echo "ok"
