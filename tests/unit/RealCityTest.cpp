// SPDX-License-Identifier: MIT
// The real sample cities (tests/data/osm, © OpenStreetMap contributors, ODbL).
#include "codec/TileCodec.h"
#include "io/LocalFrame.h"
#include "io/OsmReader.h"
#include "io/Readers.h"
#include "pipeline/pipeline.h"

#include <loamap/pack/PackReader.h>
#include <loamap/pack/PackWriter.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>

using namespace loamap;
using namespace loamap::prep;

namespace {

struct City {
    SourceData data;
    BuiltPack pack;
    std::vector<std::uint8_t> bytes;
};

const City &city(const std::string &file) {
    static std::map<std::string, City> cache;
    auto it = cache.find(file);
    if (it != cache.end()) return it->second;
    City c;
    auto d = readOsm(std::string(LOAMAP_TEST_DATA_DIR) + "/osm/" + file, Settings{});
    EXPECT_TRUE(d) << d.error().describe();
    if (d) {
        c.data = *d;
        auto b = buildPackFromData(*d, Settings{}, {});
        EXPECT_TRUE(b) << b.error().describe();
        if (b) {
            c.pack = std::move(*b);
            c.bytes = *pack::serializePack(c.pack.manifest, c.pack.blobs);
        }
    }
    return cache.emplace(file, std::move(c)).first->second;
}

void checkCity(const City &c) {
    auto reader = pack::PackReader::fromBytes(c.bytes);
    ASSERT_TRUE(reader) << reader.error().describe();
    const pack::Manifest &m = reader->manifest();
    ASSERT_GE(m.loas.size(), 2u); // those a camera sees (LoaReachTest)
    // Every LOA non-empty and coarser than the one below.
    for (std::size_t k = 0; k < m.loas.size(); ++k) {
        EXPECT_GT(m.loas[k].itemCount, 0u) << "LOA" << k;
        EXPECT_GT(m.loas[k].tileCount, 0u) << "LOA" << k;
        if (k > 0) {
            EXPECT_LE(m.loas[k].itemCount, m.loas[k - 1].itemCount) << "LOA" << k;
        }
    }
    EXPECT_LT(m.loas[1].itemCount, m.loas[0].itemCount / 4);
    // Landmarks on at least two hierarchy levels.
    std::set<std::uint32_t> levels;
    for (const auto &l : m.landmarks)
        levels.insert(l.level);
    EXPECT_GE(levels.size(), 2u);
    // Every tile decodes, and only refers to known features.
    std::set<std::uint32_t> ids;
    for (const auto &f : m.features)
        ids.insert(f.id);
    for (std::size_t t = 0; t < m.tiles.size(); ++t) {
        auto blob = reader->tileBlob(t);
        ASSERT_TRUE(blob);
        auto tile = decodeTile(*blob);
        ASSERT_TRUE(tile) << "tile " << t << ": " << tile.error().message;
        EXPECT_EQ(tile->indices.size() / 3, m.tiles[t].triangleCount);
        for (std::uint32_t id : tile->featureIds)
            ASSERT_TRUE(ids.count(id));
    }
    // The sparse-cell rule never makes the volume error worse, and helps on LOA1, where the
    // harbour and coast cells are sparse. (A dense whole-area LOA may not trigger it.)
    const auto &rep = c.pack.report;
    for (std::size_t k = 0; k < rep.volumeErrorAfter.size(); ++k)
        EXPECT_LE(rep.volumeErrorAfter[k], rep.volumeErrorBefore[k] + 1e-9) << "LOA" << k + 1;
    EXPECT_LT(rep.volumeErrorAfter[0], rep.volumeErrorBefore[0]);
}

} // namespace

