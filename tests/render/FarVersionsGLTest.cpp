// SPDX-License-Identifier: MIT
// Far versions of a city tile (codec/PrismDecoder.cpp, scene/TileCache.h): the rings and road
// lines of a LOAMAP_prisms tile simplified within 2, 4, 8 and 16 plan quanta, drawn instead of the
// tile where that tolerance is under a pixel at the tile's nearest point, and the network's lines
// at the minimum width in versions simplified within 1 to 32 m, chosen alike. Real data: the sample
// (Monaco, © OpenStreetMap contributors, ODbL); and the Douglas-Peucker steps on shapes whose
// answer is known.
#include "RenderHarness.h"
#include "TestPacks.h"
#include "codec/RingSimplify.h"
#include "codec/TileCodec.h"
#include "route/RoadLinesPass.h"
#include "scene/TileCache.h"

#include <loamap/MapRenderer.h>
#include <loamap/testing/RendererInspector.h>

#include <gtest/gtest.h>

#include <map>
#include <set>

using namespace loamap;

TEST(FarVersionsTest, DouglasPeuckerKeepsTheCornersOfANoisySquare) {
    std::vector<pack::IntPoint> ring;
    for (int i = 0; i < 100; ++i) // counter-clockwise, a vertex a unit apart, jitter of 0 or 1
        ring.push_back({i, i % 2});
    for (int i = 0; i < 100; ++i)
        ring.push_back({100 - i % 2, i});
    for (int i = 0; i < 100; ++i)
        ring.push_back({100 - i, 100 - i % 2});
    for (int i = 0; i < 100; ++i)
        ring.push_back({i % 2, 100 - i});
    const auto square = simplifyRing(ring, 2.0);
    EXPECT_EQ(square.size(), 4u);
    for (const pack::IntPoint &p : square)
        EXPECT_TRUE((p[0] <= 1 || p[0] >= 99) && (p[1] <= 1 || p[1] >= 99)) << p[0] << "," << p[1];
    EXPECT_GT(simplifyRing(ring, 0.5).size(), 300u) << "the jitter is beyond half a unit";
    // A sliver within the tolerance of a line is nothing; fewer than three points too.
    EXPECT_TRUE(
        simplifyRing(std::vector<pack::IntPoint>{{0, 0}, {100, 0}, {100, 1}, {0, 1}}, 2.0).empty());
    EXPECT_TRUE(simplifyRing(std::vector<pack::IntPoint>{{0, 0}, {1, 1}}, 0.0).empty());
    // A line keeps its ends and its corner; the points along the legs go.
    std::vector<glm::vec2> line;
    for (int i = 0; i <= 10; ++i)
        line.emplace_back(float(i), 0.0f);
    for (int i = 1; i <= 10; ++i)
        line.emplace_back(10.0f, float(i));
    EXPECT_EQ(simplifyLine(line, 0.1f),
              (std::vector<glm::vec2>{{0.0f, 0.0f}, {10.0f, 0.0f}, {10.0f, 10.0f}}));
    // In space a road over a hill keeps its crest, which a plan would drop; a straight slope
    // keeps its ends alone.
    std::vector<glm::dvec3> hill, slope;
    for (int i = 0; i <= 20; ++i) {
        hill.emplace_back(double(i) * 10.0, 0.0, 20.0 - std::abs(double(i) - 10.0) * 2.0);
        slope.emplace_back(double(i) * 10.0, 0.0, double(i));
    }
    EXPECT_EQ(simplifyLine(hill, 1.0),
              (std::vector<glm::dvec3>{{0.0, 0.0, 0.0}, {100.0, 0.0, 20.0}, {200.0, 0.0, 0.0}}));
    EXPECT_EQ(simplifyLine(slope, 0.01).size(), 2u);
    EXPECT_EQ(simplifyLine(hill, 21.0).size(), 2u) << "the crest within the tolerance";
}

TEST(FarVersionsTest, ATileDrawsTheCoarsestVersionWithinTheError) {
    GpuTile t;
    t.versions = {{0.0f, {0, 300}, {}, {}, {}},
                  {2.0f, {300, 120}, {}, {}, {}},
                  {8.0f, {420, 30}, {}, {}, {}}};
    EXPECT_EQ(&t.version(0.0), &t.versions[0]);
    EXPECT_EQ(&t.version(1.99), &t.versions[0]);
    EXPECT_EQ(&t.version(2.0), &t.versions[1]);
    EXPECT_EQ(&t.version(7.9), &t.versions[1]);
    EXPECT_EQ(&t.version(1e9), &t.versions[2]);
}

