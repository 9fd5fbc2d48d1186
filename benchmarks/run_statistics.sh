# Sourced by the benchmark scripts: timing a run, the statistics of their timed runs and the
# machine's load beside them.
median() { printf '%s\n' "$@" | sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
minimum() { printf '%s\n' "$@" | sort -g | head -n 1; }
maximum() { printf '%s\n' "$@" | sort -g | tail -n 1; }
# timed LOG COMMAND...: runs COMMAND with its output in LOG; prints its "wall cpu" seconds (cpu:
# user + system). A command that fails prints the end of LOG and exits.
timed() {
    local log=$1 times
    shift
    times=$(mktemp)
    if ! /usr/bin/time -f '%e %U %S' -o "$times" "$@" > "$log" 2>&1; then
        echo "$(basename "$0"): failed: $*" >&2
        tail -n 20 "$log" >&2
        rm -f "$times"
        exit 1
    fi
    tail -n 1 "$times" | awk '{ printf "%s %.2f\n", $1, $2 + $3 }'
    rm -f "$times"
}
# The 1-minute load average.
load1() { cut -d' ' -f1 /proc/loadavg; }
