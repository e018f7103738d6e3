#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# loamap's web page against a MapLibre GL JS page of the same city, in the same browser and
# backend (Debian's Chromium, ANGLE on the system's OpenGL), the same canvas and camera, frames
# of one orbit each, rounds alternating: tools/bench-maplibre.sh with loamap's side in the
# browser (SIDE=web). Writes the bench-web section of docs/benchmarks.md, and the sizes of
# loamap.js + loamap.wasm against MapLibre GL JS's bundle. Numbers, never asserts.
#   BUILD_DIR=build  FRAMES=60  DISTANCES="500 1150 3300 8000"  ROUNDS=2
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
SIDE=web bash "$here/bench-maplibre.sh"
