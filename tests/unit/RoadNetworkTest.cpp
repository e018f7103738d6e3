// SPDX-License-Identifier: MIT
// The road network in the pack: the ROAD section round-trips, rejects corrupt
// bytes at every length, and carries the sample city's highways with their junctions.
#include "features/roadnetwork.h"

#include "PackFixtures.h"
#include "io/OsmReader.h"
#include "model/model.h"
#include "pack/RoadColumns.h"
#include "pipeline/pipeline.h"

#include <loamap/pack/PackReader.h>
#include <loamap/pack/PackWriter.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace loamap;
using namespace loamap::pack;

namespace {

// Two LOAs, one tile each, and a cross: a main road west-east through a junction, a one-way
// side road north from it, a footway nowhere drawn.
Manifest crossroads() {
    Manifest m = test::twoLoaManifest({-100, -100, 100, 100}, 0, 0);
    m.roads.nodesM = {{-90, 0}, {0, 0}, {90, 0.5f}, {0, 90}, {20, -50}};
    NetworkRoad main;
    main.osmId = 1000, main.roadClass = 4, main.firstLoa = 0, main.lastLoa = 1;
    main.name = "Boulevard Albert Ier", main.ref = "D6098";
    main.nodes = {0, 1, 2};
    NetworkRoad side;
    side.osmId = 990, side.roadClass = 1, side.flags = kRoadFlagOnewayForward;
    side.firstLoa = side.lastLoa = 0, side.name = "Rue Grimaldi";
    side.nodes = {1, 3};
    NetworkRoad path;
    path.osmId = 5000, path.roadClass = 0, path.nodes = {4, 1};
    m.roads.roads = {main, side, path};
    return m;
}

std::vector<std::vector<std::uint8_t>> blobs() { return {{1, 2, 3}, {4, 5}}; }

Result<PackReader> reread(const Manifest &m) {
    auto bytes = serializePack(m, blobs());
    EXPECT_TRUE(bytes);
    return PackReader::fromBytes(*bytes);
}

} // namespace

TEST(RoadNetworkTest, RoundTripsEveryField) {
    const Manifest m = crossroads();
    auto r = reread(m);
    ASSERT_TRUE(r) << r.error().describe();
    const RoadNetwork &n = r->manifest().roads;
    ASSERT_EQ(n.nodesM.size(), m.roads.nodesM.size());
    for (std::size_t i = 0; i < n.nodesM.size(); ++i) {
        EXPECT_NEAR(n.nodesM[i][0], m.roads.nodesM[i][0], 0.05);
        EXPECT_NEAR(n.nodesM[i][1], m.roads.nodesM[i][1], 0.05);
    }
    ASSERT_EQ(n.roads.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
        const NetworkRoad &a = m.roads.roads[i], &b = n.roads[i];
        EXPECT_EQ(b.osmId, a.osmId);
        EXPECT_EQ(b.roadClass, a.roadClass);
        EXPECT_EQ(b.flags, a.flags);
        EXPECT_EQ(b.firstLoa, a.firstLoa);
        EXPECT_EQ(b.lastLoa, a.lastLoa);
        EXPECT_EQ(b.name, a.name);
        EXPECT_EQ(b.ref, a.ref);
        EXPECT_EQ(b.nodes, a.nodes);
    }
    const RoadSummary s = summarizeRoads(n);
    EXPECT_EQ(s.roads, 3u);
    EXPECT_EQ(s.named, 2u);
    EXPECT_EQ(s.junctions, 1u); // node 1, on all three
    EXPECT_NEAR(s.lengthM, 180.0 + 90.0 + std::hypot(20.0, 50.0), 0.1);
    EXPECT_TRUE(n.nodeHeightsM.empty()); // no terrain: no height column
    // With terrain, the ground under each node comes back to 5 cm.
    Manifest hilly = crossroads();
    hilly.roads.nodeHeightsM = {12.0f, 37.46f, 120.0f, -3.2f, 900.0f};
    auto h = reread(hilly);
    ASSERT_TRUE(h);
    ASSERT_EQ(h->manifest().roads.nodeHeightsM.size(), 5u);
    for (std::size_t i = 0; i < 5; ++i)
        EXPECT_NEAR(h->manifest().roads.nodeHeightsM[i], hilly.roads.nodeHeightsM[i], 0.05);
    // A pack without roads has no ROAD section and reads back empty.
    Manifest bare = crossroads();
    bare.roads = {};
    auto b = reread(bare);
    ASSERT_TRUE(b);
    EXPECT_TRUE(b->manifest().roads.empty());
}

