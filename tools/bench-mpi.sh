#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Scale-out benchmark: loamap-pack-mpi on 1 and 2 ranks, one thread each, on the 23k-building
# Monaco extract; wall time (median of REPEAT runs, mpirun included), the ratio of 2 ranks to
# 1, peak RSS per rank, buildings per second per rank, and a projection to a country. Checks
# that every pack is byte-identical to loamap-pack's. Asserts nothing else. Prints Markdown and
# writes it into the bench-mpi section of docs/benchmarks.md (tools/bench/write-section.sh).
#
#   tools/bench-mpi.sh [OSM.pbf] [REPEAT]   (default: tests/data/osm/monaco.osm.pbf, 5)
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/bench/common.sh"
out="$(realpath -m "${OUT_DIR:-$build/bench-mpi}")"
input="${1:-tests/data/osm/monaco.osm.pbf}"
repeat="${2:-5}"
mkdir -p "$out"
cmake --build "$build" --target loamap-pack loamap-pack-mpi >/dev/null
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_btl_vader_single_copy_mechanism=none OMPI_MCA_rmaps_base_oversubscribe=1

"$build/preprocessor/loamap-pack" "$input" --threads 1 -o "$out/one.loapack" --quiet \
    --report "$out/report.json" 2>/dev/null
buildings=$(grep -o '"buildings": [0-9]*' "$out/report.json" | grep -o '[0-9]*$')

# run NP: wall seconds of one mpirun; leaves the summary in $out/np$NP.log
run() {
    local np=$1 t0 t1
    t0=$(date +%s.%N)
    mpirun -n "$np" "$build/preprocessor/loamap-pack-mpi" "$input" --threads 1 \
        -o "$out/np$np.loapack" --quiet 2>"$out/np$np.log"
    t1=$(date +%s.%N)
    cmp -s "$out/np$np.loapack" "$out/one.loapack" ||
        { echo "bench-mpi: $np ranks: the pack differs from loamap-pack's" >&2; exit 1; }
    awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.3f", b - a }'
}
median() { tr ' ' '\n' | grep . | sort -g | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'; }

declare -A times wall
for ((i = 0; i < repeat; ++i)); do
    # Alternate the rank counts run by run so drift on a shared machine hits both alike.
    for np in 1 2; do times[$np]+="$(run "$np") "; done
done
for np in 1 2; do
    wall[$np]=$(echo "${times[$np]}" | median)
    echo "bench-mpi: $np rank(s): ${times[$np]% } s -> median ${wall[$np]} s" >&2
done
# What mpirun, MPI_Init and MPI_Finalize cost alone (loamap-pack-mpi --help): in both times.
declare -A start
for np in 1 2; do
    s=""
    for ((i = 0; i < repeat; ++i)); do
        t0=$(date +%s.%N)
        mpirun -n "$np" "$build/preprocessor/loamap-pack-mpi" --help >/dev/null 2>&1
        t1=$(date +%s.%N)
        s+="$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.3f", b - a }') "
    done
    start[$np]=$(echo "$s" | median)
done
# Memory: one more run on 3 and 4 ranks (oversubscribed: RSS does not care), the largest rank's
# peak fitted as fixed + replicated + split / N, the process's own floor from a 160-building
# city. The replicated part is what every rank holds whatever N (the input, the cells, the
# summaries); the split part is what the ranks share out (the meshes of their items).
for np in 3 4; do run "$np" >/dev/null; done
floor=$(mpirun -n 1 "$build/preprocessor/loamap-pack-mpi" tests/data/cityjson/delft.json \
    --threads 1 -o "$out/floor.loapack" --quiet 2>&1 | grep -o 'peak RSS per rank (MiB): .*' |
    cut -d: -f2)
peaks=""
for np in 1 2 3 4; do
    p=$(grep -o 'peak RSS per rank (MiB): .*' "$out/np$np.log" | cut -d: -f2)
    peaks+="$np:$(echo "$p" | tr ' ' '\n' | grep . | sort -g | tail -1) "
    eval "rss$np=\"\$p\""
