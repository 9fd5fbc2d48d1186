#!/usr/bin/env bash
# What a farm costs over one process: the same batch of two animated scenes rendered (1) by
# `versor batch` in one process with 2 threads and (2) by `versor farm submit --shards 4
# --max-running 2 --threads 1` on a private one-node Slurm cluster (tests/slurm/local_cluster.sh),
# so that both use the machine's 2 cores. Prints both wall times and, per array task, its wall
# time (from a wrapper around versor: process start to exit), the time its frames rendered (the
# report's per-frame render seconds) and the rest: start-up, reading the plan that `farm submit`
# wrote (plan.json; the tasks no longer load every scene to plan), the scene load and world
# build, each frame's animation update, claim and EXR encode, and the last report (the frames'
# commits, with their two fsyncs, and the other report rewrites run beside the render). The
# target: that rest under 5% of the job's render time. Figures and the breakdown in
# benchmarks/README.md; other helpers' builds inflate it, so run it at low load (the load is
# printed) and more than once.
set -euo pipefail

usage() {
    cat <<'USAGE'
usage: benchmarks/farm_overhead.sh [--build DIR] [--frames N] [--spp N] [--resolution WxH]
  --build DIR        the build directory holding bin/versor (default: build)
  --frames N         frames of each of the two scenes (default: 12)
  --spp N            samples per pixel (default: 64)
  --resolution WxH   frame size (default: 160x120)
Needs slurmctld, slurmd, slurm-client and munge (the cluster is started and stopped here).
USAGE
}

build=build
frames=12
spp=64
resolution=160x120
while [[ $# -gt 0 ]]; do
    case "$1" in
        --build) build="${2:?--build needs a directory}"; shift 2 ;;
        --frames) frames="${2:?--frames needs a number}"; shift 2 ;;
        --spp) spp="${2:?--spp needs a number}"; shift 2 ;;
        --resolution) resolution="${2:?--resolution needs WxH}"; shift 2 ;;
        -h|--help) usage; exit 0 ;;
        *) usage >&2; exit 2 ;;
    esac
done
root=$(cd "$(dirname "$0")/.." && pwd)
versor=$(realpath "$root/$build/bin/versor" 2>/dev/null || realpath "$build/bin/versor")
[[ -x "$versor" ]] || { echo "no versor executable in $build/bin" >&2; exit 2; }
shim=$(find "$(dirname "$(dirname "$versor")")" -name 'libversor_slurm_loopback_hostname.so' -print -quit 2>/dev/null || true)
[[ -n "$shim" ]] && export VERSOR_SLURM_LOOPBACK_SHIM=${VERSOR_SLURM_LOOPBACK_SHIM:-$shim}

