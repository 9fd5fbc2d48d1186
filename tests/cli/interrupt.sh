# SIGINT during a render stops it with exit status 130, and nothing is left in the output
# folder: no frame under the output name, no hidden temporary file. A frame already at the
# output name from an earlier render is left as it was.
source "$(dirname "$0")/lib.sh"

# Slow on purpose: 50 M samples of glass and metal take a minute, so the signal lands mid-render.
cat >scene.json <<'JSON'
{
  "camera": { "position": [0, 1.2, 3.5], "look_at": [0, 0.5, 0], "fov": 45 },
  "film": { "resolution": [1024, 768], "spp": 64 },
  "materials": {
    "floor": { "type": "diffuse", "albedo": [0.6, 0.6, 0.55] },
    "glass": { "type": "dielectric", "ior": 1.5 },
    "gold":  { "type": "conductor", "color": [1.0, 0.78, 0.34], "roughness": 0.3 }
  },
  "objects": [
    { "shape": "rectangle", "material": "floor", "scale": 6 },
    { "shape": "sphere", "material": "glass", "translation": [-0.6, 0.5, 0], "scale": 0.5 },
    { "shape": "sphere", "material": "gold", "translation": [0.6, 0.5, 0], "scale": 0.5 }
  ],
  "environment": { "color": [0.5, 0.6, 0.7] }
}
JSON

# Starts a render in the background, waits until it is rendering (the scene is loaded and the
# handler installed: a signal before that would merely be ignored, since a background job
# starts with SIGINT ignored) plus half a second, sends SIGINT and waits for the exit.
interrupt_render() {
    "$VERSOR" render scene.json -o "$1" --threads 2 >"$WORK/.stdout" 2>"$STDERR_FILE" &
    local pid=$! waited=0
    until grep -qF "versor: rendering" "$STDERR_FILE"; do
        ((++waited <= 100)) || { kill -KILL "$pid"; fail "the render did not start within 10 s"; }
        sleep 0.1
    done
    sleep 0.5
    interrupt_and_wait "$pid"
}

mkdir out
interrupt_render out/frame.exr
expect_status 130
# Exit status 130 is also what a shell reports for a process killed by SIGINT; the message
# shows the render handled the signal and exited on its own.
expect_stderr_contains "interrupted; no frame was written"
expect_empty_dir out

# An earlier frame under the output name survives an interrupted render untouched.
echo "an earlier frame" >out/frame.exr
cp out/frame.exr before.exr
interrupt_render out/frame.exr
expect_status 130
expect_dir_holds out frame.exr
cmp -s out/frame.exr before.exr || fail "the interrupted render changed the earlier out/frame.exr"
