#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Cells in windows: the finest threshold's cells of K x K copies of a city's roads and areas,
# over the whole extent (--cell-window-vertices 0) and in windows of the default budget, each
# in its own process (so each peak RSS is its own): wall time, peak RSS, windows per round,
# cell counts. Prints loamap-bench's JSON, one object per configuration, then a Markdown table,
# which it writes into the bench-cell-windows section of docs/benchmarks.md
# (tools/bench/write-section.sh). Asserts nothing.
#
#   tools/bench-cell-windows.sh [OSM.pbf] [K] [THREADS]   (default: monaco.osm.pbf, 6, 1)
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/bench/common.sh"
input="${1:-tests/data/osm/monaco.osm.pbf}"
copies="${2:-6}"
threads="${3:-1}"
cmake --build "$build" --target loamap-bench >/dev/null
body="$tmp/bench-cell-windows.md"
{
    echo "Finest cells of $copies x $copies copies of \`$input\`'s roads, areas and sea, $threads thread(s), one process per row."
    echo
    echo "| cells computed | extent (km) | linework vertices | finest level | windows per round | cells | time | peak RSS (before the cells) |"
    echo "|---|---|---|---|---|---|---|---|"
} >"$body"
for budget in 0 100000; do
    json="$("$build/tests/loamap-bench" --cell-windows "$copies" "$input" \
        --cell-window-vertices "$budget" --threads "$threads")"
    echo "$json"
    field() { tr -d '\n' <<<"$json" | sed -E "s/.*\"$1\": (\[[^]]*\]|[^,}]*).*/\1/"; }
    if [[ "$budget" == 0 ]]; then what="whole extent"; else what="windows, budget $budget"; fi
    echo "| $what | $(field extent_km | tr -d '[]' | sed 's/, / x /') | $(field linework_vertices) |" \
        "$(field finest_level) | $(field windows_per_round | tr -d '[]') | $(field cells) |" \
        "$(field seconds) s | $(field peak_rss_mib) MiB ($(field rss_before_mib) MiB) |" >>"$body"
done
echo
cat "$body"
bash "$root/tools/bench/write-section.sh" bench-cell-windows "$body"
