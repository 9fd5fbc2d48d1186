#!/usr/bin/env bash
# Versor's one set-up step: install the Debian packages Versor needs (only those missing),
# then configure and build into build/. Idempotent: when everything is installed and built it
# takes a second or two. This file is the one place that lists Versor's dependencies; CI and
# both Quick start commands go through it.
set -euo pipefail

# Build-time and run-time dependencies (Debian 12 package names).
readonly PACKAGES=(
    cmake ninja-build g++ pkg-config
    libembree-dev          # ray tracing kernels (Embree 3.13 API)
    libtbb-dev             # parallel tiles
    libopenimageio-dev     # reading textures and environment maps (loaded as a module)
    libpng-dev             # PNG previews
    libopencolorio-dev     # display views (standard, filmic) for PNG/JPEG/TIFF pictures
    openimageio-tools      # idiff/oiiotool: an independent check of our image metrics
    libopenexr-dev libimath-dev   # EXR frames; Imath's Quat is the quaternion test oracle
    libtinyobjloader-dev   # OBJ/MTL meshes
    libtinygltf-dev        # glTF 2.0 scenes
    nlohmann-json3-dev     # scene files
    libcli11-dev libfmt-dev        # command line and message formatting
    libgtest-dev libbenchmark-dev  # tests and benchmarks
    python3                # CLI tests that parse JSON output; the compare calibration benchmark
    clang-format           # the code's layout (.clang-format), held by the test format.clang_format
    slurmctld slurmd slurm-client munge iproute2  # a one-node Slurm cluster for the farm tests
)

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${VERSOR_BUILD_DIR:-$root/build}
build_type=${VERSOR_BUILD_TYPE:-Release}

missing=()
for pkg in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q 'install ok installed' || missing+=("$pkg")
done
if ((${#missing[@]})); then
    echo "versor setup: installing ${missing[*]}" >&2
    sudo=""
    [ "$(id -u)" -eq 0 ] || sudo=sudo
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
fi

if [ ! -f "$build_dir/build.ninja" ]; then
    cmake -S "$root" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE="$build_type" >&2
fi
cmake --build "$build_dir" >&2
