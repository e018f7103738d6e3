// SPDX-License-Identifier: MIT
// Labels on the map: on the bundled cities (OSM names, no overlaps, in the frame,
// upright, really drawn), a synthetic curved road (glyphs on the curve and its tangent), fades
// over a slow pan (no blinking), anchors through the bend and the landmark frame, and the POI
// rules (thinning by the area served, the density cap, ranks around street names).
#include "RenderHarness.h"
#include "TestPacks.h"
#include "io/OsmReader.h"
#include "labels/LabelPlacer.h"
#include "model/model.h"
#include "pipeline/pipeline.h"

#include <loamap/Isocontours.h>
#include <loamap/MapRenderer.h>
#include <loamap/pack/PackWriter.h>
#include <loamap/testing/RendererInspector.h>

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

using namespace loamap;
using loamap::testing::DrawnLabel;
using loamap::testing::inspect;

class LabelGLTest : public test::GlTest {};

namespace {

constexpr int W = 800, H = 600;

bool overlap(const std::array<float, 4> &a, const std::array<float, 4> &b) {
    return a[0] < b[2] && b[0] < a[2] && a[1] < b[3] && b[1] < a[3];
}

void checkCity(const std::shared_ptr<const pack::PackReader> &pack,
               const std::set<std::string> &names, const Camera &cam, tools::Headless *h) {
    std::vector<std::uint8_t> px[2];
    std::vector<DrawnLabel> drawn;
    for (int on = 0; on < 2; ++on) {
        MapOptions o;
        o.labels.enabled = on == 1;
        o.labels.pois = false;        // street and landmark names (ContentGLTest: with POIs and
        o.labels.attribution = false; // the attribution in the corner)
        auto map = MapRenderer::create(pack, o);
        ASSERT_TRUE(map);
        (*map)->setCamera(cam);
        px[on] = test::renderRgba(*h, **map, W, H);
        if (on) drawn = inspect(**map).drawnLabels();
    }
    int roads = 0;
    ASSERT_GE(drawn.size(), 8u);
    for (std::size_t i = 0; i < drawn.size(); ++i) {
        const DrawnLabel &l = drawn[i];
        if (l.kind == pack::LabelKind::Road) {
            ++roads;
            EXPECT_TRUE(names.count(l.text)) << "'" << l.text << "' is no OSM street name or ref";
            // Upright: every glyph's baseline within 90° of +x, and the glyphs follow each
            // other along it (read left to right, never mirrored or reversed).
            ASSERT_EQ(l.glyphAnglesDeg.size(), l.glyphsPx.size()) << l.text;
            for (std::size_t g = 0; g < l.glyphAnglesDeg.size(); ++g) {
                const float a = glm::radians(l.glyphAnglesDeg[g]);
                EXPECT_GE(std::cos(a), -1e-3f) << l.text << " glyph " << g << " upside down";
                if (g == 0) continue;
                const auto &p = l.glyphsPx[g - 1], &q = l.glyphsPx[g];
                const glm::vec2 step(0.5f * (q[0] + q[2] - p[0] - p[2]),
                                     0.5f * (q[1] + q[3] - p[1] - p[3]));
                EXPECT_GT(glm::dot(step, glm::vec2(std::cos(a), std::sin(a))), 0.0f)
                    << l.text << " glyph " << g << " goes backwards";
            }
        }
        int differing = 0, inside = 0;
        for (const auto &g : l.glyphsPx) {
            EXPECT_TRUE(g[0] >= 0 && g[1] >= 0 && g[2] <= W && g[3] <= H) << l.text;
            for (int y = int(g[1]); y < int(g[3]); ++y)
                for (int x = int(g[0]); x < int(g[2]); ++x, ++inside) {
                    const std::size_t k = (std::size_t(y) * W + x) * 4;
                    differing +=
                        std::abs(px[0][k] - px[1][k]) + std::abs(px[0][k + 1] - px[1][k + 1]) > 40;
                }
            // No glyph of one label overlaps a glyph of another.
            for (std::size_t j = i + 1; j < drawn.size(); ++j)
                for (const auto &o : drawn[j].glyphsPx)
                    EXPECT_FALSE(overlap(g, o)) << l.text << " / " << drawn[j].text;
        }
        EXPECT_GT(differing, inside / 10) << "'" << l.text << "' is not drawn";
    }
    EXPECT_GE(roads, 3);
}

} // namespace

