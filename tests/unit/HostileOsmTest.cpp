// SPDX-License-Identifier: MIT
// Hostile OSM input: every case is skipped or repaired with a count, or fails with a clear
// error naming the file; never a crash, a hang, a pack failed by one feature, or a pack with
// non-finite or implausible numbers.
#include "io/Readers.h"
#include "pipeline/pipeline.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <tuple>

using namespace loamap;
using namespace loamap::prep;

namespace {

std::string dir() {
    const std::string d = std::string(LOAMAP_TEST_OUTPUT_DIR) + "/hostile";
    std::filesystem::create_directories(d);
    return d;
}

std::string write(const std::string &name, const std::string &bytes) {
    const std::string path = dir() + "/" + name;
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
}

// An OSM XML document: nodes, then ways, then relations (as the caller writes them).
struct Xml {
    std::ostringstream body;
    long long nextNode = 1;
    // A square building of side `sizeDeg` at (lon, lat) with extra tags; returns the way id.
    long long building(long long id, double lon, double lat, const std::string &tags,
                       double sizeDeg = 0.0002) {
        const long long n = nextNode;
        const double xs[4] = {lon, lon + sizeDeg, lon + sizeDeg, lon};
        const double ys[4] = {lat, lat, lat + sizeDeg, lat + sizeDeg};
        for (int k = 0; k < 4; ++k)
            node(xs[k], ys[k]);
        way(id, {n, n + 1, n + 2, n + 3, n}, "<tag k='building' v='yes'/>" + tags);
        return id;
    }
    long long node(double lon, double lat) {
        body.precision(10);
        body << "<node id='" << nextNode << "' lat='" << lat << "' lon='" << lon << "'/>\n";
        return nextNode++;
    }
    void way(long long id, const std::vector<long long> &nodes, const std::string &tags) {
        body << "<way id='" << id << "'>";
        for (long long n : nodes)
            body << "<nd ref='" << n << "'/>";
        body << tags << "</way>\n";
    }
    std::string str(const std::string &prolog = "<?xml version='1.0' encoding='UTF-8'?>\n") const {
        return prolog + "<osm version='0.6' generator='test'>\n" + body.str() + "</osm>\n";
    }
};

std::uint64_t count(const std::map<std::string, std::uint64_t> &m, const std::string &prefix) {
    std::uint64_t n = 0;
    for (const auto &[k, v] : m)
        if (k.starts_with(prefix)) n += v;
    return n;
}

// Every number a pack carries is finite, and heights are within the plausibility bound.
void expectSanePack(const BuiltPack &p, double maxHeightM) {
    for (const auto &f : p.manifest.features) {
        EXPECT_TRUE(std::isfinite(f.heightM) && std::isfinite(f.baseM)) << "feature " << f.id;
        EXPECT_GE(f.heightM, 0.0f) << "feature " << f.id;
        EXPECT_LE(f.heightM, maxHeightM) << "feature " << f.id;
        for (float b : f.boundsM)
            EXPECT_TRUE(std::isfinite(b)) << "feature " << f.id;
    }
    for (const auto &t : p.manifest.tiles)
        for (float b : t.boundsM)
            EXPECT_TRUE(std::isfinite(b));
    for (const auto &l : p.manifest.landmarks) {
        EXPECT_TRUE(std::isfinite(l.dStartM) && l.dStartM > 0.0f);
        EXPECT_LE(l.heightM, maxHeightM);
    }
}

} // namespace

