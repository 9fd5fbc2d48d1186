#!/usr/bin/env bash
# A private single-node Slurm cluster on loopback, for integration tests of `versor farm`
# (submit, status, recover, report). Everything it makes lives under one folder DIR (config,
# munge key and socket, state, spool, logs, the pids it started), so it never touches a
# system-wide munge or Slurm and two clusters never share anything but the machine:
#
#   local_cluster.sh check          exit 0 when every program it needs is installed, else 77
#   local_cluster.sh start DIR      start munged, slurmctld and slurmd; wait for the node to be idle
#   local_cluster.sh stop DIR       cancel every job, stop what start started; idempotent
#   local_cluster.sh processes DIR  print "pid starttime" of each process of the cluster alive
#
# Clients use the cluster after `source DIR/env.sh` (it sets SLURM_CONF). Daemons run as the
# calling user (root in CI). Ports: 6817/6818 when free, otherwise the first free pair of
# 6827/6828, 6837/6838, ...; the daemons must listen on loopback alone or start refuses.
#
# The address: with CommunicationParameters=NoInAddrAny, Slurm 22.05 binds both daemons to the
# address the machine's name (gethostname) resolves to, whatever NodeAddr and SlurmctldHost say.
# Where that is a loopback address (127.0.0.1 here, 127.0.1.1 on a stock Debian install) the
# cluster uses it. Elsewhere (a container, whose name maps to its network address) start needs
# VERSOR_SLURM_LOOPBACK_SHIM, the path of the loopback_hostname shim built beside the tests: the
# daemons preload it, see "localhost" as the machine's name and bind to 127.0.0.1. The tests
# always pass it, so that every machine runs the same cluster.
# Every daemon carries VERSOR_LOCAL_CLUSTER=DIR in its environment, so the slurmstepd processes
# slurmd leaves behind (they outlive it and ignore SIGTERM) can be found by that mark and by
# their session, never by process name.
set -euo pipefail
# The daemons live in /usr/sbin, which a user's PATH may lack.
export PATH=$PATH:/usr/sbin:/sbin

readonly kPrograms=(munged mungekey munge unmunge slurmctld slurmd slurmstepd sbatch squeue scontrol scancel ss)
readonly kPackages="slurmctld slurmd slurm-client munge iproute2"
readonly kStartTimeout=${VERSOR_SLURM_START_TIMEOUT:-30}
readonly kStopTimeout=${VERSOR_SLURM_STOP_TIMEOUT:-15}

die() {
    echo "local_cluster.sh: $*" >&2
    exit 1
}

usage() {
    echo "usage: local_cluster.sh check | start DIR | stop DIR | processes DIR" >&2
    exit 2
}

