#!/usr/bin/env bash
# Quick start command 1: set up (install what is missing, build), then render the bundled
# default scene.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/setup.sh"
echo "versor: built $root/build/bin/versor; the renderer itself is not written yet (issue 3), so there is no default scene to render."
