#!/usr/bin/env bash
# docs/guide.md names files and code symbols; every one of them must exist, so the guide cannot
# point a learner at something renamed or removed. Checked:
#   - Markdown links and images [text](target): the target exists, relative to docs/;
#   - code spans that look like repository paths (engine/..., docs/..., ...): the path exists;
#   - code spans that look like symbols (Name, Class::Member, camelCase): the name is defined or
#     used in the sources; Class::Member needs a source file that has both names;
#   - a symbol span used as the text of a link to a file: the symbol appears in that file.
# The checker first proves it can fail, on a small guide full of dead references.
set -u
rm -rf "$WORK" && mkdir -p "$WORK"
fail() { echo "FAIL: $*"; exit 1; }
command -v python3 >/dev/null || { echo "skip: no python3"; exit 77; }

cat >"$WORK/check.py" <<'PY'
import os, re, sys

root, guide = sys.argv[1], sys.argv[2]
docs = os.path.dirname(os.path.abspath(guide))
text = open(guide, encoding="utf-8").read()
# Fenced blocks hold commands and build outputs, not references.
prose = re.sub(r"```.*?```", "", text, flags=re.S)

sources = []
for top in ("engine", "tools", "game", "shaders", "tests", "content", "cmake"):
    for d, _, files in os.walk(os.path.join(root, top)):
        for f in files:
            if f.endswith((".h", ".cpp", ".vert", ".frag", ".glsl", ".cmake", ".txt", ".sh")):
                sources.append(open(os.path.join(d, f), encoding="utf-8", errors="replace").read())

def defined(name):
    return any(re.search(r"\b%s\b" % re.escape(name), s) for s in sources)

def member_defined(cls, member):
    return any(re.search(r"\b%s\b" % re.escape(cls), s) and re.search(r"\b%s\b" % re.escape(member), s)
               for s in sources)

PATH_ROOTS = ("engine/", "tools/", "game/", "shaders/", "tests/", "docs/", "content/", "cmake/")
SYMBOL = re.compile(r"^[A-Za-z_]\w*(::~?[A-Za-z_]\w*)*(\(\))?$")
errors, checked = [], 0

def check_symbol(span, in_file=None):
    global checked
    name = span[:-2] if span.endswith("()") else span
    parts = name.split("::")
    checked += 1
    if in_file is not None:
        body = open(in_file, encoding="utf-8", errors="replace").read()
        if not re.search(r"\b%s\b" % re.escape(parts[-1]), body):
            errors.append("'%s' does not appear in %s" % (span, os.path.relpath(in_file, root)))
        return
    if len(parts) == 1 and not defined(name):
        errors.append("symbol '%s' is not in the sources" % span)
    for cls, member in zip(parts, parts[1:]):
        if not member_defined(cls, member):
            errors.append("symbol '%s': no source file has both %s and %s" % (span, cls, member))

def looks_like_symbol(span):
    # Names with an upper-case letter or a scope; plain words (hips, walk) are prose.
    return SYMBOL.match(span) and (any(c.isupper() for c in span) or "::" in span)

# Links: [text](target). Code-span link text is checked against the linked file.
linked_spans = set()
for m in re.finditer(r"!?\[([^\]]*)\]\(([^)\s]+)\)", prose):
    label, target = m.group(1), m.group(2)
    if re.match(r"^[a-z]+://", target) or target.startswith("#"):
        continue
    path = os.path.normpath(os.path.join(docs, target.split("#")[0]))
    checked += 1
    if not os.path.exists(path):
        errors.append("link target '%s' does not exist" % target)
        continue
    span = label.strip("`")
    if label.startswith("`") and label.endswith("`") and os.path.isfile(path):
        linked_spans.add(m.start())
        if looks_like_symbol(span):
            check_symbol(span, in_file=path)

for m in re.finditer(r"`([^`\n]+)`", prose):
    span = m.group(1).strip()
    if " " in span:
        continue  # a command line or an expression
    if span.startswith(PATH_ROOTS):
        checked += 1
        if not os.path.exists(os.path.join(root, span)):
            errors.append("path '%s' does not exist" % span)
    elif looks_like_symbol(span) and not span.isupper():
        check_symbol(span)
    elif span.isupper() and not defined(span):
        errors.append("name '%s' is not in the sources" % span)

for e in errors:
    print(e)
print("%d references checked, %d broken" % (checked, len(errors)))
sys.exit(1 if errors else 0)
PY

# The checker must catch dead references of every kind.
mkdir -p "$WORK/docs"
cat >"$WORK/docs/bad.md" <<'MD'
See [`SkinVertices`](../engine/animation/pose.h) and [gone](../engine/no_such_file.cpp),
`engine/animation/missing.cpp`, `NoSuchFunctionAnywhere`, `AnimatedModel::NoSuchMember`.
MD
cp -r "$SRC/engine" "$WORK/engine"
if python3 "$WORK/check.py" "$WORK" "$WORK/docs/bad.md" >"$WORK/bad.txt"; then
  fail "the checker passed a guide with dead references"
fi
for want in "no_such_file.cpp" "missing.cpp" "NoSuchFunctionAnywhere" "NoSuchMember" "SkinVertices. does not appear in engine/animation/pose.h"; do
  grep -q "$want" "$WORK/bad.txt" || fail "checker missed '$want': $(cat "$WORK/bad.txt")"
done

[ -f "$SRC/docs/guide.md" ] || fail "docs/guide.md is missing"
python3 "$WORK/check.py" "$SRC" "$SRC/docs/guide.md" || fail "docs/guide.md has broken references"
# Every picture the guide shows is committed.
for image in skeleton heatmap bind_vs_walk walk_cycle snapping_plot teaching_view; do
  grep -q "images/guide/$image.png" "$SRC/docs/guide.md" || fail "guide does not show $image.png"
done
# Every picture is made by a command printed in the guide, which tools/guide_figures.sh runs.
python3 - "$SRC/docs/guide.md" <<'PY' || fail "a picture of the guide has no command that makes it"
import re, sys
text = open(sys.argv[1], encoding="utf-8").read()
shown = set(re.findall(r"\]\(images/guide/([\w.-]+\.png)\)", text))
commands = " ".join(b for b in re.findall(r"```sh\n(.*?)```", text, flags=re.S))
made = set(re.findall(r"docs/images/guide/([\w.-]+\.png)", commands))
missing = sorted(shown - made)
assert not missing, "no command makes %s" % missing
PY
# The guide can be found: the README (near the top) and the demo page link to it.
head -20 "$SRC/README.md" | grep -q "](docs/guide.md)" || fail "README.md does not link the guide near the top"
grep -q "](guide.md" "$SRC/docs/demo.md" || fail "docs/demo.md does not link the guide"
echo "ok"
