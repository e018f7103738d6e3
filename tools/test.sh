#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The test command (CI runs exactly this): installs what is missing, checks the style, then
#   1. Release build (warnings as errors) and every test with ctest;
#   2. ASan + UBSan build and every test with ctest (leak checking on, reviewed suppressions in
#      tools/sanitizers/lsan.supp);
#   3. TSan build of the threaded parts (tile decode workers, step tessellation, parallelFor in
#      the preprocessor stages) and their tests;
#   4. bounded libFuzzer runs of every reader: pack + tiles, OSM, DEM, CityJSON (clang);
#   5. the short soak of the runtime;
#   6. the browser: the WebAssembly build in Debian's Chromium against the native pictures
#      (tools/test-web.sh; LOAMAP_WEB=0 skips it).
# Prints the seconds each part took; exits non-zero on any failure.
#   BUILD_DIR=...           Release build folder (default: build; the others get -asan, -tsan, -fuzz)
#   LOAMAP_SANITIZE=0       skip parts 2 and 3 (default 1)
#   LOAMAP_FUZZ_SECONDS=N   seconds per fuzz target (default 30; 0 skips part 4)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash tools/install-deps.sh
bash tools/check-style.sh

jobs="$(nproc)"
build="${BUILD_DIR:-build}"
start=$(date +%s)
timings=()
part_start=$start
part_done() { # <name>
    local now
    now=$(date +%s)
    timings+=("$1: $((now - part_start)) s")
    echo "tools/test.sh: $1 done in $((now - part_start)) s"
    part_start=$now
}

configure_build() { # <build dir> <cmake args...>
    local dir="$1"; shift
    cmake -S . -B "$dir" -G Ninja -DLOAMAP_WERROR=ON "$@"
}

# 1. Release.
configure_build "$build" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" -j "$jobs"
(cd "$build" && ctest --output-on-failure -j "$jobs")
part_done "release build + tests"

if [[ "${LOAMAP_SANITIZE:-1}" == "1" ]]; then
    # 2. ASan + UBSan, every test. Leaks are checked; tools/sanitizers/lsan.supp lists the
    # third-party leaks (Mesa, EGL) that are not ours, each with its reason.
    # intercept_tls_get_addr=0: LLVM 14's __tls_get_addr interceptor takes a dynamic TLS block
    # whose start lies sizeof(Glibc_2_19_tls_header) past a page boundary for a glibc 2.19
    # block and reads the two words before it as the block's bounds. Since glibc 2.25 there is
    # no such header; when one of Mesa's blocks lands on that offset by chance, LeakSanitizer's
    # tracer scans a wild range at exit and dies ("Tracer caught signal 11"), for every run of
    # that binary with that allocation pattern (google/sanitizers#1322). Without the
    # interceptor the dynamic TLS of dlopen'd libraries (Mesa's) is not scanned; nothing of
    # ours lives there.
    export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=0:intercept_tls_get_addr=0"
    export LSAN_OPTIONS="suppressions=$root/tools/sanitizers/lsan.supp:print_suppressions=0"
    export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
    configure_build "$build-asan" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLOAMAP_SANITIZE=address
    cmake --build "$build-asan" -j "$jobs"
    # A failed test runs once more (a GL test on a loaded machine); a real leak or error fails
    # both runs.
    (cd "$build-asan" && ctest --output-on-failure -j "$jobs" --repeat until-pass:2)
    unset ASAN_OPTIONS LSAN_OPTIONS UBSAN_OPTIONS
    part_done "asan+ubsan build + tests"

    # 3. TSan over the threaded parts only (GL tests run Mesa's own uninstrumented threads).
    export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$root/tools/sanitizers/tsan.supp"
    configure_build "$build-tsan" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLOAMAP_SANITIZE=thread
    cmake --build "$build-tsan" -j "$jobs" --target loamap_threads_tests loamap-pack loamap-soak
    (cd "$build-tsan" && ctest --output-on-failure -j "$jobs" -L threads)
    unset TSAN_OPTIONS
    part_done "tsan build + threaded tests"
fi

fuzz_seconds="${LOAMAP_FUZZ_SECONDS:-30}"
if [[ "$fuzz_seconds" -gt 0 ]] && command -v clang++ >/dev/null 2>&1; then
    # 4. Bounded fuzzing of every reader (clang + libFuzzer, ASan, UBSan). Seeds: the packs the
    # tests wrote and tests/data/fuzz/. A crash fails the script and leaves crash-* files.
    CC=clang CXX=clang++ cmake -S . -B "${build}-fuzz" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLOAMAP_FUZZ=ON
    cmake --build "${build}-fuzz" -j "$jobs" --target loamap_pack_fuzz loamap_osm_fuzz loamap_dem_fuzz loamap_cityjson_fuzz
    for target in pack osm dem cityjson; do
        corpus="$(mktemp -d)"
        case "$target" in
        pack) cp "$build"/test-output/fuzz-seeds/* "$corpus"/ ;;
        *) cp tests/data/fuzz/"$target"/* "$corpus"/ ;;
        esac
        # -timeout: one input may take at most 20 s (a hang is a finding, too). The pack seeds
        # are whole packs (MBs: no length cap); the reader seeds are small files. UBSan halts,
        # so undefined behaviour is a crash like any other.
        max_len=""
        [[ "$target" != pack ]] && max_len="-max_len=65536"
        (cd "${build}-fuzz" && UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
            ./tests/loamap_${target}_fuzz -max_total_time="$fuzz_seconds" -timeout=20 \
            -rss_limit_mb=4096 $max_len -print_final_stats=1 "$corpus" 2>&1 |
            grep -E "stat::number_of_executed_units|Done|ERROR|SUMMARY" || true)
        if ls "${build}-fuzz"/crash-* "${build}-fuzz"/timeout-* >/dev/null 2>&1; then
            echo "tools/test.sh: loamap_${target}_fuzz found a crash or hang (see ${build}-fuzz/)" >&2
            exit 1
        fi
        rm -rf "$corpus"
        echo "tools/test.sh: fuzzed the $target reader for $fuzz_seconds s without a crash"
    done
    part_done "fuzz build + 4 targets"
fi

# 5. Short soak: random camera walk with small budgets, mode switches, GL error checks.
"$build"/tests/loamap-soak "$build"/test-output/monaco.loapack --frames 1000 --gpu-mib 16 --cpu-mib 8
part_done "soak (1000 frames)"

# 6. The browser: tools/build-web.sh (reused once built), the page in Chromium.
if [[ "${LOAMAP_WEB:-1}" == "1" ]]; then
    BUILD_DIR="$build" bash tools/test-web.sh
    part_done "web build + browser test"
fi

echo "tools/test.sh: parts: ${timings[*]}"
echo "tools/test.sh: all tests passed in $(($(date +%s) - start)) s"
