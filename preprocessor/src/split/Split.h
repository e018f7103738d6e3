// SPDX-License-Identifier: MIT
// Where a pack's work runs: one process, or the ranks of an MPI job
// (loamap-pack-mpi, mpi/MpiSplit.cpp). The pipeline is written once against this interface.
//
// Every stage that is a map over independent items (cells of a road-weight threshold, the
// pieces to open, the buildings to assign to cells, the cells to shape, the features to mesh,
// the tiles to encode) runs through mapOwned() or mapShared(). In mapOwned each item has one
// owner rank, given by a pure function of its shard (the quadtree tile of its representative
// point) and the rank count; in mapShared the ranks of a node take the items from one counter.
// Either way the maker computes an item with the same function the single process calls, and
// every rank then holds every result (mapOwnedToWriter: rank 0 every result, the others a
// summary of each). So the state after each stage, and the pack rank 0
// writes from it, is the single process's for any rank count: byte-identical by construction,
// not by tolerance.
#pragma once

#include "diag/RssPeaks.h"
#include "model/model.h"
#include "split/Holding.h"
#include "split/Wire.h"

#include <loamap/Parallel.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace loamap::prep {

class Split {
  public:
    virtual ~Split() = default;
    virtual int rank() const = 0;
    virtual int size() const = 0;
    /** Every rank's `mine`, in rank order, on every rank. Collective: every rank calls it, in
     *  the same order. Throws std::runtime_error when the transport fails. */
    virtual std::vector<std::vector<std::uint8_t>>
    allGather(std::vector<std::uint8_t> mine) const = 0;
    /** perRank[r] goes to rank r (perRank has size() entries); returns what each rank sent to
     *  this one, in rank order. Collective, like allGather. */
    virtual std::vector<std::vector<std::uint8_t>>
    allToAll(std::vector<std::vector<std::uint8_t>> perRank) const = 0;
    /** One process: rank 0 of 1, nothing to exchange. */
    static const Split &local();

    /** Work sharing (mapShared): the ranks of one group take the items of a map from one
     *  counter. loamap-pack-mpi makes each node a group (a counter in shared memory); by
     *  default every rank is a group of its own, which makes mapShared a static deal. */
    virtual int groups() const { return size(); }
    virtual int groupOf(int rank) const { return rank; }
    /** Collective over every rank: this group's counter back to 0, before any rank of the
     *  group takes from it. */
    virtual void startShared() const { mLocalCounter = 0; }
    /** The counter's value, then one more: safe from any thread of this rank. */
    virtual std::uint64_t takeShared() const { return mLocalCounter++; }

    /** Where this rank's time in mapOwned went: computing its items, and in the exchange
     *  (waiting for the slowest rank included). For the load report of loamap-pack-mpi. */
    struct Times {
        double computeS = 0.0, exchangeS = 0.0;
        double decodeS = 0.0; ///< of exchangeS: reading the other ranks' results
        /** The peak RSS since the previous map ended (LOAMAP_STAGE_PEAKS=1; diag/RssPeaks.h), MiB.
         */
        double peakMiB = 0.0;
    };
    Times times() const { return mTimes; }
    /** Each mapOwned call's times, in call order (the same order on every rank): where the
     *  load is uneven (loamap-pack-mpi with LOAMAP_SPLIT_TRACE=1). */
    const std::vector<Times> &callTimes() const { return mCalls; }
    void addTimes(double computeS, double exchangeS, double decodeS = 0.0,
                  double peakMiB = peaks::mark()) const {
        mTimes.computeS += computeS, mTimes.exchangeS += exchangeS, mTimes.decodeS += decodeS;
        mCalls.push_back({computeS, exchangeS, decodeS, peakMiB});
    }

    /** What this rank held of the buildings' footprints: its own (keepOwnShards) and those
     *  lent to it (lendFootprints), of all buildings. For the load report. */
    struct Held {
        std::uint64_t buildings = 0, own = 0, lent = 0;
    };
    Held held() const { return mHeld; }
    void addHeld(std::uint64_t buildings, std::uint64_t own, std::uint64_t lent) const {
        mHeld.buildings += buildings, mHeld.own += own, mHeld.lent += lent;
    }
    /** The same for the roads' and areas' lines (keepOwnLinework, lendLines): how many there
     *  are, how many this rank keeps, and the most lent to it for one map. */
    struct HeldLines {
        std::uint64_t lines = 0, kept = 0, lentAtOnce = 0;
        std::uint64_t vertices = 0, keptVertices = 0; ///< of the lines and rings
    };
    HeldLines heldLines() const { return mHeldLines; }
    void setHeldLines(std::uint64_t lines, std::uint64_t kept, std::uint64_t vertices,
                      std::uint64_t keptVertices) const {
        mHeldLines.lines = lines, mHeldLines.kept = kept;
        mHeldLines.vertices = vertices, mHeldLines.keptVertices = keptVertices;
    }
    void addLentLines(std::uint64_t lent) const {
        mHeldLines.lentAtOnce = std::max(mHeldLines.lentAtOnce, lent);
    }

