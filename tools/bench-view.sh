#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The viewer benchmark: loamap-view --headless runs tools/bench/view-pan-zoom.script (10 s of
# pan and zoom over the sample city, then an idle minute) and reports the frame-time median and
# p95 and the frames drawn in the idle minute (must be 0). Prints the viewer's stats and a
# Markdown summary, which it writes into the bench-view section of docs/benchmarks.md
# (tools/bench/write-section.sh). Numbers, never asserts.
#   BUILD_DIR=build  PACK=<pack> (default: the sample pack the tests write)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BUILD_DIR:-$root/build}"
pack="${PACK:-$build/test-output/monaco.loapack}"
[[ -f "$pack" ]] || "$build"/preprocessor/loamap-pack "$root"/tests/data/osm/monaco-latest.osm.pbf -o "$pack"
out="$("$build"/tools/loamap-view "$pack" --headless --script "$root"/tools/bench/view-pan-zoom.script)"
echo "$out"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
python3 - "$out" "$(basename "$pack")" >"$tmp/bench-view.md" <<'PY'
import json, sys
s = json.loads(sys.argv[1].split("loamap-view: ", 1)[1])
idle = s["waits"][-1]
print(f"`loamap-view --headless` on `{sys.argv[2]}` runs `tools/bench/view-pan-zoom.script` "
      "at 1024 x 768 (10 s of drags, wheel zooms, a turn and a tilt, then an idle minute).")
print()
print(f"- frame time: median {s['frame_ms_median']:.1f} ms, p95 {s['frame_ms_p95']:.1f} ms "
      f"over {s['frames']} frames (up to glFinish)")
print(f"- idle minute: {idle['frames']} frames")
PY
cat "$tmp/bench-view.md"
bash "$root/tools/bench/write-section.sh" bench-view "$tmp/bench-view.md"
