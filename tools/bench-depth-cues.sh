#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The cost of the depth cues: loamap-bench --ab draws the same orbit with the sun's shadows
# (A, then the contact shade alone) against no cues (B), frames interleaved, on the sample and
# the 23k-building Monaco pack, at the MapLibre comparison's view (800 x 600, 1,150 m, pitch 45)
# and a near one (1024 x 768, 700 m); writes the ratios into the bench-depth-cues section of
# docs/benchmarks.md. The orbit moves the camera every frame, so the sun's map is drawn every
# frame: the worst case (a still camera reuses it). Numbers, never asserts.
#   BUILD_DIR=build  FRAMES=30
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/bench/common.sh"
cmake --build "$build" --target loamap-bench loamap-pack >/dev/null
"$build"/preprocessor/loamap-pack tests/data/osm/monaco-latest.osm.pbf -o "$tmp/monaco.loapack" --quiet
"$build"/preprocessor/loamap-pack tests/data/osm/monaco.osm.pbf -o "$tmp/monaco-23k.loapack" --quiet
{
    echo "\`loamap-bench PACK --depth-cues CUES --ab '{\"style\": {\"depth_cues\": \"off\"}}'\`, one orbit of"
    echo "${FRAMES:-30} frames, pitch 45, cues on against off, interleaved (target at most 1.3):"
    echo
    echo "| pack | view | shadows / off | contact / off | off |"
    echo "|---|---|---|---|---|"
} >"$tmp/bench-depth-cues.md"
renderer=""
for p in monaco monaco-23k; do
    for view in "800 600 1150" "1024 768 700"; do
        read -r w h d <<<"$view"
        row="| \`$p\` | ${w}x${h}, ${d} m |"
        off=""
        for c in shadows contact; do
            out="$("$build"/tests/loamap-bench "$tmp/$p.loapack" --frames "${FRAMES:-30}" --width "$w" \
                --height "$h" --distance "$d" --pitch 45 --depth-cues "$c" \
                --ab '{"style": {"depth_cues": "off"}}' 2>/dev/null)"
            echo "$out"
            row="$row $(python3 -c 'import json,sys; s=json.loads(sys.argv[1]); a,b=s["frame_ms_median_a"],s["frame_ms_median_b"]; print("%.1f ms: %.2fx" % (a, a / b))' "$out") |"
            off="$(python3 -c 'import json,sys; print("%.1f ms" % json.loads(sys.argv[1])["frame_ms_median_b"])' "$out")"
            renderer="$(python3 -c 'import json,sys; print(json.loads(sys.argv[1])["renderer"])' "$out")"
        done
        echo "$row $off (last run) |" >>"$tmp/bench-depth-cues.md"
    done
done
cat "$tmp/bench-depth-cues.md"
bash tools/bench/write-section.sh bench-depth-cues "$tmp/bench-depth-cues.md" "drawn with $renderer"
