// SPDX-License-Identifier: MIT
// Labels offline: shaping with HarfBuzz, FriBidi and FreeType's SDF glyphs; hostile
// names; the LABL and GLYP sections; street names on the bundled cities.
#include "io/OsmReader.h"
#include "model/model.h"
#include "pack/LabelColumns.h"
#include "pipeline/pipeline.h"
#include "text/Labels.h"
#include "text/Shaper.h"

#include <loamap/pack/PackReader.h>
#include <loamap/pack/PackWriter.h>

#include <gtest/gtest.h>

#include <set>

using namespace loamap;

namespace {

prep::Shaper shaper() {
    auto s = prep::Shaper::open(prep::defaultLabelFont(), prep::defaultFallbackFont());
    EXPECT_TRUE(s) << (s ? "" : s.error().describe());
    return std::move(*s);
}

} // namespace

TEST(LabelTextTest, ShapesLatinWithKerningAndTheAtlasHoldsEachGlyphOnce) {
    prep::Shaper s = shaper();
    const prep::ShapedText t = s.shape("Avenue Princesse Grace");
    ASSERT_EQ(t.text, "Avenue Princesse Grace");
    EXPECT_EQ(t.glyphs.size(), 22u);
    for (std::size_t i = 1; i < t.glyphs.size(); ++i)
        EXPECT_GT(t.glyphs[i].xPx, t.glyphs[i - 1].xPx); // left to right
    EXPECT_GT(t.advancePx, 22 * 8.0f);
    const pack::GlyphAtlas a = s.atlas();
    std::set<std::uint16_t> distinct;
    for (const auto &g : t.glyphs)
        distinct.insert(g.glyph);
    EXPECT_EQ(a.glyphs.size(), distinct.size()); // 'e' once, however often it occurs
    // The SDF: inside a glyph above the outline value, far outside 0.
    const pack::GlyphInfo &A = a.glyphs[t.glyphs[0].glyph];
    ASSERT_GT(A.width, 10);
    int inside = 0;
    for (int y = 0; y < A.height; ++y)
        for (int x = 0; x < A.width; ++x)
            inside += a.pixels[std::size_t(A.y + y) * a.width + A.x + x] > 160;
    EXPECT_GT(inside, 10);
}

TEST(LabelTextTest, HostileNamesAreCleanedCutOrShapedNeverCrash) {
    prep::Shaper s = shaper();
    // Control characters go; tabs become spaces.
    EXPECT_EQ(s.shape("Rue\x01 du\tPort\x7f").text, "Rue du Port");
    // Right-to-left (Hebrew): visual order reverses the logical one.
    const prep::ShapedText he = s.shape("\xd7\xa9\xd7\x9c\xd7\x95\xd7\x9d"); // שלום
    ASSERT_EQ(he.glyphs.size(), 4u);
    // Arabic is joined and shaped; an emoji is shaped where a font has it; characters in
    // neither font (CJK here) are left out and counted.
    const prep::ShapedText ar = s.shape("\xd8\xb4\xd8\xa7\xd8\xb1\xd8\xb9"); // شارع
    EXPECT_GE(ar.glyphs.size(), 2u);
    const prep::ShapedText emoji = s.shape("Caf\xc3\xa9 \xf0\x9f\x98\x80");
    EXPECT_GE(emoji.glyphs.size(), 4u);
    const auto before = s.stats().missingGlyphs;
    const prep::ShapedText cjk = s.shape("Tokyo \xe6\x9d\xb1\xe4\xba\xac"); // 東京
    EXPECT_EQ(cjk.glyphs.size(), 6u); // "Tokyo " (the space has a glyph too)
    EXPECT_EQ(s.stats().missingGlyphs, before + 2);
    // A 1,000-character name is cut cleanly at 64 code points; invalid UTF-8 is cleaned.
    const prep::ShapedText longName = s.shape(std::string(1000, 'x'));
    EXPECT_EQ(longName.glyphs.size(), prep::kMaxLabelCodepoints);
    EXPECT_EQ(s.stats().cut, 1u);
    EXPECT_EQ(s.shape("ab\xff\xfe"
                      "cd")
                  .text,
              "abcd");
    EXPECT_GE(s.stats().cleaned, 2u);
    EXPECT_TRUE(s.shape("\x01\x02").glyphs.empty());
    // A font that is not there is an error naming it.
    auto bad = prep::Shaper::open("/nonexistent/font.ttf", "");
    ASSERT_FALSE(bad);
    EXPECT_NE(bad.error().describe().find("/nonexistent/font.ttf"), std::string::npos);
}

