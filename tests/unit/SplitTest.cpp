// SPDX-License-Identifier: MIT
// The work split of issue 16 in one process: N "ranks" as threads that exchange through
// memory (ThreadSplit), so the sanitizer builds check what loamap-pack-mpi relies on. A
// synthetic city whose blocks, landmarks and roads straddle shard boundaries gives the same
// cells, landmarks, hierarchy and pack bytes on 1, 2 and 3 ranks. (The MPI transport itself is
// tested end to end by the mpi_* ctest cases on the bundled cities.)
#include "split/Split.h"

#include "model.h"
#include "pipeline.h"
#include "text/Shaper.h"
#include "tiles.h"

#include <loamap/pack/PackWriter.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <barrier>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <mutex>
#include <thread>

using namespace loamap;
using namespace loamap::prep;

namespace {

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

Polygon rect(double x0, double y0, double x1, double y1) {
    Polygon p;
    p.outer = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
    return p;
}

// 1.2 km square: a 12 x 12 street grid (every fourth line primary, every second secondary,
// the rest residential) plus a diagonal avenue, a park and a lake across several blocks, and
// in each block buildings of pseudo-random height with a tower in every fifth block. At shard
// level 5 a shard is ~37 m wide: every block, road and area crosses shard boundaries.
SourceData straddlingCity() {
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
                b.footprint = rect(bx, by, bx + 18 + 4 * rnd(), by + 22 + 6 * rnd());
                b.heightM = 8 + 10 * rnd();
                if ((i + 12 * j) % 5 == 0 && k == 4) b.heightM = 60 + 40 * rnd(); // towers
                b.areaM2 = area(b.footprint);
                b.centroidM = centroid(b.footprint);
                if (b.heightM > 60) b.name = "Tower " + std::to_string(b.osmId);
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

Settings settings() {
    Settings s;
    s.threads = 1; // the ranks are the threads here
    s.labels = false;
    return s;
}

bool samePolygons(const std::vector<Polygon> &a, const std::vector<Polygon> &b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (a[i].outer != b[i].outer || a[i].holes != b[i].holes) return false;
    }
    return true;
}

} // namespace

TEST(SplitTest, ShardsAreAPureFunctionOfTheTile) {
    const ShardGrid grid(std::array<double, 4>{0, 0, 1000, 1000}, 5, 3);
    EXPECT_EQ(grid.shardOf({0, 0}), 0u);
    EXPECT_EQ(grid.shardOf({-50, -50}), 0u);        // outside: the nearest edge tile
    EXPECT_EQ(grid.shardOf({999.9, 999.9}), 1023u); // the last Morton code of 32 x 32
    EXPECT_EQ(grid.shardOf({5000, 5000}), 1023u);
    EXPECT_EQ(grid.shardOf({40, 0}), 1u);
    EXPECT_EQ(grid.shardOf({0, 40}), 2u);
    // Blocks of 4 x 4 shards stay on one rank; the ranks take blocks in turn.
    for (std::uint32_t s = 0; s < 1024; ++s)
        EXPECT_EQ(grid.ownerOf(s), int((s / 16) % 3));
    // More ranks: a finer level, so each still gets blocks.
    EXPECT_EQ(ShardGrid(straddlingCity(), 8).level(), 5);
    EXPECT_GT(ShardGrid(straddlingCity(), 64).level(), 5);
}

TEST(SplitTest, EveryRankHoldsEveryResult) {
    // The values themselves, on every rank.
    const auto values = onRanks<std::vector<std::vector<Polygon>>>(3, [](const Split &split) {
        return mapOwned<std::vector<Polygon>>(
            split, 20, [](std::size_t i) { return int((i * 7) % 3); }, 2,
            [](std::size_t i) { return std::vector<Polygon>(i % 3, rect(0, 0, double(i), 2)); });
    });
    for (const auto &v : values) {
        ASSERT_EQ(v.size(), 20u);
        for (std::size_t i = 0; i < 20; ++i) {
            ASSERT_EQ(v[i].size(), i % 3);
            if (!v[i].empty()) {
                EXPECT_EQ(v[i][0].outer[1].x, double(i));
            }
        }
    }
}

