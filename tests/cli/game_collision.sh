#!/usr/bin/env bash
# The hero collides with the world, checked from outside the game: `walker --world-json` lists the
# colliders, scripted runs with --spawn write their path with --trace, and this script measures
# the capsule's penetration into every collider along each path itself, not only through the
# game's own max_penetration. Runs: running head-on into a pillar at 60 Hz and with 0.25 s steps
# (no tunnelling), walking almost along a crate's face (sliding past it, no sticking), a spawn
# inside a pillar (moved out, with a warning), a heading of 90 degrees (W walks along +X), bad
# --spawn values, and the ground to climb: walking up the steps onto the landing without leaving
# the ground, walking down the ramp on its surface, and a running jump onto a crate's top; the
# gems on the landing and the crate are taken, and R restarts the round.
set -euo pipefail
rm -rf "$WORK" && mkdir -p "$WORK"
fail() { echo "FAIL: $*"; exit 1; }
command -v python3 >/dev/null || { echo "skip: no python3"; exit 77; }
walker=("$BIN/walker" --headless --size 160x90)

"$BIN/walker" --world-json "$WORK/world.json" >/dev/null
run() { # NAME SPAWN INPUT FRAMES [extra flags]
  local name=$1 spawn=$2 input=$3 frames=$4
  shift 4
  "${walker[@]}" --spawn "$spawn" --input "$input" --frames "$frames" --trace "$WORK/$name.csv" \
    --stats "$WORK/$name.json" "$@" >"$WORK/$name.out" 2>"$WORK/$name.err" ||
    fail "$name: walker failed: $(cat "$WORK/$name.err")"
}
run pillar 4.5,3,0 "W:0-3,Shift:0-3" 180
run pillar_quarter 4.5,3,0 "W:0-3,Shift:0-3" 12 --dt 0.25
run crates -1,3,80 "W:0-6" 360
run inside 4.5,11,0 "W:0-0.1" 6
run east 0,-8,90 "W:0-1" 60
run stairs -9,-3.5,0 "W:0-3.6" 216
run ramp -9,1,0 "W:0-5" 300
run crate -6.2,-2,0 "W:0-0.8,Shift:0-0.8,Space:0.33-0.36" 120
run restart -6.2,-2,0 "W:0-0.8,Shift:0-0.8,Space:0.33-0.36,R:1.8-1.85" 120
grep -q "warning: --spawn 4.50,11.00 is inside a collider" "$WORK/inside.err" ||
  fail "a spawn inside a pillar gave no warning: $(cat "$WORK/inside.err")"
for bad in "1" "1,2,3,4" "a,b" "1,nan" "1,2,"; do
  if "$BIN/walker" --headless --frames 1 --spawn "$bad" >/dev/null 2>"$WORK/bad.err"; then
    fail "--spawn '$bad' was accepted"
  fi
  grep -q "bad --spawn" "$WORK/bad.err" || fail "--spawn '$bad': unclear error: $(cat "$WORK/bad.err")"
done

python3 - "$WORK" <<'PY'
import csv, json, math, sys

work = sys.argv[1]
world = json.load(open(f"{work}/world.json"))
colliders = world["colliders"]
kinds = {c["kind"] for c in colliders}
assert kinds == {"pillar", "crate", "trunk", "rock", "step", "ramp", "boundary"}, kinds
assert {c["shape"] for c in colliders} == {"box", "sphere"}
for c in colliders:
    assert len(c["center"]) == 3
    box_keys = "size" in c and "yaw_deg" in c and "pitch_deg" in c
    assert ("radius" in c) if c["shape"] == "sphere" else box_keys, c
gems = [g["position"] for g in world["collectibles"]]
assert len(gems) == 8 and all(len(g) == 3 for g in gems), gems
boundary = [c for c in colliders if c["kind"] == "boundary"]
assert len(boundary) == 1 and boundary[0]["inside"], boundary
solids = [c for c in colliders if c["kind"] != "boundary"]
assert sum(c["kind"] == "crate" for c in solids) == 7
assert sum(c["kind"] == "pillar" for c in solids) == 24  # 12 shafts and their caps
assert sum(c["kind"] == "step" for c in solids) == 6  # five steps and the landing
ramps = [c for c in solids if c["kind"] == "ramp"]
assert len(ramps) == 1 and 5 < ramps[0]["pitch_deg"] < 30, ramps

def penetration(c, x, y, z, r, h):
    """How far the upright capsule (feet at x, y, z) reaches into collider c, in metres."""
    bottom, top = y + r, max(y + r, y + h - r)
    cx, cy, cz = c["center"]
    if c["shape"] == "sphere":
        ny = min(max(cy, bottom), top)
        d = math.dist((x, ny, z), (cx, cy, cz))
        return r + c["radius"] - d
    yaw = math.radians(c["yaw_deg"])
    dx, dz = x - cx, z - cz
    lx = math.cos(yaw) * dx - math.sin(yaw) * dz  # into the box's frame
    lz = math.sin(yaw) * dx + math.cos(yaw) * dz
    hx, hy, hz = (s / 2 for s in c["size"])
    if c["pitch_deg"] != 0:
        # A tilted box (the ramp): the signed distance from points along the capsule's axis, in
        # the box's own frame (a positive pitch lowers its +Z end).
        p = math.radians(c["pitch_deg"])
        nearest = 1e9
        for i in range(201):
            ly = bottom + (top - bottom) * i / 200 - cy
            oy, oz = ly * math.cos(p) + lz * math.sin(p), lz * math.cos(p) - ly * math.sin(p)
            q = (abs(lx) - hx, abs(oy) - hy, abs(oz) - hz)
            outside = math.sqrt(sum(max(v, 0.0) ** 2 for v in q))
            nearest = min(nearest, outside + min(max(q), 0.0))
        return r - nearest
    gx = max(abs(lx) - hx, 0.0)
    gz = max(abs(lz) - hz, 0.0)
    gy = max(cy - hy - top, bottom - (cy + hy), 0.0)
    d = math.sqrt(gx * gx + gy * gy + gz * gz)
    if d > 0:
        return r - d
    return r + min(hx - abs(lx), hz - abs(lz))  # the axis is inside the box

