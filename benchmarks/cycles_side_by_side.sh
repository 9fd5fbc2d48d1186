#!/usr/bin/env bash
# Versor against Blender Cycles on a scene defined once for both (benchmarks/sphere_row.py: the
# principled sphere row; benchmarks/textured_turntable.py: a textured knot turning over 24
# frames), and Versor's principled scene against the same scene with Lambert materials. Runs the
# three alternately so that load from other processes falls on all of them, then compares the
# last principled pair of images. Prints every run's render-only seconds (each renderer's own
# figure: Versor's "rendered in", Cycles' render handlers) and whole-process wall and CPU seconds,
# their medians, samples per second, and the ratios (issue 18's target: Versor >= 2x Cycles'
# samples per second on the sphere row). Not a test. See benchmarks/README.md,
# "cycles_side_by_side.sh".
set -euo pipefail

usage() {
    cat <<'USAGE'
usage: benchmarks/cycles_side_by_side.sh [--bench sphere-row|textured-turntable] [--build DIR] [--runs N]
                                         [--threads N] [--res W H] [--spp N] [--keep DIR]
  --bench NAME   which scene (default: sphere-row)
  --build DIR    the build directory holding bin/versor (default: build)
  --runs N       timed runs of each renderer (default: 3; the median is reported)
  --threads N    threads of both renderers (default: 2)
  --res W H      image size (default: the scene's, 480 320 or 256 256)
  --spp N        samples per pixel of both (default: the scene's, 256 or 16)
  --keep DIR     write the scenes and images into DIR and keep them (default: a temporary folder)
Needs blender (apt-get install blender), python3-openimageio, python3-numpy and /usr/bin/time.
USAGE
}

bench=sphere-row
build=build
runs=3
threads=2
size=()
spp=()
keep=
while [[ $# -gt 0 ]]; do
    case "$1" in
        --bench) bench="${2:?--bench needs a name}"; shift 2 ;;
        --build) build="${2:?--build needs a directory}"; shift 2 ;;
        --runs) runs="${2:?--runs needs a number}"; shift 2 ;;
        --threads) threads="${2:?--threads needs a number}"; shift 2 ;;
        --res) size=(--res "${2:?--res needs W H}" "${3:?--res needs W H}"); shift 3 ;;
        --spp) spp=(--spp "${2:?--spp needs a number}"); shift 2 ;;
        --keep) keep="${2:?--keep needs a directory}"; shift 2 ;;
        -h|--help) usage; exit 0 ;;
        *) echo "cycles_side_by_side.sh: unknown argument '$1'" >&2; usage >&2; exit 2 ;;
    esac
done
case "$bench" in
    sphere-row) script=benchmarks/sphere_row.py ;;
    textured-turntable) script=benchmarks/textured_turntable.py ;;
    *) echo "cycles_side_by_side.sh: --bench must be sphere-row or textured-turntable, found '$bench'" >&2; exit 2 ;;
esac
for value in "$runs" "$threads" "${size[@]:1}" "${spp[@]:1}"; do
    [[ "$value" =~ ^[1-9][0-9]*$ ]] || { echo "cycles_side_by_side.sh: expected a positive integer, found '$value'" >&2; exit 2; }
done

cd "$(dirname "$0")/.."
source benchmarks/run_statistics.sh
versor="$build/bin/versor"
python=/usr/bin/python3
[[ -x "$versor" ]] || { echo "cycles_side_by_side.sh: no $versor (build it: ninja -C $build versor)" >&2; exit 1; }
[[ -x /usr/bin/time ]] || { echo "cycles_side_by_side.sh: /usr/bin/time is missing (apt-get install time)" >&2; exit 1; }
command -v blender > /dev/null || { echo "cycles_side_by_side.sh: blender is not on PATH (apt-get install blender)" >&2; exit 1; }
"$python" -c 'import OpenImageIO, numpy' 2> /dev/null ||
    { echo "cycles_side_by_side.sh: $python lacks OpenImageIO or numpy (apt-get install python3-openimageio python3-numpy)" >&2; exit 1; }

