#!/usr/bin/env bash
# How much a turntable flickers, plain, denoised frame by frame and denoised with the
# neighbouring frames (--denoise-temporal): a model's 48-frame turntable (versor turntable's
# studio) is rendered once with --denoise-temporal (its files hold the rendered colour as
# noisy.R/G/B and the temporal result as R, G, B), each of its frames is denoised again by itself
# (versor denoise), and the three sequences are measured against a converged one (rendered once,
# cached under the build folder) by benchmarks/temporal_flicker.py: the motion-compensated
# frame-to-frame differences' relative MSE against the converged sequence's, and the mean relMSE.
# Not a test. See benchmarks/README.md, "temporal_flicker.sh".
set -euo pipefail

usage() {
    cat <<'USAGE'
usage: benchmarks/temporal_flicker.sh [--build DIR] [--model OBJ] [--up AXIS] [--resolution WxH] [--spp N]
                                      [--reference-spp N] [--frames N]
  --build DIR          the build directory holding bin/versor (default: build)
  --model OBJ          the model on the turntable (default: scenes/meshes/mug_z_up.obj, --up z)
  --up AXIS            the model's up axis (default: z)
  --resolution WxH     (default: 160x120)
  --spp N              the samples per pixel of the sequence measured (default: 16)
  --reference-spp N    the converged sequence's (default: 2048)
  --frames N           frames in the turn (default: 48)
Run from anywhere; paths are relative to the repository root. Needs /usr/bin/python3 with
python3-openimageio and python3-numpy, and /usr/bin/time.
USAGE
}

build=build
model=scenes/meshes/mug_z_up.obj
up=z
resolution=160x120
spp=16
reference_spp=2048
frames=48
while [[ $# -gt 0 ]]; do
    case "$1" in
        --build) build="${2:?--build needs a directory}"; shift 2 ;;
        --model) model="${2:?--model needs a file}"; shift 2 ;;
        --up) up="${2:?--up needs an axis}"; shift 2 ;;
        --resolution) resolution="${2:?--resolution needs WxH}"; shift 2 ;;
        --spp) spp="${2:?--spp needs a number}"; shift 2 ;;
        --reference-spp) reference_spp="${2:?--reference-spp needs a number}"; shift 2 ;;
        --frames) frames="${2:?--frames needs a number}"; shift 2 ;;
        -h|--help) usage; exit 0 ;;
        *) echo "temporal_flicker.sh: unknown argument '$1'" >&2; usage >&2; exit 2 ;;
    esac
done
for value in "$spp" "$reference_spp" "$frames"; do
    [[ "$value" =~ ^[1-9][0-9]*$ ]] || { echo "temporal_flicker.sh: expected a positive integer, found '$value'" >&2; exit 2; }
done
[[ "$resolution" =~ ^[1-9][0-9]*x[1-9][0-9]*$ ]] || { echo "temporal_flicker.sh: expected WxH, found '$resolution'" >&2; exit 2; }

cd "$(dirname "$0")/.."
source benchmarks/run_statistics.sh
versor="$build/bin/versor"
[[ -x "$versor" ]] || { echo "temporal_flicker.sh: no $versor; build first" >&2; exit 1; }
work="$build/temporal-flicker"
key="$(basename "$model" .obj)-$up-$resolution-$frames"
mkdir -p "$work"
scene="$work/$key.json"
"$versor" turntable "$model" --up "$up" --frames "$frames" --resolution "$resolution" --no-render --force \
    --scene-out "$scene" -o "$work/unused.####.exr" -q

reference="$work/reference-$key-$reference_spp"
if [[ ! -f "$reference/frame.$(printf %04d "$frames").exr" ]]; then
    echo "rendering the converged sequence ($frames frames at $reference_spp spp, cached in $reference)" >&2
    read -r _ seconds < <(timed "$work/last.log" "$versor" render "$scene" --spp "$reference_spp" --denoise-temporal \
        -o "$reference/frame.####.exr")
    echo "  $seconds CPU seconds" >&2
fi

test="$work/test-$key-$spp"
rm -rf "$test" "$test-each"
read -r _ render_seconds < <(timed "$work/last.log" "$versor" render "$scene" --spp "$spp" --denoise \
    -o "$test-each/frame.####.exr")
read -r _ temporal_seconds < <(timed "$work/last.log" "$versor" render "$scene" --spp "$spp" --denoise-temporal \
    -o "$test/frame.####.exr")
echo "$frames frames of $resolution at $spp spp: $render_seconds CPU s rendered and denoised frame by frame," \
    "$temporal_seconds CPU s with the temporal pass"
/usr/bin/python3 benchmarks/temporal_flicker.py --frames "$frames" "$reference/frame.%04d.exr" \
    "plain=$test/frame.%04d.exr:noisy.R,noisy.G,noisy.B" \
    "denoised-each-frame=$test-each/frame.%04d.exr:R,G,B" \
    "denoised-temporal=$test/frame.%04d.exr:R,G,B"