done
cpu=$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')

body="$out/bench-mpi.md"
awk -v n="$buildings" -v w1="${wall[1]}" -v w2="${wall[2]}" -v r1="$rss1" -v r2="$rss2" \
    -v r3="$rss3" -v r4="$rss4" -v peaks="$peaks" -v floor="$floor" \
    -v s1="${start[1]}" -v s2="${start[2]}" \
    -v input="$input" -v cpu="$cpu" -v cores="$(nproc)" -v rep="$repeat" 'BEGIN {
    bps1 = n / w1; bps2 = n / w2 / 2;
    printf "| input | buildings | 1 rank | 2 ranks | ratio | buildings/s per rank (1 / 2 ranks) |\n";
    printf "|---|---|---|---|---|---|\n";
    printf "| %s | %d | %.2f s | %.2f s | %.2f | %.0f / %.0f |\n",
           input, n, w1, w2, w2 / w1, bps1, bps2;
    printf "\n- Median of %d runs each, --threads 1, mpirun included; %d cores (%s).\n", rep, cores, cpu;
    printf "- mpirun with MPI_Init and MPI_Finalize alone: %.2f s on 1 rank, %.2f s on 2 (in both times; without it the ratio is %.2f).\n",
           s1, s2, (w2 - s2) / (w1 - s1);
    printf "- Peak RSS per rank (MiB): 1 rank%s; 2 ranks%s; 3 ranks%s; 4 ranks%s; a process on a 160-building city%s.\n",
           r1, r2, r3, r4, floor;
    # Least squares of the largest rank peak against 1/N: peak = a + b / N.
    k = split(peaks, pts, " "); sx = sy = sxx = sxy = 0;
    for (i = 1; i <= k; ++i) { split(pts[i], q, ":"); x = 1 / q[1]; y = q[2];
        sx += x; sy += y; sxx += x * x; sxy += x * y; }
    b = (k * sxy - sx * sy) / (k * sxx - sx * sx); a = (sy - b * sx) / k;
    rep_kib = (a - floor) * 1024 / n; split_kib = b * 1024 / n;
    printf "- Fit: peak = %.0f + %.0f / N MiB: %.0f MiB the process itself, %.1f KiB per building held by every rank, %.1f KiB per building shared out.\n",
           a, b, floor, rep_kib, split_kib;
    # A country: 10 million buildings (about the Netherlands in OSM). Time: the rate of one rank,
    # then the Amdahl law with the share of the time of one process that is not split (15 %
    # from the profile in docs/benchmarks.md), as if the stages scaled like here.
    c = 10e6; t1 = c / bps1 / 3600; serial = 0.15;
    printf "- Projection to %.0f M buildings: %.1f h on 1 rank; %.1f h on 2, %.1f h on 8, %.1f h on 64 ranks\n",
           c / 1e6, t1, t1 * (serial + (1 - serial) / 2), t1 * (serial + (1 - serial) / 8),
           t1 * (serial + (1 - serial) / 64);
    printf "  (the unsplit 15 %% caps the speed-up near %.1fx); memory per rank %.0f GiB on 1, %.0f on 8, %.0f on 64 ranks\n",
           1 / serial, (floor + (a - floor + b) * c / n) / 1024, (floor + (a - floor + b / 8) * c / n) / 1024,
           (floor + (a - floor + b / 64) * c / n) / 1024;
    printf "  (the replicated part is the floor: a summary of every road and area (beyond the cell-window budget each line stays with its owner), every level'"'"'s cells and blocks; rank 0 also holds every road and area whole, every building'"'"'s 80-byte record, a summary of every item, the whole feature table and the tiles it writes, and owns fewer shards by as much: none from about 9 ranks on here).\n";
}' | tee "$body"
bash "$root/tools/bench/write-section.sh" bench-mpi "$body"