    /** What this process holds of the input (split/Holding.h): empty until keepOwnShards and
     *  keepOwnLinework thin it, and always on one process. */
    virtual Holding &holding() const { return mHolding; }

  private:
    mutable Holding mHolding;
    mutable Held mHeld;
    mutable HeldLines mHeldLines;
    mutable Times mTimes; // touched only by the thread that calls the collectives
    mutable std::vector<Times> mCalls;
    mutable std::atomic<std::uint64_t> mLocalCounter{0};
};

/**
 * `base` with every rank a group of its own, for the maps whose items read lines a rank
 * borrows (the cell windows, split/Lines.cpp): mapShared deals their items to the ranks by cost
 * and a rank's threads take its own from a counter of its own, so a rank needs the lines of
 * its own windows only, where a node's counter would let any rank of the node take any window.
 * Exchanges go through `base`; the times and the lines lent are added to it when this goes.
 */
class RanksAsGroups final : public Split {
  public:
    explicit RanksAsGroups(const Split &base) : mBase(base) {}
    ~RanksAsGroups() override {
        if (mBase.size() <= 1) return; // one process: nothing to add (Split::local() is shared)
        for (const Times &t : callTimes())
            mBase.addTimes(t.computeS, t.exchangeS, t.decodeS, t.peakMiB);
        mBase.addLentLines(heldLines().lentAtOnce);
    }
    RanksAsGroups(const RanksAsGroups &) = delete;
    RanksAsGroups &operator=(const RanksAsGroups &) = delete;
    int rank() const override { return mBase.rank(); }
    int size() const override { return mBase.size(); }
    /** The last rank first: the costliest item goes to the last rank, rank 0 (which holds the
     *  writer's tables on top of its share) gets its pick last. */
    int groupOf(int r) const override { return size() - 1 - r; }
    Holding &holding() const override { return mBase.holding(); }
    std::vector<std::vector<std::uint8_t>>
    allGather(std::vector<std::uint8_t> mine) const override {
        return mBase.allGather(std::move(mine));
    }
    std::vector<std::vector<std::uint8_t>>
    allToAll(std::vector<std::vector<std::uint8_t>> perRank) const override {
        return mBase.allToAll(std::move(perRank));
    }

  private:
    const Split &mBase;
};

/** What an owner holds per footprint vertex of its own buildings at its peak: the footprint,
 *  its prisms and meshes until their tile is encoded, its share of the features. Measured:
 *  moving 11.6k buildings of the 23k extract (7.3 vertices each on average) from one of two
 *  ranks to the other moved that rank's peak RSS by about 20 MiB. */
inline constexpr double kOwnerBytesPerFootprintVertex = 256.0;

/** Rank 0's share of the buildings (1/N: a fair share). Rank 0 holds, beside its shards, the
 *  writer's tables: every building's record, feature and item entry (sizeof each, per
 *  building). An owner holds kOwnerBytesPerFootprintVertex per vertex of its own footprints.
 *  The share leaves rank 0 with as much to hold as another rank, by these counts: with T the
 *  tables and S what the owners hold in all, T + s0 S = (1 - s0) S / (N - 1), so
 *  s0 = (S - (N - 1) T) / (N S), within [0, 1/N]. On the 23k extract (T / S about 0.13) it is
 *  0.87 of a fair share on 2 ranks, 0.48 on 5 and none from 9 ranks on. */
double rank0ShareOf(const SourceData &data, int ranks);

