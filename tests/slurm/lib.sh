# Shared by the tests that need a Slurm cluster (sourced, not run). `slurm_start_cluster`
# starts a private one-node cluster on loopback (local_cluster.sh) in a fresh temporary folder
# and points sbatch, squeue, scontrol and scancel at it; a trap stops it and removes the folder
# whatever way the test ends (success, failure, set -e, INT, TERM, its own deadline). The other
# helpers submit jobs and read their states the fast way: squeue -h polled every 0.2 s (much
# faster than sbatch --wait), then scontrol for final states (sacct needs accounting, which a
# local cluster does not have).
set -euo pipefail

SLURM_LIB_DIR=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
LOCAL_CLUSTER=$SLURM_LIB_DIR/local_cluster.sh
CLUSTER_DIR=""
SLURM_WATCHDOG_PID=""
SLURM_PREVIOUS_EXIT_TRAP=""

# Job states after which a job (or an array task) never runs again.
readonly SLURM_FINAL_STATES="BOOT_FAIL CANCELLED COMPLETED DEADLINE FAILED NODE_FAIL OUT_OF_MEMORY PREEMPTED TIMEOUT"

# tests/cli/lib.sh has its own fail (it shows versor's stderr too): keep it when sourced first.
if ! declare -F fail >/dev/null; then
    fail() {
        echo "FAIL: $*" >&2
        exit 1
    }
fi

# Stops the cluster and removes its folder; on failure first shows the end of its logs. Set
# VERSOR_SLURM_KEEP=1 to keep the folder (the path is printed).
slurm_cleanup() {
    local status=$?
    trap - EXIT INT TERM
    if [[ -n "$SLURM_WATCHDOG_PID" ]]; then
        kill "$SLURM_WATCHDOG_PID" 2>/dev/null || true
        wait "$SLURM_WATCHDOG_PID" 2>/dev/null || true
    fi
    if [[ -n "$CLUSTER_DIR" && -d "$CLUSTER_DIR" ]]; then
        if ((status != 0)); then
            local log
            for log in "$CLUSTER_DIR"/log/slurmctld.log "$CLUSTER_DIR"/log/slurmd.log; do
                [[ -s "$log" ]] && { echo "--- last lines of $log:"; tail -n 10 "$log"; } >&2
            done
        fi
        "$LOCAL_CLUSTER" stop "$CLUSTER_DIR" || status=1
        if [[ "${VERSOR_SLURM_KEEP:-0}" == 1 ]]; then
            echo "kept the cluster folder $CLUSTER_DIR" >&2
        else
            rm -rf "$CLUSTER_DIR"
        fi
    fi
    # The EXIT trap the test had before (tests/cli/lib.sh removes its folder in one).
    [[ -z "$SLURM_PREVIOUS_EXIT_TRAP" ]] || eval "$SLURM_PREVIOUS_EXIT_TRAP" || status=1
    exit "$status"
}

# Sends TERM to this test after SECONDS, so that the trap still stops the cluster before
# ctest's TIMEOUT would kill the test outright (SIGKILL runs no trap).
slurm_start_watchdog() {
    local seconds=$1 test_pid=$$
    (
        sleeper=""
        trap '[[ -n "$sleeper" ]] && kill "$sleeper" 2>/dev/null; exit 0' TERM
        sleep "$seconds" &
        sleeper=$!
        wait "$sleeper"
        echo "FAIL: the test ran past its deadline of ${seconds}s; stopping it" >&2
        kill -TERM "$test_pid"
    ) &
    SLURM_WATCHDOG_PID=$!
}

# Exits 77 (ctest's skip) with what to install when Slurm or munge is missing; fails instead
# when VERSOR_SLURM_REQUIRED=1 (for CI, where a skip would hide a broken setup).
slurm_require_programs() {
    "$LOCAL_CLUSTER" check && return 0
    [[ "${VERSOR_SLURM_REQUIRED:-0}" != 1 ]] || fail "Slurm or munge is not installed (see above) and VERSOR_SLURM_REQUIRED=1"
    echo "SKIPPED: Slurm or munge is not installed (see above)" >&2
    exit 77
}

