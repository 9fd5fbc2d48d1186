# `versor batch`: a batch of two tiny animations renders every frame and writes a report and a
# summary; a failing scene does not stop the others (exit 1, its name on stderr); --resume
# renders nothing the second time; job files with overrides; and bad input (a missing scene
# with its line number, a bad override, a bad shard, an output folder that cannot be made)
# refused before anything is written.
source "$(dirname "$0")/lib.sh"

# How many frames of the report have status $2.
count_status() {
    grep -c "\"status\": \"$2\"" "$1" || true
}

write_spin a 3
write_spin b 2
run_versor batch a.json b.json
expect_status 0
expect_dir_holds out a.0001.exr a.0002.exr a.0003.exr b.0001.exr b.0002.exr
[[ -f batch-report.json ]] || fail "no batch-report.json in the current folder"
[[ $(count_status batch-report.json rendered) == 5 ]] || fail "the report does not list 5 rendered frames"
grep -q '"state": "finished"' batch-report.json || fail "the report is not finished"
expect_stderr_matches '^total +5 +0 +0 +0 '
expect_stderr_contains "versor: report: batch-report.json"

# --resume: nothing is rendered again.
run_versor batch a.json b.json --resume --report again.json
expect_status 0
[[ $(count_status again.json rendered) == 0 ]] || fail "--resume rendered frames again"
[[ $(count_status again.json complete-skipped) == 5 ]] || fail "--resume did not skip the 5 complete frames"

# A failing scene between two good ones: the others render, exit 1, the scene is named.
rm -rf out
echo '{ "camera": ' >broken.json
run_versor batch a.json broken.json b.json -q
expect_status 1
expect_stderr_contains "scene broken.json (command line) failed"
expect_stderr_matches '^broken.json +0 +0 +0 +1 .* failed$'
expect_dir_holds out a.0001.exr a.0002.exr a.0003.exr b.0001.exr b.0002.exr
grep -q '"path": "broken.json"' batch-report.json || fail "the report does not name the failed scene"
# The header counts the frames that render (the counter's n), not the broken scene's unit.
run_versor batch a.json broken.json b.json --report counted.json
expect_stderr_contains "batch of 3 scenes, 5 frames (job "
expect_stderr_contains "1 failing to load; shard 0/1: 5 of them"
expect_stderr_contains "[5/5] b.json frame 2"

# A dry run says what the run would: each job's frames from first to last output, the located
# error of a scene that does not load, and exit 1 for it as the run exits.
rm -rf out
run_versor batch a.json broken.json b.json --dry-run
expect_status 1
grep -qF "a.json: frames 1-3 -> out/a.0001.exr ... out/a.0003.exr" "$WORK/.stdout" ||
    fail "the dry run does not show a.json's frames and outputs: $(cat "$WORK/.stdout")"
grep -qF "broken.json: fails to load" "$WORK/.stdout" || fail "the dry run does not list broken.json"
expect_stderr_contains "versor: error: scene broken.json (command line) failed: broken.json:1:"
[[ ! -e out ]] || fail "a dry run wrote frames"
run_versor batch a.json b.json --dry-run
expect_status 0

# A job file: per-job overrides win over the command line's, paths are relative to the job file.
mkdir -p jobs/scenes
write_spin c 6 && mv c.json jobs/scenes/
cat >jobs/list.txt <<'TXT'
# two jobs of one scene, to different places
scenes/c.json --frames 1-5x2 -o job1/c.####.exr   # frames 1, 3, 5
scenes/c.json --frame 6 --spp 3 -o job2/c.####.exr
TXT
run_versor batch --job-file jobs/list.txt --spp 1 --report jobs.json -q
expect_status 0
expect_dir_holds jobs/job1 c.0001.exr c.0003.exr c.0005.exr
expect_dir_holds jobs/job2 c.0006.exr
[[ $(attribute_of "$(oiiotool --info -v jobs/job1/c.0003.exr)" samplesPerPixel) == 1 ]] || fail "--spp 1 of the command line was not used"
[[ $(attribute_of "$(oiiotool --info -v jobs/job2/c.0006.exr)" samplesPerPixel) == 3 ]] || fail "the job's own --spp 3 did not win"

# Bad input: refused with exit 2 before anything is written (no report, no frame, no folder).
mkdir bad && cd bad
write_spin a 2
printf 'a.json\n\n# fine so far\nmissing.json --spp 4\n' >jobs.txt
run_versor batch --job-file jobs.txt
expect_status 2
expect_stderr_contains "jobs.txt:4: missing.json: no such scene file"
printf 'a.json --spp 0\n' >jobs.txt
run_versor batch --job-file jobs.txt
expect_status 2
expect_stderr_contains "jobs.txt:1: --spp: expected an integer from 1 to 16777216, found \"0\""
printf 'a.json --resolution 8\n' >jobs.txt
run_versor batch --job-file jobs.txt
expect_status 2
expect_stderr_contains "jobs.txt:1: --resolution: expected WIDTHxHEIGHT"
run_versor batch a.json --frames 2-9
expect_status 2
expect_stderr_contains "frame 3 is outside the animation"
run_versor batch a.json a.json
expect_status 2
expect_stderr_contains "give the jobs different outputs"
run_versor batch a.json --shard 3/3
expect_status 2
expect_stderr_contains "the shard index must be from 0 to 2"
run_versor batch 'nothing/*.json'
expect_status 2
expect_stderr_contains "nothing/*.json: no scene file matches this pattern"
run_versor batch nothing.json
expect_status 2
expect_stderr_contains "nothing.json: no such scene file"
run_versor batch
expect_status 2
expect_dir_holds . a.json jobs.txt
# An output folder that cannot be made (a file stands where the folder would go): exit 1.
echo "not a folder" >blocker
run_versor batch a.json -o blocker/out/a.####.exr
expect_status 1
expect_stderr_contains "blocker/out: cannot create this output folder: blocker is not a folder"
run_versor batch a.json --report blocker/report.json
expect_status 1
expect_dir_holds . a.json jobs.txt blocker
exit 0
