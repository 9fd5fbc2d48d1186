#!/usr/bin/env bash
# usage: build_and_compare.sh SOURCE_DIR BUILD_DIR VERSOR GENERATOR
# Builds `versor` with -DVERSOR_ONE_LANE_ONLY=ON in BUILD_DIR, renders the Cornell box (which
# the eight-lane kernel shades in this build) and the still life (glass, metal and an
# environment: one lane in both) with both programs, in float with every AOV, and fails unless
# every value of every channel is the same (`versor compare --fail 0`).
set -euo pipefail
source_dir=$1 build_dir=$2 versor=$3 generator=$4
cmake -S "$source_dir" -B "$build_dir" -G "$generator" -DCMAKE_BUILD_TYPE=Release -DVERSOR_ONE_LANE_ONLY=ON \
    > "$build_dir.configure.log"
cmake --build "$build_dir" --target versor -j "$(nproc)" > "$build_dir.build.log"
one_lane=$build_dir/bin/versor
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for scene in cornell-box still-life; do
    python3 - "$source_dir/scenes/$scene.json" "$work/$scene.json" <<'PY'
import json, sys
scene = json.load(open(sys.argv[1]))
output = scene.setdefault("output", {})
output.update({"pixel_type": "float", "aovs": ["albedo", "normal", "depth", "variance"], "preview": False})
json.dump(scene, open(sys.argv[2], "w"))
PY
    for program in "$versor" "$one_lane"; do
        name=$([ "$program" = "$versor" ] && echo this || echo one-lane)
        "$program" render "$work/$scene.json" --resolution 64x48 --spp 16 --threads 2 -q -o "$work/$scene-$name.exr"
    done
    # --fail 0: any difference at all fails (exit 2); 0 is a match.
    "$versor" compare "$work/$scene-this.exr" "$work/$scene-one-lane.exr" --fail 0 -q ||
        { echo "$scene: the one-lane build renders a different image" >&2; exit 1; }
    echo "$scene: the same image with one lane only"
done
