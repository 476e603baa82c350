#!/usr/bin/env bash
# walker --crowd N headless: the crowd is drawn (the image changes with N), the run is
# reproducible, and --stats reports the crowd's size, threads and per-step update times.
set -euo pipefail
mkdir -p "$WORK" && cd "$WORK"
fail() { echo "FAIL: $*" >&2; exit 1; }

# Orbit the camera half a turn so the rows behind the start are in view.
args=(--headless --frames 60 --size 320x180 --input "E:0-1.75")
"$BIN/walker" "${args[@]}" --screenshot alone.png >/dev/null
"$BIN/walker" "${args[@]}" --crowd 30 --screenshot crowd_a.png --stats stats.json >/dev/null
"$BIN/walker" "${args[@]}" --crowd 30 --screenshot crowd_b.png >/dev/null
cmp -s crowd_a.png crowd_b.png || fail "two identical crowd runs gave different images"
cmp -s alone.png crowd_a.png && fail "the crowd did not change the image"

python3 - stats.json <<'PY'
import json, sys
crowd = json.load(open(sys.argv[1])).get("crowd")
assert crowd, "no crowd entry in --stats"
assert crowd["count"] == 30, crowd
assert crowd["threads"] == 2, crowd
assert crowd["update_ms"]["count"] == 60, crowd
assert 0 < crowd["update_ms"]["median"] < 1000, crowd
PY
echo "crowd_walker: ok"
