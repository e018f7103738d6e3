// SPDX-License-Identifier: MIT
// The pack renderer on the real sample pack (Monaco, © OpenStreetMap contributors) and on
// small synthetic packs with known answers.
#include "RenderHarness.h"
#include "TestPacks.h"
#include "pipeline/pipeline.h"

#include <loamap/MapRenderer.h>
#include <loamap/pack/PackWriter.h>
#include <loamap/testing/RendererInspector.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <thread>

using namespace loamap;
using loamap::testing::inspect;
using loamap::testing::RendererInspector;

class MapRenderGLTest : public test::GlTest {};
using test::idAt;
using test::kInf;
using test::monaco;
using test::monacoWith;
using test::packFrom;

namespace {

// One 40 x 40 m, 30 m building in the middle of a 200 m square without roads: LOA0 is the
// building, LOA1 (the whole area) a 200 m block of the same mean height.
std::shared_ptr<const pack::PackReader> squarePack() {
    prep::SourceData d;
    d.boundsM = {0, 0, 200, 200};
    d.buildings.push_back(test::rectBuilding(1, 80, 80, 120, 120, 30));
    prep::Settings s;
    s.builtUpThreshold = 0.0; // keep the whole-cell block
    s.openingRadiusM = 0.0;
    return packFrom(std::move(d), s);
}

const pack::Feature *feature(const pack::Manifest &m, std::uint32_t id) {
    return pack::findFeature(m, id);
}

// The fixed LOA table of earlier packs (LOA k from 600 m x 2.2^(k-1)), as range overrides: a
// test of the transition mechanics keeps the distances it was written for.
std::vector<std::array<float, 4>> fixedRanges(std::size_t count) {
    auto edge = [](std::size_t i) { return i == 0 ? 0.0f : 600.0f * std::pow(2.2f, float(i - 1)); };
    std::vector<std::array<float, 4>> out;
    for (std::size_t k = 0; k < count; ++k) {
        const float start = edge(k), end = k + 1 == count ? 1e7f : edge(k + 1);
        const float dStart = k == 0 ? 0.0f : start - 0.25f * (start - edge(k - 1));
        out.push_back({dStart, start, k + 1 == count ? end : end - 0.25f * (end - start), end});
    }
    return out;
}

} // namespace

TEST_F(MapRenderGLTest, ContributionMatchesTheRangeDefinition) {
    const std::array<float, 4> r{100, 200, 400, 600};
    EXPECT_EQ(RendererInspector::contribution(r, 50), 0.0f);
    EXPECT_FLOAT_EQ(RendererInspector::contribution(r, 150), 0.5f);
    EXPECT_EQ(RendererInspector::contribution(r, 300), 1.0f);
    EXPECT_FLOAT_EQ(RendererInspector::contribution(r, 550), 0.25f);
    EXPECT_EQ(RendererInspector::contribution(r, 700), 0.0f);
}

TEST_F(MapRenderGLTest, ExpectedLoaAtNearMidAndFarDistances) {
    constexpr int W = 160, H = 120;
    target(W, H);
    MapOptions o;
    o.landmarks.enabled = false; // blocks clipped around enhanced landmarks would skew the vote
    auto map = MapRenderer::create(monaco(), o);
    ASSERT_TRUE(map) << map.error().describe();
    const auto &m = (*map)->manifest();
    ASSERT_GE(m.loas.size(), 3u);
    for (std::uint32_t loa : {0u, 1u, 2u}) {
        const auto r = inspect(**map).loaRange(loa);
        // LOA0: the middle of its full range; coarser LOAs (whose ranges come from the data and
        // reach far): just past their full start, where the city still fills the centre (the
        // last LOA's range has no end).
        const bool last = loa + 1 == m.loas.size();
        const double d = loa == 0 ? 0.5 * (r[1] + r[2])
                         : last   ? 1.1 * r[1]
                                  : r[1] + 0.1 * (r[2] - r[1]);
        (*map)->setCamera(Camera::lookAt(glm::dvec3(0.0), d, 60.0, 0.0));
        const auto ids = inspect(**map).renderIds(W, H);
        // Buildings and blocks near the image centre (objects at about distance d).
        std::map<int, int> votes;
        for (int y = H * 2 / 5; y < H * 3 / 5; ++y)
            for (int x = W * 2 / 5; x < W * 3 / 5; ++x)
                if (const pack::Feature *f = feature(m, idAt(ids, W, x, y)))
                    if (f->kind == pack::FeatureKind::Building ||
                        f->kind == pack::FeatureKind::Block)
                        votes[f->loa]++;
        ASSERT_FALSE(votes.empty()) << "no buildings or blocks near the centre at LOA" << loa;
        auto best = std::max_element(votes.begin(), votes.end(),
                                     [](auto a, auto b) { return a.second < b.second; });
        EXPECT_EQ(best->first, int(loa)) << "distance " << d;
        for (const auto &[l, n] : votes)
            EXPECT_TRUE(l == int(loa) || l == int(loa) + 1 || l + 1 == int(loa)) << l;
    }
}

