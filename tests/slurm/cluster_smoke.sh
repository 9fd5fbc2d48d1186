# The local Slurm cluster that the `versor farm` test (farm_cluster.sh) stands on, proven with
# plain sbatch jobs and no versor: an array job with a throttle (--array=0-3%2) runs every task
# once with its own task id and the task count, never more than two at once; scancel of one
# task of a running array shows CANCELLED in scontrol and leaves the other running; stopping
# the cluster with that task still running leaves no process alive and closes the ports.
# Prints how long each phase took.
source "$(dirname "$0")/lib.sh"

elapsed() {
    awk -v a="$1" -v b="$2" 'BEGIN { printf "%.1f", b - a }'
}

t_begin=$EPOCHREALTIME
slurm_start_cluster 100
t_started=$EPOCHREALTIME

# --- an array job with a throttle ------------------------------------------------------------
shared=$CLUSTER_DIR/shared
mkdir "$shared"
cat >"$shared/task.sh" <<'EOF'
#!/bin/bash
# One array task: its id and the task count, and when it ran (a second at least, so that a
# broken throttle would show as three or four overlapping intervals). The shared folder is
# the first argument: any --export other than the default ALL makes slurmd load the user's
# login environment, which delays each launch by 3-5 s here.
set -eu
SHARED=$1
echo "$EPOCHREALTIME" >"$SHARED/start.$SLURM_ARRAY_TASK_ID"
echo "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT" >"$SHARED/task.$SLURM_ARRAY_TASK_ID"
sleep 1
echo "$EPOCHREALTIME" >"$SHARED/end.$SLURM_ARRAY_TASK_ID"
EOF
chmod +x "$shared/task.sh"

t_submit=$EPOCHREALTIME
job=$(slurm_submit --array=0-3%2 --job-name=smoke --output="$shared/slurm-%A_%a.out" \
    "$shared/task.sh" "$shared")
wait_for_job "$job" 60 || fail "the array job $job did not finish"
t_array=$EPOCHREALTIME

intervals=()
for task in 0 1 2 3; do
    [[ -f "$shared/task.$task" ]] || fail "array task $task wrote nothing; its output: $(cat "$shared/slurm-${job}_$task.out" 2>&1)"
    [[ "$(cat "$shared/task.$task")" == "$task/4" ]] ||
        fail "array task $task wrote \"$(cat "$shared/task.$task")\", expected \"$task/4\""
    [[ -f "$shared/end.$task" ]] || fail "array task $task did not run to its end"
    intervals+=("$(cat "$shared/start.$task") $(cat "$shared/end.$task")")
done
states=$(array_task_states "$job" | tr '\n' ',')
[[ "$states" == "0 COMPLETED,1 COMPLETED,2 COMPLETED,3 COMPLETED," ]] ||
    fail "expected the four tasks COMPLETED in scontrol, found: $states"
overlap=$(max_overlap "${intervals[@]}")
first_start=$(printf '%s\n' "${intervals[@]}" | sort -g | head -1 | cut -d' ' -f1)
((overlap >= 1 && overlap <= 2)) || fail "--array=0-3%2 ran $overlap tasks at once: ${intervals[*]}"

# --- scancel of one task of a running array --------------------------------------------------
sleeper=$(slurm_submit --array=0-1 --job-name=sleeper --output=/dev/null --wrap "sleep 300")
wait_for_state "${sleeper}_0" RUNNING 30 || fail "task 0 of $sleeper did not start"
wait_for_state "${sleeper}_1" RUNNING 30 || fail "task 1 of $sleeper did not start"
scancel "${sleeper}_1"
wait_for_state "${sleeper}_1" CANCELLED 30 || fail "task 1 of $sleeper is not CANCELLED after scancel"
state=$(job_state "${sleeper}_0")
[[ "$state" == RUNNING ]] || fail "scancel ${sleeper}_1 touched task 0 too: it is $state"
t_cancel=$EPOCHREALTIME

# --- stop with a task still running ----------------------------------------------------------
node=$(sinfo -h -N -o "%N at %o")
started=$(slurm_cluster_processes "$CLUSTER_DIR")
(($(wc -l <<<"$started") >= 4)) ||
    fail "expected munged, slurmctld, slurmd and the running task's processes, found: $started"
ports=$(slurm_cluster_ports "$CLUSTER_DIR")
[[ "$ports" =~ ^[0-9]+\ [0-9]+\ $ ]] || fail "no SlurmctldPort and SlurmdPort in $SLURM_CONF"

"$LOCAL_CLUSTER" stop "$CLUSTER_DIR" || fail "local_cluster.sh stop failed"
t_stopped=$EPOCHREALTIME
expect_cluster_gone "$started" "$ports"
left=$(slurm_cluster_processes "$CLUSTER_DIR")
[[ -z "$left" ]] || fail "processes of the cluster still alive after stop: $left"
# Stopping again is harmless.
"$LOCAL_CLUSTER" stop "$CLUSTER_DIR" || fail "a second local_cluster.sh stop failed"

echo "node $node; cycle: start $(elapsed "$t_begin" "$t_started") s, array job of 4 tasks (%2, 1 s each)" \
    "$(elapsed "$t_started" "$t_array") s, cancel $(elapsed "$t_array" "$t_cancel") s," \
    "stop $(elapsed "$t_cancel" "$t_stopped") s, total $(elapsed "$t_begin" "$t_stopped") s;" \
    "at most $overlap tasks at once, the first $(elapsed "$t_submit" "$first_start") s after sbatch"
