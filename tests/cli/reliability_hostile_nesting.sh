#!/usr/bin/env bash
# Hostile nesting through the command-line tools: contentc build and walker --model on files
# nested far deeper than any real asset (generated here: 20,000 nested arrays and objects in a
# glTF's extras, 50,000 nested <node> in Collada, 50,000 nested frames in text .x) must each be
# refused with exit code 1 and a message naming the file, the depth and the limit; never a signal
# (an exit code above 128), which is how the parsers' stack overflows showed. A binary .x with
# 200,000 nested frames gets past the text guard and crashes Assimp, inside the child process.
set -euo pipefail
mkdir -p "$WORK" && cd "$WORK"
fail() { echo "FAIL: $*" >&2; exit 1; }

python3 - "$SRC/tests/data/three_joint.gltf" <<'PY'
import sys
base = open(sys.argv[1]).read().lstrip()
assert base.startswith("{")
def gltf(name, extras):
    open(name, "w").write('{"extras":' + extras + "," + base[1:])
gltf("arrays.gltf", "[" * 20000 + "]" * 20000)
gltf("objects.gltf", '{"a":' * 20000 + "0" + "}" * 20000)
open("nodes.dae", "w").write(
    '<?xml version="1.0"?><COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" '
    'version="1.4.1"><library_visual_scenes><visual_scene id="s">' + "<node>" * 50000 +
    "</node>" * 50000 + "</visual_scene></library_visual_scenes></COLLADA>\n")
open("frames.x", "w").write("xof 0303txt 0032\n" + "Frame f {\n" * 50000 + "}\n" * 50000)
# Binary .x passes the text guard; its 200,000 nested frames crash Assimp in the child process.
import struct
def name(s):
    return struct.pack("<HI", 1, len(s)) + s
open("frames_binary.x", "wb").write(b"xof 0303bin 0032" +
    (name(b"Frame") + name(b"f") + struct.pack("<H", 10)) * 200000 + struct.pack("<H", 11) * 200000)
PY

cases=(arrays.gltf objects.gltf nodes.dae frames.x frames_binary.x)
for file in "${cases[@]}"; do
  for tool in contentc walker; do
    set +e
    if [[ $tool == contentc ]]; then
      "$BIN/contentc" build "$file" -o out.model >out.txt 2>err.txt
    else
      "$BIN/walker" --headless --size 64x36 --frames 2 --model "$file" >out.txt 2>err.txt
    fi
    rc=$?
    set -e
    [[ $rc -eq 1 ]] || fail "$tool $file: exit code $rc, expected 1; stderr: $(head -c 2000 err.txt)"
    grep -qF "$file: " err.txt || fail "$tool $file: the message does not name the file: $(cat err.txt)"
    if [[ $file == frames_binary.x ]]; then
      grep -qF "the file is refused" err.txt || fail "$tool $file: not refused: $(cat err.txt)"
    else
      grep -qE "nests [0-9]+ levels .* deep, more than the limit of [0-9]+" err.txt ||
        fail "$tool $file: the message does not give the depth and the limit: $(cat err.txt)"
    fi
  done
done
[[ ! -e out.model ]] || fail "a refused compile left out.model behind"
echo "ok: ${#cases[@]} hostile files refused by contentc and walker with exit code 1"
