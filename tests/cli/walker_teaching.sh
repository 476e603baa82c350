#!/usr/bin/env bash
# walker's teaching view (T): slow motion (M) scales the simulated time, single step (N) pauses and
# runs exactly one update per press, both do nothing while the view is off, and the view draws the
# snapped twin beside the character and the bone panel on the right.
set -u
rm -rf "$WORK" && mkdir -p "$WORK" && cd "$WORK"
fail() { echo "FAIL: $*"; exit 1; }
command -v python3 >/dev/null || { echo "skip: no python3"; exit 77; }

run() {  # run NAME FRAMES INPUT [more walker args]; a small frame where only the stats matter
  local name="$1" frames="$2" input="$3"; shift 3
  "$BIN/walker" --headless --size 160x90 --frames "$frames" --input "$input" \
    --stats "$name.json" "$@" >"$name.log" 2>&1 || fail "$name: walker failed: $(cat "$name.log")"
}
z() { python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["position"][2])' "$1.json"; }
near() { python3 -c 'import sys; a,b,t=map(float,sys.argv[1:]); sys.exit(0 if abs(a-b)<=t else 1)' "$@"; }
less() { python3 -c 'import sys; a,b=map(float,sys.argv[1:]); sys.exit(0 if a<b else 1)' "$@"; }

run normal 120 "W:0-2"
run slow 120 "T:0-0.05,M:0.1-0.15,W:0-2"
run ignored 120 "M:0.1-0.15,N:0.5-0.55,W:0-2"
# Half speed from 0.1 s on covers clearly less ground, but still moves.
less "$(z slow)" "$(python3 -c "print(0.75 * $(z normal))")" || fail "slow motion: $(z slow) vs $(z normal)"
less "$(python3 -c "print(0.4 * $(z normal))")" "$(z slow)" || fail "slow motion stopped: $(z slow)"
near "$(z ignored)" "$(z normal)" 1e-6 || fail "M/N acted with the view off: $(z ignored) vs $(z normal)"

# N at 1.0 s pauses and steps once: exactly the updates 0..60 run, like a 61-frame run; a second
# press at 1.5 s adds one more.
run step1 120 "T:0-0.05,N:1.0-1.05,W:0-2"
run frames61 61 "W:0-2"
near "$(z step1)" "$(z frames61)" 1e-6 || fail "one step: $(z step1) vs $(z frames61)"
run step2 120 "T:0-0.05,N:1.0-1.05,N:1.5-1.55,W:0-2"
run frames62 62 "W:0-2"
near "$(z step2)" "$(z frames62)" 1e-6 || fail "two steps: $(z step2) vs $(z frames62)"
less "$(z step1)" "$(z step2)" || fail "the second step did not move the character"

# Pictures: with the view on, the twin appears left of the character and the panel on the right.
run plain 60 "W:0-0.5" --size 480x270 --screenshot plain.png
run taught 60 "T:0-0.05,W:0-0.5" --size 480x270 --screenshot taught.png
# With the help open (F1) the teaching panel steps aside, so the two never overlap.
# --teach-keys thins the clips at load: the twin's pose changes (it holds sparse keys).
run thinned 60 "T:0-0.05,W:0-0.5" --size 480x270 --screenshot thinned.png --teach-keys 3
run helped 60 "F1:0-0.05,W:0-0.5" --size 480x270 --screenshot helped.png
run helped_taught 60 "T:0-0.05,F1:0-0.05,W:0-0.5" --size 480x270 --screenshot helped_taught.png
python3 - plain.png taught.png helped.png helped_taught.png thinned.png <<'PY' || fail "teaching view pictures"
import os, sys
sys.path.insert(0, os.path.join(os.environ["SRC"], "tests", "cli"))
from png_pixels import read_png
def load(path):
    width, height, rows = read_png(path)
    return width, height, 3, rows
w, h, ch, plain = load(sys.argv[1])
_, _, _, taught = load(sys.argv[2])
_, _, _, helped = load(sys.argv[3])
_, _, _, helped_taught = load(sys.argv[4])
_, _, _, thinned = load(sys.argv[5])
def changed(x0, x1, y0, y1, a=plain, b=taught):
    n = 0
    for y in range(y0, y1):
        for x in range(x0, x1):
            if sum(abs(a[y][x][k] - b[y][x][k]) for k in range(3)) > 40: n += 1
    return n
left, right = changed(0, w // 2 - 30, 0, h), changed(w - 150, w, 0, h // 2)
assert left > 300, "no twin drawn left of the character: %d pixels changed" % left
assert right > 2000, "no panel on the right: %d pixels changed" % right
help_shown = changed(w - 150, w, 0, h // 2, plain, helped)
assert help_shown > 2000, "no help panel on the right: %d pixels changed" % help_shown
overlap = changed(w - 150, w, 0, h // 2, helped, helped_taught)
assert overlap < 50, "the teaching panel is drawn over the help: %d pixels changed" % overlap
twin = changed(0, w // 2 - 30, 0, h, taught, thinned)
assert twin > 100, "--teach-keys left the snapped twin unchanged: %d pixels changed" % twin
# The panel is opaque: the same dark colour everywhere between its text, whatever is behind it.
panel = [taught[y][x] for y in range(h // 4, h // 2) for x in range(w - 60, w - 12)]
dark = sum(1 for p in panel if max(p) < 20)
assert dark > 0.5 * len(panel), "the panel is not an opaque dark background: %d of %d" % (dark, len(panel))
PY
"$BIN/walker" --headless --frames 1 --teach-keys 1 >bad.log 2>&1 && fail "--teach-keys 1 was accepted"
grep -q "bad --teach-keys '1'" bad.log || fail "unclear --teach-keys error: $(cat bad.log)"
echo "ok"
