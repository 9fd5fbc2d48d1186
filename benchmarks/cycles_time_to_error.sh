#!/usr/bin/env bash
# Time to equal error, Versor against Cycles' adaptive sampling (issue 20's target: Versor at
# least 3x faster to the error Cycles reaches at Blender's default, adaptive sampling at noise
# threshold 0.01 and at most 4096 spp) on the benchmark Cornell box: scenes/cornell-box.json for
# Versor, /work/shared/bench/cycles_cornell.py (through benchmarks/cycles_cornell_sampling.py,
# clamping off) for Cycles. Each renderer is measured against its own converged reference
# (rendered once with another seed, cached under the build folder), so that the small
# differences between the two renderers' pictures are charged to neither; the relMSE between the
# two references is printed. Renders a ladder of each renderer, alternating between them so that
# load falls on both: Cycles at Blender's default (first and last), at other noise thresholds
# and sample limits, and once plain; Versor plain, with --noise-threshold, with --denoise and
# with both, at several spp. Prints each render's render-only seconds (each renderer's own:
# Cycles' render handlers, Versor's renderTimeSeconds plus denoiseSeconds from the EXR header),
# process CPU seconds (user + system) and wall seconds, and relMSE (versor compare's, RGB); then, for each Versor mode, the time it needs to reach
# Cycles' relMSE at the default (log-log interpolation between the two ladder renders around
# it) and the ratio Cycles / Versor. Not a test. See benchmarks/README.md,
# "cycles_time_to_error.sh".
set -euo pipefail

usage() {
    cat <<'USAGE'
usage: benchmarks/cycles_time_to_error.sh [--build DIR] [--res N] [--threads N] [--reference-spp N] [--keep DIR]
  --build DIR          the build directory holding bin/versor; the references are cached in it (default: build)
  --res N              the square image's size (default: 256; issue 20 names 512, whose references
                       take about four times as long)
  --threads N          threads of both renderers (default: 2)
  --reference-spp N    the references' samples per pixel (default: 4096)
  --keep DIR           write the renders and logs into DIR and keep them (default: a temporary folder)
Run from anywhere; paths are relative to the repository root. Needs blender (apt-get install
blender), python3-openimageio, python3-numpy and /usr/bin/time.
USAGE
}

build=build
res=256
threads=2
reference_spp=4096
keep=
while [[ $# -gt 0 ]]; do
    case "$1" in
        --build) build="${2:?--build needs a directory}"; shift 2 ;;
        --res) res="${2:?--res needs a number}"; shift 2 ;;
        --threads) threads="${2:?--threads needs a number}"; shift 2 ;;
        --reference-spp) reference_spp="${2:?--reference-spp needs a number}"; shift 2 ;;
        --keep) keep="${2:?--keep needs a directory}"; shift 2 ;;
        -h|--help) usage; exit 0 ;;
        *) echo "cycles_time_to_error.sh: unknown argument '$1'" >&2; usage >&2; exit 2 ;;
    esac
done
for pair in "res:$res" "threads:$threads" "reference-spp:$reference_spp"; do
    [[ "${pair#*:}" =~ ^[1-9][0-9]*$ ]] ||
        { echo "cycles_time_to_error.sh: --${pair%%:*} must be a positive integer, found '${pair#*:}'" >&2; exit 2; }
done

cd "$(dirname "$0")/.."
source benchmarks/run_statistics.sh
versor="$build/bin/versor"
python=/usr/bin/python3
scene=scenes/cornell-box.json
cornell=/work/shared/bench/cycles_cornell.py
sampling=benchmarks/cycles_cornell_sampling.py
[[ -x "$versor" ]] || { echo "cycles_time_to_error.sh: no $versor (build it: ninja -C $build versor)" >&2; exit 1; }
[[ -x /usr/bin/time ]] || { echo "cycles_time_to_error.sh: /usr/bin/time is missing (apt-get install time)" >&2; exit 1; }
command -v blender > /dev/null || { echo "cycles_time_to_error.sh: blender is not on PATH (apt-get install blender)" >&2; exit 1; }
[[ -f "$cornell" ]] || { echo "cycles_time_to_error.sh: no $cornell" >&2; exit 1; }
"$python" -c 'import OpenImageIO, numpy' 2> /dev/null ||
    { echo "cycles_time_to_error.sh: $python lacks OpenImageIO or numpy (apt-get install python3-openimageio python3-numpy)" >&2; exit 1; }

if [[ -n "$keep" ]]; then
    mkdir -p "$keep"
    dir=$(cd "$keep" && pwd)
else
    dir=$(mktemp -d)
    trap 'rm -rf "$dir"' EXIT
fi