TEST(SplitTest, StraddlingCityGivesTheSameCellsLandmarksAndHierarchyOnAnyRankCount) {
    const SourceData data = straddlingCity();
    const Generalization one = generalize(data, settings());
    ASSERT_GE(one.cellLoas.size(), 3u);
    ASSERT_GE(one.landmarks.size(), 10u);
    bool someLevel = false;
    for (const LandmarkInfo &l : one.landmarks)
        someLevel = someLevel || l.level > 0;
    EXPECT_TRUE(someLevel) << "the Delaunay vote should raise some towers";
    for (int ranks : {2, 3}) {
        const auto all = onRanks<Generalization>(
            ranks, [&](const Split &split) { return generalize(data, settings(), split); });
        for (int r = 0; r < ranks; ++r) {
            SCOPED_TRACE("rank " + std::to_string(r) + " of " + std::to_string(ranks));
            const Generalization &g = all[std::size_t(r)];
            ASSERT_EQ(g.cellLoas.size(), one.cellLoas.size());
            for (std::size_t k = 0; k < g.cellLoas.size(); ++k) {
                ASSERT_EQ(g.cellLoas[k].cells.size(), one.cellLoas[k].cells.size());
                for (std::size_t c = 0; c < g.cellLoas[k].cells.size(); ++c) {
                    const Cell &a = g.cellLoas[k].cells[c], &b = one.cellLoas[k].cells[c];
                    EXPECT_TRUE(samePolygons(a.shape, b.shape)) << "LOA " << k + 1 << " cell " << c;
                    EXPECT_EQ(a.sumHA, b.sumHA);
                    EXPECT_EQ(a.sumA, b.sumA);
                    EXPECT_EQ(a.parent, b.parent);
                    EXPECT_EQ(a.sparse, b.sparse);
                }
            }
            EXPECT_EQ(g.buildingCell, one.buildingCell);
            ASSERT_EQ(g.landmarks.size(), one.landmarks.size());
            for (std::size_t i = 0; i < g.landmarks.size(); ++i) {
                EXPECT_EQ(g.landmarks[i].building, one.landmarks[i].building);
                EXPECT_EQ(g.landmarks[i].level, one.landmarks[i].level);
                EXPECT_EQ(g.landmarks[i].weight, one.landmarks[i].weight);
                EXPECT_EQ(g.landmarks[i].dEndM, one.landmarks[i].dEndM);
            }
            EXPECT_EQ(g.scale.edgesM, one.scale.edgesM);
        }
    }
}

TEST(SplitTest, StraddlingCityPackIsByteIdenticalOnAnyRankCount) {
    const std::filesystem::path dir = std::filesystem::path(LOAMAP_TEST_OUTPUT_DIR) / "split";
    std::filesystem::create_directories(dir);
    auto packBytes = [&](const Split &split, const std::string &name) -> std::vector<std::uint8_t> {
        auto built = buildPackFromData(straddlingCity(), settings(), {}, split);
        if (!built) return {};
        if (split.rank() != 0) return {1}; // only rank 0 writes
        const std::string path = (dir / name).string();
        if (!pack::writePack(path, built->manifest, built->blobs)) return {};
        std::ifstream in(path, std::ios::binary);
        return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in), {});
    };
    const std::vector<std::uint8_t> one = packBytes(Split::local(), "one.loapack");
    ASSERT_GT(one.size(), 1000u);
    // Every rank a group of its own, and ranks that share work (a node of two, as
    // loamap-pack-mpi makes them): the shared maps too.
    const std::vector<std::pair<int, std::vector<int>>> runs{
        {2, {}}, {3, {}}, {2, {0, 0}}, {3, {0, 0, 1}}};
    for (const auto &[ranks, groups] : runs) {
        const auto all = onRanks<std::vector<std::uint8_t>>(
            ranks,
            [&](const Split &split) {
                return packBytes(split, "ranks" + std::to_string(ranks) + "g" +
                                            std::to_string(groups.size()) + ".loapack");
            },
            groups);
        EXPECT_TRUE(all[0] == one) << ranks << " ranks in " << (groups.empty() ? ranks : 2)
                                   << " groups: the pack differs from one process's";
        for (int r = 1; r < ranks; ++r)
            EXPECT_EQ(all[std::size_t(r)], std::vector<std::uint8_t>{1});
    }
}

TEST(SplitTest, SharedWorkIsMadeOnceAndHeldByEveryRank) {
    // 40 items of uneven cost, 4 ranks: every rank its own group (a static deal), or two
    // groups of two that take from one counter each. Every item is made exactly once, every
    // rank holds every result, and within a group the ranks take costliest first.
    std::vector<double> costs(40);
    for (std::size_t i = 0; i < costs.size(); ++i)
        costs[i] = double((i * 37) % 11) + (i == 7 ? 100.0 : 0.0);
    for (const std::vector<int> &groups : {std::vector<int>{}, std::vector<int>{0, 0, 1, 1}}) {
        std::vector<std::atomic<int>> made(costs.size());
        const auto values = onRanks<std::vector<std::vector<Polygon>>>(
            4,
            [&](const Split &split) {
                SplitLoad load;
                auto v = mapShared<std::vector<Polygon>>(
                    split, costs, 2,
                    [&](std::size_t i) {
                        made[i]++;
                        return std::vector<Polygon>(i % 3 + 1, rect(0, 0, double(i), 2));
                    },
                    &load);
                std::uint64_t total = 0;
                for (std::uint64_t n : load.itemsPerRank)
                    total += n;
                EXPECT_EQ(total, costs.size());
                return v;
            },
            groups);
        for (std::size_t i = 0; i < costs.size(); ++i)
            EXPECT_EQ(made[i].load(), 1) << "item " << i;
        for (const auto &v : values) {
            ASSERT_EQ(v.size(), costs.size());
            for (std::size_t i = 0; i < costs.size(); ++i) {
                ASSERT_EQ(v[i].size(), i % 3 + 1);
                EXPECT_EQ(v[i][0].outer[1].x, double(i));
            }
        }
    }
    // One process: every item, in its slot.
    std::vector<int> calls(costs.size(), 0);
    const auto one = mapShared<std::vector<Polygon>>(Split::local(), costs, 1, [&](std::size_t i) {
        calls[i]++;
        return std::vector<Polygon>(1, rect(0, 0, double(i), 1));
    });
    for (std::size_t i = 0; i < costs.size(); ++i)
        EXPECT_TRUE(calls[i] == 1 && one[i][0].outer[1].x == double(i)) << "item " << i;
}