TEST_F(LabelGLTest, OnTheBundledCitiesLabelsAreNamesNeverOverlapAndAreDrawn) {
    tools::Headless *h = target(W, H);
    for (const char *city : {"monaco-latest.osm.pbf", "Helsinki.osm.pbf"}) {
        auto data = prep::readOsm(std::string(LOAMAP_TEST_DATA_DIR) + "/osm/" + city, {});
        ASSERT_TRUE(data);
        std::set<std::string> names;
        for (const prep::Road &r : data->roads)
            names.insert(r.name.empty() ? r.ref : r.name);
        const auto &b = data->boundsM;
        const glm::dvec3 centre(0.5 * (b[0] + b[2]), 0.5 * (b[1] + b[3]), 0.0);
        const auto pack = std::string(city) == "monaco-latest.osm.pbf"
                              ? test::monaco()
                              : test::packFrom(std::move(*data));
        checkCity(pack, names,
                  Camera::lookAt(std::string(city) == "Helsinki.osm.pbf" ? centre : glm::dvec3(0.0),
                                 900.0, 40.0, 20.0),
                  h);
    }
}

TEST(LabelPlacerTest, GlyphsFollowACurvedRoadOnItsTangentAndStayUpright) {
    // A synthetic pack: one road label along a quarter circle of radius 200 m, glyph bitmaps
    // centred a third of an em above their baseline (so their centres sit on the road).
    pack::Manifest m;
    m.glyphs.width = 64, m.glyphs.height = 64, m.glyphs.emPx = 32, m.glyphs.spreadPx = 6;
    m.glyphs.glyphs = {{0, 0, 16, 20, 0, std::int16_t(std::lround(0.33 * 32 + 10))}};
    m.glyphs.pixels.assign(64 * 64, 255);
    pack::Label l;
    l.kind = pack::LabelKind::Road;
    l.text = "xxxxxx";
    for (int i = 0; i < 6; ++i)
        l.glyphs.push_back({0, float(18 * i), 0.0f});
    l.advancePx = 6 * 18;
    const glm::dvec2 c(300.0, 300.0);
    for (int i = 0; i <= 60;
         ++i) { // from the west point anticlockwise? no: clockwise, over the top
        const double a = glm::radians(180.0 - 90.0 * i / 60.0);
        l.pointsM.push_back({float(c.x + 200 * std::cos(a)), float(c.y - 200 * std::sin(a)), 0.0f});
    }
    m.labels = {l};
    LabelPlacer placer(m);
    LabelOptions o;
    o.sizePx = 32.0f; // scale 1: a glyph is 16 x 20 px
    const ProjectFn identity = [](const glm::dvec3 &p, glm::dvec2 &px) {
        px = glm::dvec2(p.x, p.y);
        return true;
    };
    const LabelFrame f = placer.place(identity, 800, 600, o, std::nullopt, {});
    ASSERT_EQ(f.labels.size(), 1u);
    ASSERT_EQ(f.glyphs.size(), 6u);
    for (const PlacedGlyph &g : f.glyphs) {
        const glm::dvec2 v = glm::dvec2(g.centrePx) - c;
        EXPECT_NEAR(glm::length(v), 200.0, 1.0) << "off the curve";
        // The tangent of a circle at v is v turned by 90 degrees; upright: pointing right.
        glm::dvec2 t(-v.y, v.x);
        if (t.x < 0) t = -t;
        const double want = std::atan2(t.y, t.x);
        EXPECT_NEAR(std::remainder(g.angleRad - want, 2 * M_PI), 0.0, glm::radians(1.5));
        EXPECT_GE(std::cos(g.angleRad), 0.0); // upright
    }
    // Drawn right to left (reversed points) it places the same glyphs: still upright.
    std::reverse(m.labels[0].pointsM.begin(), m.labels[0].pointsM.end());
    LabelPlacer back(m);
    const LabelFrame r = back.place(identity, 800, 600, o, std::nullopt, {});
    ASSERT_EQ(r.glyphs.size(), 6u);
    for (std::size_t i = 0; i < 6; ++i)
        EXPECT_NEAR(glm::distance(r.glyphs[i].centrePx, f.glyphs[i].centrePx), 0.0f, 1.0f);
    // A hairpin (turning 180 degrees under the text) is rejected.
    m.labels[0].pointsM = {{100, 100, 0}, {160, 100, 0}, {162, 104, 0}, {100, 108, 0}};
    LabelPlacer hairpin(m);
    EXPECT_TRUE(hairpin.place(identity, 800, 600, o, std::nullopt, {}).labels.empty());
}

