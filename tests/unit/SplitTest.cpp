// SPDX-License-Identifier: MIT
// The work split in one process: N "ranks" as threads that exchange through
// memory (ThreadSplit), so the sanitizer builds check what loamap-pack-mpi relies on. A
// synthetic city whose blocks, landmarks and roads straddle shard boundaries gives the same
// cells, landmarks, hierarchy and pack bytes on 1, 2 and 3 ranks. (The MPI transport itself is
// tested end to end by the mpi_* ctest cases on the bundled cities.)
#include "split/Split.h"

#include "SplitHarness.h"
#include "features/scene.h"
#include "generalize/generalize.h"
#include "model/model.h"
#include "pipeline/pipeline.h"
#include "split/ToWriter.h"
#include "text/Shaper.h"
#include "tiles/tiles.h"

#include <loamap/pack/PackWriter.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <barrier>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <mutex>
#include <thread>

using namespace loamap;
using namespace loamap::prep;
using namespace loamap::splittest;

TEST(SplitTest, ShardsAreAPureFunctionOfTheTile) {
    const ShardGrid grid(std::array<double, 4>{0, 0, 1000, 1000}, 5, 3);
    EXPECT_EQ(grid.shardOf({0, 0}), 0u);
    EXPECT_EQ(grid.shardOf({-50, -50}), 0u);        // outside: the nearest edge tile
    EXPECT_EQ(grid.shardOf({999.9, 999.9}), 1023u); // the last Morton code of 32 x 32
    EXPECT_EQ(grid.shardOf({5000, 5000}), 1023u);
    EXPECT_EQ(grid.shardOf({40, 0}), 1u);
    EXPECT_EQ(grid.shardOf({0, 40}), 2u);
    // Without buildings every tile weighs alike: three equal runs in Morton order.
    for (std::uint32_t s = 0; s < 1024; ++s)
        EXPECT_EQ(grid.ownerOf(s), int((s + 0.5) / 1024.0 * 3.0));
    // With them, rank 0's run holds rank0ShareOf the buildings and the others equal parts of
    // the rest, to within the fullest tile.
    const SourceData city = straddlingCity();
    const ShardGrid byCount(city, 3);
    const double share0 = rank0ShareOf(city, 3);
    EXPECT_DOUBLE_EQ(byCount.rank0Share(), share0);
    std::vector<std::size_t> perTile(1024, 0), perRank(3, 0);
    for (const Building &b : city.buildings)
        perTile[byCount.shardOf(b.centroidM)]++,
            perRank[std::size_t(byCount.ownerOfPoint(b.centroidM))]++;
    const std::size_t fullest = *std::max_element(perTile.begin(), perTile.end());
    const double n = double(city.buildings.size());
    EXPECT_NEAR(double(perRank[0]), share0 * n, double(fullest));
    for (std::size_t r = 1; r < 3; ++r)
        EXPECT_NEAR(double(perRank[r]), (1.0 - share0) / 2.0 * n, double(fullest)) << r;
    for (std::uint32_t s = 1; s < 1024; ++s)
        EXPECT_LE(byCount.ownerOf(s - 1), byCount.ownerOf(s)) << "one run each";
    // More ranks: a finer level, so each still gets blocks.
    EXPECT_EQ(ShardGrid(straddlingCity(), 8).level(), 5);
    EXPECT_GT(ShardGrid(straddlingCity(), 64).level(), 5);
}

