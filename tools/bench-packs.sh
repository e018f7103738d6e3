#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Pack size and time against a peer: tilemaker 2.2.0 (Debian) with its own OpenMapTiles
# example (config-openmaptiles.json + process-openmaptiles.lua, z0-14) on the same OSM files,
# measured in one run; then loamap's own codecs side by side, the frame and decode numbers of
# loamap-bench, and the sparse-extent pack time. The default inputs include a sparse extent as
# a file: four copies of the sample 50-200 km apart (loamap-tile-osm --sparse), read by both. tilemaker is installed here (a benchmark
# peer), never by tools/install-deps.sh. Prints Markdown and writes it into the bench-packs
# section of docs/benchmarks.md (tools/bench/write-section.sh); asserts nothing.
#
#   tools/bench-packs.sh [OSM.pbf ...]   (default: the bundled sample, the 23k-building
#                                         tests/data/osm/monaco.osm.pbf and the sparse copies)
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/bench/common.sh"
out="$(realpath -m "${OUT_DIR:-$build/bench-packs}")"
mkdir -p "$out"

if ! command -v tilemaker >/dev/null 2>&1; then
    echo "bench-packs: installing the peer (tilemaker)" >&2
    DEBIAN_FRONTEND=noninteractive apt-get install -y tilemaker >/dev/null
fi
examples=/usr/share/doc/tilemaker/examples
cmake --build "$build" --target loamap-pack loamap-bench loamap-inspect loamap-tile-osm >/dev/null

