# Rendering an animation from the command line: every frame to its numbered file, a chosen
# list of frames, bad frame lists, --resume skipping complete frames and re-rendering stale or
# partial ones, and an interrupt that keeps finished frames and leaves no partial one.
source "$(dirname "$0")/lib.sh"

cat >spin.json <<'JSON'
{
  "animation": { "first_frame": 1, "last_frame": 6 },
  "camera": { "position": [0, 1, 4], "look_at": [0, 0.5, 0] },
  "film": { "resolution": [16, 16], "spp": 2 },
  "output": { "path": "out/spin.####.exr" },
  "materials": { "white": { "type": "diffuse" } },
  "objects": [ { "shape": "box", "material": "white", "translation": [0, 0.5, 0], "spin": { "turns": 1 } } ],
  "environment": { "color": [1, 1, 1] }
}
JSON

# Every frame, one file each, the frame number in the header.
run_versor render spin.json
expect_status 0
expect_dir_holds out spin.0001.exr spin.0002.exr spin.0003.exr spin.0004.exr spin.0005.exr spin.0006.exr
expect_stderr_contains "frames 1-6 are in out/spin.####.exr"
[[ $(attribute_of "$(oiiotool --info -v out/spin.0004.exr)" frame) == 4 ]] || fail "spin.0004.exr does not record frame 4"

# Frames differ (the box turns), and a frame is the same when rendered again alone.
cmp -s out/spin.0001.exr out/spin.0002.exr && fail "frames 1 and 2 are identical: the box did not turn"
run_versor render spin.json --frame 3 -o again/spin.%04d.exr --threads 1
expect_status 0
expect_dir_holds again spin.0003.exr
expect_stderr_contains "frame 3 is in again/spin.0003.exr"
expect_stderr_contains " M samples/s, "
[[ $(oiiotool again/spin.0003.exr out/spin.0003.exr --diff 2>&1 | grep -c PASS) == 1 ]] ||
    fail "frame 3 rendered alone differs from frame 3 of the sequence"

# A list with ranges and steps; frames outside the animation and bad lists are command-line
# errors (exit 2) that quote the list, and nothing is written for them.
run_versor render spin.json --frames 1-5x2,6 -o list/f.#.exr
expect_status 0
expect_dir_holds list f.1.exr f.3.exr f.5.exr f.6.exr
run_versor render spin.json --frames 0-3 -o bad/f.#.exr
expect_status 2
expect_stderr_contains "frame 0 is outside"
[[ ! -e bad ]] || fail "a rejected frame list created the output folder"
run_versor render spin.json --frames 2-1x0 -o bad/f.#.exr
expect_status 2
expect_stderr_contains "--frames"
run_versor render spin.json --frames 1 --frame 2
expect_status 2

# --resume: complete frames are skipped, a stale one (other settings) and a partial one
# (cut short) are rendered again.
cp out/spin.0002.exr before2.exr
run_versor render spin.json --resume
expect_status 0
expect_stderr_contains "skipped 6 frames already complete"
head -c 300 out/spin.0005.exr >cut && mv cut out/spin.0005.exr
run_versor render spin.json --resume
expect_status 0
expect_stderr_contains "rendered 1 frame"
oiiotool --info out/spin.0005.exr >/dev/null || fail "the partial frame 5 was not rendered again"
cmp -s out/spin.0002.exr before2.exr || fail "--resume rewrote the complete frame 2"
run_versor render spin.json --resume --spp 3
expect_status 0
expect_stderr_contains "rendered 6 frames"

# A still scene rejects frame options (exit 2, a bad command line).
write_small_scene still.json
run_versor render still.json --frame 1
expect_status 2
expect_stderr_contains "has no \"animation\" section"

# Ctrl-C during a later frame: the frames finished before it stay, nothing partial is left.
# Frame 1 is quick (the room is far behind the camera: every ray escapes); frames 2 and 3 put
# the camera inside the room, where every path bounces, so they take many seconds each.
cat >slow.json <<'JSON'
{
  "animation": { "first_frame": 1, "last_frame": 3 },
  "camera": { "position": [0, 0, 0] },
  "film": { "resolution": [100, 100], "spp": 256 },
  "render": { "max_depth": 16, "rr_start_depth": 16 },
  "output": { "path": "slow/f.##.exr" },
  "materials": { "white": { "type": "diffuse", "albedo": [0.9, 0.9, 0.9] } },
  "objects": [ { "name": "room", "shape": "box", "material": "white",
                 "interpolation": { "translation": "step" },
                 "keyframes": [ { "frame": 1, "translation": [0, 0, 1000], "scale": 10 },
                                { "frame": 2, "translation": [0, 0, 0] } ] } ],
  "environment": { "color": [1, 1, 1] }
}
JSON
"$VERSOR" render slow.json --threads 2 >"$WORK/.stdout" 2>"$STDERR_FILE" &
pid=$!
waited=0
until grep -qF "versor: frame 1 (1/3):" "$STDERR_FILE"; do
    kill -0 "$pid" 2>/dev/null || fail "the render ended before finishing frame 1"
    ((++waited <= 300)) || { kill -KILL "$pid"; fail "frame 1 did not finish within 30 s"; }
    sleep 0.1
done
sleep 0.3
interrupt_and_wait "$pid"
expect_status 130
expect_stderr_contains "interrupted; kept the 1 finished frame (1)"
expect_dir_holds slow f.01.exr
oiiotool --info slow/f.01.exr >/dev/null || fail "frame 1, finished before the interrupt, is not a complete image"
exit 0
