# glTF choices on batch job lines: `--camera`, `--animation`, `--fps` (and `--gltf-scene`) on a
# line make the frames `versor render` makes with the same options, bit for bit; each choice
# changes what is rendered; a bad value, a name the file lacks and a choice for a JSON scene are
# refused naming the job file's line, before anything is written.
source "$(dirname "$0")/lib.sh"
fixtures=$(cd "$(dirname "$0")/../data/gltf" && pwd)

# shot.gltf: animated.gltf's "spin" animation of the square "spinner", studio.gltf's camera
# ("front") and lights, a second camera "side" (at +x, looking at the origin), a second square
# "ball" facing it and an animation "bob" that lifts the ball over the same 2 s.
python3 - "$fixtures" <<'PY'
import base64, json, struct, sys
fixtures = sys.argv[1]
shot = json.load(open(f"{fixtures}/animated.gltf"))
studio = json.load(open(f"{fixtures}/studio.gltf"))
shot["cameras"] = studio["cameras"] + [dict(studio["cameras"][0], name="side")]
shot["extensionsUsed"] = studio["extensionsUsed"]
shot["extensions"] = studio["extensions"]
lights = [node for node in studio["nodes"] if "extensions" in node]
bob = struct.pack("<2f6f", 0, 2, 0.6, 0, 0, 0.6, 0.5, 0)
shot["buffers"].append({"byteLength": len(bob),
                        "uri": "data:application/octet-stream;base64," + base64.b64encode(bob).decode()})
views = len(shot["bufferViews"])
shot["bufferViews"] += [{"buffer": 1, "byteOffset": 0, "byteLength": 8},
                        {"buffer": 1, "byteOffset": 8, "byteLength": 24}]
accessors = len(shot["accessors"])
shot["accessors"] += [{"bufferView": views, "componentType": 5126, "count": 2, "type": "SCALAR",
                       "min": [0.0], "max": [2.0]},
                      {"bufferView": views + 1, "componentType": 5126, "count": 2, "type": "VEC3"}]
shot["nodes"] += [{"name": "front", "camera": 0, "translation": [0, 0, 3]},
                  {"name": "side", "camera": 1, "translation": [3, 0, 0],
                   "rotation": [0, 0.7071067811865476, 0, 0.7071067811865476]},
                  {"name": "ball", "mesh": 0, "translation": [0.6, 0, 0], "scale": [0.4, 0.4, 0.4],
                   "rotation": [0, 0.7071067811865476, 0, 0.7071067811865476]}] + lights  # faces "side"
shot["scenes"] = [{"name": "main", "nodes": list(range(len(shot["nodes"])))}]
ball = len(shot["nodes"]) - len(lights) - 1
shot["animations"].append({"name": "bob",
                           "samplers": [{"input": accessors, "output": accessors + 1}],
                           "channels": [{"sampler": 0, "target": {"node": ball, "path": "translation"}}]})
json.dump(shot, open("shot.gltf", "w"), indent=1)
PY
write_small_scene scene.json
small="--resolution 16x12 --spp 2"

# A job line's choices make render's frames: at 2 frames per second the 2 s animation is frames
# 0-4.
run_versor render shot.gltf --camera side --animation spin --fps 2 $small -o render/shot.####.exr -q
expect_status 0
cat >jobs.txt <<EOF
shot.gltf --camera side --animation=spin --fps 2 --gltf-scene main $small -o job/shot.####.exr
shot.gltf --animation spin --fps 2 $small -o front/shot.####.exr   # the first camera, "front"
shot.gltf --camera side --fps 2 $small -o all/shot.####.exr        # every animation together
EOF
run_versor batch --job-file jobs.txt -q
expect_status 0
expect_dir_holds job shot.0000.exr shot.0001.exr shot.0002.exr shot.0003.exr shot.0004.exr
for frame in 0 2 4; do
    expect_same_exr "render/shot.000$frame.exr" "job/shot.000$frame.exr" renderTimeSeconds versor:commandLine \
        versor:threads
done
differs() { ! idiff -q -fail 0 -failpercent 0 -warn 0 "$1" "$2" >/dev/null 2>&1; }
differs job/shot.0002.exr front/shot.0002.exr || fail "--camera side rendered the first camera's view"
differs job/shot.0004.exr all/shot.0004.exr || fail "--animation spin played \"bob\" too"
# At frame 0 "bob" has not moved the ball yet: the animation chosen is the only difference.
expect_same_exr job/shot.0000.exr all/shot.0000.exr renderTimeSeconds versor:commandLine versor:threads \
    versor:renderKey

# Bad input: each names the job file's line, what was expected and what was found, exit 2 and
# nothing written.
expect_refused() {
    printf '%s\n' "# bad" "$1" >bad.txt
    run_versor batch --job-file bad.txt -q
    expect_status 2
    expect_stderr_contains "$2"
    [[ ! -e out ]] || fail "a refused batch wrote out/: $(ls -R out)"
}
expect_refused "shot.gltf --camera top -o out/s.####.exr" \
    'bad.txt:2: --camera top: shot.gltf has no camera of that name or index; it has 0 "front", 1 "side"'
expect_refused "shot.gltf --animation 2 -o out/s.####.exr" \
    'bad.txt:2: --animation 2: shot.gltf has no animation of that name or index; it has 0 "spin", 1 "bob"'
expect_refused "shot.gltf --gltf-scene 1 -o out/s.####.exr" "bad.txt:2: --gltf-scene 1: shot.gltf has no scene"
expect_refused "shot.gltf --fps 0 -o out/s.####.exr" \
    'bad.txt:2: --fps: expected frames per second from 0.001 to 10000, such as 24, found "0"'
expect_refused "shot.gltf --fps=24fps -o out/s.####.exr" 'bad.txt:2: --fps: expected frames per second'
expect_refused "shot.gltf -o out/s.####.exr --camera" \
    "bad.txt:2: --camera: expected a value after it, found the end of the line"
expect_refused "scene.json --camera side -o out/s.exr" \
    "bad.txt:2: --camera applies to glTF files (.gltf, .glb), and scene.json is a scene file"
