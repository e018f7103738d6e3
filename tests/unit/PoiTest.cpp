// SPDX-License-Identifier: MIT
// Points of interest and attribution offline: OSM tags to categories, icons in the atlas, point
// landmarks, the POIS and ATTR sections and their corruption, on the bundled cities.
#include "io/OsmReader.h"
#include "model/model.h"
#include "pack/ContentColumns.h"
#include "pipeline/pipeline.h"

#include <loamap/pack/PackReader.h>
#include <loamap/pack/PackWriter.h>

#include <gtest/gtest.h>

#include <set>

using namespace loamap;

TEST(PoiTest, PoiAndAttributionSectionsRoundTripAndRejectCorruption) {
    std::vector<pack::Label> labels(3);
    labels[0].kind = pack::LabelKind::Road;
    labels[1].kind = labels[2].kind = pack::LabelKind::Poi;
    std::vector<pack::Poi> pois = {{1, 26, pack::OsmType::Node, pack::PoiCategory::Pharmacy, 4},
                                   {2, 7, pack::OsmType::Way, pack::PoiCategory::Station, 5}};
    const auto bytes = pack::encodePois(pois);
    auto back = pack::decodePois(bytes, 2, labels, 6);
    ASSERT_TRUE(back) << back.error().message;
    ASSERT_EQ(back->size(), 2u);
    EXPECT_EQ((*back)[1].osmId, 7);
    EXPECT_EQ((*back)[1].category, pack::PoiCategory::Station);
    EXPECT_EQ((*back)[1].osmType, pack::OsmType::Way);
    EXPECT_EQ((*back)[0].iconGlyph, 4);
    EXPECT_FALSE(pack::decodePois(bytes, 2, labels, 5)); // icon glyph 5 of 5 glyphs
    EXPECT_FALSE(pack::decodePois(bytes, 3, labels, 6));
    labels[2].kind = pack::LabelKind::Place; // a POI naming a label that is not a POI's
    const auto bad = pack::decodePois(bytes, 2, labels, 6);
    ASSERT_FALSE(bad);
    EXPECT_NE(bad.error().message.find("not a POI name"), std::string::npos);
    labels[2].kind = pack::LabelKind::Poi;
    for (std::size_t n = 0; n < bytes.size(); ++n)
        EXPECT_FALSE(pack::decodePois(std::span(bytes).first(n), 2, labels, 6)) << n;
    for (std::size_t i = 0; i < bytes.size(); ++i) { // flipped bytes decode or fail, no crash
        auto f = bytes;
        f[i] ^= 0x5A;
        (void)pack::decodePois(f, 2, labels, 6);
    }
    const std::vector<pack::Notice> notices = {{"\u00A9 OpenStreetMap contributors (ODbL)", true},
                                               {"x", false}};
    const auto ab = pack::encodeAttribution(notices);
    auto a = pack::decodeAttribution(ab, 2);
    ASSERT_TRUE(a);
    EXPECT_EQ(*a, notices);
    for (std::size_t n = 0; n < ab.size(); ++n)
        EXPECT_FALSE(pack::decodeAttribution(std::span(ab).first(n), 2)) << n;
}

