// SPDX-License-Identifier: MIT
// The maps whose results only the writer needs whole (split/Split.h): rank 0 writes the pack,
// so it holds every result; the others keep their own, and at most a small summary of each.
#pragma once

#include "split/Split.h"

namespace loamap::prep {

namespace detail {

/** Reads the (index, value) records rank `r` sent, to the end of its bytes: each index below
 *  seen.size(), not seen yet, and owned by r (`owner`); `readValue(reader, index)` reads the
 *  value. Returns how many; throws std::runtime_error when they do not decode. */
template <typename Owner, typename ReadValue>
std::size_t readIndexed(const std::vector<std::uint8_t> &bytes, int r, std::vector<bool> &seen,
                        Owner &&owner, ReadValue &&readValue) {
    wire::Reader rd(bytes);
    std::size_t count = 0;
    while (rd.ok() && !rd.done()) {
        std::uint64_t i = seen.size();
        if (!rd.pod(i) || i >= seen.size() || seen[i] || owner(std::size_t(i)) != r ||
            !readValue(rd, std::size_t(i)))
            throw std::runtime_error("rank " + std::to_string(r) +
                                     " sent results that do not decode");
        seen[i] = true;
        ++count;
    }
    return count;
}

/** This rank's results out[i], i in `mine`, to rank 0 (as (key(i), value) records), and on
 *  rank 0 every other rank's into out, each checked against `owner` (readIndexed); all n
 *  must arrive. Then the map's times. Collective. */
template <typename T, typename Key, typename Owner>
void resultsToWriter(const Split &split, std::vector<T> &out, const std::vector<std::size_t> &mine,
                     Key &&key, Owner &&owner, Clock::time_point start,
                     Clock::time_point computed) {
    using wire::read, wire::write; // and, by argument-dependent lookup, those beside T
    std::vector<std::vector<std::uint8_t>> perRank(std::size_t(split.size()));
    if (split.rank() != 0) {
        wire::Writer w;
        for (std::size_t i : mine)
            w.pod(std::uint64_t(key(i))), write(w, out[i]);
        w.bytes().shrink_to_fit(); // exact, as in exchangeResults
        perRank[0] = std::move(w.bytes());
    }
    auto incoming = split.allToAll(std::move(perRank));
    const auto gathered = Clock::now();
    if (split.rank() == 0) {
        std::vector<bool> arrived(out.size(), false);
        std::size_t got = mine.size();
        for (std::size_t i : mine)
            arrived[i] = true;
        for (std::size_t r = 1; r < incoming.size(); ++r) {
            got += readIndexed(incoming[r], int(r), arrived, owner,
                               [&](wire::Reader &rd, std::size_t i) { return read(rd, out[i]); });
            std::vector<std::uint8_t>().swap(incoming[r]);
        }
        if (got != out.size())
            throw std::runtime_error("rank 0 received " + std::to_string(got) + " of " +
                                     std::to_string(out.size()) + " results");
    }
    addMapTimes(split, start, computed, gathered);
}

} // namespace detail

/**
 * mapOwned for results that only rank 0 needs whole (it writes the pack): each rank's results
 * travel to rank 0 alone, and of every result only `summarize(i, result)`, a small trivially
 * copyable S, travels to every rank. Returns the results (all n on rank 0; elsewhere this
 * rank's own, the others default) and every item's summary on every rank. In one process:
 * mapOwned, summarized. Throws std::runtime_error as mapOwned does.
 */
template <typename T, typename S, typename Owner, typename Fn, typename Summarize>
std::pair<std::vector<T>, std::vector<S>> mapOwnedToWriter(const Split &split, std::size_t n,
                                                           Owner &&owner, int threads, Fn &&fn,
                                                           Summarize &&summarize) {
    std::pair<std::vector<T>, std::vector<S>> res{std::vector<T>(n), std::vector<S>(n)};
    std::vector<T> &out = res.first;
    std::vector<S> &sums = res.second;
    if (split.size() <= 1) {
        parallelFor(n, threads,
                    [&](std::size_t i) { out[i] = fn(i), sums[i] = summarize(i, out[i]); });
        return res;
    }
    const auto start = std::chrono::steady_clock::now();
    std::vector<std::size_t> mine;
    for (std::size_t i = 0; i < n; ++i)
        if (owner(i) == split.rank()) mine.push_back(i);
    parallelFor(mine.size(), threads, [&](std::size_t k) {
        out[mine[k]] = fn(mine[k]), sums[mine[k]] = summarize(mine[k], out[mine[k]]);
    });
    const auto computed = std::chrono::steady_clock::now();
    // The summaries to every rank.
    wire::Writer ws;
    for (std::size_t i : mine)
        ws.pod(std::uint64_t(i)), ws.pod(sums[i]);
    auto all = split.allGather(std::move(ws.bytes()));
    std::vector<bool> seen(n, false);
    for (std::size_t i : mine)
        seen[i] = true;
    std::size_t made = mine.size();
    for (std::size_t r = 0; r < all.size(); ++r) {
        if (int(r) == split.rank()) continue;
        made +=
            detail::readIndexed(all[r], int(r), seen, owner,
                                [&](wire::Reader &rd, std::size_t i) { return rd.pod(sums[i]); });
        std::vector<std::uint8_t>().swap(all[r]);
    }
    if (made != n)
        throw std::runtime_error("a map's exchange holds " + std::to_string(made) + " of " +
                                 std::to_string(n) + " results");
    // The results to rank 0.
    detail::resultsToWriter(
        split, out, mine, [](std::size_t i) { return i; }, owner, start, computed);
    return res;
}

/**
 * A map over the buildings whose footprints this rank holds (keepOwnShards): out[slot] =
 * fn(slot) for each of them, on `threads` threads, indexed like SourceData::buildings; then
 * every other rank's results travel to rank 0, which thus holds every building's (it holds
 * every record). Throws std::runtime_error when one does not decode or does not arrive from
 * the owner of its building's shard.
 */
template <typename T, typename Fn>
std::vector<T> mapHeldBuildings(const SourceData &data, const Split &split, int threads, Fn &&fn) {
    const std::size_t n = data.buildings.size();
    std::vector<T> out(n);
    const auto start = detail::Clock::now();
    std::vector<std::size_t> mine;
    for (std::size_t i = 0; i < n; ++i)
        if (!data.buildings[i].away) mine.push_back(i);
    parallelFor(mine.size(), threads, [&](std::size_t k) { out[mine[k]] = fn(mine[k]); });
    if (split.size() <= 1) return out;
    const auto computed = detail::Clock::now();
    const ShardGrid shards = shardsOf(data, split);
    detail::resultsToWriter(
        split, out, mine, [&](std::size_t i) { return indexOf(split, i); },
        [&](std::size_t i) { // rank 0, which holds every record
            return data.buildings[i].away ? shards.ownerOfPoint(data.buildings[i].centroidM) : 0;
        },
        start, computed);
    return out;
}

} // namespace loamap::prep
