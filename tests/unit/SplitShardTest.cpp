// SPDX-License-Identifier: MIT
// Input sharding: each rank keeps its own shards' footprints, and those it needs to
// close a sparse cell's part arrive from their owners.
#include "SplitHarness.h"
#include "generalize/generalize.h"
#include "split/Split.h"
#include "split/TileSpans.h"
#include "split/ToWriter.h"
#include "terrain/terrain.h"
#include "tiles/tiles.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

using namespace loamap;
using namespace loamap::prep;
using namespace loamap::splittest;

namespace {

struct Kept {
    SourceData data;
    Holding held; ///< what the rank's split held of `data`
    std::size_t kept = 0;
    Lent lent;
};

// How many of `needs` rank `r` does not hold the footprint of.
std::size_t lacking(const Kept &k, const std::vector<std::uint32_t> &needs) {
    std::size_t n = 0;
    for (const std::uint32_t i : needs) {
        const auto slot = slotOf(k.data, k.held, i);
        n += !slot || k.data.buildings[*slot].away ? 1 : 0;
    }
    return n;
}

// `city` as `split`'s rank keeps it, with every footprint lost (Building::away) on rank `lost`.
SourceData keptLosing(const SourceData &city, const Split &split, int lost) {
    SourceData d = city;
    keepOwnShards(d, split);
    if (split.rank() == lost)
        for (Building &b : d.buildings)
            b.away = true;
    return d;
}

} // namespace

TEST(SplitTest, EachFootprintIsKeptByOneRankAndLentWhereItIsClosed) {
    const SourceData city = straddlingCity();
    const std::size_t n = city.buildings.size();
    ASSERT_GT(n, 500u);
    // Every rank a node of its own: item 0 closes every building on rank 1; item 1 the first
    // ten on rank 2; item 2 the first ten again on rank 1 (each footprint travels once per rank).
    std::vector<std::vector<std::uint32_t>> needs(3);
    for (std::uint32_t i = 0; i < n; ++i)
        needs[0].push_back(i);
    for (std::uint32_t i = 0; i < 10; ++i)
        needs[1].push_back(i), needs[2].push_back(i);
    const std::vector<int> group{1, 2, 1};
    const auto ranks = onRanks<Kept>(3, [&](const Split &split) {
        Kept k;
        k.data = city;
        k.kept = keepOwnShards(k.data, split);
        // Only rank 0 holds every record: the needs are read there alone.
        k.lent = lendFootprints(
            k.data, split.rank() == 0 ? needs : std::vector<std::vector<std::uint32_t>>{}, group,
            split);
        k.held = holdingOf(split);
        return k;
    });
    std::size_t total = 0;
    for (const Kept &k : ranks)
        total += k.kept;
    EXPECT_EQ(total, n);
    const ShardGrid shards(city, 3);
    // Rank 0 keeps every record, and every name (it writes every feature); another rank keeps
    // its own shards' buildings only, whole, with their indices among all.
    ASSERT_FALSE(ranks[0].held.buildings);
    ASSERT_EQ(ranks[0].data.buildings.size(), n);
    for (int r = 1; r < 3; ++r) {
        const SourceData &d = ranks[std::size_t(r)].data;
        const Holding &h = ranks[std::size_t(r)].held;
        ASSERT_TRUE(h.buildings) << "rank " << r;
        EXPECT_EQ(buildingCount(d, h), n);
        EXPECT_EQ(d.buildings.size(), ranks[std::size_t(r)].kept);
        EXPECT_TRUE(std::is_sorted(h.buildings->indices.begin(), h.buildings->indices.end()));
        EXPECT_EQ(h.buildings->commonSource, int(city.buildings[0].source));
        EXPECT_TRUE(h.shards) << "the shards of every building, for the rank that holds a part";
    }
    std::size_t named = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const Building &original = city.buildings[i];
        int holders = 0;
        for (int r = 0; r < 3; ++r) {
            const SourceData &d = ranks[std::size_t(r)].data;
            const Holding &h = ranks[std::size_t(r)].held;
            const auto slot = slotOf(d, h, i);
            if (!slot) {
                EXPECT_NE(r, 0);
                continue;
            }
            const Building &b = d.buildings[*slot];
            EXPECT_EQ(indexOf(h, *slot), i);
            // What rank 0 keeps is the same whoever holds the footprint.
            EXPECT_EQ(footprintBox(b), footprintBox(original));
            EXPECT_EQ(footprintVertices(b), original.footprint().outer.size());
            EXPECT_EQ(b.heightM, original.heightM);
            EXPECT_EQ(b.osmId, original.osmId);
            EXPECT_EQ(hasModelMesh(b), hasModelMesh(original));
            EXPECT_EQ(b.name(), original.name()) << "rank " << r;
            if (b.away) {
                EXPECT_EQ(r, 0);
                EXPECT_TRUE(b.footprint().outer.empty());
                continue;
            }
            ++holders;
            EXPECT_EQ(shards.ownerOfPoint(b.centroidM), r) << "building " << i;
            EXPECT_EQ(b.footprint().outer, original.footprint().outer);
        }
        EXPECT_EQ(holders, 1) << "building " << i;
        named += original.name().empty() ? 0 : 1;
    }
    EXPECT_GT(named, 5u) << "the city's towers are named";
    EXPECT_LE(sizeof(Building), 88u);
    // Each rank learns the needs of its group's items only.
    EXPECT_EQ(ranks[1].lent.needs,
              (std::vector<std::vector<std::uint32_t>>{needs[0], {}, needs[2]}));
    EXPECT_EQ(ranks[2].lent.needs, (std::vector<std::vector<std::uint32_t>>{{}, needs[1], {}}));
    EXPECT_EQ(ranks[0].lent.needs, (std::vector<std::vector<std::uint32_t>>(3)));
    // Rank 1 closes everything: it receives exactly the footprints it lacks, as they were.
    EXPECT_EQ(ranks[1].lent.footprints.size(), n - ranks[1].kept);
    for (const auto &[i, p] : ranks[1].lent.footprints) {
        EXPECT_FALSE(slotOf(ranks[1].data, ranks[1].held, i));
        EXPECT_EQ(p.outer, city.buildings[i].footprint().outer);
    }
    EXPECT_EQ(ranks[2].lent.footprints.size(), lacking(ranks[2], needs[1]));
    EXPECT_TRUE(ranks[0].lent.footprints.empty()) << "rank 0 closes nothing";
}

