#!/usr/bin/env bash
# Scripted play moves the character: W walks forward at the walk clip's ground speed, Shift runs
# faster, D turns the character toward the camera's right, and letting go brings it back to idle;
# Space jumps into the air and G waves.
# Runs on the project's hero when it was built, else on the shared robot model.
set -euo pipefail
mkdir -p "$WORK" && cd "$WORK"
fail() { echo "FAIL: $*" >&2; exit 1; }

model_args=()
hero=false
if [[ -f "$CONTENT/hero.model" ]]; then
  hero=true
elif [[ -f "$ASSETS/robot.glb" ]]; then
  model_args=(--model "$ASSETS/robot.glb")
else
  echo "SKIP: neither $CONTENT/hero.model nor $ASSETS/robot.glb exists"; exit 77
fi

play() {  # play NAME FRAMES SCRIPT
  "$BIN/walker" --headless --size 160x90 "${model_args[@]}" --frames "$2" --input "$3" \
    --stats "$1.json" >/dev/null || fail "walker failed for --input $3"
}

play walk 120 "W:0-2.0"
play run 120 "W:0-2.0,Shift:0-2.0"
play turn 120 "W:0-1.0,D:1.0-2.0"
play stop 150 "W:0-1.0"
play jump 40 "Space:0.2-0.3"
play wave 75 "W:0-1.5,G:0.8-0.9"
play greet 40 "G:0.2-0.3"
play browse 60 "C:0-0.1,C:0.2-0.3,W:0-1"
if $hero; then
  # The same hero file loaded as --model gets its speeds measured from its feet, not the table:
  # they must agree with the authored speeds, or the feet would slide.
  model_args=(--model "$CONTENT/hero.model")
  play measured 2 "W:0-0.01"
fi

python3 - "$hero" <<'PY'
import json, math, re, sys
hero = sys.argv[1] == "true"
def load(name):
    return json.load(open(name + ".json"))
def fail(message):
    print("FAIL: " + message, file=sys.stderr)
    sys.exit(1)

walk, run, turn, stop = load("walk"), load("run"), load("turn"), load("stop")
if hero and abs(walk["walk_speed"] - 1.4) > 1e-3:
    fail(f"hero walk speed {walk['walk_speed']} is not 1.4 m/s")
if hero and abs(walk["run_speed"] - 3.5) > 1e-3:
    fail(f"hero run speed {walk['run_speed']} is not 3.5 m/s")

# 2 s of W from rest: forward (+Z, the camera's forward at start) at walk speed within 10%.
x, y, z = walk["position"]
expected = 2.0 * walk["walk_speed"]
if abs(z - expected) > 0.1 * expected or abs(x) > 0.05 or abs(y) > 1e-6:
    fail(f"walk: position {walk['position']}, expected about [0, 0, {expected:.2f}]")
if abs(walk["heading_deg"]) > 1.0:
    fail(f"walk: heading {walk['heading_deg']} deg, expected 0")
main = max(walk["clips"], key=lambda c: c["weight"])
if not re.search("walk", main["name"], re.I) or main["weight"] < 0.99:
    fail(f"walk: active clips {walk['clips']}, expected the walk clip at full weight")

# Shift runs: faster than walking, at the run clip's speed, with the run clip active.
run_z = run["position"][2]
if run_z < 1.5 * z:
    fail(f"run: {run_z:.2f} m in 2 s is not clearly faster than walking's {z:.2f} m")
if abs(run_z - 2.0 * run["run_speed"]) > 0.1 * 2.0 * run["run_speed"]:
    fail(f"run: {run_z:.2f} m in 2 s, expected about {2.0 * run['run_speed']:.2f}")
main = max(run["clips"], key=lambda c: c["weight"])
if not re.search("run", main["name"], re.I):
    fail(f"run: active clips {run['clips']}, expected the run clip")

# W then D: the character turns to face the camera's right (-X at start), smoothly, and heads there.
if not -95.0 < turn["heading_deg"] < -80.0:
    fail(f"turn: heading {turn['heading_deg']:.1f} deg, expected about -90")
if turn["position"][0] > -0.8 * turn["walk_speed"]:
    fail(f"turn: position {turn['position']} did not move toward -X")
if turn["position"][2] < 0.8 * turn["walk_speed"]:
    fail(f"turn: position {turn['position']} lost the first second's forward walk")

# Letting go: the character stops and the idle clip takes over.
if stop["speed"] > 1e-4:
    fail(f"stop: still moving at {stop['speed']} m/s")
main = max(stop["clips"], key=lambda c: c["weight"])
if not re.search("idle", main["name"], re.I):
    fail(f"stop: active clips {stop['clips']}, expected the idle clip")
# Space standing: a real jump, 0.37 s after the press the hero is in the air, the jump clip on
# the whole body (when the model has one).
jump = load("jump")
if jump["grounded"] or jump["position"][1] < 0.3:
    fail(f"jump: not in the air: position {jump['position']}, grounded {jump['grounded']}")
if hero and (jump["gait"] != "jump" or not re.search("jump", jump["clips"][0]["name"], re.I)):
    fail(f"jump: gait {jump['gait']}, clips {jump['clips']}")
# G standing: the wave on the whole body.
greet = load("greet")
if hero and (greet["gait"] != "action" or not re.search("wave", greet["clips"][0]["name"], re.I)):
    fail(f"greet: gait {greet['gait']}, clips {greet['clips']}")
# G while walking: the walk goes on, with the wave on the upper body as a layer (when the
# model has a wave clip).
wave = load("wave")
names = [c["name"].lower() for c in wave["clips"]]
if wave["gait"] != "walk" or not names or "walk" not in names[0]:
    fail(f"wave: gait {wave['gait']}, clips {wave['clips']}")
if hero and not any("wave" in n for n in names[1:]):
    fail(f"wave: no upper-body wave layer in {wave['clips']}")
# The clip browser (C) plays clips in order in place; movement keys do not move the character.
browse = load("browse")
if browse["gait"] != "browse" or browse["speed"] != 0.0 or browse["position"] != [0.0, 0.0, 0.0]:
    fail(f"browse: gait {browse['gait']}, speed {browse['speed']}, position {browse['position']}")
if hero and max(browse["clips"], key=lambda c: c["weight"])["name"] != "walk":
    fail(f"browse: the second clip should be the hero's walk: {browse['clips']}")
if hero:
    measured = load("measured")
    for key, authored in (("walk_speed", 1.4), ("run_speed", 3.5)):
        if abs(measured[key] - authored) > 0.05 * authored:
            fail(f"hero {key} measured from the feet is {measured[key]:.3f}, authored {authored}")

for report in (walk, run, turn, stop):
    for key in ("frame_ms", "update_ms"):
        if not all(k in report[key] for k in ("mean", "median", "max")):
            fail(f"{key} lacks mean/median/max: {report[key]}")
print(f"walk {z:.2f} m, run {run_z:.2f} m in 2 s; turned to {turn['heading_deg']:.1f} deg")
PY
