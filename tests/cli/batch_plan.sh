# A batch planned once (`versor batch --write-plan`) and rendered by shards that read the plan
# (`--plan`): the shards list and render exactly what shards that plan for themselves do, bit for
# bit; a job list changed since the plan was made, overrides given without the job list, a scene
# whose frames changed, an edited plan and a missing one are refused, each naming the file.
source "$(dirname "$0")/lib.sh"

write_spin a 4
write_spin b 3
printf 'a.json -o planned/a.####.exr\nb.json -o planned/b.####.exr\n' >planned.txt
printf 'a.json -o own/a.####.exr\nb.json -o own/b.####.exr\n' >own.txt

run_versor batch --job-file planned.txt --spp 1 --write-plan plan.json
expect_status 0
expect_stderr_contains "(2 scenes, 7 frames): plan.json"
[[ -f plan.json && ! -e planned ]] || fail "--write-plan wrote no plan, or rendered"

# The same shard listing as a shard that plans for itself (the outputs' folder aside).
for i in 0 1 2; do
    run_versor batch --plan plan.json --shard $i/3 --dry-run
    expect_status 0
    sed 's/ of job [0-9a-f]*//; s#planned/#X/#g' .stdout >from_plan.txt
    run_versor batch --job-file own.txt --spp 1 --shard $i/3 --dry-run
    sed 's/ of job [0-9a-f]*//; s#own/#X/#g' .stdout >own_plan.txt
    cmp -s from_plan.txt own_plan.txt || fail "shard $i/3 from the plan lists $(cat from_plan.txt), planned itself $(cat own_plan.txt)"
done

# The shards from the plan (the job list given too, so it is checked) render every frame once.
for i in 0 1 2; do
    run_versor batch --job-file planned.txt --spp 1 --plan plan.json --shard $i/3 -q --threads 1
    expect_status 0
done
expect_dir_holds planned a.0001.exr a.0002.exr a.0003.exr a.0004.exr b.0001.exr b.0002.exr b.0003.exr
run_versor batch --job-file own.txt --spp 1 -q --threads 1
expect_status 0
for f in a.0001 a.0004 b.0003; do
    expect_same_exr "planned/$f.exr" "own/$f.exr" renderTimeSeconds versor:commandLine
done

# A changed job list: another override, another scene order.
run_versor batch --job-file planned.txt --spp 2 --plan plan.json --shard 0/3 --dry-run
expect_status 2
expect_stderr_contains "plan.json: the batch's job list has changed since this plan was made"
printf 'b.json -o planned/b.####.exr\na.json -o planned/a.####.exr\n' >swapped.txt
run_versor batch --job-file swapped.txt --spp 1 --plan plan.json --shard 0/3 --dry-run
expect_status 2
expect_stderr_contains "job 1 is b.json (swapped.txt:1) now, a.json (planned.txt:1) in the plan"
# Overrides without the job list: the plan has its own.
run_versor batch --plan plan.json --spp 2 --dry-run
expect_status 2
expect_stderr_contains "--plan plan.json: the plan holds the overrides"
# A scene whose frames changed fails that scene when its shard loads it.
write_spin b 2
run_versor batch --plan plan.json --shard 2/3 -q --resume
expect_status 1
expect_stderr_contains "the scene's frames or output changed since the batch started"
# An edited plan; a missing one.
sed 's/"--spp","1"/"--spp","9"/' plan.json >edited.json
run_versor batch --plan edited.json --dry-run
expect_status 2
expect_stderr_contains "edited.json: fingerprint: the jobs make batch"
run_versor batch --plan missing.json
expect_status 1
expect_stderr_contains "missing.json: cannot read the batch plan: No such file or directory"
exit 0
