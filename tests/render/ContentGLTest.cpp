// SPDX-License-Identifier: MIT
// Map content on the bundled cities: POIs with their icons (many categories, thinned with
// distance, a density cap, no overlaps with labels or markers), an app's marker at a street
// corner in every view (and picked as the marker), feature records of the tallest landmarks,
// the attribution in the corner, rectangle queries from the id pass.
#include "RenderHarness.h"
#include "TestPacks.h"
#include "io/OsmReader.h"
#include "model/model.h"

#include <loamap/Geodesy.h>
#include <loamap/MapRenderer.h>
#include <loamap/testing/RendererInspector.h>

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

using namespace loamap;
using loamap::testing::DrawnLabel;
using loamap::testing::inspect;

class ContentGLTest : public test::GlTest {};

namespace {

constexpr int W = 800, H = 600;

bool overlap(const std::array<float, 4> &a, const std::array<float, 4> &b) {
    return a[0] < b[2] && b[0] < a[2] && a[1] < b[3] && b[1] < a[3];
}

// Every box a drawn item covers: its glyphs and its icon or image.
std::vector<std::array<float, 4>> boxesOf(const DrawnLabel &l) {
    std::vector<std::array<float, 4>> out = l.glyphsPx;
    if (l.poi != 0xFFFFFFFFu || l.marker != 0xFFFFFFFFu) out.push_back(l.iconPx);
    return out;
}

struct City {
    std::string name;
    std::shared_ptr<const pack::PackReader> pack;
    prep::SourceData data;
};

std::vector<City> &cities() {
    static std::vector<City> out = [] {
        std::vector<City> c;
        for (const char *file : {"monaco-latest.osm.pbf", "Helsinki.osm.pbf", "monaco.osm.pbf"}) {
            auto data = prep::readOsm(std::string(LOAMAP_TEST_DATA_DIR) + "/osm/" + file, {});
            EXPECT_TRUE(data) << file;
            auto copy = *data;
            c.push_back({file, test::packFrom(std::move(copy)), std::move(*data)});
        }
        return c;
    }();
    return out;
}

// A junction of the road network near the pack's centre: a node two roads share.
glm::dvec2 streetCorner(const pack::Manifest &m) {
    std::map<std::uint32_t, int> uses;
    for (const pack::NetworkRoad &r : m.roads.roads)
        for (std::uint32_t n : r.nodes)
            uses[n]++;
    const auto &b = m.origin.boundsM;
    const glm::dvec2 c(0.5 * (b[0] + b[2]), 0.5 * (b[1] + b[3]));
    glm::dvec2 best(0.0);
    double bestD = 1e300;
    for (const auto &[n, k] : uses) {
        const glm::dvec2 p(m.roads.nodesM[n][0], m.roads.nodesM[n][1]);
        if (k >= 2 && glm::distance(p, c) < bestD) bestD = glm::distance(p, c), best = p;
    }
    return best;
}

} // namespace

TEST_F(ContentGLTest, PoisOfManyCategoriesAreDrawnThinnedAndNeverOverlap) {
    target(W, H);
    for (City &city : cities()) {
        auto map = MapRenderer::create(city.pack);
        ASSERT_TRUE(map);
        std::set<std::string> categories;
        std::size_t near = 0, far = 0;
        // Nine 500 m views centred on POIs spread through the pack's list (the extent of the
        // volume extract is mostly sea and countryside), each also from 3 km.
        const pack::Manifest &m = city.pack->manifest();
        ASSERT_GE(m.pois.size(), 9u);
        for (int i = 0; i < 9; ++i) {
            const auto &p = m.labels[m.pois[(2 * i + 1) * m.pois.size() / 18].label].pointsM[0];
            const glm::dvec3 at(p[0], p[1], 0.0);
            for (const double d : {500.0, 3000.0}) {
                (*map)->setCamera(Camera::lookAt(at, d, 55.0, 30.0 * i));
                ASSERT_TRUE(inspect(**map).renderComplete(W, H).complete);
                const std::vector<DrawnLabel> drawn = inspect(**map).drawnLabels();
                std::vector<glm::vec2> centres;
                std::size_t pois = 0;
                for (std::size_t a = 0; a < drawn.size(); ++a) {
                    const DrawnLabel &l = drawn[a];
                    if (l.kindName == "poi") {
                        ++pois;
                        if (d < 1000.0) categories.insert(l.category);
                        // The density cap: POI icons 100 px apart at least.
                        const glm::vec2 c(0.5f * (l.iconPx[0] + l.iconPx[2]),
                                          0.5f * (l.iconPx[1] + l.iconPx[3]));
                        for (const glm::vec2 &o : centres)
                            EXPECT_GE(glm::distance(c, o), 100.0f - 1e-3f)
                                << city.name << " " << l.text;
                        centres.push_back(c);
                        EXPECT_GT(l.iconPx[2] - l.iconPx[0], 8.0f);
                        const auto poi = (*map)->poiInfo(l.poi);
                        ASSERT_TRUE(poi);
                        EXPECT_EQ(poi->name, l.text);
                        EXPECT_EQ(poi->category, l.category);
                    }
                    for (std::size_t c = a + 1; c < drawn.size(); ++c)
                        for (const auto &x : boxesOf(l))
                            for (const auto &y : boxesOf(drawn[c]))
                                EXPECT_FALSE(overlap(x, y))
                                    << city.name << ": " << l.text << " / " << drawn[c].text;
                }
                (d < 1000.0 ? near : far) += pois;
                EXPECT_LE(pois, std::size_t(W / 100 + 1) * (H / 100 + 1));
            }
        }
        std::printf("%s: %zu POIs at 500 m, %zu at 3 km, %zu categories\n", city.name.c_str(), near,
                    far, categories.size());
        EXPECT_GE(categories.size(), 10u) << city.name;
        EXPECT_LT(far, near / 2) << city.name << ": POIs thin out with distance";
        EXPECT_GE(near, 9u * 2u) << city.name;
    }
}

