# What `versor batch` says before and while it renders: --dry-run --resume lists per job the
# frames already complete and those to render (by the run's own rule: the real resumed run then
# renders exactly those); --estimate prints a time per scene and for the batch and writes
# nothing; each finished frame's line gives the batch's time left; and an output folder that
# cannot be made says what its relative path was resolved against.
source "$(dirname "$0")/lib.sh"

stdout_contains() {
    grep -qF -- "$1" "$WORK/.stdout" || fail "expected stdout to contain \"$1\", found: $(cat "$WORK/.stdout")"
}

write_spin a 6
write_spin b 3
run_versor batch a.json --frames 1-3 -q --threads 1
expect_status 0
# A partial file is not complete: the dry run says frame 3 renders again, as the run does.
head -c 100 out/a.0003.exr >cut.exr && mv cut.exr out/a.0003.exr

run_versor batch a.json b.json --dry-run --resume
expect_status 0
stdout_contains "a.json: frames 1-6 -> out/a.0001.exr ... out/a.0006.exr; 1-2 complete, 3-6 to render"
stdout_contains "b.json: frames 1-3 -> out/b.0001.exr ... out/b.0003.exr; none complete, 1-3 to render"
stdout_contains "total: 7 of 9 frames to render"
run_versor batch a.json b.json --resume --threads 1
expect_status 0
expect_stderr_contains "[1/9] a.json frame 1: already complete, skipped"
expect_stderr_contains "[2/9] a.json frame 2: already complete, skipped"
expect_stderr_matches "\[3/9\] a.json frame 3: [0-9.]+ s, .* -> out/a.0003.exr; 6 left, about [0-9]"
expect_stderr_matches "\[8/9\] b.json frame 2: .*; 1 left, about [0-9]"
grep -F "[9/9]" "$STDERR_FILE" | grep -qF "left" && fail "the last frame's line still gives a time left"
run_versor batch a.json b.json --dry-run --resume
stdout_contains "a.json: frames 1-6 -> out/a.0001.exr ... out/a.0006.exr; 1-6 complete, none to render"
stdout_contains "total: 0 of 9 frames to render"

# The estimate: a time per scene to render and for the batch, nothing written anywhere.
mkdir fresh && cp a.json b.json fresh/ && cd fresh
run_versor batch a.json b.json --frames 1-2 --dry-run --estimate --threads 1
expect_status 0
grep -qE "^a.json: frames 1-2 -> .*; about [0-9.]+ s \(probe: 16x16 at 2 spp in [0-9.]+ s\)$" "$WORK/.stdout" ||
    fail "no estimate for a.json: $(cat "$WORK/.stdout")"
grep -qE "^total: 4 of 4 frames to render, about [0-9.]+ s$" "$WORK/.stdout" ||
    fail "no estimate for the batch: $(cat "$WORK/.stdout")"
expect_dir_holds . a.json b.json
cd ..
run_versor batch a.json --dry-run --resume --estimate
stdout_contains "1-6 complete, none to render"
stdout_contains "total: 0 of 6 frames to render, about 0.0 s"
grep "^a.json" "$WORK/.stdout" | grep -qF "about" && fail "a job with nothing to render got a probe: $(cat "$WORK/.stdout")"
run_versor batch a.json --estimate
expect_status 2
expect_stderr_contains "--estimate requires --dry-run"

# Relative output paths: a job file's -o is relative to the job file, the command line's to the
# current folder; an output folder that cannot be made says which.
mkdir jobs
touch jobs/taken taken
printf '../a.json --frames 1 -o taken/a.####.exr\n' >jobs/night.txt
run_versor batch --job-file jobs/night.txt -q
expect_status 1
expect_stderr_contains "jobs/taken: cannot create this output folder: jobs/taken is not a folder (relative to the job file jobs/night.txt)"
run_versor batch a.json --frames 1 -o taken/a.####.exr -q
expect_status 1
expect_stderr_contains "taken: cannot create this output folder: taken is not a folder (relative to the current folder)"
# A folder where a frame goes, from the scene's own /output/path.
rm out/b.0001.exr && mkdir out/b.0001.exr
run_versor batch b.json --frames 1 -q
expect_status 1
expect_stderr_contains "out/b.0001.exr: exists and is a directory, not a regular file; Versor replaces only regular files (relative to the scene file b.json"
run_versor render b.json --frame 1 -o out/b.####.exr -q
expect_status 1
expect_stderr_contains "Versor replaces only regular files (relative to the current folder)"
run_versor batch --help
expect_status 0
grep -qF "a job file's -o is relative to the job file" "$WORK/.stdout" || fail "batch --help does not say where -o is relative to"
exit 0