// Each bundled OSM city: named POIs of many categories, each over a Poi label with its icon in
// the atlas (a glyph with a bitmap), the OSM and icon font notices, and the pack round trip.
TEST(PoiTest, BundledCitiesHavePoisOfManyCategoriesWithIconsAndAttribution) {
    for (const char *city : {"monaco-latest.osm.pbf", "Helsinki.osm.pbf", "monaco.osm.pbf"}) {
        auto data = prep::readOsm(std::string(LOAMAP_TEST_DATA_DIR) + "/osm/" + city, {});
        ASSERT_TRUE(data) << city;
        prep::Settings s;
        s.attribution = {"Styled by the test"};
        auto built = prep::buildPackFromData(*data, s, {});
        ASSERT_TRUE(built) << built.error().describe();
        const pack::Manifest &m = built->manifest;
        std::set<pack::PoiCategory> categories;
        for (const pack::Poi &p : m.pois) {
            ASSERT_LT(p.label, m.labels.size());
            const pack::Label &l = m.labels[p.label];
            EXPECT_EQ(l.kind, pack::LabelKind::Poi);
            EXPECT_FALSE(l.text.empty());
            EXPECT_GT(p.osmId, 0);
            ASSERT_LT(p.iconGlyph, m.glyphs.glyphs.size());
            EXPECT_GT(m.glyphs.glyphs[p.iconGlyph].width, 8) << pack::poiCategoryName(p.category);
            categories.insert(p.category);
        }
        EXPECT_GE(m.pois.size(), 50u) << city;
        EXPECT_GE(categories.size(), 10u) << city;
        ASSERT_GE(m.attribution.size(), 3u);
        EXPECT_EQ(m.attribution.front().text, "\u00A9 OpenStreetMap contributors (ODbL)");
        EXPECT_EQ(m.attribution[1].text, "Styled by the test");
        EXPECT_NE(m.attribution.back().text.find("Font Awesome"), std::string::npos);
        EXPECT_FALSE(m.attribution.back().onMap);
        EXPECT_TRUE(m.attribution.front().onMap);
        // The charset the runtime lays out marker texts and the attribution with.
        std::size_t charsets = 0;
        for (const pack::Label &l : m.labels)
            if (l.kind == pack::LabelKind::Charset) {
                ++charsets;
                EXPECT_GE(l.glyphs.size(), 95u); // ASCII and the attribution's characters
                EXPECT_NE(l.text.find("\u00A9"), std::string::npos);
                EXPECT_NE(l.text.find("\u00B7"), std::string::npos);
                EXPECT_NE(l.text.find("~"), std::string::npos);
            }
        EXPECT_EQ(charsets, 1u);
        auto bytes = pack::serializePack(m, built->blobs);
        ASSERT_TRUE(bytes);
        auto back = pack::PackReader::fromBytes(*bytes);
        ASSERT_TRUE(back) << back.error().describe();
        EXPECT_EQ(back->manifest().pois.size(), m.pois.size());
        EXPECT_EQ(back->manifest().attribution, m.attribution);
    }
}

// A named monument mapped as a node (no building) becomes a landmark of its own: a small
// prism with its name; one inside a building adds nothing. (Everything lies within the extent
// the building gives: POIs and point landmarks beyond the map's extent are left out.)
TEST(PoiTest, NamedMonumentNodesBecomePointLandmarks) {
    const std::string osm = R"(<?xml version="1.0"?>
<osm version="0.6">
 <node id="1" lat="43.7300" lon="7.4200"/>
 <node id="2" lat="43.7300" lon="7.4210"/>
 <node id="3" lat="43.7310" lon="7.4210"/>
 <node id="4" lat="43.7310" lon="7.4200"/>
 <node id="10" lat="43.7305" lon="7.4205"><tag k="historic" v="monument"/><tag k="name" v="Inside"/></node>
 <node id="11" lat="43.73115" lon="7.4205"><tag k="historic" v="monument"/><tag k="name" v="Column"/><tag k="height" v="20"/></node>
 <node id="12" lat="43.73118" lon="7.4201"><tag k="amenity" v="pharmacy"/><tag k="name" v="Pharmacie"/><tag k="wikidata" v="Q1"/></node>
 <node id="13" lat="43.73118" lon="7.4202"><tag k="amenity" v="pharmacy"/></node>
 <way id="100"><nd ref="1"/><nd ref="2"/><nd ref="3"/><nd ref="4"/><nd ref="1"/><tag k="building" v="yes"/></way>
</osm>)";
    auto data = prep::readOsmBuffer(
        std::span(reinterpret_cast<const std::uint8_t *>(osm.data()), osm.size()), "xml", {},
        "monument.osm");
    ASSERT_TRUE(data) << data.error().describe();
    std::size_t named = 0;
    for (const prep::Building &b : data->buildings)
        if (b.name() == "Column") {
            ++named;
            EXPECT_TRUE(b.taggedLandmark);
            EXPECT_DOUBLE_EQ(b.heightM, 20.0);
            EXPECT_GT(b.areaM2, 10.0);
            EXPECT_LT(b.areaM2, 150.0);
        }
    EXPECT_EQ(named, 1u);
    EXPECT_EQ(data->buildings.size(), 2u); // the way and the free-standing column
    // The POIs: both monuments and the named pharmacy (the unnamed one is left out); the
    // Wikidata item ranks the pharmacy up.
    ASSERT_EQ(data->pois.size(), 3u);
    EXPECT_EQ(data->pois[2].category, pack::PoiCategory::Pharmacy);
    EXPECT_GT(data->pois[2].rank, 110);
}
