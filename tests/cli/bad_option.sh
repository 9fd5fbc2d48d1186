# A malformed option is refused with exit 2, whether the argument parser rejects it or it is
# checked once the scene is read, with a message naming the option, and nothing is written.
# Usage: bad_option.sh VERSOR_EXE --OPTION=VALUE
source "$(dirname "$0")/lib.sh"
ARGUMENT=${2:?usage: $0 VERSOR_EXE --OPTION=VALUE}
OPTION=${ARGUMENT%%=*}

mkdir out
write_small_scene scene.json
run_versor render scene.json -q -o out/frame.exr "$ARGUMENT"
expect_status 2
expect_stderr_contains "$OPTION"
expect_empty_dir out