TEST(SplitTest, FootprintsAreLentToEveryRankOfTheNodeThatClosesThem) {
    // Ranks 0 and 1 share a node (group 0), rank 2 is alone: a part dealt to node 0 may be
    // taken by either of its ranks, so both get what they lack.
    const SourceData city = straddlingCity();
    std::vector<std::vector<std::uint32_t>> needs(2);
    for (std::uint32_t i = 0; i < 40; ++i)
        needs[i % 2].push_back(i);
    const auto ranks = onRanks<Kept>(3,
                                     [&](const Split &split) {
                                         Kept k;
                                         k.data = city;
                                         k.kept = keepOwnShards(k.data, split);
                                         k.lent = lendFootprints(k.data, needs, {0, 1}, split);
                                         k.held = holdingOf(split);
                                         return k;
                                     },
                                     {0, 0, 1});
    for (int r = 0; r < 3; ++r) {
        const Kept &k = ranks[std::size_t(r)];
        EXPECT_EQ(k.lent.footprints.size(), lacking(k, needs[r < 2 ? 0 : 1])) << "rank " << r;
        EXPECT_EQ(k.lent.needs[r < 2 ? 0 : 1], needs[r < 2 ? 0 : 1]) << "rank " << r;
        EXPECT_TRUE(k.lent.needs[r < 2 ? 1 : 0].empty()) << "rank " << r;
        for (const auto &[i, p] : k.lent.footprints)
            EXPECT_EQ(p.outer, city.buildings[i].footprint().outer);
    }
}

