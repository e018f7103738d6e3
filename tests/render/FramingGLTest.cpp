// SPDX-License-Identifier: MIT
// LOA ranges from the data and the default camera: a newcomer's first picture of
// a small town shows its structure, not one slab.
#include "RenderHarness.h"
#include "TestPacks.h"
#include "io/OsmReader.h"
#include "pipeline/pipeline.h"

#include <loamap/MapRenderer.h>
#include <loamap/testing/RendererInspector.h>

#include <gtest/gtest.h>

#include <cmath>
#include <set>

using namespace loamap;
using loamap::testing::inspect;

class FramingGLTest : public test::GlTest {};

namespace {

// Distinct buildings, blocks and landmarks in the id buffer of the default camera.
std::size_t structureAtDefaultCamera(const std::shared_ptr<const pack::PackReader> &pack, int w,
                                     int h) {
    auto map = MapRenderer::create(pack);
    EXPECT_TRUE(map);
    if (!map) return 0;
    const auto ids = inspect(**map).renderIds(w, h);
    const pack::Manifest &m = pack->manifest();
    std::set<std::uint32_t> seen;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            seen.insert(test::idAt(ids, w, x, y));
    std::size_t n = 0;
    for (const pack::Feature &f : m.features)
        n += seen.count(f.id) &&
             (f.kind == pack::FeatureKind::Building || f.kind == pack::FeatureKind::Block ||
              f.kind == pack::FeatureKind::Landmark);
    return n;
}

// The sample city cut to a square of `sizeM` around its centre.
std::shared_ptr<const pack::PackReader> sampleCut(double sizeM, prep::Settings s = {}) {
    const std::string path = std::string(LOAMAP_TEST_DATA_DIR) + "/osm/monaco-latest.osm.pbf";
    auto whole = prep::readOsm(path, {});
    EXPECT_TRUE(whole);
    const double lat = whole->originLatDeg, lon = whole->originLonDeg;
    const double dLat = 0.5 * sizeM / 111320.0;
    const double dLon = dLat / std::cos(lat * 3.14159265358979323846 / 180.0);
    s.bboxDeg = std::array<double, 4>{lon - dLon, lat - dLat, lon + dLon, lat + dLat};
    auto cut = prep::readOsm(path, s);
    EXPECT_TRUE(cut);
    return test::packFrom(std::move(*cut), s);
}

// A walled old town of 1.2 km: lanes (residential) every 65 m, four buildings per lane
// block, a tertiary ring road at the walls. LOA2 is the whole town as one slab.
prep::SourceData oldTown() {
    prep::SourceData d;
    d.boundsM = {0, 0, 1300, 1300};
    auto road = [&](glm::dvec2 a, glm::dvec2 b, int weight) {
        prep::Road r;
        r.line = {a, b};
        r.weight = weight;
        r.styleClass = std::uint8_t(weight);
        d.roads.push_back(r);
    };
    for (double t = 50; t <= 1250; t += 65) {
        const int w = (t == 50 || t + 65 > 1250) ? 2 : 1;
        road({t, 50}, {t, 1250}, w);
        road({50, t}, {1250, t}, w);
    }
    std::int64_t id = 1;
    for (double x = 50; x + 65 <= 1250; x += 65)
        for (double y = 50; y + 65 <= 1250; y += 65)
            for (const auto &[dx, dy] :
                 {std::pair{8.0, 8.0}, {34.0, 8.0}, {8.0, 34.0}, {34.0, 34.0}}) {
                const double h = 8.0 + double((id * 7919) % 7);
                d.buildings.push_back(
                    test::rectBuilding(id++, x + dx, y + dy, x + dx + 23, y + dy + 23, h));
            }
    return d;
}

} // namespace

TEST_F(FramingGLTest, TheFirstPictureOfASmallTownShowsItsStructure) {
    constexpr int W = 1024, H = 768; // loamap-render's default picture
    target(W, H);
    for (const double size : {1000.0, 1500.0, 2000.0}) {
        const auto pack = sampleCut(size);
        EXPECT_GE(structureAtDefaultCamera(pack, W, H), 25u) << size << " m of the sample";
    }
    // The old town: with the fixed table of earlier packs (LOA2 from 1320 m) its first
    // picture was the one slab of LOA2 (22 features); its lane blocks now last until they
    // shrink to a legible size.
    EXPECT_GE(structureAtDefaultCamera(test::packFrom(oldTown()), W, H), 25u) << "old town";
    auto helsinki = prep::readOsm(std::string(LOAMAP_TEST_DATA_DIR) + "/osm/Helsinki.osm.pbf", {});
    ASSERT_TRUE(helsinki);
    EXPECT_GE(structureAtDefaultCamera(test::packFrom(std::move(*helsinki)), W, H), 25u)
        << "Helsinki";
}
