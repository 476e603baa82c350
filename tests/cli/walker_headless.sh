#!/usr/bin/env bash
# walker's headless contract: both backends write a PNG of the asked size, the same inputs give the
# same image, and failures exit non-zero with a useful message.
set -euo pipefail
mkdir -p "$WORK" && cd "$WORK"
fail() { echo "FAIL: $*" >&2; exit 1; }

png_size() {  # prints "W H" from a PNG's IHDR chunk
  local hex
  hex=$(od -An -tx1 -j16 -N8 "$1" | tr -d ' \n')
  echo "$((16#${hex:0:8})) $((16#${hex:8:8}))"
}

for backend in egl osmesa; do
  "$BIN/walker" --backend "$backend" --frames 60 --size 320x180 --screenshot "a_$backend.png" >/dev/null
  [[ "$(head -c 8 "a_$backend.png" | od -An -tx1 | tr -d ' \n')" == "89504e470d0a1a0a" ]] || fail "$backend: not a PNG"
  [[ "$(png_size "a_$backend.png")" == "320 180" ]] || fail "$backend: size $(png_size "a_$backend.png")"
  "$BIN/walker" --backend "$backend" --frames 60 --size 320x180 --screenshot "b_$backend.png" >/dev/null
  cmp -s "a_$backend.png" "b_$backend.png" || fail "$backend: two identical runs gave different images"
done

# --headless alone picks the first headless backend that works and keeps the contract.
"$BIN/walker" --headless --frames 60 --screenshot default.png >/dev/null
[[ "$(png_size default.png)" == "1280 720" ]] || fail "--headless: size $(png_size default.png)"

# No display and no --headless: a message that suggests --headless, not a crash.
set +e
message=$(env -u DISPLAY -u WAYLAND_DISPLAY "$BIN/walker" --frames 1 2>&1)
code=$?
set -e
[[ $code -ne 0 && $code -lt 128 ]] || fail "no display: exit code $code"
grep -q -- "--headless" <<<"$message" || fail "no display: message lacks --headless: $message"

# Bad flags exit non-zero and say what was wrong.
set +e
message=$("$BIN/walker" --backend vulkan 2>&1); code=$?
set -e
[[ $code -ne 0 ]] || fail "--backend vulkan accepted"
grep -q "unknown backend" <<<"$message" || fail "bad backend message: $message"
echo "walker headless contract holds"
