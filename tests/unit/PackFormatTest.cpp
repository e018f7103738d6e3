// SPDX-License-Identifier: MIT
#include "PackFixtures.h"
#include "pack/FeatureColumns.h"

#include <loamap/pack/PackReader.h>
#include <loamap/pack/PackWriter.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <random>

using namespace loamap;
using namespace loamap::pack;

namespace {

Manifest tinyManifest() {
    Manifest m = test::twoLoaManifest({-10, -20, 30, 40}, 2, 1);
    Feature a;
    a.id = 1;
    a.kind = FeatureKind::Landmark;
    a.flags = kFeatureFlagLandmark;
    a.landmarkIndex = 0;
    a.heightM = 80;
    a.lastLoa = 1;
    a.osmId = -42;
    a.name = "Tour";
    Feature b;
    b.id = 2;
    b.kind = FeatureKind::Block;
    b.loa = 1;
    b.lastLoa = 1;
    b.heightM = 12.5f;
    b.sigmaM = 3.0f;
    m.features = {a, b};
    Landmark l;
    l.featureId = 1;
    l.level = 2;
    l.osmId = -42;
    l.name = "Tour Odéon";
    l.heightM = 80;
    l.dStartM = 100;
    l.dEndM = std::numeric_limits<float>::infinity();
    m.landmarks = {l};
    return m;
}

std::vector<std::vector<std::uint8_t>> tinyBlobs() { return {{1, 2, 3, 4}, {5, 6, 7}}; }

std::vector<std::uint8_t> tinyPack() { return *serializePack(tinyManifest(), tinyBlobs()); }

ErrorCode rejectCode(std::vector<std::uint8_t> bytes) {
    auto r = PackReader::fromBytes(std::move(bytes), "test.loapack");
    EXPECT_FALSE(r);
    if (r) return ErrorCode::Internal;
    EXPECT_EQ(r.error().path, "test.loapack");
    return r.error().code;
}

// Recomputes the header CRC after a deliberate header edit.
void fixHeaderCrc(std::vector<std::uint8_t> &p) {
    const std::uint32_t c = crc32(p.data(), kHeaderCrcOffset);
    std::memcpy(p.data() + kHeaderCrcOffset, &c, 4);
}

} // namespace

TEST(PackFormatTest, HostIsLittleEndian) {
    const std::uint32_t one = 1;
    std::uint8_t b;
    std::memcpy(&b, &one, 1);
    EXPECT_EQ(b, 1) << "the pack writer stores fields with memcpy: little-endian hosts only";
}

TEST(PackFormatTest, Crc32MatchesKnownValue) {
    EXPECT_EQ(crc32("123456789", 9), 0xCBF43926u); // the standard check value
}

TEST(PackFormatTest, GoldenHeaderBytes) {
    const auto p = tinyPack();
    ASSERT_GE(p.size(), kHeaderSize);
    const std::uint8_t expected[16] = {'L', 'O', 'A', 'P', 'A', 'C', 'K', 0,
                                       7,   0,   0,   0,   64,  0,   0,   0};
    EXPECT_EQ(std::memcmp(p.data(), expected, 16), 0);
    std::uint64_t fileSize = 0;
    std::memcpy(&fileSize, p.data() + 16, 8);
    EXPECT_EQ(fileSize, p.size());
    // Pins the whole layout: a format change must bump the version and this value together
    // (the manifest is deflated; the header keeps its inflated size).
    std::uint32_t flags = 0, inflated = 0;
    std::memcpy(&flags, p.data() + kHeaderFlagsOffset, 4);
    std::memcpy(&inflated, p.data() + kHeaderPlainSizeOffset, 4);
    EXPECT_EQ(flags, kHeaderFlagManifestCompressed);
    // ORIG, LOAS (2 x 32), TILE (2 x 72), FEAT (37 bytes of varint columns for two features),
    // LMRK, STRS (feature names first), TERR.
    EXPECT_EQ(inflated,
              (16 + 56) + (16 + 64) + (16 + 144) + (16 + 37) + (16 + 56) + (16 + 4 + 11) + 16);
}

