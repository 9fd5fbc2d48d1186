# glTF files on the command line: `versor render` and `versor batch` render a .gltf or .glb as
# they render a scene file, `inspect` lists its nodes by name, and the glTF choices (--camera,
# --animation, --gltf-scene, --fps) are checked: exit 2 for a name the file lacks or for a JSON
# scene, where they would mean nothing.
source "$(dirname "$0")/lib.sh"
fixtures=$(cd "$(dirname "$0")/../data/gltf" && pwd)
cp "$fixtures/studio.glb" "$fixtures/animated.gltf" .

run_versor render studio.glb --resolution 16x12 --spp 2 -o studio.exr -q
expect_status 0
[[ -f studio.exr ]] || fail "render wrote no studio.exr"

run_versor inspect animated.gltf --frame 12 --fps 12 --json
expect_status 0
python3 -c 'import json, sys; d = json.load(sys.stdin); o = d["frames"][0]["objects"][0]; assert o["name"] == "spinner", o; assert abs(o["quaternion"][3] - 0.5) < 1e-6, o' <"$WORK/.stdout" ||
    fail "at 12 fps frame 12 is not 1 s, key 2 (w = 0.5), of node \"spinner\": $(cat "$WORK/.stdout")"

run_versor inspect animated.gltf --camera front
expect_status 2
expect_stderr_contains '--camera front: animated.gltf has no camera of that name or index; it has none'

run_versor render animated.gltf --animation walk -o x.exr
expect_status 2
expect_stderr_contains '--animation walk: animated.gltf has no animation of that name or index; it has 0 "spin"'

write_small_scene scene.json
run_versor render scene.json --fps 30
expect_status 2
expect_stderr_contains '--fps applies to glTF files (.gltf, .glb), and scene.json is a scene file'

# A folder of scenes holds glTF files too.
mkdir shots
cp studio.glb shots/
run_versor batch shots --resolution 8x6 --spp 1 -q
expect_status 0
[[ -f renders/studio.exr ]] || fail "batch over a folder did not render its .glb: $(ls -R)"