# The ladders, each rung its mode and its options. Cycles: clamping off; Blender's default
# (adaptive sampling at noise threshold 0.01, at most 4096 spp) first and again last, the
# figure to reach being the two's mean; other thresholds and limits, and one plain render (whose
# error against the 4096-spp reference shows the reference's own noise). Versor: plain, adaptive,
# denoised and both.
cycles_default="adaptive --adaptive-threshold 0.01 --spp 4096"
cycles_rungs=(
    "$cycles_default" "adaptive --adaptive-threshold 0.1 --spp 4096" "adaptive --adaptive-threshold 0.05 --spp 4096"
    "adaptive --adaptive-threshold 0.02 --spp 4096" "adaptive --adaptive-threshold 0.01 --spp 1024"
    "plain --spp 256" "$cycles_default"
)
versor_rungs=(
    "plain --spp 16" "plain --spp 64" "plain --spp 256" "plain --spp 1024"
    "adaptive --spp 4096 --noise-threshold 0.2" "adaptive --spp 4096 --noise-threshold 0.1"
    "adaptive --spp 4096 --noise-threshold 0.05"
    "denoised --spp 4 --denoise" "denoised --spp 16 --denoise" "denoised --spp 64 --denoise"
    "denoised --spp 256 --denoise"
    "both --spp 8 --min-spp 4 --noise-threshold 0.4 --denoise"
    "both --spp 16 --min-spp 4 --noise-threshold 0.4 --denoise"
    "both --spp 4096 --min-spp 4 --noise-threshold 0.4 --denoise"
    "both --spp 4096 --min-spp 4 --noise-threshold 0.2 --denoise"
    "both --spp 4096 --min-spp 4 --noise-threshold 0.1 --denoise"
)

# relmse FILE REFERENCE: the relative MSE of FILE's colour against the reference's.
relmse() {
    "$versor" compare "$1" "$2" --channels rgb --json="$dir/report.json" > /dev/null 2>&1 || true
    "$python" -c '
import json, sys
report = json.load(open(sys.argv[1]))
print(report["pairs"][0]["channel_sets"][0]["relative_mse"])' "$dir/report.json"
}

# The render-only seconds of a Versor frame: its render and its denoising, from the EXR header.
versor_seconds() {
    "$python" -c '
import sys, OpenImageIO as oiio
spec = oiio.ImageInput.open(sys.argv[1]).spec()
print("%.3f" % (spec.getattribute("renderTimeSeconds") + (spec.getattribute("versor:denoiseSeconds") or 0)))' "$1"
}

cycles=(blender -b --factory-startup -noaudio -P "$sampling" -- --res "$res" --no-clamp --threads "$threads")

# The references: the same scenes with another seed than the ladder's (Versor's scene has seed 1,
# Cycles' default is 0), so that no reference shares its samples with a render measured against
# it. Keyed by the scene files, the size and the spp.
versor_key=$(sha256sum < "$scene" | cut -c1-12)
cycles_key=$(cat "$cornell" "$sampling" | sha256sum | cut -c1-12)
versor_reference="$build/time-to-error-reference-versor-$versor_key-${res}x$res-$reference_spp.exr"
cycles_reference="$build/time-to-error-reference-cycles-$cycles_key-${res}x$res-$reference_spp.exr"
if [[ ! -f "$versor_reference" ]]; then
    echo "rendering Versor's reference ($reference_spp spp) into $versor_reference ..." >&2
    "$versor" render "$scene" --resolution "${res}x$res" --spp "$reference_spp" --seed 2 --threads "$threads" -q \
        -o "$versor_reference"
fi
if [[ ! -f "$cycles_reference" ]]; then
    echo "rendering Cycles' reference ($reference_spp spp) into $cycles_reference ..." >&2
    # Rendered in the scratch folder and then moved, so that a failed or interrupted render leaves
    # nothing in the cache.
    "${cycles[@]}" --seed 1 --spp "$reference_spp" --out "$dir/cycles-reference.exr" > "$dir/cycles-reference.log" 2>&1 ||
        { echo "cycles_time_to_error.sh: Cycles' reference failed:" >&2; tail -n 20 "$dir/cycles-reference.log" >&2; exit 1; }
    mv "$dir/cycles-reference.exr" "$cycles_reference"
fi

echo "versor: $("$versor" --version 2>/dev/null | head -n 1)"
echo "blender: $(blender --version 2>/dev/null | head -n 1)"
echo "uptime at start: $(uptime)"
echo "== the Cornell box at ${res}x$res, $threads threads; references $reference_spp spp, each renderer's own"
printf "  Cycles' reference against Versor's: relMSE %.3g\n" "$(relmse "$cycles_reference" "$versor_reference")"
# Where the references differ: their means, and the relMSE without the pixels that differ most
# (the light's edge, which Cycles' default 1.5-pixel Blackman-Harris filter spreads into its
# neighbours; Versor's pixels are boxes).
"$python" - "$cycles_reference" "$versor_reference" <<'PYTHON'
import sys, numpy, OpenImageIO as oiio
cycles, versor = (oiio.ImageBuf(path).get_pixels(oiio.FLOAT)[:, :, :3].astype(numpy.float64) for path in sys.argv[1:3])
per_pixel = ((cycles - versor) ** 2 / (versor ** 2 + 1e-2)).mean(axis=2).ravel()  # versor compare's epsilon
kept = numpy.sort(per_pixel)[: int(per_pixel.size * 0.99)]
print("  mean R, G, B: Cycles %.4f %.4f %.4f, Versor %.4f %.4f %.4f; relMSE without the 1%% of pixels that differ most %.3g"
      % (*cycles.mean(axis=(0, 1)), *versor.mean(axis=(0, 1)), kept.mean()))
