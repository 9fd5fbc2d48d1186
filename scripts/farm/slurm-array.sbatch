#!/bin/bash
# Render a Versor batch on a Slurm cluster as a job array: task i of N renders shard i/N, a
# contiguous, balanced share of all frames of all scenes in jobs.txt. Paste, adjust the
# #SBATCH lines and the paths below, then submit from the folder that holds jobs.txt:
#
#     sbatch scripts/farm/slurm-array.sbatch
#
# Every task writes its frames into the scenes' output folders (which must be on a file system
# all nodes share, e.g. NFS) and its own report, reports/batch-<job id>-<task id>.json (a retry
# never overwrites an earlier attempt's). Resubmitting the script, whole or for some task IDs
# (sbatch --array=1,3 ...), is safe: --resume skips every frame that is already complete, and
# each frame is claimed before it renders, so two tasks (or a task and a workstation) never
# render the same frame; a claim left by a task that died is taken over once it is older than
# --claim-timeout.
#
# Exit status per task: 0 all its frames done, 1 a scene or frame failed (see its report), 130
# interrupted (scancel, or the time limit: Slurm sends SIGTERM first, which Versor treats as
# Ctrl-C, so no partial frame or claim is left).

#SBATCH --job-name=versor-batch
#SBATCH --array=0-7                 # 8 shards (SHARDS below), numbered from 0: task IDs 0..7
#SBATCH --cpus-per-task=16          # Versor uses every CPU it is given (--threads 0)
#SBATCH --mem=8G
#SBATCH --time=04:00:00
#SBATCH --output=logs/versor-%A_%a.log   # the folder logs/ must exist before submitting

set -euo pipefail

VERSOR=${VERSOR:-$HOME/versor/build/bin/versor}   # a Release build, the same on every node
JOBS=${JOBS:-jobs.txt}                            # one scene per line, see `versor batch --help`

# The shard count, fixed at the first submission's array size. For that submission it equals
# ${SLURM_ARRAY_TASK_COUNT}, and the task runs
#     versor batch --shard ${SLURM_ARRAY_TASK_ID}/${SLURM_ARRAY_TASK_COUNT} ...
# but when only some tasks are submitted again (sbatch --array=1,3 slurm-array.sbatch), Slurm's
# task count is that of the new submission (2), and the shards would shift. So the count is
# written here, and the task ID (0 to SHARDS-1, as --array=0-7 numbers them) picks the shard.
SHARDS=8

mkdir -p reports
exec "$VERSOR" batch --job-file "$JOBS" \
    --shard "${SLURM_ARRAY_TASK_ID}/${SHARDS}" \
    --resume \
    --threads "${SLURM_CPUS_PER_TASK:-0}" \
    --claim-timeout 300 \
    --report "reports/batch-${SLURM_ARRAY_JOB_ID}-${SLURM_ARRAY_TASK_ID}.json"