TEST_F(LabelGLTest, ASlowPanFadesLabelsWithoutBlinking) {
    target(W, H);
    auto map = MapRenderer::create(test::monaco());
    ASSERT_TRUE(map);
    const LabelOptions o;
    std::map<std::uint32_t, std::vector<float>> opacity; // by label, one value a frame
    const int frames = 60;
    for (int i = 0; i < frames; ++i) {
        const double t = i / 30.0; // 30 fps
        (*map)->update(Camera::lookAt(glm::dvec3(-300.0 + 8.0 * i, -100.0, 0.0), 900.0, 40.0, 20.0),
                       t);
        if (i == 0)
            inspect(**map).renderComplete(W, H);
        else
            (*map)->render(W, H);
        std::map<std::uint32_t, float> now;
        for (const DrawnLabel &l : inspect(**map).drawnLabels())
            now[l.label] = l.opacity;
        for (auto &[text, v] : opacity)
            v.push_back(now.count(text) ? now[text] : 0.0f);
        for (const auto &[text, op] : now)
            if (!opacity.count(text))
                opacity[text] = std::vector<float>(std::size_t(i), 0.0f),
                opacity[text].push_back(op);
    }
    ASSERT_GT(opacity.size(), 5u);
    const float step = (1.0f / 30.0f) / o.fadeSeconds + 1e-3f;
    for (const auto &[text, v] : opacity) {
        int rises = 0;
        for (std::size_t k = 1; k < v.size(); ++k) {
            EXPECT_LE(std::abs(v[k] - v[k - 1]), step) << text << " frame " << k;
            rises += v[k] > 0.0f && v[k - 1] == 0.0f;
        }
        EXPECT_LE(rises, 1) << text << " went visible, hidden and visible again";
    }
}

