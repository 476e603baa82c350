#!/usr/bin/env bash
# The debug views are usable from the command line: each --view gives its own picture of the same
# posed frame, and a bad view or bone name is refused with a message.
set -euo pipefail
rm -rf "$WORK" && mkdir -p "$WORK" && cd "$WORK"
fail() { echo "FAIL: $*" >&2; exit 1; }
pose=(--headless --frames 10 --size 240x180 --clip walk --time 0.3)
"$BIN/walker" "${pose[@]}" --screenshot plain.png >/dev/null
for view in skeleton weights bind wireframe; do
  "$BIN/walker" "${pose[@]}" --view "$view" --bone upper_arm_l --screenshot "$view.png" >/dev/null
  ! cmp -s plain.png "$view.png" || fail "--view $view looks like the plain view"
done
! cmp -s skeleton.png weights.png || fail "skeleton and weights views are identical"
# The skeleton's bones are drawn (as quads, yellow over a dark edge), not only its joints; the
# weights view shows the heatmap's colour key (its top, weight 1, is viridis yellow).
python3 - skeleton.png weights.png plain.png <<'PY' || fail "skeleton lines or heatmap key missing"
import struct, sys, zlib
def load(path):
    data = open(path, "rb").read()
    pos, idat = 8, b""
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour = struct.unpack(">IIBB", body[:10])
            channels = 4 if colour == 6 else 3
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw, stride, pixels, prev = zlib.decompress(idat), width * channels, [], bytearray(width * channels)
    for y in range(height):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - channels] if i >= channels else 0
            b, c = prev[i], prev[i - channels] if i >= channels else 0
            if f == 1: line[i] = (line[i] + a) & 255
            elif f == 2: line[i] = (line[i] + b) & 255
            elif f == 3: line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c; pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        pixels.append([tuple(line[x * channels:x * channels + 3]) for x in range(width)])
        prev = line
    return pixels
def near(p, rgb, tolerance=30):
    return all(abs(p[k] - rgb[k]) <= tolerance for k in range(3))
skeleton, weights, plain = (load(path) for path in sys.argv[1:4])
bones = sum(near(p, (255, 230, 51)) for row in skeleton for p in row)
assert bones > 150, "only %d bone-coloured pixels in the skeleton view" % bones
w = len(weights[0])
key = sum(near(p, (253, 231, 37)) for row in weights[-100:] for p in row[w - 40:])
assert key > 10, "no heatmap key in the weights view: %d key-top pixels" % key
PY
"$BIN/walker" "${pose[@]}" --view weights --bone head --screenshot head.png >/dev/null
! cmp -s weights.png head.png || fail "--bone does not change the heatmap"
set +e
message=$("$BIN/walker" "${pose[@]}" --view weights --bone no_such_bone 2>&1); code=$?
set -e
[[ $code -eq 1 ]] && grep -q "no_such_bone" <<<"$message" || fail "bad --bone: $code $message"
set +e
"$BIN/walker" --view xray >/dev/null 2>&1; code=$?
set -e
[[ $code -eq 2 ]] || fail "bad --view accepted (exit $code)"
echo "debug views ok"
