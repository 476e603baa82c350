#!/usr/bin/env bash
# walker --model with a file that cannot be loaded: a message naming the file and exit code 1,
# never a crash (a signal shows as an exit code above 128) and never a window or a frame.
set -euo pipefail
mkdir -p "$WORK" && cd "$WORK"
fail() { echo "FAIL: $*" >&2; exit 1; }

printf 'glTF\002\000\000\000garbage' >junk.glb
printf '{"asset":{"version":"2.0"},"nodes":[{"children":[0]}]}' >cycle.gltf
printf 'not a model' >junk.model
mkdir -p folder.glb
cases=(missing.glb junk.glb cycle.gltf junk.model folder.glb)
if [[ -f "$CONTENT/hero.model" ]]; then  # a real compiled file, cut short
  head -c 1000 "$CONTENT/hero.model" >cut.model
  cases+=(cut.model)
fi

for file in "${cases[@]}"; do
  set +e
  "$BIN/walker" --headless --size 64x36 --frames 2 --model "$file" >out.txt 2>err.txt
  rc=$?
  set -e
  [[ $rc -eq 1 ]] || fail "$file: exit code $rc, expected 1; stderr: $(cat err.txt)"
  grep -qF "$file" err.txt || fail "$file: the message does not name the file: $(cat err.txt)"
done
echo "ok: ${#cases[@]} unloadable models refused with exit code 1"
