#!/usr/bin/env bash
# Quick start command 2: set up (install what is missing, build), then run the whole test suite.
# Long renders carry the ctest label `slow` and are left out; run them with
#   ctest --test-dir build -L slow
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/setup.sh"
# The set-up installed Slurm, so its tests must run, not skip (tests/slurm/README.md).
export VERSOR_SLURM_REQUIRED=1
ctest --test-dir "${VERSOR_BUILD_DIR:-$root/build}" --output-on-failure -j "$(nproc)" -LE slow "$@"
