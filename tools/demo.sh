#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The demo command: installs what is missing, builds (Release), packs the bundled sample city
# (Monaco, © OpenStreetMap contributors, ODbL) and renders it into demo-output/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash tools/install-deps.sh

build="${BUILD_DIR:-build}"
out="$root/demo-output"
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" -j "$(nproc)" --target loamap-pack loamap-render loamap-inspect loamap-view
mkdir -p "$out"

pack="$out/monaco.loapack"
"$build/preprocessor/loamap-pack" tests/data/osm/monaco-latest.osm.pbf -o "$pack" --report "$out/monaco-report.json"
"$build/tools/loamap-inspect" "$pack" --verify

render="$build/tools/loamap-render"
loas=$("$build/tools/loamap-inspect" "$pack" --json | grep -c '"index"')
# 1. One overview per level of abstraction (LOA0 = the buildings themselves); none left over
#    from a pack that had more.
rm -f "$out"/monaco_loa[0-9]*.png
for ((k = 0; k < loas; k++)); do
    "$render" "$pack" --loa "$k" --width 1280 --height 960 --pitch 55 --heading 20 -o "$out/monaco_loa$k.png"
done
# 2. Multi-scale views: the LOA follows the camera distance; both transition modes.
for mode in alpha vertical; do
    "$render" "$pack" --look-at 0,0 --distance 300 --pitch 35 --heading 20 --transition $mode -o "$out/monaco_close_$mode.png"
    "$render" "$pack" --look-at 0,0 --distance 1000 --pitch 45 --heading 20 --transition $mode -o "$out/monaco_mid_$mode.png"
    "$render" "$pack" --look-at 0,0 --distance 3500 --pitch 55 --heading 20 --transition $mode -o "$out/monaco_far_$mode.png"
done
# 3. The id buffer of the mid view (RGB = feature id, as in loamap-inspect --json).
"$render" "$pack" --look-at 0,0 --distance 1000 --pitch 45 --heading 20 -o "$out/monaco_mid_alpha.png" --ids "$out/monaco_mid_ids.png"
# 4. Non-linear views side by side: perspective | bird's-eye | pedestrian, with (top) and
#    without (bottom) landmark enhancement.
"$render" "$pack" --look-at 0,0 --distance 900 --pitch 35 --heading 20 --width 480 --height 360 --sheet -o "$out/monaco_views.png"
"$render" "$pack" --look-at 0,0 --distance 700 --pitch 12 --heading 20 --width 480 --height 360 --sheet -o "$out/monaco_views_street.png"
"$render" "$pack" --look-at 0,0 --distance 400 --pitch 85 --heading 20 --width 480 --height 360 --sheet -o "$out/monaco_views_above.png"
# 5. A short fly-through: an orbit in 12 frames.
mkdir -p "$out/orbit"
"$render" "$pack" --look-at 0,0 --distance 900 --pitch 45 --path orbit --frames 12 --width 640 --height 480 -o "$out/orbit/frame.png"
# 6. Terrain: the sample city on its SRTM terrain, and Montserrat (Catalonia) as stepped
#    isocontours in every style, plus a smooth/stepped lens.
"$build/preprocessor/loamap-pack" tests/data/osm/monaco-latest.osm.pbf --dem tests/data/dem/N43E007.hgt \
    -o "$out/monaco_terrain.loapack" --quiet
"$render" "$out/monaco_terrain.loapack" --look-at 0,0 --distance 2500 --pitch 35 --heading 340 --terrain stepped \
    --levels 12 --terrain-style tinted -o "$out/monaco_terrain_stepped.png"
"$build/preprocessor/loamap-pack" --dem tests/data/dem/N41E001.hgt --bbox 1.70,41.50,1.95,41.70 \
    --terrain-spacing 90 -o "$out/montserrat.loapack" --quiet
for style in shaded hypsometric tinted tanaka; do
    "$render" "$out/montserrat.loapack" --pitch 45 --heading 20 --terrain stepped --levels 15 \
        --terrain-style $style -o "$out/montserrat_$style.png"
done
"$render" "$out/montserrat.loapack" --pitch 45 --heading 20 --terrain stepped --levels 20 --terrain-style hypsometric \
    --lens 0,0,4000 -o "$out/montserrat_lens.png"
