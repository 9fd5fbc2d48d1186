# A command line that does not parse gets the "versor: error:" form every error has, naming the
# subcommand, a did-you-mean for a mistyped option or subcommand, and exit 2; numbers in range
# errors and --help read as a person writes them; every subcommand's --help lists its exit codes.
source "$(dirname "$0")/lib.sh"
write_small_scene scene.json

run_versor render scene.json --sp 4
expect_status 2
expect_stderr_contains 'versor: error: render: unknown option "--sp"; did you mean "--spp"?'
expect_stderr_contains 'versor: `versor render --help` lists the options'

run_versor rendr scene.json
expect_status 2
expect_stderr_contains 'versor: error: unknown subcommand "rendr"; did you mean "render"?'
# The stray words after it are not reported one by one.
if grep -q 'scene.json' "$STDERR_FILE"; then fail "the subcommand's argument was reported too: $(cat "$STDERR_FILE")"; fi

run_versor compare --bogus a.exr b.exr
expect_status 2
expect_stderr_contains 'versor: error: compare: unknown option "--bogus"'
if grep -q 'expected one of' "$STDERR_FILE"; then fail "an option far from every name listed them all"; fi

run_versor render scene.json --spp 0
expect_status 2
expect_stderr_contains 'versor: error: render: --spp: expected 1 to 16777216, found 0'

# A bad value found only once the command runs reads the same: the subcommand, then the help.
run_versor turntable model.obj --background '#12345'
expect_status 2
expect_stderr_contains 'versor: error: turntable: --background: expected transparent'
expect_stderr_contains 'versor: `versor turntable --help` lists the options'
run_versor turntable model.obj --ground floor
expect_status 2
expect_stderr_contains 'versor: error: turntable: --ground: expected one of "none", "disk", "shadow-catcher", found "floor"'

for command in render inspect turntable batch compare farm; do
    run_versor "$command" --help
    expect_status 0
    grep -q '^Exit codes' "$WORK/.stdout" || fail "versor $command --help lists no exit codes"
    if grep -qE '[0-9]\.000000' "$WORK/.stdout"; then fail "versor $command --help prints numbers as %f: $(grep -E '[0-9]\.000000' "$WORK/.stdout")"; fi
done
run_versor inspect --help
grep -q 'Frames to inspect' "$WORK/.stdout" || fail "inspect --frames says it renders"
exit 0
