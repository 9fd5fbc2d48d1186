# Sourced by the side-by-side benchmark scripts: the statistics of their timed runs and the
# machine's load beside them.
median() { printf '%s\n' "$@" | sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
minimum() { printf '%s\n' "$@" | sort -g | head -n 1; }
maximum() { printf '%s\n' "$@" | sort -g | tail -n 1; }
# The 1-minute load average.
load1() { cut -d' ' -f1 /proc/loadavg; }
