# `versor inspect`: per frame, t and each object's interpolated quaternion and row-major
# object-to-world matrix, as a table (numbers as a person writes them) or as JSON; frames outside
# the animation are an error. The Euler angles and great arcs: inspect_rotations.sh.
source "$(dirname "$0")/lib.sh"

# A quarter turn about +y over frames 1-3 (45 degrees at frame 2), moving up 2 units.
cat >keyed.json <<'JSON'
{
  "animation": { "first_frame": 1, "last_frame": 3 },
  "camera": { "position": [0, 0, 5] },
  "materials": { "white": { "type": "diffuse" } },
  "objects": [ { "name": "box", "shape": "box", "material": "white",
                 "translation": { "start": [0, 0, 0], "end": [0, 2, 0] },
                 "orientation": { "start": [0, 0, 0, 1], "end": [0, 0.7071067811865476, 0, 0.7071067811865476] } } ]
}
JSON
run_versor inspect keyed.json --frame 2 --json
expect_status 0
json=$(tr -d ' \n' <"$WORK/.stdout")
[[ "$json" == *'"frame":2,'* ]] || fail "no frame 2 in: $json"
[[ "$json" == *'"t":0.5'* ]] || fail "frame 2 is not at t = 0.5: $json"
# sin(22.5 deg) and cos(22.5 deg): the half-way slerp about +y, to the last digit printed.
[[ "$json" == *'"quaternion":[0.0,0.3826834323650898,0.0,0.9238795325112867]'* ]] ||
    fail "frame 2's quaternion is not the 45-degree turn: $json"
# Row-major, translation in the last column: the middle row ends in y = 1.
[[ "$json" == *'[0.0,1.0,0.0,1.0]'* ]] || fail "frame 2's matrix does not carry y = 1 in its second row: $json"

# Every frame, written one at a time: still one JSON document with the frames in order.
run_versor inspect keyed.json --json
expect_status 0
python3 -c 'import json, sys; d = json.load(sys.stdin); assert [f["frame"] for f in d["frames"]] == [1, 2, 3], d; assert d["last_frame"] == 3 and d["scene"] == "keyed.json", d' <"$WORK/.stdout" ||
    fail "inspect --json is not one document of frames 1-3: $(cat "$WORK/.stdout")"

run_versor inspect keyed.json
expect_status 0
[[ $(grep -c '^frame ' "$WORK/.stdout") == 3 ]] || fail "the table does not list frames 1-3: $(cat "$WORK/.stdout")"

# The table writes numbers as a person does: six decimals without trailing zeros, never -0 (the
# quaternion's zero x, z and the matrix's rounding noise were "-0.000000").
run_versor inspect keyed.json --frame 2
expect_status 0
table=$(cat "$WORK/.stdout")
grep -qF 'frame 2  t = 0.5' <<<"$table" || fail "no frame 2 at t = 0.5: $table"
grep -qF 'box                  q [0, 0.382683, 0, 0.92388]  t [0, 1, 0]' <<<"$table" ||
    fail "frame 2's quaternion and translation are not as a person writes them: $table"
grep -qF 'euler [0, 45, 0] XYZ extrinsic' <<<"$table" || fail "frame 2 is not 45 degrees about y: $table"
grep -qF 'slerp frames 1-3 at 0.5: turned 45 of 90 deg, off the great arc 0 (Euler blend 0)' <<<"$table" ||
    fail "frame 2 is not half way along the great arc: $table"
grep -qF '|   0.707107   0          0.707107   0        |' <<<"$table" ||
    fail "the matrix's first row is not lined up at the decimal point: $table"
if grep -qE -- '-0(\.0*)?([^.0-9]|$)' <<<"$table"; then fail "the table prints -0: $table"; fi

run_versor inspect keyed.json --frames 2-5
expect_status 2
expect_stderr_contains "frame 4 is outside the animation (frames 1-3)"
exit 0
