#!/bin/bash
# Render a Versor batch on a Slurm cluster as a job array: task i of N renders shard i/N, a
# contiguous, balanced share of all frames of all scenes in jobs.txt. Paste, adjust the
# #SBATCH lines and the paths below, then submit from the folder that holds jobs.txt:
#
#     sbatch scripts/farm/slurm-array.sbatch
#
# Every task writes its frames into the scenes' output folders (which must be on a file system
# all nodes share, e.g. NFS) and its own report, batch-report.shard-<i>-of-<N>.json, in the
# submission folder. Resubmitting the same script is safe: --resume skips every frame that is
# already complete, and each frame is claimed before it renders, so two tasks (or a task and a
# workstation) never render the same frame; a claim left by a task that died is taken over once
# it is older than --claim-timeout.
#
# Exit status per task: 0 all its frames done, 1 a scene or frame failed (see its report), 130
# interrupted (scancel, or the time limit: Slurm sends SIGTERM first, which Versor treats as
# Ctrl-C, so no partial frame or claim is left).

#SBATCH --job-name=versor-batch
#SBATCH --array=0-7                 # 8 shards, numbered from 0: SLURM_ARRAY_TASK_ID is 0..7
#SBATCH --cpus-per-task=16          # Versor uses every CPU it is given (--threads 0)
#SBATCH --mem=8G
#SBATCH --time=04:00:00
#SBATCH --output=logs/versor-%A_%a.log   # the folder logs/ must exist before submitting

set -euo pipefail

VERSOR=${VERSOR:-$HOME/versor/build/bin/versor}   # a Release build, the same on every node
JOBS=${JOBS:-jobs.txt}                            # one scene per line, see `versor batch --help`

# An array submitted as --array=1-8 would number its tasks 1..8; shards are 0-based, so count
# from the array's first task.
index=$((SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN))

exec "$VERSOR" batch --job-file "$JOBS" \
    --shard "${index}/${SLURM_ARRAY_TASK_COUNT}" \
    --resume \
    --threads "${SLURM_CPUS_PER_TASK:-0}" \
    --claim-timeout 300