"$render" box --width 640 --height 480 -o "$out/box.png"
# 7. The tallest landmark flying out from d_start / 2 to past its d_end: it keeps its size on
#    screen over its whole interval while the city around it generalizes and shrinks.
mkdir -p "$out/landmark_flyout"
"$render" "$pack" --path landmark --frames 8 --pitch 20 --heading 200 --width 480 --height 360 \
    -o "$out/landmark_flyout/frame.png"
# 8. Navigation focus: a car route across the city from far away, drawn over every LOA, with
#    its corridor (LOA0 buildings along the route amid the blocks) and without; an external
#    router's GeoJSON line in the bird's-eye view; a camera lens (detail around the look-at)
#    and LOA distances from the focus; the route on the stepped terrain.
route="--route-from 43.7330,7.4190 --route-to 43.7440,7.4290"
"$render" "$pack" $route --route-json "$out/monaco_route.json" --distance 3500 --pitch 55 --heading 20 \
    --width 1280 --height 960 -o "$out/monaco_route_far.png"
"$render" "$pack" $route --corridor off --distance 3500 --pitch 55 --heading 20 --width 1280 --height 960 \
    -o "$out/monaco_route_far_no_corridor.png"
#    The same route as a wayfinding choreme (legs at multiples of 45 degrees between its turns),
#    which it becomes from where the blocks take over; its corners and legs in the JSON.
"$render" "$pack" $route --choremes on --route-json "$out/monaco_route_choreme.json" --distance 3500 \
    --pitch 55 --heading 20 --width 1280 --height 960 -o "$out/monaco_route_choreme.png"
"$render" "$pack" --route examples/monaco-route.geojson --look-at -200,-150 --distance 1200 --pitch 35 \
    --heading 20 --view birdseye -o "$out/monaco_route_birdseye.png"
"$render" "$pack" --look-at -200,-150 --distance 1800 --pitch 40 --heading 20 --camera-lens 250 --lens-soft 60 \
    -o "$out/monaco_camera_lens.png"
"$render" "$pack" --look-at -200,-150 --distance 2500 --pitch 25 --heading 20 --lod-reference focus \
    -o "$out/monaco_focus_distance.png"
"$render" "$out/monaco_terrain.loapack" $route --look-at -300,-200 --distance 1500 --pitch 35 --heading 20 \
    --terrain stepped --levels 12 -o "$out/monaco_terrain_route.png"
# 9. Names on the map: street names along their streets, landmark, place, water and POI names,
#    in the three views (and the labels drawn as JSON).
for v in perspective birdseye pedestrian; do
    "$render" "$pack" --look-at 0,0 --distance 900 --pitch 40 --heading 20 --view $v --width 1280 --height 960 \
        --labels on --labels-json "$out/monaco_labels_$v.json" -o "$out/monaco_labels_$v.png"
done
#    Points of interest with their icons, an app's marker, the night style; the attribution
#    sits in the corner of every picture.
"$render" "$pack" --look-at 0,0 --distance 800 --pitch 50 --heading 20 --width 1280 --height 960 \
    --marker 43.7384,7.4246 --marker-text "Meet here" -o "$out/monaco_content.png"
"$render" "$pack" --look-at 0,0 --distance 900 --pitch 45 --heading 20 --width 1280 --height 960 \
    --style night -o "$out/monaco_night.png"
#    Depth cues: the sun's shadows (and the contact shade), the contact shade alone (the
#    low-end fallback) and none, in the city and on the hills of the terrain pack.
for c in shadows contact off; do
    "$render" "$pack" --look-at 150,250 --distance 600 --pitch 45 --heading 20 --width 1280 --height 960 \
        --depth-cues $c -o "$out/monaco_depth_cues_$c.png"
done
"$render" "$out/monaco_terrain.loapack" --look-at -300,-200 --distance 2500 --pitch 40 --heading 20 \
    --depth-cues shadows -o "$out/monaco_terrain_shadows.png"
# 10. The kiosk viewer, scripted and headless: pan, zoom, turn, the three views, home, a pick
#     (each shot: NAME.png with the HUD, NAME-ids.png, NAME.json with the view and the pick).
#     On a machine with a display, `build/tools/loamap-view demo-output/monaco.loapack --hud`
#     opens the interactive window; `--kiosk --idle-tour 30` is the kiosk.
"$build"/tools/loamap-view "$pack" --headless --hud --script examples/kiosk-session.script \
    --dump "$out/viewer_session" --stats "$out/viewer_session/stats.json"
