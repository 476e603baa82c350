#!/usr/bin/env bash
# contentc build: success on a good source; on failure a non-zero exit, a message naming the file
# and the problem, no output left behind, and the last good output kept.
set -u
CONTENTC="$BIN/contentc"
rm -rf "$WORK" && mkdir -p "$WORK"
fail() { echo "FAIL: $*"; exit 1; }

"$CONTENTC" build "$SRC/tests/data/three_joint.gltf" -o "$WORK/out/three.model" || fail "good source did not build"
[ -s "$WORK/out/three.model" ] || fail "no output written"
cp "$WORK/out/three.model" "$WORK/good.model"

# A source that does not exist.
if "$CONTENTC" build "$WORK/missing.glb" -o "$WORK/missing.model" 2>"$WORK/err.txt"; then fail "missing source gave exit 0"; fi
grep -q "missing.glb" "$WORK/err.txt" || fail "error does not name the file: $(cat "$WORK/err.txt")"
[ ! -e "$WORK/missing.model" ] || fail "output left behind for a missing source"

# A corrupt source over an existing good output: the output must stay as it was.
printf '{"asset":{"version":"2.0"},"nodes":[{"children":[0]}]}' >"$WORK/bad.gltf"
cp "$WORK/good.model" "$WORK/out/bad.model"
if "$CONTENTC" build "$WORK/bad.gltf" -o "$WORK/out/bad.model" 2>"$WORK/err.txt"; then fail "corrupt source gave exit 0"; fi
grep -q "bad.gltf" "$WORK/err.txt" || fail "error does not name the file: $(cat "$WORK/err.txt")"
cmp -s "$WORK/good.model" "$WORK/out/bad.model" || fail "a failed build changed the previous output"
if ls "$WORK/out" | grep -q tmp; then fail "temporary file left behind: $(ls "$WORK/out")"; fi

# A truncated binary glTF.
if [ -f "$ASSETS/greenman_hat.glb" ]; then
  head -c 5000 "$ASSETS/greenman_hat.glb" >"$WORK/cut.glb"
  if "$CONTENTC" build "$WORK/cut.glb" -o "$WORK/cut.model" 2>"$WORK/err.txt"; then fail "truncated glb gave exit 0"; fi
  grep -q "cut.glb" "$WORK/err.txt" || fail "error does not name the file"
  [ ! -e "$WORK/cut.model" ] || fail "output left behind for a truncated glb"
fi

# Key reduction: --key-tolerance 0 keeps every key, the default drops some of robot's, a bad value
# is refused by name.
if [ -f "$ASSETS/robot.glb" ]; then
  "$CONTENTC" build "$ASSETS/robot.glb" -o "$WORK/robot.model" || fail "robot did not build"
  "$CONTENTC" build "$ASSETS/robot.glb" -o "$WORK/robot_full.model" --key-tolerance 0 ||
    fail "--key-tolerance 0 did not build"
  keys() { "$CONTENTC" dump "$1" | awk '/ track keys$/ {s += $(NF-2)} END {print s + 0}'; }
  full=$(keys "$WORK/robot_full.model")
  reduced=$(keys "$WORK/robot.model")
  [ "$full" -gt 0 ] && [ "$reduced" -gt 0 ] && [ "$reduced" -lt "$full" ] ||
    fail "key counts: $reduced reduced, $full with every key"
fi
if "$CONTENTC" build "$SRC/tests/data/three_joint.gltf" -o "$WORK/k.model" --key-tolerance -1 \
  2>"$WORK/err.txt"; then fail "a negative key tolerance was accepted"; fi
grep -q -- "--key-tolerance" "$WORK/err.txt" || fail "error does not name the option: $(cat "$WORK/err.txt")"

# --mesh-codecs: the dense seed's mesh streams are codec-encoded (vertex encoding 1, index
# encoding 2) and the file is smaller, with the same contents; --source-vertex-order changes the
# vertex order only, and not the counts.
python3 "$SRC/tests/fuzz/make_corpus.py" "$SRC" "$WORK/seeds" || fail "make_corpus.py failed"
dense="$WORK/seeds/dense.gltf"
"$CONTENTC" build "$dense" -o "$WORK/plain.model" || fail "dense.gltf did not build"
"$CONTENTC" build "$dense" -o "$WORK/codecs.model" --mesh-codecs || fail "--mesh-codecs did not build"
"$CONTENTC" build "$dense" -o "$WORK/source.model" --source-vertex-order ||
  fail "--source-vertex-order did not build"
encodings() {
  python3 - "$1" <<'PY'
import struct, sys
data = open(sys.argv[1], "rb").read()
at = 16
for _ in range(struct.unpack_from("<H", data, 14)[0]):
    length = struct.unpack_from("<I", data, at + 8)[0]
    if data[at:at + 4] == b"MESH":
        mesh = at + 16
        stream = struct.unpack_from("<I", data, mesh + 72)[0]
        print(data[mesh + 30], data[mesh + 76 + stream + 4])
    at += 16 + length
PY
}
[ "$(encodings "$WORK/plain.model")" = "0 0" ] || fail "plain build encodings: $(encodings "$WORK/plain.model")"
[ "$(encodings "$WORK/codecs.model")" = "1 2" ] ||
  fail "--mesh-codecs encodings: $(encodings "$WORK/codecs.model")"
[ "$(stat -c %s "$WORK/codecs.model")" -lt "$(stat -c %s "$WORK/plain.model")" ] ||
  fail "--mesh-codecs did not make the file smaller"
"$CONTENTC" dump "$WORK/plain.model" >"$WORK/plain.txt"
"$CONTENTC" dump "$WORK/codecs.model" >"$WORK/codecs.txt"
"$CONTENTC" dump "$WORK/source.model" >"$WORK/source.txt"
cmp -s "$WORK/plain.txt" "$WORK/codecs.txt" || fail "--mesh-codecs changed what the file holds"
cmp -s "$WORK/plain.txt" "$WORK/source.txt" || fail "--source-vertex-order changed the counts"
cmp -s "$WORK/plain.model" "$WORK/source.model" && fail "--source-vertex-order changed nothing"

# Usage errors.
"$CONTENTC" build "$SRC/tests/data/three_joint.gltf" 2>/dev/null && fail "missing -o accepted"
"$CONTENTC" frobnicate 2>/dev/null && fail "unknown command accepted"
echo "ok"
