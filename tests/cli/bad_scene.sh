# A scene that cannot be loaded is an error (exit 1) that names the file, the line and the JSON
# path and quotes the line under a caret, and nothing is written: not the -o path, not its
# folder's content, not the default output folder.
# Usage: bad_scene.sh VERSOR_EXE KIND, KIND one of the cases below.
source "$(dirname "$0")/lib.sh"
KIND=${2:?usage: $0 VERSOR_EXE KIND}

mkdir scene out
# Line 1-2 and the last lines are the same in every case; the defect sits on line 3, 5, 6 or 7.
first_lines='{
  "camera": { "position": [0, 1, 4], "look_at": [0, 0.5, 0], "fov": 40 },'
last_lines='  "environment": { "color": [0.5, 0.5, 0.5] }
}'
case "$KIND" in
    syntax_error)  # a missing comma between two members
        printf '%s\n' "$first_lines" '  "film": { "resolution": [8, 8] "spp": 1 },' \
            '  "materials": { "white": { "type": "diffuse" } },' \
            '  "objects": [ { "shape": "sphere", "material": "white" } ],' "$last_lines" >scene/scene.json
        where='scene/scene\.json:3:[0-9]+: error: '
        what="is a ',' missing before it?" ;;
    unknown_key)  # a misspelt key, with the suggestion of the right one
        printf '%s\n' "$first_lines" '  "film": { "resolution": [8, 8], "sppp": 1 },' \
            '  "materials": { "white": { "type": "diffuse" } },' \
            '  "objects": [ { "shape": "sphere", "material": "white" } ],' "$last_lines" >scene/scene.json
        where='scene/scene\.json:3:[0-9]+: error: /film/sppp: '
        what='did you mean "spp"?' ;;
    missing_material)  # an object names a material the scene does not define
        printf '%s\n' "$first_lines" '  "film": { "resolution": [8, 8], "spp": 1 },' \
            '  "materials": { "white": { "type": "diffuse" } },' \
            '  "objects": [ { "shape": "sphere", "material": "gold" } ],' "$last_lines" >scene/scene.json
        where='scene/scene\.json:5:[0-9]+: error: /objects/0/material: '
        what='material "gold" does not exist' ;;
    missing_obj)  # an object's OBJ file does not exist; said once, without a second "error:"
        printf '%s\n' "$first_lines" '  "film": { "resolution": [8, 8], "spp": 1 },' \
            '  "materials": { "white": { "type": "diffuse" } },' \
            '  "objects": [ { "mesh": "meshes/absent.obj", "material": "white" } ],' "$last_lines" >scene/scene.json
        where='scene/scene\.json:5:[0-9]+: error: /objects/0/mesh: '
        what='meshes/absent.obj' ;;
    missing_environment_map)  # the environment image does not exist
        printf '%s\n' "$first_lines" '  "film": { "resolution": [8, 8], "spp": 1 },' \
            '  "materials": { "white": { "type": "diffuse" } },' \
            '  "objects": [ { "shape": "sphere", "material": "white" } ],' \
            '  "environment": { "map": "sky/absent.exr" }' '}' >scene/scene.json
        where='scene/scene\.json:6:[0-9]+: error: /environment/map: '
        what='sky/absent.exr' ;;
    billion_frames)  # a typo of a billion frames is refused, not listed until memory runs out
        printf '%s\n' "$first_lines" '  "film": { "resolution": [8, 8], "spp": 1 },' \
            '  "animation": { "first_frame": 1, "last_frame": 1000000000 },' \
            '  "materials": { "white": { "type": "diffuse" } },' \
            '  "objects": [ { "shape": "sphere", "material": "white" } ],' "$last_lines" >scene/scene.json
        where='scene/scene\.json:4:[0-9]+: error: /animation/last_frame: '
        what='an animation may have at most 1000000 frames, found 1000000000' ;;
    spin_too_many_turns)  # beyond the 12,000,000 degrees a spin may turn
        printf '%s\n' "$first_lines" '  "film": { "resolution": [8, 8], "spp": 1 },' \
            '  "animation": { "first_frame": 1, "last_frame": 2 },' \
            '  "materials": { "white": { "type": "diffuse" } },' \
            '  "objects": [ { "shape": "sphere", "material": "white", "spin": { "turns": 40000 } } ],' \
            "$last_lines" >scene/scene.json
        where='scene/scene\.json:6:[0-9]+: error: /objects/0/spin/turns: '
        what='a spin of at most 12000000 degrees (33333.3 turns) either way is allowed' ;;
    spot_cone_too_wide)  # a spot light's cone beyond a hemisphere
        printf '%s\n' "$first_lines" '  "film": { "resolution": [8, 8], "spp": 1 },' \
            '  "materials": { "white": { "type": "diffuse" } },' \
            '  "objects": [ { "shape": "sphere", "material": "white" } ],' \
            '  "lights": [ { "type": "spot", "position": [0, 3, 0], "direction": [0, -1, 0],' \
            '      "power": 100, "cone_angle": 120 } ],' \
            "$last_lines" >scene/scene.json
        where='scene/scene\.json:7:[0-9]+: error: /lights/0/cone_angle: '
        what='found the number 120' ;;
    noise_threshold_zero)  # adaptive sampling's threshold must be above 0
        printf '%s\n' "$first_lines" '  "film": { "resolution": [8, 8], "spp": 4, "noise_threshold": 0 },' \
            '  "materials": { "white": { "type": "diffuse" } },' \
            '  "objects": [ { "shape": "sphere", "material": "white" } ],' "$last_lines" >scene/scene.json
        where='scene/scene\.json:3:[0-9]+: error: /film/noise_threshold: '
        what='expected a relative standard error above 0 and at most 1, such as 0.02, found the number 0' ;;
    noise_threshold_text)
        printf '%s\n' "$first_lines" '  "film": { "resolution": [8, 8], "spp": 4, "noise_threshold": "1%" },' \
            '  "materials": { "white": { "type": "diffuse" } },' \
            '  "objects": [ { "shape": "sphere", "material": "white" } ],' "$last_lines" >scene/scene.json
        where='scene/scene\.json:3:[0-9]+: error: /film/noise_threshold: '
        what='expected a number' ;;
    min_spp_above_spp)  # the fewest samples above the most
        printf '%s\n' "$first_lines" \
            '  "film": { "resolution": [8, 8], "spp": 4, "noise_threshold": 0.1, "min_spp": 8 },' \
            '  "materials": { "white": { "type": "diffuse" } },' \
            '  "objects": [ { "shape": "sphere", "material": "white" } ],' "$last_lines" >scene/scene.json
        where='scene/scene\.json:3:[0-9]+: error: /film/min_spp: '
        what='expected an integer from 1 to 4' ;;
    min_spp_without_threshold)
        printf '%s\n' "$first_lines" '  "film": { "resolution": [8, 8], "spp": 4, "min_spp": 2 },' \
            '  "materials": { "white": { "type": "diffuse" } },' \
            '  "objects": [ { "shape": "sphere", "material": "white" } ],' "$last_lines" >scene/scene.json
        where='scene/scene\.json:3:[0-9]+: error: /film/min_spp: '
        what='give "noise_threshold" too' ;;
    *) fail "unknown case $KIND" ;;
esac

# With an explicit output path.
run_versor render scene/scene.json -o out/frame.exr
expect_status 1
expect_stderr_matches "^$where"
expect_stderr_contains "$what"
# One error, said once: no "versor: error:" before it and no second "error:" inside it.
[[ $(head -1 "$STDERR_FILE" | grep -o 'error:' | wc -l) == 1 ]] || fail "the first line says error: more than once"
# The offending line is quoted, with a caret under the place.
line=$(grep -oE "^$where" "$STDERR_FILE" | head -1 | cut -d: -f2)
expect_stderr_contains "$(sed -n "${line}p" scene/scene.json)"
expect_stderr_matches '^ +\| +\^$'
expect_empty_dir out
[[ ! -e out/frame.exr ]] || fail "out/frame.exr was written"

# inspect reads the scene the same way and reports the same error.
run_versor inspect scene/scene.json
expect_status 1
expect_stderr_matches "^$where"
expect_stderr_contains "$what"

# With the scene's default output (renders/<scene name>.exr): no folder appears either.
run_versor render scene/scene.json -q
expect_status 1
expect_stderr_matches "^$where"
expect_dir_holds . .stderr .stdout out scene
expect_dir_holds scene scene.json
