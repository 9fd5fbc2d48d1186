# Every path a user names as input (a scene, a mesh, its MTL texture, an environment map, a job
# file, a batch plan, a turntable model, a compare input) must be a regular file: a FIFO would
# block versor forever, /dev/zero or /dev/urandom would be read until memory runs out (and
# OpenImageIO reads them forever). Each is refused before it is opened, with a message naming the
# file and what it is, exit 1 (4 for compare's unreadable input), and nothing is written.
# Usage: odd_inputs.sh VERSOR_EXE KIND
source "$(dirname "$0")/lib.sh"
KIND=${2:?usage: $0 VERSOR_EXE KIND}

# A hang is the defect under test: versor runs under a timeout, whose exit status 124 fails.
mkdir bin
printf '#!/bin/bash\nexec timeout -k 5 20 %q "$@"\n' "$VERSOR" >bin/versor
chmod +x bin/versor
VERSOR=$WORK/bin/versor

mkdir out
# A scene whose only object is the mesh $1 (a path relative to the scene), or whose environment
# is the map $2 when given.
write_scene() {
    local environment='{ "color": [0.5, 0.5, 0.5] }'
    [[ -n "${2:-}" ]] && environment="{ \"map\": \"$2\" }"
    cat >scene.json <<JSON
{
  "camera": { "position": [0, 1, 4], "look_at": [0, 0.5, 0], "fov": 40 },
  "film": { "resolution": [8, 8], "spp": 1 },
  "output": { "path": "out/frame.exr" },
  "materials": { "white": { "type": "diffuse" } },
  "objects": [ { "mesh": "$1", "material": "white" } ],
  "environment": $environment
}
JSON
}
quad='v 0 0 0
v 1 0 0
v 1 1 0
vt 0 0
vt 1 0
vt 1 1
f 1/1 2/2 3/3'

status=1
case "$KIND" in
    scene_fifo)
        mkfifo scene.json
        run_versor render scene.json
        what='scene.json: cannot read the scene file: not a regular file (a FIFO)' ;;
    scene_dev_zero)
        run_versor render /dev/zero -o out/frame.exr
        what='/dev/zero: cannot read the scene file: not a regular file (a character device)' ;;
    inspect_scene_fifo)
        mkfifo scene.json
        run_versor inspect scene.json --json
        what='scene.json: cannot read the scene file: not a regular file (a FIFO)' ;;
    mesh_fifo)
        mkfifo mesh.obj
        write_scene mesh.obj
        run_versor render scene.json
        what='cannot load mesh: mesh.obj: cannot open: not a regular file (a FIFO)' ;;
    mtl_fifo)
        mkfifo mesh.mtl
        printf 'mtllib mesh.mtl\n%s\n' "$quad" >mesh.obj
        write_scene mesh.obj
        run_versor render scene.json
        what='material library "mesh.mtl": cannot open: not a regular file (a FIFO)' ;;
    texture_dev_urandom)
        printf 'newmtl paint\nKd 1 1 1\nmap_Kd /dev/urandom\n' >mesh.mtl
        printf 'mtllib mesh.mtl\nusemtl paint\n%s\n' "$quad" >mesh.obj
        write_scene mesh.obj
        run_versor render scene.json
        what='/dev/urandom: not a regular file (a character device)' ;;
    environment_fifo)
        mkfifo sky.exr
        printf '%s\n' "$quad" >mesh.obj
        write_scene mesh.obj sky.exr
        run_versor render scene.json
        what='sky.exr: not a regular file (a FIFO)' ;;
    job_file_fifo)
        mkfifo jobs.txt
        run_versor batch --job-file jobs.txt
        what='jobs.txt: cannot read the job file: not a regular file (a FIFO)' ;;
    plan_fifo)
        mkfifo plan.json
        run_versor batch --plan plan.json
        what='plan.json: cannot read the batch plan: not a regular file (a FIFO)' ;;
    turntable_model_fifo)
        mkfifo model.obj
        run_versor turntable model.obj --frames 2 --resolution 8x8 --spp 1
        what='model.obj: error: cannot open: not a regular file (a FIFO)' ;;
    compare_fifo)
        oiiotool --pattern constant:color=0.5,0.5,0.5 8x8 3 -d float -o a.exr
        mkfifo b.exr
        run_versor compare a.exr b.exr
        status=4
        what='b.exr: not a regular file (a FIFO)' ;;
    *) fail "unknown case $KIND" ;;
esac
[[ "$STATUS" != 124 ]] || fail "versor hung (killed after 20 s)"
expect_status "$status"
expect_stderr_contains "$what"
expect_empty_dir out
# Nothing else appeared: no default output folder, no report, no scene file.
found=$(ls -A | grep -vxE '\.stderr|\.stdout|bin|out|scene\.json|mesh\.obj|mesh\.mtl|sky\.exr|jobs\.txt|plan\.json|model\.obj|a\.exr|b\.exr' || true)
[[ -z "$found" ]] || fail "left behind: $found"
exit 0
