# `versor turntable` refuses bad input with a message that names the problem and the exit code
# for it (2 for every bad command-line value, whether the argument parser or a later check finds
# it; 1 for the rest), and leaves nothing behind: no scene file, no frames, no folders.
# Usage: turntable_bad_input.sh VERSOR_EXE KIND
source "$(dirname "$0")/lib.sh"
KIND=${2:?usage: $0 VERSOR_EXE KIND}
DATA=$(realpath "$(dirname "$0")/../data/turntable")
cp "$DATA/offset_box.obj" box.obj
echo "not a folder" >blocker
small=(--frames 2 --resolution 8x6 --spp 1)

case "$KIND" in
missing_obj)  # said once, in the mesh reader's words: no "versor: error: nowhere.obj: error:"
    run_versor turntable nowhere.obj "${small[@]}"
    expect_status 1
    expect_stderr_matches "^nowhere\.obj: error: cannot open: No such file or directory$" ;;
too_many_turns)  # beyond the 12,000,000 degrees a spin may turn: refused before any folder is made
    run_versor turntable box.obj "${small[@]}" --turns 40000
    expect_status 2
    expect_stderr_contains "--turns: expected at most 33333.3 turns (12000000 degrees), found 40000" ;;
latin1_model)  # a name that is not UTF-8 cannot go into the scene file (JSON): said, not a crash
    cp box.obj "$(printf 'caf\xe9.obj')"
    run_versor turntable "$(printf 'caf\xe9.obj')" "${small[@]}"
    expect_status 1
    expect_stderr_contains "the model's name is not valid UTF-8"
    rm "$(printf 'caf\xe9.obj')" ;;
huge_resolution)  # more memory than there is: refused before the scene file and folders are made
    run_versor turntable box.obj --frames 2 --spp 1 --resolution 65536x65536
    expect_status 1
    expect_stderr_contains "a 65536x65536 frame needs about"
    expect_stderr_contains "is available" ;;
malformed_obj)
    printf 'v 0 0 0\nv 1 0 0\nv 0 1 zero\nf 1 2 3\n' >bad.obj
    run_versor turntable bad.obj "${small[@]}"
    expect_status 1
    expect_stderr_contains "bad.obj:3:" ;;
no_faces)
    cp "$DATA/no_faces.obj" .
    run_versor turntable no_faces.obj "${small[@]}"
    expect_status 1
    expect_stderr_contains "no_faces.obj"
    expect_stderr_contains "face" ;;
single_point)
    cp "$DATA/point.obj" .
    run_versor turntable point.obj "${small[@]}"
    expect_status 1
    expect_stderr_contains "point.obj: every vertex is at the same point" ;;
bad_axis)
    run_versor turntable box.obj "${small[@]}" --axis up
    expect_status 2
    expect_stderr_contains "--axis: expected x, y, z or a vector" ;;
zero_axis)
    run_versor turntable box.obj "${small[@]}" --axis 0,0,0
    expect_status 2
    expect_stderr_contains "has no direction" ;;
infinite_axis)  # a number past the largest double is not finite: said, not a std::out_of_range
    run_versor turntable box.obj "${small[@]}" --axis 1e999,0,0
    expect_status 2
    expect_stderr_contains "has no direction (or is not finite)" ;;
zero_turns)
    run_versor turntable box.obj "${small[@]}" --turns 0
    expect_status 2
    expect_stderr_contains "--turns" ;;
bad_resolution)
    run_versor turntable box.obj --resolution 0x10
    expect_status 2
    expect_stderr_contains "--resolution" ;;
elevation_range)
    run_versor turntable box.obj "${small[@]}" --elevation 95
    expect_status 2
    expect_stderr_contains "--elevation" ;;
camera_under_ground)
    run_versor turntable box.obj "${small[@]}" --elevation -60
    expect_status 2
    expect_stderr_contains "under the ground" ;;
bad_up)
    run_versor turntable box.obj "${small[@]}" --up w
    expect_status 2
    expect_stderr_contains "--up: expected x, y, z, -x, -y or -z (the model's axis that points up), found \"w\"" ;;
bad_rotate)  # located in the rotation's own text, as a scene file's error is
    run_versor turntable box.obj "${small[@]}" --rotate '{"axis": [0, 1, 0], "angel": 90}'
    expect_status 2
    expect_stderr_contains "--rotate"
    expect_stderr_contains "angel" ;;
fov_and_focal_length)
    run_versor turntable box.obj "${small[@]}" --fov 40 --focal-length 50
    expect_status 2
    expect_stderr_contains "--focal-length" ;;
bad_margin)
    run_versor turntable box.obj "${small[@]}" --margin 1.5
    expect_status 2
    expect_stderr_contains "--margin" ;;
bad_ground)
    run_versor turntable box.obj "${small[@]}" --ground floor
    expect_status 2
    expect_stderr_contains "--ground"
    expect_stderr_contains "floor" ;;
bad_background)  # refused before any folder is made
    run_versor turntable box.obj "${small[@]}" --background 0.2,0.2
    expect_status 2
    expect_stderr_contains "--background: expected transparent, a linear colour R,G,B such as 0.2,0.2,0.25, or an sRGB hex colour such as #334455, found \"0.2,0.2\"" ;;
bad_preview)
    run_versor turntable box.obj "${small[@]}" --preview avi
    expect_status 2
    expect_stderr_contains "--preview" ;;
scene_under_a_file)
    run_versor turntable box.obj "${small[@]}" --scene-out blocker/box.json
    expect_status 1
    expect_stderr_contains "blocker" ;;
frames_under_a_file)
    run_versor turntable box.obj "${small[@]}" -o blocker/f.####.exr
    expect_status 1
    expect_stderr_contains "blocker" ;;
missing_env)
    run_versor turntable box.obj "${small[@]}" --env sky-nowhere.exr
    expect_status 1
    expect_stderr_contains "sky-nowhere.exr: --env: No such file or directory" ;;
fifo_env)  # refused before it is opened, which would block
    mkfifo sky.exr
    run_versor turntable box.obj "${small[@]}" --env sky.exr
    expect_status 1
    expect_stderr_contains "sky.exr: --env: not a regular file (a FIFO)"
    rm sky.exr ;;
*)
    fail "unknown kind $KIND" ;;
esac
# Nothing was written: only what the test itself made is here.
found=$(ls -A | grep -vxE '\.stderr|\.stdout|box\.obj|blocker|bad\.obj|no_faces\.obj|point\.obj' || true)
[[ -z "$found" ]] || fail "left behind: $found"
[[ "$(cat blocker)" == "not a folder" ]] || fail "the regular file in the way was changed"
exit 0