// Every tile of the sample shown beyond LOA0: its versions are each coarser than the last, each
// feature of a version stays within the tolerance of its outline in the tile, none appears that
// the tile lacks, a feature larger than a few tolerances is never lost, and the casings (under
// a pixel wherever a version is drawn, once the tolerance is wider than they are) are left out.
TEST(FarVersionsTest, EachVersionIsCoarserAndStaysWithinItsTolerance) {
    const auto &pack = test::monaco();
    const pack::Manifest &m = pack->manifest();
    int withVersions = 0;
    for (std::size_t i = 0; i < m.tiles.size(); ++i) {
        const pack::TileEntry &e = m.tiles[i];
        if (e.loa == pack::kTerrainLoa || e.lastLoa < 1) continue; // as the tile cache asks
        auto blob = pack->tileBlob(i);
        ASSERT_TRUE(blob);
        auto own = decodeTile(*blob);
        auto far = decodeTile(*blob, {.farVersions = true});
        ASSERT_TRUE(own && far);
        EXPECT_TRUE(own->versions.empty());
        ASSERT_EQ(far->ownIndexCount(), own->indices.size()) << "tile " << i;
        EXPECT_TRUE(std::equal(own->indices.begin(), own->indices.end(), far->indices.begin()));
        if (far->versions.empty()) continue;
        ++withVersions;
        // Each feature's box in the tile and in each version.
        using Box = std::array<float, 4>;
        const auto boxes = [&](std::uint32_t first, std::uint32_t count) {
            std::map<std::uint32_t, Box> b;
            for (std::uint32_t k = first; k < first + count; ++k) {
                const std::uint32_t v = far->indices[k];
                EXPECT_LT(v, far->positions.size());
                if (v >= far->positions.size()) continue;
                const glm::vec3 p = far->positions[v];
                auto [it, fresh] = b.try_emplace(far->featureIds[v], Box{p.x, p.y, p.x, p.y});
                Box &x = it->second;
                x = {std::min(x[0], p.x), std::min(x[1], p.y), std::max(x[2], p.x),
                     std::max(x[3], p.y)};
            }
            return b;
        };
        const auto tile = boxes(0, std::uint32_t(own->indices.size()));
        std::map<std::uint32_t, double> area; // of each feature's triangles seen from above
        for (std::size_t k = 0; k + 2 < own->indices.size(); k += 3) {
            const glm::vec3 a = own->positions[own->indices[k]],
                            b = own->positions[own->indices[k + 1]],
                            c = own->positions[own->indices[k + 2]];
            area[own->featureIds[own->indices[k]]] +=
                0.5 * std::abs(double((b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y)));
        }
        std::uint32_t before = std::uint32_t(own->indices.size());
        float tolerance = 0.0f;
        for (const TileMesh::Version &v : far->versions) {
            SCOPED_TRACE("tile " + std::to_string(i) + " at " + std::to_string(v.toleranceM));
            EXPECT_GT(v.toleranceM, tolerance);
            EXPECT_LE(double(v.count), 0.8 * double(before));
            ASSERT_LE(std::size_t(v.first) + v.count, far->indices.size());
            for (std::uint32_t k = v.first; k < v.first + v.count; ++k) // its own vertices
                EXPECT_GE(far->indices[k], own->positions.size());
            const auto seen = boxes(v.first, v.count);
            for (const auto &[id, b] : seen) {
                const auto it = tile.find(id);
                ASSERT_NE(it, tile.end()) << "feature " << id << " is not in the tile";
                const Box &a = it->second;
                const float t = v.toleranceM + 1e-3f;
                EXPECT_TRUE(b[0] >= a[0] - t && b[1] >= a[1] - t && b[2] <= a[2] + t &&
                            b[3] <= a[3] + t)
                    << "feature " << id;
                const pack::Feature *f = pack::findFeature(m, id);
                ASSERT_TRUE(f);
                if (v.toleranceM > pack::kPrismOutlineWidthM) { // wider than a casing
                    EXPECT_FALSE(f->kind == pack::FeatureKind::Road &&
                                 f->styleClass >= pack::kRoadOutlineStyle)
                        << "casing " << id;
                }
            }
            // Nothing lost that is wider than a few tolerances: its area over its longer side
            // (a strip's width) more than 4 of them.
            for (const auto &[id, a] : tile) {
                const pack::Feature *f = pack::findFeature(m, id);
                if (!f || (f->kind == pack::FeatureKind::Road &&
                           f->styleClass >= pack::kRoadOutlineStyle))
                    continue;
                const double width = area[id] / std::max(a[2] - a[0], a[3] - a[1]);
                if (width > 4.0 * v.toleranceM) {
                    EXPECT_TRUE(seen.count(id)) << "feature " << id << " lost";
                }
            }
            before = v.count, tolerance = v.toleranceM;
        }
    }
    EXPECT_GT(withVersions, 0);
}

