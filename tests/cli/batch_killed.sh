# A batch worker killed (SIGKILL: no handler runs) mid-run: its report still says every frame it
# had on disk (the report is rewritten after each frame), and the
# next run into the folder removes the temporary files a killed writer left, and only those: not
# a file that is not a temporary of its own frames, and not a fresh one that a live worker on
# another machine may still be writing.
source "$(dirname "$0")/lib.sh"

# How many frames of the report have status $2.
count_status() {
    grep -c "\"status\": \"$2\"" "$1" || true
}

# Four quick frames, then one slow one (a few seconds) during which the worker is killed.
write_spin quick 4
write_spin slow 1 192 512
"$VERSOR" batch quick.json slow.json --threads 1 -q --report report.json >/dev/null 2>"$STDERR_FILE" &
worker=$!
for _ in $(seq 200); do
    [[ -f out/quick.0004.exr ]] && break
    kill -0 "$worker" 2>/dev/null || break
    sleep 0.1
done
[[ -f out/quick.0004.exr ]] || { kill -KILL "$worker" 2>/dev/null; fail "the quick frames were not written within 20 s"; }
# Well past one report rewrite (milliseconds), well before the slow frame ends.
sleep 0.5
kill -0 "$worker" 2>/dev/null || fail "the worker finished before it could be killed: make the slow frame slower"
kill -KILL "$worker"
wait "$worker" 2>/dev/null || true
grep -q '"state": "running"' report.json || fail "the killed worker's report does not say it was still running"
[[ $(count_status report.json rendered) == 4 ]] ||
    fail "the killed worker's report lists $(count_status report.json rendered) rendered frames, 4 are on disk"
grep -q '"pending": 1' report.json || fail "the frame being rendered is not the one pending frame of the totals"

# Leftovers in the folder: a killed writer's old temporary (untouched for an hour), one of a
# frame of another sequence, a file of the user's that only looks like one, and a fresh one of
# this sequence written on another machine (another machine token), which may still be live.
touch -d '1 hour ago' out/.quick.0002.exr.123-0.tmp out/.other.0001.exr.5-0.tmp out/.quick.0003.exr.tmp
touch out/.quick.0001.exr.0badcafe-77-0.tmp
run_versor batch quick.json -q --report again.json
expect_status 0
# (The slow frame's claim stays: the second run has nothing to do with that frame.)
expect_dir_holds out .other.0001.exr.5-0.tmp .quick.0001.exr.0badcafe-77-0.tmp .quick.0003.exr.tmp quick.0001.exr \
    quick.0002.exr quick.0003.exr quick.0004.exr .slow.0001.exr.1.claim
[[ $(count_status again.json rendered) == 4 ]] || fail "the second run did not render the 4 frames again"

# `versor render` cleans up the same way, for its still's file and nothing else.
write_small_scene still.json
mkdir renders
touch -d '1 hour ago' renders/.still.exr.9-0.tmp renders/.stiller.exr.9-0.tmp
run_versor render still.json -q
expect_status 0
expect_dir_holds renders .stiller.exr.9-0.tmp still.exr