TEST_F(LabelGLTest, LandmarkLabelsFollowTheBendAndTheLandmarkFrame) {
    target(W, H);
    for (ViewMode mode : {ViewMode::Perspective, ViewMode::BirdsEye}) {
        MapOptions o;
        o.view.mode = mode;
        o.view.transitionSeconds = 0.0;
        auto map = MapRenderer::create(test::monaco(), o);
        ASSERT_TRUE(map);
        const Camera cam = Camera::lookAt(glm::dvec3(0.0), 1500.0, 35.0, 20.0);
        (*map)->setCamera(cam);
        inspect(**map).renderComplete(W, H);
        const pack::Manifest &m = (*map)->manifest();
        std::map<std::string, glm::dvec2> expected;
        for (const LandmarkState &st : inspect(**map).activeLandmarks())
            for (const pack::Label &l : m.labels)
                if (l.kind == pack::LabelKind::Landmark && l.featureId == st.featureId) {
                    const auto f =
                        std::find_if(m.features.begin(), m.features.end(),
                                     [&](const pack::Feature &x) { return x.id == st.featureId; });
                    ASSERT_NE(f, m.features.end());
                    const glm::dvec3 top(
                        st.centreEnu.x + st.offsetM.x, st.centreEnu.y + st.offsetM.y,
                        double(l.pointsM[0][2]) - f->heightM + f->heightM * st.scale);
                    expected[l.text] = glm::dvec2(
                        cam.projectToPixel(bendPoint(inspect(**map).currentBend(), top), W, H));
                }
        int checked = 0;
        for (const DrawnLabel &l : inspect(**map).drawnLabels()) {
            auto it = expected.find(l.text);
            if (l.kind != pack::LabelKind::Landmark || it == expected.end()) continue;
            ++checked;
            EXPECT_NEAR(0.5 * (l.bboxPx[0] + l.bboxPx[2]), it->second.x, 2.0) << l.text;
            EXPECT_LT(l.bboxPx[3], it->second.y + 2.0) << l.text << " sits above its landmark";
            EXPECT_GT(l.bboxPx[3], it->second.y - 40.0) << l.text;
        }
        EXPECT_GE(checked, 2) << int(mode);
    }
}

namespace {

// Two streets crossing where their labels would meet (screen pixels as metres): a major one
// (rank 5) along x, a minor one (rank 1) along y.
pack::Manifest crossingStreets() {
    pack::Manifest m;
    m.glyphs.width = 64, m.glyphs.height = 64, m.glyphs.emPx = 32, m.glyphs.spreadPx = 6;
    m.glyphs.glyphs = {{0, 0, 16, 20, 0, 20}};
    m.glyphs.pixels.assign(64 * 64, 255);
    auto street = [](std::uint8_t rank, glm::vec2 a, glm::vec2 b) {
        pack::Label l;
        l.kind = pack::LabelKind::Road, l.rank = rank, l.text = "xxxx", l.advancePx = 72;
        for (int i = 0; i < 4; ++i)
            l.glyphs.push_back({0, float(18 * i), 0.0f});
        l.pointsM = {{a.x, a.y, 0}, {b.x, b.y, 0}};
        return l;
    };
    m.labels = {street(5, {200, 300}, {400, 300}), street(1, {300, 200}, {300, 400})};
    return m;
}

const ProjectFn asPixels = [](const glm::dvec3 &p, glm::dvec2 &px) {
    px = glm::dvec2(p.x, p.y);
    return true;
};

} // namespace

TEST(LabelPlacerTest, TheRoutesStreetsRankFirst) {
    // The major street wins, unless the route follows the minor one.
    const pack::Manifest m = crossingStreets();
    LabelPlacer placer(m);
    LabelOptions o;
    o.sizePx = 32.0f;
    LabelFrame f = placer.place(asPixels, 800, 600, o, std::nullopt, {});
    ASSERT_EQ(f.labels.size(), 1u);
    EXPECT_EQ(f.labels[0].label, 0u);
    const std::vector<glm::dvec2> route = {{300, 150}, {300, 450}};
    LabelPlacer routed(m);
    routed.setRoute(route);
    EXPECT_TRUE(routed.onRoute(1));
    EXPECT_FALSE(routed.onRoute(0));
    f = routed.place(asPixels, 800, 600, o, std::nullopt, {});
    ASSERT_EQ(f.labels.size(), 1u);
    EXPECT_EQ(f.labels[0].label, 1u);
}

