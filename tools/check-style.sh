#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The style gate, first step of tools/test.sh (so of CI): every C/C++ file in the tree is
# formatted as .clang-format says (clang-format-14), and no runtime or preprocessor source
# file is longer than 450 lines (one technique per file), and each of them is in a folder
# docs/architecture.md names (one room per concept), and no runtime room includes one listed
# after it in that page's room order. Exits non-zero on any finding.
# Fix formatting with: clang-format-14 -i $(git ls-files '*.cpp' '*.h' '*.c' | grep -v '^shaders_es/')
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
format="${CLANG_FORMAT:-clang-format-14}"
# The tracked files plus new ones not yet committed (a fresh clone has only tracked files).
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
    mapfile -t files < <(git ls-files --cached --others --exclude-standard '*.cpp' '*.h' '*.c' | grep -v '^shaders_es/' | sort -u)
else # an unpacked archive: every source folder
    mapfile -t files < <(find runtime preprocessor platform tools tests examples -name '*.cpp' -o -name '*.h' -o -name '*.c' 2>/dev/null | sort)
fi
status=0
if ! "$format" --dry-run --Werror "${files[@]}"; then
    echo "check-style: formatting differs from .clang-format (see above)" >&2
    status=1
fi
for f in "${files[@]}"; do
    case "$f" in runtime/* | preprocessor/*) ;; *) continue ;; esac
    [[ -f "$f" ]] || continue
    lines=$(wc -l <"$f")
    if ((lines > 450)); then
        echo "check-style: $f has $lines lines (limit 450: split it by technique)" >&2
        status=1
    fi
done
# Every source folder of the runtime and the preprocessor is a room docs/architecture.md names
# (as `folder/...`); only preprocessor/src/main.cpp stands outside a folder.
for f in "${files[@]}"; do
    case "$f" in runtime/src/* | preprocessor/src/*) ;; *) continue ;; esac
    [[ -f "$f" ]] || continue
    rel="${f#runtime/src/}"
    rel="${rel#preprocessor/src/}"
    dir="$(dirname "$rel")"
    if [[ "$dir" == "." ]]; then
        [[ "$f" == preprocessor/src/main.cpp ]] && continue
        echo "check-style: $f stands in no folder (each concept has its room)" >&2
        status=1
    elif ! grep -qF "\`$dir/" docs/architecture.md; then
        echo "check-style: $f is in $dir/, a folder docs/architecture.md does not name" >&2
        status=1
    fi
done
# The runtime's rooms include downwards only: a file in runtime/src/<room>/ may include
# "<other>/..." of its own room and of rooms listed before it in docs/architecture.md's
# "Room order" (lowest first), never of one listed after it; every room is in that list.
mapfile -t rooms < <(awk '/^### Room order/ { on = 1; next } on && /^#/ { exit }
    on && match($0, /^[0-9]+\. `[a-z_]+\/`/) { s = substr($0, RSTART, RLENGTH); sub(/^[0-9]+\. `/, "", s);
    sub(/\/`$/, "", s); print s }' docs/architecture.md)
declare -A rank=()
for i in "${!rooms[@]}"; do rank[${rooms[$i]}]=$i; done
if ((${#rooms[@]} == 0)); then
    echo "check-style: docs/architecture.md has no \"### Room order\" list" >&2
    status=1
fi
for f in "${files[@]}"; do
    case "$f" in runtime/src/*/*) ;; *) continue ;; esac
    [[ -f "$f" ]] || continue
    room="${f#runtime/src/}"
    room="${room%%/*}"
    if [[ -z "${rank[$room]+x}" ]]; then
        echo "check-style: $f is in $room/, a room the room order in docs/architecture.md does not list" >&2
        status=1
        continue
    fi
    while IFS= read -r line; do
        inc="${line#*\"}"
        other="${inc%%/*}"
        [[ "$other" == "$room" || -z "${rank[$other]+x}" ]] && continue
        if ((rank[$other] > rank[$room])); then
            echo "check-style: $f includes \"${inc%\"*}\": $other/ comes after $room/ in the room order" >&2
            status=1
        fi
    done < <(grep -E '^#include "[a-z_]+/' "$f" || true)
done
if ((status == 0)); then echo "check-style: ${#files[@]} files formatted, none over 450 lines, every source in a room, rooms include downwards"; fi
exit "$status"
