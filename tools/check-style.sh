#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The style gate, first step of tools/test.sh (so of CI): every C/C++ file in the tree is
# formatted as .clang-format says (clang-format-14), and no runtime or preprocessor source
# file is longer than 450 lines (one technique per file), and each of them is in a folder
# docs/architecture.md names (one room per concept). Exits non-zero on any finding.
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
if ((status == 0)); then echo "check-style: ${#files[@]} files formatted, none over 450 lines, every source in a room"; fi
exit "$status"