// A map over the buildings each rank holds: rank 0 ends with every building's result, in index
// order; another rank with its own, in its order; a rank whose results do not come is an error
// on rank 0, and the map completes everywhere.
TEST(SplitTest, HeldBuildingsResultsAreWholeOnRankZeroOnly) {
    const SourceData city = straddlingCity();
    struct Ran {
        std::vector<std::optional<std::uint32_t>> ids; ///< each building's osm id
        std::vector<std::uint32_t> indices;            ///< rank 0: none (it holds every building)
    };
    const auto ranks = onRanks<Ran>(3, [&](const Split &split) {
        SourceData d = city;
        keepOwnShards(d, split);
        Ran ran;
        ran.ids =
            mapHeldBuildings<std::optional<std::uint32_t>>(d, split, 2, [&](std::size_t slot) {
                return std::optional<std::uint32_t>(d.buildings[slot].osmId);
            });
        if (const auto &held = holdingOf(split).buildings) ran.indices = held->indices;
        return ran;
    });
    std::vector<std::optional<std::uint32_t>> all;
    for (const Building &b : city.buildings)
        all.push_back(std::uint32_t(b.osmId));
    EXPECT_EQ(ranks[0].ids, all);
    EXPECT_TRUE(ranks[0].indices.empty());
    std::size_t held = 0;
    for (int r = 1; r < 3; ++r) {
        const Ran &ran = ranks[std::size_t(r)];
        ASSERT_EQ(ran.ids.size(), ran.indices.size()) << "rank " << r;
        held += ran.ids.size();
        for (std::size_t k = 0; k < ran.ids.size(); ++k)
            EXPECT_EQ(ran.ids[k], all[ran.indices[k]]) << "rank " << r;
    }
    EXPECT_LT(held, all.size()) << "rank 0 holds its own share too";
    // Rank 2 has lost its buildings' footprints (every one away): rank 0 says it misses them.
    const auto errors = errorsOnRanks(3, [&](const Split &split) {
        const SourceData d = keptLosing(city, split, 2);
        mapHeldBuildings<std::optional<std::uint32_t>>(d, split, 1, [&](std::size_t slot) {
            return std::optional<std::uint32_t>(d.buildings[slot].osmId);
        });
    });
    EXPECT_NE(errors[0].find("rank 0 received"), std::string::npos) << errors[0];
    EXPECT_EQ(errors[1], "");
    EXPECT_EQ(errors[2], "");
}

TEST(SplitTest, AFootprintThatDoesNotArriveIsAnError) {
    const SourceData city = straddlingCity();
    std::vector<std::vector<std::uint32_t>> needs(1);
    for (std::uint32_t i = 0; i < city.buildings.size(); ++i)
        needs[0].push_back(i);
    // Rank 0 has lost its own footprints too (every building away): rank 1 misses them and
    // says which; the collective itself completes on every rank.
    const auto errors = errorsOnRanks(2, [&](const Split &split) {
        lendFootprints(keptLosing(city, split, 0), needs, {1}, split);
    });
    EXPECT_EQ(errors[0], "");
    EXPECT_NE(errors[1].find("did not arrive"), std::string::npos) << errors[1];
}

// Each tile's bytes go from the rank that encoded it to rank 0, which writes the pack; the
// others are left without them (on every rank they would be the whole pack again).
TEST(SplitTest, TileBytesGoToTheWriterOnly) {
    const std::vector<int> encoder{1, 2, 0, 1, 2};
    auto blobOf = [](std::size_t k) { return std::vector<std::uint8_t>(3 + k, std::uint8_t(k)); };
    const auto held = onRanks<std::vector<std::vector<std::uint8_t>>>(3, [&](const Split &split) {
        std::vector<std::vector<std::uint8_t>> blobs(encoder.size());
        for (std::size_t k = 0; k < encoder.size(); ++k)
            if (encoder[k] == split.rank()) blobs[k] = blobOf(k);
        gatherTilesToWriter(blobs, encoder, split);
        return blobs;
    });
    for (std::size_t k = 0; k < encoder.size(); ++k) {
        EXPECT_EQ(held[0][k], blobOf(k)) << "tile " << k;
        EXPECT_TRUE(held[1][k].empty() && held[2][k].empty()) << "tile " << k;
    }
    // A tile that arrives empty is an error on rank 0; the collective completes everywhere.
    const auto errors = errorsOnRanks(3, [&](const Split &split) {
        std::vector<std::vector<std::uint8_t>> blobs(encoder.size());
        for (std::size_t k = 0; k < encoder.size(); ++k)
            if (encoder[k] == split.rank() && k != 4) blobs[k] = blobOf(k);
        gatherTilesToWriter(blobs, encoder, split);
    });
    EXPECT_NE(errors[0].find("rank 2 sent tile bytes that do not decode"), std::string::npos)
        << errors[0];
    EXPECT_EQ(errors[1], "");
    EXPECT_EQ(errors[2], "");
}

