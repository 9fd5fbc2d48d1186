# Adaptive sampling from the command line of every job: `render`, `batch` (its options and a
# job file's) and `turntable` take --noise-threshold and --min-spp as they take --spp; the
# frame records its per-pixel counts (the spp channel) and the settings in its header; the same
# frame at 1 and 2 threads is bit-identical; compare --statistical judges it against a plain
# reference; a --min-spp above --spp is a bad command line (exit 2).
source "$(dirname "$0")/lib.sh"
DATA=$(realpath "$(dirname "$0")/../data/turntable")
write_small_scene scene.json

run_versor render scene.json --spp 64 --noise-threshold 0.1 --min-spp 8 --threads 1 -q -o one.exr
expect_status 0
info=$(oiiotool --info -v one.exr)
[[ "$info" == *"channel list: R (half), G (half), B (half), A (half), spp (float)"* ]] || fail "no float spp channel: $info"
[[ $(attribute_of "$info" versor:noiseThreshold) == 0.1 ]] || fail "versor:noiseThreshold is not 0.1: $info"
[[ $(attribute_of "$info" versor:minSpp) == 8 ]] || fail "versor:minSpp is not 8: $info"
[[ $(attribute_of "$info" samplesPerPixel) == 64 ]] || fail "samplesPerPixel is not the maximum, 64: $info"
# Pixels stopped between the minimum and the maximum, and not all at one of them.
stats=$(oiiotool one.exr --ch spp --printstats)
min=$(sed -n 's/.*Stats Min: \([0-9.]*\).*/\1/p' <<<"$stats")
max=$(sed -n 's/.*Stats Max: \([0-9.]*\).*/\1/p' <<<"$stats")
mean=$(attribute_of "$info" versor:meanSpp)
awk -v a="$min" -v b="$max" -v m="$mean" 'BEGIN { exit !(a >= 8 && b <= 64 && a < m && m < b) }' ||
    fail "spp from $min to $max, mean $mean: expected 8 <= min < mean < max <= 64"

run_versor render scene.json --spp 64 --noise-threshold 0.1 --min-spp 8 --threads 2 -q -o two.exr
expect_status 0
expect_same_exr one.exr two.exr versor:threads renderTimeSeconds versor:commandLine

# Off by default: no spp channel, no adaptive attributes.
run_versor render scene.json -q -o plain.exr
expect_status 0
info=$(oiiotool --info -v plain.exr)
[[ "$info" == *"channel list: R, G, B, A"$'\n'* ]] || fail "a plain render has extra channels: $info"
[[ -z $(attribute_of "$info" versor:noiseThreshold) ]] || fail "a plain render records a noise threshold"

# compare --statistical: an adaptive render with its variance against a plain reference of
# 256 spp. Its pixels' own counts (the spp channel) set each one's noise.
sed 's/"film": { "resolution": \[16, 16\], "spp": 4 }/"film": { "resolution": [16, 16], "spp": 256 }, "output": { "aovs": ["variance"] }/' \
    scene.json >variance.json
grep -q '"variance"' variance.json || fail "the variance scene was not written"
run_versor render variance.json -q -o reference.exr
expect_status 0
run_versor render variance.json --spp 64 --noise-threshold 0.05 -q -o adaptive.exr
expect_status 0
run_versor compare adaptive.exr reference.exr --statistical --json report.json
expect_status 0
grep -q '"sample_ratio_source": *"spp"' report.json || fail "compare did not use the spp channel: $(cat report.json)"

# --time-limit: a limit no round after the first fits stops the frame at 16 samples, which its
# header says; rendered again at that spp, it is the same frame.
run_versor render scene.json --spp 256 --time-limit 0.000001 -q -o limited.exr
expect_status 0
info=$(oiiotool --info -v limited.exr)
[[ $(attribute_of "$info" samplesPerPixel) == 16 && $(attribute_of "$info" versor:timeLimited) == 1 ]] ||
    fail "the time limit did not stop the frame at 16 spp: $info"
run_versor render scene.json --spp 16 -q -o sixteen.exr
expect_status 0
expect_same_exr limited.exr sixteen.exr versor:timeLimit versor:timeLimited versor:renderKey renderTimeSeconds \
    versor:commandLine