TEST(HostileOsmTest, ImplausibleAndBrokenHeightsAreRepairedNotFatal) {
    Xml x;
    const double lon = 7.42, lat = 43.73;
    int id = 100;
    const char *heights[] = {"1e308", "1e6", "tall", "-5", "nan", "inf", "12;15", "25"};
    for (std::size_t i = 0; i < std::size(heights); ++i)
        x.building(id++, lon + 0.0004 * double(i), lat,
                   std::string("<tag k='height' v='") + heights[i] + "'/>");
    x.building(id++, lon, lat + 0.0005, "<tag k='building:levels' v='1000'/>");
    x.building(id++, lon + 0.0004, lat + 0.0005,
               "<tag k='height' v='10'/><tag k='min_height' v='30'/>");
    x.building(id++, lon + 0.0008, lat + 0.0005,
               "<tag k='height' v='30'/><tag k='min_height' v='10'/>");
    auto d = readSource(write("heights.osm", x.str()), Settings{});
    ASSERT_TRUE(d) << d.error().describe();
    EXPECT_EQ(d->buildings.size(), std::size(heights) + 3);
    EXPECT_EQ(count(d->stats.repaired, "height above 1000 m"), 2u);          // 1e308, 1e6
    EXPECT_EQ(count(d->stats.repaired, "building:levels above 1000 m"), 1u); // 3 km
    EXPECT_EQ(count(d->stats.repaired, "min_height at or above height"), 1u);
    // Defaulted: 1e308, 1e6, tall, -5, nan, inf, "12;15", levels=1000.
    EXPECT_EQ(d->stats.buildingsDefaultedHeight, 8u);
    for (const Building &b : d->buildings) {
        EXPECT_GT(b.heightM, b.baseM);
        EXPECT_LE(b.heightM, Settings{}.maxHeightM);
        if (b.osmId == 100 + std::ptrdiff_t(std::size(heights)) + 2) {
            EXPECT_EQ(b.baseM, 10.0); // a sane min_height is kept
        }
    }
    auto p = buildPackFromData(*d, Settings{}, {});
    ASSERT_TRUE(p) << p.error().describe(); // one vandalised tag never fails the pack
    expectSanePack(*p, Settings{}.maxHeightM);
}

TEST(HostileOsmTest, BrokenRingsAreSkippedWithCounts) {
    Xml x;
    const double lon = 7.42, lat = 43.73;
    x.building(1, lon, lat, "<tag k='height' v='12'/>"); // one good building
    // Unclosed ring: not a building at all (an open way).
    const long long a = x.node(lon + 0.001, lat), b = x.node(lon + 0.0012, lat),
                    c = x.node(lon + 0.0012, lat + 0.0002);
    x.way(2, {a, b, c}, "<tag k='building' v='yes'/>");
    // Self-intersecting (bow tie).
    const long long p0 = x.node(lon + 0.002, lat), p1 = x.node(lon + 0.0022, lat + 0.0002),
                    p2 = x.node(lon + 0.0022, lat), p3 = x.node(lon + 0.002, lat + 0.0002);
    x.way(3, {p0, p1, p2, p3, p0}, "<tag k='building' v='yes'/>");
    // Duplicate consecutive nodes.
    const long long q0 = x.node(lon + 0.003, lat), q1 = x.node(lon + 0.0032, lat),
                    q2 = x.node(lon + 0.0032, lat + 0.0002), q3 = x.node(lon + 0.003, lat + 0.0002);
    x.way(4, {q0, q1, q1, q2, q2, q3, q0}, "<tag k='building' v='yes'/>");
    // Zero area: every node on one line.
    const long long z0 = x.node(lon + 0.004, lat), z1 = x.node(lon + 0.0041, lat),
                    z2 = x.node(lon + 0.0042, lat);
    x.way(5, {z0, z1, z2, z0}, "<tag k='building' v='yes'/>");
    // Missing node reference.
    x.way(6, {q0, 999999, q2, q0}, "<tag k='building' v='yes'/>");
    auto d = readSource(write("rings.osm", x.str()), Settings{});
    ASSERT_TRUE(d) << d.error().describe();
    std::set<std::int64_t> ids;
    for (const Building &bd : d->buildings)
        ids.insert(bd.osmId);
    EXPECT_TRUE(ids.count(1) && ids.count(4)) << "the good and the duplicate-node building";
    EXPECT_FALSE(ids.count(2) || ids.count(5) || ids.count(6));
    EXPECT_GE(count(d->stats.skipped, "buildings with missing nodes or invalid rings") +
                  count(d->stats.skipped, "building rings under 1 m2"),
              2u);
    auto p = buildPackFromData(*d, Settings{}, {});
    ASSERT_TRUE(p) << p.error().describe();
    expectSanePack(*p, Settings{}.maxHeightM);
}

