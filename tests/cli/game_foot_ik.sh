#!/usr/bin/env bash
# Foot IK from the command line: --stats reports each foot's sole and the ground below it, with IK
# on (soles on the flat ground and on two steps of the stairs) and with --no-ik (still measured,
# one foot hanging over the lower step); --ik-legs names the legs and
# its errors name the model and the bone; a model without legs plays with exactly one warning;
# --view ik draws.
set -euo pipefail
rm -rf "$WORK" && mkdir -p "$WORK"
fail() { echo "FAIL: $*"; exit 1; }
command -v python3 >/dev/null || { echo "skip: no python3"; exit 77; }
walker=("$BIN/walker" --headless --size 160x90 --frames 30)

"${walker[@]}" --stats "$WORK/on.json" >"$WORK/on.out" 2>&1 || fail "walker failed: $(cat "$WORK/on.out")"
grep -q "foot IK on upper_leg_l > lower_leg_l > foot_l" "$WORK/on.out" ||
  fail "the log does not name the legs: $(cat "$WORK/on.out")"
"${walker[@]}" --no-ik --stats "$WORK/off.json" >/dev/null 2>&1 || fail "--no-ik failed"
"${walker[@]}" --ik-legs "upper_leg_l,lower_leg_l,foot_l;upper_leg_r,lower_leg_r,foot_r" \
  --stats "$WORK/flags.json" >/dev/null 2>&1 || fail "--ik-legs failed"
"${walker[@]}" --view ik --screenshot "$WORK/ik_view.png" >/dev/null 2>&1 || fail "--view ik failed"
[ -s "$WORK/ik_view.png" ] || fail "--view ik wrote no screenshot"

# Across the first two steps of the stairs (0.25 m apart), facing +X: the left foot is over the
# lower step, the right over the higher one the hero stands on.
"${walker[@]}" --spawn -9,-1.6,90 --stats "$WORK/stairs.json" >/dev/null 2>&1 || fail "stairs failed"
"${walker[@]}" --spawn -9,-1.6,90 --no-ik --stats "$WORK/stairs_off.json" >/dev/null 2>&1 ||
  fail "stairs --no-ik failed"

python3 - "$WORK" <<'PY'
import json, sys
work = sys.argv[1]
stairs, stairs_off = (json.load(open(f"{work}/{n}.json")) for n in ("stairs", "stairs_off"))
for stats in (stairs, stairs_off):
    grounds = [foot["ground"] for foot in stats["feet"]]
    assert abs(grounds[0] - 0.25) < 1e-3 and abs(grounds[1] - 0.5) < 1e-3, grounds
for foot in stairs["feet"]:
    assert abs(foot["sole"][1] - foot["ground"]) < 0.02, ("IK: a sole off its step", stairs["feet"])
left = stairs_off["feet"][0]
assert left["sole"][1] - left["ground"] > 0.2, ("--no-ik: the left foot should hang", left)

on, off, flags = (json.load(open(f"{work}/{n}.json")) for n in ("on", "off", "flags"))
for name, stats in (("on", on), ("off", off), ("flags", flags)):
    feet = stats["feet"]
    assert len(feet) == 2, (name, feet)
    for foot in feet:
        assert len(foot["sole"]) == 3 and isinstance(foot["ground"], (int, float)), (name, foot)
        assert abs(foot["ground"]) < 1e-6, (name, foot)  # the flat ground
        # Standing idle on flat ground the soles are on it, within 3 cm, IK or not.
        assert abs(foot["sole"][1] - foot["ground"]) < 0.03, (name, foot)
assert on["ik"]["enabled"] and on["ik"]["weight"] > 0.99, on["ik"]
assert not off["ik"]["enabled"] and off["ik"]["weight"] == 0, off["ik"]
assert "by names" in on["ik"]["legs"], on["ik"]
assert "by flags" in flags["ik"]["legs"], flags["ik"]
# Left foot first: the hero's left is its +x, and at heading 0 that is world +x.
assert on["feet"][0]["sole"][0] > on["feet"][1]["sole"][0], on["feet"]
PY

if "${walker[@]}" --ik-legs "nope,lower_leg_l,foot_l;upper_leg_r,lower_leg_r,foot_r" \
  >/dev/null 2>"$WORK/bad_bone.err"; then
  fail "--ik-legs with an unknown bone was accepted"
fi
grep -q "hero.*--ik-legs: no bone named 'nope'" "$WORK/bad_bone.err" ||
  fail "unclear --ik-legs error: $(cat "$WORK/bad_bone.err")"
if "${walker[@]}" --ik-legs "upper_leg_l,lower_leg_l" >/dev/null 2>"$WORK/bad_spec.err"; then
  fail "--ik-legs without two legs was accepted"
fi
grep -q "bad --ik-legs" "$WORK/bad_spec.err" || fail "unclear --ik-legs error: $(cat "$WORK/bad_spec.err")"

# A two-bone arm has no legs: it plays, without IK, with one warning.
"${walker[@]}" --model "$SRC/tests/data/two_bone.gltf" --stats "$WORK/arm.json" \
  >/dev/null 2>"$WORK/arm.err" || fail "a model without legs failed: $(cat "$WORK/arm.err")"
[ "$(grep -c "no legs found" "$WORK/arm.err")" = 1 ] ||
  fail "expected one warning for a model without legs: $(cat "$WORK/arm.err")"
python3 -c "import json,sys; s=json.load(open(sys.argv[1])); assert s['feet'] == [] and not s['ik']['enabled'], s" \
  "$WORK/arm.json" || fail "a model without legs reports feet"
echo "ok"
