#!/usr/bin/env bash
# What adaptive sampling buys at equal render time: a scene rendered with --noise-threshold E
# (at most --spp samples a pixel) and plainly with as many samples per pixel as take the same
# time, each against a converged reference (rendered once, cached under the build folder).
# Prints each render's time, samples and relative MSE (versor compare's), and the ratio plain /
# adaptive (above 1: adaptive is the cleaner at equal time). The plain render's spp is found by
# timing a first plain render at the adaptive one's mean spp and scaling it to the adaptive
# render's time. Times are the frames' renderTimeSeconds (wall time at --threads, so load from
# other processes shows; run it on a quiet machine). Not a test. See benchmarks/README.md.
set -euo pipefail

usage() {
    cat <<'USAGE'
usage: benchmarks/adaptive_sampling.sh [--build DIR] [--scene FILE] [--resolution WxH] [--threshold E]
                                       [--spp N] [--reference-spp N] [--threads N]
  --build DIR          the build directory holding bin/versor (default: build)
  --scene FILE         (default: scenes/cornell-box.json)
  --resolution WxH     (default: 128x128)
  --threshold E        the adaptive render's --noise-threshold (default: 0.02)
  --spp N              the adaptive render's most samples per pixel (default: 1024)
  --reference-spp N    the reference's samples per pixel (default: 8192)
  --threads N          (default: 2)
Run from anywhere; paths are relative to the repository root. Needs python3, oiiotool and /usr/bin/time.
USAGE
}

build=build
scene=scenes/cornell-box.json
resolution=128x128
threshold=0.02
spp=1024
reference_spp=8192
threads=2
while [[ $# -gt 0 ]]; do
    case "$1" in
        --build) build="${2:?--build needs a directory}"; shift 2 ;;
        --scene) scene="${2:?--scene needs a file}"; shift 2 ;;
        --resolution) resolution="${2:?--resolution needs WxH}"; shift 2 ;;
        --threshold) threshold="${2:?--threshold needs a number}"; shift 2 ;;
        --spp) spp="${2:?--spp needs a number}"; shift 2 ;;
        --reference-spp) reference_spp="${2:?--reference-spp needs a number}"; shift 2 ;;
        --threads) threads="${2:?--threads needs a number}"; shift 2 ;;
        -h|--help) usage; exit 0 ;;
        *) echo "adaptive_sampling.sh: unknown argument '$1'" >&2; usage >&2; exit 2 ;;
    esac
done
for pair in "spp:$spp" "reference-spp:$reference_spp" "threads:$threads"; do
    [[ "${pair#*:}" =~ ^[1-9][0-9]*$ ]] ||
        { echo "adaptive_sampling.sh: --${pair%%:*} must be a positive integer, found '${pair#*:}'" >&2; exit 2; }
done
[[ "$resolution" =~ ^[1-9][0-9]*x[1-9][0-9]*$ ]] ||
    { echo "adaptive_sampling.sh: --resolution must be WxH, found '$resolution'" >&2; exit 2; }

cd "$(dirname "$0")/.."
versor="$build/bin/versor"
[[ -x "$versor" ]] || { echo "adaptive_sampling.sh: no $versor; build first" >&2; exit 1; }
[[ -f "$scene" ]] || { echo "adaptive_sampling.sh: no scene $scene" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# The reference, once per scene, size and sample count (and rendered again when the scene changes).
key=$(sha256sum "$scene" | cut -c1-12)
reference="$build/adaptive-reference-$(basename "$scene" .json)-$key-$resolution-$reference_spp.exr"
if [[ ! -f "$reference" ]]; then
    echo "rendering the reference ($reference_spp spp) into $reference ..." >&2
    "$versor" render "$scene" --resolution "$resolution" --spp "$reference_spp" --threads "$threads" -q -o "$reference"
fi

# header ATTRIBUTE FILE: one attribute of an EXR's header, as the frame wrote it.
header() {
    oiiotool --info -v "$2" | sed -n "s/^    $1: //p"
}

# relmse FILE: the relative MSE of FILE's colour against the reference.
relmse() {
    "$versor" compare "$1" "$reference" --channels rgb --json="$work/report.json" >/dev/null 2>&1 || true
    python3 -c '
import json, sys
report = json.load(open(sys.argv[1]))
print(report["pairs"][0]["channel_sets"][0]["relative_mse"])' "$work/report.json"
}

render() {  # render OUT ARGS...: the frame at OUT; prints the process's CPU seconds (user + system)
    local out=$1
    shift
    /usr/bin/time -f '%U %S' -o "$work/time" \
        "$versor" render "$scene" --resolution "$resolution" --threads "$threads" -q -o "$out" "$@"
    awk '{ print $1 + $2 }' "$work/time"
}

adaptive_time=$(render "$work/adaptive.exr" --spp "$spp" --noise-threshold "$threshold")
mean_spp=$(header versor:meanSpp "$work/adaptive.exr")
probe_spp=$(python3 -c "print(max(1, round($mean_spp)))")
probe_time=$(render "$work/probe.exr" --spp "$probe_spp")
plain_spp=$(python3 -c "print(max(1, round($probe_spp * $adaptive_time / $probe_time)))")
plain_time=$(render "$work/plain.exr" --spp "$plain_spp")
adaptive_error=$(relmse "$work/adaptive.exr")
probe_error=$(relmse "$work/probe.exr")
plain_error=$(relmse "$work/plain.exr")

printf 'scene %s at %s, %s threads; reference %s spp\n' "$scene" "$resolution" "$threads" "$reference_spp"
printf 'adaptive  --noise-threshold %s --spp %s: %.2f s CPU, mean %.1f spp, relMSE %.3g\n' \
    "$threshold" "$spp" "$adaptive_time" "$mean_spp" "$adaptive_error"
printf 'plain     --spp %s (same samples):        %.2f s CPU, relMSE %.3g\n' "$probe_spp" "$probe_time" "$probe_error"
printf 'plain     --spp %s (same time):           %.2f s CPU, relMSE %.3g\n' "$plain_spp" "$plain_time" "$plain_error"
python3 -c "print('relMSE plain / adaptive at equal samples: %.2f' % ($probe_error / $adaptive_error))"
python3 -c "print('relMSE plain / adaptive at equal time: %.2f' % ($plain_error / $adaptive_error))"