TEST(HostileOsmTest, HugeNestedAndTouchingPolygonsPackInBoundedTime) {
    Xml x;
    const double lon = 7.42, lat = 43.73;
    // A 100,000-node round building (radius ~40 m).
    std::vector<long long> ring;
    for (int k = 0; k < 100000; ++k) {
        const double t = 2.0 * M_PI * k / 100000.0;
        ring.push_back(x.node(lon + 0.0005 * std::cos(t), lat + 0.00036 * std::sin(t)));
    }
    ring.push_back(ring.front());
    x.way(1, ring, "<tag k='building' v='yes'/><tag k='height' v='30'/>");
    // Touching buildings (a shared edge) and a multipolygon with a courtyard and an island.
    x.building(2, lon + 0.002, lat, "");
    x.building(3, lon + 0.0022, lat, "");
    const long long o[4] = {x.node(lon + 0.003, lat), x.node(lon + 0.0036, lat),
                            x.node(lon + 0.0036, lat + 0.0006), x.node(lon + 0.003, lat + 0.0006)};
    const long long in[4] = {x.node(lon + 0.0031, lat + 0.0001), x.node(lon + 0.0035, lat + 0.0001),
                             x.node(lon + 0.0035, lat + 0.0005),
                             x.node(lon + 0.0031, lat + 0.0005)};
    const long long is[4] = {x.node(lon + 0.0032, lat + 0.0002), x.node(lon + 0.0034, lat + 0.0002),
                             x.node(lon + 0.0034, lat + 0.0004),
                             x.node(lon + 0.0032, lat + 0.0004)};
    x.way(10, {o[0], o[1], o[2], o[3], o[0]}, "");
    x.way(11, {in[0], in[1], in[2], in[3], in[0]}, "");
    x.way(12, {is[0], is[1], is[2], is[3], is[0]}, "");
    x.body << "<relation id='20'><member type='way' ref='10' role='outer'/><member type='way' "
              "ref='11' role='inner'/>"
              "<member type='way' ref='12' role='outer'/><tag k='type' v='multipolygon'/>"
              "<tag k='building' v='yes'/></relation>\n";
    const auto t0 = std::chrono::steady_clock::now();
    auto d = readSource(write("huge.osm", x.str()), Settings{});
    ASSERT_TRUE(d) << d.error().describe();
    EXPECT_GE(d->buildings.size(), 4u); // round, two touching, the courtyard block (+ its island)
    auto p = buildPackFromData(*d, Settings{}, {});
    ASSERT_TRUE(p) << p.error().describe();
    expectSanePack(*p, Settings{}.maxHeightM);
    // Not a timing assertion on speed: a hang guard, two orders of magnitude above the ~2 s.
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 300.0);
}

TEST(HostileOsmTest, ExtremeCoordinatesAndTheAntimeridianPack) {
    for (auto [name, lon, lat] : {std::tuple{"north", 20.0, 84.99},
                                  {"south", -60.0, -84.99},
                                  {"east", 179.9997, 10.0},
                                  {"west", -179.9999, -10.0}}) {
        SCOPED_TRACE(name);
        Xml x;
        x.building(1, lon, lat, "<tag k='height' v='12'/>");
        x.building(2, lon - 0.0003, lat, "<tag k='height' v='40'/>");
        auto d = readSource(write(std::string(name) + ".osm", x.str()), Settings{});
        ASSERT_TRUE(d) << d.error().describe();
        auto p = buildPackFromData(*d, Settings{}, {});
        ASSERT_TRUE(p) << p.error().describe();
        expectSanePack(*p, Settings{}.maxHeightM);
        EXPECT_LT(d->boundsM[2] - d->boundsM[0], 1000.0)
            << "a few buildings span metres, not the globe";
    }
    // Across the antimeridian: one building each side of 180 degrees, 30 m apart. Longitudes
    // jump by 360; the pack's frame must sit at 180 degrees, not at 0 (the far side of Earth).
    Xml x;
    x.building(1, 179.9996, 0.0, "");
    x.building(2, -179.9999, 0.0, "");
    auto d = readSource(write("antimeridian.osm", x.str()), Settings{});
    ASSERT_TRUE(d) << d.error().describe();
    EXPECT_NEAR(std::abs(d->originLonDeg), 180.0, 0.01);
    EXPECT_LT(d->boundsM[2] - d->boundsM[0], 1000.0);
    auto p = buildPackFromData(*d, Settings{}, {});
    ASSERT_TRUE(p) << p.error().describe();
    expectSanePack(*p, Settings{}.maxHeightM);
}