TEST_F(ContentGLTest, PoiIconsAreDrawnAndPickAsThePoi) {
    tools::Headless *h = target(W, H);
    const City &city = cities().front();
    std::vector<std::uint8_t> px[2];
    std::vector<DrawnLabel> drawn;
    const Camera cam = Camera::lookAt(glm::dvec3(0.0), 600.0, 55.0, 0.0);
    std::unique_ptr<MapRenderer> shown;
    for (int on = 0; on < 2; ++on) {
        MapOptions o;
        o.labels.pois = on == 1;
        auto map = MapRenderer::create(city.pack, o);
        ASSERT_TRUE(map);
        (*map)->setCamera(cam);
        px[on] = test::renderRgba(*h, **map, W, H);
        if (on) drawn = inspect(**map).drawnLabels(), shown = std::move(*map);
    }
    std::size_t pois = 0;
    for (const DrawnLabel &l : drawn) {
        if (l.kindName != "poi") continue;
        ++pois;
        int differing = 0, inside = 0;
        for (int y = int(l.iconPx[1]); y < int(l.iconPx[3]); ++y)
            for (int x = int(l.iconPx[0]); x < int(l.iconPx[2]); ++x, ++inside) {
                const std::size_t k = (std::size_t(y) * W + x) * 4;
                differing +=
                    std::abs(px[0][k] - px[1][k]) + std::abs(px[0][k + 2] - px[1][k + 2]) > 40;
            }
        EXPECT_GT(differing, inside / 8) << l.text << "'s icon is not drawn";
        const int cx = int(0.5f * (l.iconPx[0] + l.iconPx[2]));
        const int cy = int(0.5f * (l.iconPx[1] + l.iconPx[3]));
        const Hit hit = shown->hit(cx, cy, W, H);
        EXPECT_EQ(hit.kind, HitKind::Poi) << l.text;
        EXPECT_EQ(hit.id, l.poi) << l.text;
    }
    EXPECT_GE(pois, 5u);
}

