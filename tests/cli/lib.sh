# Shared by the end-to-end tests of the `versor` executable (sourced, not run). Each test runs
# as `bash <test>.sh VERSOR_EXE`, works only in a fresh temporary folder that is removed on exit
# (so a failing test leaves no litter in the source tree or the build folder), and fails with a
# message that says what was expected and what was found.
set -euo pipefail

VERSOR=${1:?usage: $0 PATH_TO_VERSOR_EXECUTABLE}
VERSOR=$(realpath "$VERSOR")
WORK=$(mktemp -d "${TMPDIR:-/tmp}/versor-cli.XXXXXX")
# chmod first: a test may leave a read-only folder behind, which rm -rf cannot empty.
trap 'chmod -R u+rwX "$WORK" 2>/dev/null; rm -rf "$WORK"' EXIT
cd "$WORK"

STATUS=0
STDERR_FILE="$WORK/.stderr"

fail() {
    echo "FAIL: $*" >&2
    if [[ -s "$STDERR_FILE" ]]; then
        echo "--- versor's stderr:" >&2
        cat "$STDERR_FILE" >&2
    fi
    exit 1
}

# Runs versor with the given arguments; its exit status goes to STATUS, its stderr to
# STDERR_FILE, and neither stops the test (set -e would).
run_versor() {
    set +e
    "$VERSOR" "$@" >"$WORK/.stdout" 2>"$STDERR_FILE"
    STATUS=$?
    set -e
}

expect_status() {
    local want
    for want in "$@"; do [[ "$STATUS" == "$want" ]] && return 0; done
    fail "expected exit status $*, found $STATUS"
}

expect_stderr_contains() {
    grep -qF -- "$1" "$STDERR_FILE" || fail "expected stderr to contain \"$1\""
}

# stderr has a line matching the extended regular expression.
expect_stderr_matches() {
    grep -qE -- "$1" "$STDERR_FILE" || fail "expected a line of stderr to match /$1/"
}

# The folder exists and holds nothing, not even a hidden temporary file.
expect_empty_dir() {
    [[ -d "$1" ]] || fail "expected folder $1 to exist"
    local listing
    listing=$(ls -A "$1")
    [[ -z "$listing" ]] || fail "expected folder $1 to be empty, found: $listing"
}

# The folder holds exactly the given names (hidden files included), in any order.
expect_dir_holds() {
    local dir=$1
    shift
    local found want
    found=$(ls -A "$dir" | sort | tr '\n' ' ')
    want=$(printf '%s\n' "$@" | sort | tr '\n' ' ')
    [[ "$found" == "$want" ]] || fail "expected $dir to hold exactly: $want; found: $found"
}

# Prints the value of one header attribute from the text `oiiotool --info -v` wrote (strings
# keep their quotes).
attribute_of() {
    sed -n "s/^    $2: //p" <<<"$1"
}

# Fails unless the OpenEXR files A and B have the same pixels, bit for bit, and the same header
# but for the attributes named after them (how the frame was made: threads, time, the command
# line). Compares every channel exactly and the header as oiiotool lists it.
# Usage: expect_same_exr A B [ATTRIBUTE...]
expect_same_exr() {
    local a=$1 b=$2
    shift 2
    local skip="^[^ ]|^    ($(IFS='|'; echo "${*:-^}")):"
    idiff -q -fail 0 -failpercent 0 -warn 0 "$a" "$b" >/dev/null 2>&1 || fail "$a and $b differ in their pixels"
    diff <(oiiotool --info -v "$a" | grep -vE "$skip") <(oiiotool --info -v "$b" | grep -vE "$skip") >header.diff ||
        fail "$a and $b differ in their headers beyond $*: $(cat header.diff)"
}

# A small, fast scene: a diffuse sphere on a floor under a grey sky, at 16x16 and 4 spp, so
# that any override on the command line shows in the output. Written to the path given.
write_small_scene() {
    cat >"$1" <<'JSON'
{
  "camera": { "position": [0, 1, 4], "look_at": [0, 0.5, 0], "fov": 40 },
  "film": { "resolution": [16, 16], "spp": 4 },
  "render": { "seed": 1, "max_depth": 4 },
  "materials": { "white": { "type": "diffuse", "albedo": [0.7, 0.7, 0.7] } },
  "objects": [
    { "name": "floor", "shape": "rectangle", "material": "white", "scale": 8 },
    { "name": "ball", "shape": "sphere", "material": "white", "translation": [0, 0.5, 0], "scale": 0.5 }
  ],
  "environment": { "color": [0.5, 0.6, 0.7] }
}
JSON
}

# A tiny animation turning a box, for the batch and farm tests: NAME.json with FRAMES frames
# written to out/NAME.####.exr beside it, SIZE x SIZE pixels (16) at SPP samples (2).
write_spin() {
    cat >"$1.json" <<JSON
{
  "animation": { "first_frame": 1, "last_frame": $2 },
  "camera": { "position": [0, 1, 4], "look_at": [0, 0.5, 0] },
  "film": { "resolution": [${3:-16}, ${3:-16}], "spp": ${4:-2} },
  "output": { "path": "out/$1.####.exr" },
  "materials": { "white": { "type": "diffuse" } },
  "objects": [ { "shape": "box", "material": "white", "translation": [0, 0.5, 0], "spin": { "turns": 1 } } ],
  "environment": { "color": [1, 1, 1] }
}
JSON
}

# Fake Slurm tools for the farm tests, first on PATH: sbatch appends its arguments to
# $WORK/sbatch.log and prints the next job id (101, 102, ...); squeue prints the lines of
# $WORK/squeue.txt (none: nothing queued). The tests then run the job script's tasks themselves.
install_fake_slurm() {
    mkdir -p "$WORK/bin"
    cat >"$WORK/bin/sbatch" <<'SH'
#!/bin/bash
echo "$*" >>"$FAKE_DIR/sbatch.log"
n=$(($(wc -l <"$FAKE_DIR/sbatch.log") + 100))
echo "$n;fake"
SH
    cat >"$WORK/bin/squeue" <<'SH'
#!/bin/bash
cat "$FAKE_DIR/squeue.txt" 2>/dev/null || true
SH
    chmod +x "$WORK/bin/sbatch" "$WORK/bin/squeue"
    export FAKE_DIR=$WORK PATH="$WORK/bin:$PATH"
}

# Sends SIGINT to the versor process PID (started in the background) and waits for it; its exit
# status goes to STATUS. A watchdog kills it after 10 s, so a versor that ignores the signal
# fails the test instead of hanging it.
interrupt_and_wait() {
    local pid=$1
    kill -INT "$pid"
    (sleep 10 && kill -KILL "$pid" 2>/dev/null) &
    local watchdog=$!
    set +e
    wait "$pid"
    STATUS=$?
    set -e
    kill "$watchdog" 2>/dev/null || true
    wait "$watchdog" 2>/dev/null || true
}