# Exit status 77 (the ctest skip code) with the list of what to install.
checkPrograms() {
    local missing=() program
    for program in "${kPrograms[@]}"; do
        command -v "$program" >/dev/null || missing+=("$program")
    done
    if ((${#missing[@]})); then
        echo "local_cluster.sh: not installed: ${missing[*]}; install the Debian packages: apt-get install $kPackages" >&2
        exit 77
    fi
}

# --- processes -------------------------------------------------------------------------------

# Reads /proc/PID/stat into STAT_STATE, STAT_SESSION and STAT_START (field 22, the start time
# in clock ticks since boot, which tells a recorded pid from a later process that reused it);
# fails when PID is gone. Fields are counted after the last ')', since the command name in
# field 2 may hold spaces and parentheses. No subshell: forks are slow in some sandboxes and
# this runs for every process on the machine.
readStat() {
    local line
    local -a fields
    { read -r line <"/proc/$1/stat"; } 2>/dev/null || return 1
    read -r -a fields <<<"${line##*) }"
    STAT_STATE=${fields[0]}
    STAT_SESSION=${fields[3]}
    STAT_START=${fields[19]}
}

# A process is alive while /proc has it with the recorded start time and it is not a zombie
# (Z) or dead (X): a killed daemon whose parent is init may stay a zombie for seconds.
isAlive() {
    readStat "$1" || return 1
    [[ "$STAT_START" == "$2" && "$STAT_STATE" != Z && "$STAT_STATE" != X ]]
}

# Records "name pid starttime" in DIR/run/pids.
recordPid() {
    local dir=$1 name=$2 pid=$3
    readStat "$pid" || die "$name (pid $pid) exited at once; see $dir/log/$name.out"
    echo "$name $pid $STAT_START" >>"$dir/run/pids"
}

# Prints "pid starttime" of every live process of the cluster, once each: the daemons it
# recorded, every process marked VERSOR_LOCAL_CLUSTER=DIR (the slurmstepd processes), and every
# process in the session of a marked process (the job scripts and what they run).
clusterProcesses() {
    local dir=$1 name pid start environ stat
    local -A sessions=() seen=()
    if [[ -f "$dir/run/pids" ]]; then
        while read -r name pid start; do
            isAlive "$pid" "$start" && seen[$pid]=1 && echo "$pid $start"
        done <"$dir/run/pids"
    fi
    # -z: environ entries end in NUL; unreadable ones (others' processes) are skipped.
    # shellcheck disable=SC2013 # /proc/N/environ paths hold no spaces
    for environ in $(grep -lzxF "VERSOR_LOCAL_CLUSTER=$dir" /proc/[0-9]*/environ 2>/dev/null); do
        pid=${environ#/proc/}
        readStat "${pid%/environ}" && sessions[$STAT_SESSION]=1
    done
    ((${#sessions[@]})) || return 0
    for stat in /proc/[0-9]*/stat; do
        pid=${stat#/proc/}
        pid=${pid%/stat}
        if [[ -n "${seen[$pid]:-}" ]] || ! readStat "$pid"; then continue; fi
        [[ -n "${sessions[$STAT_SESSION]:-}" && "$STAT_STATE" != Z && "$STAT_STATE" != X ]] || continue
        echo "$pid $STAT_START"
    done
}

# Sends SIGNAL to each "pid starttime" on stdin still alive, then waits up to SECONDS for them
# all to be gone; prints the ones left.
signalAndWait() {
    local signal=$1 seconds=$2 pid start entry
    local -a targets=() left=()
    while read -r pid start; do
        [[ -n "$pid" ]] && targets+=("$pid $start")
    done
    for entry in "${targets[@]}"; do
        read -r pid start <<<"$entry"
        if isAlive "$pid" "$start"; then kill "-$signal" "$pid" 2>/dev/null || true; fi
    done
    local deadline=$((SECONDS + seconds))
    while :; do
        left=()
        for entry in "${targets[@]}"; do
            read -r pid start <<<"$entry"
            isAlive "$pid" "$start" && left+=("$entry")
        done
        ((${#left[@]} == 0 || SECONDS >= deadline)) && break
        sleep 0.1
    done
    ((${#left[@]} == 0)) || printf '%s\n' "${left[@]}"
}

# TERM, wait, then KILL, wait: prints what is still alive after that.
terminate() {
    local seconds=$1 left
    left=$(signalAndWait TERM "$seconds")
    [[ -z "$left" ]] || signalAndWait KILL 5 <<<"$left"
}

# "pid starttime" of the daemon NAME as start recorded it; nothing if it never started.
recordedPid() {
    local dir=$1 want=$2 name pid start
    [[ -f "$dir/run/pids" ]] || return 0
    while read -r name pid start; do
        [[ "$name" == "$want" ]] && echo "$pid $start"
    done <"$dir/run/pids"
    return 0
}

# --- ports -----------------------------------------------------------------------------------

# Something listens on TCP port PORT, on any address.
portInUse() {
    [[ -n "$(ss -Hltn "sport = :$1")" ]]
}

# The first pair (ctld, d) of 6817/6818, 6827/6828, ... with neither port listening.
choosePorts() {
    local ctld
    for ((ctld = 6817; ctld < 7017; ctld += 10)); do
        portInUse "$ctld" || portInUse $((ctld + 1)) || {
            echo "$ctld $((ctld + 1))"
            return 0
        }
    done
    die "no free pair of ports between 6817 and 7017 for slurmctld and slurmd"
}

# Fails unless PORT listens, only on ADDRESS, and only by the process PID; and unless every TCP
# or UDP socket PID listens on is on ADDRESS too.
checkLoopbackOnly() {
    local port=$1 pid=$2 name=$3 line address
    line=$(ss -Hltnp "sport = :$port")
    [[ -n "$line" ]] || die "$name (pid $pid) does not listen on port $port"
    while read -r line; do
        read -r _ _ _ address _ <<<"$line"
        [[ "$address" == "$ADDRESS:$port" ]] ||
            die "port $port listens on $address, not on $ADDRESS alone: refusing to run a cluster reachable from outside ($line)"
        [[ "$line" == *"pid=$pid,"* ]] || die "port $port is held by another process than $name (pid $pid): $line"
    done < <(ss -Hltnp "sport = :$port")
    while read -r line; do
        read -r _ _ _ _ address _ <<<"$line"
        [[ "$address" == "$ADDRESS":* ]] || die "$name (pid $pid) listens on $address, not on $ADDRESS: $line"
    done < <(ss -Hltunp | grep -F "pid=$pid," || true)
}

# --- start -----------------------------------------------------------------------------------

# The first IPv4 address NAME resolves to, as getaddrinfo gives it to Slurm.
addressOf() {
    getent ahostsv4 "$1" | awk 'NR == 1 { print $1 }'
}

# Sets NODE (the node name slurmd will see), ADDRESS (where both daemons will listen) and
# PRELOAD (the shim they load, or nothing); see the top of this file.
chooseAddress() {
    local shim=${VERSOR_SLURM_LOOPBACK_SHIM:-}
    if [[ -n "$shim" ]]; then
        [[ -f "$shim" ]] || die "VERSOR_SLURM_LOOPBACK_SHIM=$shim: no such file (build the tests first)"
        NODE=localhost PRELOAD=$(realpath "$shim")
        ADDRESS=$(addressOf localhost)
        [[ "$ADDRESS" == 127.* ]] || die "localhost resolves to \"$ADDRESS\", not to a loopback address: see /etc/hosts"
        return 0
    fi
    NODE=${HOSTNAME%%.*} PRELOAD=""
    ADDRESS=$(addressOf "$HOSTNAME")
    [[ "$ADDRESS" == 127.* ]] ||
        die "this machine's name $HOSTNAME resolves to \"$ADDRESS\", not to a loopback address, and Slurm binds there: refusing to run a cluster reachable from the network. Set VERSOR_SLURM_LOOPBACK_SHIM to the loopback_hostname shim built with the tests (build/tests/slurm/), or map $HOSTNAME to 127.0.1.1 in /etc/hosts"
}

# The node's real CPUs and memory as slurmd sees them (slurmd -C), so that it registers with
# exactly what the configuration says and is not drained for a mismatch; nproc and
# /proc/meminfo when slurmd -C fails.
nodeHardware() {
    local line
    line=$(slurmd -C 2>/dev/null | head -1 || true)
    if [[ "$line" == NodeName=* ]]; then
        line=${line#NodeName=* }
        echo "${line% UpTime=*}"
    else
        echo "CPUs=$(nproc) RealMemory=$(($(sed -n 's/^MemTotal: *\([0-9]*\) kB/\1/p' /proc/meminfo) / 1024))"
    fi
}

# DIR/slurm.conf for node NODE with the given ports, on ADDRESS; an empty plugstack.conf, so
# that no system-wide SPANK plugin is loaded.
writeSlurmConf() {
    local dir=$1 node=$2 ctldPort=$3 dPort=$4 user
    user=$(id -un)
    cat >"$dir/slurm.conf" <<EOF
# Generated by tests/slurm/local_cluster.sh: a private one-node cluster on loopback.
ClusterName=versor-local
SlurmctldHost=localhost($ADDRESS)
SlurmctldPort=$ctldPort
SlurmdPort=$dPort
CommunicationParameters=NoCtldInAddrAny,NoInAddrAny
SlurmUser=$user
SlurmdUser=$user
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge/munge.sock
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/run/slurmctld.pid
SlurmdPidFile=$dir/run/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
PlugStackConfig=$dir/plugstack.conf
# No systemd or cgroups here: track processes by parentage, no task binding, no accounting.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
# Array tasks start within about a second instead of waiting for the next scheduling pass.
SchedulerParameters=batch_sched_delay=0
# A cancelled job gets SIGTERM, then SIGKILL 5 s later (default 30 s).
KillWait=5
# Finished jobs stay visible to scontrol for an hour (default 300 s).
MinJobAge=3600
ReturnToService=2
NodeName=$node NodeAddr=$ADDRESS NodeHostname=$node $(nodeHardware) State=UNKNOWN
PartitionName=versor Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF
    : >"$dir/plugstack.conf"
}

# Prints the last lines of each daemon's log, for an error message: its log file, or what it
# wrote to stdout and stderr when it has none (munged in the foreground, or a daemon that
# died before opening its log; slurmctld -D and slurmd -D copy their log there too).
logExcerpts() {
    local dir=$1 name log
    for name in munged slurmctld slurmd; do
        log=$dir/log/$name.log
        [[ -s "$log" ]] || log=$dir/log/$name.out
        [[ -s "$log" ]] || continue
        echo "--- last lines of $log:"
        tail -n 15 "$log"
    done
}

# Says why start failed, with the logs, stops what it started and exits 1.
startFailed() {
    local dir=$1
    shift
    {
        echo "local_cluster.sh: start $dir failed: $*"
        logExcerpts "$dir"
    } >&2
    stopCluster "$dir" >&2 || true
    exit 1
}

# Starts NAME (a program and its arguments) detached in its own session, output to
# DIR/log/NAME.out, marked as this cluster's, the Slurm daemons with PRELOAD, and records its
# pid.
launch() {
    local dir=$1 name=$2
    shift 2
    local preload=$PRELOAD
    [[ "$name" == munged ]] && preload=""
    VERSOR_LOCAL_CLUSTER=$dir SLURM_CONF=$dir/slurm.conf LD_PRELOAD=$preload \
        setsid "$@" </dev/null >>"$dir/log/$name.out" 2>&1 &
    recordPid "$dir" "$name" "$!"
}

# Waits until COMMAND succeeds, up to SECONDS; polls every 0.1 s.
waitUntil() {
    local seconds=$1
    shift
    local deadline=$((SECONDS + seconds))
    until "$@" >/dev/null 2>&1; do
        ((SECONDS < deadline)) || return 1
        sleep 0.1
    done
}

# munged answers on the cluster's socket: a credential made there decodes there.
mungeWorks() {
    munge -n -S "$1/munge/munge.sock" | unmunge -S "$1/munge/munge.sock"
}

# scontrol (through SLURM_CONF) reports NODE idle: registered and ready for jobs.
nodeIdle() {
    [[ "$(scontrol -o show node "$2" 2>/dev/null)" == *" State=IDLE "* ]]
}

# `start DIR`; prints the clients' environment (DIR/env.sh) when the node is idle.
startCluster() {
    local dir=$1 node ports ctldPort dPort pid start
    [[ -d "$dir" ]] || mkdir -p "$dir"
    dir=$(cd "$dir" && pwd -P)
    [[ -z "$(clusterProcesses "$dir")" ]] || die "a cluster already runs in $dir: stop it first"
    checkPrograms
    # A Unix socket path holds at most 107 bytes (sun_path): munged's socket and slurmd's
    # spool/NODE_JOBID.STEPID ones, with ten-digit ids, must fit under DIR.
    ((${#dir} <= 60)) || die "DIR $dir is longer than 60 bytes: the Unix sockets under it would not fit in 107 bytes; use a shorter DIR (or TMPDIR)"
    mkdir -p "$dir"/{munge,state,spool,log,run}
    rm -f "$dir/run/pids" "$dir/run/stopped"
    # munged refuses a socket whose folders are not searchable by everyone.
    chmod 0755 "$dir" "$dir/munge"
    if [[ ! -s "$dir/munge/munge.key" ]]; then
        mungekey --create --keyfile="$dir/munge/munge.key" >/dev/null 2>&1 ||
            startFailed "$dir" "mungekey could not create $dir/munge/munge.key"
    fi
    chmod 0600 "$dir/munge/munge.key"

    chooseAddress
    node=$NODE
    ports=$(choosePorts)
    read -r ctldPort dPort <<<"$ports"
    writeSlurmConf "$dir" "$node" "$ctldPort" "$dPort"
    printf "export SLURM_CONF='%s'\n" "$dir/slurm.conf" >"$dir/env.sh"

    launch "$dir" munged munged --foreground --socket="$dir/munge/munge.sock" \
        --key-file="$dir/munge/munge.key" --pid-file="$dir/run/munged.pid" \
        --seed-file="$dir/munge/munged.seed" --log-file="$dir/log/munged.log"
    waitUntil "$kStartTimeout" mungeWorks "$dir" || startFailed "$dir" "munged did not answer on $dir/munge/munge.sock"
    launch "$dir" slurmctld slurmctld -D -f "$dir/slurm.conf"
    launch "$dir" slurmd slurmd -D -f "$dir/slurm.conf"
    export SLURM_CONF=$dir/slurm.conf
    waitUntil "$kStartTimeout" nodeIdle "$dir" "$node" ||
        startFailed "$dir" "node $node not idle after ${kStartTimeout}s: $(scontrol -o show node "$node" 2>&1 | grep -o 'State=[^ ]*\|Reason=.*' | tr '\n' ' ')"

    (
        read -r pid start < <(recordedPid "$dir" slurmctld)
        checkLoopbackOnly "$ctldPort" "$pid" slurmctld
        read -r pid start < <(recordedPid "$dir" slurmd)
        checkLoopbackOnly "$dPort" "$pid" slurmd
    ) || startFailed "$dir" "the daemons are not on loopback alone"
    cat "$dir/env.sh"
}

# --- stop ------------------------------------------------------------------------------------

# Cancels every job (a slurmstepd outlives slurmd and ignores SIGTERM, so jobs must end
# through Slurm first), stops slurmd, slurmctld, then munged (the others need it to the end),
# then kills whatever marked process is left.
stopCluster() {
    local dir=$1 jobs left=""
    dir=$(cd "$dir" 2>/dev/null && pwd -P) || return 0
    if [[ -f "$dir/slurm.conf" && -n "$(recordedPid "$dir" slurmctld | aliveOnly)" ]]; then
        export SLURM_CONF=$dir/slurm.conf
        jobs=$(squeue -h -o %F 2>/dev/null | sort -u || true)
        if [[ -n "$jobs" ]]; then
            # shellcheck disable=SC2086
            scancel $jobs 2>/dev/null || true
            waitUntil "$kStopTimeout" noJobs || echo "local_cluster.sh: jobs still in the queue after ${kStopTimeout}s: $jobs" >&2
        fi
    fi
    left+=" $(recordedPid "$dir" slurmd | terminate "$kStopTimeout")"
    left+=" $(recordedPid "$dir" slurmctld | terminate "$kStopTimeout")"
    # slurmstepd and the jobs' processes, if a job did not end through Slurm.
    left+=" $(clusterProcesses "$dir" | grep -vxF -f <(recordedPid "$dir" munged) | terminate 5 || true)"
    left+=" $(recordedPid "$dir" munged | terminate "$kStopTimeout")"
    left+=" $(clusterProcesses "$dir")"
    left=$(tr -s ' \n' ' ' <<<"$left")
    if [[ -n "${left// /}" ]]; then
        echo "local_cluster.sh: stop $dir: still alive after SIGKILL (pid start time):$left" >&2
        return 1
    fi
    [[ -d "$dir/run" ]] && touch "$dir/run/stopped"
    return 0
}

# The "pid starttime" lines of stdin whose process is alive.
aliveOnly() {
    local pid start
    while read -r pid start; do
        isAlive "$pid" "$start" && echo "$pid $start"
    done
    return 0
}

# The queue answers, and is empty.
noJobs() {
    [[ -z "$(squeue -h 2>/dev/null)" ]] && squeue -h >/dev/null 2>&1
}

main() {
    (($# >= 1)) || usage
    case "$1" in
    check) (($# == 1)) || usage && checkPrograms ;;
    start) (($# == 2)) || usage && startCluster "$2" ;;
    stop) (($# == 2)) || usage && stopCluster "$2" ;;
    processes) (($# == 2)) || usage && clusterProcesses "$(cd "$2" && pwd -P)" ;;
    *) usage ;;
    esac
}

main "$@"
