#!/usr/bin/env bash
# What denoising buys at equal render time: each scene rendered plainly, with adaptive sampling,
# denoised, and adaptive and denoised, each against a converged reference (rendered once, cached
# under the build folder); then plain again with as many samples as the denoised render took
# time (render and denoise together), the comparison that matters to a user. Prints each
# render's CPU time and relative MSE (versor compare's, R, G, B), and the ratios plain / denoised
# at equal time (above 1: denoised is the cleaner). Times are the process's CPU seconds (user +
# system), so load from other processes shows less than in wall time; still, run it on a quiet
# machine. Not a test. See benchmarks/README.md.
set -euo pipefail

usage() {
    cat <<'USAGE'
usage: benchmarks/denoise_quality.sh [--build DIR] [--resolution WxH] [--spp N] [--threshold E]
                                     [--reference-spp N] [--threads N] [SCENE...]
  --build DIR          the build directory holding bin/versor (default: build)
  --resolution WxH     (default: 256x256)
  --spp N              the samples per pixel of the plain and denoised renders; the adaptive ones
                       take from a quarter of it (at least 4) to four times it (default: 16)
  --threshold E        the adaptive renders' --noise-threshold (default: 0.05)
  --reference-spp N    the reference's samples per pixel (default: 4096)
  --threads N          (default: 2)
  SCENE...             still scenes, not animations (default: scenes/cornell-box.json
                       scenes/still-life.json scenes/obj-under-sky.json)
Run from anywhere; paths are relative to the repository root. Needs python3, oiiotool and /usr/bin/time.
USAGE
}

build=build
resolution=256x256
spp=16
threshold=0.05
reference_spp=4096
threads=2
scenes=()
while [[ $# -gt 0 ]]; do
    case "$1" in
        --build) build="${2:?--build needs a directory}"; shift 2 ;;
        --resolution) resolution="${2:?--resolution needs WxH}"; shift 2 ;;
        --spp) spp="${2:?--spp needs a number}"; shift 2 ;;
        --threshold) threshold="${2:?--threshold needs a number}"; shift 2 ;;
        --reference-spp) reference_spp="${2:?--reference-spp needs a number}"; shift 2 ;;
        --threads) threads="${2:?--threads needs a number}"; shift 2 ;;
        -h|--help) usage; exit 0 ;;
        -*) echo "denoise_quality.sh: unknown argument '$1'" >&2; usage >&2; exit 2 ;;
        *) scenes+=("$1"); shift ;;
    esac
done
for pair in "spp:$spp" "reference-spp:$reference_spp" "threads:$threads"; do
    [[ "${pair#*:}" =~ ^[1-9][0-9]*$ ]] ||
        { echo "denoise_quality.sh: --${pair%%:*} must be a positive integer, found '${pair#*:}'" >&2; exit 2; }
done
[[ "$resolution" =~ ^[1-9][0-9]*x[1-9][0-9]*$ ]] ||
    { echo "denoise_quality.sh: --resolution must be WxH, found '$resolution'" >&2; exit 2; }
min_spp=$((spp / 4 < 4 ? 4 : spp / 4))

cd "$(dirname "$0")/.."
[[ ${#scenes[@]} -gt 0 ]] || scenes=(scenes/cornell-box.json scenes/still-life.json scenes/obj-under-sky.json)
versor="$build/bin/versor"
[[ -x "$versor" ]] || { echo "denoise_quality.sh: no $versor; build first" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# relmse FILE REFERENCE: the relative MSE of FILE's colour against the reference's. Exit
# statuses 1 and 2 are verdicts (warn, fail), which still measure; 3 and 4 (sizes or channels
# differ, a file unreadable: an animated scene's frames are written as NAME.0001.exr, so its
# files are missing) compare nothing, and stop the script rather than let it read an old report.
relmse() {
    local status=0
    rm -f "$work/report.json"
    "$versor" compare "$1" "$2" --channels rgb --json="$work/report.json" >/dev/null 2>&1 || status=$?
    if ((status > 2)) || [[ ! -s "$work/report.json" ]]; then
        echo "denoise_quality.sh: versor compare $1 $2 compared nothing (exit $status); a still scene is needed" >&2
        exit 1
    fi
    python3 -c '
import json, sys
report = json.load(open(sys.argv[1]))
print(report["pairs"][0]["channel_sets"][0]["relative_mse"])' "$work/report.json"
}

# render SCENE OUT ARGS...: the frame at OUT; prints the process's CPU seconds (user + system).
render() {
    local scene=$1 out=$2
    shift 2
    /usr/bin/time -f '%U %S' -o "$work/time" \
        "$versor" render "$scene" --resolution "$resolution" --threads "$threads" -q -o "$out" "$@"
    awk '{ print $1 + $2 }' "$work/time"
}

ratio() { python3 -c "print('%.1f' % ($1 / $2))"; }

for scene in "${scenes[@]}"; do
    [[ -f "$scene" ]] || { echo "denoise_quality.sh: no scene $scene" >&2; exit 1; }
    key=$(sha256sum "$scene" | cut -c1-12)
    reference="$build/denoise-reference-$(basename "$scene" .json)-$key-$resolution-$reference_spp.exr"
    if [[ ! -f "$reference" ]]; then
        echo "rendering the reference ($reference_spp spp) into $reference ..." >&2
        "$versor" render "$scene" --resolution "$resolution" --spp "$reference_spp" --threads "$threads" -q \
            -o "$reference"
    fi
    printf '%s at %s, %s threads, %s spp; reference %s spp\n' "$scene" "$resolution" "$threads" "$spp" "$reference_spp"
    declare -A time error
    for kind in plain adaptive denoised both; do
        case $kind in
            plain) args=(--spp "$spp") ;;
            adaptive) args=(--spp "$((4 * spp))" --noise-threshold "$threshold" --min-spp "$min_spp") ;;
            denoised) args=(--spp "$spp" --denoise) ;;
            both) args=(--spp "$((4 * spp))" --noise-threshold "$threshold" --min-spp "$min_spp" --denoise) ;;
        esac
        time[$kind]=$(render "$scene" "$work/$kind.exr" "${args[@]}")
        error[$kind]=$(relmse "$work/$kind.exr" "$reference")
        printf '  %-9s %-48s %7.2f s CPU  relMSE %.3g\n' "$kind" "${args[*]}" "${time[$kind]}" "${error[$kind]}"
    done
    for kind in adaptive denoised both; do
        equal_spp=$(python3 -c "print(max(1, round($spp * ${time[$kind]} / ${time[plain]})))")
        equal_time=$(render "$scene" "$work/equal.exr" --spp "$equal_spp")
        equal_error=$(relmse "$work/equal.exr" "$reference")
        printf '  plain at %s'"'"'s time: --spp %s, %.2f s CPU, relMSE %.3g: %sx the error of %s\n' "$kind" \
            "$equal_spp" "$equal_time" "$equal_error" "$(ratio "$equal_error" "${error[$kind]}")" "$kind"
    done
done