// The whole tiny pack, byte for byte, against tests/golden/tiny-v<version>.loapack: any change
// to a layout, an order or a default shows here. A deliberate change bumps kFormatVersion,
// updates docs/pack-format.md and regenerates the blob with UPDATE_GOLDEN=1.
TEST(PackFormatTest, GoldenWholePackBytes) {
    const auto p = tinyPack();
    const std::string path =
        std::string(LOAMAP_GOLDEN_DIR) + "/tiny-v" + std::to_string(kFormatVersion) + ".loapack";
    if (std::getenv("UPDATE_GOLDEN")) {
        std::ofstream(path, std::ios::binary)
            .write(reinterpret_cast<const char *>(p.data()), std::streamsize(p.size()));
        GTEST_SKIP() << "wrote " << path;
    }
    std::ifstream in(path, std::ios::binary);
    ASSERT_TRUE(in) << path << " missing: a format version without its golden blob";
    const std::vector<std::uint8_t> golden((std::istreambuf_iterator<char>(in)),
                                           std::istreambuf_iterator<char>());
    ASSERT_EQ(golden.size(), p.size());
    for (std::size_t i = 0; i < p.size(); ++i)
        ASSERT_EQ(golden[i], p[i]) << "first difference at byte " << i;
    // The golden blob reads back to the same manifest.
    auto r = PackReader::fromBytes(golden, "golden");
    ASSERT_TRUE(r) << r.error().describe();
    EXPECT_EQ(r->manifest().landmarks.at(0).name, "Tour Odéon");
}

TEST(PackFormatTest, RoundTripsEveryField) {
    auto r = PackReader::fromBytes(tinyPack());
    ASSERT_TRUE(r) << r.error().describe();
    const Manifest &m = r->manifest();
    EXPECT_DOUBLE_EQ(m.origin.latDeg, 43.7);
    EXPECT_EQ(m.origin.boundsM[3], 40.0);
    ASSERT_EQ(m.loas.size(), 2u);
    EXPECT_EQ(m.loas[1].rangeM[3], 660.0f);
    ASSERT_EQ(m.features.size(), 2u);
    EXPECT_EQ(m.features[1].kind, FeatureKind::Block);
    EXPECT_EQ(m.features[1].sigmaM, 3.0f);
    EXPECT_EQ(m.features[0].osmId, -42);
    EXPECT_EQ(m.features[0].name, "Tour");
    EXPECT_EQ(m.features[0].lastLoa, 1);
    EXPECT_EQ(m.tiles[1].lastLoa, 1u);
    ASSERT_EQ(m.landmarks.size(), 1u);
    EXPECT_EQ(m.landmarks[0].name, "Tour Odéon");
    EXPECT_EQ(m.landmarks[0].osmId, -42);
    EXPECT_TRUE(std::isinf(m.landmarks[0].dEndM));
    auto blob = r->tileBlob(1);
    ASSERT_TRUE(blob);
    ASSERT_EQ(blob->size(), 3u);
    EXPECT_EQ((*blob)[2], 7);
    EXPECT_FALSE(m.terrain.present);
}

TEST(PackFormatTest, SerializationIsDeterministic) { EXPECT_EQ(tinyPack(), tinyPack()); }

TEST(PackFormatTest, RejectsTruncatedFilesAtEveryLength) {
    const auto p = tinyPack();
    for (std::size_t n = 0; n < p.size(); ++n) {
        auto r =
            PackReader::fromBytes(std::vector<std::uint8_t>(p.begin(), p.begin() + long(n)), "t");
        ASSERT_FALSE(r) << "accepted a pack cut at " << n << " bytes";
    }
    EXPECT_EQ(rejectCode({p.begin(), p.begin() + 40}), ErrorCode::Truncated);
    EXPECT_EQ(rejectCode({p.begin(), p.end() - 1}), ErrorCode::Truncated);
}