source "$root/tests/slurm/lib.sh"
slurm_start_cluster 1800
work=$CLUSTER_DIR/bench
mkdir -p "$work/local"
cd "$work"
for scene in a b; do
    cat >"$scene.json" <<JSON
{
  "animation": { "first_frame": 1, "last_frame": $frames },
  "camera": { "position": [0, 1, 4], "look_at": [0, 0.5, 0] },
  "film": { "resolution": [${resolution%x*}, ${resolution#*x}], "spp": $spp },
  "output": { "path": "out/$scene.####.exr" },
  "materials": { "white": { "type": "diffuse" } },
  "objects": [ { "shape": "box", "material": "white", "translation": [0, 0.5, 0], "spin": { "turns": 1 } } ],
  "environment": { "color": [1, 1, 1] }
}
JSON
done
elapsed() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2f", b - a }'; }
# Sum of the per-frame render seconds in the reports given (a frame's "seconds" is the line
# before its "samples_per_second").
render_seconds() {
    awk '/"seconds":/ { s = $2 + 0 } /"samples_per_second":/ { total += s } END { printf "%.2f", total }' "$@"
}

echo "batch: 2 scenes x $frames frames, $resolution, $spp spp; machine: $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"

t0=$EPOCHREALTIME
# Outputs of its own (local/out), so that the farm's tasks find none to skip.
printf '%s -o local/out/a.####.exr\n%s -o local/out/b.####.exr\n' "$work/a.json" "$work/b.json" >local.txt
"$versor" batch --job-file local.txt --threads 2 -q --report local/report.json 2>local/log.txt ||
    fail "the local batch failed: $(cat local/log.txt)"
t1=$EPOCHREALTIME
local_wall=$(elapsed "$t0" "$t1")
local_render=$(render_seconds local/report.json)
echo "local: one process, 2 threads: wall $local_wall s, frames rendering $local_render s"

# The same 4 shards as two local processes of 1 thread at a time, without Slurm: what the farm
# costs beyond splitting the work into processes.
mkdir -p local2
t4=$EPOCHREALTIME
pids=()
for half in 0 1; do
    (
        for shard in $((half * 2)) $((half * 2 + 1)); do
            "$versor" batch --job-file local.txt --threads 1 -q --shard "$shard/4" \
                --report "local2/report.$shard.json" 2>>local2/log.txt || exit 1
        done
    ) &
    pids+=($!)
done
# Not a bare wait: the cluster's watchdog is a child of this shell too.
wait "${pids[@]}" || fail "a local shard failed: $(cat local2/log.txt)"
t5=$EPOCHREALTIME
echo "local: the 4 shards as 2 processes at a time, 1 thread each: wall $(elapsed "$t4" "$t5") s"

# The tasks run versor through this wrapper, which records each process's start and end.
cat >timed_versor <<SH
#!/bin/bash
start=\$EPOCHREALTIME
"$versor" "\$@"
status=\$?
echo "\$SLURM_ARRAY_TASK_ID \$start \$EPOCHREALTIME" >>"$work/task_times"
exit \$status
SH
chmod +x timed_versor
t2=$EPOCHREALTIME
"$versor" farm submit a.json b.json --shards 4 --max-running 2 --threads 1 --farm-dir farm --name bench \
    --versor "$work/timed_versor" >submit.txt
job=$(sed -nE 's/^submitted Slurm job ([0-9]+):.*/\1/p' submit.txt)
wait_for_job "$job" 1700 || fail "the farm job $job did not finish"
t3=$EPOCHREALTIME
farm_wall=$(elapsed "$t2" "$t3")
"$versor" farm status farm >/dev/null || fail "the farm job is not complete: $("$versor" farm status farm)"
echo "farm: 4 tasks, 2 at once, 1 thread each: wall $farm_wall s (submit to the last task's end)," \
    "$(awk -v f="$farm_wall" -v l="$local_wall" 'BEGIN { printf "%+.1f%%", (f / l - 1) * 100 }') against local"

total_rest=0
total_render=0
printf '%-6s %9s %9s %9s %7s\n' task wall render rest rest%
while read -r task start end; do
    wall=$(elapsed "$start" "$end")
    render=$(render_seconds "farm/reports/${job}_${task}.json")
    rest=$(awk -v w="$wall" -v r="$render" 'BEGIN { printf "%.2f", w - r }')
    printf '%-6s %9s %9s %9s %6.1f%%\n' "$task" "$wall" "$render" "$rest" "$(awk -v a="$rest" -v b="$render" 'BEGIN { print 100 * a / b }')"
    total_rest=$(awk -v a="$total_rest" -v b="$rest" 'BEGIN { print a + b }')
    total_render=$(awk -v a="$total_render" -v b="$render" 'BEGIN { print a + b }')
done < <(sort -n task_times)
echo "per-task overhead (start-up, plan, world build, claims, writes): $total_rest s over $total_render s of rendering:" \
    "$(awk -v a="$total_rest" -v b="$total_render" 'BEGIN { printf "%.2f%%", 100 * a / b }') (target < 5%)"
# What any batch pays beyond path tracing, farm or not (frame writes with their fsyncs, animation
# updates, the world build): the local one-process batch's own rest. The farm's own share is
# the tasks' rest less that.
local_rest=$(awk -v w="$local_wall" -v r="$local_render" 'BEGIN { printf "%.2f", w - r }')
echo "the local batch's own rest (start-up, world builds, updates, EXR and report writes): $local_rest s," \
    "$(awk -v a="$local_rest" -v b="$local_render" 'BEGIN { printf "%.2f%%", 100 * a / b }') of its rendering;" \
    "the farm's own share: $(awk -v t="$total_rest" -v l="$local_rest" -v r="$total_render" \
        'BEGIN { printf "%.2f s, %.2f%%", t - l, 100 * (t - l) / r }') of the farm's rendering"
echo "scheduling (farm wall minus the busiest slot's task walls): $(sort -n task_times | awk '
    { w[NR] = $3 - $2; s[NR] = $2; e[NR] = $3 } END {
      # Two slots: the job span less the mean busy time of a slot.
      lo = s[1]; hi = e[1]; for (i = 1; i <= NR; i++) { if (s[i] < lo) lo = s[i]; if (e[i] > hi) hi = e[i]; busy += w[i] }
      printf "tasks span %.2f s, busy %.2f s per slot", hi - lo, busy / 2 }')"