TEST_F(ContentGLTest, AMarkerAtAStreetCornerSitsThereInEveryViewAndPicksAsTheMarker) {
    tools::Headless *h = target(W, H);
    // The bundled cities, and the sample on its DEM: the marker stands on the terrain drawn.
    std::vector<std::pair<std::string, std::shared_ptr<const pack::PackReader>>> packs;
    for (City &city : cities())
        packs.emplace_back(city.name, city.pack);
    packs.emplace_back("monaco on N43E007", test::monacoWithTerrain());
    for (auto &city : packs) {
        const glm::dvec2 corner = streetCorner(city.second->manifest());
        MapOptions o;
        o.view.transitionSeconds = 0.0;
        auto map = MapRenderer::create(city.second, o);
        ASSERT_TRUE(map);
        Marker m;
        m.id = 7, m.positionM = corner, m.width = 24, m.height = 32, m.text = "Meet here";
        for (int i = 0; i < m.width * m.height; ++i) // opaque red, premultiplied
            m.rgba.insert(m.rgba.end(), {230, 20, 20, 255});
        ASSERT_TRUE((*map)->setMarker(m));
        for (const ViewMode mode :
             {ViewMode::Perspective, ViewMode::BirdsEye, ViewMode::Pedestrian}) {
            o.view.mode = mode;
            ASSERT_TRUE((*map)->setOptions(o));
            const Camera cam = Camera::lookAt(glm::dvec3(corner, 0.0),
                                              mode == ViewMode::Pedestrian ? 400.0 : 700.0,
                                              mode == ViewMode::Pedestrian ? 15.0 : 50.0, 35.0);
            (*map)->setCamera(cam);
            const auto rgba = test::renderRgba(*h, **map, W, H);
            const std::vector<DrawnLabel> drawn = inspect(**map).drawnLabels();
            const DrawnLabel *marker = nullptr;
            for (const DrawnLabel &l : drawn)
                if (l.marker == 7) marker = &l;
            ASSERT_NE(marker, nullptr) << city.first << " view " << int(mode);
            const glm::dvec3 at = (*map)->viewProbe().toScreen(
                cam, glm::dvec3(corner, (*map)->groundHeight(corner)), {W, H});
            // The anchor (the image's bottom centre) on the corner, within 2 px.
            EXPECT_NEAR(0.5 * (marker->iconPx[0] + marker->iconPx[2]), at.x, 2.0) << city.first;
            EXPECT_NEAR(marker->iconPx[3], at.y, 2.0) << city.first;
            EXPECT_EQ(marker->text, "Meet here");
            const int cx = int(0.5f * (marker->iconPx[0] + marker->iconPx[2]));
            const int cy = int(0.5f * (marker->iconPx[1] + marker->iconPx[3]));
            const std::size_t k = (std::size_t(cy) * W + cx) * 4;
            EXPECT_GT(rgba[k], 200);
            EXPECT_LT(rgba[k + 1], 60);
            if (city.second->manifest().terrain.present) { // on the terrain, not at z = 0
                EXPECT_GT((*map)->groundHeight(corner), 1.0) << city.first;
            }
            const Hit hit = (*map)->hit(cx, cy, W, H);
            EXPECT_EQ(hit.kind, HitKind::Marker);
            EXPECT_EQ(hit.id, 7u);
        }
        // A second marker of lower priority on the same spot is hidden; always on top, it shows.
        Marker n = m;
        n.id = 8, n.priority = -1;
        ASSERT_TRUE((*map)->setMarker(n));
        auto count = [&] {
            (*map)->setCamera(Camera::lookAt(glm::dvec3(corner, 0.0), 700.0, 50.0, 35.0));
            (void)test::renderRgba(*h, **map, W, H);
            std::set<std::uint32_t> ids;
            for (const DrawnLabel &l : inspect(**map).drawnLabels())
                if (l.marker != 0xFFFFFFFFu) ids.insert(l.marker);
            return ids;
        };
        EXPECT_EQ(count(), std::set<std::uint32_t>{7u});
        n.alwaysOnTop = true;
        ASSERT_TRUE((*map)->setMarker(n));
        EXPECT_EQ(count(), (std::set<std::uint32_t>{7u, 8u}));
        EXPECT_TRUE((*map)->removeMarker(8));
        EXPECT_FALSE((*map)->removeMarker(8));
        // Bad markers are refused with the reason.
        Marker bad = m;
        bad.width = 300;
        auto r = (*map)->setMarker(bad);
        ASSERT_FALSE(r);
        EXPECT_NE(r.error().message.find("256"), std::string::npos);
        bad = m, bad.anchor.x = 2.0f;
        EXPECT_FALSE((*map)->setMarker(bad));
        bad = m, bad.positionM.x = 1e7;
        EXPECT_FALSE((*map)->setMarker(bad));
    }
}

