#!/usr/bin/env bash
# Builds the fuzz targets (clang, libFuzzer, ASan + UBSan) in build-fuzz/ and runs each for a
# bounded time, one process at a time:
#
#     bash tests/fuzz/run.sh                      # every target, 120 s each
#     bash tests/fuzz/run.sh 600 fuzz_obj_mtl     # one target, 10 minutes
#
# Each run starts from the seed corpus (make_corpus.sh) plus what earlier runs kept in
# build-fuzz/fuzz-corpus/<target>/, with its temporary files in a folder of its own that is
# removed afterwards. A crash, a leak, an input slower than 10 s or one using more than
# 2 GB is written to build-fuzz/fuzz-findings/<target>/ (crash-*, leak-*, timeout-*, oom-*);
# the script exits 1 if any run found something. The log of each run is in
# build-fuzz/fuzz-logs/<target>.log; the summary line gives its executions.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=${VERSOR_FUZZ_BUILD_DIR:-$root/build-fuzz}
seconds=${1:-120}
shift || true
targets=("$@")
((${#targets[@]})) || targets=(fuzz_scene_loader fuzz_obj_mtl fuzz_gltf fuzz_job_list fuzz_frame_list fuzz_exr_resume fuzz_exr_compare)

if [ ! -f "$build/build.ninja" ]; then
    cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++-14 \
          -DVERSOR_FUZZ=ON -DVERSOR_SANITIZE=ON -DVERSOR_WERROR=OFF >&2
fi
cmake --build "$build" -j2 --target "${targets[@]}" >&2
bash "$root/tests/fuzz/make_corpus.sh" "$build/fuzz-seeds" >&2

# Leaks are real findings; a header asking for terabytes must be refused by the reader, so an
# allocation beyond the limit is a finding as well (libFuzzer's -malloc_limit_mb).
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:symbolize=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
found=0
mkdir -p "$build/fuzz-logs"
for target in "${targets[@]}"; do
    corpus="$build/fuzz-corpus/$target" findings="$build/fuzz-findings/$target"
    mkdir -p "$corpus" "$findings"
    scratch=$(mktemp -d)
    status=0
    # A target's dictionary (tests/fuzz/<target>.dict), the words of its format, if it has one.
    dictionary=()
    [ ! -f "$root/tests/fuzz/$target.dict" ] || dictionary=(-dict="$root/tests/fuzz/$target.dict")
    TMPDIR=$scratch "$build/bin/$target" "$corpus" "$build/fuzz-seeds/$target" "${dictionary[@]}" -max_total_time="$seconds" \
        -timeout=10 -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 -artifact_prefix="$findings/" \
        >"$build/fuzz-logs/$target.log" 2>&1 || status=$?
    rm -rf "$scratch"
    executions=$(sed -n 's/^stat::number_of_executed_units: *//p' "$build/fuzz-logs/$target.log" | tail -n 1)
    echo "$target: ${seconds} s, ${executions:-?} executions, exit $status, findings: $(ls "$findings" | wc -l)"
    ((status == 0)) || found=1
done
exit "$found"