# batch: on its command line and in a job file.
run_versor batch scene.json --spp 32 --noise-threshold 0.2 -q -o batch.exr
expect_status 0
[[ $(attribute_of "$(oiiotool --info -v batch.exr)" versor:noiseThreshold) == 0.2 ]] ||
    fail "batch --noise-threshold did not reach the frame"
printf '%s\n' 'scene.json --spp 32 --noise-threshold 0.3 --min-spp 4 -o job.exr' >jobs.txt
run_versor batch --job-file jobs.txt -q
expect_status 0
info=$(oiiotool --info -v job.exr)
[[ $(attribute_of "$info" versor:noiseThreshold) == 0.3 && $(attribute_of "$info" versor:minSpp) == 4 ]] ||
    fail "the job file's adaptive options did not reach the frame: $info"
printf '%s\n' 'scene.json --spp 8 --min-spp 16 --noise-threshold 0.1 -o bad.exr' >bad.txt
run_versor batch --job-file bad.txt -q
expect_status 2
expect_stderr_contains 'bad.txt:1: --min-spp: expected at most --spp (8), the most samples a pixel takes, found 16'
printf '%s\n' 'scene.json --noise-threshold 0 -o bad.exr' >bad.txt
run_versor batch --job-file bad.txt -q
expect_status 2
expect_stderr_contains 'bad.txt:1: --noise-threshold: expected a relative standard error above 0'
[[ ! -e bad.exr ]] || fail "a bad job file rendered"

# turntable: written into the scene file, which renders adaptively.
cp "$DATA/offset_box.obj" box.obj
run_versor turntable box.obj --frames 1 --resolution 24x18 --spp 32 --noise-threshold 0.1 --min-spp 8 -q
expect_status 0
grep -qF '"noise_threshold": 0.1' renders/box-turntable/box.json || fail "the turntable scene has no noise_threshold"
grep -qF '"min_spp": 8' renders/box-turntable/box.json || fail "the turntable scene has no min_spp"
[[ $(attribute_of "$(oiiotool --info -v renders/box-turntable/box.0001.exr)" versor:minSpp) == 8 ]] ||
    fail "the turntable frame was not sampled adaptively"

# Bad command lines, exit 2 in every job, with nothing written.
mkdir out
run_versor render scene.json --spp 8 --min-spp 16 -o out/f.exr
expect_status 2
expect_stderr_contains 'render: --min-spp: expected at most --spp (8), the most samples a pixel takes, found 16'
run_versor render scene.json --min-spp 4 -o out/f.exr
expect_status 2
expect_stderr_contains 'render: --min-spp: scene.json has no "noise_threshold" and none was given'
run_versor batch scene.json --spp 8 --min-spp 9 -o out/f.exr
expect_status 2
expect_stderr_contains '--min-spp: expected at most --spp (8)'
run_versor turntable box.obj --spp 8 --noise-threshold 0.1 --min-spp 9 --scene-out out/t.json
expect_status 2
expect_stderr_contains 'turntable: --min-spp: expected at most --spp (8)'
run_versor turntable box.obj --noise-threshold nan --scene-out out/t.json
expect_status 2
expect_stderr_contains 'turntable: --noise-threshold: expected a relative standard error above 0 and at most 1'
run_versor turntable box.obj --min-spp 4 --scene-out out/t.json
expect_status 2
expect_stderr_contains 'turntable: --min-spp: it is the fewest samples of adaptive sampling; give --noise-threshold too'
expect_empty_dir out
exit 0

# turntable --time-limit caps each frame as render's does (not written into its scene file).
cp "$DATA/offset_box.obj" box.obj
run_versor turntable box.obj --frames 1 --resolution 24x16 --spp 256 --time-limit 0.000001 -q
expect_status 0
info=$(oiiotool --info -v renders/box-turntable/box.0001.exr)
[[ $(attribute_of "$info" samplesPerPixel) == 16 && $(attribute_of "$info" versor:timeLimited) == 1 ]] ||
    fail "turntable --time-limit did not stop the frame at 16 spp: $info"
! grep -q time_limit renders/box-turntable/box.json || fail "the time limit was written into the turntable's scene"
run_versor turntable box.obj --time-limit 0 --no-render -q
expect_status 2