TEST_F(MapRenderGLTest, VerticalMovementPutsTheBlockTopAtThePredictedRow) {
    constexpr int W = 320, H = 240;
    target(W, H);
    auto pack = squarePack();
    ASSERT_EQ(pack->manifest().loas.size(), 2u);
    MapOptions o;
    o.loa.transition = TransitionMode::Vertical;
    const double D = 700.0; // camera to the block's centre, which is the look-at point
    for (float c : {0.25f, 0.5f, 0.8f}) {
        // LOA1 rises over [D - 200c, D + 200(1-c)]: contribution exactly c at D.
        o.loa.rangeOverrides = {{kInf, kInf, kInf, kInf},
                                {float(D - 200.0 * c), float(D + 200.0 * (1 - c)), kInf, kInf}};
        auto map = MapRenderer::create(pack, o);
        ASSERT_TRUE(map);
        const Camera cam = Camera::lookAt(glm::dvec3(100.0, 100.0, 0.0), D, 30.0, 0.0);
        (*map)->setCamera(cam);
        const auto ids = inspect(**map).renderIds(W, H);
        int top = -1;
        for (int y = 0; y < H && top < 0; ++y)
            if (idAt(ids, W, W / 2, y) != 0) top = y;
        ASSERT_GE(top, 0);
        const double height = 30.0 * c; // appearing items grow from the ground
        const glm::dvec3 edge = cam.projectToPixel(glm::dvec3(100.0, 200.0, height), W, H);
        EXPECT_NEAR(top, std::ceil(edge.y - 0.5), 1.0) << "c = " << c;
    }
}

TEST_F(MapRenderGLTest, AlphaBlendingMixesTwoLoasInTheOverlap) {
    constexpr int W = 160, H = 120;
    tools::Headless *h = target(W, H);
    auto pack = squarePack();
    const double D = 600.0;
    const Camera cam = Camera::lookAt(glm::dvec3(100.0, 100.0, 0.0), D, 60.0, 0.0);
    auto renderWith = [&](std::vector<std::array<float, 4>> ranges) {
        MapOptions o;
        o.loa.rangeOverrides = std::move(ranges);
        auto map = MapRenderer::create(pack, o);
        EXPECT_TRUE(map);
        (*map)->setCamera(cam);
        return test::renderRgba(*h, **map, W, H);
    };
    const auto onlyBlock = renderWith({{kInf, kInf, kInf, kInf}, {0, 0, kInf, kInf}});
    const auto nothing = renderWith({{kInf, kInf, kInf, kInf}, {kInf, kInf, kInf, kInf}});
    // LOA0 falls and LOA1 rises over [D-100, D+100]: both at 0.5 for objects at distance D.
    const auto mixed = renderWith(
        {{0, 0, float(D - 100), float(D + 100)}, {float(D - 100), float(D + 100), kInf, kInf}});
    // A pixel on the block's roof away from the LOA0 building: half block over background.
    const int x = W / 2 + 15, y = H / 2; // ~60 m east of the centre: roof, not the building
    const std::size_t i = (std::size_t(y) * W + x) * 4;
    ASSERT_NE(onlyBlock[i], nothing[i]) << "test pixel is not on the block";
    for (int ch = 0; ch < 3; ++ch)
        EXPECT_NEAR(mixed[i + ch], 0.5 * (onlyBlock[i + ch] + nothing[i + ch]), 3.0)
            << "channel " << ch;
}

