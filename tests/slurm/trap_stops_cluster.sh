# The trap of lib.sh stops the cluster however a test ends. A child test starts the cluster,
# has a job running, records the processes and ports of its cluster, then ends one of three
# ways: it fails (fail, as set -e would), it is sent SIGTERM (ctest or a user stopping it), or
# it runs past its own deadline (the watchdog that beats ctest's TIMEOUT, whose SIGKILL would
# run no trap). Each time, no process of that cluster may be left alive, no port listening, and
# no cluster folder left behind.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/lib.sh"
slurm_require_programs
work=$(mktemp -d "${TMPDIR:-/tmp}/versor-slurm-trap.XXXXXX")
trap 'rm -rf "$work"' EXIT

# child.sh WAY OUT DEADLINE: a test that starts the cluster, leaves a job running, writes what
# it started to OUT.processes, OUT.ports and OUT.dir, then ends in the way WAY.
cat >"$work/child.sh" <<'CHILD'
source "$1/lib.sh"
way=$2 out=$3
slurm_start_cluster "$4"
job=$(slurm_submit --output=/dev/null --wrap "sleep 300")
wait_for_state "$job" RUNNING 30 || fail "the job did not start"
slurm_cluster_processes "$CLUSTER_DIR" >"$out.processes"
slurm_cluster_ports "$CLUSTER_DIR" >"$out.ports"
echo "$CLUSTER_DIR" >"$out.dir"
case "$way" in
fail) fail "injected failure, the job still running" ;;
*) while :; do sleep 0.2; done ;; # until SIGTERM, from the parent or the watchdog
esac
CHILD

# check_way WAY DEADLINE STATUS MESSAGE: runs the child, which must exit with STATUS and say
# MESSAGE (unless empty) on stderr, and checks that it left nothing.
check_way() {
    local way=$1 deadline=$2 want=$3 message=$4 out=$work/$1 child status
    bash "$work/child.sh" "$here" "$way" "$out" "$deadline" 2>"$out.stderr" &
    child=$!
    if [[ "$way" == term ]]; then
        local until=$((SECONDS + 60))
        while [[ ! -s "$out.dir" ]] && kill -0 "$child" 2>/dev/null && ((SECONDS < until)); do sleep 0.2; done
        kill -TERM "$child"
    fi
    set +e
    wait "$child"
    status=$?
    set -e
    [[ -s "$out.dir" ]] || fail "$way: the child did not get as far as a running job: $(cat "$out.stderr")"
    [[ "$status" == "$want" ]] || fail "$way: the child exited with $status, expected $want: $(cat "$out.stderr")"
    [[ -z "$message" ]] || grep -qF -- "$message" "$out.stderr" ||
        fail "$way: expected the child to say \"$message\", it said: $(cat "$out.stderr")"
    (($(wc -l <"$out.processes") >= 4)) || fail "$way: expected the daemons and the job's processes, found: $(cat "$out.processes")"
    expect_cluster_gone "$(cat "$out.processes")" "$(cat "$out.ports")"
    [[ ! -e "$(cat "$out.dir")" ]] || fail "$way: the cluster folder $(cat "$out.dir") was left behind"
    echo "$way: exit $status, the cluster of $(wc -l <"$out.processes") processes stopped"
}

check_way fail 60 1 "injected failure"
check_way term 60 143 ""
# The deadline counts from before the cluster starts; the child needs about 5 s to get its job
# running (more on a busy machine), then waits for the watchdog.
check_way deadline 30 143 "ran past its deadline"