TEST(SplitTest, RankZeroOwnsLessByTheWritersTables) {
    // Rectangles: 4 footprint vertices a building, so the writer's tables per building are
    // T = 232 bytes (record 80, feature 96, item 56) against S = 4 x 256 bytes held by the owner.
    const SourceData city = straddlingCity();
    const double t = double(sizeof(Building) + sizeof(pack::Feature) + sizeof(ItemMesh));
    const double s = 4.0 * kOwnerBytesPerFootprintVertex;
    EXPECT_DOUBLE_EQ(rank0ShareOf(city, 1), 1.0);
    for (const int ranks : {2, 3, 4}) {
        const double s0 = rank0ShareOf(city, ranks);
        EXPECT_GT(s0, 0.0) << ranks;
        EXPECT_LT(s0, 1.0 / ranks) << ranks;
        // Rank 0's tables and share hold as much as another rank's share.
        EXPECT_NEAR(t + s0 * s, (1.0 - s0) * s / (ranks - 1), 1e-9 * s) << ranks;
    }
    EXPECT_GT(rank0ShareOf(city, 2), rank0ShareOf(city, 3)); // less with every rank
    // From (N - 1) T >= S on, none: rank 0 only gathers and writes.
    const int none = int(std::ceil(s / t)) + 1;
    EXPECT_EQ(rank0ShareOf(city, none), 0.0);
    const ShardGrid shards(city, none);
    for (const Building &b : city.buildings)
        ASSERT_NE(shards.ownerOfPoint(b.centroidM), 0);
    // Without footprints (nothing an owner holds to weigh): a fair share.
    SourceData bare;
    EXPECT_DOUBLE_EQ(rank0ShareOf(bare, 4), 0.25);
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

// Results only the writer needs: rank 0 holds every one, another rank its own; the summaries
// are on every rank, in one process too.
TEST(SplitTest, TheWriterHoldsEveryResultAndEveryRankEverySummary) {
    using Held = std::pair<std::vector<std::vector<Polygon>>, std::vector<std::uint32_t>>;
    const auto owner = [](std::size_t i) { return int((i * 7) % 3); };
    auto map = [&](const Split &split) {
        return mapOwnedToWriter<std::vector<Polygon>, std::uint32_t>(
            split, 20, owner, 2,
            [](std::size_t i) { return std::vector<Polygon>(i % 3 + 1, rect(0, 0, double(i), 2)); },
            [](std::size_t i, const std::vector<Polygon> &v) {
                return std::uint32_t(10 * i + v.size());
            });
    };
    std::vector<Held> runs = onRanks<Held>(3, map);
    runs.push_back(map(Split::local())); // as rank 0
    for (std::size_t r = 0; r < runs.size(); ++r) {
        const auto &[values, sums] = runs[r];
        ASSERT_EQ(values.size(), 20u);
        ASSERT_EQ(sums.size(), 20u);
        for (std::size_t i = 0; i < 20; ++i) {
            EXPECT_EQ(sums[i], 10 * i + i % 3 + 1) << "rank " << r << ", item " << i;
            const bool held = r == 0 || r == 3 || owner(i) == int(r);
            ASSERT_EQ(values[i].size(), held ? i % 3 + 1 : 0u) << "rank " << r << ", item " << i;
            if (held) {
                EXPECT_EQ(values[i][0].outer[1].x, double(i));
            }
        }
    }
}

namespace {
// A result whose bytes do not decode when it is 7 (a transport fault, as mapOwned sees one).
struct Fragile {
    std::uint32_t v = 0;
};
void write(wire::Writer &w, const Fragile &f) { w.pod(f.v); }
bool read(wire::Reader &r, Fragile &f) { return r.pod(f.v) && f.v != 7; }
} // namespace

// Rank 0 says which rank sent results that do not decode; the others, which receive only the
// summaries, complete.
TEST(SplitTest, AResultThatDoesNotDecodeOnTheWriterIsAnError) {
    const auto owner = [](std::size_t i) { return int(i % 3); };
    const auto errors = errorsOnRanks(3, [&](const Split &split) {
        mapOwnedToWriter<Fragile, std::uint8_t>(
            split, 12, owner, 1, [](std::size_t i) { return Fragile{std::uint32_t(i)}; },
            [](std::size_t, const Fragile &) { return std::uint8_t(1); });
    });
    EXPECT_NE(errors[0].find("rank 1 sent results that do not decode"), std::string::npos)
        << errors[0];
    EXPECT_EQ(errors[1], "");
    EXPECT_EQ(errors[2], "");
}

TEST(SplitTest, StraddlingCityGivesTheSameCellsLandmarksAndHierarchyOnAnyRankCount) {
    const SourceData data = straddlingCity();
    Settings every = settings();
    every.allLoas = true; // the whole hierarchy, also the LOAs beyond the reach
    const Generalization one = generalize(data, every);
    ASSERT_GE(one.cellLoas.size(), 3u);
    ASSERT_GE(one.landmarks.size(), 10u);
    bool someLevel = false;
    for (const LandmarkInfo &l : one.landmarks)
        someLevel = someLevel || l.level > 0;
    EXPECT_TRUE(someLevel) << "the Delaunay vote should raise some towers";
    for (int ranks : {2, 3}) {
        // Each rank with its own shards' footprints only, as in loamap-pack-mpi.
        struct Ran {
            Generalization g;
            std::optional<Holding::Buildings> held;
        };
        const auto all = onRanks<Ran>(ranks, [&](const Split &split) {
            SourceData mine = data;
            keepOwnShards(mine, split);
            Ran ran{generalize(mine, every, split), holdingOf(split).buildings};
            return ran;
        });
        for (int r = 0; r < ranks; ++r) {
            SCOPED_TRACE("rank " + std::to_string(r) + " of " + std::to_string(ranks));
            const Generalization &g = all[std::size_t(r)].g;
            // Rank 0 holds every building; another rank its own only, and their cells.
            const auto &held = all[std::size_t(r)].held;
            ASSERT_EQ(held.has_value(), r != 0);
            if (r == 0)
                EXPECT_EQ(g.buildingCell, one.buildingCell);
            else {
                ASSERT_EQ(g.buildingCell.size(), held->indices.size());
                EXPECT_LT(held->indices.size(), data.buildings.size() * 2 / 3);
                for (std::size_t k = 0; k < held->indices.size(); ++k)
                    EXPECT_EQ(g.buildingCell[k], one.buildingCell[held->indices[k]]);
            }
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
            ASSERT_EQ(g.landmarks.size(), one.landmarks.size());
            for (std::size_t i = 0; i < g.landmarks.size(); ++i) {
                EXPECT_EQ(g.landmarks[i].building, one.landmarks[i].building);
                EXPECT_EQ(g.landmarks[i].level, one.landmarks[i].level);
                EXPECT_EQ(g.landmarks[i].weight, one.landmarks[i].weight);
                EXPECT_EQ(g.landmarks[i].dEndM, one.landmarks[i].dEndM);
                EXPECT_EQ(g.landmarks[i].radiusM, one.landmarks[i].radiusM);
                EXPECT_EQ(g.landmarks[i].dStartM, one.landmarks[i].dStartM);
                EXPECT_EQ(g.landmarks[i].name, one.landmarks[i].name);
                // Every rank holds each landmark's record, whoever holds the building.
                const Building &a = g.landmarks[i].record,
                               &b = data.buildings[one.landmarks[i].building];
                EXPECT_EQ(a.osmId, b.osmId);
                EXPECT_EQ(a.centroidM, b.centroidM);
                EXPECT_EQ(a.heightM, b.heightM);
                EXPECT_EQ(a.baseM, b.baseM);
                EXPECT_EQ(footprintBox(a), footprintBox(b));
                EXPECT_EQ(int(a.tagClass), int(b.tagClass));
                EXPECT_TRUE(a.footprint().outer.empty());
            }
            EXPECT_EQ(g.scale.edgesM, one.scale.edgesM);
        }
    }
}

TEST(SplitTest, StraddlingCityPackIsByteIdenticalOnAnyRankCount) {
    const std::filesystem::path dir = std::filesystem::path(LOAMAP_TEST_OUTPUT_DIR) / "split";
    std::filesystem::create_directories(dir);
    const SourceData city = straddlingCity();
    auto packBytes = [&](const Split &split, const std::string &name) {
        return packBytesOnRank(city, settings(), split, (dir / name).string());
    };
    const std::vector<std::uint8_t> one = packBytes(Split::local(), "one.loapack");
    ASSERT_GT(one.size(), 1000u);
    // Every rank a group of its own, and ranks that share work (a node of two, as
    // loamap-pack-mpi makes them): the shared maps too. On 6 ranks rank 0 owns no shard
    // (rank0ShareOf): it gathers, takes shared work and writes.
    ASSERT_EQ(rank0ShareOf(straddlingCity(), 6), 0.0);
    const std::vector<std::pair<int, std::vector<int>>> runs{
        {2, {}}, {3, {}}, {2, {0, 0}}, {3, {0, 0, 1}}, {6, {0, 0, 0, 1, 1, 1}}};
    for (const auto &run : runs) {
        const int ranks = run.first; // named: clang 14 does not capture bindings in lambdas
        const std::vector<int> &groups = run.second;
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
        before += m.geo().positions.size() + m.geo().prisms.size();
    }
    ASSERT_GT(before, 0u);
    TileSet kept;
    ASSERT_TRUE(tileSpan(view, 0, 0, data.boundsM, s, kept));
    ASSERT_GT(kept.blobs.size(), 6u);
    struct Run {
        std::vector<std::vector<std::uint8_t>> blobs;
        std::size_t left = 0;
        std::vector<pack::TileEntry> entries;
    };
    for (const int ranks : {1, 2, 3}) {
        const auto runs = onRanks<Run>(ranks, [&](const Split &split) -> Run {
            Scene mine = sceneOnRank(data, s, split); // rank 0: the others' as summaries
            std::vector<ItemMesh *> items;
            for (ItemMesh &m : mine.items)
                items.push_back(&m);
            TileSet tiles;
            if (!tileSpan(items, 0, 0, data.boundsM, s, tiles, 0.05, split)) return {};
            std::size_t left = 0;
            for (const ItemMesh &m : mine.items)
                left += m.geo().positions.size() + m.geo().normals.size() + m.geo().indices.size() +
                        m.geo().prisms.size();
            return {std::move(tiles.blobs), left, std::move(tiles.entries)};
        });
        for (int r = 0; r < ranks; ++r) {
            // Rank 0 writes the pack and holds every tile's bytes; the others none.
            const Run &run = runs[std::size_t(r)];
            if (r == 0) {
                EXPECT_TRUE(run.blobs == kept.blobs) << ranks << " ranks: the tiles differ";
            }
            ASSERT_EQ(run.blobs.size(), kept.blobs.size());
            for (std::size_t k = 0; r > 0 && k < kept.blobs.size(); ++k)
                EXPECT_TRUE(run.blobs[k].empty())
                    << "rank " << r << " of " << ranks << " holds tile " << k;
            // Rank 0 plans the tiles: every rank gets the same entries as one process.
            ASSERT_EQ(run.entries.size(), kept.entries.size());
            for (std::size_t k = 0; k < kept.entries.size(); ++k) {
                const pack::TileEntry &a = run.entries[k], &b = kept.entries[k];
                EXPECT_TRUE(a.level == b.level && a.x == b.x && a.y == b.y &&
                            a.boundsM == b.boundsM && a.triangleCount == b.triangleCount)
                    << "rank " << r << " of " << ranks << ": entry " << k;
            }
            EXPECT_EQ(run.left, 0u)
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