TEST_F(ContentGLTest, FeatureInfoNamesTheTallestLandmarkOfEachCityWithItsOsmId) {
    target(W, H);
    for (City &city : cities()) {
        auto map = MapRenderer::create(city.pack);
        ASSERT_TRUE(map);
        const pack::Manifest &m = city.pack->manifest();
        const pack::Landmark *tallest = nullptr;
        for (const pack::Landmark &l : m.landmarks)
            if (!l.name.empty() && (!tallest || l.heightM > tallest->heightM)) tallest = &l;
        ASSERT_NE(tallest, nullptr) << city.name;
        const auto info = (*map)->featureInfo(tallest->featureId);
        ASSERT_TRUE(info);
        EXPECT_EQ(info->kind, "landmark");
        EXPECT_EQ(info->name, tallest->name);
        EXPECT_EQ(info->osmId, tallest->osmId);
        EXPECT_GE(info->landmarkLevel, 0);
        EXPECT_NEAR(info->heightM, tallest->heightM, 0.05);
        const pack::Feature *f = pack::findFeature(m, tallest->featureId);
        ASSERT_NE(f, nullptr);
        EXPECT_EQ(info->sourceId, (f->source == pack::kFeatureSourceOsmNode ? "osm:node/"
                                   : tallest->osmId > 0                     ? "osm:way/"
                                                                            : "osm:relation/") +
                                      std::to_string(std::llabs(tallest->osmId)));
        // The OSM element with that id carries that name in the source data.
        std::size_t named = 0;
        for (const prep::Building &b : city.data.buildings)
            named += b.osmId == tallest->osmId && b.name() == tallest->name;
        EXPECT_GE(named, 1u) << city.name << ": " << tallest->name;
        // Its centre, in degrees, lands back on its footprint.
        const glm::dvec3 back = geodeticToEnu(m.origin.latDeg, m.origin.lonDeg, m.origin.heightM,
                                              info->latDeg, info->lonDeg, m.origin.heightM);
        EXPECT_NEAR(back.x, 0.5 * (info->boundsM[0] + info->boundsM[2]), 0.01);
        EXPECT_NEAR(back.y, 0.5 * (info->boundsM[1] + info->boundsM[3]), 0.01);
        EXPECT_FALSE((*map)->featureInfo(0xFFFFFF));
    }
}

TEST_F(ContentGLTest, TheAttributionIsDrawnInTheCornerUnlessTurnedOff) {
    tools::Headless *h = target(W, H);
    const City &city = cities().front();
    std::vector<std::uint8_t> px[2];
    std::array<float, 4> box{};
    for (int on = 0; on < 2; ++on) {
        MapOptions o;
        o.labels.attribution = on == 1;
        auto map = MapRenderer::create(city.pack, o);
        ASSERT_TRUE(map);
        (*map)->setCamera(Camera::lookAt(glm::dvec3(0.0), 900.0, 50.0, 0.0));
        px[on] = test::renderRgba(*h, **map, W, H);
        const auto b = inspect(**map).attributionPx();
        if (on) {
            box = b;
            EXPECT_EQ((*map)->attribution().front().text,
                      "\u00A9 OpenStreetMap contributors (ODbL)");
        } else {
            EXPECT_EQ(b[2], 0.0f);
        }
    }
    // In the bottom-right corner, inside the frame.
    EXPECT_GT(box[0], W / 3.0f);
    EXPECT_GT(box[1], H - 30.0f);
    EXPECT_LE(box[2], float(W));
    EXPECT_LE(box[3], float(H));
    int differing = 0, inside = 0;
    for (int y = int(box[1]); y < int(box[3]); ++y)
        for (int x = int(box[0]); x < int(box[2]); ++x, ++inside) {
            const std::size_t k = (std::size_t(y) * W + x) * 4;
            differing += std::abs(px[0][k] - px[1][k]) > 40;
        }
    EXPECT_GT(differing, inside / 10);
}

TEST_F(ContentGLTest, QueryRectReturnsTheFeaturesOfTheIdPass) {
    target(W, H);
    auto map = MapRenderer::create(cities().front().pack);
    ASSERT_TRUE(map);
    (*map)->setCamera(Camera::lookAt(glm::dvec3(0.0), 700.0, 50.0, 10.0));
    const std::vector<std::uint8_t> ids = inspect(**map).renderIds(W, H);
    std::set<std::uint32_t> inRect;
    for (int y = 200; y < 300; ++y)
        for (int x = 300; x < 450; ++x)
            if (const std::uint32_t id = test::idAt(ids, W, x, y)) inRect.insert(id);
    const std::vector<std::uint32_t> got = (*map)->queryRect(300, 200, 450, 300, W, H);
    EXPECT_EQ(std::set<std::uint32_t>(got.begin(), got.end()), inRect);
    EXPECT_TRUE(std::is_sorted(got.begin(), got.end()));
    EXPECT_GE(got.size(), 5u);
    const std::uint32_t picked = (*map)->pick(375, 250, W, H);
    EXPECT_TRUE(inRect.count(picked));
    EXPECT_TRUE((*map)->queryRect(10, 10, 10, 50, W, H).empty());
}
