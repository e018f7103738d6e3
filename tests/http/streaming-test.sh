#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Streaming over HTTP, end to end (ctest streaming_http):
#   streaming-test.sh LOAMAP_RENDER FAULT_PROXY PACK OUT_DIR
# nginx (Debian) serves PACK's folder on 127.0.0.1; loamap-render draws the settled picture of
# a view from the file and then from http://127.0.0.1/... directly, through loamap-fault-proxy
# with 10 % of the requests failing in each way in turn (drop, reset, truncate, delay, corrupt,
# 500, 416, 200 without the range), and from its disk cache after a cached tile was corrupted.
# Every streamed picture must be byte-identical to the file's (so no corrupt tile was drawn);
# a server that never answers must give a clear error, in bounded time. Loopback only; every
# wait is bounded.
set -euo pipefail
render=$(realpath "$1") proxy=$(realpath "$2") pack=$(realpath "$3") out=$(realpath -m "$4")
command -v nginx >/dev/null 2>&1 || PATH=$PATH:/usr/sbin
command -v nginx >/dev/null || { echo "streaming-test: nginx is missing (tools/install-deps.sh)"; exit 1; }
rm -rf "$out" && mkdir -p "$out/nginx/tmp" "$out/cache"
pids=()
cleanup() { for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done; }
trap cleanup EXIT

# Ports from the process id: two tests at once do not collide.
base=$((20000 + ($$ % 2000) * 10))
server=$base front=$((base + 1)) dead=$((base + 2))
cat >"$out/nginx/nginx.conf" <<EOF
daemon off;
worker_processes 1;
pid $out/nginx/nginx.pid;
error_log $out/nginx/error.log;
events { worker_connections 256; }
http {
    access_log $out/nginx/access.log;
    client_body_temp_path $out/nginx/tmp; proxy_temp_path $out/nginx/tmp;
    fastcgi_temp_path $out/nginx/tmp; uwsgi_temp_path $out/nginx/tmp; scgi_temp_path $out/nginx/tmp;
    server { listen 127.0.0.1:$server; root $(dirname "$pack"); }
}
EOF
user=$(id -un)
[[ $user == root ]] && sed -i "1i user root;" "$out/nginx/nginx.conf"
nginx -c "$out/nginx/nginx.conf" -p "$out/nginx" &
pids+=($!)
up() { for _ in $(seq 100); do (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null && return 0; sleep 0.1; done; return 1; }
up "$server" || { echo "streaming-test: nginx did not start"; cat "$out/nginx/error.log"; exit 1; }

name=$(basename "$pack")
view=(--width 320 --height 240 --distance 600 --pitch 45 --heading 30 --settled)
"$render" "$pack" -o "$out/local.png" "${view[@]}"
failures=0
check() { # NAME: the picture $out/NAME.png must be the file's
    if cmp -s "$out/local.png" "$out/$1.png"; then echo "streaming-test: $1: identical"
    else echo "streaming-test: $1: DIFFERS from the local file"; failures=$((failures + 1)); fi
}

export LOAMAP_HTTP_CACHE=off
"$render" "http://127.0.0.1:$server/$name" -o "$out/direct.png" "${view[@]}"
check direct

for fault in drop reset truncate delay corrupt 500 416 norange; do
    "$proxy" --listen "$front" --to "$server" --fail 0.10 --faults "$fault" --seed 3 2>"$out/$fault.faults" &
    pids+=($!)
    up "$front"
    timeout 300 "$render" "http://127.0.0.1:$front/$name" -o "$out/$fault.png" "${view[@]}"
    check "$fault"
    injected=$(grep -c ': request' "$out/$fault.faults" || true)
    echo "streaming-test: $fault: $injected requests failed that way"
    ((injected > 0)) || { echo "streaming-test: $fault was never injected"; failures=$((failures + 1)); }
    kill "${pids[-1]}" && wait "${pids[-1]}" 2>/dev/null || true
    unset 'pids[-1]'
done
# All the ways at once over an orbit of 8 views (more tiles): 10 % of the requests failing,
# one way after another.
"$render" "$pack" -o "$out/local.png" "${view[@]}" --path orbit --frames 8
"$proxy" --listen "$front" --to "$server" --fail 0.10 --seed 5 2>"$out/mixed.faults" &
pids+=($!)
up "$front"
timeout 300 "$render" "http://127.0.0.1:$front/$name" -o "$out/mixed.png" "${view[@]}" --path orbit --frames 8
for k in 0000 0001 0002 0003 0004 0005 0006 0007; do
    if cmp -s "$out/local_$k.png" "$out/mixed_$k.png"; then echo "streaming-test: mixed view $k: identical"
    else echo "streaming-test: mixed view $k: DIFFERS"; failures=$((failures + 1)); fi
done
echo "streaming-test: mixed: $(grep -c ': request' "$out/mixed.faults" || true) requests failed"

# The disk cache: filled by one run, one tile in it corrupted; the next run draws from it,
# finds the bad checksum, drops that copy and fetches the tile anew.
export LOAMAP_HTTP_CACHE="$out/cache"
"$render" "http://127.0.0.1:$server/$name" -o "$out/cache-fill.png" "${view[@]}"
check cache-fill
victim=$(find "$out/cache" -type f -size +1k | sort | head -n 1)
[[ -n $victim ]] || { echo "streaming-test: nothing was cached"; exit 1; }
printf '\x13\x37\x13\x37' | dd of="$victim" bs=1 seek=100 conv=notrunc status=none
bad=$(md5sum <"$victim")
"$render" "http://127.0.0.1:$server/$name" -o "$out/cache-corrupt.png" "${view[@]}" 2>"$out/cache-corrupt.log"
check cache-corrupt
[[ $(md5sum <"$victim" 2>/dev/null || true) != "$bad" ]] ||
    { echo "streaming-test: the corrupted cache entry was kept"; failures=$((failures + 1)); }

# A server that accepts and never answers: a clear error naming the address, after a bounded
# time (2 attempts of 1 s here), and no picture.
export LOAMAP_HTTP_CACHE=off LOAMAP_HTTP_ATTEMPTS=2 LOAMAP_HTTP_TIMEOUT_S=1
"$proxy" --listen "$dead" --hang 2>/dev/null &
pids+=($!)
up "$dead"
if timeout 60 "$render" "http://127.0.0.1:$dead/$name" -o "$out/dead.png" "${view[@]}" 2>"$out/dead.log"; then
    echo "streaming-test: a dead server gave a picture"; failures=$((failures + 1))
elif [[ $? == 124 ]]; then
    echo "streaming-test: a dead server was waited for without end"; failures=$((failures + 1))
else
    grep -q "127.0.0.1:$dead" "$out/dead.log" && grep -q "attempts" "$out/dead.log" ||
        { echo "streaming-test: unclear error:"; cat "$out/dead.log"; failures=$((failures + 1)); }
    [[ ! -e $out/dead.png ]] || { echo "streaming-test: a picture was written"; failures=$((failures + 1)); }
    echo "streaming-test: dead server: $(tail -n 1 "$out/dead.log")"
fi
echo "streaming-test: $(wc -l <"$out/nginx/access.log") requests served by nginx"
exit $((failures > 0))
