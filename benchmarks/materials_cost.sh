#!/usr/bin/env bash
# What the principled material costs: scenes/materials.json (a plastic row and a gold row of
# spheres, a glass and a clear-coated one, every one principled) against the same scene with every principled material replaced
# by a diffuse one of its base colour, rendered alternately so that load from other processes
# falls on both. Prints each run's samples per second (process CPU time, user + system, which
# other jobs disturb less than wall time) and the median ratio principled / Lambert. Not a test.
# See benchmarks/README.md, "materials_cost.sh".
set -euo pipefail

usage() {
    cat <<'USAGE'
usage: benchmarks/materials_cost.sh [--build DIR] [--runs N] [--resolution WxH] [--spp N]
  --build DIR        the build directory holding bin/versor (default: build)
  --runs N           renders of each variant (default: 5; the median is reported)
  --resolution WxH   (default: 320x160)
  --spp N            (default: 32)
Run from anywhere; paths are relative to the repository root. Needs python3 and /usr/bin/time.
USAGE
}

build=build
runs=5
resolution=320x160
spp=32
while [[ $# -gt 0 ]]; do
    case "$1" in
        --build) build="${2:?--build needs a directory}"; shift 2 ;;
        --runs) runs="${2:?--runs needs a number}"; shift 2 ;;
        --resolution) resolution="${2:?--resolution needs WxH}"; shift 2 ;;
        --spp) spp="${2:?--spp needs a number}"; shift 2 ;;
        -h|--help) usage; exit 0 ;;
        *) echo "materials_cost.sh: unknown argument '$1'" >&2; usage >&2; exit 2 ;;
    esac
done
[[ "$runs" =~ ^[1-9][0-9]*$ ]] || { echo "materials_cost.sh: --runs must be a positive integer, found '$runs'" >&2; exit 2; }
[[ "$spp" =~ ^[1-9][0-9]*$ ]] || { echo "materials_cost.sh: --spp must be a positive integer, found '$spp'" >&2; exit 2; }
[[ "$resolution" =~ ^[1-9][0-9]*x[1-9][0-9]*$ ]] || { echo "materials_cost.sh: --resolution must be WxH, found '$resolution'" >&2; exit 2; }

cd "$(dirname "$0")/.."
versor="$build/bin/versor"
[[ -x "$versor" ]] || { echo "materials_cost.sh: no $versor; build first" >&2; exit 1; }
work=$(mktemp -d)
# The Lambert twin, beside the original so that its relative paths (the sky) still resolve.
lambert=scenes/.materials-lambert-$$.json
trap 'rm -rf "$work"; rm -f "$lambert"' EXIT
python3 - "$lambert" <<'PY'
import json, sys
scene = json.load(open("scenes/materials.json"))
for name, m in scene["materials"].items():
    if m["type"] == "principled":
        scene["materials"][name] = {"type": "diffuse", "albedo": m.get("base_color", [0.8, 0.8, 0.8])}
json.dump(scene, open(sys.argv[1], "w"))
PY

# CPU seconds of one render of $1.
cpu_seconds() {
    /usr/bin/time -f "%U %S" -o "$work/time" "$versor" render "$1" --resolution "$resolution" --spp "$spp" \
        -q -o "$work/out.exr" >/dev/null
    awk '{print $1 + $2}' "$work/time"
}

samples=$(( ${resolution%x*} * ${resolution#*x} * spp ))
: >"$work/ratios"
for ((run = 1; run <= runs; ++run)); do
    p=$(cpu_seconds scenes/materials.json)
    l=$(cpu_seconds "$lambert")
    awk -v p="$p" -v l="$l" -v n="$samples" -v r="$run" 'BEGIN {
        printf "run %d: principled %.2f M samples/CPU s, Lambert %.2f M samples/CPU s, ratio %.3f\n",
               r, n / p / 1e6, n / l / 1e6, l / p }'
    awk -v p="$p" -v l="$l" 'BEGIN { print l / p }' >>"$work/ratios"
done
sort -n "$work/ratios" | awk '{ v[NR] = $1 } END {
    m = (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2
    printf "median speed of principled relative to Lambert: %.3f (over %d runs)\n", m, NR }'
