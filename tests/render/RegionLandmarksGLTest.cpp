// SPDX-License-Identifier: MIT
// Landmarks across packs: the sample cut in two (tests/render/RegionPacks.h) selects its
// enhanced landmarks from one table of every pack's, so MaxLM counts them all, and the
// repulsion keeps enlarged landmarks on both sides of the cut apart as it keeps those of one
// pack apart. (Each box's pack finds its own landmarks, so the two tables are not the whole
// city's.) Real data: the sample (© OpenStreetMap contributors, ODbL).
#include "RegionPacks.h"
#include "RenderHarness.h"

#include <loamap/MapRenderer.h>
#include <loamap/testing/RendererInspector.h>

#include <gtest/gtest.h>

#include <array>
#include <vector>

using namespace loamap;

namespace {

constexpr int W = 320, H = 240;

class RegionLandmarksGLTest : public test::GlTest {};

// An enhanced landmark as drawn, in the whole pack's frame.
struct Shown {
    std::uint32_t pack;
    glm::dvec2 drawn;
    double zoneM; // its distortion zone, zeta s r
};

std::vector<Shown> shownIn(MapRenderer &map, const pack::Manifest &whole, float zeta) {
    std::vector<Shown> out;
    const std::vector<std::shared_ptr<const pack::PackReader>> packs = map.packs();
    for (std::uint32_t k = 0; k < packs.size(); ++k)
        for (const LandmarkState &l : loamap::testing::inspect(map).activeLandmarks(k))
            out.push_back(
                {k, test::carried(packs[k]->manifest(), whole, glm::dvec2(l.centreEnu + l.offsetM)),
                 double(zeta * l.scale * l.radiusM)});
    return out;
}

// The most two zones of `shown` overlap (m; negative: all apart), of pairs from different packs
// only when `across`.
double worstOverlap(const std::vector<Shown> &shown, bool across) {
    double worst = -1e9;
    for (std::size_t i = 0; i < shown.size(); ++i)
        for (std::size_t j = i + 1; j < shown.size(); ++j)
            if (!across || shown[i].pack != shown[j].pack)
                worst = std::max(worst, shown[i].zoneM + shown[j].zoneM -
                                            glm::distance(shown[i].drawn, shown[j].drawn));
    return worst;
}

} // namespace

TEST_F(RegionLandmarksGLTest, OneTableOfEveryPacksLandmarks) {
    tools::Headless *h = target(W, H);
    const auto &whole = test::monaco();
    const auto &[west, east] = test::halves();
    ASSERT_TRUE(west && east);
    MapOptions opts;
    opts.labels.enabled = false;
    opts.landmarks.enabled = true;
    opts.landmarks.cages = false;
    opts.landmarks.maxLandmarks = 6;         // fewer than are in view: the packs compete for them
    opts.landmarks.dStartOverrideM = 300.0f; // those near the cut enlarge, and meet across it
    auto one = MapRenderer::create(whole, opts);
    auto two = MapRenderer::create(west, opts);
    ASSERT_TRUE(one && two);
    ASSERT_TRUE((*two)->addPack(east));
    int crossing = 0; // views with enhanced landmarks of both packs
    for (const double distance : {1200.0}) {
        SCOPED_TRACE(distance);
        // Straight down on the cut (the origin's meridian): landmarks of both halves enlarged.
        const glm::dvec2 c = test::carried(whole->manifest(), west->manifest(), glm::dvec2(0.0));
        (*one)->setCamera(Camera::lookAt(glm::dvec3(0.0), distance, 85.0, 0.0));
        (*two)->setCamera(Camera::lookAt(glm::dvec3(c, 0.0), distance, 85.0, 0.0));
        h->context.bindTarget();
        loamap::testing::inspect(**one).renderSettled(W, H);
        loamap::testing::inspect(**two).renderSettled(W, H);
        const std::vector<Shown> a = shownIn(**one, whole->manifest(), opts.landmarks.zeta);
        const std::vector<Shown> b = shownIn(**two, whole->manifest(), opts.landmarks.zeta);
        EXPECT_LE(b.size(), std::size_t(opts.landmarks.maxLandmarks)) << "MaxLM over all packs";
        const bool both = loamap::testing::inspect(**two).activeLandmarks(0).size() > 0 &&
                          loamap::testing::inspect(**two).activeLandmarks(1).size() > 0;
        if (!both) continue;
        ++crossing;
        // Apart across the cut as the whole city's solve keeps its own apart.
        EXPECT_LE(worstOverlap(b, true), std::max(worstOverlap(a, false), 0.0) + 1.0);
    }
    EXPECT_GT(crossing, 0) << "no view enhanced landmarks on both sides of the cut";
}

// A landmark's zone reaches across the cut: the other pack's blocks in it are clipped and its
// buildings squeezed as the landmark's own pack's are (every pack holds every pack's zones).
TEST_F(RegionLandmarksGLTest, AZoneAcrossTheCutClipsAndSqueezesTheOtherPack) {
    tools::Headless *h = target(W, H);
    const auto &[west, east] = test::halves();
    ASSERT_TRUE(west && east);
    MapOptions opts;
    opts.labels.enabled = false;
    opts.landmarks.cages = false;
    opts.landmarks.maxLandmarks = 6;
    opts.landmarks.dStartOverrideM = 300.0f; // those near the cut enlarge
    auto two = MapRenderer::create(west, opts);
    ASSERT_TRUE(two);
    ASSERT_TRUE((*two)->addPack(east));
    const auto packs = (*two)->packs();
    (*two)->setCamera(Camera::lookAt(glm::dvec3(0.0), 1200.0, 85.0, 0.0)); // the cut is x = 0
    h->context.bindTarget();
    loamap::testing::inspect(**two).renderSettled(W, H);
    int blocks = 0, buildings = 0, missed = 0;
    for (std::uint32_t k = 0; k < 2; ++k) {
        const pack::Manifest &mine = packs[k]->manifest(), &theirs = packs[1 - k]->manifest();
        for (const LandmarkState &l : loamap::testing::inspect(**two).activeLandmarks(1 - k)) {
            if (l.scale <= 1.0001f) continue;
            const glm::vec2 c(test::carried(theirs, mine, glm::dvec2(l.centreEnu + l.offsetM)));
            const float zone = opts.landmarks.zeta * l.scale * l.radiusM;
            for (const pack::Feature &f : mine.features) {
                const glm::vec2 centre(0.5f * (f.boundsM[0] + f.boundsM[2]),
                                       0.5f * (f.boundsM[1] + f.boundsM[3]));
                if (glm::distance(centre, c) > 0.9f * zone) continue; // well inside the zone
                const std::array<float, 4> d = loamap::testing::inspect(**two).deformation(f.id, k);
                if (f.kind == pack::FeatureKind::Block) {
                    ++blocks;
                    missed += d[3] < 0.5f;
                } else if (f.kind == pack::FeatureKind::Building) {
                    ++buildings;
                    missed += d[2] >= 1.0f;
                }
            }
        }
    }
    EXPECT_GT(blocks + buildings, 0) << "no zone reaches across the cut: the test cannot fail";
    EXPECT_EQ(missed, 0) << "of " << blocks << " blocks and " << buildings << " buildings";
    std::printf("across the cut: %d blocks and %d buildings in the other pack's zones\n", blocks,
                buildings);
}