inputs=("$@")
if ((${#inputs[@]} == 0)); then
    inputs=(tests/data/osm/monaco-latest.osm.pbf)
    [[ -f tests/data/osm/monaco.osm.pbf ]] && inputs+=(tests/data/osm/monaco.osm.pbf)
    # Four copies, not more: tilemaker's memory grows with the extent (8.7 GB for these 4).
    "$build/tests/loamap-tile-osm" tests/data/osm/monaco-latest.osm.pbf --sparse 4 \
        "$out/monaco-latest-sparse4.osm.pbf"
    inputs+=("$out/monaco-latest-sparse4.osm.pbf")
fi

# seconds and peak RSS (MB) of a command: "S MB"
timed() { /usr/bin/time -f "%e %M" -o "$out/time.txt" "$@" >/dev/null 2>&1; awk '{printf "%s %.0f", $1, $2/1024}' "$out/time.txt"; }

report() {
    echo "| input | tilemaker MBTiles | loamap pack (prisms) | ratio | tilemaker s / MB | loamap s / MB | time ratio | mesh: draco | mesh: meshopt |"
    echo "|---|---|---|---|---|---|---|---|---|"
    for in in "${inputs[@]}"; do
        name=$(basename "$in" .osm.pbf)
        rm -f "$out/$name.mbtiles"
        (cd "$out" && cp "$examples"/config-openmaptiles.json "$examples"/process-openmaptiles.lua .)
        src=$(realpath "$in")
        tm=$(cd "$out" && timed tilemaker --input "$src" --output "$name.mbtiles" \
            --config config-openmaptiles.json --process process-openmaptiles.lua || echo "fail 0")
        lm=$(timed "$build/preprocessor/loamap-pack" "$in" -o "$out/$name.loapack" --quiet)
        "$build/preprocessor/loamap-pack" "$in" -o "$out/$name-draco.loapack" --quiet --city-geometry mesh --codec draco
        "$build/preprocessor/loamap-pack" "$in" -o "$out/$name-meshopt.loapack" --quiet --city-geometry mesh --codec meshopt
        tmb=$(stat -c %s "$out/$name.mbtiles" 2>/dev/null || echo 0)
        lmb=$(stat -c %s "$out/$name.loapack")
        awk -v n="$name" -v tmb="$tmb" -v lmb="$lmb" -v tm="$tm" -v lm="$lm" \
            -v d="$(stat -c %s "$out/$name-draco.loapack")" -v m="$(stat -c %s "$out/$name-meshopt.loapack")" 'BEGIN {
            split(tm, a, " "); split(lm, b, " ");
            printf "| %s | %d B | %d B | %.2fx | %s s / %s MB | %s s / %s MB | %.2fx | %d B | %d B |\n",
                n, tmb, lmb, tmb ? lmb / tmb : 0, a[1], a[2], b[1], b[2], a[1] ? b[1] / a[1] : 0, d, m }'
    done

    echo
    echo "What each loamap pack spends its bytes on (\`loamap-inspect --json\`: the tile blobs, the stored manifest, and each manifest section compressed alone):"
    echo
    echo "| input | tiles | manifest | FEAT | ROAD | LABL | GLYP | STRS | POIS | LMRK | the rest |"
    echo "|---|---|---|---|---|---|---|---|---|---|---|"
    for in in "${inputs[@]}"; do
        name=$(basename "$in" .osm.pbf)
        "$build/tools/loamap-inspect" "$out/$name.loapack" --json | python3 -c '
import json, sys
b = json.load(sys.stdin)["bytes"]; a = b["sections_compressed_alone"]
named = ["FEAT", "ROAD", "LABL", "GLYP", "STRS", "POIS", "LMRK"]
rest = sum(v for k, v in a.items() if k not in named)
tiles, manifest = b["tiles"], b["manifest_stored"]
print(f"| {sys.argv[1]} | {tiles} B | {manifest} B | " +
      " | ".join(f"{a.get(k, 0)} B" for k in named) + f" | {rest} B |")' "$name"
    done

    echo
    echo "Decode and first frame (loamap-bench, 1024x768, one run each):"
    echo
    for in in "${inputs[@]}"; do
        name=$(basename "$in" .osm.pbf)
        for v in "" -draco -meshopt; do
            "$build/tests/loamap-bench" "$out/$name$v.loapack" --frames 30 --look-at 0,0 --distance 1000 --pitch 45 |
                tr -d '\n' | sed -E 's/.*"renderer": "([^"]*)".*"frame_ms_median": ([0-9.]+).*"first_frame_ms": ([0-9.]+).*"tiles_decoded_per_s": ([0-9.]+).*"pack_bytes": ([0-9]+), "decode_triangles_per_s": ([0-9]+), "decode_mb_per_s": ([0-9.]+).*/- '"$name$v"': first frame \3 ms, median frame \2 ms, \4 tiles\/s, \6 triangles\/s, \7 MB\/s decoded, \5 B (\1)/'
            echo
        done
    done

    echo
    echo "Sparse extent (six copies of the sample city 50-200 km apart; with coastlines, then with an open sea):"
    echo
    echo '```json'
    "$build/tests/loamap-bench" --pack-only tests/data/osm/monaco-latest.osm.pbf --sparse-copies 6
    "$build/tests/loamap-bench" --pack-only tests/data/osm/monaco-latest.osm.pbf --sparse-copies 6 --open-sea
    echo '```'

    echo
    echo "Frame ratios in one run (median ms over an orbit, 1024x768, 700 m, pitch 45; three interleaved rounds): cross-fade / snapped, landmarks on / off."
    echo
    "$build/tests/loamap-bench" --grid-city "$out/grid.loapack"
    frame() { "$build/tests/loamap-bench" "$@" --frames 40 | tr -d '\n' | sed -E 's/.*"frame_ms_median": ([0-9.]+).*/\1/'; }
    for spec in "grid:$out/grid.loapack:1150,900" "monaco-latest:$out/monaco-latest.loapack:0,0" "monaco:$out/monaco.loapack:0,0"; do
        IFS=: read -r name pack at <<<"$spec"
        [[ -f "$pack" ]] || continue
        # Three interleaved rounds, medians: llvmpipe frame times move by +-20 % on 2 cores.
        fs=() ss=() os=()
        for round in 1 2 3; do
            fs+=("$(frame "$pack" --look-at "$at" --distance 700 --pitch 45)")
            ss+=("$(frame "$pack" --look-at "$at" --distance 700 --pitch 45 --snap)")
            os+=("$(frame "$pack" --look-at "$at" --distance 700 --pitch 45 --landmarks off)")
        done
        median() { printf '%s\n' "$@" | sort -g | sed -n 2p; }
        fade=$(median "${fs[@]}") snap=$(median "${ss[@]}") off=$(median "${os[@]}")
        awk -v n="$name" -v f="$fade" -v s="$snap" -v o="$off" 'BEGIN {
            printf "- %s: cross-fade %.1f ms, snapped %.1f ms (%.2fx); landmarks off %.1f ms (enhancement %.2fx)\n",
                n, f, s, f / s, o, f / o }'
    done
}

body="$out/bench-packs.md"
report | tee "$body"
bash "$root/tools/bench/write-section.sh" bench-packs "$body"
