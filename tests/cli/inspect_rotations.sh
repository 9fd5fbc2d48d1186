# `versor inspect`'s rotations: each frame's Euler angles in the order asked for (which paste
# back into a scene as the same rotation), each keyed rotation's place against the great arc
# between its keys, and on scenes/gimbal-lock.json what Euler blending loses: the slerped knot
# never leaves the great arc, the Euler-blended one strays 33.67 degrees from it.
# Usage: inspect_rotations.sh VERSOR_EXE SCENES_DIR
source "$(dirname "$0")/lib.sh"
SCENES=${2:?usage: $0 VERSOR_EXE SCENES_DIR}

run_versor inspect "$SCENES/gimbal-lock.json" --frames 1-48x12,48
expect_status 0
table=$(cat "$WORK/.stdout")
# Half way (frame 25 of 1-48 is 24/47 of the way): slerp's turn is 24/47 of the 90 degrees.
grep -qF 'slerp frames 1-48 at 0.510638: turned 45.957447 of 90 deg, off the great arc 0 (Euler blend 33.668059)' \
    <<<"$table" || fail "frame 25 of the slerped knot is not on the great arc: $table"
grep -qE 'euler frames 1-48 at 0\.510638: turned 65\.[0-9]+ of 90 deg, off the great arc 33\.668059 \(Euler blend 33\.668059\)' \
    <<<"$table" || fail "frame 25 of the Euler-blended knot is not 33.67 degrees off the arc: $table"
# The end key, (90, 90, 90) in XYZ, is gimbal-locked: 90 about y, printed as the third angle 0.
grep -qF 'euler [0, 90, 0] XYZ extrinsic' <<<"$table" || fail "frame 48 is not 90 degrees about y: $table"
grep -qF 'largest angle off the great arc over these frames' <<<"$table" || fail "no summary: $table"
grep -qE '^  euler \(left\) +33\.668059 \(33\.668059\)$' <<<"$table" || fail "no largest for the Euler knot: $table"
grep -qE '^  slerp \(right\) +0 \(33\.668059\)$' <<<"$table" || fail "the slerped knot leaves the great arc: $table"
# No signed zeros, in any number format (-0, -0.0, -0.000000).
if grep -qE -- '-0(\.0*)?([^.0-9]|$)' <<<"$table"; then fail "the table prints -0: $(grep -E -- '-0(\.0*)?([^.0-9]|$)' <<<"$table")"; fi

run_versor inspect "$SCENES/gimbal-lock.json" --json
expect_status 0
if grep -qE -- '-0(\.0*)?([^.0-9]|$)' "$WORK/.stdout"; then fail "the JSON prints -0: $(grep -E -- '-0(\.0*)?([^.0-9]|$)' "$WORK/.stdout")"; fi
python3 - "$WORK/.stdout" <<'PY' || fail "inspect --json's rotations are not as documented"
import json, sys
d = json.load(open(sys.argv[1]))
largest = {t["name"]: t for t in d["largest_off_great_arc"]}
assert set(largest) == {"euler (left)", "slerp (right)"}, largest  # the camera and the rest hold still
assert largest["slerp (right)"]["off_degrees"] < 1e-12, largest
assert abs(largest["euler (left)"]["off_degrees"] - 33.668059) < 1e-6, largest
frame = d["frames"][24]
objects = {o["name"]: o for o in frame["objects"]}
arc = objects["slerp (right)"]["great_arc"]
assert arc["interpolation"] == "slerp" and arc["path"] == "shortest" and arc["key_frames"] == [1, 48], arc
assert abs(arc["fraction"] - 24 / 47) < 1e-15 and abs(arc["arc_degrees"] - 90) < 1e-12, arc
assert abs(arc["turned_degrees"] - 90 * 24 / 47) < 1e-9 and arc["off_degrees"] < 1e-12, arc
assert abs(arc["euler_blend_off_degrees"] - 33.668059) < 1e-6, arc
assert objects["floor"]["great_arc"] is None and frame["camera"]["great_arc"] is None
assert objects["floor"]["euler_rotation"] == {"euler": [0, 0, 0], "order": "XYZ", "convention": "extrinsic"}
PY

# The angles paste back: each frame's "euler_rotation" written as a fixed rotation is the same
# rotation (q or -q) to 1e-12, in every order and convention.
for order in XYZ XZY YXZ YZX ZXY ZYX; do
    for convention in extrinsic intrinsic; do
        run_versor inspect "$SCENES/gimbal-lock.json" --json --frames 7,25,48 --euler "$order" --euler-convention "$convention"
        expect_status 0
        cp "$WORK/.stdout" inspected.json
        python3 - inspected.json pasted.json <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
objects = [{"name": f"{f['frame']}", "shape": "box", "material": "white", "rotation": o["euler_rotation"]}
           for f in d["frames"] for o in f["objects"] if o["name"] == "euler (left)"]
json.dump({"camera": {"position": [0, 0, 5]}, "materials": {"white": {"type": "diffuse"}}, "objects": objects},
          open(sys.argv[2], "w"))
PY
        run_versor inspect pasted.json --json
        expect_status 0
        python3 - inspected.json "$WORK/.stdout" <<'PY' || fail "$order $convention angles do not paste back as the rotation"
import json, sys
inspected = json.load(open(sys.argv[1]))
pasted = json.load(open(sys.argv[2]))["frames"][0]["objects"]
wanted = [o["quaternion"] for f in inspected["frames"] for o in f["objects"] if o["name"] == "euler (left)"]
for want, got in zip(wanted, (o["quaternion"] for o in pasted)):
    dot = sum(a * b for a, b in zip(want, got))
    assert max(abs(a - (b if dot >= 0 else -b)) for a, b in zip(want, got)) < 1e-12, (want, got)
PY
    done
done

# Intrinsic ZYX is extrinsic XYZ, with the same angles per axis.
run_versor inspect "$SCENES/gimbal-lock.json" --frame 25 --euler ZYX --euler-convention intrinsic
expect_status 0
intrinsic=$(grep -o 'euler \[[^]]*\]' "$WORK/.stdout")
run_versor inspect "$SCENES/gimbal-lock.json" --frame 25
extrinsic=$(grep -o 'euler \[[^]]*\]' "$WORK/.stdout")
[[ "$intrinsic" == "$extrinsic" ]] || fail "intrinsic ZYX is not extrinsic XYZ: $intrinsic against $extrinsic"

# Past 90 degrees about y, extrinsic XYZ turns x and z by a half turn, which the table always
# writes as 180 (rounding made it -180 on every other frame).
run_versor inspect "$SCENES/turntable-knot.json" --frames 14-16
expect_status 0
[[ $(grep -c 'euler \[-160, [0-9.]*, 180\]' "$WORK/.stdout") == 3 ]] ||
    fail "the knot's half turns about z are not all 180: $(grep 'euler \[' "$WORK/.stdout")"

# The scene's names, with the loader's did-you-mean; a bad value is a bad command line.
run_versor inspect "$SCENES/gimbal-lock.json" --euler xyz
expect_status 2
expect_stderr_contains 'versor: error: inspect: --euler: expected one of "XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", found "xyz"; did you mean "XYZ"?'
run_versor inspect "$SCENES/gimbal-lock.json" --euler-convention intrinsik
expect_status 2
expect_stderr_contains 'did you mean "intrinsic"?'
exit 0