TEST(LabelPlacerTest, SeveralPacksPlaceTheirLabelsInOnePriorityOrder) {
    // The crossing streets in two packs, the minor one in the first: placed together, the
    // second pack's major street wins, as in one pack holding both, and each pack's frame
    // holds its own labels only. Placed pack after pack, the first pack's minor street would
    // keep the major one off the screen.
    pack::Manifest first = crossingStreets(), second = first;
    first.labels = {second.labels[1]};
    second.labels = {second.labels[0]};
    LabelOptions o;
    o.sizePx = 32.0f;
    LabelPlacer a(first), b(second);
    for (int frame = 0; frame < 2; ++frame) { // the second frame: what was shown keeps its place
        a.gather(asPixels, 800, 600, o, std::nullopt, {});
        b.gather(asPixels, 800, 600, o, std::nullopt, {});
        LabelPlacer *const both[] = {&a, &b};
        LabelPlacer::placeTogether(both, asPixels, {});
        const LabelFrame fa = a.finish(), fb = b.finish();
        EXPECT_TRUE(fa.labels.empty()) << frame;
        ASSERT_EQ(fb.labels.size(), 1u) << frame;
        EXPECT_EQ(fb.labels[0].label, 0u);
        EXPECT_EQ(fa.candidates, 1u);
        EXPECT_EQ(fb.candidates, 1u);
    }
    // Alone, the first pack shows its street.
    LabelPlacer alone(first);
    EXPECT_EQ(alone.place(asPixels, 800, 600, o, std::nullopt, {}).labels.size(), 1u);
    // A street shown in the last frame keeps its place against a higher-ranked one that
    // arrives: the second pack's street, newly gathered beside the first pack's shown one,
    // waits (no label blinks when a pack is added).
    LabelPlacer c(first), d(second);
    c.place(asPixels, 800, 600, o, std::nullopt, {});
    c.gather(asPixels, 800, 600, o, std::nullopt, {});
    d.gather(asPixels, 800, 600, o, std::nullopt, {});
    LabelPlacer *const both[] = {&c, &d};
    LabelPlacer::placeTogether(both, asPixels, {});
    EXPECT_EQ(c.finish().labels.size(), 1u);
    EXPECT_TRUE(d.finish().labels.empty());
}

TEST(LabelPlacerTest, AStreetAcrossACutIsNamedOncePerRepeatDistance) {
    // One street cut in two at x = 400, a label in each pack: placed together, the second
    // pack's name, 210 px from the first's, gives way (the repeat distance is 250 px); 260 px
    // apart both show. One pack holding both halves as two labels names each.
    pack::Manifest first = crossingStreets(), second = first;
    auto half = [&](float x0, float x1) {
        pack::Label l = first.labels[0];
        l.pointsM = {{x0, 300, 0}, {x1, 300, 0}};
        return l;
    };
    LabelOptions o;
    o.sizePx = 32.0f;
    for (const float gap : {20.0f, 120.0f}) {
        first.labels = {half(200, 400 - 0.5f * gap)};
        second.labels = {half(400 + 0.5f * gap, 600)};
        LabelPlacer a(first), b(second);
        a.gather(asPixels, 800, 600, o, std::nullopt, {});
        b.gather(asPixels, 800, 600, o, std::nullopt, {});
        LabelPlacer *const both[] = {&a, &b};
        LabelPlacer::placeTogether(both, asPixels, {});
        EXPECT_EQ(a.finish().labels.size(), 1u);
        EXPECT_EQ(b.finish().labels.size(), gap > 100.0f ? 1u : 0u) << gap;
        pack::Manifest one = first;
        one.labels.push_back(second.labels[0]);
        LabelPlacer c(one);
        EXPECT_EQ(c.place(asPixels, 800, 600, o, std::nullopt, {}).labels.size(), 2u) << gap;
    }
}

