#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Stepped terrain against smooth with the city on it: the sample packed on its SRTM tile, the
# same orbit at 1,500 m (pitch 45, 1024 x 768, 10 levels) drawn smooth, stepped with the drape
# and stepped without it, alternating, three rounds; medians and the ratios go into the
# bench-terrain section of docs/benchmarks.md. Numbers, never asserts.
#   BUILD_DIR=build  FRAMES=30
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/bench/common.sh"
cmake --build "$build" --target loamap-bench loamap-pack >/dev/null
pack="$tmp/monaco-terrain.loapack"
"$build"/preprocessor/loamap-pack tests/data/osm/monaco-latest.osm.pbf --dem tests/data/dem/N43E007.hgt \
    -o "$pack" --quiet
declare -A runs=([smooth]="--terrain smooth" [stepped]="--terrain stepped" [nodrape]="--terrain stepped --drape off")
declare -A all
renderer=""
for round in 1 2 3; do
    for k in smooth stepped nodrape; do
        # shellcheck disable=SC2086
        out="$("$build"/tests/loamap-bench "$pack" --frames "${FRAMES:-30}" --width 1024 --height 768 \
            --distance 1500 --pitch 45 --levels 10 ${runs[$k]} 2>/dev/null)"
        all[$k]+="$(python3 -c 'import json,sys; print(json.loads(sys.argv[1])["frame_ms_median"])' "$out") "
        renderer="$(python3 -c 'import json,sys; print(json.loads(sys.argv[1]).get("renderer", ""))' "$out")"
    done
done
python3 - "${all[smooth]}" "${all[stepped]}" "${all[nodrape]}" >"$tmp/bench-terrain.md" <<'PY'
import statistics, sys
s, st, nd = (statistics.median(map(float, a.split())) for a in sys.argv[1:4])
print("The sample on its SRTM tile (`loamap-pack --dem N43E007.hgt`), an orbit at 1,500 m, pitch 45, "
      "1024 x 768, 10 levels, medians of three alternating rounds:")
print()
print(f"- smooth {s:.1f} ms; stepped with the drape {st:.1f} ms (ratio {st / s:.2f}, target at most 1.5); "
      f"stepped without the drape {nd:.1f} ms ({nd / s:.2f})")
PY
cat "$tmp/bench-terrain.md"
bash tools/bench/write-section.sh bench-terrain "$tmp/bench-terrain.md" "drawn with ${renderer:-llvmpipe}"
