// SPDX-License-Identifier: MIT
// Styles on the sample city: the night style recolours water, ground and roads and leaves the
// geometry as it was; far roads stay at least MapStyle::roadMinWidthPx wide on screen.
#include "RenderHarness.h"
#include "TestPacks.h"

#include <loamap/MapRenderer.h>
#include <loamap/StyleJson.h>
#include <loamap/testing/RendererInspector.h>

#include <gtest/gtest.h>

#include <unordered_map>

using namespace loamap;
using loamap::testing::inspect;

class StyleGLTest : public test::GlTest {};

namespace {

float luma(const std::uint8_t *p) { return 0.3f * p[0] + 0.59f * p[1] + 0.11f * p[2]; }

// Magenta, lit and fogged any amount: the test's road colour.
bool magenta(const std::vector<std::uint8_t> &rgba, int w, int x, int y) {
    const std::uint8_t *p = &rgba[4 * (std::size_t(y) * std::size_t(w) + std::size_t(x))];
    return p[0] > p[1] + 60 && p[2] > p[1] + 60 && std::abs(p[0] - p[2]) < 40;
}

} // namespace

TEST_F(StyleGLTest, NightRecoloursWaterGroundAndRoadsAndKeepsTheGeometry) {
    constexpr int W = 320, H = 240;
    tools::Headless *h = target(W, H);
    MapOptions o;
    o.labels.enabled = false;    // text over the pixels compared
    o.landmarks.enabled = false; // their displacement moves from frame to frame
    auto map = MapRenderer::create(test::monaco(), o);
    ASSERT_TRUE(map);
    // From above the harbour: water, roads, blocks and the ground between them.
    (*map)->setCamera(Camera::lookAt(glm::dvec3(0.0), 1200.0, 90.0, 0.0));
    h->context.bindTarget();
    ASSERT_TRUE(inspect(**map).renderComplete(W, H).complete);
    const auto day = h->context.readRgba();
    const auto idsDay = inspect(**map).renderIds(W, H);
    MapOptions night = (*map)->options();
    ASSERT_TRUE(applyStyleJson(*builtinStyle("night"), night));
    ASSERT_TRUE((*map)->setOptions(night));
    h->context.bindTarget();
    ASSERT_TRUE(inspect(**map).renderComplete(W, H).complete);
    const auto dark = h->context.readRgba();
    EXPECT_EQ(inspect(**map).renderIds(W, H), idsDay) << "a style moved the geometry";

    std::unordered_map<std::uint32_t, const pack::Feature *> byId;
    for (const pack::Feature &f : (*map)->manifest().features)
        byId[f.id] = &f;
    struct Group {
        const char *name;
        double dayLuma = 0, nightLuma = 0, nightRed = 0, nightBlue = 0;
        int n = 0;
    } water{"water"}, ground{"ground"}, road{"road"};
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            const std::uint32_t id = test::idAt(idsDay, W, x, y);
            const auto it = byId.find(id);
            Group *g = id == 0 ? &ground : nullptr;
            if (it != byId.end() && it->second->kind == pack::FeatureKind::Water) g = &water;
            if (it != byId.end() && it->second->kind == pack::FeatureKind::Road &&
                it->second->styleClass < pack::kRoadOutlineStyle)
                g = &road;
            if (!g) continue;
            const std::size_t i = 4 * (std::size_t(y) * W + std::size_t(x));
            g->dayLuma += luma(&day[i]), g->nightLuma += luma(&dark[i]);
            g->nightRed += dark[i], g->nightBlue += dark[i + 2];
            ++g->n;
        }
    for (const Group *g : {&water, &ground, &road}) {
        SCOPED_TRACE(g->name);
        ASSERT_GT(g->n, W * H / 200) << "too few pixels to compare";
        EXPECT_LT(g->nightLuma / g->n, 0.5 * g->dayLuma / g->n); // night is dark
    }
    EXPECT_GT(water.nightBlue, 1.5 * water.nightRed); // and its water dark blue
}