class FarVersionsGLTest : public test::GlTest {};

// From far the versions cut the city's triangles and the picture is the tiles' own within a few
// edge pixels; near, where a pixel is finer than any version's tolerance, the same picture.
// The roads' lines at the minimum width take their versions as the tiles do.
TEST_F(FarVersionsGLTest, FarViewsDrawFewerTrianglesAndTheSamePicture) {
    constexpr int W = 320, H = 240;
    tools::Headless *h = target(W, H);
    auto map = MapRenderer::create(test::monaco());
    ASSERT_TRUE(map);
    for (const double distance : {150.0, 3000.0, 8000.0}) {
        // Near, straight down: every feature in view within a pixel of 0.7 m at most.
        const double pitch = distance < 1000.0 ? 90.0 : 45.0;
        SCOPED_TRACE(distance);
        std::vector<std::uint8_t> shots[2];
        FrameStats stats[2];
        for (int k = 0; k < 2; ++k) {
            MapOptions o;
            o.labels.enabled = false;
            o.landmarks.enabled = false; // their displacement settles frame by frame
            o.loa.farVersions = k == 0;
            ASSERT_TRUE((*map)->setOptions(o));
            (*map)->setCamera(Camera::lookAt(glm::dvec3(0.0), distance, pitch, 20.0));
            h->context.bindTarget();
            stats[k] = loamap::testing::inspect(**map).renderSettled(W, H);
            shots[k] = h->context.readRgba();
        }
        int differ = 0;
        for (std::size_t i = 0; i < shots[0].size(); i += 4)
            differ += std::abs(shots[0][i] - shots[1][i]) > 48 ||
                      std::abs(shots[0][i + 1] - shots[1][i + 1]) > 48 ||
                      std::abs(shots[0][i + 2] - shots[1][i + 2]) > 48;
        const double share = double(differ) / double(W * H);
        if (distance < 1000.0) { // (features of the tiles out of view may be coarser)
            EXPECT_EQ(differ, 0);
        } else {
            EXPECT_LT(double(stats[0].triangles), 0.7 * double(stats[1].triangles));
            EXPECT_LT(share, 0.02);
        }
        test::saveOutput("far_versions_" + std::to_string(int(distance)), {W, H, shots[0]});
    }
}

// A road surface far enough to be under the minimum width on screen is left to its line, which
// covers it opaque: only surfaces and casings of the network's roads (a highway class, the
// same OSM way, drawn in every LOA that holds the feature) name the width they fade out from.
TEST_F(FarVersionsGLTest, RoadSurfacesUnderTheirLinesAreLeftToThem) {
    ASSERT_NE(target(64, 64), nullptr);
    const pack::Manifest &m = test::monaco()->manifest();
    RoadLinesPass lines;
    lines.set(m.roads);
    std::uint32_t ids = 0;
    for (const pack::Feature &f : m.features)
        ids = std::max(ids, f.id + 1);
    const std::vector<float> widths = lines.coveredWidths(m, ids);
    ASSERT_EQ(widths.size(), ids);
    std::set<std::int64_t> ways;
    for (const pack::NetworkRoad &r : m.roads.roads)
        if (r.firstLoa != pack::kRoadNotDrawn) ways.insert(r.osmId);
    int covered = 0, roads = 0;
    for (const pack::Feature &f : m.features) {
        const int cls = f.styleClass % pack::kRoadOutlineStyle;
        if (f.kind != pack::FeatureKind::Road) {
            EXPECT_EQ(widths[f.id], 0.0f) << "feature " << f.id << " is not a road";
            continue;
        }
        ++roads;
        if (cls > 5 || !ways.count(f.osmId)) {
            EXPECT_EQ(widths[f.id], 0.0f) << "road " << f.id << " has no line";
            continue;
        }
        covered += widths[f.id] > 0.0f;
        if (widths[f.id] > 0.0f) {
            EXPECT_GE(widths[f.id], 4.0f);
            EXPECT_LE(widths[f.id], 26.0f);
        }
    }
    EXPECT_GT(covered, roads / 2) << "most of the sample's road features are the network's";
}
