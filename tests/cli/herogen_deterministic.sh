#!/usr/bin/env bash
# herogen writes the same bytes on every run, starts with the glTF binary magic, answers --help,
# and fails cleanly (non-zero, message naming the file, nothing left behind) on an unwritable path.
set -euo pipefail

rm -rf "$WORK" && mkdir -p "$WORK"
"$BIN/herogen" -o "$WORK/first.glb"
"$BIN/herogen" -o "$WORK/second.glb"
cmp "$WORK/first.glb" "$WORK/second.glb"

magic=$(head -c 4 "$WORK/first.glb")
if [[ "$magic" != "glTF" ]]; then
  echo "FAIL: $WORK/first.glb does not start with the glTF magic (got '$magic')"
  exit 1
fi
# The header's total length matches the file size (bytes 8..11, little endian).
declared=$(od -An -t u4 -j 8 -N 4 "$WORK/first.glb" | tr -d ' ')
actual=$(stat -c %s "$WORK/first.glb")
if [[ "$declared" != "$actual" ]]; then
  echo "FAIL: header says $declared bytes, file has $actual"
  exit 1
fi

"$BIN/herogen" --help | grep -q -- "-o OUT.glb"

if "$BIN/herogen" -o "$WORK/missing-folder/hero.glb" 2>"$WORK/error.txt"; then
  echo "FAIL: writing into a missing folder succeeded"
  exit 1
fi
grep -q "missing-folder/hero.glb" "$WORK/error.txt"
if ls "$WORK"/missing-folder* >/dev/null 2>&1 || ls "$WORK"/*.tmp.* >/dev/null 2>&1; then
  echo "FAIL: a failed write left files behind"
  exit 1
fi
if "$BIN/herogen" --bogus 2>/dev/null; then
  echo "FAIL: an unknown argument was accepted"
  exit 1
fi
echo "ok: $(stat -c %s "$WORK/first.glb") bytes, identical across runs"
