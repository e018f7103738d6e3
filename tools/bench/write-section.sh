#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Writes one benchmark's results into docs/benchmarks.md: everything between the lines
#   <!-- bench-NAME:begin -->  and  <!-- bench-NAME:end -->
# is replaced by a head line (today's date, UTC; the CPU model, its core count and the GPU, if
# any) and the Markdown in BODY. Without those lines, a section "## NAME" holding them is
# appended. The file is written to a temporary file and renamed, so a failed run leaves the
# page as it was. Every tools/bench-*.sh calls this at its end.
#
#   tools/bench/write-section.sh NAME BODY.md [NOTE]
#     NAME   the section (bench-packs, bench-mpi, ...; the "bench-" prefix is optional)
#     BODY   a file with the Markdown to put there
#     NOTE   appended to the machine line (e.g. the GL renderer the benchmark drew with)
#   BENCH_DOC=path   another page (default: docs/benchmarks.md in the repository)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
if (($# < 2)); then
    echo "usage: $0 NAME BODY.md [NOTE]" >&2
    exit 2
fi
name="${1#bench-}"
body="$2"
note="${3:-}"
doc="${BENCH_DOC:-$root/docs/benchmarks.md}"
[[ -f "$body" ]] || { echo "write-section: no body file $body" >&2; exit 1; }
[[ -f "$doc" ]] || { echo "write-section: no page $doc" >&2; exit 1; }

cpu="$(lscpu 2>/dev/null | sed -n 's/^Model name: *//p' | head -1)"
[[ -n "$cpu" ]] || cpu="$(grep -m1 'model name' /proc/cpuinfo 2>/dev/null | cut -d: -f2 | sed 's/^ *//')"
[[ -n "$cpu" ]] || cpu="unknown CPU"
gpu="none found"
if command -v nvidia-smi >/dev/null 2>&1; then
    g="$(nvidia-smi --query-gpu=name --format=csv,noheader 2>/dev/null | paste -sd, - | sed 's/,/, /g')"
    [[ -n "$g" ]] && gpu="$g"
fi
machine="$cpu, $(nproc) cores, GPU: $gpu"
[[ -n "$note" ]] && machine+="; $note"

begin="<!-- bench-$name:begin -->"
end="<!-- bench-$name:end -->"
section="$(mktemp)"
tmp="$(mktemp "$doc.XXXXXX")"
trap 'rm -f "$section" "$tmp"' EXIT
{
    echo "$begin"
    echo "Measured $(date -u +%F) on $machine (\`tools/bench-$name.sh\`)."
    echo
    cat "$body"
    echo "$end"
} >"$section"

if grep -qxF "$begin" "$doc" && grep -qxF "$end" "$doc"; then
    awk -v begin="$begin" -v end="$end" -v section="$section" '
        $0 == begin { while ((getline line < section) > 0) print line; skip = 1; next }
        $0 == end { skip = 0; next }
        !skip { print }' "$doc" >"$tmp"
else
    { cat "$doc"; echo; echo "## $name"; echo; cat "$section"; } >"$tmp"
fi
chmod --reference="$doc" "$tmp" 2>/dev/null || true
mv "$tmp" "$doc"
trap 'rm -f "$section"' EXIT
echo "write-section: wrote the bench-$name section of $doc" >&2
