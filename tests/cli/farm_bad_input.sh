# `versor farm` with bad input: clear messages and the right exit codes (2 for what the user
# asked, 1 for what failed), and nothing written when nothing could be submitted.
source "$(dirname "$0")/lib.sh"

cat >a.json <<'JSON'
{
  "animation": { "first_frame": 1, "last_frame": 2 },
  "camera": { "position": [0, 1, 4], "look_at": [0, 0.5, 0] },
  "film": { "resolution": [8, 8], "spp": 1 },
  "output": { "path": "out/a.####.exr" },
  "materials": { "white": { "type": "diffuse" } },
  "objects": [ { "shape": "box", "material": "white" } ]
}
JSON
mkdir empty-bin

# No sbatch on PATH: exit 1, saying so, and no farm folder.
PATH=$WORK/empty-bin run_versor farm submit a.json --shards 2 --farm-dir farm/x
expect_status 1
expect_stderr_contains "sbatch not found on PATH"
[[ ! -e farm ]] || fail "a failed submit left a farm folder"

# More shards than frames.
run_versor farm submit a.json --shards 3 --dry-run
expect_status 2
expect_stderr_contains "--shards 3: the batch has only 2 frames"

# A scene that does not exist.
run_versor farm submit nope.json --shards 1 --dry-run
expect_status 2
expect_stderr_contains "nope.json"

# A folder that is not a farm folder.
mkdir plain
run_versor farm status plain
expect_status 2
expect_stderr_contains "plain: not a farm folder: it holds no job.json"
run_versor farm recover missing-dir
expect_status 2
expect_stderr_contains "not a farm folder: no such folder"

# A fake sbatch that refuses the job: exit 1 with its message; the folder stays for recover.
mkdir bin
printf '#!/bin/bash\necho "sbatch: error: invalid partition specified: gpu" >&2\nexit 1\n' >bin/sbatch
chmod +x bin/sbatch
PATH=$WORK/bin:$PATH run_versor farm submit a.json --shards 2 --farm-dir farm/x --partition gpu
expect_status 1
expect_stderr_contains "invalid partition specified: gpu"
expect_stderr_contains "versor farm recover"
[[ -f farm/x/job.json ]] || fail "no job.json kept for a recovery"

# A second submit into the same folder.
PATH=$WORK/bin:$PATH run_versor farm submit a.json --shards 2 --farm-dir farm/x
expect_status 2
expect_stderr_contains "already holds a farm job"

# A corrupt report names its file.
printf '{"format": "versor-batch-report", "vers' >farm/x/reports/7_0.json
PATH=$WORK/empty-bin run_versor farm status farm/x
expect_status 1
expect_stderr_contains "farm/x/reports/7_0.json: not valid JSON"

# A corrupt job.json names its file and field.
rm farm/x/reports/7_0.json
sed -i 's/"shards": 2/"shards": "two"/' farm/x/job.json
run_versor farm report farm/x
expect_status 2
expect_stderr_contains "job.json: shards: expected a whole number"
exit 0
