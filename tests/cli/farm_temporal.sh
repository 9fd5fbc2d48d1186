# The temporal pass on a farm: `versor farm submit --denoise-temporal` of a small animation in 3
# shards, its tasks run one after another (the fake Slurm of install_fake_slurm), gives frames
# bit-identical to one `versor render --denoise-temporal`: the task that finishes last finds
# every frame on disk and denoises the whole sequence with the neighbours, the others leave it
# to it, and their reports and the merged report say so.
source "$(dirname "$0")/lib.sh"
write_spin spin 5 16 8
install_fake_slurm

run_versor render spin.json --denoise-temporal --threads 1 -o one/spin.####.exr -q
expect_status 0

run_versor farm submit spin.json --denoise-temporal --shards 3 --farm-dir farm/t --name t --threads 1
expect_status 0
grep -qF "submitted Slurm job 101" .stdout || fail "submit did not report job 101: $(cat .stdout)"
# Shards of 1, 2 and 2 frames. The last shard first, then the first: each finds frames missing
# and leaves the pass; the middle one finishes last and runs it (the reports below say so).
for task in 2 0 1; do
    SLURM_ARRAY_JOB_ID=101 SLURM_ARRAY_TASK_ID=$task bash farm/t/job.sbatch >"task.$task.log" 2>&1 ||
        fail "task $task failed: $(cat "task.$task.log")"
done
expect_dir_holds out spin.0001.exr spin.0002.exr spin.0003.exr spin.0004.exr spin.0005.exr
for frame in 1 2 3 4 5; do
    expect_same_exr "one/spin.000$frame.exr" "out/spin.000$frame.exr" versor:denoiseSeconds versor:threads \
        renderTimeSeconds versor:commandLine versor:scene versor:sceneHash versor:renderKey
done

run_versor farm status farm/t
expect_status 0
run_versor farm report farm/t --json merged.json
expect_status 0
grep -qE '^temporal pass: .*spin.json frames 1-5 denoised again with their neighbours by 101_1 in ' .stdout ||
    fail "the report's table does not say which attempt ran the temporal pass: $(cat .stdout)"
python3 - <<'PY' || fail "the reports do not record the temporal pass: $(cat merged.json)"
import json
for task in (0, 2):
    left = json.load(open(f"farm/t/reports/101_{task}.json"))["scenes"][0]["temporal_denoise"]
    assert left == {"status": "left-to-other", "frames": "1-5", "denoised": 0, "seconds": 0}, (task, left)
merged = json.load(open("merged.json"))["scenes"][0]["temporal_denoise"]
assert merged["status"] == "done" and merged["attempt"] == "101_1", merged
assert merged["frames"] == "1-5" and merged["denoised"] == 5 and merged["seconds"] > 0, merged
PY
