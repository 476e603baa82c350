#!/usr/bin/env bash
# The chapter's own formats through Assimp: contentc builds .X and .fbx sources, dump names the
# importer, broken input is a clear error, and walker plays an .X and an .fbx file headless.
set -euo pipefail
mkdir -p "$WORK" && cd "$WORK"
fail() { echo "FAIL: $*" >&2; exit 1; }
MODELS=/usr/share/assimp/models
[[ -f "$MODELS/X/Testwuson.X" && -f "$MODELS/FBX/huesitos.fbx" ]] ||
  { echo "SKIP: Assimp test models not found at $MODELS (install assimp-testmodels)"; exit 77; }

"$BIN/contentc" build "$MODELS/X/Testwuson.X" -o wuson.model 2>build.txt || fail "X build failed"
"$BIN/contentc" dump wuson.model >dump.txt || fail "dump failed"
grep -q '^importer: assimp$' dump.txt || fail "dump does not name the assimp importer"
grep -q 'Wuson_Run' dump.txt || fail "dump lacks the Wuson_Run clip"
"$BIN/contentc" dump wuson.model --json | python3 -c 'import json,sys; d=json.load(sys.stdin); assert d["importer"]=="assimp" and len(d["clips"])==3, d["importer"]' ||
  fail "json dump is wrong"
"$BIN/contentc" build "$SRC/tests/data/three_joint.gltf" -o three.model
"$BIN/contentc" dump three.model | grep -q '^importer: gltf$' || fail "dump does not name the gltf importer"

head -c 2000 "$MODELS/FBX/huesitos.fbx" >cut.fbx
if "$BIN/contentc" build cut.fbx -o cut.model 2>err.txt; then fail "truncated fbx gave exit 0"; fi
grep -q 'cut.fbx' err.txt || fail "error does not name the file: $(cat err.txt)"
[[ ! -e cut.model ]] || fail "a failed build left an output file"
echo "solid junk" >junk.obj
if "$BIN/contentc" build junk.obj -o junk.model 2>err.txt; then fail "unsupported extension gave exit 0"; fi
grep -q '\.fbx' err.txt || fail "error does not list the supported formats: $(cat err.txt)"

for model in "$MODELS/X/Testwuson.X" "$MODELS/FBX/huesitos.fbx"; do
  name=$(basename "$model")
  "$BIN/walker" --headless --size 128x96 --frames 30 --model "$model" --screenshot "$name.png" \
    --stats "$name.json" >/dev/null 2>"$name.err" || fail "walker failed on $name: $(cat "$name.err")"
  [[ -s "$name.png" ]] || fail "walker wrote no screenshot for $name"
  "$BIN/contentc" build "$model" -o "$name.model" 2>/dev/null
  "$BIN/contentc" dump "$name.model" --json >"$name.dump.json"
  # The heaviest playing clip must be one of the file's own clips.
  python3 -c 'import json,sys; s=json.load(open(sys.argv[1])); d=json.load(open(sys.argv[2]))
playing=max(s["clips"], key=lambda c: c["weight"])["name"]
assert playing in [c["name"] for c in d["clips"]], playing' "$name.json" "$name.dump.json" ||
    fail "walker does not play a clip of $name"
done
echo "ok"
