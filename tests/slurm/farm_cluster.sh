# `versor farm` on a real (one-node, loopback) Slurm cluster: a batch of two small animated
# scenes split into 4 array tasks (2 at once) renders every frame exactly once, into frames
# equal bit for bit to a single-machine `versor batch` of the same scenes; one task cancelled
# with scancel mid-run and `versor farm recover` complete the set, with no frame rendered twice
# and no temporary or claim left; the merged report accounts for every frame. Prints the wall
# times of the farm job and of the local run.
#   bash farm_cluster.sh VERSOR_EXE
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../cli/lib.sh"
source "$here/lib.sh"

elapsed() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.1f", b - a }'; }

slurm_start_cluster 220
mkdir shot
cd shot
# Scene a's frames (shard 1 cancelled among them) of about half a second each on one thread,
# so that the task is still rendering when the test cancels it after its first frame: at 160
# spp they took 0.06 s, and the task sometimes finished before the cancel reached it.
write_spin a 6 48 "${FARM_TEST_SPP:-1280}"
write_spin b 6 48 "${FARM_TEST_SPP:-160}"
frames=(a.0001 a.0002 a.0003 a.0004 a.0005 a.0006 b.0001 b.0002 b.0003 b.0004 b.0005 b.0006)

# --- the farm job, one task cancelled after its first frame ----------------------------------
t0=$EPOCHREALTIME
run_versor farm submit a.json b.json --shards 4 --max-running 2 --threads 1 --farm-dir farm/spin --name spin
expect_status 0
job=$(sed -nE 's/^submitted Slurm job ([0-9]+):.*/\1/p' "$WORK/.stdout")
[[ -n "$job" ]] || fail "no job id in: $(cat "$WORK/.stdout")"
# Shard 1 holds a.json frames 4-6; cancel it once its first frame is on disk (the report is
# rewritten at most once a second after a frame, so the frame files are what to watch).
report=farm/spin/reports/${job}_1.json
deadline=$((SECONDS + 60))
until [[ -f out/a.0004.exr ]]; do
    ((SECONDS < deadline)) || fail "task ${job}_1 rendered nothing in 60 s: $(array_task_states "$job" | tr '\n' ' ')"
    sleep 0.1
done
scancel "${job}_1"
wait_for_job "$job" 120 || fail "job $job did not finish"
t1=$EPOCHREALTIME
[[ "$(job_state "${job}_1")" == CANCELLED ]] || fail "task 1 is $(job_state "${job}_1"), not CANCELLED"
grep -q '"state": "interrupted"' "$report" || fail "the cancelled task's report does not say interrupted: $(cat "$report")"

run_versor farm status farm/spin
expect_status 3
grep -qE '^shard 1 .*: incomplete; attempts '"${job}"'_1 \(last interrupted\); missing .*a.json frame' "$WORK/.stdout" ||
    fail "status after the cancel: $(cat "$WORK/.stdout")"
grep -qE '^shard [023] .*: complete' "$WORK/.stdout" || fail "status after the cancel: $(cat "$WORK/.stdout")"

# --- recovery --------------------------------------------------------------------------------
t2=$EPOCHREALTIME
run_versor farm recover farm/spin
expect_status 0
again=$(sed -nE 's/^resubmitted shards 1%2 as Slurm job ([0-9]+)$/\1/p' "$WORK/.stdout")
[[ -n "$again" ]] || fail "recover did not resubmit shard 1 alone: $(cat "$WORK/.stdout")"
wait_for_job "$again" 120 || fail "the recovery job $again did not finish"
t3=$EPOCHREALTIME
[[ "$(array_task_states "$again")" == "1 COMPLETED" ]] || fail "recovery tasks: $(array_task_states "$again")"

run_versor farm status farm/spin
expect_status 0
run_versor farm recover farm/spin
expect_status 0
grep -qF "nothing to recover" "$WORK/.stdout" || fail "a second recover: $(cat "$WORK/.stdout")"

# Every frame once, no temporaries or claims left, the merged report accounting for all.
expect_dir_holds out "${frames[@]/%/.exr}"
rendered=$(cat farm/spin/reports/*.json | grep -c '"status": "rendered"')
[[ $rendered == 12 ]] || fail "the attempts rendered $rendered frames in all, expected 12 (each once)"
grep -q '"status": "complete-skipped"' "farm/spin/reports/${again}_1.json" ||
    fail "the recovery did not skip the frame the cancelled task had finished"
run_versor farm report farm/spin --json merged.json
expect_status 0
grep -qE '^total +12 +12 +0 +0 +0 .* finished$' "$WORK/.stdout" || fail "merged table: $(cat "$WORK/.stdout")"
grep -q '"rendered_twice": \[\]' merged.json || fail "the merged report flags a frame rendered twice"
[[ $(grep -c '"attempt": "[0-9]*_[0-3]"' merged.json) == 12 ]] || fail "not every frame names the attempt that rendered it"
[[ -s "farm/spin/logs/${job}_0.out" || -s "farm/spin/logs/${job}_0.err" ]] || fail "no task log in farm/spin/logs"

# --- the same batch on one machine, in one process -------------------------------------------
# The same scene files by the same absolute paths (the farm's, which the header records as
# versor:scene), with the outputs moved to local/out by a job file.
printf '%s -o local/out/a.####.exr\n%s -o local/out/b.####.exr\n' "$PWD/a.json" "$PWD/b.json" >local.txt
t4=$EPOCHREALTIME
"$VERSOR" batch --job-file local.txt --threads 1 -q --report local-report.json 2>/dev/null || fail "the local batch failed"
t5=$EPOCHREALTIME
for f in "${frames[@]}"; do
    [[ -z "${FARM_TEST_DEBUG:-}" ]] || cp "out/$f.exr" "$FARM_TEST_DEBUG/farm.$f.exr"
    [[ -z "${FARM_TEST_DEBUG:-}" ]] || cp "local/out/$f.exr" "$FARM_TEST_DEBUG/local.$f.exr"
    expect_same_exr "out/$f.exr" "local/out/$f.exr" renderTimeSeconds versor:commandLine
done
echo "farm job of 4 tasks (2 at once, one cancelled): $(elapsed "$t0" "$t1") s; recovery: $(elapsed "$t2" "$t3") s;" \
    "local batch: $(elapsed "$t4" "$t5") s"
exit 0