# Starts the cluster into a fresh temporary folder (CLUSTER_DIR) and exports SLURM_CONF, after
# slurm_require_programs. DEADLINE (seconds, default 100) bounds the whole test. An EXIT trap
# set before (such as tests/cli/lib.sh's) still runs, after the cluster is stopped; INT and TERM
# traps are replaced.
slurm_start_cluster() {
    local deadline=${1:-100}
    slurm_require_programs
    CLUSTER_DIR=$(mktemp -d "${TMPDIR:-/tmp}/versor-slurm.XXXXXX")
    # trap -p prints the command quoted for the shell: `trap -- 'command' EXIT`.
    local previous
    previous=$(trap -p EXIT)
    previous=${previous#trap -- }
    eval "SLURM_PREVIOUS_EXIT_TRAP=${previous% EXIT}"
    trap slurm_cleanup EXIT
    trap 'exit 130' INT
    trap 'exit 143' TERM
    slurm_start_watchdog "$deadline"
    "$LOCAL_CLUSTER" start "$CLUSTER_DIR" >/dev/null || fail "the local Slurm cluster did not start"
    # shellcheck source=/dev/null
    source "$CLUSTER_DIR/env.sh"
    export SLURM_CONF
}

# "pid starttime" of each process of the cluster in DIR still alive: daemons, slurmstepd, job
# processes. The start time (field 22 of /proc/PID/stat) tells them from later processes that
# reuse a pid.
slurm_cluster_processes() {
    "$LOCAL_CLUSTER" processes "$1"
}

# The slurmctld and slurmd ports of the cluster in DIR, on one line.
slurm_cluster_ports() {
    sed -nE 's/^Slurm(ctld|d)Port=([0-9]+)$/\2/p' "$1/slurm.conf" | tr '\n' ' '
}

# Fails unless every process of RECORDS ("pid starttime" lines, as slurm_cluster_processes
# printed them while the cluster ran) is gone, a zombie, or replaced by a later process, and no
# port of PORTS listens.
expect_cluster_gone() {
    local records=$1 ports=$2 pid start line port
    local -a fields
    while read -r pid start; do
        [[ -n "$pid" ]] || continue
        { read -r line <"/proc/$pid/stat"; } 2>/dev/null || continue
        read -r -a fields <<<"${line##*) }"
        [[ "${fields[0]}" == Z || "${fields[19]}" != "$start" ]] ||
            fail "process $pid of the cluster is still alive: $(tr '\0' ' ' <"/proc/$pid/cmdline")"
    done <<<"$records"
    for port in $ports; do
        [[ -z "$(ss -Hltn "sport = :$port")" ]] || fail "port $port still listens: $(ss -Hltnp "sport = :$port")"
    done
}

# sbatch --parsable ARGS...: prints the job id.
slurm_submit() {
    local out
    out=$(sbatch --parsable "$@") || fail "sbatch $* failed"
    echo "${out%%;*}"
}

# One line per record of JOBID (a job, an array job, or JOBID_TASK): "TASK STATE" for array
# tasks (TASK may be a range like 2-3%2 while tasks are still pending), "JOBID STATE" for a plain
# job; sorted by task.
array_task_states() {
    local records record id state
    records=$(scontrol -o show job "$1") || return 1
    while read -r record; do
        [[ "$record" =~ JobState=([A-Z_]+) ]] || continue
        state=${BASH_REMATCH[1]}
        if [[ "$record" =~ ArrayTaskId=([^ ]+) ]]; then
            id=${BASH_REMATCH[1]}
        elif [[ "$record" =~ ^JobId=([0-9]+) ]]; then
            id=${BASH_REMATCH[1]}
        fi
        echo "$id $state"
    done <<<"$records" | sort -n
}

# The state of one job or array task (JOBID or JOBID_TASK).
job_state() {
    local record
    record=$(scontrol -o show job "$1") || return 1
    [[ "$record" =~ JobState=([A-Z_]+) ]] || return 1
    echo "${BASH_REMATCH[1]}"
}

is_final_state() {
    [[ " $SLURM_FINAL_STATES " == *" $1 "* ]]
}

# Waits until JOBID (every task of an array) has left the queue, polling squeue -h every 0.2 s,
# then checks with scontrol that every record is in a final state. Returns 1 with the queue or
# the states on stderr after TIMEOUT seconds.
wait_for_job() {
    local job=$1 timeout=$2 queue deadline
    deadline=$((SECONDS + timeout))
    while :; do
        queue=$(squeue -h -j "$job" 2>&1) || { echo "squeue -j $job failed: $queue" >&2; return 1; }
        [[ -z "$queue" ]] && break
        if ((SECONDS >= deadline)); then
            echo "job $job still in the queue after ${timeout}s:" >&2
            echo "$queue" >&2
            return 1
        fi
        sleep 0.2
    done
    local task state
    while read -r task state; do
        is_final_state "$state" || { echo "job $job: task $task left the queue in state $state" >&2; return 1; }
    done < <(array_task_states "$job")
}

# Waits until JOBID (or JOBID_TASK) is in STATE, up to TIMEOUT seconds.
wait_for_state() {
    local job=$1 want=$2 timeout=$3 state deadline
    deadline=$((SECONDS + timeout))
    while state=$(job_state "$job") && [[ "$state" != "$want" ]]; do
        if ((SECONDS >= deadline)); then
            echo "job $job is $state, not $want, after ${timeout}s" >&2
            return 1
        fi
        sleep 0.2
    done
    [[ "$state" == "$want" ]]
}

# The largest number of intervals that overlap; each argument is "start end" in seconds
# (fractions allowed). Tasks that write their start and end times let a test check a throttle
# such as --array=0-3%2.
max_overlap() {
    local interval start end
    for interval in "$@"; do
        read -r start end <<<"$interval"
        # An end sorts before a start at the same instant: touching intervals do not overlap.
        echo "$start 1"
        echo "$end -1"
    done | sort -k1,1g -k2,2n | awk '{ n += $2; if (n > max) max = n } END { print max + 0 }'
}
