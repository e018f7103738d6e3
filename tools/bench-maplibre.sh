#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# A frame against MapLibre GL JS: the same dense district of the 23k-building Monaco extract
# (tests/data/osm/monaco.osm.pbf), drawn by MapLibre GL JS (npm maplibre-gl, pinned) from
# tilemaker's OpenMapTiles tiles in Debian's Chromium (through ANGLE on the system's OpenGL,
# llvmpipe here; puppeteer-core drives it and downloads no browser) and by loamap-bench from its
# pack, at the same camera (800 x 600, pitch 45, vertical field of view 45 degrees; MapLibre's
# zoom is the one whose camera stands at that distance), one orbit each, alternating, at each
# distance. Both wait for each frame to finish (glFinish; a one-pixel read back in the page).
# Neither draws labels. Writes the bench-maplibre section of docs/benchmarks.md. Numbers, never
# asserts. Installs chromium, nodejs, npm and tilemaker where they are missing (Debian).
#   BUILD_DIR=build  FRAMES=60  DISTANCES="500 1150 3300 8000"  ROUNDS=2
#   SIDE=web: loamap's side is its web page (examples/web, tools/build-web.sh) in the same
#   browser instead of loamap-bench, and the section is bench-web (tools/bench-web.sh);
#   WEB_QUERY="&far_versions=off": more of the page's URL parameters (docs/web.md).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/bench/common.sh"
frames="${FRAMES:-60}"
rounds="${ROUNDS:-2}"
distances="${DISTANCES:-500 1150 3300 8000}"
lat=43.7396 lon=7.4262 heading=20 pitch=45 fov=45 width=800 height=600 # Monte-Carlo
for tool in chromium:chromium node:nodejs npm:npm tilemaker:tilemaker; do
    command -v "${tool%%:*}" >/dev/null 2>&1 && continue
    echo "bench-maplibre: installing ${tool#*:}" >&2
    DEBIAN_FRONTEND=noninteractive apt-get install -y "${tool#*:}" >/dev/null
done
cmake --build "$build" --target loamap-pack loamap-bench loamap-inspect >/dev/null
work="$build/bench-maplibre"
www="$work/www"
mkdir -p "$work" "$www/maplibre"
if [[ ! -d "$work/node_modules/maplibre-gl" || ! -d "$work/node_modules/puppeteer-core" ]]; then
    (cd "$work" && PUPPETEER_SKIP_DOWNLOAD=1 npm install --no-audit --no-fund --silent \
        --no-save puppeteer-core@26.3.0 maplibre-gl@6.22.0 >/dev/null)