TEST(RealCityTest, MonacoPacksAndRoundTrips) {
    const City &c = city("monaco-latest.osm.pbf");
    // 1,183 ways + 24 relations tagged building in the extract (shared/data README).
    EXPECT_EQ(c.data.stats.buildingsRead, 1207u);
    EXPECT_GT(c.data.stats.buildingsDefaultedHeight, 1000u); // only ~9 % carry height tags
    checkCity(c);
    // The tallest towers (L'Annonciade, Le Millefiori: 111 m) are landmarks.
    bool tall = false;
    for (const auto &l : c.pack.manifest.landmarks)
        tall = tall || l.heightM >= 100.0f;
    EXPECT_TRUE(tall);
}

TEST(RealCityTest, HelsinkiHardClipSkipsMissingNodes) {
    const City &c = city("Helsinki.osm.pbf");
    EXPECT_GT(c.data.stats.buildingsRead, 300u);
    std::uint64_t skipped = 0;
    for (const auto &[why, n] : c.data.stats.skipped)
        skipped += n;
    EXPECT_GT(skipped, 0u) << "the clip leaves ways with missing nodes; they must be counted";
    checkCity(c);
}

TEST(RealCityTest, PackIsByteIdenticalForIdenticalInput) {
    const City &c = city("monaco-latest.osm.pbf");
    auto again = buildPackFromData(c.data, Settings{}, {});
    ASSERT_TRUE(again);
    EXPECT_EQ(*pack::serializePack(again->manifest, again->blobs), c.bytes);
}

TEST(RealCityTest, BadInputGivesClearErrors) {
    auto missing = readOsm("/nonexistent.osm.pbf", Settings{});
    ASSERT_FALSE(missing);
    EXPECT_NE(missing.error().describe().find("/nonexistent.osm.pbf"), std::string::npos);
    auto notOsm = readOsm(std::string(LOAMAP_TEST_DATA_DIR) + "/shaders/broken.frag", Settings{});
    ASSERT_FALSE(notOsm);
    EXPECT_EQ(notOsm.error().code, ErrorCode::BadFormat);
}

// The reader registry picks the reader by content: an OSM XML file with a BOM named .txt is
// read as OSM; an empty file and a non-OSM file get errors naming the file.
TEST(RealCityTest, ReaderRegistryChoosesByContent) {
    ASSERT_FALSE(sourceReaders().empty());
    EXPECT_EQ(sourceReaders()[0].name, "osm");
    const std::string dir = std::string(LOAMAP_TEST_OUTPUT_DIR) + "/readers";
    std::filesystem::create_directories(dir);
    auto write = [&](const std::string &name, const std::string &bytes) {
        std::ofstream(dir + "/" + name, std::ios::binary) << bytes;
        return dir + "/" + name;
    };
    const std::string xml = write(
        "city.txt", "\xEF\xBB\xBF<?xml version='1.0'?>\n<osm version='0.6'>\n"
                    "<node id='1' lat='43.73' lon='7.42'/><node id='2' lat='43.7301' lon='7.42'/>"
                    "<node id='3' lat='43.7301' lon='7.4201'/>"
                    "<way id='10'><nd ref='1'/><nd ref='2'/><nd ref='3'/><nd ref='1'/>"
                    "<tag k='building' v='yes'/><tag k='height' v='12'/></way></osm>\n");
    auto d = readSource(xml, Settings{});
    ASSERT_TRUE(d) << d.error().describe();
    EXPECT_EQ(d->buildings.size(), 1u);
    auto pbf = readSource(std::string(LOAMAP_TEST_DATA_DIR) + "/osm/Helsinki.osm.pbf", Settings{});
    ASSERT_TRUE(pbf) << pbf.error().describe();
    EXPECT_GT(pbf->buildings.size(), 100u);
    auto empty = readSource(write("empty.osm", ""), Settings{});
    ASSERT_FALSE(empty);
    EXPECT_NE(empty.error().describe().find("empty.osm"), std::string::npos);
    EXPECT_NE(empty.error().describe().find("empty"), std::string::npos);
    auto text = readSource(write("notes.osm.pbf", "just some text, not a map\n"), Settings{});
    ASSERT_FALSE(text);
    EXPECT_EQ(text.error().code, ErrorCode::BadFormat);
    EXPECT_NE(text.error().describe().find("notes.osm.pbf"), std::string::npos);
}

