#!/usr/bin/env bash
# One regression case: renders tests/regression/scenes/<name>.json at the scene's own (low)
# sample count and seed, and checks it with `versor compare --statistical` against the
# high-sample reference in tests/regression/reference/<name>/, so the check is as strict as the
# noise allows and does not depend on the random sequence (a change that only moves noise
# passes; a change in what the image converges to fails). On failure the test, reference and
# heat-map images and the HTML report are kept in FAILURES_DIR/<name>/.
#
#     run_case.sh VERSOR NAME FAILURES_DIR
set -euo pipefail
versor=$(realpath "${1:?usage: run_case.sh VERSOR NAME FAILURES_DIR}")
name=${2:?case name}
failures=${3:?folder for failing cases}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source "$here/cases.sh"

read -r output options < <(case_line "$name") || true
[[ -n "${output:-}" ]] || exit 1
reference="$here/reference/$name"
[[ -d "$reference" ]] || { echo "FAIL: no reference for $name in $reference (run update_references.sh)" >&2; exit 1; }

work=$(mktemp -d "${TMPDIR:-/tmp}/versor-regression.XXXXXX")
trap 'rm -rf "$work"' EXIT
# shellcheck disable=SC2086  # the options are words on purpose
"$versor" render "$here/scenes/$name.json" -q -o "$work/test/$output" $options

set +e
"$versor" compare "$work/test" "$reference" --statistical --diff-out "$work/difference" --html "$work/report.html"
status=$?
set -e
if ((status != 0)); then
    rm -rf "${failures:?}/$name"
    mkdir -p "$failures/$name"
    cp -r "$work/test" "$work/difference" "$failures/$name/"
    cp -r "$reference" "$failures/$name/reference"
    cp "$work/report.html" "$failures/$name/" 2>/dev/null || true
    echo "FAIL: $name differs from its reference beyond noise (versor compare exit $status);" \
         "test, reference and difference images and report.html are in $failures/$name" >&2
    exit 1
fi
