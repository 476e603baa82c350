#!/usr/bin/env bash
# walker --model SOURCE compiles the source once into the model cache and loads the compiled file
# on later runs; a changed source gets a new entry, a damaged entry is compiled again with a warning
# naming it, --no-cache and an unusable cache folder compile in memory.
set -euo pipefail
mkdir -p "$WORK" && cd "$WORK"
fail() { echo "FAIL: $*" >&2; exit 1; }
export WALKER_CACHE_DIR="$WORK/cache"
rm -rf cache ./*.gltf ./*.json
cp "$SRC/tests/data/two_bone.gltf" figure.gltf
run() { "$BIN/walker" --headless --size 96x54 --frames 3 --model "$@" 2>&1; }

first=$(run figure.gltf --stats first.json)
grep -q "compiled into $WORK/cache/figure-[0-9a-f]\{8\}\.model" <<<"$first" || fail "first run: $first"
entry=$(ls cache/figure-*.model)
second=$(run figure.gltf --stats second.json)
grep -q "loaded the compiled $WORK/$entry" <<<"$second" || fail "second run: $second"
python3 - <<'PY'
import json
a, b = json.load(open("first.json")), json.load(open("second.json"))
for key in ("position", "bones", "clips"):
    if key in a:
        assert a[key] == b[key], (key, a[key], b[key])
PY
"$BIN/contentc" dump "$entry" >/dev/null || fail "the cache entry is not a readable compiled file"

# A changed source is a new entry; the old one stays (another run may still be loading it).
sed -i 's/"asset"/ "asset"/' figure.gltf
third=$(run figure.gltf)
grep -q "compiled into" <<<"$third" || fail "a changed source was not compiled again: $third"
[[ $(ls cache/figure-*.model | wc -l) -eq 2 ]] || fail "expected two entries: $(ls cache)"

# A damaged entry is compiled again, with a warning that names it.
newest=$(ls -t cache/figure-*.model | head -n 1)
head -c 40 "$newest" >cut && mv cut "$newest"
fourth=$(run figure.gltf)
grep -q "warning: $WORK/$newest: .*compiling it again" <<<"$fourth" || fail "damaged entry: $fourth"
grep -q "compiled into $WORK/$newest" <<<"$fourth" || fail "damaged entry not rebuilt: $fourth"
"$BIN/contentc" dump "$newest" >/dev/null || fail "the rebuilt entry does not read"

# --no-cache and an unusable cache folder compile in memory and write nothing.
rm -rf cache
nocache=$(run figure.gltf --no-cache)
grep -q "compiled into\|loaded the compiled" <<<"$nocache" && fail "--no-cache used the cache: $nocache"
[[ ! -e cache ]] || fail "--no-cache wrote a cache"
touch not-a-folder
WALKER_CACHE_DIR="$WORK/not-a-folder/cache" run figure.gltf >/dev/null || fail "an unusable cache folder failed the run"
echo "model cache ok"