TEST(RoadNetworkTest, RejectsCorruptNetworks) {
    auto expectBad = [](Manifest m, const char *why) {
        auto r = reread(m);
        ASSERT_FALSE(r) << why;
        EXPECT_EQ(r.error().code, ErrorCode::BadFormat) << why;
    };
    Manifest m = crossroads();
    m.roads.roads[1].nodes = {1, 7};
    expectBad(m, "node index past the nodes");
    m = crossroads();
    m.roads.roads[0].roadClass = 7;
    expectBad(m, "road class above 5");
    m = crossroads();
    m.roads.roads[0].lastLoa = 2;
    expectBad(m, "LOA past the pack's");
    m = crossroads();
    m.roads.roads[2].nodes = {4};
    expectBad(m, "a road of one point");
    // Every truncation of the section's bytes is an error, never a crash or a read past.
    const Manifest good = crossroads();
    const auto bytes = encodeRoadNetwork(good.roads);
    ASSERT_TRUE(decodeRoadNetwork(bytes, 3));
    for (std::size_t n = 0; n < bytes.size(); ++n)
        EXPECT_FALSE(decodeRoadNetwork(std::span(bytes).first(n), 3)) << n;
    EXPECT_FALSE(decodeRoadNetwork(bytes, 4)); // claims a road more
    EXPECT_FALSE(decodeRoadNetwork(bytes, 2)); // trailing bytes
    // Bit flips: any result, as long as it is a result.
    for (std::size_t i = 0; i < bytes.size(); ++i)
        for (int bit = 0; bit < 8; ++bit) {
            auto flipped = bytes;
            flipped[i] ^= std::uint8_t(1 << bit);
            auto r = decodeRoadNetwork(flipped, 3);
            if (r) {
                for (const NetworkRoad &road : r->roads)
                    for (std::uint32_t k : road.nodes)
                        ASSERT_LT(k, r->nodesM.size());
            }
        }
}

TEST(RoadNetworkTest, TheSampleCitysHighwaysWithTheirJunctions) {
    auto data = prep::readOsm(LOAMAP_TEST_DATA_DIR "/osm/monaco-latest.osm.pbf", {});
    ASSERT_TRUE(data) << data.error().message;
    // The highways' length inside the extent, from the source.
    double sourceM = 0.0;
    std::size_t oneway = 0, highways = 0;
    const auto &b = data->boundsM;
    auto in = [&](glm::dvec2 p) {
        return p.x >= b[0] && p.y >= b[1] && p.x <= b[2] && p.y <= b[3];
    };
    for (const prep::Road &r : data->roads) {
        if (r.styleClass > 5) continue;
        ++highways;
        oneway += r.oneway != 0;
        for (std::size_t i = 0; i + 1 < r.line.size(); ++i)
            if (in(r.line[i]) && in(r.line[i + 1]))
                sourceM += glm::distance(r.line[i], r.line[i + 1]);
    }
    auto built = prep::buildPackFromData(*data, {}, {});
    ASSERT_TRUE(built) << built.error().describe();
    auto bytes = serializePack(built->manifest, built->blobs);
    auto reader = PackReader::fromBytes(*bytes);
    ASSERT_TRUE(reader) << reader.error().describe();
    const RoadNetwork &n = reader->manifest().roads;
    const RoadSummary s = summarizeRoads(n);
    EXPECT_GE(s.roads, highways / 2);
    EXPECT_GT(s.named, s.roads / 4);
    EXPECT_GT(s.junctions, s.roads / 2); // a street grid: most ways meet others
    EXPECT_NEAR(s.lengthM, sourceM, 0.01 * sourceM);
    EXPECT_GT(oneway, 0u);
    std::size_t onewayRoads = 0, drawn = 0;
    for (const NetworkRoad &r : n.roads) {
        onewayRoads += r.flags != 0;
        drawn += r.firstLoa != kRoadNotDrawn;
        EXPECT_LE(r.roadClass, 5);
    }
    EXPECT_GT(onewayRoads, 0u);
    EXPECT_GT(drawn, s.roads / 4); // footways and service roads are in the network, not drawn
    EXPECT_LT(drawn, s.roads);
}

// Ways meet only where they share a point; the half-metre grid the pack stores nodes on does
// not join two ways that pass 20 cm apart, and two points of one way that it puts in one place
// become one node (the way keeps its ends and its junctions).
TEST(RoadNetworkTest, TheCoarseGridJoinsNoWaysAndDropsNoJunction) {
    prep::SourceData data;
    data.boundsM = {-100, -100, 100, 100};
    prep::Road a; // west-east, a point 20 cm after the junction, then on east
    a.osmId = 1, a.styleClass = 3, a.weight = 3;
    a.line = {{-50, 0}, {0, 0}, {0.2, 0}, {50, 0}};
    prep::Road b; // north from the junction
    b.osmId = 2, b.styleClass = 3, b.weight = 3;
    b.line = {{0, 0}, {0, 50}};
    prep::Road c; // passes 20 cm south of a's last point without meeting it
    c.osmId = 3, c.styleClass = 3, c.weight = 3;
    c.line = {{50, -0.2}, {50, -50}};
    data.roads = {a, b, c};
    const RoadNetwork n = prep::buildRoadNetwork(data, {});
    ASSERT_EQ(n.roads.size(), 3u);
    auto roadOf = [&](std::int64_t osm) {
        for (const NetworkRoad &r : n.roads)
            if (r.osmId == osm) return r;
        return NetworkRoad{};
    };
    const NetworkRoad ra = roadOf(1), rb = roadOf(2), rc = roadOf(3);
    ASSERT_EQ(ra.nodes.size(), 3u); // (0, 0) and (0.2, 0) are one node on the grid
    ASSERT_EQ(rb.nodes.size(), 2u);
    ASSERT_EQ(rc.nodes.size(), 2u);
    EXPECT_EQ(ra.nodes[1], rb.nodes[0]); // the junction stays
    EXPECT_NE(ra.nodes[2], rc.nodes[0]); // c does not join a, though both lie at (50, 0)
    EXPECT_EQ(n.nodesM[ra.nodes[2]], n.nodesM[rc.nodes[0]]);
    for (const NetworkRoad &r : n.roads)
        for (std::size_t i = 1; i < r.nodes.size(); ++i)
            EXPECT_NE(n.nodesM[r.nodes[i - 1]], n.nodesM[r.nodes[i]]) << "a zero-length edge";
}
