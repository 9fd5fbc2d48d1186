# `versor compare` on bad input: missing and corrupt files (4), different sizes and missing
# channel sets (3), an output that cannot be written (4, nothing left behind), mixed kinds of
# input; each message names the file.
source "$(dirname "$0")/lib.sh"

oiiotool --pattern constant:color=0.5,0.5,0.5 16x16 3 -d float -o a.exr
oiiotool --pattern constant:color=0.5,0.5,0.5 16x8 3 -d float -o small.exr
head -c 200 a.exr >corrupt.exr

run_versor compare a.exr missing.exr
expect_status 4
expect_stderr_contains "missing.exr: no such file or folder"

run_versor compare corrupt.exr a.exr
expect_status 4
expect_stderr_contains "corrupt.exr"
expect_stderr_contains "unreadable"

run_versor compare small.exr a.exr
expect_status 3
expect_stderr_contains "different sizes: small.exr is 16x8, the reference a.exr is 16x16"

run_versor compare a.exr a.exr --channels rgb,albedo
expect_status 3
expect_stderr_contains "a.exr has no channel set \"albedo\""

run_versor compare a.exr a.exr --statistical
expect_status 3
expect_stderr_contains "the reference a.exr has no variance channels"

mkdir folder
run_versor compare a.exr folder
expect_status 4
expect_stderr_contains "cannot compare a file with a folder"

# An output that cannot be written: nothing is compared, nothing is left.
touch blocker
for option in "--html=blocker/r.html" "--json=blocker/r.json" "--diff-out=blocker/d"; do
    run_versor compare a.exr a.exr "$option"
    expect_status 4
    expect_stderr_contains "blocker/"
done
expect_dir_holds . a.exr small.exr corrupt.exr folder blocker .stdout .stderr
run_versor compare a.exr a.exr --json a.exr
expect_status 2 4
cmp -s a.exr small.exr && fail "a.exr was overwritten"
[[ $(oiiotool --info a.exr) =~ "16 x "\ +"16," ]] || fail "a.exr was overwritten by --json"

# Usage errors are CLI11's (exit 2, as for every subcommand).
run_versor compare a.exr
expect_status 2
run_versor compare a.exr a.exr --fail -1
expect_status 2