/**
 * Shards: the quadtree tiles of one level over the building extent (the box of the building
 * centroids; the data's bounds without buildings). A point outside the extent belongs to the
 * nearest edge tile. Tiles are numbered in Morton order, and each rank owns one run of them in
 * that order, the runs holding as many buildings each as the tiles allow (ownerOf): rank 0's
 * run holds rank0ShareOf the buildings, each other rank's an equal part of the rest. The owner
 * is a pure function of the tile id and of each tile's building count and footprint vertices,
 * which every rank counts from the same input. A rank's shards are thus one compact region (a
 * Z-order curve's run), and its share of the buildings, which it meshes and holds the
 * footprints of, is about 1/N (rank 0's less, as it holds the writer's tables).
 */
class ShardGrid {
  public:
    /** The level grows with the rank count so every rank gets at least 8 blocks: level 5
     *  (1,024 tiles) up to 8 ranks. */
    ShardGrid(const SourceData &data, int ranks);
    /** Tiles alike (no buildings), rank 0's run `rank0Share` of them (< 0: 1/N). */
    ShardGrid(const std::array<double, 4> &extentM, int level, int ranks, double rank0Share = -1.0);
    int level() const { return mLevel; }
    std::uint32_t shardOf(glm::dvec2 pointM) const;
    int ownerOf(std::uint32_t shard) const {
        return shard < mOwner.size() ? mOwner[shard] : mRanks - 1;
    }
    int ownerOfPoint(glm::dvec2 pointM) const { return ownerOf(shardOf(pointM)); }
    const std::array<double, 4> &extentM() const { return mExtent; }
    /** Rank 0's part of the buildings (of the tiles, without buildings). */
    double rank0Share() const { return mRank0Share; }

  private:
    /** The runs: `weight` per tile (building counts; none: every tile alike). */
    void deal(const std::vector<double> &weight);
    std::array<double, 4> mExtent{};
    int mLevel = 5, mRanks = 1;
    double mRank0Share = 1.0;
    std::vector<int> mOwner; ///< per tile
};

/**
 * Input sharding: every rank reads the whole input, then keeps only the buildings whose shard
 * it owns (ShardGrid of `data` and the rank count, by centroid, fixed in Holding::shards).
 * Rank 0, which writes every feature and so computes what needs every building (the cell
 * statistics, the landmark test, the LOA scale, the sparse cells' groups, the job order),
 * keeps every building's record and name, without the others' footprints and meshes
 * (Building::away). Another rank keeps its own buildings only (Holding::buildings): the owner is
 * the rank that assigns a building to its cell and meshes it; the few footprints others need
 * travel (landmarks to every rank, a sparse cell's to the rank closing it). Nothing to do in
 * one process. Returns how many footprints this rank kept.
 */
std::size_t keepOwnShards(SourceData &data, const Split &split);

/** What lendFootprints gives each rank. */
struct Lent {
    /** The needs of each item this rank's group makes (the others' empty). */
    std::vector<std::vector<std::uint32_t>> needs;
    /** The footprints of those this rank does not hold, by building index. */
    std::unordered_map<std::uint32_t, Polygon> footprints;
};

/** Footprints to the ranks that close them: item j (a part of a sparse cell) needs the
 *  footprints of the buildings `needs[j]` (read on rank 0 only, which alone holds every
 *  record) and is made by a rank of group `group[j]` (whichever takes it from the group's
 *  counter: mapShared). Rank 0 sends each rank its group's needs and which of its footprints
 *  go where; the owner of each building's shard sends its footprint to every other rank of the
 *  groups that need it. Collective; throws std::runtime_error when one does not arrive. */
Lent lendFootprints(const SourceData &data, const std::vector<std::vector<std::uint32_t>> &needs,
                    const std::vector<int> &group, const Split &split);

/**
 * Line sharding, after keepOwnShards and the sea: a rank other than 0 keeps the geometry (and
 * names) of the roads and areas whose job it makes (by the shard of LineSummary::pointM, as
 * buildScene deals them), of the waters meeting its own woods (cut out of them), and of what
 * every rank keeps (Holding::linesKept): the coastlines (the sea is cut from them first),
 * and the linework of the thresholds computed over the whole extent (within
 * Settings::cellWindowVertices by definition: the roads of the lowest such weight and up, and
 * every area). The others keep their summary only (Holding::roadsAway, areasAway): the cell windows
 * are dealt to the ranks, not to the nodes (RanksAsGroups), and their lines travel to the rank
 * computing them (lendLines). Rank 0, which writes the road network, the labels and every
 * feature, keeps every line. Sets Holding::linesKept on every rank; nothing to do in one
 * process. Returns how many roads and areas this rank holds.
 */
std::size_t keepOwnLinework(SourceData &data, const Settings &settings, const Split &split);