TEST_F(LabelGLTest, IndexContoursOfSteppedTerrainCarryTheirAltitudes) {
    // Montserrat's DEM alone: stepped terrain with index contours every 5th level.
    prep::Settings s;
    s.demPath = std::string(LOAMAP_TEST_DATA_DIR) + "/dem/N41E001.hgt";
    s.terrainSpacingM = 90.0;
    prep::SourceData area;
    area.originLatDeg = 41.6, area.originLonDeg = 1.82;
    area.boundsM = {-4000, -4000, 4000, 4000};
    auto built = prep::buildPackWithTerrain(std::move(area), s, {});
    ASSERT_TRUE(built) << built.error().describe();
    auto bytes = pack::serializePack(built->manifest, built->blobs);
    ASSERT_TRUE(bytes);
    auto reader = pack::PackReader::fromBytes(*bytes);
    ASSERT_TRUE(reader);
    MapOptions o;
    o.terrain.mode = TerrainMode::Stepped;
    o.terrain.levels = 20;
    auto map = MapRenderer::create(std::make_shared<const pack::PackReader>(std::move(*reader)), o);
    ASSERT_TRUE(map);
    const Camera cam = Camera::lookAt(glm::dvec3(0.0, 0.0, 700.0), 9000.0, 50.0, 20.0);
    (*map)->setCamera(cam);
    inspect(**map).renderComplete(W, H);
    const pack::TerrainInfo &t = (*map)->manifest().terrain;
    const Isovalues iso = isovaluesForLevels(t.minM, t.maxM, 20);
    int contours = 0;
    for (const DrawnLabel &l : inspect(**map).drawnLabels()) {
        if (l.kind != pack::LabelKind::Contour) continue;
        ++contours;
        // "<value> m" with an index isovalue: base + k * 5 steps.
        ASSERT_GT(l.text.size(), 2u);
        EXPECT_EQ(l.text.substr(l.text.size() - 2), " m");
        const double v = std::stod(l.text);
        const double k = (v - iso.baseM) / (5.0 * iso.stepM);
        EXPECT_NEAR(k, std::round(k), 0.5 / (5.0 * iso.stepM) + 1e-6) << l.text;
        for (const auto &g : l.glyphsPx)
            EXPECT_TRUE(g[0] >= 0 && g[1] >= 0 && g[2] <= W && g[3] <= H);
    }
    EXPECT_GE(contours, 3);
}

namespace {

// A synthetic pack of POIs: one text glyph (16 x 20 at scale 1), one icon glyph (28 x 28), POIs
// at `points` (metres) with `ranks`, each named "xx".
pack::Manifest poiPack(const std::vector<glm::dvec2> &points, const std::vector<int> &ranks) {
    pack::Manifest m;
    m.glyphs.width = 64, m.glyphs.height = 64, m.glyphs.emPx = 32, m.glyphs.spreadPx = 6;
    m.glyphs.glyphs = {{0, 0, 16, 20, 0, 21}, {16, 0, 28, 28, 0, 28}};
    m.glyphs.pixels.assign(64 * 64, 255);
    for (std::size_t i = 0; i < points.size(); ++i) {
        pack::Label l;
        l.kind = pack::LabelKind::Poi, l.rank = std::uint8_t(ranks[i]), l.text = "xx";
        l.glyphs = {{0, 0.0f, 0.0f}, {0, 18.0f, 0.0f}};
        l.advancePx = 36;
        l.pointsM = {{float(points[i].x), float(points[i].y), 0.0f}};
        m.pois.push_back({std::uint32_t(m.labels.size()), std::int64_t(i + 1), pack::OsmType::Node,
                          pack::PoiCategory::Cafe, 1});
        m.labels.push_back(std::move(l));
    }
    return m;
}

} // namespace