TEST(RealCityTest, BboxClipsToTheBox) {
    Settings s;
    s.bboxDeg = std::array<double, 4>{7.415, 43.728, 7.425, 43.738}; // Monaco-Ville and the port
    auto d = readOsm(std::string(LOAMAP_TEST_DATA_DIR) + "/osm/monaco-latest.osm.pbf", s);
    ASSERT_TRUE(d) << d.error().describe();
    const City &all = city("monaco-latest.osm.pbf");
    const std::size_t own = d->buildings.size() - d->contextBuildings;
    EXPECT_GT(own, 50u);
    EXPECT_LT(own, all.data.buildings.size() / 2);
    EXPECT_GT(d->stats.skipped.at("buildings outside the bbox"), 0u);
    // Beyond the box, within --cut-context of it: read for the cells the cut splits only.
    EXPECT_GT(d->contextBuildings, 0u);
    std::size_t beyond = 0;
    for (const Building &b : d->buildings)
        if (b.context) {
            ++beyond;
            const auto &e = d->cellBoundsM;
            EXPECT_TRUE(b.centroidM.x >= e[0] && b.centroidM.x <= e[2] && b.centroidM.y >= e[1] &&
                        b.centroidM.y <= e[3]);
        }
    EXPECT_EQ(beyond, d->contextBuildings);
    EXPECT_LE(d->stats.buildingsRead, std::uint64_t(own)); // a relation may have several parts
    // The pack area is the box (about 800 x 1100 m), not the extract.
    EXPECT_LT(d->boundsM[2] - d->boundsM[0], 900.0);
    EXPECT_LT(d->boundsM[3] - d->boundsM[1], 1200.0);
    auto b = buildPackFromData(*d, s, {});
    ASSERT_TRUE(b);
    EXPECT_GE(b->manifest.loas.size(), 2u); // buildings and blocks, at least
}

// The sample cut at its origin's longitude (--bbox): how many of the whole city's blocks across
// the cut each half has as a feature of the same LOA, height and box (within 1.5 m, carried
// through the geodetic frame), and how many of those it draws (has triangles of).
struct CutBlocks {
    std::size_t across = 0, inBoth = 0, drawnOnce = 0;
};
CutBlocks blocksAcrossTheCut(double contextM) {
    const City &whole = city("monaco-latest.osm.pbf");
    const pack::Origin &o = whole.pack.manifest.origin;
    const LocalFrame wf(o.latDeg, o.lonDeg);
    std::vector<BuiltPack> halves;
    for (const auto &box :
         {std::array<double, 4>{o.lonDeg - 1.0, o.latDeg - 1.0, o.lonDeg, o.latDeg + 1.0},
          std::array<double, 4>{o.lonDeg, o.latDeg - 1.0, o.lonDeg + 1.0, o.latDeg + 1.0}}) {
        Settings s;
        s.bboxDeg = box, s.cutContextM = contextM;
        auto d = readOsm(std::string(LOAMAP_TEST_DATA_DIR) + "/osm/monaco-latest.osm.pbf", s);
        EXPECT_TRUE(d) << d.error().describe();
        auto b = d ? buildPackFromData(*d, s, {}) : tl::unexpected(d.error());
        EXPECT_TRUE(b) << b.error().describe();
        if (!b) return {};
        halves.push_back(std::move(*b));
    }
    // The ids each half draws: every tile's triangles' features.
    std::vector<std::set<std::uint32_t>> drawn(2);
    for (std::size_t h = 0; h < 2; ++h) {
        const pack::Manifest &m = halves[h].manifest;
        for (std::size_t t = 0; t < m.tiles.size(); ++t) {
            auto mesh = decodeTile(halves[h].blobs[t]);
            EXPECT_TRUE(mesh) << mesh.error().describe();
            if (mesh)
                for (const std::uint32_t i : mesh->indices)
                    drawn[h].insert(mesh->featureIds[i]);
        }
    }
    CutBlocks out;
    for (const pack::Feature &f : whole.pack.manifest.features) {
        if (f.kind != pack::FeatureKind::Block) continue;
        const auto &b = f.boundsM;
        const double west = wf.toGeodetic({b[0], 0.5 * (b[1] + b[3]), 0.0}).x,
                     east = wf.toGeodetic({b[2], 0.5 * (b[1] + b[3]), 0.0}).x;
        if (!(west < o.lonDeg && east > o.lonDeg)) continue;
        ++out.across;
        int has = 0, draws = 0;
        for (std::size_t h = 0; h < 2; ++h) {
            const pack::Origin &ho = halves[h].manifest.origin;
            const LocalFrame hf(ho.latDeg, ho.lonDeg);
            const auto carried = [&](double x, double y) {
                const glm::dvec3 g = wf.toGeodetic({x, y, 0.0});
                return hf.toLocal(g.x, g.y);
            };
            const glm::dvec2 lo = carried(b[0], b[1]), hi = carried(b[2], b[3]);
            for (const pack::Feature &g : halves[h].manifest.features)
                if (g.kind == pack::FeatureKind::Block && g.loa == f.loa &&
                    std::abs(g.heightM - f.heightM) < 0.05f &&
                    std::abs(g.boundsM[0] - lo.x) < 1.5 && std::abs(g.boundsM[1] - lo.y) < 1.5 &&
                    std::abs(g.boundsM[2] - hi.x) < 1.5 && std::abs(g.boundsM[3] - hi.y) < 1.5) {
                    ++has;
                    draws += drawn[h].count(g.id) ? 1 : 0;
                    break;
                }
        }
        out.inBoth += has == 2;
        out.drawnOnce += has == 2 && draws == 1;
    }
    return out;
}

