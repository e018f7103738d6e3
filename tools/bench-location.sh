#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The cost of the user's position: loamap-bench draws the same orbit over the sample with a car
# route, once with a location on it (the puck, the accuracy circle, the part travelled dimmed)
# and once without, frames interleaved; prints the medians and their ratio and writes them into
# the bench-location section of docs/benchmarks.md (tools/bench/write-section.sh). Numbers,
# never asserts.
#   BUILD_DIR=build  PACK=<pack> (default: the sample pack the tests write)  FRAMES=60
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/bench/common.sh"
pack="${PACK:-$build/test-output/monaco.loapack}"
[[ -f "$pack" ]] || "$build"/preprocessor/loamap-pack tests/data/osm/monaco-latest.osm.pbf -o "$pack"
cmake --build "$build" --target loamap-bench >/dev/null
out="$("$build"/tests/loamap-bench "$pack" --route-from 43.7330,7.4190 --route-to 43.7440,7.4290 \
    --location 43.7384,7.4246,90,10 --frames "${FRAMES:-60}" --width 1024 --height 768 2>/dev/null)"
echo "$out"
python3 - "$out" "$(basename "$pack")" >"$tmp/bench-location.md" <<'PY'
import json, sys
s = json.loads(sys.argv[1])
print(f"`loamap-bench` on `{sys.argv[2]}`, {s['width']} x {s['height']}, {s['frames']} frames of "
      f"an orbit, a {s['route_length_m']:.0f} m car route with its corridor:")
print()
print(f"- with the location: median {s['frame_ms_median_location']:.1f} ms; without: "
      f"{s['frame_ms_median_no_location']:.1f} ms; ratio {s['location_frame_ratio']:.3f} "
      f"(target at most 1.10)")
PY
cat "$tmp/bench-location.md"
renderer="$(python3 -c 'import json,sys; print(json.loads(sys.argv[1])["renderer"])' "$out")"
bash tools/bench/write-section.sh bench-location "$tmp/bench-location.md" "drawn with $renderer"
