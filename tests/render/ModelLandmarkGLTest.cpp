// SPDX-License-Identifier: MIT
// A 3D city model's landmark keeps its own mesh: a gabled landmark's silhouette is
// its gable, not the box of its extruded footprint, and the runtime scales the mesh over its
// interval exactly as it scales an extruded landmark.
#include "RenderHarness.h"
#include "TestPacks.h"

#include <loamap/MapRenderer.h>
#include <loamap/testing/RendererInspector.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace loamap;
using loamap::testing::inspect;

class ModelLandmarkGLTest : public test::GlTest {};
using test::idAt;
using test::kInf;

namespace {

// 10 m across, 20 m along the ridge, walls 20 m, ridge 32 m: a tall gabled hall, tagged.
prep::SourceData city(bool withMesh) {
    prep::SourceData d;
    d.boundsM = {0, 0, 2000, 1000};
    prep::Building hall = test::gabledBuilding(1, 500, 500, 10, 20, 20, 32);
    hall.taggedLandmark = true;
    hall.tagClass = 1; // district: d_end 5 km
    if (!withMesh) hall.setMesh(nullptr);
    d.buildings = {hall, test::rectBuilding(2, 1495, 495, 1505, 505, 12)};
    return d;
}

// Width in pixels of each row showing `id`, top row first (rows without it left out).
std::vector<int> rowWidths(const std::vector<std::uint8_t> &ids, int w, int h, std::uint32_t id) {
    std::vector<int> out;
    for (int y = 0; y < h; ++y) {
        int n = 0;
        for (int x = 0; x < w; ++x)
            n += idAt(ids, w, x, y) == id ? 1 : 0;
        if (n > 0) out.push_back(n);
    }
    return out;
}

int columnRows(const std::vector<std::uint8_t> &ids, int w, int h, int x, std::uint32_t id) {
    int n = 0;
    for (int y = 0; y < h; ++y)
        n += idAt(ids, w, x, y) == id ? 1 : 0;
    return n;
}

std::uint32_t landmarkId(const pack::PackReader &p) {
    EXPECT_EQ(p.manifest().landmarks.size(), 1u);
    return p.manifest().landmarks.empty() ? 0 : p.manifest().landmarks[0].featureId;
}

} // namespace

TEST_F(ModelLandmarkGLTest, GabledLandmarkShowsItsGableNotTheBoxOfItsFootprint) {
    auto modelPack = test::packFrom(city(true)), boxPack = test::packFrom(city(false));
    ASSERT_TRUE(modelPack && boxPack);
    const std::uint32_t id = landmarkId(*modelPack);
    ASSERT_EQ(id, landmarkId(*boxPack));
    const pack::Feature &f = modelPack->manifest().features[id - 1];
    EXPECT_TRUE(f.modelMesh);
    EXPECT_EQ(f.source, pack::kFeatureSourceCityJson);
    EXPECT_EQ(f.lodTenths, 22);
    EXPECT_FALSE(boxPack->manifest().features[id - 1].modelMesh);

    // From the south at eye height 16 m, 80 m off: the south gable faces the camera.
    constexpr int W = 400, H = 400;
    target(W, H);
    auto silhouette = [&](const std::shared_ptr<const pack::PackReader> &p) {
        MapOptions o;
        o.landmarks.enabled = false; // its true size: the shapes compare pixel for pixel
        auto map = MapRenderer::create(p, o);
        EXPECT_TRUE(map);
        (*map)->setCamera(Camera::lookAt(glm::dvec3(500.0, 500.0, 16.0), 80.0, 0.0, 0.0));
        return rowWidths(inspect(**map).renderIds(W, H), W, H, id);
    };
    const std::vector<int> gable = silhouette(modelPack), box = silhouette(boxPack);
    ASSERT_GT(gable.size(), 150u) << "the landmark is on screen";
    ASSERT_GT(box.size(), 150u);
    const int gableWidest = *std::max_element(gable.begin(), gable.end());
    const int boxWidest = *std::max_element(box.begin(), box.end());
    // Same walls, same ridge: the same width and height on screen (+-2 px).
    EXPECT_NEAR(gableWidest, boxWidest, 2);
    EXPECT_NEAR(double(gable.size()), double(box.size()), 2.0);
    // The gable narrows to its ridge; the box is as wide at the top as at the bottom.
    EXPECT_LT(gable.front(), 0.2 * gableWidest) << "top row of the gabled landmark";
    EXPECT_GT(box.front(), 0.9 * boxWidest) << "top row of the extruded footprint";
    // Area: the wall rectangle plus the gable triangle, 260 of the box's 320 m^2 (the gable
    // faces the camera; the rest of the hall lies behind it).
    auto sum = [](const std::vector<int> &v) {
        double s = 0.0;
        for (int n : v)
            s += n;
        return s;
    };
    EXPECT_NEAR(sum(gable) / sum(box), 260.0 / 320.0, 0.04);
}

TEST_F(ModelLandmarkGLTest, MeshLandmarkKeepsItsProjectedHeightOverItsInterval) {
    // LandmarkGLTest's extruded tower, as a gabled mesh: enhancement scales the mesh about its
    // centre and ground like any landmark, so its height on screen stays the legible size.
    auto p = test::packFrom(city(true));
    ASSERT_TRUE(p);
    const pack::Landmark &lm = p->manifest().landmarks.at(0);
    constexpr int W = 48, H = 2000;
    target(W, H);
    MapOptions o;
    o.loa.rangeOverrides = {{0, 0, kInf, kInf}, {kInf, kInf, kInf, kInf}};
    o.landmarks.maxScale = 10.0f;
    auto map = MapRenderer::create(p, o);
    ASSERT_TRUE(map);
    const float eps = 0.1f * (lm.dEndM - lm.dStartM);
    const std::vector<double> distances = {lm.dStartM + eps + 50.0, 2600.0, lm.dEndM - eps - 50.0};
    std::vector<int> rows;
    for (double dist : distances) {
        (*map)->setCamera(Camera::lookAt(glm::dvec3(500.0, 500.0, 20.0), dist, 0.0, 0.0));
        rows.push_back(columnRows(inspect(**map).renderIds(W, H), W, H, W / 2, lm.featureId));
    }
    for (std::size_t i = 0; i < distances.size(); ++i) {
        SCOPED_TRACE(distances[i]);
        EXPECT_NEAR(rows[i], rows[0], 0.03 * rows[0]);
    }
    // The legible size: the ridge (32 m) as tall as 48 px are on a 1080 px view.
    EXPECT_NEAR(rows[0], 48.0 * H / 1080.0, 0.05 * 48.0 * H / 1080.0);
}
