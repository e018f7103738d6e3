// SPDX-License-Identifier: MIT
// loamap-view's scripted sessions, headless on the real cities: a drag keeps the
// feature under the finger, a wheel zoom the one under the cursor; keys switch views; an idle
// kiosk tours and a touch stops it; a fling decays; an idle minute draws no frame.
#include "Script.h"
#include "ScriptRunner.h"
#include "Trace.h"
#include "Viewer.h"
#include "io/OsmReader.h"
#include "pipeline/pipeline.h"
#include "render/RenderHarness.h"
#include "render/TestPacks.h"

#include <loamap/Geodesy.h>
#include <loamap/MapRenderer.h>
#include <loamap/Names.h>
#include <loamap/Route.h>
#include <loamap/testing/RendererInspector.h>

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

using loamap::testing::inspect;

namespace loamap {
namespace {

constexpr int W = 480, H = 360;

// a == b, or one is an ancestor of the other along generalizes-to.
bool related(const pack::Manifest &m, std::uint32_t a, std::uint32_t b) {
    auto up = [&](std::uint32_t from, std::uint32_t to) {
        for (int i = 0; i < 32 && from != 0; ++i) {
            if (from == to) return true;
            const pack::Feature *it = pack::findFeature(m, from);
            if (!it) return false;
            from = it->generalizesTo;
        }
        return false;
    };
    return a != 0 && (up(a, b) || up(b, a));
}

class ViewerGLTest : public test::GlTest {
  protected:
    std::unique_ptr<view::Viewer> viewer(std::shared_ptr<const pack::PackReader> pack,
                                         const OrbitView &home, MapOptions o = {},
                                         view::ViewerOptions vo = {}) {
        auto map = MapRenderer::create(std::move(pack), o);
        EXPECT_TRUE(map) << map.error().describe();
        if (!map) return nullptr;
        auto v = std::make_unique<view::Viewer>(std::move(*map), home, vo);
        v->resize(W, H, 1.0);
        return v;
    }

    // The bundled sample seen from 900 m at pitch 50, without labels (the gestures are checked
    // on the feature ids under them).
    std::unique_ptr<view::Viewer> unlabelledMonaco() {
        MapOptions o;
        o.labels.enabled = false;
        return viewer(test::monaco(), {{0.0, 0.0, 0.0}, 900.0, 50.0, 0.0}, o);
    }

    // Runs script text on `v` (asserting it parses and runs).
    void run(view::Viewer &v, const std::string &text, const std::string &dump = "") {
        auto script = view::parseScript(text, "test.script");
        ASSERT_TRUE(script) << script.error().describe();
        auto ok = view::runScript(v, target(W, H)->context, *script, "test.script", dump);
        ASSERT_TRUE(ok) << ok.error().describe();
    }

    // Presses at `a` and moves to `b` in `steps` frames, leaving the finger down.
    void drag(view::Viewer &v, glm::dvec2 a, glm::dvec2 b, int steps) {
        platform::EglContext &ctx = target(W, H)->context;
        v.pointerDown(a);
        view::scriptFrame(v, ctx);
        for (int i = 1; i <= steps; ++i) {
            v.pointerMove(glm::mix(a, b, double(i) / steps));
            view::scriptFrame(v, ctx);
        }
    }

    std::vector<std::uint8_t> ids(view::Viewer &v) {
        target(W, H)->context.bindTarget();
        return inspect(v.map()).renderIds(W, H);
    }

    // A pixel near `want` in the middle of a feature: its 9 x 9 neighbourhood has one id.
    std::optional<glm::ivec2> solidPixel(const std::vector<std::uint8_t> &buf, glm::ivec2 want) {
        std::optional<glm::ivec2> best;
        for (int y = 8; y < H - 8; y += 2)
            for (int x = 8; x < W - 8; x += 2) {
                const std::uint32_t id = test::idAt(buf, W, x, y);
                if (id == 0) continue;
                bool solid = true;
                for (int dy = -4; dy <= 4 && solid; ++dy)
                    for (int dx = -4; dx <= 4 && solid; ++dx)
                        solid = test::idAt(buf, W, x + dx, y + dy) == id;
                if (solid && (!best || glm::distance(glm::vec2(x, y), glm::vec2(want)) <
                                           glm::distance(glm::vec2(*best), glm::vec2(want))))
                    best = glm::ivec2(x, y);
            }
        return best;
    }

