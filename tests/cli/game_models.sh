#!/usr/bin/env bash
# walker --model plays other people's characters: idle/walk/run clips are found by name across
# exporters' naming habits, --walk-clip and friends override the choice, a model without such clips
# plays its first clip, and a bad clip name is an error that lists the clips.
set -euo pipefail
mkdir -p "$WORK" && cd "$WORK"
fail() { echo "FAIL: $*" >&2; exit 1; }
[[ -d "$ASSETS" ]] || { echo "SKIP: no shared test models at $ASSETS"; exit 77; }

main_clip() {  # main_clip STATS.json -> the name of the heaviest active clip
  python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); print(max(d["clips"], key=lambda c: c["weight"])["name"])' "$1"
}
play() {  # play NAME MODEL SCRIPT [extra args...]
  local name=$1 model=$2 script=$3
  shift 3
  "$BIN/walker" --headless --size 96x54 --model "$ASSETS/$model" --frames 60 --input "$script" \
    --stats "$name.json" "$@" >/dev/null || fail "walker failed on $model"
}

play robot_idle robot.glb "W:5-6"
[[ "$(main_clip robot_idle.json)" == Robot_Idle ]] || fail "robot idle: $(main_clip robot_idle.json)"
play robot_walk robot.glb "W:0-1"
[[ "$(main_clip robot_walk.json)" == Robot_Walking ]] || fail "robot walk: $(main_clip robot_walk.json)"
play robot_run robot.glb "W:0-1,Shift:0-1"
[[ "$(main_clip robot_run.json)" == Robot_Running ]] || fail "robot run: $(main_clip robot_run.json)"

# girl.glb has IdleTrack and RunTrack but no walk: moving plays the run clip.
play girl_idle girl.glb "W:5-6"
[[ "$(main_clip girl_idle.json)" == IdleTrack ]] || fail "girl idle: $(main_clip girl_idle.json)"
play girl_walk girl.glb "W:0-1"
[[ "$(main_clip girl_walk.json)" == RunTrack ]] || fail "girl moving: $(main_clip girl_walk.json)"

# greenman.glb names its clips 1_idle and 2_move.
play green_walk greenman.glb "W:0-1"
[[ "$(main_clip green_walk.json)" == 2_move ]] || fail "greenman walk: $(main_clip green_walk.json)"

# An override picks the clip by exact name, case-insensitively.
play robot_override robot.glb "W:0-1" --walk-clip robot_walkjump
[[ "$(main_clip robot_override.json)" == Robot_WalkJump ]] ||
  fail "--walk-clip: $(main_clip robot_override.json)"

# rigged_figure.glb's only clip has no name: it still loads, plays it and moves.
play figure rigged_figure.glb "W:0-1"
python3 - <<'PY' || fail "rigged_figure: $(cat figure.json)"
import json
d = json.load(open("figure.json"))
assert d["gait"] == "first clip", d["gait"]
assert len(d["clips"]) == 1 and d["clips"][0]["weight"] == 1.0
assert d["position"][2] > 0.5
PY

# Bad names fail with a message that lists what the model has.
set +e
message=$("$BIN/walker" --headless --size 96x54 --model "$ASSETS/robot.glb" --frames 1 --walk-clip Moonwalk 2>&1)
code=$?
set -e
[[ $code -ne 0 ]] || fail "--walk-clip Moonwalk accepted"
grep -q "Moonwalk" <<<"$message" && grep -q "Robot_Walking" <<<"$message" ||
  fail "--walk-clip message: $message"
set +e
message=$("$BIN/walker" --headless --size 96x54 --model "$ASSETS/girl.glb" --frames 1 --clip Dance 2>&1)
code=$?
set -e
[[ $code -ne 0 ]] || fail "--clip Dance accepted"
grep -q "IdleTrack" <<<"$message" || fail "--clip message: $message"
set +e
message=$("$BIN/walker" --headless --frames 1 --input "W:zero-1" 2>&1)
code=$?
set -e
[[ $code -ne 0 ]] && grep -q -- "--input" <<<"$message" || fail "bad --input: $code $message"
echo "clip roles found on robot, girl, greenman and rigged_figure"
