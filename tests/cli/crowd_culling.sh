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
echo "crowd_culling: ok"