PYTHON
printf '  %-8s %-9s %-60s %9s %8s %8s %10s %6s\n' renderer mode settings "render s" "CPU s" "wall s" relMSE load

rows="$dir/rows.tsv"
: > "$rows"
# row RENDERER MODE SETTINGS RENDER_S CPU_S WALL_S RELMSE: one ladder render, into the rows file
# and onto the table with the load average after it.
row() {
    (IFS=$'\t'; echo "$*") >> "$rows"
    printf '  %-8s %-9s %-60s %9.2f %8.2f %8.2f %10.3g %6s\n' "$@" "$(load1)"
}
run_cycles() {
    local mode=${1%% *} args wall cpu render error
    read -ra args <<< "${1#* }"
    read -r wall cpu < <(timed "$dir/cycles.log" "${cycles[@]}" "${args[@]}" --out "$dir/cycles.exr")
    render=$(grep -oE 'render_handler_s=[0-9.]+' "$dir/cycles.log" | tail -n 1 | cut -d= -f2)
    error=$(relmse "$dir/cycles.exr" "$cycles_reference")
    row cycles "$mode" "${args[*]}" "$render" "$cpu" "$wall" "$error"
}
run_versor() {
    local mode=${1%% *} args wall cpu render error
    read -ra args <<< "${1#* }"
    read -r wall cpu < <(timed "$dir/versor.log" "$versor" render "$scene" --resolution "${res}x$res" \
        --threads "$threads" -q -o "$dir/versor.exr" "${args[@]}")
    render=$(versor_seconds "$dir/versor.exr")
    error=$(relmse "$dir/versor.exr" "$versor_reference")
    row versor "$mode" "${args[*]}" "$render" "$cpu" "$wall" "$error"
}
# Alternating: Cycles' rungs spread evenly among Versor's.
next_cycles=0
for ((v = 0; v < ${#versor_rungs[@]}; ++v)); do
    while ((next_cycles < ${#cycles_rungs[@]} && next_cycles * ${#versor_rungs[@]} <= v * ${#cycles_rungs[@]})); do
        run_cycles "${cycles_rungs[next_cycles]}"
        next_cycles=$((next_cycles + 1))
    done
    run_versor "${versor_rungs[v]}"
done
for ((; next_cycles < ${#cycles_rungs[@]}; ++next_cycles)); do run_cycles "${cycles_rungs[next_cycles]}"; done
echo "uptime at end: $(uptime)"

# For each Versor mode, the time to Cycles' relMSE at Blender's default (the mean of its runs).
"$python" - "$rows" "$cycles_default" <<'PYTHON'
import math, sys

rows = [line.rstrip("\n").split("\t") for line in open(sys.argv[1])]
default = [r for r in rows if r[0] == "cycles" and r[1] + " " + r[2] == sys.argv[2]]
target = sum(float(r[6]) for r in default) / len(default)
cycles_render = sum(float(r[3]) for r in default) / len(default)
cycles_cpu = sum(float(r[4]) for r in default) / len(default)
print("== to Cycles' relMSE at Blender's default (%s; the mean of %d runs): %.3g, reached in %.2f s render-only, %.2f s CPU"
      % (default[0][2], len(default), target, cycles_render, cycles_cpu))


def time_to(points, error):
    """The time at the given error, log-log between the two renders around it; or, when the
    ladder does not bracket it, a bound: at most the cheapest render's time (all are below the
    error), or more than the dearest's (none reaches it)."""
    points = sorted(points)
    for (t0, e0), (t1, e1) in zip(points, points[1:]):
        if min(e0, e1) <= error <= max(e0, e1):
            if e0 == e1:
                return t0, ""
            f = (math.log(error) - math.log(e0)) / (math.log(e1) - math.log(e0))
            return math.exp(math.log(t0) + f * (math.log(t1) - math.log(t0))), ""
    if error > max(e for _, e in points):
        return points[0][0], "at most"
    return points[-1][0], "more than"


def ratio(cycles, versor, bound):
    # A bound on Versor's time is the opposite bound on the ratio.
    return {"": "", "at most": ">= ", "more than": "< "}[bound] + "%.2f" % (cycles / versor)


print("  %-9s %22s %22s %24s %21s" % ("mode", "render s to reach", "CPU s to reach",
                                      "Cycles / Versor, render", "Cycles / Versor, CPU"))
for mode in ("plain", "adaptive", "denoised", "both"):
    ladder = [r for r in rows if r[0] == "versor" and r[1] == mode]
    render, render_bound = time_to([(float(r[3]), float(r[6])) for r in ladder], target)
    cpu, cpu_bound = time_to([(float(r[4]), float(r[6])) for r in ladder], target)
    print("  %-9s %22s %22s %24s %21s" % (mode, ("%s %.2f" % (render_bound, render)).strip(),
                                          ("%s %.2f" % (cpu_bound, cpu)).strip(),
                                          ratio(cycles_render, render, render_bound),
                                          ratio(cycles_cpu, cpu, cpu_bound)))
PYTHON
