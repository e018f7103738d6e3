#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Builds the runtime for the browser (docs/web.md): build-web/loamap.js + loamap.wasm, and
# build-web/site/ (examples/web with them and the sample pack), from the same runtime/ sources
# as the desktop, with Debian's Emscripten (3.1.6).
#   1. installs what is missing: emscripten, dpkg-dev, and what the native build's headers
#      come from (tools/install-deps.sh);
#   2. adds a deb-src entry for the Debian mirror the machine already uses, when it has none;
#   3. fetches the Debian source packages of liblzma (xz-utils), Draco and meshoptimizer
#      (apt-get source) and compiles them with Emscripten into build-web/deps;
#   4. compiles the runtime (tools/cmake/LoamapWeb.cmake) and links loamap.js + loamap.wasm.
# Each step is skipped when its output is there, so a second run only rebuilds loamap.
# Nothing is downloaded but Debian packages.
#   WEB_BUILD_DIR=build-web  SAMPLE_PACK=build/test-output/monaco.loapack (else packed here)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
out="$(realpath -m "${WEB_BUILD_DIR:-build-web}")"
deps="$out/deps" src="$out/src"
SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive

bash tools/install-deps.sh
missing=()
for p in emscripten dpkg-dev; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
    echo "build-web: installing ${missing[*]}" >&2
    $SUDO apt-get update -qq
    $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
# Debian's emcc runs its JavaScript tools with the node on PATH; that one may not be Debian's
# and then lacks the modules Debian ships (acorn and friends) in /usr/share/nodejs.
export NODE_PATH=/usr/share/nodejs${NODE_PATH:+:$NODE_PATH}
export EMSCRIPTEN=/usr/share/emscripten # Draco's CMake asks for it

# deb-src: the same mirrors and suites as the machine's deb entries.
if ! grep -rqsE '^(Types:.*deb-src|deb-src )' /etc/apt/sources.list /etc/apt/sources.list.d/; then
    list=/etc/apt/sources.list.d/loamap-deb-src.sources
    if [[ -f /etc/apt/sources.list.d/debian.sources ]]; then
        sed 's/^Types: deb$/Types: deb-src/' /etc/apt/sources.list.d/debian.sources | $SUDO tee "$list" >/dev/null
    elif [[ -f /etc/apt/sources.list ]]; then
        sed -n 's/^deb /deb-src /p' /etc/apt/sources.list | $SUDO tee "${list%.sources}.list" >/dev/null
    else
        echo "build-web: no Debian apt source to mirror for deb-src" >&2
        exit 1
    fi
    echo "build-web: added deb-src entries ($list)" >&2
    $SUDO apt-get update -qq
fi

mkdir -p "$src" "$deps/lib" "$deps/include"
fetch() { # the unpacked source tree of Debian source package $1 (apt-get source, once)
    local dir
    dir="$(find "$src" -maxdepth 1 -type d -name "$1-*" | head -1)"
    if [[ -z "$dir" ]]; then
        (cd "$src" && apt-get source -qq "$1" >/dev/null 2>&1) || {
            echo "build-web: apt-get source $1 failed" >&2
            exit 1
        }
        dir="$(find "$src" -maxdepth 1 -type d -name "$1-*" | head -1)"
    fi
    echo "$dir"
}
jobs="$(nproc)"

if [[ ! -f "$deps/lib/liblzma.a" ]]; then
    xz="$(fetch xz-utils)"
    echo "build-web: liblzma from $(basename "$xz")" >&2
    # TestBigEndian cannot run wasm; xz's own Ninja rules clash, so Makefiles.
    emcmake cmake -S "$xz" -B "$src/build-xz" -DCMAKE_BUILD_TYPE=Release -DBUILD_SHARED_LIBS=OFF \
        -DCMAKE_C_BYTE_ORDER=LITTLE_ENDIAN >/dev/null
    cmake --build "$src/build-xz" --target liblzma -j "$jobs" >/dev/null
    cp "$src/build-xz/liblzma.a" "$deps/lib/"
    cp -r "$xz/src/liblzma/api/lzma.h" "$xz/src/liblzma/api/lzma" "$deps/include/"
fi
if [[ ! -f "$deps/lib/libmeshoptimizer.a" ]]; then
    mo="$(fetch meshoptimizer)"
    echo "build-web: meshoptimizer from $(basename "$mo")" >&2
    emcmake cmake -S "$mo" -B "$src/build-meshopt" -G Ninja -DCMAKE_BUILD_TYPE=Release \
        -DCMAKE_INSTALL_PREFIX="$deps" >/dev/null
    ninja -C "$src/build-meshopt" >/dev/null
    cmake --install "$src/build-meshopt" >/dev/null
fi
if [[ ! -f "$deps/lib/libdraco.a" ]]; then
    draco="$(fetch draco)"
    echo "build-web: Draco from $(basename "$draco")" >&2
    emcmake cmake -S "$draco" -B "$src/build-draco" -G Ninja -DCMAKE_BUILD_TYPE=Release \
        -DDRACO_JS_GLUE=OFF -DDRACO_TESTS=OFF -DDRACO_WASM=OFF >/dev/null
    ninja -C "$src/build-draco" draco_static >/dev/null
    cp "$src/build-draco/libdraco.a" "$deps/lib/"
    (cd "$draco/src" && find draco -name '*.h' -exec install -D -m644 {} "$deps/include/{}" \;)
    cp "$src/build-draco/draco/draco_features.h" "$deps/include/draco/"
fi

echo "build-web: loamap" >&2
emcmake cmake -S . -B "$out/runtime" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DLOAMAP_WEB_DEPS="$deps" >/dev/null
ninja -C "$out/runtime" loamap_web >&2
cp "$out/runtime/platform/loamap.js" "$out/runtime/platform/loamap.wasm" "$out/"

# The page: examples/web, the module and the sample pack, for any static file server.
site="$out/site"
mkdir -p "$site"
cp examples/web/* "$out/loamap.js" "$out/loamap.wasm" "$site/"
sample="${SAMPLE_PACK:-$root/build/test-output/monaco.loapack}"
if [[ ! -f "$sample" ]]; then
    sample="$out/monaco.loapack"
    if [[ ! -f "$sample" ]]; then
        cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
        cmake --build build --target loamap-pack >/dev/null
        build/preprocessor/loamap-pack tests/data/osm/monaco-latest.osm.pbf -o "$sample" --quiet
    fi
fi
cp "$sample" "$site/monaco.loapack"
for f in loamap.js loamap.wasm; do
    printf 'build-web: %s %d bytes, %d gzipped\n' "$f" "$(stat -c %s "$out/$f")" \
        "$(gzip -9 -c "$out/$f" | wc -c)" >&2
done
echo "build-web: serve $site (python3 -m http.server -d $site) and open index.html" >&2
