#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The demo command: installs what is missing, builds (Release) and renders pictures into
# demo-output/. Until the preprocessor lands it renders the built-in box scene.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash tools/install-deps.sh

build="${BUILD_DIR:-build}"
out="$root/demo-output"
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" -j "$(nproc)" --target loamap-render
mkdir -p "$out"

render="$build/tools/loamap-render"
"$render" box --width 1024 --height 768 --distance 150 --pitch 35 --heading 30 -o "$out/box.png"
"$render" box --width 1024 --height 768 --distance 200 --pitch 90 --heading 0 -o "$out/box_top.png"

echo
echo "demo: pictures are in $out:"
ls -1 "$out"/*.png
