# The image does not depend on the thread count: --threads 1 and --threads 2 give the same
# pixels, bit for bit. The files differ only in the header attributes that record how the frame
# was made (versor:threads, renderTimeSeconds, versor:commandLine): any other header or pixel
# difference fails.
source "$(dirname "$0")/lib.sh"

# Glass, a rough metal, a diffuse floor, an area light and a sky: every kind of scattering, with
# enough bounces that work-stealing order would show if it leaked into the random numbers.
cat >scene.json <<'JSON'
{
  "camera": { "position": [0, 1.2, 3.5], "look_at": [0, 0.5, 0], "fov": 45 },
  "film": { "resolution": [40, 24], "spp": 8 },
  "render": { "seed": 11, "max_depth": 6 },
  "materials": {
    "floor": { "type": "diffuse", "albedo": [0.6, 0.6, 0.55] },
    "glass": { "type": "dielectric", "ior": 1.5 },
    "gold":  { "type": "conductor", "color": [1.0, 0.78, 0.34], "roughness": 0.3 },
    "lamp":  { "type": "emissive", "radiance": [8, 8, 8] }
  },
  "objects": [
    { "shape": "rectangle", "material": "floor", "scale": 6 },
    { "shape": "sphere", "material": "glass", "translation": [-0.6, 0.5, 0], "scale": 0.5 },
    { "shape": "sphere", "material": "gold", "translation": [0.6, 0.5, 0], "scale": 0.5 },
    { "shape": "rectangle", "material": "lamp", "translation": [0, 2.5, 0],
      "rotation": { "axis": [1, 0, 0], "angle": 180 } }
  ],
  "environment": { "color": [0.2, 0.25, 0.3] }
}
JSON

for threads in 1 2; do
    run_versor render scene.json --threads "$threads" -q -o "t$threads.exr"
    expect_status 0
    recorded=$(attribute_of "$(oiiotool --info -v "t$threads.exr")" versor:threads)
    [[ "$recorded" == "$threads" ]] || fail "t$threads.exr records versor:threads $recorded"
done
# Guard against a degenerate image that would match whatever the threads did.
oiiotool --stats t1.exr | grep -qE 'Max: +[0-9.]*[1-9]' || fail "t1.exr is black"
expect_same_exr t1.exr t2.exr versor:threads renderTimeSeconds versor:commandLine
