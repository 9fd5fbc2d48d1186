#!/usr/bin/env bash
# Quick start command 1: set up (install what is missing, build), then render the bundled
# default scene. Extra arguments go to `versor render` (e.g. --spp 16).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/setup.sh"
cd "$root"
build/bin/versor render scenes/cornell-box.json "$@"
