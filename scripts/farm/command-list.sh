#!/bin/bash
# Prints one `versor batch` command per shard, for any queue that runs a list of commands (GNU
# parallel, HTCondor, AWS Batch, a cron loop over machines, ...):
#
#     scripts/farm/command-list.sh jobs.txt 8 > commands.txt
#     parallel -j 2 < commands.txt                  # or hand commands.txt to the queue
#
# Each line renders shard i of N (numbered from 0) with --resume, so a line may be run again,
# or on another machine sharing the output folders, without rendering a frame twice.
set -euo pipefail
jobs=${1:?usage: $0 JOB_FILE SHARD_COUNT [VERSOR]}
count=${2:?usage: $0 JOB_FILE SHARD_COUNT [VERSOR]}
versor=${3:-versor}
for ((i = 0; i < count; ++i)); do
    printf '%q batch --job-file %q --shard %d/%d --resume\n' "$versor" "$jobs" "$i" "$count"
done
