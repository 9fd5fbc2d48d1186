# --resolution, --spp and --seed override the scene's film and render settings, and the frame's
# header records what was used (the scene says 16x16, 4 spp, seed 1).
source "$(dirname "$0")/lib.sh"

write_small_scene scene.json
run_versor render scene.json --resolution 8x4 --spp 2 --seed 5 -q -o out/frame.exr
expect_status 0
[[ -f out/frame.exr ]] || fail "out/frame.exr was not written"
expect_dir_holds out frame.exr

info=$(oiiotool --info -v out/frame.exr)
[[ "$info" =~ [[:space:]]8\ x[[:space:]]+4, ]] || fail "expected an 8 x 4 image, found: $info"
spp=$(attribute_of "$info" samplesPerPixel)
[[ "$spp" == 2 ]] || fail "expected samplesPerPixel 2, found \"$spp\""
seed=$(attribute_of "$info" versor:seed)
[[ "$seed" == 5 ]] || fail "expected versor:seed 5 (an integer), found $seed"
[[ "$(attribute_of "$info" versor:resolution)" == '"8x4"' ]] || fail "expected versor:resolution \"8x4\""
# The command line, as a shell reads it back.
[[ "$(attribute_of "$info" versor:commandLine)" == *"render scene.json --resolution 8x4 --spp 2 --seed 5 -q -o out/frame.exr\"" ]] ||
    fail "expected the command line in versor:commandLine, found $(attribute_of "$info" versor:commandLine)"

# Without the overrides the scene's own settings apply: so the check above can tell them apart.
run_versor render scene.json -q -o out/default.exr
expect_status 0
info=$(oiiotool --info -v out/default.exr)
[[ "$info" =~ [[:space:]]16\ x[[:space:]]+16, ]] || fail "expected a 16 x 16 image, found: $info"
[[ "$(attribute_of "$info" samplesPerPixel)" == 4 ]] || fail "expected the scene's 4 spp"
[[ "$(attribute_of "$info" versor:seed)" == 1 ]] || fail "expected the scene's seed 1"
