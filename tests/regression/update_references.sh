#!/usr/bin/env bash
# Renders the regression references again, on purpose, after a change that is meant to alter
# what images converge to (a new BSDF, a fixed bias), not after one that only moves noise:
#
#     bash tests/regression/update_references.sh [VERSOR] [NAME...]
#
# VERSOR defaults to build/bin/versor; no names means every case in cases.txt. Each reference
# is rendered at REFERENCE_SAMPLES with REFERENCE_SEED and a variance layer (the scenes ask for
# one) into a temporary folder that replaces tests/regression/reference/<name>/ only when the
# render succeeded. Commit the new references with the change that made them.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source "$here/cases.sh"
versor=$(realpath "${1:-$here/../../build/bin/versor}")
shift $(($# > 0 ? 1 : 0))
names=("$@")
((${#names[@]})) || mapfile -t names < <(case_names)

for name in "${names[@]}"; do
    read -r output options < <(case_line "$name") || true
    [[ -n "${output:-}" ]] || exit 1
    fresh="$here/reference/.$name.new"
    rm -rf "$fresh"
    echo "update_references: $name at $REFERENCE_SAMPLES spp" >&2
    # shellcheck disable=SC2086  # the options are words on purpose
    "$versor" render "$here/scenes/$name.json" -q --spp "$REFERENCE_SAMPLES" --seed "$REFERENCE_SEED" \
        -o "$fresh/$output" $options
    rm -rf "$here/reference/$name"
    mv "$fresh" "$here/reference/$name"
done
