#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Installs every Debian package that loamap's build, tests and demo need.
# Idempotent: runs `apt-get update` and `apt-get install` only when something is missing.
# Nothing else is downloaded (the optional glTF validator comes from the npm registry).
set -euo pipefail

packages=(
    build-essential cmake ninja-build pkg-config git ca-certificates
    # GL: EGL + GLES3 headers and Mesa's llvmpipe (surfaceless EGL for CI).
    libegl-dev libgles-dev libegl-mesa0 libgl1-mesa-dri libgbm1
    libglm-dev
    # Mesh compression and glTF; the pack's LZMA2 streams (liblzma).
    libdraco-dev libmeshoptimizer-dev nlohmann-json3-dev libstb-dev liblzma-dev
    # Geodesy, geometry, OSM and DEM input (preprocessor only).
    libgeographiclib-dev libcgal-dev libgmp-dev libmpfr-dev libboost-dev
    libosmium2-dev libprotozero-dev zlib1g-dev libbz2-dev libexpat1-dev liblz4-dev
    libgdal-dev
    # Label text, shaped and rasterized offline (preprocessor only): HarfBuzz, FriBidi,
    # FreeType (its SDF renderer), two fonts (DejaVu Sans, GNU FreeSans as the fallback) and
    # the POI icons (Font Awesome 4, SIL OFL).
    libharfbuzz-dev libfribidi-dev libfreetype-dev fonts-dejavu-core fonts-freefont-ttf
    fonts-font-awesome
    # The kiosk viewer (tools/loamap-view) and the embedding example: SDL2 windows and input.
    libsdl2-dev
    # loamap-pack-mpi (scale-out over MPI ranks): OpenMPI's mpirun and headers.
    openmpi-bin libopenmpi-dev
    # Errors, tests, benchmarks, shader validation.
    libexpected-dev libpolyclipping-dev libgtest-dev libgmock-dev libbenchmark-dev glslang-tools
    # clang's libFuzzer for the bounded fuzz run of the pack reader in tools/test.sh.
    clang libclang-rt-14-dev
    # The style gate (tools/check-style.sh, first step of tools/test.sh).
    clang-format-14
    # Packs over HTTP in the tools (libcurl: range requests) and a real server for the
    # streaming tests (nginx, started by the test on 127.0.0.1 only).
    libcurl4-openssl-dev nginx-light
)
# Node.js runs the Khronos glTF validator (npm package gltf-validator) in tests. Some images
# ship a Node.js of their own (with npm inside); only fall back to Debian's when none is there.
if ! command -v node >/dev/null 2>&1; then packages+=(nodejs npm); fi

missing=()
for p in "${packages[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
        missing+=("$p")
    fi
done

if ((${#missing[@]})); then
    echo "install-deps: installing ${missing[*]}" >&2
    export DEBIAN_FRONTEND=noninteractive
    SUDO=""
    if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
    $SUDO apt-get update -qq
    $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
    echo "install-deps: all Debian packages present" >&2
fi

# The glTF validator (npm). Optional: tests that need it are skipped with a message when
# the npm registry cannot be reached.
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
if command -v npm >/dev/null 2>&1 && [[ ! -d "$here/gltf-validate/node_modules/gltf-validator" ]]; then
    (cd "$here/gltf-validate" && npm ci --no-audit --no-fund --silent >/dev/null 2>&1) ||
        echo "install-deps: warning: could not install gltf-validator from npm" >&2
fi
