#!/usr/bin/env bash
# The windowed backend: walker opens a real GLFW window (under a virtual X server here), runs,
# and writes a screenshot of the drawable size it asked for. Multisampling is chosen per renderer:
# none by default on a software renderer (this one), and --msaa 4 draws into a multisampled target
# that is resolved into the window, so its screenshot has smoothed edges the default one lacks.
set -euo pipefail
command -v xvfb-run >/dev/null || { echo "SKIP: xvfb-run not installed"; exit 77; }
mkdir -p "$WORK" && cd "$WORK"
fail() { echo "FAIL: $*" >&2; exit 1; }
run() { xvfb-run -a -s "-screen 0 1280x720x24" "$BIN/walker" --frames 30 --size 640x360 --no-vsync "$@" >/dev/null; }
run --screenshot window.png --stats window.json
od -An -tx1 -j16 -N8 window.png | tr -d ' \n' | grep -q '^0000028000000168$' || fail "window size"
run --msaa 4 --screenshot msaa.png --stats msaa.json
od -An -tx1 -j16 -N8 msaa.png | tr -d ' \n' | grep -q '^0000028000000168$' || fail "msaa window size"
python3 - "$SRC" <<'PY'
import json, os, sys
sys.path.insert(0, os.path.join(sys.argv[1], "tests", "cli"))
from png_pixels import read_png
plain, msaa = json.load(open("window.json"))["renderer"], json.load(open("msaa.json"))["renderer"]
assert plain["backend"] == "glfw", plain
if plain["software"]:
    assert plain["msaa_samples"] == 0, plain
else:
    assert plain["msaa_samples"] >= 2, plain
assert msaa["msaa_samples"] == 4, msaa
# Same scene, same steps: only the edges differ, and a resolved edge blends two colours, so the
# multisampled picture has more distinct colours.
_, _, a = read_png("window.png")
_, _, b = read_png("msaa.png")
differ = sum(p != q for ra, rb in zip(a, b) for p, q in zip(ra, rb))
assert 0 < differ < 0.2 * 640 * 360, differ
colours = lambda rows: len({p for row in rows for p in row})
assert colours(b) > colours(a), (colours(a), colours(b))
print("window ok:", plain["name"], "msaa", plain["msaa_samples"], "->", msaa["msaa_samples"],
      "pixels differing", differ)
PY
echo "window run ok"