// Terrain tiles are made on threads and dealt to the ranks: the one thread's tiles on rank 0,
// the same entries without bytes elsewhere.
TEST(SplitTest, TerrainTilesAreTheSameOnAnyThreadAndRankCount) {
    TerrainGrid grid;
    grid.nx = 300, grid.ny = 200, grid.spacingM = 10.0; // 4 LODs: 1 + 2 + 6 + 20 tiles
    for (int j = 0; j < grid.ny; ++j)
        for (int i = 0; i < grid.nx; ++i)
            grid.heightsM.push_back(float(40.0 * std::sin(i * 0.05) * std::cos(j * 0.03)));
    grid.minM = -40.0f, grid.maxM = 40.0f;
    Settings s;
    s.threads = 1;
    TileSet one;
    ASSERT_TRUE(tileTerrain(grid, 7, 8, s, one, Split::local()));
    ASSERT_EQ(one.entries.size(), 29u);
    auto same = [&](const TileSet &t, bool bytes, const std::string &what) {
        ASSERT_EQ(t.entries.size(), one.entries.size()) << what;
        for (std::size_t k = 0; k < one.entries.size(); ++k) {
            EXPECT_EQ(t.entries[k].level, one.entries[k].level) << what;
            EXPECT_EQ(t.entries[k].x, one.entries[k].x) << what;
            EXPECT_EQ(t.entries[k].y, one.entries[k].y) << what;
            EXPECT_EQ(t.entries[k].boundsM, one.entries[k].boundsM) << what;
            EXPECT_EQ(t.entries[k].triangleCount, one.entries[k].triangleCount) << what;
            EXPECT_EQ(t.entries[k].loa, pack::kTerrainLoa) << what;
            if (bytes)
                EXPECT_EQ(t.blobs[k], one.blobs[k]) << what << ", tile " << k;
            else
                EXPECT_TRUE(t.blobs[k].empty()) << what << ", tile " << k;
        }
    };
    s.threads = 3;
    TileSet threaded;
    ASSERT_TRUE(tileTerrain(grid, 7, 8, s, threaded, Split::local()));
    same(threaded, true, "3 threads");
    s.threads = 1;
    const auto ranks = onRanks<TileSet>(3, [&](const Split &split) {
        TileSet t;
        if (!tileTerrain(grid, 7, 8, s, t, split)) return TileSet{};
        return t;
    });
    for (int r = 0; r < 3; ++r)
        same(ranks[std::size_t(r)], r == 0, "rank " + std::to_string(r) + " of 3");
}

