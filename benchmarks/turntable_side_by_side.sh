#!/usr/bin/env bash
# Versor against Blender Cycles on the same 24-frame Cornell-box turntable (the tall box turns 0 to
# 90 degrees about +y), whole processes timed from start to exit (the last frame written), run
# alternately so that load from other processes falls on both. Also, unless --no-still, the
# Cornell still (512x512, 64 spp) the same way. Prints every run with the load average around it,
# then the median wall seconds, seconds per frame and the ratio Cycles / Versor (the issue's
# target for the turntable: >= 2), and the same in process CPU seconds (user + system), which
# other jobs on the machine disturb less. See benchmarks/README.md, "turntable_side_by_side.sh".
set -euo pipefail

usage() {
    cat <<'EOF'
usage: benchmarks/turntable_side_by_side.sh [--build DIR] [--runs N] [--threads N] [--no-still]
  --build DIR    the build directory holding bin/versor (default: build)
  --runs N       timed runs of each renderer per scene (default: 3; the median is reported)
  --threads N    threads of both renderers (default: 2)
  --no-still     only the turntable, not the Cornell still
Run from anywhere; paths are relative to the repository root. Needs blender and /usr/bin/time.
EOF
}

build=build
runs=3
threads=2
still=1
while [[ $# -gt 0 ]]; do
    case "$1" in
        --build) build="${2:?--build needs a directory}"; shift 2 ;;
        --runs) runs="${2:?--runs needs a number}"; shift 2 ;;
        --threads) threads="${2:?--threads needs a number}"; shift 2 ;;
        --no-still) still=0; shift ;;
        -h|--help) usage; exit 0 ;;
        *) echo "turntable_side_by_side.sh: unknown argument '$1'" >&2; usage >&2; exit 2 ;;
    esac
done
[[ "$runs" =~ ^[1-9][0-9]*$ ]] || { echo "turntable_side_by_side.sh: --runs must be a positive integer, found '$runs'" >&2; exit 2; }
[[ "$threads" =~ ^[1-9][0-9]*$ ]] || { echo "turntable_side_by_side.sh: --threads must be a positive integer, found '$threads'" >&2; exit 2; }

cd "$(dirname "$0")/.."
source benchmarks/run_statistics.sh
versor="$build/bin/versor"
cycles_script=/work/shared/bench/cycles_cornell.py
[[ -x "$versor" ]] || { echo "turntable_side_by_side.sh: no $versor (build it: ninja -C $build versor)" >&2; exit 1; }
[[ -x /usr/bin/time ]] || { echo "turntable_side_by_side.sh: /usr/bin/time is missing (apt-get install time)" >&2; exit 1; }
command -v blender > /dev/null || { echo "turntable_side_by_side.sh: blender is not on PATH" >&2; exit 1; }
[[ -f "$cycles_script" ]] || { echo "turntable_side_by_side.sh: no $cycles_script" >&2; exit 1; }

scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT


# timed LOG COMMAND...: runs the command with its output in LOG, prints its wall seconds and its
# CPU seconds (user + system, its children included).
timed() {
    local log=$1
    shift
    if ! /usr/bin/time -f '%e %U %S' -o "$scratch/seconds" "$@" > "$log" 2>&1; then
        echo "turntable_side_by_side.sh: failed: $*" >&2
        tail -n 20 "$log" >&2
        exit 1
    fi
    tail -n 1 "$scratch/seconds" | awk '{ printf "%s %.2f\n", $1, $2 + $3 }'
}


# compare NAME FRAMES VERSOR_ARGS -- CYCLES_ARGS: the alternating runs and the summary of one scene.
compare() {
    local name=$1 frames=$2
    shift 2
    local versor_args=() cycles_args=()
    while [[ $1 != -- ]]; do versor_args+=("$1"); shift; done
    shift
    cycles_args=("$@")
    local v_times=() c_times=() v_cpus=() c_cpus=() loads=()
    echo "== $name: $runs runs each, alternating, $threads threads"
    for ((i = 1; i <= runs; ++i)); do
        local l0 v l1 c l2
        l0=$(load1)
        v=$(timed "$scratch/versor.log" "$versor" render "${versor_args[@]}" --threads "$threads" -q)
        l1=$(load1)
        c=$(timed "$scratch/cycles.log" blender -b --factory-startup -noaudio -P "$cycles_script" -- \
            "${cycles_args[@]}" --threads "$threads")
        l2=$(load1)
        v_times+=("${v% *}")
        v_cpus+=("${v#* }")
        c_times+=("${c% *}")
        c_cpus+=("${c#* }")
        loads+=("$l0" "$l1" "$l2")
        printf '  run %d: versor %7.2f s, %7.2f CPU s (load %s -> %s)   cycles %7.2f s, %7.2f CPU s (load %s -> %s)\n' \
            "$i" "${v% *}" "${v#* }" "$l0" "$l1" "${c% *}" "${c#* }" "$l1" "$l2"
    done
    local vm cm
    vm=$(median "${v_times[@]}")
    cm=$(median "${c_times[@]}")
    awk -v vm="$vm" -v cm="$cm" -v vc="$(median "${v_cpus[@]}")" -v cc="$(median "${c_cpus[@]}")" -v n="$frames" -v vlo="$(minimum "${v_times[@]}")" -v vhi="$(maximum "${v_times[@]}")" \
        -v clo="$(minimum "${c_times[@]}")" -v chi="$(maximum "${c_times[@]}")" \
        -v llo="$(minimum "${loads[@]}")" -v lhi="$(maximum "${loads[@]}")" 'BEGIN {
        printf "  median wall: versor %.2f s (%.3f s/frame; runs %.2f..%.2f), cycles %.2f s (%.3f s/frame; runs %.2f..%.2f)\n",
            vm, vm / n, vlo, vhi, cm, cm / n, clo, chi
        printf "  median CPU: versor %.2f s (%.3f s/frame), cycles %.2f s (%.3f s/frame)\n", vc, vc / n, cc, cc / n
        printf "  ratio cycles / versor: wall %.2f, CPU %.2f   (1-minute load average %.2f..%.2f on %d cores)\n",
            cm / vm, cc / vc, llo, lhi, '"$(nproc)"'
    }'
}

echo "versor: $("$versor" --version 2>/dev/null | head -n 1 || echo "$versor")"
echo "blender: $(blender --version 2>/dev/null | head -n 1)"
echo "uptime at start: $(uptime)"

compare "turntable, scenes/bench/cornell-turntable.json (24 frames, 256x256, 16 spp, max depth 8)" 24 \
    scenes/bench/cornell-turntable.json -- \
    --res 256 --spp 16 --animate --frames 1 24 --out /tmp/cycles_tt/frame_####

if [[ $still == 1 ]]; then
    compare "still, scenes/cornell-box.json (512x512, 64 spp, max depth 8)" 1 \
        scenes/cornell-box.json -- \
        --res 512 --spp 64 --out "$scratch/cycles_still.exr"
fi
echo "uptime at end: $(uptime)"
