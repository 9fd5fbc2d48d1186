# `versor turntable`: one command from an OBJ to a scene file, its frames and a contact sheet;
# the scene file renders the same frames with `versor render`; an existing scene file is kept
# unless --force; --no-render writes the scene alone.
source "$(dirname "$0")/lib.sh"
DATA=$(realpath "$(dirname "$0")/../data/turntable")

cp "$DATA/offset_box.obj" box.obj
run_versor turntable box.obj --frames 4 --resolution 40x30 --spp 2
expect_status 0
expect_stderr_contains "wrote renders/box-turntable/box.json: 4 frames, 1 turn about +y"
expect_stderr_contains "contact sheet of frames 1-4 (4 of 4"
expect_dir_holds renders box-turntable
expect_dir_holds renders/box-turntable box.json box.0001.exr box.0002.exr box.0003.exr box.0004.exr box-contact-sheet.png
grep -qF '"mesh": "../../box.obj"' renders/box-turntable/box.json || fail "the scene does not refer to the OBJ relative to itself"
grep -qF '"spin": { "axis": [0, 1, 0], "turns": 1 }' renders/box-turntable/box.json || fail "the model does not spin about +y"
# The model is far from its origin: it turns about its box centre, its pivot.
grep -qF '"pivot": [3, 5, -2]' renders/box-turntable/box.json || fail "the model does not turn about its box centre"
grep -qF '"translation": [-3, -5, 2]' renders/box-turntable/box.json || fail "the box centre is not moved to the origin"
if grep -q "warning" "$STDERR_FILE"; then fail "unexpected warning: $(cat "$STDERR_FILE")"; fi

# Four thumbnails of 40x30 in a 2x2 grid with 4-pixel gutters: 92 x 72.
info=$(oiiotool --info renders/box-turntable/box-contact-sheet.png)
[[ "$info" =~ 92\ x\ +72, ]] || fail "unexpected contact sheet size: $info"

# The scene file is an ordinary scene: `versor render` makes the same frames (the headers
# differ only in render time).
run_versor render renders/box-turntable/box.json -o again/box.####.exr --threads 1
expect_status 0
for f in 1 2 3 4; do
    [[ $(oiiotool "again/box.000$f.exr" "renders/box-turntable/box.000$f.exr" --diff 2>&1 | grep -c PASS) == 1 ]] ||
        fail "frame $f rendered from the written scene differs from the turntable's"
done
oiiotool renders/box-turntable/box.0001.exr renders/box-turntable/box.0002.exr --diff >/dev/null 2>&1 &&
    fail "frames 1 and 2 are identical: the model did not turn"

# Again without --force: refused, the (possibly tweaked) scene file untouched, nothing rendered.
echo ' ' >>renders/box-turntable/box.json
cp renders/box-turntable/box.json tweaked.json
cp renders/box-turntable/box.0001.exr before.exr
run_versor turntable box.obj --frames 4 --resolution 40x30 --spp 1
expect_status 1
expect_stderr_contains "renders/box-turntable/box.json: the scene file already exists"
expect_stderr_contains "--force"
cmp -s renders/box-turntable/box.json tweaked.json || fail "the existing scene file was changed"
cmp -s renders/box-turntable/box.0001.exr before.exr || fail "a frame was rendered although the scene was refused"

# --force overwrites it.
run_versor turntable box.obj --frames 4 --resolution 40x30 --spp 1 --force -q
expect_status 0
cmp -s renders/box-turntable/box.json tweaked.json && fail "--force did not rewrite the scene file"
if grep -v "warning" "$STDERR_FILE" | grep -q .; then fail "-q printed more than warnings"; fi

# --no-render, --scene-out and -o: the scene alone, its paths relative to it.
mkdir models && cp "$DATA/two_parts.obj" "$DATA/two_parts.mtl" models/
run_versor turntable models/two_parts.obj --no-render --scene-out shots/parts.json -o shots/frames/p.###.exr --axis 1,1,0 --turns -2
expect_status 0
expect_dir_holds shots parts.json
grep -qF '"mesh": "../models/two_parts.obj"' shots/parts.json || fail "--scene-out: the mesh path is not relative to the scene"
grep -qF '"path": "frames/p.###.exr"' shots/parts.json || fail "-o: the pattern is not relative to the scene"
grep -qF '"materials": { "bare": "clay" }' shots/parts.json || fail "the MTL's slot lost its material or the bare one got none"
grep -qF '"turns": -2' shots/parts.json || fail "--turns -2 is not in the scene"
expect_stderr_contains "render it with: versor render shots/parts.json"
run_versor render shots/parts.json --frames 1 --resolution 8x8 --spp 1 -q
expect_status 0
[[ -f shots/frames/p.001.exr ]] || fail "the --no-render scene does not render"

# --clay and --env: clay everywhere; the environment map instead of the three lights.
run_versor turntable models/two_parts.obj --no-render --scene-out clay.json --clay --env "$DATA/../../../scenes/environments/sky.exr"
expect_status 0
grep -qF '"material": "clay"' clay.json || fail "--clay did not put clay on the model"
grep -qF '"map": "' clay.json || fail "--env is not in the scene"
grep -q 'emissive' clay.json && fail "--env kept the studio lights"

# --up z stands a Z-up model upright (its z onto the studio's y, as Blender's exporters turn it);
# --rotate turns it after that; frames and sheet are named after --scene-out's file, not the model.
printf 'v -0.2 -0.1 0\nv 0.2 -0.1 0\nv -0.2 0.1 0\nv 0.2 0.1 0\nv -0.2 -0.1 1.5\nv 0.2 -0.1 1.5\nv -0.2 0.1 1.5\nv 0.2 0.1 1.5\n' >figure.obj
printf 'f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n' >>figure.obj
run_versor turntable figure.obj --up z --rotate '{"axis": [0, 1, 0], "angle": 90}' --frames 2 --resolution 40x30 --spp 1 \
    --scene-out standing/shot.json --seed 7 --max-depth 3 --focal-length 50 --margin 0.1
expect_status 0
expect_dir_holds standing shot.json shot.0001.exr shot.0002.exr shot-contact-sheet.png
# Rx(-90) then Ry(90): the quaternion (-1/2, 1/2, 1/2, 1/2).
grep -qF '"rotation": [-0.5, 0.5, 0.5, 0.5]' standing/shot.json || fail "--up z --rotate: not the rest rotation expected: $(grep rotation standing/shot.json | head -1)"
grep -qF '"seed": 7' standing/shot.json || fail "--seed is not in the scene"
grep -qF '"max_depth": 3' standing/shot.json || fail "--max-depth is not in the scene"
# 50 mm on 36 mm film across 40 pixels: 2 atan(18/50 * 30/40) = 30.22 degrees vertically.
grep -qE '"fov": 30\.219' standing/shot.json || fail "--focal-length 50 is not a 30.22 degree field of view: $(grep fov standing/shot.json)"
# Standing, the model's height (1.5) is the studio's: the ground is 0.75 under the pivot.
grep -qE '"translation": \[0, -0\.75(0*[0-9]*)?, 0\]' standing/shot.json ||
    fail "the ground is not under a standing model: $(grep -m1 '"translation"' standing/shot.json)"
exit 0