fi
cp "$work"/node_modules/maplibre-gl/dist/*.mjs "$work"/node_modules/maplibre-gl/dist/*.css \
    "$www/maplibre/"
cp "$root/tools/bench/maplibre/page.html" "$www/index.html"
cp "$root/tools/bench/maplibre/run.mjs" "$work/"
side="${SIDE:-native}"
# The peer's tiles: tilemaker with its own OpenMapTiles example, unpacked for a static server.
input="$root/tests/data/osm/monaco.osm.pbf"
examples=/usr/share/doc/tilemaker/examples
if [[ ! -f "$work/monaco.mbtiles" ]]; then
    cp "$examples/config-openmaptiles.json" "$examples/process-openmaptiles.lua" "$work/"
    (cd "$work" && tilemaker --input "$input" --output monaco.mbtiles \
        --config config-openmaptiles.json --process process-openmaptiles.lua >/dev/null 2>&1)
fi
rm -rf "$www/tiles"
python3 - "$work/monaco.mbtiles" "$www/tiles" <<'PY'
import gzip, os, sqlite3, sys
db = sqlite3.connect(sys.argv[1])
for z, x, y, data in db.execute("select zoom_level, tile_column, tile_row, tile_data from tiles"):
    y = (1 << z) - 1 - y  # TMS rows to XYZ
    os.makedirs(f"{sys.argv[2]}/{z}/{x}", exist_ok=True)
    with open(f"{sys.argv[2]}/{z}/{x}/{y}.pbf", "wb") as f:
        f.write(gzip.decompress(data) if data[:2] == b"\x1f\x8b" else data)
PY
pack="$work/monaco.loapack"
"$build/preprocessor/loamap-pack" "$input" -o "$pack" --quiet
if [[ "$side" == web ]]; then # the page, its module and the pack beside MapLibre's
    bash "$root/tools/build-web.sh" >&2
    mkdir -p "$www/loamap"
    cp "$root"/build-web/site/{index.html,loamap-web.js,loamap.js,loamap.wasm} "$www/loamap/"
    cp "$pack" "$www/loamap/monaco.loapack"
fi
# The look-at in the pack's local metres (a tangent plane at its origin: metres off at most).
read -r x y < <("$build/tools/loamap-inspect" "$pack" --json | python3 -c "
import json, math, sys
o = json.load(sys.stdin)['origin']
a, f = 6378137.0, 1 / 298.257223563
e2 = f * (2 - f)
p = math.radians(o['lat'])
n = a / math.sqrt(1 - e2 * math.sin(p) ** 2)
m = a * (1 - e2) / (1 - e2 * math.sin(p) ** 2) ** 1.5
print(f\"{math.radians($lon - o['lon']) * n * math.cos(p):.1f} {math.radians($lat - o['lat']) * m:.1f}\")")
port=$((20000 + RANDOM % 20000))
python3 -m http.server "$port" --bind 127.0.0.1 --directory "$www" >/dev/null 2>&1 &
server=$!
trap 'kill $server 2>/dev/null; rm -rf "$tmp"' EXIT
for _ in $(seq 50); do
    curl -s -o /dev/null "http://127.0.0.1:$port/index.html" 2>/dev/null && break
    python3 -c "import urllib.request; urllib.request.urlopen('http://127.0.0.1:$port/index.html')" \
        2>/dev/null && break
    sleep 0.2
done
{
    echo "The 23k-building Monaco extract, the Monte-Carlo district ($lat, $lon) seen at pitch $pitch,"
    echo "heading $heading, $width x $height, vertical field of view $fov degrees, one orbit of"
    echo "$frames frames each, $rounds alternating rounds (median of the rounds' medians). MapLibre GL"
    echo "JS 6.22 in Chromium draws tilemaker's tiles (every building extruded, roads, water, land"
    if [[ "$side" == web ]]; then
        echo "use; no labels); loamap's web page (WebAssembly, WebGL 2) draws the pack in the same"
        echo "browser (no labels)."
    else
        echo "use; no labels); loamap-bench draws the pack (no labels)."
    fi
    echo
    echo "| distance | MapLibre zoom | MapLibre ms | loamap ms | loamap / MapLibre |"
    echo "|---|---|---|---|---|"
} >"$tmp/bench-maplibre.md"
renderer=""
for d in $distances; do
    zoom=$(python3 -c "import math; print(round(math.log2(40075016.686 * math.cos(math.radians($lat)) * ($height / 2) / (math.tan(math.radians($fov / 2)) * 512 * $d)), 4))")
    ml=() lm=()
    for r in $(seq "$rounds"); do
        out=$(node "$work/run.mjs" \
            "http://127.0.0.1:$port/index.html?lat=$lat&lon=$lon&zoom=$zoom&pitch=$pitch&bearing=$heading&fov=$fov" \
            "$frames" "$width" "$height" "$work/maplibre-$d.png")
        echo "maplibre $d m: $out" >&2
        ml+=("$(python3 -c "import json, sys; print(json.loads(sys.argv[1])['median_ms'])" "$out")")
        renderer=$(python3 -c "import json, sys; print(json.loads(sys.argv[1])['renderer'])" "$out")
        if [[ "$side" == web ]]; then
            out=$(node "$work/run.mjs" \
                "http://127.0.0.1:$port/loamap/index.html?pack=monaco.loapack&labels=off&width=$width&height=$height${WEB_QUERY:-}" \
                "$frames" "$width" "$height" "$work/loamap-web-$d.png" "$x,$y" "$d" "$pitch" "$heading")
            echo "loamap (web) $d m: $out" >&2
            lm+=("$(python3 -c "import json, sys; print(json.loads(sys.argv[1])['median_ms'])" "$out")")
        else
            out=$("$build/tests/loamap-bench" "$pack" --frames "$frames" --look-at "$x,$y" \
                --distance "$d" --pitch "$pitch" --heading "$heading" --width "$width" \
                --height "$height" --labels off --pois off)
            echo "loamap $d m: $(echo "$out" | tr -d '\n' | cut -c1-200)" >&2
            lm+=("$(echo "$out" | python3 -c "import json, sys; print(json.load(sys.stdin)['frame_ms_median'])")")
        fi
    done
    python3 - "$d" "$zoom" "${ml[*]}" "${lm[*]}" >>"$tmp/bench-maplibre.md" <<'PY'
import statistics, sys
d, zoom, ml, lm = sys.argv[1], sys.argv[2], sys.argv[3].split(), sys.argv[4].split()
m, l = statistics.median(map(float, ml)), statistics.median(map(float, lm))
print(f"| {d} m | {zoom} | {m:.1f} | {l:.1f} | {l / m:.2f}x |")
PY
done
echo >>"$tmp/bench-maplibre.md"
echo "MapLibre drew with: $renderer." >>"$tmp/bench-maplibre.md"
section=bench-maplibre
if [[ "$side" == web ]]; then
    section=bench-web
    {
        echo
        echo "Download sizes (bytes; gzip -9):"
        echo
        echo "| file | raw | gzip |"
        echo "|---|---|---|"
        for f in "$www"/loamap/loamap.wasm "$www"/loamap/loamap.js "$www"/loamap/loamap-web.js \
            "$work"/node_modules/maplibre-gl/dist/maplibre-gl{,-shared,-worker}.mjs; do
            echo "| \`$(basename "$f")\` | $(stat -c %s "$f") | $(gzip -9 -c "$f" | wc -c) |"
        done
    } >>"$tmp/bench-maplibre.md"
fi
cat "$tmp/bench-maplibre.md"
bash "$root/tools/bench/write-section.sh" "$section" "$tmp/bench-maplibre.md"
