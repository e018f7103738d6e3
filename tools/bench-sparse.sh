#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Cost follows the buildings, not the extent: loamap-bench --archipelago cuts the 23k-building
# Monaco extract into about 300 pieces, sets each on an island of its own (a coastline ring) and
# scatters them over 30 to 1,000 km; pack time per building against the city's, one run; writes
# the bench-sparse section of docs/benchmarks.md. Numbers, never asserts.   BUILD_DIR=build
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/bench/common.sh"
cmake --build "$build" --target loamap-bench >/dev/null
out="$("$build"/tests/loamap-bench --pack-only tests/data/osm/monaco.osm.pbf --archipelago 300 2>/dev/null)"
echo "$out"
python3 - "$out" >"$tmp/bench-sparse.md" <<'PY'
import json, sys
rows = [json.loads(l) for l in sys.argv[1].splitlines() if l.strip()]
city = rows[0]
print(f"`loamap-bench --pack-only tests/data/osm/monaco.osm.pbf --archipelago 300`: the city "
      f"({city['buildings']:,} buildings) packs in {city['pack_s']:.2f} s ({city['ms_per_building']:.4f} ms "
      f"a building); its pieces on {rows[1]['islands']} islands, one thread:")
print()
print("| extent | islands' share of the area | pack | per building | against the city |")
print("|---|---|---|---|---|")
for r in rows[1:]:
    print(f"| {r['extent_km']:.0f} km × {r['extent_km'] / 3:.0f} km | {100 * r['land_share']:.1f} % | "
          f"{r['pack_s']:.2f} s | {r['ms_per_building']:.4f} ms | {r['ratio_to_city']:.2f}× |")
PY
cat "$tmp/bench-sparse.md"
bash tools/bench/write-section.sh bench-sparse "$tmp/bench-sparse.md" "one thread"