// A cell the cut splits is made whole in both packs, from its buildings on both sides (read
// within --cut-context of the box), so both hold the whole city's block, and the pack holding
// its centre draws it. Cut at the box's edge instead, each half's block is its own part.
TEST(RealCityTest, ABlockAcrossABboxCutIsTheWholeCitysDrawnByOnePack) {
    const CutBlocks whole = blocksAcrossTheCut(Settings{}.cutContextM);
    ASSERT_GT(whole.across, 10u);
    EXPECT_GE(double(whole.inBoth), 0.75 * double(whole.across));
    EXPECT_EQ(whole.drawnOnce, whole.inBoth);
    const CutBlocks cut = blocksAcrossTheCut(0.0);
    EXPECT_LT(double(cut.inBoth), 0.25 * double(cut.across));
}

TEST(RealCityTest, ExtraLandmarkIdsAreHonoured) {
    const City &c = city("monaco-latest.osm.pbf");
    // Pick an ordinary building (not a landmark) and ask for it explicitly.
    std::set<std::int64_t> already;
    for (const auto &l : c.pack.manifest.landmarks)
        already.insert(l.osmId);
    std::int64_t chosen = 0;
    for (const auto &b : c.data.buildings)
        if (!already.count(b.osmId)) {
            chosen = b.osmId;
            break;
        }
    ASSERT_NE(chosen, 0);
    Settings s;
    s.extraLandmarkIds = {chosen};
    auto b = buildPackFromData(c.data, s, {});
    ASSERT_TRUE(b);
    bool found = false;
    for (const auto &l : b->manifest.landmarks)
        found = found || l.osmId == chosen;
    EXPECT_TRUE(found);
    EXPECT_EQ(b->manifest.landmarks.size(), c.pack.manifest.landmarks.size() + 1);
}

TEST(RealCityTest, EveryRoadHasAnOutline) {
    const City &c = city("monaco-latest.osm.pbf");
    std::size_t fills = 0, outlines = 0;
    for (const auto &f : c.pack.manifest.features) {
        if (f.kind != pack::FeatureKind::Road) continue;
        if (f.styleClass >= pack::kRoadOutlineStyle)
            ++outlines;
        else
            ++fills;
    }
    EXPECT_GT(fills, 100u);
    EXPECT_EQ(outlines, fills);
}
