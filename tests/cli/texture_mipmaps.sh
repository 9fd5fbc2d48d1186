# A distant textured ball turning on a turntable: with mipmaps ("filter": "trilinear", the
# default) the frame-to-frame flicker of its fine checkerboard is a fraction of what the
# full-size texture gives ("filter": "bilinear"). The flicker is the mean, over consecutive
# frames, of the mean squared RGB difference (oiiotool --diff's RMS error, squared). The noise
# is frozen and the ball is a sphere under a uniform sky, so nothing but the texture changes.
source "$(dirname "$0")/lib.sh"

oiiotool --pattern checker:width=8:height=8:color1=0,0,0:color2=1,1,1 512x256 3 -d uint8 -o checker.png

write_scene() {  # write_scene FILTER
    cat >"$1.json" <<SCENE
{
  "animation": { "first_frame": 1, "last_frame": 48, "fps": 24 },
  "camera": { "position": [0, 0, 6], "look_at": [0, 0, 0], "fov": 30 },
  "film": { "resolution": [48, 36], "spp": 4 },
  "output": { "path": "$1/frame.####.exr" },
  "render": { "max_depth": 1, "seed": 3, "frozen_noise": true },
  "materials": {
    "checker": { "type": "diffuse", "albedo_texture": { "file": "checker.png", "filter": "$1" } }
  },
  "objects": [
    { "name": "ball", "shape": "sphere", "material": "checker", "rotation": { "axis": [1, 0, 0], "angle": 20 },
      "spin": { "axis": [0, 1, 0], "turns": 1 } }
  ],
  "environment": { "color": [1, 1, 1] }
}
SCENE
}

# flicker DIR: the mean squared difference between consecutive frames, averaged.
flicker() {
    local previous="" frame
    for frame in "$1"/frame.000{1..6}.exr; do
        if [[ -n "$previous" ]]; then
            oiiotool "$previous" --ch R,G,B "$frame" --ch R,G,B --diff | sed -n 's/^  RMS error = //p' || true
        fi
        previous=$frame
    done | awk '{ s += $1 * $1; n++ } END { if (n != 5) exit 1; printf "%.6g\n", s / n }'
}

for filter in trilinear bilinear; do
    write_scene "$filter"
    run_versor render "$filter.json" --frames 1-6 --quiet
    expect_status 0
done
mipmapped=$(flicker trilinear) || fail "could not measure the flicker of the mipmapped frames"
full_size=$(flicker bilinear) || fail "could not measure the flicker of the full-size frames"
# Measured: 3.5e-3 against 3.2e-2 (a ninth). A third is the most the mipmapped one may keep.
awk -v m="$mipmapped" -v f="$full_size" 'BEGIN { exit !(f > 0 && m < f / 3) }' ||
    fail "expected mipmaps to cut the flicker to under a third: $mipmapped with, $full_size without"