TEST(PackFormatTest, RejectsBadMagic) {
    auto p = tinyPack();
    p[0] = 'X';
    EXPECT_EQ(rejectCode(p), ErrorCode::BadFormat);
}

TEST(PackFormatTest, RejectsFutureVersion) {
    auto p = tinyPack();
    p[8] = std::uint8_t(kFormatVersion + 1);
    fixHeaderCrc(p);
    EXPECT_EQ(rejectCode(p), ErrorCode::Version);
}

TEST(PackFormatTest, OldVersionSaysRebuild) {
    auto p = tinyPack();
    p[8] = 3;
    fixHeaderCrc(p);
    auto r = PackReader::fromBytes(p, "old.loapack");
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().code, ErrorCode::Version);
    EXPECT_NE(r.error().message.find("pack format v3"), std::string::npos);
    EXPECT_NE(r.error().message.find("rebuild the pack with loamap-pack"), std::string::npos);
}

TEST(PackFormatTest, TileSpansMustLieInsideThePacksLoas) {
    for (auto [loa, last] : {std::pair{1u, 0u}, std::pair{0u, 2u}}) {
        Manifest m = tinyManifest();
        m.tiles[1].loa = loa, m.tiles[1].lastLoa = last;
        auto r = PackReader::fromBytes(*serializePack(m, tinyBlobs()), "span");
        ASSERT_FALSE(r) << loa << ".." << last;
        EXPECT_NE(r.error().message.find("not a span"), std::string::npos);
    }
}

TEST(PackFormatTest, CorruptDeflatedManifestIsRejected) {
    // A manifest whose CRC matches but whose zlib stream is damaged (a writer bug or a forged
    // pack): the inflate check reports it, never a crash.
    auto p = tinyPack();
    std::uint64_t size = 0;
    std::memcpy(&size, p.data() + kHeaderManifestSizeOffset, 8);
    p[64 + size / 2] ^= 0x5A;
    const std::uint32_t c = crc32(p.data() + 64, size);
    std::memcpy(p.data() + kHeaderManifestCrcOffset, &c, 4);
    fixHeaderCrc(p);
    auto r = PackReader::fromBytes(p, "z");
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().code, ErrorCode::BadFormat);
}

TEST(PackFormatTest, RejectsOffsetsPastTheEnd) {
    auto p = tinyPack();
    const std::uint64_t huge = 1ull << 40;
    std::memcpy(p.data() + 32, &huge, 8); // manifest size
    fixHeaderCrc(p);
    EXPECT_EQ(rejectCode(p), ErrorCode::BadFormat);
}

TEST(PackFormatTest, RejectsManifestAndTileChecksumErrors) {
    auto p = tinyPack();
    p[64 + 20] ^= 0xFF; // inside the origin record
    EXPECT_EQ(rejectCode(p), ErrorCode::Checksum);

    auto q = tinyPack();
    q[q.size() - 1] ^= 0xFF; // last byte of the second tile blob
    auto r = PackReader::fromBytes(q, "q");
    ASSERT_TRUE(r); // the manifest is fine ...
    EXPECT_TRUE(r->tileBlob(0));
    auto bad = r->tileBlob(1); // ... the damaged tile alone is reported
    ASSERT_FALSE(bad);
    EXPECT_EQ(bad.error().code, ErrorCode::Checksum);
    EXPECT_NE(bad.error().message.find("tile 1"), std::string::npos);
}

TEST(PackFormatTest, SurvivesRandomBytesAndBitFlips) {
    std::mt19937 rng(1234);
    for (int i = 0; i < 300; ++i) {
        std::vector<std::uint8_t> junk(rng() % 400);
        for (auto &b : junk)
            b = std::uint8_t(rng());
        EXPECT_FALSE(PackReader::fromBytes(junk));
    }
    const auto p = tinyPack();
    for (std::size_t i = 0; i < p.size(); ++i) {
        auto q = p;
        q[i] ^= 0x5A;
        auto r = PackReader::fromBytes(q); // must not crash; may fail or report a bad tile
        if (r)
            for (std::size_t t = 0; t < r->manifest().tiles.size(); ++t)
                (void)r->tileBlob(t);
    }
}

