# Shards 0/3, 1/3 and 2/3 of a batch together render every frame of every scene exactly once,
# and the frames are the unsharded run's, bit for bit (but for the render time in the header).
# Also: a shard's reports name the shard and the job's fingerprint, the same for every shard.
source "$(dirname "$0")/lib.sh"

write_spin a 4
write_spin b 3
printf 'a.json -o sharded/a.####.exr\nb.json -o sharded/b.####.exr\n' >sharded.txt
printf 'a.json -o whole/a.####.exr\nb.json -o whole/b.####.exr\n' >whole.txt

# A dry run lists each shard's frames without rendering.
run_versor batch --job-file sharded.txt --shard 1/3 --dry-run
expect_status 0
grep -q "a.json: frames 3-4 -> sharded/a.0003.exr" "$WORK/.stdout" || fail "shard 1/3 should be frames 3-4 of a.json"
[[ ! -e sharded ]] || fail "a dry run wrote something"

rendered=0
for i in 0 1 2; do
    run_versor batch --job-file sharded.txt --shard $i/3 -q --threads 1
    expect_status 0
    report=batch-report.shard-$i-of-3.json
    [[ -f $report ]] || fail "no $report"
    grep -q "\"index\": $i" "$report" || fail "$report does not name shard $i"
    n=$(grep -c '"status": "rendered"' "$report" || true)
    rendered=$((rendered + n))
done
[[ $rendered == 7 ]] || fail "the three shards rendered $rendered frames, expected 7"
expect_dir_holds sharded a.0001.exr a.0002.exr a.0003.exr a.0004.exr b.0001.exr b.0002.exr b.0003.exr
fingerprints=$(grep -h '"fingerprint"' batch-report.shard-*-of-3.json | sort -u | wc -l)
[[ $fingerprints == 1 ]] || fail "the shards' reports name different jobs"

run_versor batch --job-file whole.txt -q --threads 1
expect_status 0
for f in a.0001 a.0002 a.0003 a.0004 b.0001 b.0002 b.0003; do
    expect_same_exr "sharded/$f.exr" "whole/$f.exr" renderTimeSeconds versor:commandLine
done
exit 0
