# Reading tests/regression/cases.txt (sourced by run_case.sh and update_references.sh).

# The samples per pixel and seed of every reference: far more samples than the cases render,
# and a seed none of them uses, so a case's noise and its reference's are independent.
readonly REFERENCE_SAMPLES=1024
readonly REFERENCE_SEED=7919

# Every case name, one per line.
case_names() {
    grep -v '^[[:space:]]*\(#\|$\)' "$here/cases.txt" | awk '{print $1}'
}

# "output-file options..." of case $1; fails for an unknown case.
case_line() {
    local line
    line=$(grep -v '^[[:space:]]*#' "$here/cases.txt" | awk -v n="$1" '$1 == n {$1 = ""; print substr($0, 2)}')
    [[ -n "$line" ]] || { echo "no regression case named \"$1\" in $here/cases.txt" >&2; return 1; }
    echo "$line"
}
