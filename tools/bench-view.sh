#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The viewer benchmark (issue 15): loamap-view --headless runs tools/bench/view-pan-zoom.script
# (10 s of pan and zoom over the sample city, then an idle minute) and reports the frame-time
# median and p95 and the frames drawn in the idle minute (must be 0). Numbers, never asserts.
#   BUILD_DIR=build  PACK=<pack> (default: the sample pack the tests write)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BUILD_DIR:-$root/build}"
pack="${PACK:-$build/test-output/monaco.loapack}"
[[ -f "$pack" ]] || "$build"/preprocessor/loamap-pack "$root"/tests/data/osm/monaco-latest.osm.pbf -o "$pack"
out="$("$build"/tools/loamap-view "$pack" --headless --script "$root"/tools/bench/view-pan-zoom.script)"
echo "$out"
python3 - "$out" <<'PY'
import json, sys
s = json.loads(sys.argv[1].split("loamap-view: ", 1)[1])
idle = s["waits"][-1]
print(f"frame time: median {s['frame_ms_median']:.1f} ms, p95 {s['frame_ms_p95']:.1f} ms "
      f"over {s['frames']} frames; idle minute: {idle['frames']} frames")
PY
