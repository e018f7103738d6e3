#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The cost of landmark enhancement: loamap-bench --ab draws the same orbit with enhancement on
# (A) and off (B), frames interleaved, on the dense synthetic grid (--grid-city: 4,608
# buildings, 60 towers), the sample and the 23k-building Monaco pack; writes the on / off ratios
# into the bench-landmarks section of docs/benchmarks.md. Numbers, never asserts.
#   BUILD_DIR=build  FRAMES=60
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/bench/common.sh"
cmake --build "$build" --target loamap-bench loamap-pack >/dev/null
"$build"/tests/loamap-bench --grid-city "$tmp/grid.loapack" 2>/dev/null
"$build"/preprocessor/loamap-pack tests/data/osm/monaco-latest.osm.pbf -o "$tmp/monaco.loapack" --quiet
"$build"/preprocessor/loamap-pack tests/data/osm/monaco.osm.pbf -o "$tmp/monaco-osrm.loapack" --quiet
{
    echo "\`loamap-bench PACK --ab '{\"landmarks\": {\"enabled\": false}}'\`, an orbit at 700 m, pitch 45,"
    echo "1024 x 768, ${FRAMES:-60} frames, enhancement on against off, interleaved:"
    echo
} >"$tmp/bench-landmarks.md"
renderer=""
for p in grid monaco monaco-osrm; do
    out="$("$build"/tests/loamap-bench "$tmp/$p.loapack" --frames "${FRAMES:-60}" --width 1024 --height 768 \
        --distance 700 --pitch 45 --ab '{"landmarks": {"enabled": false}}' 2>/dev/null)"
    echo "$out"
    python3 - "$out" "$p" >>"$tmp/bench-landmarks.md" <<'PY'
import json, sys
s = json.loads(sys.argv[1])
print(f"- `{sys.argv[2]}`: on {s['frame_ms_median_a']:.1f} ms, off {s['frame_ms_median_b']:.1f} ms, "
      f"on / off {s['frame_ms_median_a'] / s['frame_ms_median_b']:.3f} (target at most 1.10)")
PY
    renderer="$(python3 -c 'import json,sys; print(json.loads(sys.argv[1])["renderer"])' "$out")"
done
cat "$tmp/bench-landmarks.md"
bash tools/bench/write-section.sh bench-landmarks "$tmp/bench-landmarks.md" "drawn with $renderer"
