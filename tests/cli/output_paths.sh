# Where the frame goes: missing folders of the output path are created; a path that cannot be
# written (under a regular file, or naming a folder) is an error naming the path that leaves
# nothing behind, not even a temporary file.
source "$(dirname "$0")/lib.sh"

write_small_scene scene.json

# Missing folders are created, and they end up holding the frame alone.
run_versor render scene.json -q -o new/deeper/frame.exr
expect_status 0
expect_dir_holds new deeper
expect_dir_holds new/deeper frame.exr
oiiotool --info new/deeper/frame.exr >/dev/null || fail "new/deeper/frame.exr is not a readable image"

# Under /dev/null, which is not a folder.
run_versor render scene.json -q -o /dev/null/x.exr
expect_status 1
expect_stderr_contains "/dev/null/x.exr"
[[ -c /dev/null ]] || fail "/dev/null is no longer a character device"

# Under a regular file of ours, so that "nothing behind" can be checked.
echo "not a folder" >blocker
mkdir out
run_versor render scene.json -q -o blocker/frame.exr
expect_status 1
expect_stderr_contains "blocker/frame.exr"
[[ "$(cat blocker)" == "not a folder" ]] || fail "the regular file in the way was changed"

# The output name is a folder: the temporary file can be written beside it, but the final
# rename fails, and the temporary must go.
mkdir out/frame.exr
run_versor render scene.json -q -o out/frame.exr
expect_status 1
expect_stderr_contains "out/frame.exr"
expect_dir_holds out frame.exr
expect_empty_dir out/frame.exr
expect_dir_holds . .stderr .stdout blocker new out scene.json