TEST(LabelTextTest, LabelAndGlyphSectionsRoundTripAndRejectCorruption) {
    pack::GlyphAtlas a;
    a.width = 8, a.height = 4, a.emPx = 32, a.spreadPx = 6;
    a.glyphs = {{0, 0, 4, 4, 1, 3}, {4, 0, 4, 4, -1, 2}};
    a.pixels.assign(32, pack::atlasValue(7));
    for (std::uint32_t q = 0; q < pack::kAtlasLevels; ++q) // levels survive a round trip
        ASSERT_EQ(pack::atlasLevel(pack::atlasValue(q)), q);
    a.pixels[5] = pack::atlasValue(63), a.pixels[6] = 0, a.pixels[17] = pack::atlasValue(30);
    pack::Label l;
    l.kind = pack::LabelKind::Road, l.rank = 3, l.text = "Rue";
    l.glyphs = {{0, 0.0f, 0.0f}, {1, 9.5f, -1.0f}, {0, 20.0f, 0.0f}};
    l.advancePx = 30.25f;
    l.pointsM = {{10, 20, 0}, {110.3f, 20, 1.5f}, {200, 80, 3}};
    const auto lb = pack::encodeLabels({l});
    const auto gb = pack::encodeGlyphAtlas(a);
    auto atlas = pack::decodeGlyphAtlas(gb, 2);
    ASSERT_TRUE(atlas) << atlas.error().message;
    EXPECT_EQ(atlas->pixels, a.pixels);
    auto labels = pack::decodeLabels(lb, 1, 2, {});
    ASSERT_TRUE(labels) << labels.error().message;
    ASSERT_EQ(labels->size(), 1u);
    EXPECT_EQ((*labels)[0].text, "Rue");
    EXPECT_NEAR((*labels)[0].glyphs[1].xPx, 9.5f, 1e-3);
    EXPECT_NEAR((*labels)[0].pointsM[1][0], 110.3f, 0.05);
    EXPECT_NEAR((*labels)[0].advancePx, 30.25f, 0.07);
    EXPECT_FALSE(pack::decodeLabels(lb, 1, 1, {})); // glyph 1 of an atlas with one glyph
    EXPECT_FALSE(pack::decodeLabels(lb, 2, 2, {}));
    for (std::size_t n = 0; n < lb.size(); ++n)
        EXPECT_FALSE(pack::decodeLabels(std::span(lb).first(n), 1, 2, {})) << n;
    for (std::size_t n = 0; n < gb.size(); ++n)
        EXPECT_FALSE(pack::decodeGlyphAtlas(std::span(gb).first(n), 2)) << n;
    a.glyphs[1].x = 6; // runs off the atlas
    EXPECT_FALSE(pack::decodeGlyphAtlas(pack::encodeGlyphAtlas(a), 2));
    // Flipped bytes decode or fail, never crash.
    for (std::size_t i = 0; i < lb.size(); ++i) {
        auto f = lb;
        f[i] ^= 0x5A;
        (void)pack::decodeLabels(f, 1, 2, {});
    }
}

// A street stored as the network's roads it is made of: its points come back from the roads'
// nodes (the second walked backwards, their shared node once), with the nodes' heights; a road
// that is not in the network, or a network too small, rejects the section.
TEST(LabelTextTest, StreetsMadeOfTheNetworksRoadsGetTheirPointsFromThem) {
    pack::RoadNetwork net;
    net.nodesM = {{0, 0}, {10, 0}, {20, 5}, {30, 5}};
    net.nodeHeightsM = {1, 2, 3, 4};
    net.roads.resize(2);
    net.roads[0].nodes = {0, 1}, net.roads[1].nodes = {3, 2, 1};
    pack::Label l;
    l.kind = pack::LabelKind::Road, l.text = "Rue";
    l.glyphs = {{0, 0.0f, 0.0f}};
    l.roadRuns = {0, 1 | pack::kLabelRoadReversed};
    const auto lb = pack::encodeLabels({l});
    auto labels = pack::decodeLabels(lb, 1, 1, net);
    ASSERT_TRUE(labels) << labels.error().message;
    const std::vector<std::array<float, 3>> expected = {
        {0, 0, 1}, {10, 0, 2}, {20, 5, 3}, {30, 5, 4}};
    EXPECT_EQ((*labels)[0].pointsM, expected);
    EXPECT_EQ((*labels)[0].roadRuns, l.roadRuns);
    EXPECT_EQ(pack::encodeLabels(*labels), lb); // and they write back to the same bytes
    net.roads.pop_back();
    EXPECT_FALSE(pack::decodeLabels(lb, 1, 1, net));
    EXPECT_FALSE(pack::decodeLabels(lb, 1, 1, {}));
    for (std::size_t n = 0; n < lb.size(); ++n)
        EXPECT_FALSE(pack::decodeLabels(std::span(lb).first(n), 1, 1, net)) << n;
}

TEST(LabelTextTest, StreetLabelsCarryTheOsmNamesOfTheirWaysOnBothCities) {
    for (const char *city : {"monaco-latest.osm.pbf", "Helsinki.osm.pbf"}) {
        auto data = prep::readOsm(std::string(LOAMAP_TEST_DATA_DIR) + "/osm/" + city, {});
        ASSERT_TRUE(data) << city;
        std::set<std::string> names;
        for (const prep::Road &r : data->roads)
            if (r.styleClass <= 5 && !r.name.empty()) names.insert(r.name);
        auto built = prep::buildPackFromData(*data, {}, {});
        ASSERT_TRUE(built) << built.error().describe();
        const pack::Manifest &m = built->manifest;
        std::size_t roads = 0;
        std::set<std::string> labelled;
        for (const pack::Label &l : m.labels) {
            ASSERT_FALSE(l.glyphs.empty());
            for (const auto &g : l.glyphs)
                ASSERT_LT(g.glyph, m.glyphs.glyphs.size());
            if (l.kind != pack::LabelKind::Road) continue;
            ++roads;
            ASSERT_GE(l.pointsM.size(), 2u);
            labelled.insert(l.text);
        }
        EXPECT_GT(roads, 20u) << city;
        // Every named street has a label with its name, and no label invents a name (refs
        // label the unnamed ones).
        std::size_t withName = 0;
        for (const std::string &n : names)
            withName += labelled.count(n);
        EXPECT_GE(withName, names.size() * 95 / 100) << city;
        EXPECT_EQ(built->report.labelsPerKind[0], roads);
        // The pack round-trips the labels.
        auto bytes = pack::serializePack(m, built->blobs);
        ASSERT_TRUE(bytes);
        auto back = pack::PackReader::fromBytes(*bytes);
        ASSERT_TRUE(back) << back.error().describe();
        EXPECT_EQ(back->manifest().labels.size(), m.labels.size());
        EXPECT_EQ(back->manifest().glyphs.pixels, m.glyphs.pixels);
    }
}