TEST_F(MapRenderGLTest, MemoryBudgetIsNeverExceeded) {
    constexpr int W = 160, H = 120;
    tools::Headless *h = target(W, H);
    MapOptions o;
    o.streaming.gpuBudgetBytes = 1u << 20;
    o.streaming.cpuBudgetBytes = 1u << 20;
    // Small tiles (<= 4000 triangles, ~240 kB each): many tiles, a budget that holds a few.
    auto small = monacoWith(4000);
    ASSERT_GT(small->manifest().tiles.size(), 30u);
    auto map = MapRenderer::create(small, o);
    ASSERT_TRUE(map);
    std::size_t maxGpu = 0, maxCpu = 0;
    std::uint32_t drawn = 0;
    for (int step = 0; step < 24; ++step) {
        // Fly over the city, in and out, so tiles come and go.
        const double d = 200.0 + 300.0 * (step % 6);
        (*map)->setCamera(Camera::lookAt(
            glm::dvec3(-800.0 + 70.0 * step, -600.0 + 50.0 * step, 0.0), d, 50.0, 15.0 * step));
        for (int f = 0; f < 5; ++f) {
            h->context.bindTarget();
            FrameStats st = (*map)->render(W, H);
            maxGpu = std::max(maxGpu, st.gpuBytes);
            maxCpu = std::max(maxCpu, st.cpuBytes);
            drawn += st.tilesResident;
            std::this_thread::sleep_for(std::chrono::milliseconds(4)); // frame time: workers decode
        }
    }
    EXPECT_LE(maxGpu, o.streaming.gpuBudgetBytes);
    EXPECT_LE(maxCpu, o.streaming.cpuBudgetBytes);
    EXPECT_GT(maxGpu, 0u);
    EXPECT_GT(drawn, 0u);
}

TEST_F(MapRenderGLTest, BadTileIsReportedAndSkippedWhileTheRestRenders) {
    constexpr int W = 160, H = 120;
    target(W, H);
    // Rebuild the square pack with a damaged LOA1 tile blob.
    auto good = squarePack();
    pack::Manifest m = good->manifest();
    std::vector<std::vector<std::uint8_t>> blobs;
    for (std::size_t t = 0; t < m.tiles.size(); ++t) {
        auto b = good->tileBlob(t);
        blobs.emplace_back(b->begin(), b->end());
    }
    auto bytes = *pack::serializePack(m, blobs);
    const auto &last = m.tiles.size() - 1; // the LOA1 tile
    std::uint64_t blobsOffset = 0;
    std::memcpy(&blobsOffset, bytes.data() + 48, 8);
    std::uint64_t offset = 0;
    for (std::size_t t = 0; t < last; ++t)
        offset += blobs[t].size();
    bytes[blobsOffset + offset + 40] ^= 0xFF;
    auto reader = std::make_shared<const pack::PackReader>(
        *pack::PackReader::fromBytes(bytes, "damaged.loapack"));
    MapOptions o;
    o.loa.rangeOverrides = {{0, 0, kInf, kInf}, {0, 0, kInf, kInf}}; // both LOAs everywhere
    auto map = MapRenderer::create(reader, o);
    ASSERT_TRUE(map);
    std::vector<std::string> errors;
    (*map)->setTileErrorCallback(
        [&](std::uint32_t, const Error &e) { errors.push_back(e.describe()); });
    (*map)->setCamera(Camera::lookAt(glm::dvec3(100.0, 100.0, 0.0), 300.0, 60.0, 0.0));
    const auto ids = inspect(**map).renderIds(W, H);
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_NE(errors[0].find("checksum"), std::string::npos) << errors[0];
    EXPECT_NE(idAt(ids, W, W / 2, H / 2), 0u) << "the good LOA0 tile must still render";
}

TEST_F(MapRenderGLTest, PickReturnsTheLandmarkUnderTheCursor) {
    constexpr int W = 200, H = 150;
    target(W, H);
    auto map = MapRenderer::create(monaco());
    ASSERT_TRUE(map);
    const auto &m = (*map)->manifest();
    const pack::Landmark *tallest = &m.landmarks.front();
    for (const auto &l : m.landmarks)
        if (l.heightM > tallest->heightM) tallest = &l;
    (*map)->setCamera(Camera::lookAt(
        glm::dvec3(tallest->centroidM[0], tallest->centroidM[1], tallest->heightM * 0.5), 150.0,
        20.0, 0.0));
    const std::uint32_t id = (*map)->pick(W / 2, H / 2, W, H);
    EXPECT_EQ(id, tallest->featureId) << tallest->name;
    EXPECT_EQ((*map)->pick(W / 2, 0, W, H), 0u); // sky
    EXPECT_EQ((*map)->pick(-1, 5, W, H), 0u);    // outside the viewport
}

