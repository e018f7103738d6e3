#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The test command: installs what is missing, builds (Release, warnings as errors) and runs
# every test with ctest. Exits non-zero on any failure.
#   BUILD_DIR=...         build folder (default: build)
#   LOAMAP_SANITIZE=1     also build and run the tests under ASan+UBSan (build-asan/)
#   LOAMAP_FUZZ_SECONDS=N libFuzzer run of the pack reader after the tests (default 30; 0 skips)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash tools/install-deps.sh
bash tools/check-style.sh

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
fuzz_seconds="${LOAMAP_FUZZ_SECONDS:-30}"
if [[ "$fuzz_seconds" -gt 0 ]] && command -v clang++ >/dev/null 2>&1; then
    # Bounded fuzzing of everything the runtime reads from a pack (clang + libFuzzer, ASan,
    # UBSan). Seeds come from the test run; a crash fails the script and leaves crash-* files.
    CC=clang CXX=clang++ cmake -S . -B "${build}-fuzz" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLOAMAP_FUZZ=ON
    cmake --build "${build}-fuzz" -j "$jobs" --target loamap_pack_fuzz
    corpus="$(mktemp -d)"
    cp "$build"/test-output/fuzz-seeds/* "$corpus"/
    (cd "${build}-fuzz" && ./tests/loamap_pack_fuzz -max_total_time="$fuzz_seconds" -rss_limit_mb=4096 "$corpus" 2>&1 | tail -3)
    rm -rf "$corpus"
    echo "tools/test.sh: fuzzed the pack reader for $fuzz_seconds s without a crash"
fi
if [[ "${LOAMAP_SANITIZE:-0}" == "1" ]]; then
    ASAN_OPTIONS=detect_leaks=0 run_suite "${build}-asan" -DLOAMAP_SANITIZE=ON
fi
echo "tools/test.sh: all tests passed in $(( $(date +%s) - start )) s"
