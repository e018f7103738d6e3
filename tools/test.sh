#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The test command: installs what is missing, builds (Release, warnings as errors) and runs
# every test with ctest. Exits non-zero on any failure.
#   BUILD_DIR=...         build folder (default: build)
#   LOAMAP_SANITIZE=1     also build and run the tests under ASan+UBSan (build-asan/)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash tools/install-deps.sh

jobs="$(nproc)"
build="${BUILD_DIR:-build}"

run_suite() { # <build dir> <extra cmake args...>
    local dir="$1"; shift
    cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DLOAMAP_WERROR=ON "$@"
    cmake --build "$dir" -j "$jobs"
    (cd "$dir" && ctest --output-on-failure -j "$jobs")
}

start=$(date +%s)
run_suite "$build"
if [[ "${LOAMAP_SANITIZE:-0}" == "1" ]]; then
    ASAN_OPTIONS=detect_leaks=0 run_suite "${build}-asan" -DLOAMAP_SANITIZE=ON
fi
echo "tools/test.sh: all tests passed in $(( $(date +%s) - start )) s"