/** The lines lent to this rank for one map: the geometry of those its group's items reach and
 *  it does not hold, by road or area index. */
struct LentLines {
    std::unordered_map<std::uint32_t, std::vector<glm::dvec2>> roads;
    std::unordered_map<std::uint32_t, Polygon> areas;
};

/** Lines to the groups whose items reach them: the items of group g reach the roads
 *  `roadsOf[g]` and the areas `areasOf[g]` (indices; every rank passes the same lists, as it
 *  deals the items alike). The owner of each line (the rank owning the shard of its point,
 *  which holds it) sends it to every other rank of the group, unless every rank keeps it
 *  (Holding::linesKept). Collective where lines were dropped (nothing to do otherwise);
 *  throws std::runtime_error when one does not arrive. */
LentLines lendLines(const SourceData &data, const std::vector<std::vector<std::uint32_t>> &roadsOf,
                    const std::vector<std::vector<std::uint32_t>> &areasOf, const Split &split);

/** The workers of a map over every rank: the ranks times their threads. */
inline int workersOf(const Split &split, int threads) { return split.size() * threads; }

/** What rank 0 writes (`write(w)`, called on rank 0 only), on every rank. Collective. */
template <typename Write> std::vector<std::uint8_t> fromRank0(const Split &split, Write &&write) {
    if (split.size() <= 1) return {};
    wire::Writer w;
    if (split.rank() == 0) write(w);
    auto all =
        split.allGather(split.rank() == 0 ? std::move(w.bytes()) : std::vector<std::uint8_t>{});
    return std::move(all[0]);
}

/** Owners for items of uneven, estimated cost that need no locality: largest first to the
 *  least loaded rank (ties: the earlier item, the lower rank). A pure function of the costs and
 *  the rank count. */
std::vector<int> dealLargestFirst(const std::vector<double> &costs, int ranks);

/** How many ranks each item of a map was computed on, for the report. */
struct SplitLoad {
    std::vector<std::uint64_t> itemsPerRank;
};

namespace detail {

using Clock = std::chrono::steady_clock;
/** A map's times for the load report (Split::addTimes): computing until `computed`, then the
 *  exchange until now, of it decoding since `gathered`. */
inline void addMapTimes(const Split &split, Clock::time_point start, Clock::time_point computed,
                        Clock::time_point gathered) {
    const auto end = Clock::now();
    split.addTimes(std::chrono::duration<double>(computed - start).count(),
                   std::chrono::duration<double>(end - computed).count(),
                   std::chrono::duration<double>(end - gathered).count());
}

/** The exchange of a map: this rank's results (the indices `mine`) go to every rank, and the
 *  others' arrive in `out`. `madeBy(i, r)` says whether rank r may have made item i; each
 *  item must arrive once, from such a rank, and every item must be made somewhere. */
template <typename T, typename MadeBy>
void exchangeResults(const Split &split, std::vector<T> &out, const std::vector<std::size_t> &mine,
                     MadeBy &&madeBy, std::chrono::steady_clock::time_point start,
                     SplitLoad *load) {
    const std::size_t n = out.size();
    const auto computed = std::chrono::steady_clock::now();
    using wire::read, wire::write; // and, by argument-dependent lookup, those beside T
    wire::Writer w;
    w.pod(std::uint64_t(mine.size()));
    for (std::size_t i : mine) {
        w.pod(std::uint64_t(i));
        write(w, out[i]);
    }
    // Exact: the spare capacity of growth by doubling (up to half) would be held through the
    // exchange. Each rank's bytes are freed as soon as they are decoded, this rank's at once.
    w.bytes().shrink_to_fit();
    auto all = split.allGather(std::move(w.bytes()));
    std::vector<std::uint8_t>().swap(all[std::size_t(split.rank())]);
    const auto gathered = std::chrono::steady_clock::now();
    if (load) load->itemsPerRank.assign(all.size(), 0);
    std::vector<bool> seen(n, false);
    for (std::size_t i : mine)
        seen[i] = true;
    std::size_t made = mine.size();
    for (std::size_t r = 0; r < all.size(); ++r) {
        if (int(r) == split.rank()) {
            if (load) load->itemsPerRank[r] = mine.size();
            continue;
        }
        wire::Reader rd(all[r]);
        std::uint64_t count = 0;
        rd.pod(count);
        for (std::uint64_t k = 0; k < count && rd.ok(); ++k) {
            std::uint64_t i = n;
            if (!rd.pod(i) || i >= n || seen[i] || !madeBy(std::size_t(i), int(r)) ||
                !read(rd, out[i]))
                break;
            seen[i] = true;
            ++made;
        }
        if (!rd.ok() || !rd.done())
            throw std::runtime_error("rank " + std::to_string(r) +
                                     " sent results that do not decode");
        std::vector<std::uint8_t>().swap(all[r]);
        if (load) load->itemsPerRank[r] = count;
    }
    if (made != n)
        throw std::runtime_error("a map's exchange holds " + std::to_string(made) + " of " +
                                 std::to_string(n) + " results");
    addMapTimes(split, start, computed, gathered);
}

} // namespace detail

