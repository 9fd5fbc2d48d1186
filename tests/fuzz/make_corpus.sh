#!/usr/bin/env bash
# Builds the seed corpora of the fuzz targets into DIR/<target>/ (default build-fuzz/seeds) from
# scenes/ and tests/data/, rewritten where a target needs it: paths become the plain names the
# targets provide in their private folder (see each fuzz_*.cpp), an OBJ and its MTL are joined
# by a NUL byte as fuzz_obj_mtl reads them. Small EXR files of every compression OpenEXR
# offers are made with oiiotool. Nothing here is committed: it is rebuilt on every run.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
out=${1:-$root/build-fuzz/seeds}
rm -rf "$out"
mkdir -p "$out"/{fuzz_scene_loader,fuzz_obj_mtl,fuzz_gltf,fuzz_job_list,fuzz_frame_list,fuzz_exr_resume,fuzz_exr_compare}

# Scenes, with their meshes, environment maps and outputs renamed to what the target provides.
for scene in "$root"/scenes/*.json "$root"/scenes/bench/*.json "$root"/tests/data/scene/*.json; do
    sed -e 's#"meshes/torus_knot.obj"#"cube.obj"#g' -e 's#"environments/sky.exr"#"sky.exr"#g' \
        -e 's#"\(\.\./\)*renders/\([^"]*/\)*\([^"/]*\)"#"\3"#g' "$scene" >"$out/fuzz_scene_loader/$(basename "$(dirname "$scene")")-$(basename "$scene")"
done

# OBJ files, each with the MTL library it names (if it is there) after a NUL byte.
for obj in "$root"/tests/data/*/*.obj; do
    seed="$out/fuzz_obj_mtl/$(basename "$(dirname "$obj")")-$(basename "$obj")"
    library=$(sed -n 's/^mtllib \([^ ]*\).*/\1/p' "$obj" | head -n 1)
    sed 's/^mtllib .*/mtllib input.mtl/' "$obj" >"$seed"
    if [ -n "$library" ] && [ -f "$(dirname "$obj")/$library" ]; then
        printf '\0' >>"$seed"
        cat "$(dirname "$obj")/$library" >>"$seed"
    fi
done

# glTF files as they are (fuzz_gltf provides short.bin beside its input), and seeds with what
# they leave out: textures, the KHR material extensions, sparse accessors, strips and fans.
cp "$root"/tests/data/gltf/*.gltf "$root"/tests/data/gltf/*.glb "$out/fuzz_gltf/"
python3 "$root/tests/fuzz/make_gltf_seeds.py" "$out/fuzz_gltf"

# Job files in the grammar of renderer/batch/job_list.h, naming the target's one scene a.json.
i=0
while IFS= read -r line; do
    i=$((i + 1))
    printf '%b' "$line" >"$out/fuzz_job_list/job$i.txt"
done <<'JOBS'
# the nightly turntables\na.json --frames 1-24x2 --spp 16\n"a.json" --resolution 320x240 -o ws.####.exr\n*.json --spp 4\n
a.json --frame 3 --threads 2 --seed 7 --max-depth 5 --output=out.exr\n'a.json' --spp=8 # comment\n\n
"a\\"b.json"\na.json --spp\n--spp 4\na.json a.json\n"unterminated\n
[ab].json --frames -5--1\na?json --frames 1-240x2,300\n
JOBS

# Frame lists: the forms of the grammar in renderer/sequence/frame_list.h and near misses.
i=0
for list in '1-240x2,300' '12' '-3' '-5--1' '-10-10x5' '5,1-3,2' ' 1 , 2 ' '1-10, 12-20x2, 31' \
            '10-1' '1-5x0' '2147483647' '-2147483648--2147483647' '1,,2' '1-2000000000' '007-009'; do
    i=$((i + 1))
    printf '%s' "$list" >"$out/fuzz_frame_list/list$i.txt"
done

# EXR files: the bundled sky, one render of Versor's own (with its render key), and 6x5 images of
# each compression, pixel type and layout, scan lines and tiles, mip-mapped too.
exrs=("$root/scenes/environments/sky.exr" "$root/tests/regression/reference/keyed/keyed.0001.exr")
for compression in none rle zips zip piz pxr24 b44 b44a dwaa dwab; do
    for type in half float; do
        oiiotool --pattern checker:width=2:height=2 6x5 3 -d "$type" --compression "$compression" \
                 -o "$out/fuzz_exr_compare/$compression-$type.exr" >/dev/null
        exrs+=("$out/fuzz_exr_compare/$compression-$type.exr")
    done
done
oiiotool --pattern fill:top=0,0,0:bottom=1,1,1 7x6 4 -d half --tile 4 4 -o "$out/fuzz_exr_compare/tiled.exr" >/dev/null
oiiotool --pattern fill:top=0,0,0:bottom=1,1,1 7x6 1 -d float -otex "$out/fuzz_exr_compare/mipmap.exr" >/dev/null
oiiotool --pattern constant:color=0.5 3x3 1 -d uint32 -o "$out/fuzz_exr_compare/uint.exr" >/dev/null
exrs+=("$out/fuzz_exr_compare/tiled.exr" "$out/fuzz_exr_compare/mipmap.exr" "$out/fuzz_exr_compare/uint.exr")
cp "${exrs[@]:0:2}" "$out/fuzz_exr_compare/"
cp "${exrs[@]}" "$out/fuzz_exr_resume/"
echo "seed corpora in $out: $(find "$out" -type f | wc -l) files"
