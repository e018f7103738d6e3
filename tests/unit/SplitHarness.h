// SPDX-License-Identifier: MIT
// The work split in one process, for the SplitTest cases: N "ranks" as threads that
// exchange through memory (ThreadSplit), and a synthetic city whose blocks, landmarks and roads
// straddle shard boundaries.
#pragma once

#include "features/scene.h"
#include "generalize/generalize.h"
#include "model/model.h"
#include "pipeline/pipeline.h"
#include "split/Split.h"

#include <loamap/pack/PackWriter.h>

#include <algorithm>
#include <atomic>
#include <barrier>
#include <fstream>
#include <functional>
#include <iterator>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace loamap::splittest {

using namespace loamap::prep;

// Ranks as threads: each collective writes into a shared table, waits for every rank, reads,
// and waits again before the table is reused.
class ThreadSplit final : public Split {
  public:
    struct Shared {
        /** `groupOf` empty: every rank a group of its own (the default Split). */
        explicit Shared(int n, std::vector<int> groupOf = {})
            : ranks(n), sync(n), table(std::size_t(n)), groupOf(std::move(groupOf)),
              counters(std::size_t(n)) {}
        int ranks;
        std::barrier<> sync;
        std::vector<std::vector<std::vector<std::uint8_t>>> table; // [from][to]
        std::vector<int> groupOf;
        std::vector<std::atomic<std::uint64_t>> counters; // one per group
    };
    ThreadSplit(Shared &shared, int rank) : mShared(shared), mRank(rank) {}
    int rank() const override { return mRank; }
    int size() const override { return mShared.ranks; }
    int groups() const override {
        return mShared.groupOf.empty()
                   ? size()
                   : *std::max_element(mShared.groupOf.begin(), mShared.groupOf.end()) + 1;
    }
    int groupOf(int rank) const override {
        return mShared.groupOf.empty() ? rank : mShared.groupOf[std::size_t(rank)];
    }
    void startShared() const override {
        mShared.sync.arrive_and_wait();
        mShared.counters[std::size_t(groupOf(mRank))] = 0; // every rank of the group stores 0
        mShared.sync.arrive_and_wait();
    }
    std::uint64_t takeShared() const override {
        return mShared.counters[std::size_t(groupOf(mRank))]++;
    }
    std::vector<std::vector<std::uint8_t>>
    allGather(std::vector<std::uint8_t> mine) const override {
        std::vector<std::vector<std::uint8_t>> perRank(static_cast<std::size_t>(size()), mine);
        return allToAll(std::move(perRank));
    }
    std::vector<std::vector<std::uint8_t>>
    allToAll(std::vector<std::vector<std::uint8_t>> perRank) const override {
        perRank.resize(std::size_t(size()));
        mShared.table[std::size_t(mRank)] = std::move(perRank);
        mShared.sync.arrive_and_wait();
        std::vector<std::vector<std::uint8_t>> got(static_cast<std::size_t>(size()));
        for (int r = 0; r < size(); ++r)
            got[std::size_t(r)] = mShared.table[std::size_t(r)][std::size_t(mRank)];
        mShared.sync.arrive_and_wait();
        return got;
    }

  private:
    Shared &mShared;
    int mRank;
};

// Runs fn(split) on `ranks` threads (in the groups `groupOf`, default one each); returns each
// rank's result.
template <typename T>
std::vector<T> onRanks(int ranks, const std::function<T(const Split &)> &fn,
                       std::vector<int> groupOf = {}) {
    ThreadSplit::Shared shared(ranks, std::move(groupOf));
    std::vector<T> out(static_cast<std::size_t>(ranks));
    std::vector<std::thread> threads;
    for (int r = 0; r < ranks; ++r)
        threads.emplace_back([&, r] {
            ThreadSplit split(shared, r);
            out[std::size_t(r)] = fn(split);
        });
    for (std::thread &t : threads)
        t.join();
    return out;
}

// Runs fn(split) on `ranks` threads; returns each rank's std::runtime_error message, empty
// where it completed: the collective must complete on every rank, whichever rank fails.
inline std::vector<std::string> errorsOnRanks(int ranks,
                                              const std::function<void(const Split &)> &fn) {
    return onRanks<std::string>(ranks, [&](const Split &split) {
        try {
            fn(split);
        } catch (const std::runtime_error &e) {
            return std::string(e.what());
        }
        return std::string();
    });
}