TEST_F(MapRenderGLTest, SamplePackMidViewMatchesGolden) {
    constexpr int W = 320, H = 240;
    tools::Headless *h = target(W, H);
    MapOptions o;
    o.labels.enabled = false; // the city itself (LabelGLTest covers the names)
    auto map = MapRenderer::create(monaco(), o);
    ASSERT_TRUE(map);
    (*map)->setCamera(Camera::lookAt(glm::dvec3(0.0), 700.0, 45.0, 20.0));
    h->context.bindTarget();
    const FrameStats st = inspect(**map).renderComplete(W, H);
    EXPECT_TRUE(st.complete);
    EXPECT_GT(st.drawCalls, 0u);
    tools::Image img{W, H, h->context.readRgba()};
    // Thin road ribbons and blended edges flip a few hundred pixels between CPU SIMD paths of
    // llvmpipe; the analytic LOA/row/blend tests above carry the precise checks.
    EXPECT_TRUE(
        test::matchesGolden("monaco_mid", img, {.perChannel = 8, .maxDifferingPixels = 400}));
}

TEST_F(MapRenderGLTest, ColourByHeightTintsBlocks) {
    constexpr int W = 160, H = 120;
    tools::Headless *h = target(W, H);
    auto pack = squarePack();
    auto roofPixel = [&](bool byHeight) {
        MapOptions o;
        o.style.colourByHeight = byHeight;
        o.loa.rangeOverrides = {{kInf, kInf, kInf, kInf}, {0, 0, kInf, kInf}};
        auto map = MapRenderer::create(pack, o);
        EXPECT_TRUE(map);
        (*map)->setCamera(Camera::lookAt(glm::dvec3(100.0, 100.0, 0.0), 500.0, 90.0, 0.0));
        const auto px = test::renderRgba(*h, **map, W, H);
        const std::size_t i = (std::size_t(H / 2) * W + W / 2) * 4;
        return glm::ivec3(px[i], px[i + 1], px[i + 2]);
    };
    const glm::ivec3 flat = roofPixel(false), tinted = roofPixel(true);
    // Straight down on the 30 m roof: lit by the same light, the tint (3/8 of the way to the
    // dark end) changes the albedo, so the pixel differs clearly.
    EXPECT_GT(std::abs(flat.r - tinted.r) + std::abs(flat.g - tinted.g) +
                  std::abs(flat.b - tinted.b),
              30);
}

// Changing the decode thread count restarts the workers (it used to be accepted and ignored):
// the picture with 3 workers, then 1, then 2 is the same, and the renderer keeps streaming.
TEST_F(MapRenderGLTest, DecodeThreadsChangeRestartsTheDecoders) {
    constexpr int W = 160, H = 120;
    tools::Headless *h = target(W, H);
    MapOptions o;
    o.streaming.decodeThreads = 3;
    // Landmark displacement moves a little every frame, and how many frames renderComplete
    // needs depends on decode timing: without landmarks the picture depends on the tiles only.
    o.landmarks.enabled = false;
    auto map = MapRenderer::create(test::monaco(), o);
    ASSERT_TRUE(map);
    (*map)->setCamera(Camera::lookAt(glm::dvec3(0.0), 900.0, 50.0, 20.0));
    std::vector<std::vector<std::uint8_t>> images;
    for (int threads : {3, 1, 2}) {
        o.streaming.decodeThreads = threads;
        ASSERT_TRUE((*map)->setOptions(o));
        EXPECT_EQ((*map)->options().streaming.decodeThreads, threads);
        h->context.bindTarget();
        const FrameStats st = inspect(**map).renderComplete(W, H);
        EXPECT_TRUE(st.complete);
        EXPECT_GT(st.triangles, 1000u);
        images.push_back(h->context.readRgba());
    }
    EXPECT_EQ(images[0], images[1]);
    EXPECT_EQ(images[0], images[2]);
    o.streaming.decodeThreads = 0;
    EXPECT_FALSE((*map)->setOptions(o)) << "0 decode threads is refused";
}