TEST(HostileOsmTest, UnsortedEmptyBomAndDtdFiles) {
    // Ways before their nodes (unsorted): the locations are unknown when the way is read, so
    // the building is skipped and counted (osmium sort fixes such files).
    const std::string unsorted =
        "<?xml version='1.0'?>\n<osm version='0.6'>\n"
        "<way id='1'><nd ref='1'/><nd ref='2'/><nd ref='3'/><nd ref='1'/>"
        "<tag k='building' v='yes'/></way>\n"
        "<node id='1' lat='43.73' lon='7.42'/><node id='2' lat='43.7302' lon='7.42'/>"
        "<node id='3' lat='43.7302' lon='7.4202'/>\n</osm>\n";
    auto u = readSource(write("unsorted.osm", unsorted), Settings{});
    ASSERT_FALSE(u); // nothing usable is left: a clear error, not a crash
    EXPECT_NE(u.error().describe().find("unsorted.osm"), std::string::npos);
    auto e = readSource(write("empty.osm", ""), Settings{});
    ASSERT_FALSE(e);
    EXPECT_NE(e.error().describe().find("empty"), std::string::npos);
    Xml x;
    x.building(1, 7.42, 43.73, "");
    auto bom =
        readSource(write("bom.osm", x.str("\xEF\xBB\xBF<?xml version='1.0'?>\n")), Settings{});
    ASSERT_TRUE(bom) << bom.error().describe();
    EXPECT_EQ(bom->buildings.size(), 1u);
    // A "billion laughs" DTD: expat refuses the amplification; it must end quickly either way.
    std::string dtd = "<?xml version='1.0'?>\n<!DOCTYPE osm [\n<!ENTITY a0 'lol'>\n";
    for (int k = 1; k <= 12; ++k)
        dtd += "<!ENTITY a" + std::to_string(k) + " '" + [&] {
            std::string r;
            for (int j = 0; j < 10; ++j)
                r += "&a" + std::to_string(k - 1) + ";";
            return r;
        }() + "'>\n";
    dtd += "]>\n<osm version='0.6'><node id='1' lat='1' lon='1'><tag k='name' v='&a12;'/></node>" +
           x.body.str() + "</osm>\n";
    const auto t0 = std::chrono::steady_clock::now();
    auto bomb = readSource(write("dtd-bomb.osm", dtd), Settings{});
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 60.0)
        << "hang guard";
    if (!bomb) {
        EXPECT_NE(bomb.error().describe().find("dtd-bomb.osm"), std::string::npos);
    }
}

TEST(HostileOsmTest, PbfTruncatedInEveryBlockNeverCrashes) {
    for (const char *city : {"monaco-latest.osm.pbf", "Helsinki.osm.pbf"}) {
        std::ifstream in(std::string(LOAMAP_TEST_DATA_DIR) + "/osm/" + city, std::ios::binary);
        const std::string bytes((std::istreambuf_iterator<char>(in)),
                                std::istreambuf_iterator<char>());
        ASSERT_GT(bytes.size(), 1000u);
        // Walk the PBF framing: 4-byte big-endian BlobHeader length, BlobHeader (field 3 =
        // datasize, a varint), then the blob.
        std::vector<std::size_t> cuts;
        for (std::size_t at = 0; at + 4 < bytes.size();) {
            const std::size_t hl = (std::size_t(std::uint8_t(bytes[at])) << 24) |
                                   (std::size_t(std::uint8_t(bytes[at + 1])) << 16) |
                                   (std::size_t(std::uint8_t(bytes[at + 2])) << 8) |
                                   std::uint8_t(bytes[at + 3]);
            std::size_t i = at + 4, end = at + 4 + hl, dataSize = 0;
            while (i < end) {
                const int key = std::uint8_t(bytes[i++]);
                std::size_t v = 0;
                for (int shift = 0;; shift += 7) {
                    const std::uint8_t b = std::uint8_t(bytes[i++]);
                    v |= std::size_t(b & 0x7F) << shift;
                    if (b < 0x80) break;
                }
                if ((key & 7) == 2)
                    i += v; // length-delimited: skip the bytes
                else if ((key >> 3) == 3)
                    dataSize = v; // datasize
            }
            cuts.push_back(at + 2);             // inside the length
            cuts.push_back(at + 4 + hl / 2);    // inside the header
            cuts.push_back(end + dataSize / 2); // inside the blob
            at = end + dataSize;
        }
        ASSERT_GE(cuts.size(), 6u);
        for (std::size_t cut : cuts) {
            SCOPED_TRACE(std::string(city) + " cut at " + std::to_string(cut));
            auto d = readSource(write("truncated.osm.pbf", bytes.substr(0, cut)), Settings{});
            if (!d) {
                EXPECT_NE(d.error().describe().find("truncated.osm.pbf"), std::string::npos);
                continue;
            }
            auto p = buildPackFromData(*d, Settings{}, {}); // what was read before the cut packs
            ASSERT_TRUE(p) << p.error().describe();
            expectSanePack(*p, Settings{}.maxHeightM);
        }
    }
}