TEST(PackFormatTest, RejectsFeatureWithLastLoaBeforeItsLoa) {
    Manifest m = tinyManifest();
    m.features[1].lastLoa = 0; // the block lives on LOA 1
    auto r = PackReader::fromBytes(*serializePack(m, tinyBlobs()));
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().code, ErrorCode::BadFormat);
}

TEST(PackFormatTest, OpenReportsMissingFile) {
    auto r = PackReader::open("/nonexistent/x.loapack");
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().code, ErrorCode::Io);
    EXPECT_NE(r.error().describe().find("/nonexistent/x.loapack"), std::string::npos);
}

TEST(PackFormatTest, FeatureSourcesRoundTripAndAreChecked) {
    Manifest m = tinyManifest();
    // An OSM-only pack has no FSRC section: its bytes are the golden ones above.
    EXPECT_EQ(serializePack(m, tinyBlobs())->size(), tinyPack().size());
    m.features[0].source = kFeatureSourceCityJson;
    m.features[0].lodTenths = 22;
    m.features[0].modelMesh = true;
    m.features[1].source = kFeatureSourceCityJson;
    auto r = PackReader::fromBytes(*serializePack(m, tinyBlobs()));
    ASSERT_TRUE(r) << r.error().describe();
    const auto &f = r->manifest().features;
    EXPECT_EQ(f[0].source, kFeatureSourceCityJson);
    EXPECT_EQ(f[0].lodTenths, 22);
    EXPECT_TRUE(f[0].modelMesh);
    EXPECT_EQ(f[1].source, kFeatureSourceCityJson);
    EXPECT_EQ(f[1].lodTenths, 0);
    EXPECT_FALSE(f[1].modelMesh);

    // The section's records, checked against the table.
    auto decode = [&](std::vector<std::uint8_t> bytes, std::uint32_t count) {
        std::vector<Feature> fs = m.features;
        return decodeFeatureSources(bytes, count, fs);
    };
    EXPECT_TRUE(decode({1, 1, 22, 1, 1, 1, 0, 0}, 2));
    EXPECT_FALSE(decode({3, 1, 22, 1}, 1)) << "no feature 3";
    EXPECT_FALSE(decode({2, 1, 0, 0, 0, 1, 0, 0}, 2)) << "ids must ascend";
    EXPECT_FALSE(decode({1, 7, 0, 0}, 1)) << "unknown source";
    EXPECT_FALSE(decode({1, 1, 0, 2}, 1)) << "unknown geometry";
    EXPECT_FALSE(decode({1, 1, 0}, 1)) << "truncated";
    EXPECT_FALSE(decode({1, 1, 0, 0, 9}, 1)) << "trailing bytes";
    EXPECT_FALSE(decode({1, 1, 0, 0}, 5)) << "count above the bytes";
}

TEST(PackFormatTest, EdgeSamplesRoundTripAndAreChecked) {
    Manifest m = tinyManifest();
    m.edgeWater.assign(8, 0);
    m.edgeWater[3] = 1;
    auto r = PackReader::fromBytes(*serializePack(m, tinyBlobs()));
    ASSERT_TRUE(r) << r.error().describe();
    EXPECT_EQ(r->manifest().edgeWater, m.edgeWater);
    m.edgeWater.assign(6, 0); // not a quarter per side
    EXPECT_FALSE(PackReader::fromBytes(*serializePack(m, tinyBlobs())));
    m.edgeWater.assign(8, 2); // neither land nor water
    EXPECT_FALSE(PackReader::fromBytes(*serializePack(m, tinyBlobs())));
}
