#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The thesis' Table 5.2 reproduced: loamap-bench --iso-table draws stepped terrain of the
# bundled SRTM tile N41E001 at 64², 128² and 256² samples with 5, 10, 15 and 20 steps, 1024 x
# 768, over an orbit, and prints the fps table; writes the bench-iso section of
# docs/benchmarks.md. Numbers, never asserts.   BUILD_DIR=build  FRAMES=30
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/bench/common.sh"
cmake --build "$build" --target loamap-bench >/dev/null
out="$("$build"/tests/loamap-bench --iso-table "${FRAMES:-30}" 2>/dev/null)"
echo "$out"
{
    echo "\`loamap-bench --iso-table ${FRAMES:-30}\`: stepped terrain (no city), frames per second"
    echo "(median frame over an orbit at 1024 x 768; the whole grid drawn, pixel error 0.25):"
    echo
    echo "$out" | sed -n '/^|/p'
    echo
    echo "The thesis (Table 5.2) gives 1.87 fps for 256² samples and 20 steps on a GeForce 9800 GT."
} >"$tmp/bench-iso.md"
renderer="$(echo "$out" | sed -n 's/^renderer: //p')"
bash tools/bench/write-section.sh bench-iso "$tmp/bench-iso.md" "drawn with $renderer"