// The pack `split` builds from `data` with `s`, as rank 0 writes it to `path` and reads it back:
// empty when the build or the write fails, {1} on the other ranks (only rank 0 writes).
inline std::vector<std::uint8_t> packBytesOnRank(const SourceData &data, const Settings &s,
                                                 const Split &split, const std::string &path) {
    auto built = buildPackFromData(data, s, {}, split);
    if (!built) return {};
    if (split.rank() != 0) return {1};
    if (!pack::writePack(path, built->manifest, built->blobs)) return {};
    std::ifstream in(path, std::ios::binary);
    return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in), {});
}

inline Polygon rect(double x0, double y0, double x1, double y1) {
    Polygon p;
    p.outer = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
    return p;
}

// 1.2 km square: a 12 x 12 street grid (every fourth line primary, every second secondary,
// the rest residential) plus a diagonal avenue, a park and a lake across several blocks, and
// in each block buildings of pseudo-random height with a tower in every fifth block. At shard
// level 5 a shard is ~37 m wide: every block, road and area crosses shard boundaries.
inline SourceData straddlingCity() {
    SourceData d;
    d.boundsM = {0, 0, 1200, 1200};
    std::uint64_t seed = 12345;
    auto rnd = [&] {
        seed = seed * 6364136223846793005ull + 1442695040888963407ull;
        return double(seed >> 11) / double(1ull << 53);
    };
    auto road = [&](std::vector<glm::dvec2> line, int w, std::int64_t id) {
        Road r;
        r.osmId = id;
        r.line = std::move(line);
        r.weight = w;
        r.styleClass = std::uint8_t(w);
        r.name = "Street " + std::to_string(id);
        d.roads.push_back(r);
    };
    std::int64_t id = 1;
    for (int i = 0; i <= 12; ++i) {
        const double v = 100.0 * i;
        const int w = i % 4 == 0 ? 4 : i % 2 == 0 ? 3 : 1;
        road({{v, -5}, {v, 600}, {v, 1205}}, w, id++);
        road({{-5, v}, {600, v}, {1205, v}}, w, id++);
    }
    road({{-5, -5}, {1205, 1205}}, 5, id++);
    Area park;
    park.osmId = id++;
    park.polygon = rect(420, 130, 690, 370);
    park.cls = AreaClass::Green;
    park.name = "Park";
    d.areas.push_back(park);
    Area lake;
    lake.osmId = id++;
    lake.polygon = rect(730, 720, 980, 890);
    lake.cls = AreaClass::Water;
    d.areas.push_back(lake);
    for (int j = 0; j < 12; ++j)
        for (int i = 0; i < 12; ++i) {
            const double x = 100.0 * i, y = 100.0 * j;
            for (int k = 0; k < 6; ++k) {
                const double bx = x + 12 + 26 * (k % 3), by = y + 15 + 40 * (k / 3);
                Building b;
                b.osmId = 100000 + id++;
                b.setFootprint(rect(bx, by, bx + 18 + 4 * rnd(), by + 22 + 6 * rnd()));
                b.heightM = 8 + 10 * rnd();
                if ((i + 12 * j) % 5 == 0 && k == 4) b.heightM = 60 + 40 * rnd(); // towers
                b.areaM2 = area(b.footprint());
                b.centroidM = centroid(b.footprint());
                if (b.heightM > 60) b.setName("Tower " + std::to_string(b.osmId));
                d.buildings.push_back(b);
            }
        }
    // Drop what lies inside the park and lake: open areas hold no buildings.
    std::erase_if(d.buildings, [](const Building &b) {
        const glm::dvec2 c = b.centroidM;
        return (c.x > 410 && c.x < 700 && c.y > 120 && c.y < 380) ||
               (c.x > 720 && c.x < 990 && c.y > 710 && c.y < 900);
    });
    d.originLatDeg = 60.17, d.originLonDeg = 24.94;
    return d;
}

inline Settings settings() {
    Settings s;
    s.threads = 1; // the ranks are the threads here
    s.labels = false;
    return s;
}

/** A rank's scene as loamap-pack-mpi makes it: its own shards' buildings only, generalized
 *  and meshed on `split`. Collective. */
inline Scene sceneOnRank(const SourceData &data, const Settings &s, const Split &split) {
    SourceData mine = data;
    keepOwnShards(mine, split);
    const Generalization g = generalize(mine, s, split);
    return buildScene(mine, g, s, split);
}

inline bool samePolygons(const std::vector<Polygon> &a, const std::vector<Polygon> &b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (a[i].outer != b[i].outer || a[i].holes != b[i].holes) return false;
    }
    return true;
}

} // namespace loamap::splittest
