#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Label placement alone: loamap-bench --label-placement N places N synthetic street labels
# (360 m streets of 6-20 glyphs at random over 3 x 2 km) for 240 frames of a slow pan at
# 1920 x 1080 and prints the median and p95 CPU time a frame, for 100 and 500 candidates;
# writes the bench-labels section of docs/benchmarks.md. Numbers, never asserts.
#   BUILD_DIR=build
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/bench/common.sh"
cmake --build "$build" --target loamap-bench >/dev/null
: >"$tmp/bench-labels.md"
for n in 100 500; do
    out="$("$build"/tests/loamap-bench --label-placement "$n" 2>/dev/null | tail -1)"
    echo "$out"
    python3 - "$out" >>"$tmp/bench-labels.md" <<'PY'
import json, sys
s = json.loads(sys.argv[1])
print(f"- {s['label_candidates_in_pack']} candidates ({s['label_candidates_on_screen_max']} on "
      f"screen, {s['labels_drawn_max']} drawn): median {s['placement_ms_median']:.2f} ms a frame, "
      f"p95 {s['placement_ms_p95']:.2f} ms over {s['frames']} frames (target for 500: at most 1 ms)")
PY
done
cat "$tmp/bench-labels.md"
bash tools/bench/write-section.sh bench-labels "$tmp/bench-labels.md" "one thread"
