# Denoising a sequence with its neighbouring frames: `render --denoise-temporal`, a scene's
# "denoise": "temporal", a job line's `--denoise temporal`, `turntable --denoise-temporal`, and
# `versor denoise --temporal` over the frames afterwards, which gives the same bits; the same
# bits at any thread count; bad input: a picture output, a frame without the motion, a pattern
# without a frame number.
source "$(dirname "$0")/lib.sh"
DATA=$(realpath "$(dirname "$0")/../data/turntable")
write_spin spin 5 16 8

run_versor render spin.json --denoise-temporal --threads 1 -o one/spin.####.exr
expect_status 0
expect_stderr_contains "versor: denoised again with its neighbouring frames (5/5)"
for frame in 1 2 3 4 5; do
    info=$(oiiotool --info -v "one/spin.000$frame.exr")
    [[ $(attribute_of "$info" versor:denoiser) == '"NFOR temporal"' ]] || fail "frame $frame: $info"
    for channel in noisy.R "motion.X (float)" "motionNext.Y (float)" halfA.R; do
        [[ "$info" == *"$channel"* ]] || fail "no $channel in frame $frame: $info"
    done
done
# Two frames either side, as far as the sequence goes.
[[ $(attribute_of "$(oiiotool --info -v one/spin.0001.exr)" versor:denoiseFrames) == '"1-3"' ]] || fail "frame 1's window"
[[ $(attribute_of "$(oiiotool --info -v one/spin.0003.exr)" versor:denoiseFrames) == '"1-5"' ]] || fail "frame 3's window"
# The neighbours changed it: not the frame denoised by itself.
run_versor denoise one/spin.0003.exr -o alone.exr -q
expect_status 0
oiiotool one/spin.0003.exr --ch R,G,B -o temporal_rgb.exr
oiiotool alone.exr --ch R,G,B -o alone_rgb.exr
if idiff -q -fail 0 -failpercent 0 -warn 0 temporal_rgb.exr alone_rgb.exr >/dev/null 2>&1; then
    fail "the temporal frame is the frame denoised by itself"
fi

# At two threads, and from the scene file, the same bits.
sed 's/"output": { "path": "out\/spin.####.exr" }/"output": { "path": "two\/spin.####.exr", "denoise": "temporal" }/' \
    spin.json >temporal.json
grep -q '"denoise": "temporal"' temporal.json || fail "the temporal scene was not written"
run_versor render temporal.json --threads 2 -q
expect_status 0
for frame in 1 3 5; do
    expect_same_exr "one/spin.000$frame.exr" "two/spin.000$frame.exr" versor:denoiseSeconds versor:threads \
        renderTimeSeconds versor:commandLine versor:scene versor:sceneHash versor:renderKey
done

# versor denoise --temporal over the frames gives them again, in any order given.
run_versor denoise --temporal one/spin.0005.exr one/spin.0001.exr one/spin.000[234].exr -o again/s.####.exr
expect_status 0
expect_stderr_contains "versor: denoised 5 frames in"
for frame in 1 3 5; do
    expect_same_exr "one/spin.000$frame.exr" "again/s.000$frame.exr" versor:denoiseSeconds
done

# A job line's --denoise temporal.
echo "spin.json --denoise temporal -o job/spin.####.exr" >jobs.txt
run_versor batch --job-file jobs.txt -q
expect_status 0
[[ $(attribute_of "$(oiiotool --info -v job/spin.0003.exr)" versor:denoiseFrames) == '"1-5"' ]] ||
    fail "the job line's --denoise temporal did not denoise with the neighbours"

# Shards of one job: the first leaves the pass to the second, which finds every frame on disk
# and denoises the whole sequence as one render does.
echo "spin.json --denoise temporal -o shards/spin.####.exr" >shard_jobs.txt
run_versor batch --job-file shard_jobs.txt --shard 0/2
expect_status 0
expect_stderr_contains "its frames are denoised with their neighbours by the worker that renders its last ones"
[[ $(attribute_of "$(oiiotool --info -v shards/spin.0001.exr)" versor:denoiser) == '"NFOR"' ]] ||
    fail "the first shard ran the temporal pass without the second shard's frames"
run_versor batch --job-file shard_jobs.txt --shard 1/2
expect_status 0
expect_stderr_contains "denoised 5 frames again with their neighbouring frames"
# Each shard's report records what became of the pass.
python3 - <<'PY' || fail "the shards' reports do not record the temporal pass: $(cat batch-report.shard-*-of-2.json)"
import json
first = json.load(open("batch-report.shard-0-of-2.json"))["scenes"][0]["temporal_denoise"]
last = json.load(open("batch-report.shard-1-of-2.json"))["scenes"][0]["temporal_denoise"]
assert first == {"status": "left-to-other", "frames": "1-5", "denoised": 0, "seconds": 0}, first
assert last["status"] == "done" and last["frames"] == "1-5" and last["denoised"] == 5 and last["seconds"] > 0, last
PY
python3 -c 'import json; assert json.load(open("batch-report.json"))["scenes"][0]["temporal_denoise"]["status"] == "done"' ||
    fail "the job line's report does not say the pass was done: $(cat batch-report.json)"
for frame in 1 2 3 4 5; do
    expect_same_exr "one/spin.000$frame.exr" "shards/spin.000$frame.exr" versor:denoiseSeconds versor:threads \
        renderTimeSeconds versor:commandLine versor:scene versor:sceneHash versor:renderKey
done

# turntable --denoise-temporal writes "denoise": "temporal" into its scene.
cp "$DATA/offset_box.obj" box.obj
run_versor turntable box.obj --frames 3 --resolution 24x16 --spp 4 --denoise-temporal -q
expect_status 0
grep -q '"denoise": "temporal"' renders/box-turntable/box.json || fail "the turntable scene does not denoise temporally"
[[ $(attribute_of "$(oiiotool --info -v renders/box-turntable/box.0002.exr)" versor:denoiseFrames) == '"1-3"' ]] ||
    fail "the turntable's frames were not denoised with their neighbours"

# Bad input.
run_versor render spin.json --denoise-temporal --denoise -q
expect_status 2
run_versor render spin.json --denoise-temporal -q -o pictures/spin.####.png
expect_status 1
expect_stderr_contains "reads the frames back from their EXR files, and pictures/spin.####.png is a picture"
[[ ! -e pictures ]] || fail "a refused render left pictures/"
run_versor render spin.json --denoise -q -o each/spin.####.exr
expect_status 0
run_versor denoise --temporal each/spin.000[12].exr -o x/s.####.exr
expect_status 1
expect_stderr_contains "each/spin.0001.exr: no motion.X, motion.Y, motionNext.X, motionNext.Y channels"
[[ ! -e x ]] || fail "a failed denoise left x/"
run_versor denoise --temporal one/spin.000[12].exr -o x.exr
expect_status 2
expect_stderr_contains "with --temporal, expected a pattern with #### (or %04d)"
