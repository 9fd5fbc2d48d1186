# Denoising from the command line of every job: `render --denoise`, a scene's "denoise": true,
# `batch --denoise` and a job line's `--denoise on`, `turntable --denoise`; the frame keeps the
# rendered colour as noisy.R/G/B beside what the denoiser reads, and `versor denoise` of it gives
# the same frame again; bad input: a frame without those channels, too few samples, the input
# as the output, a picture as the output.
source "$(dirname "$0")/lib.sh"
DATA=$(realpath "$(dirname "$0")/../data/turntable")
write_small_scene scene.json

run_versor render scene.json --spp 8 --denoise -q -o denoised.exr
expect_status 0
info=$(oiiotool --info -v denoised.exr)
for channel in noisy.R noisy.G noisy.B halfA.R halfB.B variance.R albedo.G normal.Z "Z (float)"; do
    [[ "$info" == *"$channel"* ]] || fail "no $channel in the denoised frame: $info"
done
[[ $(attribute_of "$info" versor:denoiser) == '"NFOR"' ]] || fail "no versor:denoiser in the header: $info"
# The denoised colour is not the rendered one, which noisy.R/G/B keep: the plain render's.
run_versor render scene.json --spp 8 --resolution 16x16 -q -o plain.exr
expect_status 0
oiiotool denoised.exr --ch noisy.R,noisy.G,noisy.B --chnames R,G,B -o noisy.exr
oiiotool plain.exr --ch R,G,B -o plain_rgb.exr
idiff -q -fail 0.001 -warn 0.001 noisy.exr plain_rgb.exr >/dev/null 2>&1 ||
    fail "noisy.R/G/B are not the colour the same render gives without --denoise"
oiiotool denoised.exr --ch R,G,B -o denoised_rgb.exr
if idiff -q -fail 0 -failpercent 0 -warn 0 denoised_rgb.exr plain_rgb.exr >/dev/null 2>&1; then
    fail "the denoised R, G, B are the rendered colour"
fi

# Denoising the file again gives the same frame (the denoiser read what the file holds).
run_versor denoise denoised.exr -o again.exr
expect_status 0
expect_stderr_contains "versor: denoised denoised.exr in"
expect_same_exr denoised.exr again.exr versor:denoiseSeconds

# The same from the scene file, and at another thread count the same bits.
sed 's/"film": { "resolution": \[16, 16\], "spp": 4 }/"film": { "resolution": [16, 16], "spp": 8 }, "output": { "denoise": true }/' \
    scene.json >denoise.json
grep -q '"denoise": true' denoise.json || fail "the denoise scene was not written"
run_versor render denoise.json --threads 1 -q -o from_scene.exr
expect_status 0
expect_same_exr denoised.exr from_scene.exr versor:denoiseSeconds versor:threads renderTimeSeconds versor:commandLine \
    versor:scene versor:sceneHash versor:renderKey

# batch: --denoise for every job, or `--denoise on` on a job line.
cp scene.json b.json
echo "b.json --spp 8 --denoise on -o job/b.exr" >jobs.txt
run_versor batch --job-file jobs.txt -q
expect_status 0
[[ $(attribute_of "$(oiiotool --info -v job/b.exr)" versor:denoiser) == '"NFOR"' ]] || fail "the job line's --denoise on did nothing"
run_versor batch b.json --spp 8 --denoise -q -o all/b.exr
expect_status 0
[[ $(attribute_of "$(oiiotool --info -v all/b.exr)" versor:denoiser) == '"NFOR"' ]] || fail "batch --denoise did nothing"
echo "b.json --denoise maybe" >bad_jobs.txt
run_versor batch --job-file bad_jobs.txt -q
expect_status 2
expect_stderr_contains '--denoise: expected on, temporal or off, found "maybe"'

# turntable --denoise writes "denoise": true into its scene.
cp "$DATA/offset_box.obj" box.obj
run_versor turntable box.obj --frames 1 --resolution 24x16 --spp 4 --denoise -q
expect_status 0
grep -q '"denoise": true' renders/box-turntable/box.json || fail "the turntable scene does not denoise"
[[ $(attribute_of "$(oiiotool --info -v renders/box-turntable/box.0001.exr)" versor:denoiser) == '"NFOR"' ]] ||
    fail "the turntable's frame was not denoised"

# Bad input.
run_versor denoise plain.exr -o x.exr
expect_status 1
expect_stderr_contains "plain.exr: no halfA.R, halfA.G, halfA.B, halfB.R"
[[ ! -e x.exr ]] || fail "a failed denoise left x.exr"
run_versor denoise denoised.exr -o denoised.exr
expect_status 1
expect_stderr_contains "is an input of this run"
run_versor denoise denoised.exr -o x.png
expect_status 2
run_versor denoise missing.exr -o x.exr
expect_status 1
run_versor render scene.json --spp 2 --denoise -q -o two.exr
expect_status 1
expect_stderr_contains "denoising needs at least 4 samples in every pixel"
[[ ! -e two.exr ]] || fail "a refused denoise left two.exr"

# compare --statistical judges two denoised frames by the colour they rendered (noisy.R/G/B, whose
# variance the frames carry), and refuses their R, G, B, which have no variance of their own.
run_versor render scene.json --spp 64 --seed 7 --denoise -q -o reference.exr
expect_status 0
run_versor compare denoised.exr reference.exr --statistical
expect_status 0
grep -qE '^denoised.exr +noisy +match' .stdout || fail "compare --statistical did not judge noisy: $(cat .stdout)"
run_versor compare denoised.exr reference.exr --statistical --channels rgb
expect_status 3
expect_stderr_contains "denoised.exr is denoised: its R, G, B have no variance of their own"
