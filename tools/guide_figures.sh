#!/usr/bin/env bash
# Regenerates every picture and every generated figure of docs/guide.md, in one step:
#   - runs each shell block of the guide that writes into docs/images/guide/ (the commands printed
#     under the pictures are the ones run, so they cannot drift);
#   - rewrites the guide's generated blocks, each between "<!-- generated: NAME -->" and
#     "<!-- end: NAME -->": the clip counts of section 2, the file sizes of section 5 and the worked
#     example of section 8.
# Run from the repository root after building:
#   cmake --build build -j2 --target contentc walker content && bash tools/guide_figures.sh
# The size table also lists the models in ../shared/assets when that folder is there.
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${BIN:-build/bin}
CONTENT=${CONTENT:-build/content}
ASSETS=${ASSETS:-../shared/assets}
GUIDE=docs/guide.md
for tool in contentc walker; do
  [ -x "$BIN/$tool" ] || { echo "guide_figures: $BIN/$tool is missing; build it first" >&2; exit 1; }
done
[ -f "$CONTENT/hero.model" ] || { echo "guide_figures: $CONTENT/hero.model is missing" >&2; exit 1; }
mkdir -p docs/images/guide
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# 1. The pictures: every ```sh block that writes docs/images/guide/.
python3 - "$GUIDE" "$work/pictures.sh" <<'PY'
import re, sys
text = open(sys.argv[1], encoding="utf-8").read()
blocks = [b for b in re.findall(r"```sh\n(.*?)```", text, flags=re.S) if "docs/images/guide/" in b]
with open(sys.argv[2], "w") as out:
    out.write("set -euo pipefail\n")
    for block in blocks:
        out.write(block.replace("build/bin/", "$BIN/").replace("build/content/", "$CONTENT/") + "\n")
print("%d picture commands" % len(blocks))
PY
BIN="$BIN" CONTENT="$CONTENT" bash "$work/pictures.sh"

# 2. Section 5: source and compiled sizes.
{
  echo "| model | source | source bytes | compiled bytes | compiled / source |"
  echo "|---|---|---|---|---|"
  row() {  # row NAME SOURCE COMPILED
    local s c
    s=$(stat -c %s "$2"); c=$(stat -c %s "$3")
    python3 -c 'import sys; n,src,s,c=sys.argv[1:]; print("| %s | %s | %s | %s | %.2f |" % (n, src, format(int(s), ","), format(int(c), ","), int(c)/int(s)))' \
      "$1" "$(basename "$2")" "$s" "$c"
  }
  row hero "$CONTENT/src/hero.glb" "$CONTENT/hero.model"
  for model in robot girl greenman rigged_figure; do
    [ -f "$ASSETS/$model.glb" ] || continue
    "$BIN/contentc" build "$ASSETS/$model.glb" -o "$work/$model.model" >/dev/null
    row "$model" "$ASSETS/$model.glb" "$work/$model.model"
  done
} >"$work/sizes.md"

# 3. Section 2: the clip lines of `contentc dump` for the hero.
{ echo '```'; "$BIN/contentc" dump "$CONTENT/hero.model" | sed -n '/^clips:/,/^meshes:/p' | sed '$d'; echo '```'; } >"$work/clips.md"

# 4. Section 8: the worked example.
"$BIN/contentc" pose tests/data/two_bone.gltf --clip Bend --time 1 --explain-vertex 3 >"$work/example.txt"
{ echo '```'; cat "$work/example.txt"; echo '```'; } >"$work/example.md"

python3 - "$GUIDE" clips "$work/clips.md" sizes "$work/sizes.md" example "$work/example.md" <<'PY'
import re, sys
path, pairs = sys.argv[1], sys.argv[2:]
text = open(path, encoding="utf-8").read()
for name, body_path in zip(pairs[::2], pairs[1::2]):
    body = open(body_path, encoding="utf-8").read()
    pattern = re.compile(r"(<!-- generated: %s -->\n).*?(<!-- end: %s -->)" % (name, name), re.S)
    if not pattern.search(text):
        sys.exit("guide_figures: %s has no generated block '%s'" % (path, name))
    text = pattern.sub(lambda m: m.group(1) + body + m.group(2), text)
open(path, "w", encoding="utf-8").write(text)
PY
echo "guide_figures: pictures in docs/images/guide, figures in $GUIDE"