TEST_F(MapRenderGLTest, VerticalTransitionFadesSharedFeaturesInsteadOfPopping) {
    // The longest real road of the sample whose last version ends with the first such LOA (it
    // is not drawn coarser), seen from straight above while the camera flies out through that LOA's
    // falling zone in 1 % steps, vertical transition, everything but roads invisible. Its mean
    // ink (difference from the clear colour over its own pixels) must never drop by more than
    // a fifth of its largest value in one step: before, it vanished in one frame.
    const auto &pack = monaco();
    const pack::Manifest &m = pack->manifest();
    const pack::Feature *road = nullptr;
    auto size = [](const pack::Feature &f) {
        return std::hypot(f.boundsM[2] - f.boundsM[0], f.boundsM[3] - f.boundsM[1]);
    };
    for (const pack::Feature &f : m.features)
        if (f.kind == pack::FeatureKind::Road && !(f.flags & pack::kFeatureFlagCoarserVersion) &&
            f.lastLoa >= 1 && f.lastLoa + 1u < m.loas.size() &&
            (!road || f.lastLoa < road->lastLoa ||
             (f.lastLoa == road->lastLoa && size(f) > size(*road))))
            road = &f;
    ASSERT_NE(road, nullptr);
    const glm::dvec3 c(0.5 * (road->boundsM[0] + road->boundsM[2]),
                       0.5 * (road->boundsM[1] + road->boundsM[3]), 0.0);
    const auto ranges = fixedRanges(m.loas.size()); // where the road is many pixels wide
    const auto zone = ranges[road->lastLoa];        // falls over [zone[2], zone[3]]
    constexpr int W = 400, H = 400;
    tools::Headless *h = target(W, H);
    MapOptions o;
    o.labels.enabled = false; // the ink measured is the city's
    o.loa.transition = TransitionMode::Vertical;
    o.landmarks.enabled = false;
    o.style.ground = false; // ink is measured against the clear colour
    o.loa.rangeOverrides = ranges;
    for (std::size_t k = 0; k < o.style.kindColours.size(); ++k)
        if (k != std::size_t(pack::FeatureKind::Road)) o.style.kindColours[k].a = 0.0f;
    MapOptions shown = o; // the road's last LOA held to infinity: its pixels in the id pass
    shown.loa.rangeOverrides[road->lastLoa][2] = shown.loa.rangeOverrides[road->lastLoa][3] = 1e7f;
    auto map = MapRenderer::create(pack, o);
    ASSERT_TRUE(map);
    const glm::vec4 bg = o.style.clearColor * 255.0f;
    std::vector<double> ink;
    for (double d = 0.97 * zone[2]; d < 1.03 * zone[3]; d *= 1.01) {
        (*map)->setCamera(Camera::lookAt(c, d, 90.0, 0.0));
        ASSERT_TRUE((*map)->setOptions(shown));
        const auto ids = inspect(**map).renderIds(W, H);
        ASSERT_TRUE((*map)->setOptions(o));
        const auto px = test::renderRgba(*h, **map, W, H);
        double sum = 0.0;
        int n = 0;
        for (int y = 0; y < H; ++y)
            for (int x = 0; x < W; ++x) {
                if (idAt(ids, W, x, y) != road->id) continue;
                const std::size_t i = (std::size_t(y) * W + x) * 4;
                sum += std::abs(px[i] - bg.r) + std::abs(px[i + 1] - bg.g) +
                       std::abs(px[i + 2] - bg.b);
                ++n;
            }
        ASSERT_GT(n, 20) << "the road is not in view at " << d << " m";
        ink.push_back(sum / n);
    }
    // The ink first rises (the darker casing shows through the fading fill), then falls.
    const double most = *std::max_element(ink.begin(), ink.end());
    ASSERT_GT(ink.front(), 10.0);
    EXPECT_LT(ink.back(), 0.1 * most) << "the road never faded out";
    for (std::size_t i = 1; i < ink.size(); ++i)
        EXPECT_LT(ink[i - 1] - ink[i], 0.2 * most) << "step " << i << " of " << ink.size();
}
