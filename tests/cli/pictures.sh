# Pictures for people to look at: `-o out.png|.jpg|.tif` writes that format through the display
# view (--view standard|filmic) at --exposure, instead of the EXR; PNG and TIFF keep alpha, JPEG
# drops it; the same command gives the same bytes, also from a copy of the executable elsewhere;
# a picture sequence resumes; bad views and exposures are bad command lines (exit 2) or located
# scene errors (exit 1).
source "$(dirname "$0")/lib.sh"

write_small_scene scene.json

# Runs a copy of versor (not $VERSOR) as run_versor does.
run_versor_copy() {
    set +e
    "$@" >"$WORK/.stdout" 2>"$STDERR_FILE"
    STATUS=$?
    set -e
}

# oiiotool's one-line summary of a file, without its name: "16 x 16, 4 channel, uint8 png".
summary() { oiiotool --info "$1" | sed -E 's/^[^:]*: *//; s/  +/ /g'; }

expect_summary() {
    local found
    found=$(summary "$1") || fail "$1 is not a readable image"
    [[ "$found" == "$2" ]] || fail "expected $1 to be \"$2\", found \"$found\""
}

run_versor render scene.json -q -o out.png
expect_status 0
expect_summary out.png "16 x 16, 4 channel, uint8 png"
run_versor render scene.json -q -o out.jpg
expect_status 0
expect_summary out.jpg "16 x 16, 3 channel, uint8 jpeg"
run_versor render scene.json -q -o out.TIFF
expect_status 0
expect_summary out.TIFF "16 x 16, 4 channel, uint16 tiff"
expect_dir_holds . .stderr .stdout scene.json out.png out.jpg out.TIFF

# The config is compiled in: a copy of the executable and its module elsewhere (as installed)
# makes the same pictures, and OpenColorIO's own $OCIO variable is never read.
mkdir installed
cp "$VERSOR" "$(dirname "$VERSOR")/libversor_oiio.so" installed/
for name in installed.png installed.TIFF installed.jpg; do
    OCIO=/nonexistent/config.ocio run_versor_copy installed/versor render scene.json -q -o "$name"
    expect_status 0
done
cmp -s out.png installed.png || fail "the copied executable made another PNG"
cmp -s out.TIFF installed.TIFF || fail "the copied executable made another TIFF"
cmp -s out.jpg installed.jpg || fail "the copied executable made another JPEG"
rm -r installed installed.png installed.TIFF installed.jpg

# The same render gives the same bytes; the view and the exposure change them.
run_versor render scene.json -q -o again.png --threads 1
expect_status 0
cmp -s out.png again.png || fail "the same render at another thread count gave another PNG"
run_versor render scene.json -q -o filmic.png --view filmic
cmp -s out.png filmic.png || fail "filmic is not the default view"
run_versor render scene.json -q -o standard.png --view standard
expect_status 0
run_versor render scene.json -q -o brighter.png --view standard --exposure 1
expect_status 0
cmp -s standard.png filmic.png && fail "--view standard gave the same picture as filmic"
cmp -s standard.png brighter.png && fail "--exposure 1 gave the same picture as exposure 0"
# One stop up is twice the light: the standard view's pixels are brighter everywhere or clipped.
oiiotool brighter.png standard.png --sub --rangecheck 0,0,0,0 1,1,1,1 >range.txt 2>&1 ||
    fail "oiiotool could not subtract the pictures"
grep -qE "^ *0 +< 0,0,0,0" range.txt || fail "a pixel got darker with more exposure: $(cat range.txt)"
# The scene's "output" block sets the same.
sed 's|"render"|"output": { "path": "scene-standard.png", "view": "standard", "exposure": 1 }, "render"|' \
    scene.json >standard-scene.json
run_versor render standard-scene.json -q
expect_status 0
cmp -s scene-standard.png brighter.png || fail "\"view\"/\"exposure\" in the scene differ from --view/--exposure"

# A picture frame has no preview beside it (it is one); an EXR frame's preview uses the view.
sed 's|"render"|"output": { "preview": true }, "render"|' scene.json >preview-scene.json
mkdir p && cd p
run_versor render ../preview-scene.json -q -o frame.png --view standard
expect_status 0
expect_dir_holds . frame.png
run_versor render ../preview-scene.json -q -o frame.exr --view standard
expect_status 0
cmp -s frame.png ../standard.png || fail "the preview beside the EXR is not the standard view's picture"
expect_summary frame.exr "16 x 16, 4 channel, half openexr"
cd ..

# A picture sequence resumes: complete frames are skipped, a missing one is rendered.
sed 's|"render"|"animation": { "first_frame": 1, "last_frame": 3 }, "output": { "path": "seq/s.####.png" }, "render"|' \
    scene.json >seq.json
run_versor render seq.json -q
expect_status 0
expect_dir_holds seq s.0001.png s.0002.png s.0003.png
rm seq/s.0002.png
cp seq/s.0001.png first.png
run_versor render seq.json --resume
expect_status 0
expect_stderr_contains "frame 1 (1/3): already complete, skipped"
expect_stderr_contains "skipped 2 frames already complete (--resume)"
expect_dir_holds seq s.0001.png s.0002.png s.0003.png
cmp -s seq/s.0001.png first.png || fail "a skipped frame was rewritten"

# The turntable's contact sheet goes through the view and exposure too (its frames stay EXR).
cp "$(dirname "$0")/../data/turntable/offset_box.obj" box.obj
run_versor turntable box.obj --frames 2 --resolution 24x16 --spp 1 -q
expect_status 0
cp renders/box-turntable/box-contact-sheet.png filmic-sheet.png
run_versor turntable box.obj --frames 2 --resolution 24x16 --spp 1 -q --force --view standard --exposure 1
expect_status 0
expect_summary renders/box-turntable/box.0001.exr "24 x 16, 4 channel, half openexr"
cmp -s filmic-sheet.png renders/box-turntable/box-contact-sheet.png &&
    fail "--view standard --exposure 1 gave the turntable the same contact sheet"

# Bad views and exposures: exit 2 on the command line, with a suggestion; located in a scene.
run_versor render scene.json -q -o bad.png --view filmc
expect_status 2
expect_stderr_contains "did you mean \"filmic\"?"
for exposure in nan inf 65 x; do
    run_versor render scene.json -q -o bad.png --exposure "$exposure"
    expect_status 2
    expect_stderr_contains "--exposure"
done
run_versor turntable scene.json --view Standard --no-render
expect_status 2
expect_stderr_contains "did you mean \"standard\"?"
echo "scene.json -o bad.png --view log" >jobs.txt
run_versor batch --job-file jobs.txt -q --report report.json
expect_status 2
expect_stderr_contains "jobs.txt:1"
expect_stderr_contains "--view: no view \"log\""
sed 's|"render"|"output": { "view": "agx" }, "render"|' scene.json >bad-view.json
run_versor render bad-view.json -q -o bad.png
expect_status 1
expect_stderr_contains "/output/view"
sed 's|"render"|"output": { "exposure": 100 }, "render"|' scene.json >bad-exposure.json
run_versor render bad-exposure.json -q -o bad.png
expect_status 1
expect_stderr_contains "/output/exposure"
[[ ! -e bad.png ]] || fail "a refused render wrote bad.png"
echo PASS
