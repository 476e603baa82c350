#!/usr/bin/env bash
# --record FILE writes what the player did; --input FILE replays it headless and ends where the
# played run ended. Two plays: a scripted headless run (every kind of entry: held keys, taps inside
# a step, mouse-button drags, wheel, gamepad), whose replay must trace the same path step for step;
# and a real window under a virtual X server played by xdotool with keys and mouse drags, whose
# replay must end within 1 mm of it.
set -euo pipefail
mkdir -p "$WORK" && cd "$WORK"
rm -f ./*.csv ./*.txt ./*.json
fail() { echo "FAIL: $*" >&2; exit 1; }

last_position() { tail -n 1 "$1" | cut -d, -f3-5; }
distance_mm() {
  python3 - "$1" "$2" <<'PY'
import sys
a = [float(v) for v in open(sys.argv[1]).read().split()[-1].split(",")[2:5]]
b = [float(v) for v in open(sys.argv[2]).read().split()[-1].split(",")[2:5]]
print("%.4f" % (1000 * sum((p - q) ** 2 for p, q in zip(a, b)) ** 0.5))
PY
}

# 1. Headless: the replay runs the same steps and traces the same path.
script="W:0-1.5,Shift:0.5-1.0,D:1.0-2.5,Space:1.2-1.21,A:2.01-2.012,MouseLeft:0.2-0.8"
script+=",Mouse:0.3:40:-3,Mouse:0.5:-14:1,Wheel:0.6:1,Pad:1.6:0.5:0.8:0.6:0:1:0,Pad:2.8:0:0:0:0:0:0"
"$BIN/walker" --headless --size 160x90 --frames 200 --input "$script" --record scripted.txt \
  --trace scripted.csv >/dev/null || fail "scripted run"
grep -q '^Mouse:' scripted.txt && grep -q '^Pad:' scripted.txt && grep -q '^Wheel:' scripted.txt &&
  grep -q '^MouseLeft:' scripted.txt && grep -q '^A:' scripted.txt || fail "record lacks entries"
"$BIN/walker" --headless --size 160x90 --input scripted.txt --trace replayed.csv >/dev/null ||
  fail "replay of scripted.txt"
[[ $(wc -l <replayed.csv) -eq 201 ]] || fail "the replay ran $(($(wc -l <replayed.csv) - 1)) steps, not 200"
cmp -s scripted.csv replayed.csv || fail "the replay's path differs: $(diff scripted.csv replayed.csv | head -4)"
# The record holds what mattered: without its mouse drag the path differs (the drag turned the
# camera, and W walks along the camera).
grep -v '^Mouse:' scripted.txt >nodrag.txt
"$BIN/walker" --headless --size 160x90 --input nodrag.txt --trace nodrag.csv >/dev/null
[[ $(distance_mm scripted.csv nodrag.csv | cut -d. -f1) -gt 100 ]] || fail "the mouse drag changed nothing"
echo "scripted replay: same $(($(wc -l <replayed.csv) - 1)) steps"

# 2. A window played by xdotool: keys held and tapped, and mouse drags that orbit the camera.
command -v xvfb-run >/dev/null || { echo "SKIP: xvfb-run not installed"; exit 77; }
command -v xdotool >/dev/null || { echo "SKIP: xdotool not installed (tools/setup.sh installs it)"; exit 77; }
cat >play.sh <<'PLAY'
set -euo pipefail
"$BIN/walker" --size 640x360 --no-vsync --record played.txt --trace played.csv --stats played.json \
  >walker.log 2>&1 &
game=$!
window=$(timeout 60 xdotool search --sync --onlyvisible --name '^walker' | head -n 1)
xdotool windowfocus --sync "$window" 2>/dev/null || true
sleep 1
# Right of the panel (which takes drags over itself), low in the window.
xdotool mousemove --window "$window" 520 300
xdotool keydown w; sleep 1.2
xdotool mousedown 1
for i in 1 2 3 4 5 6 7 8; do xdotool mousemove_relative -- 12 1; sleep 0.05; done
xdotool mouseup 1
xdotool keydown shift; sleep 0.8; xdotool keyup shift
xdotool key space; sleep 0.3
xdotool keydown d; sleep 0.6; xdotool keyup d
xdotool mousedown 3
for i in 1 2 3 4 5 6; do xdotool mousemove_relative -- -15 -2; sleep 0.05; done
xdotool mouseup 3
sleep 0.8; xdotool keyup w; sleep 0.3
xdotool key Escape
wait "$game"
PLAY
BIN="$BIN" timeout 180 xvfb-run -a -s "-screen 0 1280x720x24" bash play.sh || {
  cat walker.log >&2 || true; fail "the window run"; }
[[ -s played.txt && -s played.csv ]] || fail "the window run wrote no record or trace"
grep -q '^W:' played.txt || fail "the record has no W: $(head -5 played.txt)"
grep -q '^Mouse:' played.txt || fail "the record has no mouse motion"
grep -q '^MouseLeft:' played.txt && grep -q '^MouseRight:' played.txt || fail "the record has no drags"
grep -q '^Escape:' played.txt || fail "the record has no Escape"
"$BIN/walker" --headless --size 160x90 --input played.txt --trace played_replay.csv >/dev/null ||
  fail "replay of played.txt"
gap=$(distance_mm played.csv played_replay.csv)
moved=$(python3 -c "import sys; r=open('played.csv').read().split()[-1].split(','); print('%.2f' % (float(r[2])**2+float(r[4])**2)**0.5)")
echo "window play: $(($(wc -l <played.csv) - 1)) steps, walked to $(last_position played.csv) ($moved m), replay ends $gap mm away"
python3 -c "import sys; sys.exit(0 if float('$gap') <= 1.0 and float('$moved') > 0.3 else 1)" ||
  fail "replay ends $gap mm from the played run (moved $moved m)"