if [[ -n "$keep" ]]; then
    mkdir -p "$keep"
    dir=$(cd "$keep" && pwd)
else
    dir=$(mktemp -d)
    trap 'rm -rf "$dir"' EXIT
fi
"$python" "$script" versor-scene "$dir" "${size[@]}" "${spp[@]}"
frames=$("$python" "$script" frames)
# The scene's own resolution and samples, as Versor will render them.
read -r width height samples < <("$python" -c 'import json, sys; s = json.load(open(sys.argv[1]))["film"]
print(*s["resolution"], s["spp"])' "$dir/principled.json")

# timed LOG COMMAND...: runs the command with its output in LOG; prints "wall cpu render" seconds,
# render being the renderer's own render-only figure from its log.
timed() {
    local log=$1
    shift
    if ! /usr/bin/time -f '%e %U %S' -o "$dir/seconds" "$@" > "$log" 2>&1; then
        echo "cycles_side_by_side.sh: failed: $*" >&2
        tail -n 20 "$log" >&2
        exit 1
    fi
    local render
    render=$(grep -oE 'rendered( [0-9]+ frames)? in [0-9.]+ s' "$log" | tail -n 1 | grep -oE '[0-9.]+ s$' | cut -d' ' -f1)
    tail -n 1 "$dir/seconds" | awk -v r="${render:-nan}" '{ printf "%s %.2f %s\n", $1, $2 + $3, r }'
}

echo "versor: $("$versor" --version 2>/dev/null | head -n 1)"
echo "blender: $(blender --version 2>/dev/null | head -n 1)"
echo "== $bench: $frames frame(s) of ${width}x${height}, $samples spp, $threads threads, $runs runs of each, alternating"
declare -A wall cpu render
for ((i = 1; i <= runs; ++i)); do
    l0=$(load1)
    for variant in principled lambert; do
        read -r w c r < <(timed "$dir/$variant.log" "$versor" render "$dir/$variant.json" --threads "$threads")
        wall[$variant]+="$w " cpu[$variant]+="$c " render[$variant]+="$r "
    done
    read -r w c r < <(timed "$dir/cycles.log" blender -b --factory-startup -noaudio -P "$script" \
        -- cycles "$dir" "${size[@]}" "${spp[@]}" --threads "$threads")
    wall[cycles]+="$w " cpu[cycles]+="$c " render[cycles]+="$r "
    printf '  run %d (load %s -> %s):' "$i" "$l0" "$(load1)"
    for who in principled lambert cycles; do
        read -ra r <<< "${render[$who]}"
        read -ra w <<< "${wall[$who]}"
        printf '  %s %.2f s (process %.2f s)' "$who" "${r[-1]}" "${w[-1]}"
    done
    echo
done
# shellcheck disable=SC2086 # the lists split on purpose
summary() { echo "$(median ${render[$1]}) $(median ${wall[$1]}) $(median ${cpu[$1]})"; }
read -r vr vw vc < <(summary principled)
read -r lr lw lc < <(summary lambert)
read -r cr cw cc < <(summary cycles)
awk -v vr="$vr" -v vw="$vw" -v vc="$vc" -v lr="$lr" -v cr="$cr" -v cw="$cw" -v cc="$cc" \
    -v n="$((width * height * samples * frames))" 'BEGIN {
    printf "  median render seconds: versor principled %.2f (%.2f M samples/s), versor lambert %.2f (%.2f M samples/s), cycles %.2f (%.2f M samples/s)\n",
        vr, n / vr / 1e6, lr, n / lr / 1e6, cr, n / cr / 1e6
    printf "  versor principled / lambert speed: %.3f\n", lr / vr
    printf "  cycles / versor (principled): render %.2f, process wall %.2f, process CPU %.2f\n", cr / vr, cw / vw, cc / vc
}'
echo "== the last principled pair of images"
"$python" "$script" compare "$dir"