half = boundary[0]["size"][0] / 2
def deepest(name):
    stats = json.load(open(f"{work}/{name}.json"))
    r, h = stats["capsule"]["radius"], stats["capsule"]["height"]
    assert 0.25 <= r <= 0.35 and 1.5 <= h <= 2.1, stats["capsule"]
    rows = list(csv.DictReader(open(f"{work}/{name}.csv")))
    assert rows and list(rows[0]) == ["step", "time", "x", "y", "z", "heading_deg", "grounded"]
    worst = 0.0
    for row in rows:
        x, y, z = float(row["x"]), float(row["y"]), float(row["z"])
        worst = max([worst] + [penetration(c, x, y, z, r, h) for c in solids])
        worst = max(worst, abs(x) + r - half, abs(z) + r - half)
    assert stats["max_penetration"] <= 1e-3, (name, stats["max_penetration"])
    assert worst <= 1e-3, (name, worst)
    return rows, stats

rows, stats = deepest("pillar")
# Stopped by the pillar at z = 6 - 0.3 (its half width) - the capsule's radius.
assert abs(float(rows[-1]["z"]) - (6 - 0.3 - stats["capsule"]["radius"])) < 2e-3, rows[-1]
rows, _ = deepest("pillar_quarter")
assert len(rows) == 12 and max(float(r["z"]) for r in rows) < 6.0, rows[-1]
rows, stats = deepest("crates")
# Walking at 10 degrees off the crate's face, the hero slides along it and gets past.
xs = [float(r["x"]) for r in rows]
assert max(xs[120:180]) - min(xs[120:180]) < 0.5, "no slide along the crate"
assert xs[-1] > 5.0, rows[-1]
rows, stats = deepest("inside")
assert math.dist((float(rows[0]["x"]), float(rows[0]["z"])), (4.5, 11)) > 0.55, rows[0]
rows, _ = deepest("east")
end = rows[-1]
assert float(end["x"]) > 0.8 and abs(float(end["z"]) + 8) < 0.05, end
assert abs(float(end["heading_deg"]) - 90) < 1, end

# Up the five 0.25 m steps by walking: on the ground at every step, never going down, and on the
# landing (1.25 m) at the end.
rows, stats = deepest("stairs")
ys = [float(r["y"]) for r in rows]
assert all(r["grounded"] == "1" for r in rows), "left the ground on the stairs"
assert all(b >= a - 1e-6 for a, b in zip(ys, ys[1:])), "went down on the way up"
assert abs(ys[-1] - 1.25) < 1e-3 and float(rows[-1]["z"]) > 0.3, rows[-1]
assert stats["grounded"] is True
assert stats["collected"] == 1, stats["collected"]  # the gem on the landing
# Down the ramp from the landing: grounded throughout, the feet on the slope's surface (its top
# falls 1.25 m over 5 m from z = 2), and on the ground past its foot.
rows, _ = deepest("ramp")
assert all(r["grounded"] == "1" for r in rows), "left the ground on the ramp"
on_slope = [(float(r["z"]), float(r["y"])) for r in rows if 2.5 < float(r["z"]) < 6.5]
assert len(on_slope) > 100, len(on_slope)
assert all(abs(y - 1.25 * (7 - z) / 5) < 0.03 for z, y in on_slope), on_slope[:5]
assert float(rows[-1]["y"]) == 0 and float(rows[-1]["z"]) > 7, rows[-1]
# A running jump onto the 0.9 m crate: in the air for a while, then standing on its top.
rows, stats = deepest("crate")
airborne = sum(r["grounded"] == "0" for r in rows)
assert 10 <= airborne <= 50, airborne
crate = [c for c in solids if c["kind"] == "crate" and abs(c["center"][0] + 6.2) < 1e-3][0]
top = crate["center"][1] + crate["size"][1] / 2
end = rows[-1]
assert abs(float(end["y"]) - top) < 1e-3 and end["grounded"] == "1", (end, top)
assert abs(float(end["z"]) - crate["center"][2]) < crate["size"][2] / 2, end
# The gem on that crate's top was taken on landing; R puts it back and the hero at the start.
assert stats["collected"] == 1 and stats["collectibles"] == len(gems), stats["collected"]
assert any(abs(g[0] - crate["center"][0]) < 0.01 and abs(g[2] - crate["center"][2]) < 0.01
           for g in gems), gems
restart = json.load(open(f"{work}/restart.json"))
assert restart["collected"] == 0, restart["collected"]
assert math.dist(restart["position"], (-6.2, 0, -2)) < 1e-3, restart["position"]
print("collision: %d colliders; 9 runs, deepest independent penetration within 1 mm; "
      "climbed the steps, walked down the ramp, jumped onto a crate" % len(colliders))
PY
