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

# A turntable of a glTF: its scene places the file as a "gltf" object at rest, with its own
# materials; --play-animation lets its animation play, and means nothing for an OBJ.
run_versor turntable studio.glb --frames 2 --resolution 16x12 --spp 1 --no-render --scene-out tt/studio.json
expect_status 0
python3 -c 'import json, sys; d = json.load(open("tt/studio.json")); m = [o for o in d["objects"] if o.get("name") == "studio"][0]; assert m["gltf"].endswith("studio.glb") and m["animation"] is False and "material" not in m, m' ||
    fail "the turntable scene does not place studio.glb at rest with its own materials: $(cat tt/studio.json)"
run_versor turntable animated.gltf --frames 2 --resolution 16x12 --spp 1 --play-animation --scene-out tt/animated.json -q
expect_status 0
[[ -f tt/animated.0002.exr ]] || fail "the turntable of animated.gltf rendered no frame 2: $(ls -R tt)"
grep -q '"animation": false' tt/animated.json && fail "--play-animation left the animation off: $(cat tt/animated.json)"
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' >tri.obj
run_versor turntable tri.obj --play-animation --no-render
expect_status 2
expect_stderr_contains "--play-animation plays a glTF model's own animation, and tri.obj is an OBJ"
