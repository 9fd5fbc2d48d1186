#!/usr/bin/env bash
# paired_builds.sh: the CPU-time ratio of two builds of versor on one render, measured so that the
# machine's noise cancels as far as it can (benchmarks/README.md, "Paired runs").
#
# Each round starts both builds at the same moment, one thread each, each pinned to its own core,
# then again with the cores swapped: a core that is slower for a while (this machine's two differ
# by up to 30%) slows both builds equally over the pair. The figure is the geometric mean of the
# rounds' new/old ratios of user + system CPU seconds, with a 95% interval from the spread of
# their logarithms (Student's t), and the range; and the same of the render alone, the EXR
# header's renderTimeSeconds (wall seconds of the frame's render on its one thread: neither
# start-up nor the writing of the files, which other changes than the renderer's move; wall
# time, so it is the noisier of the two when something else runs).
#
#   benchmarks/paired_builds.sh OLD_VERSOR NEW_VERSOR SCENE [--rounds N] [-- RENDER OPTIONS...]
#
# e.g. benchmarks/paired_builds.sh /tmp/old/versor build/bin/versor scenes/cornell-box.json \
#        --rounds 12 -- --spp 4
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/run_statistics.sh"

usage() { echo "usage: $(basename "$0") OLD_VERSOR NEW_VERSOR SCENE [--rounds N] [-- RENDER OPTIONS...]" >&2; exit 2; }
[ $# -ge 3 ] || usage
old=$1 new=$2 scene=$3
shift 3
rounds=12
while [ $# -gt 0 ]; do
    case $1 in
        --rounds) [ $# -ge 2 ] || usage; rounds=$2; shift 2 ;;
        --) shift; break ;;
        *) usage ;;
    esac
done
[[ $rounds =~ ^[1-9][0-9]*$ ]] || { echo "$(basename "$0"): --rounds: expected a positive whole number, found \"$rounds\"" >&2; exit 2; }
for bin in "$old" "$new"; do
    [ -x "$bin" ] || { echo "$(basename "$0"): $bin: not an executable" >&2; exit 2; }
done
[ -f "$scene" ] || { echo "$(basename "$0"): $scene: no such scene file" >&2; exit 2; }
command -v taskset > /dev/null || { echo "$(basename "$0"): needs taskset (util-linux)" >&2; exit 1; }
command -v iinfo > /dev/null || { echo "$(basename "$0"): needs iinfo (openimageio-tools)" >&2; exit 1; }
[ "$(nproc)" -ge 2 ] || { echo "$(basename "$0"): needs two cores, this machine has $(nproc)" >&2; exit 1; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# run CORE BINARY TAG: one render on CORE, its CPU seconds written to $work/TAG.
run() {
    local core=$1 bin=$2 tag=$3
    shift 3
    # run_statistics.sh's timed prints "wall cpu"; the CPU seconds are the figure.
    timed "$work/$tag.log" taskset -c "$core" "$bin" render "$scene" --threads 1 -q -o "$work/$tag.exr" "$@" |
        awk '{ print $2 }' > "$work/$tag"
    [ -s "$work/$tag" ] || exit 1
    # An animation's one frame is written as TAG.NNNN.exr.
    local written
    written=$(ls "$work/$tag".*exr | head -n 1)
    iinfo -v "$written" | awk '$1 == "renderTimeSeconds:" { print $2 }' > "$work/$tag.render"
    rm -f "$work/$tag".*exr
    [ -s "$work/$tag.render" ] || { echo "$(basename "$0"): $bin wrote no renderTimeSeconds" >&2; exit 1; }
}

# summary WHAT RATIO...: the geometric mean of the ratios, its 95% interval and their range.
summary() {
    local what=$1
    shift
    printf '%s\n' "$@" | awk -v what="$what" '
        { l[NR] = log($1); s += l[NR]; if (NR == 1 || $1 < lo) lo = $1; if (NR == 1 || $1 > hi) hi = $1 }
        END {
            m = s / NR
            for (i = 1; i <= NR; i++) v += (l[i] - m) ^ 2
            # Student t quantiles (two-sided 95%) for up to 30 degrees of freedom, then the normal.
            split("12.706 4.303 3.182 2.776 2.571 2.447 2.365 2.306 2.262 2.228 2.201 2.179 2.160 2.145 2.131 2.120 2.110 2.101 2.093 2.086 2.080 2.074 2.069 2.064 2.060 2.056 2.052 2.048 2.045 2.042", t, " ")
            if (NR > 1) {
                df = NR - 1
                half = (df <= 30 ? t[df] : 1.960) * sqrt(v / df / NR)
                printf "new/old %s: geometric mean %.4f, 95%% interval %.4f to %.4f, range %.4f to %.4f, %d rounds\n", what, exp(m), exp(m - half), exp(m + half), lo, hi, NR
            } else {
                printf "new/old %s: %.4f (one round: no interval)\n", what, exp(m)
            }
        }'
}

processRatios=() renderRatios=()
for ((r = 1; r <= rounds; r++)); do
    # Odd rounds put the old build on core 0, even rounds on core 1.
    oldCore=$(((r + 1) % 2)) newCore=$((r % 2))
    run "$oldCore" "$old" old "$@" &
    oldPid=$!
    run "$newCore" "$new" new "$@" &
    newPid=$!
    wait "$oldPid" || exit 1
    wait "$newPid" || exit 1
    o=$(cat "$work/old") n=$(cat "$work/new") oRender=$(cat "$work/old.render") nRender=$(cat "$work/new.render")
    processRatios+=("$(awk -v n="$n" -v o="$o" 'BEGIN { printf "%.4f", n / o }')")
    renderRatios+=("$(awk -v n="$nRender" -v o="$oRender" 'BEGIN { printf "%.4f", n / o }')")
    echo "round $r: old ${o} s CPU, render ${oRender} s (core $oldCore); new ${n} s CPU, render ${nRender} s (core $newCore); load $(load1)"
done
summary "process CPU time" "${processRatios[@]}"
summary "render time" "${renderRatios[@]}"
