#!/usr/bin/env bash
# usage: check_format.sh SOURCE_DIR CLANG_FORMAT
# Fails, naming each place, if clang-format (.clang-format at SOURCE_DIR) would change any C++
# file of renderer/, tools/, tests/ or benchmarks/ (test data aside).
set -euo pipefail
source_dir=$1 clang_format=$2
cd "$source_dir"
mapfile -t files < <(find renderer tools tests benchmarks \( -name '*.h' -o -name '*.cpp' \) -not -path 'tests/data/*' | sort)
((${#files[@]} > 100)) || { echo "check_format.sh: only ${#files[@]} C++ files found under $source_dir" >&2; exit 1; }
"$clang_format" --dry-run -Werror "${files[@]}"
echo "${#files[@]} files follow .clang-format"
