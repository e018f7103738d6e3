#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Cells in windows (issue 16): the finest threshold's cells of K x K copies of a city's roads
# and areas, over the whole extent (--cell-window-vertices 0) and in windows of the default
# budget, each in its own process (so each peak RSS is its own): wall time, peak RSS, windows
# per level, cell counts. One JSON object per line. Asserts nothing.
#
#   tools/bench-cell-windows.sh [OSM.pbf] [K] [THREADS]   (default: monaco.osm.pbf, 6, 1)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
build="$(realpath -m "${BUILD_DIR:-build}")"
input="${1:-tests/data/osm/monaco.osm.pbf}"
copies="${2:-6}"
threads="${3:-1}"
cmake --build "$build" --target loamap-bench >/dev/null
for budget in 0 100000; do
    "$build/tests/loamap-bench" --cell-windows "$copies" "$input" \
        --cell-window-vertices "$budget" --threads "$threads"
done
