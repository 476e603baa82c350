#!/usr/bin/env bash
# Files walker writes: F12 screenshots never overwrite an earlier one (this run's or a previous
# run's), and a model that fails to load gives a message naming the file and exit code 1.
set -euo pipefail
rm -rf "$WORK" && mkdir -p "$WORK" && cd "$WORK"
fail() { echo "FAIL: $*" >&2; exit 1; }

"$BIN/walker" --headless --frames 30 --size 160x90 --input "F12:0.1-0.15,F12:0.3-0.35" >/dev/null
[[ -f walker_001.png && -f walker_002.png ]] || fail "two F12 presses did not give two files: $(ls)"
cp walker_001.png first.png
"$BIN/walker" --headless --frames 30 --size 160x90 --input "F12:0.1-0.15" >/dev/null
[[ -f walker_003.png ]] || fail "a second run did not continue the numbering: $(ls)"
cmp -s first.png walker_001.png || fail "walker_001.png was overwritten"

echo "not a model" > broken.glb
head -c 100 "$CONTENT/hero.model" > truncated.model
for model in broken.glb truncated.model missing.model; do
  set +e
  message=$("$BIN/walker" --headless --frames 5 --model "$model" 2>&1)
  code=$?
  set -e
  [[ $code -eq 1 ]] || fail "$model: exit code $code, expected 1"
  grep -q "$model" <<<"$message" || fail "$model: message does not name the file: $message"
done
echo "walker file handling ok"