TEST_F(StyleGLTest, FarRoadsStayAtLeastTheirMinimumWidthOnScreen) {
    constexpr int W = 320, H = 240;
    tools::Headless *h = target(W, H);
    MapOptions o;
    o.labels.enabled = false;
    o.landmarks.enabled = false;
    o.style.roadColours.fill(glm::vec4(1.0f, 0.0f, 1.0f, 1.0f));
    auto map = MapRenderer::create(test::monaco(), o);
    ASSERT_TRUE(map);
    const pack::Manifest &m = (*map)->manifest();
    const auto &b = m.origin.boundsM;
    // 8 km above the city: 28 m a pixel, the widest road (24 m) below one.
    const double distanceM = 8000.0;
    const Camera camera = Camera::lookAt(glm::dvec3(0.5 * (b[0] + b[2]), 0.5 * (b[1] + b[3]), 0.0),
                                         distanceM, 90.0, 0.0);
    (*map)->setCamera(camera);
    // The LOA shown there, and points every 20 m along the roads it draws.
    std::uint32_t shown = 0;
    float best = -1.0f;
    for (std::uint32_t l = 0; l < m.loas.size(); ++l)
        if (const float c = inspect(**map).contribution(inspect(**map).loaRange(l), distanceM);
            c > best)
            best = c, shown = l;
    std::vector<glm::ivec2> along;
    for (const pack::NetworkRoad &r : m.roads.roads) {
        if (r.firstLoa == pack::kRoadNotDrawn || shown < r.firstLoa || shown > r.lastLoa) continue;
        for (std::size_t i = 0; i + 1 < r.nodes.size(); ++i) {
            const glm::dvec2 p(m.roads.nodesM[r.nodes[i]][0], m.roads.nodesM[r.nodes[i]][1]),
                q(m.roads.nodesM[r.nodes[i + 1]][0], m.roads.nodesM[r.nodes[i + 1]][1]);
            for (double t = 0.0; t < glm::distance(p, q); t += 20.0) {
                const glm::dvec2 at = p + (q - p) * (t / glm::distance(p, q));
                const glm::dvec3 s =
                    (*map)->viewProbe().toScreen(camera, glm::dvec3(at, 0.0), {W, H});
                if (s.x >= 1 && s.y >= 1 && s.x < W - 1 && s.y < H - 1)
                    along.emplace_back(int(s.x), int(s.y));
            }
        }
    }
    ASSERT_GT(along.size(), 200u) << "LOA " << shown << " draws too few roads";
    double hitAt[2] = {0, 0};
    int roadPixels[2] = {0, 0};
    for (const int k : {0, 1}) {
        MapOptions withWidth = (*map)->options();
        withWidth.style.roadMinWidthPx = k == 0 ? 0.0f : 1.5f;
        ASSERT_TRUE((*map)->setOptions(withWidth));
        h->context.bindTarget();
        ASSERT_TRUE(inspect(**map).renderComplete(W, H).complete);
        const auto rgba = h->context.readRgba();
        for (int y = 0; y < H; ++y)
            for (int x = 0; x < W; ++x)
                roadPixels[k] += magenta(rgba, W, x, y);
        int hits = 0;
        // The pixel a point of the line falls in has its centre within 0.71 px of the line:
        // a ribbon 1.5 px wide covers it.
        for (const glm::ivec2 p : along)
            hits += magenta(rgba, W, p.x, p.y);
        hitAt[k] = double(hits) / double(along.size());
    }
    std::printf("far roads: %zu points along LOA %u's roads, %.0f %% on the road colour without "
                "the minimum width (%d px), %.0f %% with 1.5 px (%d px)\n",
                along.size(), shown, 100.0 * hitAt[0], roadPixels[0], 100.0 * hitAt[1],
                roadPixels[1]);
    EXPECT_GT(hitAt[1], 0.9) << "the roads break up far away";
    EXPECT_LT(hitAt[0], hitAt[1] - 0.2) << "the control: without the minimum they break up";
}
