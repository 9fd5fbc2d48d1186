# `versor turntable`'s studio options: --ground shadow-catcher over --background transparent
# gives frames whose only non-zero pixels are the model and its shadow (as alpha, RGB 0:
# premultiplied); --ground none leaves the ground out; --background COLOR is what the camera
# sees, in linear R,G,B or sRGB hex, and with --env the map still lights the model.
source "$(dirname "$0")/lib.sh"
DATA=$(realpath "$(dirname "$0")/../data/turntable")
SKY=$(realpath "$(dirname "$0")/../../scenes/environments/sky.exr")
cp "$DATA/offset_box.obj" box.obj

# The pixel values of an EXR, one "x y R G B A" line per pixel.
pixels() { oiiotool --dumpdata "$1" | awk '/Pixel \(/ { gsub(/[(),:]/, " "); print $2, $3, $4, $5, $6, $7 }'; }

run_versor turntable box.obj --ground shadow-catcher --background transparent --frames 1 --resolution 48x36 --spp 16 \
    --scene-out catcher/box.json -q
expect_status 0
grep -qF '"shadow_catcher": true' catcher/box.json || fail "--ground shadow-catcher: the ground is not a shadow catcher"
grep -qF '"camera_visible": false' catcher/box.json || fail "--background transparent: the camera still sees the environment"
pixels catcher/box.0001.exr >catcher.txt
[[ $(wc -l <catcher.txt) == $((48 * 36)) ]] || fail "expected 48x36 pixels, found $(wc -l <catcher.txt)"
# Away from the model, RGB is 0 everywhere: the ground shows only as the shadow's alpha.
read -r corner <catcher.txt
[[ "$corner" == "0 0 0.000000000 0.000000000 0.000000000 0.000000000" ]] || fail "the top-left corner is not transparent black: $corner"
model=$(awk '$6 == 1 && $3 > 0.05' catcher.txt | wc -l)
shadow=$(awk '$3 == 0 && $4 == 0 && $5 == 0 && $6 > 0.3' catcher.txt | wc -l)
clear=$(awk '$3 == 0 && $4 == 0 && $5 == 0 && $6 == 0' catcher.txt | wc -l)
((model > 50)) || fail "expected the model opaque and lit in more than 50 pixels, found $model"
((shadow > 10)) || fail "expected its shadow as black of some opacity in more than 10 pixels, found $shadow"
((clear > 200)) || fail "expected more than 200 pixels of nothing at all, found $clear"

# --ground none and a hex background: no ground; the camera sees #336699 decoded to linear
# where it misses (alpha 0 there, as any miss), and the studio's lights are unchanged.
run_versor turntable box.obj --ground none --background '#336699' --frames 1 --resolution 24x18 --spp 2 \
    --scene-out floating/box.json -q
expect_status 0
grep -qF '"name": "ground"' floating/box.json && fail "--ground none: the scene has a ground"
grep -qF '"background": [0.033104766, 0.13286832, 0.31854677]' floating/box.json ||
    fail "--background #336699 is not its linear value: $(grep background floating/box.json)"
grep -qF '"color": [0.035, 0.037, 0.042]' floating/box.json || fail "--background changed the studio's environment light"
[[ $(grep -c emissive floating/box.json) == 3 ]] || fail "--background changed the studio's lights"
read -r corner < <(pixels floating/box.0001.exr)
[[ "$corner" == "0 0 0.033111572 0.132812500 0.318603516 0.000000000" ]] || fail "the corner is not the background: $corner"

# With --env the map lights the model and --background replaces it for the camera only.
run_versor turntable box.obj --env "$SKY" --background 0.2,0.2,0.25 --ground shadow-catcher --no-render --scene-out sky/box.json
expect_status 0
expect_stderr_contains "degrees up, lit by $SKY, a shadow-catcher ground, background 0.2,0.2,0.25"
grep -qF '"map": "' sky/box.json || fail "--env is not in the scene"
grep -qF '"background": [0.2, 0.2, 0.25]' sky/box.json || fail "--background 0.2,0.2,0.25 is not in the scene"
exit 0
