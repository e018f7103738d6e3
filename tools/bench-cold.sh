#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Time to the first picture: loamap-bench --cold opens a pack, makes a renderer and draws until
# a frame is complete (every needed tile decoded and drawn), five times each, for the sample and
# for the 23k-building Monaco volume pack; writes the bench-cold section of docs/benchmarks.md
# (tools/bench/write-section.sh). The GL context is made before (an app owns it). Numbers, never
# asserts.   BUILD_DIR=build  RUNS=5
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/bench/common.sh"
cmake --build "$build" --target loamap-bench loamap-pack >/dev/null
sample="$build/test-output/monaco.loapack"
[[ -f "$sample" ]] || "$build"/preprocessor/loamap-pack tests/data/osm/monaco-latest.osm.pbf -o "$sample" --quiet
big="$tmp/monaco-osrm.loapack"
"$build"/preprocessor/loamap-pack tests/data/osm/monaco.osm.pbf -o "$big" --quiet
: >"$tmp/bench-cold.md"
echo "\`loamap-bench PACK --cold ${RUNS:-5}\` at 1024 x 768, the default view (the whole pack):" >>"$tmp/bench-cold.md"
echo >>"$tmp/bench-cold.md"
renderer=""
for p in "$sample" "$big"; do
    out="$("$build"/tests/loamap-bench "$p" --cold "${RUNS:-5}" --width 1024 --height 768 2>/dev/null)"
    echo "$out"
    python3 - "$out" "$(basename "$p")" "$(stat -c %s "$p")" >>"$tmp/bench-cold.md" <<'PY'
import json, sys
s = json.loads(sys.argv[1])
print(f"- `{sys.argv[2]}` ({int(sys.argv[3]) / 1e6:.1f} MB): first picture in "
      f"{s['first_picture_ms_first']:.0f} ms on the first run, median {s['first_picture_ms_median']:.0f} ms "
      f"(open {s['open_ms_median']:.1f} ms, renderer {s['create_ms_median']:.1f} ms, "
      f"{s['frames_to_complete_median']:.0f} frames, {s['tiles_drawn']} tiles); target for the "
      f"sample at most 300 ms")
PY
    renderer="$(python3 -c 'import json,sys; print(json.loads(sys.argv[1])["renderer"])' "$out")"
done
cat "$tmp/bench-cold.md"
bash tools/bench/write-section.sh bench-cold "$tmp/bench-cold.md" "drawn with $renderer"
