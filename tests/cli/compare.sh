# `versor compare` against idiff on the same pairs: its metrics (mean, RMS, PSNR, max and where)
# and its pixel counts over absolute and relative thresholds agree with idiff's own figures,
# and so do the exit codes, except where Versor differs on purpose (an exceeded warning
# threshold always warns). Images are made with oiiotool, so nothing is committed.
source "$(dirname "$0")/lib.sh"

oiiotool --pattern noise:type=gaussian:mean=0.5:stddev=0.1:seed=1 32x32 3 -d float -o t.exr
oiiotool --pattern noise:type=gaussian:mean=0.5:stddev=0.1:seed=2 32x32 3 -d float -o r.exr
# HDR values (up to ~4), so that idiff's PSNR peak is not 1.
oiiotool --pattern noise:type=uniform:min=0:max=4:seed=3 24x16 3 -d float -o hdr_t.exr
oiiotool --pattern noise:type=uniform:min=0:max=4:seed=4 24x16 3 -d float -o hdr_r.exr

# The value idiff prints after "label" (e.g. "Mean error = "), as a plain number.
idiff_value() { sed -n "s/^  $2 *= *\([^ ]*\).*/\1/p" <<<"$1" | head -1; }
# A number from versor's JSON, by key (the first occurrence).
json_value() { sed -n "s/^ *\"$2\": \([^,]*\),\{0,1\}$/\1/p" .stdout | head -1 | tr -d '"'; }
# Fails unless two numbers agree to a relative 1e-5 (idiff prints 6 significant digits).
expect_close() {
    awk -v a="$1" -v b="$2" 'BEGIN { d = a - b; if (d < 0) d = -d; m = (a < 0 ? -a : a); exit !(d <= 1e-5 * m + 1e-12) }' ||
        fail "$3: versor says $1, idiff says $2"
}

for pair in "t.exr r.exr" "hdr_t.exr hdr_r.exr"; do
    set -- $pair
    idiff_out=$(idiff -fail 0.3 -warn 0.2 "$1" "$2" || true)
    run_versor compare "$1" "$2" --fail 0.3 --warn 0.2 --json
    expect_status 2
    expect_close "$(json_value "$pair" mean_absolute_error)" "$(idiff_value "$idiff_out" "Mean error")" "$1: mean error"
    expect_close "$(json_value "$pair" rmse)" "$(idiff_value "$idiff_out" "RMS error")" "$1: RMS error"
    expect_close "$(json_value "$pair" psnr)" "$(idiff_value "$idiff_out" "Peak SNR")" "$1: PSNR"
    expect_close "$(json_value "$pair" max_error)" "$(idiff_value "$idiff_out" "Max error")" "$1: max error"
    idiff_at=$(sed -n 's/.*@ (\([0-9]*\), \([0-9]*\), \([A-Z]\)).*/\1 \2 \3/p' <<<"$idiff_out")
    versor_at="$(json_value x x) $(json_value y y) $(json_value channel channel)"
    [[ "$versor_at" == "$idiff_at" ]] || fail "$1: max error at $versor_at, idiff says $idiff_at"
    idiff_fail=$(sed -n 's/^  \([0-9]*\) pixels .* over 0.3$/\1/p' <<<"$idiff_out")
    idiff_warn=$(sed -n 's/^  \([0-9]*\) pixels .* over 0.2$/\1/p' <<<"$idiff_out")
    [[ $(json_value x pixels_over_fail) == "$idiff_fail" ]] || fail "$1: $(json_value x pixels_over_fail) pixels over 0.3, idiff says $idiff_fail"
    [[ $(json_value x pixels_over_warn) == "$idiff_warn" ]] || fail "$1: $(json_value x pixels_over_warn) pixels over 0.2, idiff says $idiff_warn"
done

# Relative thresholds count the same pixels as idiff's -failrelative.
idiff_out=$(idiff -fail 0 -failrelative 0.5 -warn 0 -warnrelative 0.5 t.exr r.exr || true)
run_versor compare t.exr r.exr --fail 0 --fail-relative 0.5 --json
expect_status 2
idiff_fail=$(sed -n 's/^  \([0-9]*\) pixels .* over 0$/\1/p' <<<"$idiff_out" | head -1)
[[ $(json_value x pixels_over_fail) == "$idiff_fail" ]] || fail "relative: $(json_value x pixels_over_fail) pixels, idiff says $idiff_fail"

# Exit codes agree with idiff's: match, failure, a failure within --fail-percent that warns.
expect_same_status() {
    local idiff_status
    set +e
    idiff "${@:3}" "$1" "$2" >/dev/null 2>&1
    idiff_status=$?
    set -e
    run_versor compare "$1" "$2" ${VERSOR_ARGS}
    [[ "$STATUS" == "$idiff_status" ]] || fail "versor compare $1 $2 ${VERSOR_ARGS} exits $STATUS, idiff ${*:3} exits $idiff_status"
}
VERSOR_ARGS="" expect_same_status t.exr t.exr
VERSOR_ARGS="--fail 0.3" expect_same_status t.exr r.exr -fail 0.3 -warn 0.3
VERSOR_ARGS="--fail 0.3 --fail-percent 10" expect_same_status t.exr r.exr -fail 0.3 -warn 0.3 -failpercent 10
VERSOR_ARGS="--fail 0.3 --fail-percent 10 --warn-percent 10" expect_same_status t.exr r.exr -fail 0.3 -warn 0.3 -failpercent 10 -warnpercent 10
VERSOR_ARGS="--fail 0.3 --hard-fail 0.4 --fail-percent 10" expect_same_status t.exr r.exr -fail 0.3 -warn 0.3 -failpercent 10 -hardfail 0.4

# Where Versor differs on purpose: idiff passes an exceeded --warn when nothing fails.
set +e; idiff -fail 1 -warn 0.01 t.exr r.exr >/dev/null; idiff_status=$?; set -e
[[ $idiff_status == 0 ]] || fail "idiff's behaviour changed: -fail 1 -warn 0.01 exits $idiff_status, not 0"
run_versor compare t.exr r.exr --fail 1 --warn 0.01
expect_status 1
expect_stderr_contains "t.exr: warning: rgb: warn: "