# 11. A 3D city model as input (CityJSON LoD2, Stadt Zürich): its tallest landmark with its own
#     roofs and parts, and the same building as its extruded footprint (--model-geometry none).
for g in landmarks none; do
    "$build/preprocessor/loamap-pack" tests/data/cityjson/zurich_subset_lod2.json -o "$out/zurich_$g.loapack" \
        --model-geometry "$g" --labels off >/dev/null
    "$render" "$out/zurich_$g.loapack" --look-at -2570.9,-908.4 --distance 160 --pitch 40 --heading 120 \
        --landmarks off --width 640 --height 480 -o "$out/zurich_landmark_$g.png"
done

# 12. Navigation: a drive and a walk across the city, each replayed from a GPX that this script
#     writes from the route with GPS-like noise (a point a second, +-5 m), course up in the
#     viewer (each shot: the puck, the route travelled dimmed, the next maneuver in the HUD).
for mode in drive walk; do
    walk=""; speed=12
    [[ $mode == walk ]] && walk="--walk" && speed=1.4
    "$render" "$pack" $route $walk --route-json "$out/monaco_${mode}_route.json" --width 64 --height 48 \
        -o "$out/monaco_${mode}_route.png" >/dev/null 2>&1
    python3 - "$out/monaco_${mode}_route.json" "$("$build"/tools/loamap-inspect "$pack" --json)" "$speed" \
        >"$out/monaco_$mode.gpx" <<'PY'
import json, math, random, sys
route = json.load(open(sys.argv[1]))["points_m"]
origin = json.loads(sys.argv[2])["origin"]
speed = float(sys.argv[3])
random.seed(7)
def at(d):  # the point d metres along the route
    for (x0, y0), (x1, y1) in zip(route, route[1:]):
        l = math.hypot(x1 - x0, y1 - y0)
        if d <= l:
            t = d / l if l > 0 else 0.0
            return x0 + t * (x1 - x0), y0 + t * (y1 - y0)
        d -= l
    return route[-1]
length = sum(math.hypot(b[0] - a[0], b[1] - a[1]) for a, b in zip(route, route[1:]))
print('<?xml version="1.0"?>\n<gpx version="1.1" creator="loamap demo"><trk><trkseg>')
for t in range(int(length / speed) + 1):
    x, y = at(speed * t)
    x += random.uniform(-5, 5); y += random.uniform(-5, 5)
    lat = origin["lat"] + y / 111320.0
    lon = origin["lon"] + x / (111320.0 * math.cos(math.radians(origin["lat"])))
    print(f'<trkpt lat="{lat:.7f}" lon="{lon:.7f}"><time>2026-01-01T{t // 3600:02d}:{t // 60 % 60:02d}:{t % 60:02d}Z</time></trkpt>')
print('</trkseg></trk></gpx>')
PY
    printf 'size 640 480\nfollow course-up\nwait 2000\nshot %s_1\nwait 4000\nshot %s_2\nwait 4000\nshot %s_3\n' \
        $mode $mode $mode >"$out/monaco_$mode.script"
    "$build"/tools/loamap-view "$pack" --headless --hud $route $walk --trace "$out/monaco_$mode.gpx" \
        --trace-speed 6 --distance 400 --pitch 55 --script "$out/monaco_$mode.script" \
        --dump "$out/viewer_$mode" >/dev/null
done
# 13. The browser: the same runtime as WebAssembly (tools/build-web.sh) in Chromium, each camera
#     beside its native picture (web_NAME_native.png, web_NAME_browser.png; docs/web.md).
if command -v chromium >/dev/null 2>&1; then
    BUILD_DIR="$build" bash tools/test-web.sh >"$out/web_test.jsonl"
    for n in perspective birdseye stepped; do
        cp "build-web/native/$n.png" "$out/web_${n}_native.png"
        cp "$build/test-output/web/$n-web.png" "$out/web_${n}_browser.png"
    done
else
    echo "demo: Chromium is not installed, so no browser pictures (tools/test-web.sh installs it)"
fi
echo
echo "demo: the pack, its report and the pictures are in $out:"
ls -1 "$out"
echo "Map data © OpenStreetMap contributors, ODbL 1.0; Zürich LoD2: Stadt Zürich (tests/data/ATTRIBUTION)."
