# Every example scene (every *.json directly under the scenes folder given) loads and renders at
# 32x32 and 2 spp, writing a non-black EXR; every frame of an animated one, at 16x16 and 1 spp. Proves the examples and the files they name are
# valid; it says nothing about how they look at their own settings.
# Usage: example_scenes.sh VERSOR_EXE SCENES_DIR
source "$(dirname "$0")/lib.sh"
SCENES=${2:?usage: $0 VERSOR_EXE SCENES_DIR}

count=0
for scene in "$SCENES"/*.json; do
    name=$(basename "$scene" .json)
    if grep -q '"animation"' "$scene"; then
        run_versor render "$scene" --resolution 16x16 --spp 1 -q -o "out/$name/f.####.exr"
        expect_status 0
        first=$(ls out/$name/f.*.exr 2>/dev/null | head -1)
        [[ -n "$first" ]] || fail "$name: no frame was written"
        image="$first"
    else
        run_versor render "$scene" --resolution 32x32 --spp 2 -q -o "out/$name.exr"
        expect_status 0
        [[ -f "out/$name.exr" ]] || fail "$name: no frame was written"
        image="out/$name.exr"
    fi
    oiiotool --stats "$image" | grep -qE 'Max: +[0-9.]*[1-9]' || fail "$name: $image is black"
    count=$((count + 1))
done
((count > 0)) || fail "no *.json scene in $SCENES"
echo "rendered $count example scenes"