TEST(SplitTest, CostliestItemsAreDealtFirst) {
    // Largest first to the least loaded rank; ties to the earlier item and the lower rank.
    EXPECT_EQ(dealLargestFirst({5, 1, 4, 1, 3}, 2), (std::vector<int>{0, 0, 1, 0, 1}));
    EXPECT_EQ(dealLargestFirst({1, 1, 1}, 3), (std::vector<int>{0, 1, 2}));
    EXPECT_EQ(dealLargestFirst({2, 2}, 1), (std::vector<int>{0, 0}));
}

// Tiling frees what it has encoded or sent (on every rank the last tiles would otherwise be
// encoded on top of every mesh of the city), and the tiles stay those of the const overload,
// which keeps the meshes.
TEST(SplitTest, TilingReleasesEachItemsGeometryOnceEncodedOrSent) {
    const SourceData data = straddlingCity();
    Settings s = settings();
    s.maxTileTriangles = 300; // many tiles, so that ranks send each other items
    const Generalization g = generalize(data, s);
    const Scene scene = buildScene(data, g, s);
    std::vector<const ItemMesh *> view;
    std::size_t before = 0;
    for (const ItemMesh &m : scene.items) {
        view.push_back(&m);
        before += m.positions.size() + m.prisms.size();
    }
    ASSERT_GT(before, 0u);
    TileSet kept;
    ASSERT_TRUE(tileSpan(view, 0, 0, data.boundsM, s, kept));
    ASSERT_GT(kept.blobs.size(), 6u);
    using Run = std::pair<std::vector<std::vector<std::uint8_t>>, std::size_t>;
    for (const int ranks : {1, 2, 3}) {
        const auto runs = onRanks<Run>(ranks, [&](const Split &split) -> Run {
            Scene mine = buildScene(data, g, s, split); // remote items are summaries here
            std::vector<ItemMesh *> items;
            for (ItemMesh &m : mine.items)
                items.push_back(&m);
            TileSet tiles;
            if (!tileSpan(items, 0, 0, data.boundsM, s, tiles, 0.05, split)) return {};
            std::size_t left = 0;
            for (const ItemMesh &m : mine.items)
                left += m.positions.size() + m.normals.size() + m.indices.size() + m.prisms.size();
            return {std::move(tiles.blobs), left};
        });
        for (int r = 0; r < ranks; ++r) {
            EXPECT_TRUE(runs[std::size_t(r)].first == kept.blobs)
                << "rank " << r << " of " << ranks << ": the tiles differ";
            EXPECT_EQ(runs[std::size_t(r)].second, 0u)
                << "rank " << r << " of " << ranks << " still holds geometry after tiling";
        }
    }
}

// The glyphs of the labels are rasterized shared out (ranks, and threads with fonts of their
// own): every rank gets the atlas one thread makes.
TEST(SplitTest, GlyphsRasterizedSharedOutGiveTheOneThreadAtlas) {
    const std::vector<std::string> texts{"Boulevard des Moulins", "Монако", "Piazza 1234",
                                         "Straße 7", "Théâtre"};
    auto atlasOf = [&](const Split &split, int threads) -> pack::GlyphAtlas {
        auto shaper = Shaper::open(defaultLabelFont(), defaultFallbackFont());
        if (!shaper) return {};
        for (const std::string &t : texts)
            (void)shaper->shape(t);
        return shaper->atlas(split, threads);
    };
    const pack::GlyphAtlas one = atlasOf(Split::local(), 1);
    ASSERT_GT(one.glyphs.size(), 30u);
    auto same = [](const pack::GlyphAtlas &a, const pack::GlyphAtlas &b) {
        if (a.width != b.width || a.height != b.height || a.pixels != b.pixels ||
            a.glyphs.size() != b.glyphs.size())
            return false;
        for (std::size_t i = 0; i < a.glyphs.size(); ++i)
            if (std::memcmp(&a.glyphs[i], &b.glyphs[i], sizeof(pack::GlyphInfo)) != 0) return false;
        return true;
    };
    EXPECT_TRUE(same(atlasOf(Split::local(), 3), one)) << "three threads";
    for (const auto &groups : {std::vector<int>{}, std::vector<int>{0, 0}})
        for (const pack::GlyphAtlas &a : onRanks<pack::GlyphAtlas>(
                 2, [&](const Split &split) { return atlasOf(split, 2); }, groups))
            EXPECT_TRUE(same(a, one)) << "two ranks in " << (groups.empty() ? 2 : 1) << " groups";
}