    // Drags from a solid feature near `from` by `by` and checks the same feature is under the
    // finger at the end.
    void checkDragHolds(view::Viewer &v, glm::ivec2 from, glm::ivec2 by, const char *what) {
        run(v, "wait 400");
        const auto before = ids(v);
        const auto a = solidPixel(before, from);
        ASSERT_TRUE(a) << what;
        const std::uint32_t id = test::idAt(before, W, a->x, a->y);
        const glm::ivec2 b = *a + by;
        ASSERT_TRUE(b.x >= 0 && b.y >= 0 && b.x < W && b.y < H) << what;
        const OrbitView was = v.controller().view();
        drag(v, glm::dvec2(*a), glm::dvec2(b), 12); // the finger still down: no fling yet
        v.map().setCamera(v.controller().camera());
        const auto after = ids(v);
        EXPECT_EQ(test::idAt(after, W, b.x, b.y), id)
            << what << ": the feature under the finger from " << a->x << "," << a->y;
        v.pointerUp(glm::dvec2(b));
        EXPECT_GT(glm::distance(was.lookAtM, v.controller().view().lookAtM), 1.0) << what;
    }
};

TEST_F(ViewerGLTest, ADragKeepsTheFeatureUnderTheFingerInEveryViewAndCity) {
    const OrbitView monaco{{0.0, 0.0, 0.0}, 700.0, 45.0, 20.0};
    for (ViewMode mode : {ViewMode::Perspective, ViewMode::BirdsEye, ViewMode::Pedestrian}) {
        MapOptions o;
        o.view.mode = mode;
        o.labels.enabled = false;
        auto v = viewer(test::monaco(), monaco, o);
        ASSERT_TRUE(v);
        checkDragHolds(*v, {W / 2 - 40, H / 2 + 30}, {110, -50}, nameOf(mode).data());
    }
    auto data = prep::readOsm(std::string(LOAMAP_TEST_DATA_DIR) + "/osm/Helsinki.osm.pbf", {});
    ASSERT_TRUE(data);
    const auto &b = data->boundsM;
    const OrbitView helsinki{{0.5 * (b[0] + b[2]), 0.5 * (b[1] + b[3]), 0.0}, 600.0, 50.0, 0.0};
    auto v = viewer(test::packFrom(std::move(*data)), helsinki);
    ASSERT_TRUE(v);
    checkDragHolds(*v, {W / 2, H / 2}, {-120, 60}, "helsinki");
}

TEST_F(ViewerGLTest, OnTerrainTheGroundPointUnderTheFingerStaysUnderIt) {
    // Monaco with its DEM: the drag starts on a hillside, hundreds of metres above the sea.
    auto pack = test::monacoWithTerrain();
    ASSERT_TRUE(pack);
    const OrbitView hill{{0.0, 600.0, 100.0}, 1500.0, 35.0, 0.0};
    MapOptions o;
    o.labels.enabled = false;
    auto v = viewer(pack, hill, o);
    ASSERT_TRUE(v);
    run(*v, "wait 400");
    const glm::dvec2 a(W * 0.45, H * 0.6), b = a + glm::dvec2(90, -70);
    ViewProbe &probe = v->map().viewProbe();
    const auto ground = probe.surfaceAt(v->controller().camera(), a, {W, H});
    ASSERT_TRUE(ground);
    EXPECT_GT(ground->z, 20.0); // on the slope (or a roof on it), not on a flat z = 0 plane
    EXPECT_GE(ground->z, v->map().groundHeight(glm::dvec2(*ground)) - 3.0);
    drag(*v, a, b, 12);
    const glm::dvec3 at = probe.toScreen(v->controller().camera(), *ground, {W, H});
    EXPECT_LT(glm::distance(glm::dvec2(at), b), 1.0);
    v->pointerUp(b);
}

TEST_F(ViewerGLTest, AWheelZoomKeepsTheFeatureUnderTheCursor) {
    auto v = unlabelledMonaco();
    ASSERT_TRUE(v);
    run(*v, "wait 400");
    const auto before = ids(*v);
    const auto c = solidPixel(before, {W / 3, H / 3});
    ASSERT_TRUE(c);
    const double d0 = v->controller().view().distanceM;
    std::ostringstream s;
    s << "wheel " << c->x << " " << c->y << " 3\nwait 200\n";
    run(*v, s.str());
    EXPECT_LT(v->controller().view().distanceM, d0 / 1.5);
    v->map().setCamera(v->controller().camera());
    // The same feature, or (the zoom changed the LOA) one it generalizes to or from.
    const std::uint32_t was = test::idAt(before, W, c->x, c->y),
                        now = test::idAt(ids(*v), W, c->x, c->y);
    EXPECT_TRUE(related(v->map().manifest(), was, now)) << was << " -> " << now;
    // Zooming out through a pinch comes back to the first distance.
    s.str("");
    s << "pinch " << c->x << " " << c->y << " " << 1.0 / std::pow(1.2, 3) << "\n";
    run(*v, s.str());
    EXPECT_NEAR(v->controller().view().distanceM, d0, 1e-6 * d0);
}

TEST_F(ViewerGLTest, KeysSwitchViewsAndOptionsAndShotsRecordThem) {
    auto v = viewer(test::monaco(), {{0.0, 0.0, 0.0}, 800.0, 45.0, 0.0});
    ASSERT_TRUE(v);
    const std::string dump = std::string(LOAMAP_TEST_OUTPUT_DIR) + "/viewer-keys";
    run(*v,
        "shot a\nkey 2\nwait 1200\nshot b\nkey 3\nkey L\nkey T\nkey +\nkey V\nwait 1200\n"
        "shot c\nclick 240 200\nkey 1\nshot d\n",
        dump);
    auto json = [&](const char *name) {
        std::ifstream in(dump + "/" + name + ".json");
        EXPECT_TRUE(in) << name;
        return nlohmann::json::parse(in, nullptr, false);
    };
    const auto a = json("a"), b = json("b"), c = json("c"), d = json("d");
    EXPECT_EQ(a["view"], "perspective");
    EXPECT_EQ(b["view"], "birdseye");
    EXPECT_EQ(c["view"], "pedestrian");
    EXPECT_EQ(d["view"], "perspective");
    EXPECT_EQ(a["landmarks_enabled"], true);
    EXPECT_EQ(c["landmarks_enabled"], false);
    EXPECT_EQ(a["terrain"], "smooth");
    EXPECT_EQ(c["terrain"], "stepped");
    EXPECT_GT(c["levels"].get<int>(), a["levels"].get<int>());
    EXPECT_EQ(c["transition"], "vertical");
    EXPECT_TRUE(a["pick"].is_null());
    ASSERT_TRUE(d["pick"].is_object());
    EXPECT_GT(d["pick"]["id"].get<std::uint32_t>(), 0u);
    EXPECT_FALSE(d["pick"]["kind"].get<std::string>().empty());
    EXPECT_NEAR(a["distance_m"].get<double>(), 800.0, 1e-6);
    for (const char *f : {"/a.png", "/a-ids.png", "/d.png"})
        EXPECT_TRUE(std::ifstream(dump + f).good()) << f;
    EXPECT_FALSE(v->key("F13")); // an unknown key is refused (the script names its line)
}

TEST_F(ViewerGLTest, AnIdleKioskToursItsLandmarksAndATouchStopsIt) {
    view::ViewerOptions vo;
    vo.idleTourS = 2.0;
    vo.tour = {1.0, 1.0, 10.0};
    auto v = viewer(test::monaco(), {{0.0, 0.0, 0.0}, 1500.0, 45.0, 0.0}, {}, vo);
    ASSERT_TRUE(v);
    run(*v, "wait 1500");
    EXPECT_FALSE(v->controller().touring());
    run(*v, "wait 1000");
    ASSERT_TRUE(v->controller().touring());
    const glm::dvec3 a = v->controller().view().lookAtM;
    run(*v, "wait 1500");
    EXPECT_GT(glm::distance(a, v->controller().view().lookAtM), 10.0); // it flies
    run(*v, "click 100 100");
    EXPECT_FALSE(v->controller().touring());
    run(*v, "wait 1500"); // the idle clock restarted at the touch
    EXPECT_FALSE(v->controller().touring());
    run(*v, "wait 1000");
    EXPECT_TRUE(v->controller().touring());
}

TEST_F(ViewerGLTest, AfterHomeAfterSecondsIdleTheKioskFliesHome) {
    view::ViewerOptions vo;
    vo.homeAfterS = 2.0;
    const OrbitView home{{0.0, 0.0, 0.0}, 1200.0, 45.0, 0.0};
    auto v = viewer(test::monaco(), home, {}, vo);
    ASSERT_TRUE(v);
    run(*v, "wait 300\ndrag 240 180 140 200 10\nwheel 240 180 2\nrotate 240 180 40\nwait 1500");
    EXPECT_GT(glm::distance(v->controller().view().lookAtM, home.lookAtM), 20.0);
    run(*v, "wait 3000"); // idle for 2 s, then a 1.5 s flight
    EXPECT_LT(glm::distance(v->controller().view().lookAtM, home.lookAtM), 1e-6);
    EXPECT_NEAR(v->controller().view().distanceM, home.distanceM, 1e-6);
    EXPECT_NEAR(v->controller().view().headingDeg, 0.0, 1e-6);
    EXPECT_FALSE(v->controller().moving());
}

TEST_F(ViewerGLTest, AFlingDecaysAndAnIdleMinuteDrawsNoFrame) {
    auto v = unlabelledMonaco();
    ASSERT_TRUE(v);
    run(*v, "wait 500\ndrag 300 200 150 200 4");
    ASSERT_TRUE(v->controller().flinging());
    const glm::dvec3 released = v->controller().view().lookAtM;
    run(*v, "wait 250");
    const double early = glm::distance(released, v->controller().view().lookAtM);
    EXPECT_GT(early, 5.0); // it glides on
    run(*v, "wait 4000");
    EXPECT_FALSE(v->controller().flinging());
    const double total = glm::distance(released, v->controller().view().lookAtM);
    EXPECT_LT(total, 4.0 * early); // and slows down: most of the glide is early

    run(*v, "wait 3000"); // settle: tiles, snap at rest, fades
    const auto settled = v->framesRendered();
    run(*v, "wait 60000");
    EXPECT_EQ(v->framesRendered(), settled) << "an idle minute drew frames";
    EXPECT_FALSE(v->map().needsFrame());
    run(*v, "rotate 240 180 15");
    EXPECT_GT(v->framesRendered(), settled); // input draws again
}

TEST(ViewerScriptTest, BadLinesNameTheFileAndLine) {
    const auto ok = view::parseScript("# comment\n\nsize 640 480\ndrag 1 2 3 4\ndrag 1 2 3 4 "
                                      "8\nwheel 1 2 -1\nkey H\nwait 10\nshot x\n",
                                      "s.txt");
    ASSERT_TRUE(ok) << ok.error().describe();
    EXPECT_EQ(ok->size(), 7u);
    EXPECT_EQ((*ok)[1].line, 4);
    for (const auto &[text, where] :
         std::vector<std::pair<std::string, std::string>>{{"wait 1\njump 3\n", "s.txt:2"},
                                                          {"size 10\n", "s.txt:1"},
                                                          {"\n\nwheel 1 2 x\n", "s.txt:3"},
                                                          {"shot ../x\n", "s.txt:1"},
                                                          {"pinch 1 1 0\n", "s.txt:1"},
                                                          {"wait -5\n", "s.txt:1"},
                                                          {"key\n", "s.txt:1"}}) {
        const auto r = view::parseScript(text, "s.txt");
        ASSERT_FALSE(r) << text;
        EXPECT_NE(r.error().describe().find(where), std::string::npos)
            << text << " -> " << r.error().describe();
    }
}

TEST_F(ViewerGLTest, AGpxDriveReplayedCourseUpKeepsThePuckAtItsPointInTheShots) {
    // A GPX written from a car route across the sample: a point a second at 10 m/s, +-5 m.
    auto v = unlabelledMonaco();
    ASSERT_TRUE(v);
    MapRenderer &map = v->map();
    const pack::Origin &o = map.manifest().origin;
    auto route = shortestRoute(
        map.manifest().roads,
        glm::dvec2(geodeticToEnu(o.latDeg, o.lonDeg, o.heightM, 43.7330, 7.4190, o.heightM)),
        glm::dvec2(geodeticToEnu(o.latDeg, o.lonDeg, o.heightM, 43.7440, 7.4290, o.heightM)));
    ASSERT_TRUE(route) << route.error().message;
    MapOptions noCorridor = map.options(); // the detail about the user is the follow lens'
    noCorridor.route.corridor = false;
    ASSERT_TRUE(map.setOptions(noCorridor));
    ASSERT_TRUE(map.setRoute(route->pointsM));
    std::ostringstream gpx;
    gpx << "<?xml version=\"1.0\"?>\n<gpx version=\"1.1\" creator=\"test\"><trk><trkseg>\n";
    std::uint64_t seed = 5;
    auto noise = [&] {
        seed = seed * 6364136223846793005ull + 1442695040888963407ull;
        return (double((seed >> 11) % 10001) / 10000.0 * 2.0 - 1.0) * 5.0;
    };
    const auto &pts = route->pointsM;
    auto pointAt = [&](double d) { // on the route, d metres from its start
        for (std::size_t k = 0; k + 1 < pts.size(); ++k) {
            const double len = glm::distance(pts[k], pts[k + 1]);
            if (d <= len) return len > 0 ? pts[k] + (pts[k + 1] - pts[k]) * (d / len) : pts[k];
            d -= len;
        }
        return pts.back();
    };
    for (int t = 0; t < 40; ++t) { // 40 s of the drive
        const glm::dvec2 p = pointAt(10.0 * t) + glm::dvec2(noise(), noise());
        const glm::dvec2 ll = test::latLonOf(o, p);
        char line[200];
        std::snprintf(
            line, sizeof line,
            "<trkpt lat=\"%.7f\" lon=\"%.7f\"><time>2026-12-24T10:00:%02dZ</time></trkpt>\n", ll.x,
            ll.y, t);
        gpx << line;
    }
    gpx << "</trkseg></trk></gpx>\n";
    auto fixes = view::parseGpx(gpx.str(), "drive.gpx");
    ASSERT_TRUE(fixes) << fixes.error().describe();
    ASSERT_EQ(fixes->size(), 40u);
    EXPECT_NEAR((*fixes)[5].speedMps, 10.0, 3.0);
    v->setTrace(std::move(*fixes), 1.0);
    v->pinch({0.5 * W, 0.5 * H}, 0.4);  // out to 2.25 km: blocks about the user
    v->setFollow(FollowMode::CourseUp); // from there: 3.75 km at 10 m/s
    double worst = 0.0;
    int shots = 0;
    for (int frame = 0; frame < 30 * 30; ++frame) { // 30 s at 30 frames a second
        v->advance(1.0 / 30.0);
        if (frame < 45 || frame % 30 != 0) continue; // after the first 1.5 s, a shot a second
        const nlohmann::json j = nlohmann::json::parse(v->stateJson());
        ASSERT_FALSE(j["puck_px"].is_null()) << "frame " << frame;
        worst = std::max(worst, std::hypot(j["puck_px"][0].get<double>() - 0.5 * W,
                                           j["puck_px"][1].get<double>() - 0.7 * H));
        EXPECT_EQ(j["follow"], "course-up");
        ASSERT_FALSE(j["route_progress"].is_null());
        ++shots;
    }
    EXPECT_GT(shots, 20);
    EXPECT_LE(worst, 12.0) << "the puck stays at its screen point";
    const nlohmann::json end = nlohmann::json::parse(v->stateJson());
    EXPECT_NEAR(end["route_progress"]["travelled_m"].get<double>(), 290.0, 40.0);
    // Seen from 3.75 km, the lens at the user keeps LOA0's buildings about the position while
    // blocks remain beyond it.
    std::map<std::uint32_t, const pack::Feature *> features;
    for (const pack::Feature &f : map.manifest().features)
        features[f.id] = &f;
    const glm::dvec2 user = map.location().positionM;
    const auto buf = ids(*v);
    std::set<std::uint32_t> near, blocksBeyond;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            const auto it = features.find(test::idAt(buf, W, x, y));
            if (it == features.end()) continue;
            const auto &b = it->second->boundsM;
            const double d =
                glm::distance(glm::dvec2(0.5 * (b[0] + b[2]), 0.5 * (b[1] + b[3])), user);
            if (it->second->kind == pack::FeatureKind::Building && d < 100.0)
                near.insert(it->first);
            if (it->second->kind == pack::FeatureKind::Block && d > 400.0)
                blocksBeyond.insert(it->first);
        }
    EXPECT_GE(near.size(), 5u) << "LOA0 buildings within 100 m of the puck";
    EXPECT_GE(blocksBeyond.size(), 3u) << "blocks beyond the lens";
}

TEST_F(ViewerGLTest, BadGpxTracesAreClearErrors) {
    EXPECT_FALSE(view::parseGpx("<kml/>", "x.gpx"));
    const auto none = view::parseGpx("<gpx></gpx>", "x.gpx");
    ASSERT_FALSE(none);
    EXPECT_NE(none.error().message.find("no track points"), std::string::npos);
    const auto notime =
        view::parseGpx("<gpx><trkpt lat=\"43.7\" lon=\"7.4\"></trkpt></gpx>", "x.gpx");
    ASSERT_FALSE(notime);
    EXPECT_NE(notime.error().message.find("time"), std::string::npos);
    const auto far = view::parseGpx(
        "<gpx><trkpt lat=\"93\" lon=\"7.4\"><time>2026-12-24T10:00:00Z</time></trkpt></gpx>",
        "x.gpx");
    ASSERT_FALSE(far);
    EXPECT_EQ(far.error().path, "x.gpx");
    const auto back = view::parseGpx(
        "<gpx><trkpt lat=\"43.7\" lon=\"7.4\"><time>2026-12-24T10:00:05Z</time></trkpt>"
        "<trkpt lat=\"43.7\" lon=\"7.4\"><time>2026-12-24T10:00:01Z</time></trkpt></gpx>",
        "x.gpx");
    ASSERT_FALSE(back);
}

} // namespace
} // namespace loamap