// The thinning rule exactly: a POI of rank r shows while 15 m x 2^(r / 48) spans poiServedPx
// on screen. The POIs stand 4 km apart, each drawn at its own 150 px cell, and the metres
// around each scale to pixels by the view's scale, so nothing else hides them.
TEST(LabelPlacerTest, PoisShowWhileTheAreaTheyServeSpansTheStatedPixels) {
    std::vector<glm::dvec2> points;
    std::vector<int> ranks;
    for (int r = 0; r < 256; r += 15)
        points.emplace_back(4000.0 * (r / 15 % 8), 4000.0 * (r / 15 / 8)), ranks.push_back(r);
    const pack::Manifest m = poiPack(points, ranks);
    for (const double metresPerPx : {0.5, 2.0, 8.0}) {
        LabelPlacer placer(m);
        LabelOptions o;
        o.sizePx = 16.0f, o.attribution = false;
        const ProjectFn project = [&](const glm::dvec3 &p, glm::dvec2 &px) {
            const glm::dvec2 cell = glm::round(glm::dvec2(p) / 4000.0);
            px = 150.0 * cell + 40.0 + (glm::dvec2(p) - 4000.0 * cell) / metresPerPx;
            return true;
        };
        const LabelFrame f = placer.place(project, 8 * 150, 3 * 150, o, std::nullopt, {});
        std::set<int> shown;
        for (const PlacedLabel &l : f.labels)
            if (l.poi != kNoIndex) shown.insert(ranks[l.poi]);
        for (int r : ranks) {
            const bool wanted = 15.0 * std::exp2(r / 48.0) / metresPerPx >= o.poiServedPx;
            EXPECT_EQ(shown.count(r) == 1, wanted) << "rank " << r << " at " << metresPerPx;
        }
    }
}

// The density cap: of POIs 30 px apart, those drawn keep poiSpacingPx apart; a prominent POI (rank
// >= 128) ranks above a street name, a minor one below it.
TEST(LabelPlacerTest, PoisKeepTheDensityCapAndRankAroundStreetNames) {
    std::vector<glm::dvec2> points;
    std::vector<int> ranks;
    for (int i = 0; i < 100; ++i)
        points.emplace_back(20.0 + 30.0 * (i % 10), 20.0 + 30.0 * (i / 10)), ranks.push_back(200);
    LabelOptions o;
    o.sizePx = 16.0f, o.iconSizePx = 8.0f, o.paddingPx = 0.0f, o.attribution = false;
    o.poiServedPx = 0.0f;
    const ProjectFn identity = [](const glm::dvec3 &p, glm::dvec2 &px) {
        px = glm::dvec2(p.x, p.y);
        return true;
    };
    {
        const pack::Manifest m = poiPack(points, ranks);
        LabelPlacer placer(m);
        const LabelFrame f = placer.place(identity, 400, 400, o, std::nullopt, {});
        std::vector<glm::vec2> centres;
        for (const PlacedLabel &l : f.labels) {
            const glm::vec2 c(0.5f * (l.iconPx[0] + l.iconPx[2]),
                              0.5f * (l.iconPx[1] + l.iconPx[3]));
            for (const glm::vec2 &other : centres)
                EXPECT_GE(glm::distance(c, other), o.poiSpacingPx - 1e-3f);
            centres.push_back(c);
        }
        EXPECT_GE(f.labels.size(), 4u);
    }
    // A street label through the POI at (200, 200): a prominent POI wins the spot, a minor one
    // gives it up.
    for (const int rank : {200, 20}) {
        pack::Manifest m = poiPack({{200.0, 200.0}}, {rank});
        pack::Label road;
        road.kind = pack::LabelKind::Road, road.rank = 5, road.text = "xxxxxx";
        for (int i = 0; i < 6; ++i)
            road.glyphs.push_back({0, float(18 * i), 0.0f});
        road.advancePx = 108;
        road.pointsM = {{100.0f, 200.0f, 0.0f}, {300.0f, 200.0f, 0.0f}};
        m.labels.push_back(road);
        LabelPlacer placer(m);
        const LabelFrame f = placer.place(identity, 400, 400, o, std::nullopt, {});
        ASSERT_EQ(f.labels.size(), 1u) << "rank " << rank;
        EXPECT_EQ(f.labels[0].kind, rank >= 128 ? pack::LabelKind::Poi : pack::LabelKind::Road);
    }
}