/**
 * out[i] = fn(i) for every i in [0, n). Rank r calls fn only for the i with owner(i) == r, on
 * `threads` threads; then the results travel (wire::write / wire::read of T) so every rank
 * holds all n. One process calls fn for every i without copying. fn must be a pure function of
 * i and of state every rank holds alike. Throws std::runtime_error if a rank's bytes do not
 * decode (a transport fault, never a data error: those travel inside T).
 */
template <typename T, typename Owner, typename Fn>
std::vector<T> mapOwned(const Split &split, std::size_t n, Owner &&owner, int threads, Fn &&fn,
                        SplitLoad *load = nullptr) {
    std::vector<T> out(n);
    if (split.size() <= 1) {
        parallelFor(n, threads, [&](std::size_t i) { out[i] = fn(i); });
        if (load) load->itemsPerRank = {std::uint64_t(n)};
        return out;
    }
    const auto start = std::chrono::steady_clock::now();
    std::vector<std::size_t> mine;
    for (std::size_t i = 0; i < n; ++i)
        if (owner(i) == split.rank()) mine.push_back(i);
    parallelFor(mine.size(), threads, [&](std::size_t k) { out[mine[k]] = fn(mine[k]); });
    detail::exchangeResults(
        split, out, mine, [&](std::size_t i, int r) { return owner(i) == r; }, start, load);
    return out;
}

/**
 * mapOwned for items that need no locality and whose costs are only estimates (a threshold's
 * cells, a cell's block): the items are dealt to the groups by `costs` (dealLargestFirst),
 * and the ranks of a group take theirs costliest first from the group's counter, each as soon
 * as it is free. A rank slowed by a noisy neighbour, or holding an item dearer than its
 * estimate, simply takes fewer. Who made an item changes nothing but the time: the results are
 * those of fn, so the output is the same for any rank count, as with mapOwned.
 */
template <typename T, typename Fn>
std::vector<T> mapShared(const Split &split, const std::vector<double> &costs, int threads, Fn &&fn,
                         SplitLoad *load = nullptr) {
    const std::size_t n = costs.size();
    std::vector<T> out(n);
    const auto start = std::chrono::steady_clock::now();
    const std::vector<int> group = dealLargestFirst(costs, split.size() <= 1 ? 1 : split.groups());
    std::vector<std::size_t> queue; // this group's items, costliest first
    for (std::size_t i = 0; i < n; ++i)
        if (split.size() <= 1 || group[i] == split.groupOf(split.rank())) queue.push_back(i);
    std::stable_sort(queue.begin(), queue.end(),
                     [&](std::size_t a, std::size_t b) { return costs[a] > costs[b]; });
    if (split.size() <= 1) {
        parallelFor(n, threads, [&](std::size_t k) { out[queue[k]] = fn(queue[k]); });
        if (load) load->itemsPerRank = {std::uint64_t(n)};
        return out;
    }
    split.startShared();
    const std::size_t workers = std::size_t(std::max(threads, 1));
    std::vector<std::vector<std::size_t>> took(workers);
    parallelFor(workers, threads, [&](std::size_t t) {
        for (std::uint64_t k = split.takeShared(); k < queue.size(); k = split.takeShared()) {
            out[queue[k]] = fn(queue[k]);
            took[t].push_back(queue[k]);
        }
    });
    std::vector<std::size_t> mine;
    for (const auto &t : took)
        mine.insert(mine.end(), t.begin(), t.end());
    std::sort(mine.begin(), mine.end());
    detail::exchangeResults(
        split, out, mine, [&](std::size_t i, int r) { return group[i] == split.groupOf(r); }, start,
        load);
    return out;
}

} // namespace loamap::prep
