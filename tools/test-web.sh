#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The browser test (docs/web.md): builds the web runtime (tools/build-web.sh, reused when
# built), renders the same cameras natively (loamap-render: perspective, bird's-eye, stepped
# terrain), serves build-web/site on 127.0.0.1 and drives the page in Debian's Chromium through
# puppeteer-core (npm, pinned; it downloads no browser): the canvas against the native picture
# within a stated tolerance, a click against the native id pass, no page, console or WebGL
# error through a scripted session of gestures (tests/web/web-test.mjs).
#   BUILD_DIR=build  WEB_BUILD_DIR=build-web
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
build="$(realpath -m "${BUILD_DIR:-build}")"
web="$(realpath -m "${WEB_BUILD_DIR:-build-web}")"
export DEBIAN_FRONTEND=noninteractive
SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
# Chromium from Debian; Node.js and npm only when the machine has no node of its own (some
# images ship one, and Debian's npm would not sit beside it).
need=()
command -v chromium >/dev/null 2>&1 || need+=(chromium)
command -v node >/dev/null 2>&1 && command -v npm >/dev/null 2>&1 || need+=(nodejs npm)
if ((${#need[@]})); then
    echo "test-web: installing ${need[*]}" >&2
    $SUDO apt-get update -qq
    $SUDO apt-get install -y -qq "${need[@]}" >/dev/null
fi
WEB_BUILD_DIR="$web" SAMPLE_PACK="${SAMPLE_PACK:-$build/test-output/monaco.loapack}" bash tools/build-web.sh
cmake --build "$build" --target loamap-render loamap-pack >/dev/null
if [[ ! -d "$web/node_modules/puppeteer-core" ]]; then
    (cd "$web" && PUPPETEER_SKIP_DOWNLOAD=1 npm install --silent --no-audit --no-fund \
        --prefix "$web" puppeteer-core@26.3.0 >/dev/null)
fi
site="$web/site" native="$web/native" out="$build/test-output/web"
mkdir -p "$native" "$out"
if [[ ! -f "$site/monaco_terrain.loapack" ]]; then
    "$build"/preprocessor/loamap-pack tests/data/osm/monaco-latest.osm.pbf --dem tests/data/dem/N43E007.hgt \
        -o "$site/monaco_terrain.loapack" --quiet
fi
W=480 H=360
cases='[]'
add() { # name pack view terrain look_at distance pitch heading
    "$build"/tools/loamap-render "$site/$2" --width $W --height $H --look-at "$5" --distance "$6" \
        --pitch "$7" --heading "$8" --view "$3" --terrain "$4" --labels off \
        -o "$native/$1.png" --ids "$native/$1-ids.png" >/dev/null
    cases="$(python3 -c 'import json,sys; c=json.loads(sys.argv[1]); c.append(dict(name=sys.argv[2], pack=sys.argv[3], view=sys.argv[4], terrain=sys.argv[5], lookAt=[float(v) for v in sys.argv[6].split(",")], distance=float(sys.argv[7]), pitch=float(sys.argv[8]), heading=float(sys.argv[9]), width=int(sys.argv[10]), height=int(sys.argv[11]), click=[int(sys.argv[10])//2, int(sys.argv[11])//2])); print(json.dumps(c))' "$cases" "$@" $W $H)"
}
add perspective monaco.loapack perspective smooth 0,0 900 45 20
add birdseye monaco.loapack birdseye smooth 0,0 900 70 20
add stepped monaco_terrain.loapack perspective stepped -300,-200 2500 40 20
echo "$cases" >"$native/cases.json"
port="$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')"
python3 tests/web/range-server.py "$port" "$site" >/dev/null 2>&1 & # ranges: the page streams
server=$!
trap 'kill $server 2>/dev/null || true' EXIT
for _ in $(seq 50); do curl -sf "http://127.0.0.1:$port/index.html" >/dev/null && break; sleep 0.1; done
# Beside its node_modules: an ES module finds its imports from where it lies.
cp tests/web/web-test.mjs "$web/web-test.mjs"
node "$web/web-test.mjs" "http://127.0.0.1:$port" "$native" "$out"
