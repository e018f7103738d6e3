#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Line sharding: loamap-pack-mpi on K x K copies of a city side by side (loamap-tile-osm),
# large enough that its finest cells go in windows at the default budget. For 1 rank and for
# RANKS ranks, one thread each: wall time, peak RSS per rank, the lines each rank keeps and the
# most lent to it for a round, and their vertices; then whether the packs are byte-identical.
# PACK_MPI=other/loamap-pack-mpi runs another build alongside (A/B, the two alternating).
# Prints Markdown and writes it into the bench-mpi-lines section of docs/benchmarks.md
# (tools/bench/write-section.sh). Asserts nothing.
#
#   tools/bench-mpi-lines.sh [OSM.pbf] [K] [RANKS]   (default: monaco.osm.pbf, 2, 2)
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/bench/common.sh"
input="${1:-tests/data/osm/monaco.osm.pbf}"
copies="${2:-2}"
ranks="${3:-2}"
cmake --build "$build" --target loamap-tile-osm loamap-pack-mpi >/dev/null
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_btl_vader_single_copy_mechanism=none OMPI_MCA_rmaps_base_oversubscribe=1
"$build/tests/loamap-tile-osm" "$input" "$copies" "$tmp/city.osm.pbf"
binaries=("$build/preprocessor/loamap-pack-mpi")
[[ -n "${PACK_MPI:-}" ]] && binaries+=("$(realpath "$PACK_MPI")")
body="$tmp/bench-mpi-lines.md"
exec 3>&1 >"$body" # the report goes to the body; the terminal gets it at the end
echo "$copies x $copies copies of \`$input\` (\`loamap-tile-osm\`), \`--threads 1\`, one run each:"
echo
echo '```text'
for np in 1 "$ranks"; do
    for b in "${!binaries[@]}"; do
        log="$tmp/log-$np-$b"
        /usr/bin/time -f "%e" -o "$tmp/time" mpirun -np "$np" "${binaries[$b]}" "$tmp/city.osm.pbf" \
            -o "$tmp/np$np-$b.loapack" --threads 1 2>"$log" >/dev/null
        echo "$np rank(s), ${binaries[$b]#"$root"/}: $(cat "$tmp/time") s"
        grep -E "buildings:|cell windows|peak RSS|lines held|vertices kept" "$log" | sed 's/^ */    /' || true
    done
done
echo '```'
echo
for b in "${!binaries[@]}"; do
    if cmp -s "$tmp/np1-0.loapack" "$tmp/np$ranks-$b.loapack"; then
        echo "- \`${binaries[$b]#"$root"/}\` on $ranks ranks: byte-identical to 1 rank"
    else
        echo "- \`${binaries[$b]#"$root"/}\` on $ranks ranks: the pack DIFFERS from 1 rank's"
    fi
done
exec 1>&3 3>&-
cat "$body"
bash "$root/tools/bench/write-section.sh" bench-mpi-lines "$body"
