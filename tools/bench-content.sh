#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The cost of map content: loamap-bench draws the same orbit over the sample twice, frames
# interleaved: labels alone, and labels with the POIs (icons and names), 24 markers and the
# attribution; prints the medians and their ratio and writes them into the bench-content
# section of docs/benchmarks.md (tools/bench/write-section.sh). Numbers, never asserts.
#   BUILD_DIR=build  PACK=<pack> (default: the sample pack the tests write)  FRAMES=60
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/bench/common.sh"
pack="${PACK:-$build/test-output/monaco.loapack}"
[[ -f "$pack" ]] || "$build"/preprocessor/loamap-pack tests/data/osm/monaco-latest.osm.pbf -o "$pack"
cmake --build "$build" --target loamap-bench >/dev/null
out="$("$build"/tests/loamap-bench "$pack" --content on --markers 24 --frames "${FRAMES:-60}" \
    --width 1024 --height 768 --distance 900 --pitch 50 2>/dev/null)"
echo "$out"
python3 - "$out" "$(basename "$pack")" >"$tmp/bench-content.md" <<'PY'
import json, sys
s = json.loads(sys.argv[1])
print(f"`loamap-bench --content on` on `{sys.argv[2]}` ({s['pois_in_pack']} POIs), "
      f"{s['width']} x {s['height']}, {s['frames']} frames of an orbit at 900 m, pitch 50:")
print()
print(f"- labels with the POIs, {s['markers']} markers and the attribution: median "
      f"{s['frame_ms_median_content']:.1f} ms; labels alone: "
      f"{s['frame_ms_median_labels_only']:.1f} ms; ratio {s['content_frame_ratio']:.3f} "
      f"(target at most 1.10)")
print(f"- label placement with the content: median {s['label_placement_ms_median_content']:.2f} ms "
      f"a frame ({s['labels_drawn_with_content']} drawn)")
PY
cat "$tmp/bench-content.md"
renderer="$(python3 -c 'import json,sys; print(json.loads(sys.argv[1])["renderer"])' "$out")"
bash tools/bench/write-section.sh bench-content "$tmp/bench-content.md" "drawn with $renderer"
