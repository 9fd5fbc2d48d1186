# `versor farm` without a cluster: --dry-run prints the array script and writes nothing; a fake
# sbatch on PATH (it records its arguments and prints a job id) proves that submit passes the
# whole --array and recover only the shards that are not complete. The "tasks" are the job
# script itself run with the variables Slurm would set, so the script is tested too.
source "$(dirname "$0")/lib.sh"

write_spin a 4
write_spin b 3

install_fake_slurm

# Runs array task TASK of job JOB as Slurm would: the script with its variables.
run_task() {
    SLURM_ARRAY_JOB_ID=$1 SLURM_ARRAY_TASK_ID=$2 bash farm/spin/job.sbatch >"task.$1_$2.log" 2>&1 ||
        fail "task $1_$2 failed: $(cat "task.$1_$2.log")"
}

# --- dry run ---------------------------------------------------------------------------------
run_versor farm submit a.json b.json --shards 4 --max-running 2 --time 10 --farm-dir farm/spin --name spin \
    --threads 1 --dry-run
expect_status 0
grep -qF -- '--shard "${SLURM_ARRAY_TASK_ID}/4" --resume' .stdout || fail "the script does not bake in the shard count"
grep -qF '#SBATCH --job-name=versor-spin' .stdout || fail "no job name in the script"
grep -qF '#SBATCH --time=10' .stdout || fail "no time limit in the script"
grep -qF "# sbatch --parsable --array=0-3%2 $WORK/farm/spin/job.sbatch" .stdout || fail "no sbatch command line"
grep -qF "$WORK/a.json" .stdout || fail "scene paths are not absolute in the script"
[[ ! -e farm ]] || fail "a dry run wrote the farm folder"
[[ ! -e sbatch.log ]] || fail "a dry run ran sbatch"

# --- submit ----------------------------------------------------------------------------------
run_versor farm submit a.json b.json --shards 4 --max-running 2 --farm-dir farm/spin --name spin --threads 1
expect_status 0
grep -qF "submitted Slurm job 101" .stdout || fail "submit did not report job 101: $(cat .stdout)"
[[ "$(cat sbatch.log)" == "--parsable --array=0-3%2 $WORK/farm/spin/job.sbatch" ]] ||
    fail "sbatch got: $(cat sbatch.log)"
grep -q '"job_id": "101"' farm/spin/job.json || fail "job.json does not record job 101"
[[ -x farm/spin/job.sbatch ]] || fail "the script is not executable"
[[ -d farm/spin/reports && -d farm/spin/logs ]] || fail "no reports/ or logs/"
# Planned once at submission: every task reads the plan instead of loading every scene.
grep -q '"format":"versor-batch-plan"' farm/spin/plan.json || fail "no plan.json in the farm folder"
grep -qF -- "--plan $WORK/farm/spin/plan.json --shard" farm/spin/job.sbatch || fail "the tasks do not read the plan"

# Tasks 0 and 2 run; 1 and 3 never start.
run_task 101 0
run_task 101 2
[[ -f farm/spin/reports/101_0.json && -f farm/spin/reports/101_2.json ]] || fail "no per-attempt reports"

run_versor farm status farm/spin
expect_status 3
grep -qE '^shard 0 \(.*a.json frame 1\): complete; attempts 101_0 \(last finished\)$' .stdout || fail "shard 0 not complete: $(cat .stdout)"
grep -qE '^shard 1 \(.*a.json frames 2-3\): never ran; missing all$' .stdout || fail "shard 1: $(cat .stdout)"
grep -qF 'to recover: shards 1,3' .stdout || fail "no recovery list: $(cat .stdout)"

# A queued task is not resubmitted.
echo "105_3" >squeue.txt
run_versor farm status farm/spin
grep -qE '^shard 3 .*: never ran' .stdout || fail "a task of another job id counted as this job's"
sed -i 's/"job_id": "101"/"job_id": "105"/' farm/spin/job.json
run_versor farm status farm/spin
grep -qE '^shard 3 .*: queued' .stdout || fail "shard 3 should read queued: $(cat .stdout)"
run_versor farm recover farm/spin --dry-run
expect_status 0
grep -qF "would run: sbatch --parsable --array=1%2 $WORK/farm/spin/job.sbatch" .stdout || fail "recover --dry-run: $(cat .stdout)"
sed -i 's/"job_id": "105"/"job_id": "101"/' farm/spin/job.json
rm squeue.txt

# --- recover ---------------------------------------------------------------------------------
run_versor farm recover farm/spin
expect_status 0
[[ "$(sed -n 2p sbatch.log)" == "--parsable --array=1,3%2 $WORK/farm/spin/job.sbatch" ]] ||
    fail "recover gave sbatch: $(sed -n 2p sbatch.log)"
grep -q '"kind": "recover"' farm/spin/job.json || fail "job.json does not record the recovery"
run_task 102 1
run_task 102 3

run_versor farm status farm/spin
expect_status 0
run_versor farm recover farm/spin
expect_status 0
grep -qF "nothing to recover: every shard is complete" .stdout || fail "recover of a complete job: $(cat .stdout)"
[[ $(wc -l <sbatch.log) == 2 ]] || fail "recover of a complete job ran sbatch"
expect_dir_holds out a.0001.exr a.0002.exr a.0003.exr a.0004.exr b.0001.exr b.0002.exr b.0003.exr

# --- merged report ---------------------------------------------------------------------------
run_versor farm report farm/spin --json merged.json --html merged.html
expect_status 0
grep -qE '^total +7 +7 +0 +0 +0 .* finished' .stdout || fail "the table's totals: $(cat .stdout)"
grep -q '"format": "versor-batch-report"' merged.json || fail "the merged report is not a batch report"
[[ $(grep -c '"attempt": "10[12]_[0-3]"' merged.json) == 7 ]] || fail "not every frame names its attempt"
grep -q '"rendered_twice": \[\]' merged.json || fail "a frame was rendered twice"
grep -qF '<h2>' merged.html || fail "no HTML page"
[[ -f merged.scene-0.png && -f merged.scene-1.png ]] || fail "no contact sheets: $(ls)"
exit 0
