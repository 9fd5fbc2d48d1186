#!/usr/bin/env bash
# How close `versor batch --dry-run --estimate` comes to the real run: a batch of bundled scenes
# (stills and animations, each reduced to a few seconds) is estimated, then rendered, RUNS times.
# Prints each scene's estimate, its real time (the report's seconds: load, world build, frames
# and their writing) and the error, then the median and the largest error of the scenes and of
# the whole batch. Not a test. See README.md, "Batches".
set -euo pipefail

usage() {
    cat <<'USAGE'
usage: benchmarks/batch_estimate_accuracy.sh [--build DIR] [--runs N] [--threads N]
  --build DIR    the build directory holding bin/versor (default: build)
  --runs N       estimates and runs of the batch (default: 3)
  --threads N    worker threads of both (default: 2)
Run from anywhere; paths are relative to the repository root. Needs python3.
USAGE
}

build=build
runs=3
threads=2
while [[ $# -gt 0 ]]; do
    case "$1" in
        --build) build="${2:?--build needs a directory}"; shift 2 ;;
        --runs) runs="${2:?--runs needs a number}"; shift 2 ;;
        --threads) threads="${2:?--threads needs a number}"; shift 2 ;;
        -h|--help) usage; exit 0 ;;
        *) echo "batch_estimate_accuracy.sh: unknown argument '$1'" >&2; usage >&2; exit 2 ;;
    esac
done
[[ "$runs" =~ ^[1-9][0-9]*$ ]] || { echo "batch_estimate_accuracy.sh: --runs must be a positive integer, found '$runs'" >&2; exit 2; }
[[ "$threads" =~ ^[0-9]+$ ]] || { echo "batch_estimate_accuracy.sh: --threads must be a number, found '$threads'" >&2; exit 2; }

cd "$(dirname "$0")/.."
versor="$(pwd)/$build/bin/versor"
[[ -x "$versor" ]] || { echo "batch_estimate_accuracy.sh: no $versor; build first" >&2; exit 1; }
scenes="$(pwd)/scenes"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
cat >jobs.txt <<JOBS
$scenes/cornell-box.json --spp 16 -o out/cornell.exr
$scenes/materials.json --spp 8 --resolution 320x160 -o out/materials.exr
$scenes/still-life.json --spp 16 --resolution 240x160 -o out/still.exr
$scenes/turntable-knot.json --frames 1-6 --spp 8 -o out/knot.####.exr
$scenes/motion-blur-spin.json --frames 1-4 --spp 8 -o out/blur.####.exr
$scenes/camera-fly-around.json --frames 0-5 --spp 8 -o out/fly.####.exr
JOBS

for ((run = 1; run <= runs; ++run)); do
    rm -rf out
    "$versor" batch --job-file jobs.txt --threads "$threads" --dry-run --estimate >"estimate.$run.txt"
    "$versor" batch --job-file jobs.txt --threads "$threads" -q --report "report.$run.json" 2>/dev/null
done

python3 - "$runs" <<'PY'
import json, re, statistics, sys

def seconds(text):
    # formatSeconds(): "12.3 s", "4:05 min", "2:03:04 h".
    value, unit = text.split(" ")
    parts = [float(p) for p in value.split(":")]
    return sum(p * 60 ** (len(parts) - 1 - i) for i, p in enumerate(parts))

scene_errors, batch_errors = [], []
for run in range(1, int(sys.argv[1]) + 1):
    estimates = {}
    for line in open(f"estimate.{run}.txt"):
        m = re.match(r"(\S+): frames .*; about ([0-9.:]+ (?:s|min|h)) \(probe", line)
        if m:
            estimates[m.group(1)] = seconds(m.group(2))
    report = json.load(open(f"report.{run}.json"))
    total_estimate = total_real = 0.0
    for scene in report["scenes"]:
        estimate, real = estimates[scene["path"]], scene["seconds"]
        total_estimate += estimate
        total_real += real
        error = estimate / real - 1
        scene_errors.append(abs(error))
        print(f"run {run}  {scene['path'].rsplit('/', 1)[-1]:<24} estimate {estimate:6.1f} s  real {real:6.2f} s  {error:+6.0%}")
    error = total_estimate / total_real - 1
    batch_errors.append(abs(error))
    print(f"run {run}  {'whole batch':<24} estimate {total_estimate:6.1f} s  real {total_real:6.2f} s  {error:+6.0%}")
print(f"scenes: median error {statistics.median(scene_errors):.0%}, largest {max(scene_errors):.0%}")
print(f"whole batch: median error {statistics.median(batch_errors):.0%}, largest {max(batch_errors):.0%}")
PY