// The item table is whole on rank 0, which plans the tiles (the other ranks' items as
// summaries); another rank holds the items it made and no copy of the others'. Their makers'
// new summaries (draping) reach rank 0.
TEST(SplitTest, TheItemTableIsWholeOnRankZeroOnly) {
    const SourceData data = straddlingCity();
    const Settings s = settings();
    const Generalization g = generalize(data, s);
    const Scene one = buildScene(data, g, s);
    ASSERT_GT(one.items.size(), 500u);
    struct Held {
        std::vector<std::uint32_t> ids;
        std::vector<int> makers; ///< -1: made here
        std::vector<float> tops; ///< boundsM[5] after shareItemSummaries
        std::size_t withGeometry = 0;
        std::uint32_t nextFeatureId = 0;
        std::vector<std::uint32_t> loaItemCounts, landmarkFeatures, featureIds;
    };
    const auto ranks = onRanks<Held>(3, [&](const Split &split) {
        Scene mine = sceneOnRank(data, s, split);
        Held h;
        for (ItemMesh &m : mine.items) {
            if (!m.isRemote()) m.boundsM[5] += 1000.0f * float(split.rank() + 1); // "draped"
            h.withGeometry += m.geo().positions.empty() && m.geo().prisms.empty() ? 0 : 1;
        }
        shareItemSummaries(mine, split);
        h.nextFeatureId = mine.nextFeatureId, h.loaItemCounts = mine.loaItemCounts;
        for (const pack::Landmark &l : mine.landmarks)
            h.landmarkFeatures.push_back(l.featureId);
        for (const pack::Feature &f : mine.features)
            h.featureIds.push_back(f.id);
        for (const ItemMesh &m : mine.items) {
            h.ids.push_back(m.featureId);
            h.makers.push_back(m.remote.rank);
            h.tops.push_back(m.boundsM[5]);
        }
        return h;
    });
    std::vector<std::uint32_t> ids;
    for (const ItemMesh &m : one.items)
        ids.push_back(m.featureId);
    ASSERT_TRUE(std::is_sorted(ids.begin(), ids.end()));
    EXPECT_EQ(ranks[0].ids, ids) << "rank 0 holds every item, in feature id order";
    std::vector<std::size_t> made(3, 0);
    for (std::size_t i = 0; i < ids.size() && ranks[0].ids == ids; ++i) {
        const int maker = ranks[0].makers[i] < 0 ? 0 : ranks[0].makers[i];
        ASSERT_TRUE(maker >= 0 && maker < 3);
        ++made[std::size_t(maker)];
        EXPECT_EQ(ranks[0].tops[i], one.items[i].boundsM[5] + 1000.0f * float(maker + 1))
            << "item " << ids[i] << " of rank " << maker << ": its summary did not reach rank 0";
    }
    EXPECT_EQ(ranks[0].withGeometry, made[0]) << "rank 0 holds geometry of the others' items";
    // Every rank numbers the features alike, from the others' counts (not their pieces).
    std::vector<std::uint32_t> landmarkFeatures, featureIds;
    for (const pack::Landmark &l : one.landmarks)
        landmarkFeatures.push_back(l.featureId);
    for (const pack::Feature &f : one.features)
        featureIds.push_back(f.id);
    EXPECT_EQ(ranks[0].featureIds, featureIds);
    for (const Held &h : ranks) {
        EXPECT_EQ(h.nextFeatureId, one.nextFeatureId);
        EXPECT_EQ(h.loaItemCounts, one.loaItemCounts);
        EXPECT_EQ(h.landmarkFeatures, landmarkFeatures);
        // Each item's feature is among the rank's (another rank's: those of its own jobs).
        EXPECT_TRUE(
            std::includes(h.featureIds.begin(), h.featureIds.end(), h.ids.begin(), h.ids.end()));
    }
    for (int r = 1; r < 3; ++r) {
        const Held &h = ranks[std::size_t(r)];
        EXPECT_GT(h.ids.size(), 100u) << "rank " << r;
        std::vector<std::uint32_t> its;
        for (std::size_t i = 0; i < ranks[0].ids.size(); ++i)
            if (ranks[0].makers[i] == r) its.push_back(ranks[0].ids[i]);
        EXPECT_EQ(h.ids, its) << "rank " << r << " holds others' items, or not all its own";
        EXPECT_EQ(h.withGeometry, h.ids.size()) << "rank " << r;
        EXPECT_TRUE(std::all_of(h.makers.begin(), h.makers.end(), [](int m) { return m < 0; }))
            << "rank " << r << " holds a remote copy";
        EXPECT_TRUE(std::is_sorted(h.ids.begin(), h.ids.end())) << "rank " << r;
    }
}
