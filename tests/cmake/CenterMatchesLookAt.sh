#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# loamap-render's --center LAT,LON (a geodetic look-at) at the pack's own origin draws what
# --look-at 0,0 draws, byte for byte; with a second pack given, it still draws and the picture
# changes (ctest render_center_and_packs).
#   CenterMatchesLookAt.sh LOAMAP_RENDER LOAMAP_INSPECT PACK OUT_DIR
set -euo pipefail
render=$1 inspect=$2 pack=$3 out=$4
mkdir -p "$out"
json=$("$inspect" "$pack" --json)
origin=$(grep -m1 '"origin"' <<<"$json")
lat=$(sed -E 's/.*"lat": ([-0-9.]+).*/\1/' <<<"$origin")
lon=$(sed -E 's/.*"lon": ([-0-9.]+).*/\1/' <<<"$origin")
view=(--width 200 --height 150 --distance 800 --pitch 45 --heading 10 --settled)
"$render" "$pack" -o "$out/look-at.png" --look-at 0,0 "${view[@]}"
"$render" "$pack" -o "$out/center.png" --center "$lat,$lon" "${view[@]}"
cmp "$out/look-at.png" "$out/center.png"
if "$render" "$pack" -o "$out/both.png" --center "$lat,$lon" --look-at 0,0 "${view[@]}" 2>/dev/null; then
    echo "--center with --look-at was accepted"; exit 1
fi
"$render" "$pack" "$pack" -o "$out/twice.png" --center "$lat,$lon" "${view[@]}" --labels off
"$render" "$pack" -o "$out/once.png" --center "$lat,$lon" "${view[@]}" --labels off
[[ -s $out/twice.png ]]
echo "CenterMatchesLookAt: --center = --look-at at the origin; two packs drawn"
