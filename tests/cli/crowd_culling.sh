#!/usr/bin/env bash
# Culling: props and crowd members outside a pass's frustum are skipped, and the picture is the
# same bytes as with --no-cull, facing the crowd and facing away from it; --stats says how many
# of each the last frame drew in the shadow pass and in the main pass.
set -euo pipefail
mkdir -p "$WORK" && cd "$WORK"
fail() { echo "FAIL: $*" >&2; exit 1; }

for view in away facing; do
  args=(--headless --frames 110 --size 320x180 --crowd 60)
  [[ $view == facing ]] && args+=(--input "E:0-1.75")  # orbit half a turn, toward the crowd
  "$BIN/walker" "${args[@]}" --screenshot "$view-cull.png" --stats "$view-cull.json" >/dev/null
  "$BIN/walker" "${args[@]}" --no-cull --screenshot "$view-all.png" --stats "$view-all.json" >/dev/null
  cmp -s "$view-cull.png" "$view-all.png" || fail "culling changed the picture ($view)"
done

python3 - <<'PY'
import json
def culling(name):
    return json.load(open(name))["culling"]
for view in ("away", "facing"):
    everything = culling(view + "-all.json")
    assert not everything["enabled"], everything
    assert everything["props_main"] == everything["props_shadow"] == everything["props"], everything
    assert everything["crowd_main"] == everything["crowd_shadow"] == 60, everything
away, facing = culling("away-cull.json"), culling("facing-cull.json")
for c in (away, facing):
    assert c["enabled"], c
    assert 0 < c["props_main"] < c["props"], c
    assert 0 < c["props_shadow"] < c["props"], c
# The crowd stands in rows behind the start: out of the player's view, but for the edge of the
# nearest row beside the camera, until the camera turns.
assert away["crowd_main"] < 10, away
assert facing["crowd_main"] > 30, facing
# The shadow map covers about 11 m around the hero: only the nearest rows cast into it.
assert 0 < facing["crowd_shadow"] < 60, facing
print("culling: away", away, "facing", facing)
PY
# Levels of detail: the same crowd with and without them differs only in the far members' shape.
"$BIN/walker" --headless --frames 10 --size 1280x720 --crowd 200 --spawn 0,0,180 \
  --screenshot lod.png --stats lod.json >/dev/null
"$BIN/walker" --headless --frames 10 --size 1280x720 --crowd 200 --spawn 0,0,180 --no-lod \
  --screenshot full.png --stats full.json >/dev/null
python3 - "$SRC" <<'PY'
import json, os, sys
sys.path.insert(0, os.path.join(sys.argv[1], "tests", "cli"))
from png_pixels import read_png
lod, full = json.load(open("lod.json"))["lod"], json.load(open("full.json"))["lod"]
assert lod["enabled"] and not full["enabled"], (lod, full)
assert full["crowd_main"][1:] == [0] * (len(full["crowd_main"]) - 1), full
assert sum(lod["crowd_main"]) == sum(full["crowd_main"]) > 100, (lod, full)
assert lod["crowd_main"][0] > 0 and lod["crowd_main"][-1] > 0, lod  # near ones full, far ones coarse
t = lod["triangles"]
assert t[0] > t[1] > t[2] > 0, t
_, _, a = read_png("lod.png")
_, _, b = read_png("full.png")
differ = sum(p != q for ra, rb in zip(a, b) for p, q in zip(ra, rb))
assert 0 < differ < 0.05 * 1280 * 720, differ
# The bottom third of the frame holds the hero and the nearest rows: drawn at full detail there.
near = sum(p != q for ra, rb in zip(a[480:], b[480:]) for p, q in zip(ra, rb))
assert near < 0.002 * 1280 * 240, near
print("lod:", lod, "pixels differing", differ, "in the near third", near)
PY
echo "crowd_culling: ok"
