// SPDX-License-Identifier: MIT
#include "ContentColumns.h"
#include "FeatureColumns.h"
#include "LabelColumns.h"
#include "PackStorage.h"
#include "RoadColumns.h"

#include <loamap/pack/Bytes.h>
#include <loamap/pack/Compress.h>
#include <loamap/pack/PackReader.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <fcntl.h>
#include <future>
#include <map>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

namespace loamap::pack {

PackReader::PackReader(std::unique_ptr<Storage> storage, Manifest manifest, std::string path)
    : mStorage(std::move(storage)), mManifest(std::move(manifest)), mPath(std::move(path)) {}
PackReader::PackReader(PackReader &&) noexcept = default;
PackReader &PackReader::operator=(PackReader &&) noexcept = default;
PackReader::~PackReader() = default;

Result<PackReader> PackReader::open(const std::string &path) {
    int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0)
        return fail(ErrorCode::Io, std::string("cannot open: ") + std::strerror(errno), path);
    struct stat st {};
    if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        ::close(fd);
        return fail(ErrorCode::Io, "not a regular file", path);
    }
    auto r = openFd(fd, 0, static_cast<std::uint64_t>(st.st_size), path);
    ::close(fd);
    return r;
}

Result<PackReader> PackReader::openFd(int fd, std::uint64_t offset, std::uint64_t length,
                                      std::string name) {
    struct stat st {};
    if (fd < 0 || fstat(fd, &st) != 0 || !S_ISREG(st.st_mode))
        return fail(ErrorCode::Io, "not an open regular file", name);
    const auto fileSize = static_cast<std::uint64_t>(st.st_size);
    if (offset > fileSize || length > fileSize - offset)
        return fail(ErrorCode::Io,
                    "range " + std::to_string(offset) + "+" + std::to_string(length) +
                        " is outside the file (" + std::to_string(fileSize) + " bytes)",
                    name);
    auto storage = std::make_unique<Storage>();
    const auto size = static_cast<std::size_t>(length);
    if (size > 0) {
        // mmap wants a page-aligned file offset: map from the page holding the pack's start.
        const auto page = static_cast<std::uint64_t>(sysconf(_SC_PAGESIZE));
        const std::uint64_t base = offset / page * page;
        const auto delta = static_cast<std::size_t>(offset - base);
        void *p = mmap(nullptr, size + delta, PROT_READ, MAP_PRIVATE, fd, static_cast<off_t>(base));
        if (p == MAP_FAILED) {
            // Fall back to reading (some file systems cannot map).
            storage->owned.resize(size);
            std::size_t got = 0;
            while (got < size) {
                ssize_t n = ::pread(fd, storage->owned.data() + got, size - got,
                                    static_cast<off_t>(offset + got));
                if (n <= 0) break;
                got += static_cast<std::size_t>(n);
            }
            storage->owned.resize(got);
        } else {
            storage->mapped = p;
            storage->mappedSize = size + delta;
            storage->offset = delta;
            storage->length = size;
        }
    }
    return parse(std::move(storage), std::move(name));
}

Result<PackReader> PackReader::fromBytes(std::vector<std::uint8_t> bytes, std::string name) {
    auto storage = std::make_unique<Storage>();
    storage->owned = std::move(bytes);
    return parse(std::move(storage), std::move(name));
}

namespace {

struct SectionView {
    std::uint32_t count = 0;
    std::span<const std::uint8_t> payload;
};

template <typename T, std::size_t N> std::array<T, N> getArray(ByteCursor &c) {
    std::array<T, N> a{};
    for (T &v : a)
        v = c.get<T>();
    return a;
}

bool finite(std::span<const float> values) {
    return std::all_of(values.begin(), values.end(), [](float v) { return std::isfinite(v); });
}

std::string sectionName(std::uint32_t id) {
    std::string s(4, ' ');
    for (int i = 0; i < 4; ++i) {
        char ch = static_cast<char>((id >> (8 * i)) & 0xFF);
        s[i] = (ch >= 32 && ch < 127) ? ch : '?';
    }
    return s;
}

} // namespace

Result<PackReader> PackReader::parse(std::unique_ptr<Storage> storage, std::string path) {
    const std::span<const std::uint8_t> file = storage->bytes();
    auto bad = [&](ErrorCode code, std::string msg) { return fail(code, std::move(msg), path); };

    if (file.size() < kHeaderSize) {
        if (file.size() >= sizeof kMagic && std::memcmp(file.data(), kMagic, sizeof kMagic) != 0)
            return bad(ErrorCode::BadFormat, "not a loamap pack (bad magic)");
        return bad(ErrorCode::Truncated, "file is " + std::to_string(file.size()) +
                                             " bytes, shorter than the 64-byte header");
    }
    if (std::memcmp(file.data(), kMagic, sizeof kMagic) != 0)
        return bad(ErrorCode::BadFormat, "not a loamap pack (bad magic)");
    ByteCursor h(file.first(kHeaderSize));
    h.take(sizeof kMagic);
    const auto version = h.get<std::uint32_t>();
    const auto headerSize = h.get<std::uint32_t>();
    const auto fileSize = h.get<std::uint64_t>();
    const auto manifestOffset = h.get<std::uint64_t>();
    const auto manifestSize = h.get<std::uint64_t>();
    const auto manifestCrc = h.get<std::uint32_t>();
    const auto flags = h.get<std::uint32_t>();
    const auto blobsOffset = h.get<std::uint64_t>();
    const auto headerCrc = h.get<std::uint32_t>();
    const auto plainSize = h.get<std::uint32_t>();
    if (version != kFormatVersion)
        return bad(ErrorCode::Version,
                   "pack format v" + std::to_string(version) + ", this build reads v" +
                       std::to_string(kFormatVersion) +
                       (version < kFormatVersion ? ": rebuild the pack with loamap-pack" : ""));
    if (headerSize != kHeaderSize) return bad(ErrorCode::BadFormat, "unexpected header size");
    if (crc32(file.data(), kHeaderCrcOffset) != headerCrc)
        return bad(ErrorCode::Checksum, "header checksum mismatch");
    if (fileSize > storage->size())
        return bad(ErrorCode::Truncated, "file is " + std::to_string(storage->size()) +
                                             " bytes, header says " + std::to_string(fileSize));
    if (fileSize < storage->size())
        return bad(ErrorCode::BadFormat, "trailing bytes after the declared end");
    if (manifestOffset < kHeaderSize || manifestOffset > fileSize ||
        manifestSize > fileSize - manifestOffset || manifestSize > kMaxManifestBytes)
        return bad(ErrorCode::BadFormat, "manifest range lies outside the file");
    if (manifestOffset + manifestSize > file.size()) // a streamed pack read too little
        return bad(ErrorCode::Truncated, "the manifest was not read whole");
    if (blobsOffset < manifestOffset + manifestSize || blobsOffset > fileSize)
        return bad(ErrorCode::BadFormat, "blob area offset lies outside the file");
    const auto storedManifest = file.subspan(manifestOffset, manifestSize);
    if (crc32(storedManifest.data(), storedManifest.size()) != manifestCrc)
        return bad(ErrorCode::Checksum, "manifest checksum mismatch");
    if (flags & ~kHeaderFlagManifestCompressed)
        return bad(ErrorCode::BadFormat, "unknown header flags");
    std::vector<std::uint8_t> plain;
    if (flags & kHeaderFlagManifestCompressed) {
        if (plainSize > kMaxManifestBytes)
            return bad(ErrorCode::BadFormat, "decompressed manifest size above the format limit");
        auto z = decompressBytes(storedManifest, plainSize);
        if (!z) return bad(ErrorCode::BadFormat, "manifest: " + z.error().message);
        plain = std::move(*z);
    }
    const std::span<const std::uint8_t> manifestBytes = (flags & kHeaderFlagManifestCompressed)
                                                            ? std::span<const std::uint8_t>(plain)
                                                            : storedManifest;

    // Sections.
    const std::map<std::uint32_t, std::size_t> recordSizes = {
        {kSectionOrigin, kOriginRecordSize},
        {kSectionLoas, kLoaRecordSize},
        {kSectionTiles, kTileRecordSize},
        {kSectionFeatures, 0},
        {kSectionFeatureSources, 0},
        {kSectionLandmarks, kLandmarkRecordSize},
        {kSectionStrings, 1},
        {kSectionTerrain, kTerrainRecordSize},
        {kSectionRoads, 0},
        {kSectionLabels, 0},
        {kSectionGlyphs, 0},
        {kSectionPois, 0},
        {kSectionAttribution, 0},
        {kSectionEdge, 1}};
    const std::map<std::uint32_t, std::uint32_t> maxCounts = {
        {kSectionOrigin, 1},
        {kSectionLoas, kMaxLoas},
        {kSectionTiles, kMaxTiles},
        {kSectionFeatures, kMaxFeatures},
        {kSectionFeatureSources, kMaxFeatures},
        {kSectionLandmarks, kMaxLandmarkRecords},
        {kSectionStrings, 0xFFFFFFFFu},
        {kSectionTerrain, 1},
        {kSectionRoads, kMaxRoads},
        {kSectionLabels, kMaxLabels},
        {kSectionGlyphs, kMaxAtlasGlyphs},
        {kSectionPois, kMaxPois},
        {kSectionAttribution, kMaxAttributionStrings},
        {kSectionEdge, kMaxEdgeSamples}};
    std::map<std::uint32_t, SectionView> sections;
    std::vector<std::pair<std::uint32_t, std::uint64_t>> sectionCosts;
    ByteCursor c(manifestBytes);
    while (c.remaining() > 0) {
        if (c.remaining() < kSectionHeaderSize)
            return bad(ErrorCode::Truncated, "manifest ends inside a section header");
        const auto id = c.get<std::uint32_t>();
        const auto count = c.get<std::uint32_t>();
        const auto size = c.get<std::uint64_t>();
        if (size > c.remaining())
            return bad(ErrorCode::Truncated,
                       "section " + sectionName(id) + " runs past the manifest");
        auto payload = c.take(static_cast<std::size_t>(size));
        auto rs = recordSizes.find(id);
        if (rs == recordSizes.end()) continue; // unknown section: skip
        if (count > maxCounts.at(id))
            return bad(ErrorCode::BadFormat, "section " + sectionName(id) + " has " +
                                                 std::to_string(count) +
                                                 " records, above the format limit");
        if (rs->second != 0 && static_cast<std::uint64_t>(count) * rs->second != size)
            return bad(ErrorCode::BadFormat,
                       "section " + sectionName(id) + " size does not match its record count");
        sectionCosts.emplace_back(id, size);
        if (!sections.emplace(id, SectionView{count, payload}).second)
            return bad(ErrorCode::BadFormat, "section " + sectionName(id) + " appears twice");
    }
    for (std::uint32_t required : {kSectionOrigin, kSectionLoas, kSectionTiles, kSectionFeatures,
                                   kSectionLandmarks, kSectionStrings})
        if (!sections.count(required))
            return bad(ErrorCode::BadFormat, "manifest lacks section " + sectionName(required));
    if (sections[kSectionOrigin].count != 1)
        return bad(ErrorCode::BadFormat, "origin section must hold one record");

    Manifest m;
    {
        ByteCursor s(sections[kSectionOrigin].payload);
        m.origin.latDeg = s.get<double>();
        m.origin.lonDeg = s.get<double>();
        m.origin.heightM = s.get<double>();
        m.origin.boundsM = getArray<double, 4>(s);
        if (!std::isfinite(m.origin.latDeg) || std::fabs(m.origin.latDeg) > 90.0 ||
            !std::isfinite(m.origin.lonDeg) || std::fabs(m.origin.lonDeg) > 180.0)
            return bad(ErrorCode::BadFormat, "origin latitude/longitude out of range");
    }
    {
        const SectionView &v = sections[kSectionTiles];
        ByteCursor s(v.payload);
        m.tiles.resize(v.count);
        for (TileEntry &t : m.tiles) {
            t.loa = s.get<std::uint32_t>();
            t.level = s.get<std::uint32_t>();
            t.x = s.get<std::uint32_t>();
            t.y = s.get<std::uint32_t>();
            t.boundsM = getArray<float, 6>(s);
            t.offset = s.get<std::uint64_t>();
            t.size = s.get<std::uint64_t>();
            t.crc32 = s.get<std::uint32_t>();
            t.triangleCount = s.get<std::uint32_t>();
            t.lastLoa = s.get<std::uint32_t>();
            s.get<std::uint32_t>(); // reserved
            const std::uint64_t area = fileSize - blobsOffset;
            if (t.offset > area || t.size > area - t.offset)
                return bad(ErrorCode::BadFormat, "tile blob range lies outside the file");
            if (!finite(t.boundsM)) return bad(ErrorCode::BadFormat, "tile bounds are not finite");
        }
    }
    {
        const SectionView &v = sections[kSectionLoas];
        ByteCursor s(v.payload);
        m.loas.resize(v.count);
        for (LoaInfo &l : m.loas) {
            l.index = s.get<std::uint32_t>();
            l.itemCount = s.get<std::uint32_t>();
            l.rangeM = getArray<float, 4>(s);
            l.firstTile = s.get<std::uint32_t>();
            l.tileCount = s.get<std::uint32_t>();
            if (l.firstTile > m.tiles.size() || l.tileCount > m.tiles.size() - l.firstTile)
                return bad(ErrorCode::BadFormat,
                           "LOA " + std::to_string(l.index) + " tile range out of bounds");
            const auto &r = l.rangeM;
            if (std::isnan(r[0]) || std::isnan(r[1]) || std::isnan(r[2]) || std::isnan(r[3]) ||
                !(r[0] <= r[1] && r[1] <= r[2] && r[2] <= r[3]))
                return bad(ErrorCode::BadFormat,
                           "LOA " + std::to_string(l.index) + " validity range is not ordered");
        }
        for (const TileEntry &t : m.tiles)
            if ((t.loa != kTerrainLoa || t.lastLoa != kTerrainLoa) &&
                (t.loa >= m.loas.size() || t.lastLoa >= m.loas.size() || t.lastLoa < t.loa))
                return bad(ErrorCode::BadFormat, "tile refers to LOAs " + std::to_string(t.loa) +
                                                     ".." + std::to_string(t.lastLoa) +
                                                     ", not a span of the pack's LOAs");
    }
    const SectionView &strings = sections[kSectionStrings];
    {
        const SectionView &v = sections[kSectionLandmarks];
        ByteCursor s(v.payload);
        m.landmarks.resize(v.count);
        for (Landmark &l : m.landmarks) {
            l.featureId = s.get<std::uint32_t>();
            l.level = s.get<std::uint32_t>();
            l.osmId = s.get<std::int64_t>();
            const auto nameOffset = s.get<std::uint32_t>();
            const auto nameLength = s.get<std::uint32_t>();
            if (nameOffset > strings.payload.size() ||
                nameLength > strings.payload.size() - nameOffset)
                return bad(ErrorCode::BadFormat, "landmark name lies outside the string section");
            l.name.assign(reinterpret_cast<const char *>(strings.payload.data()) + nameOffset,
                          nameLength);
            l.centroidM = getArray<float, 2>(s);
            l.radiusM = s.get<float>();
            l.heightM = s.get<float>();
            l.weight = s.get<float>();
            l.dStartM = s.get<float>();
            l.dEndM = s.get<float>();
            s.get<std::uint32_t>();
            if (!finite(l.centroidM) || !std::isfinite(l.radiusM) || !std::isfinite(l.heightM) ||
                std::isnan(l.dStartM) || std::isnan(l.dEndM) || !(l.dStartM <= l.dEndM))
                return bad(ErrorCode::BadFormat, "landmark record has invalid numbers");
        }
    }
    {
        const SectionView &v = sections[kSectionFeatures];
        auto features = decodeFeatureColumns(v.payload, v.count, strings.payload);
        if (!features) return bad(features.error().code, features.error().message);
        m.features = std::move(*features);
        std::uint32_t previous = 0;
        for (Feature &f : m.features) {
            if (f.id == 0 || f.id <= previous || f.id >= kMaxFeatures)
                return bad(ErrorCode::BadFormat,
                           "feature ids must be unique, ascending and 1..2^24-1");
            previous = f.id;
            if (f.loa >= std::max<std::size_t>(m.loas.size(), 1) || f.lastLoa < f.loa ||
                f.lastLoa >= std::max<std::size_t>(m.loas.size(), 1))
                return bad(ErrorCode::BadFormat,
                           "feature " + std::to_string(f.id) + " refers to a missing LOA");
            if (f.landmarkIndex != kNoLandmark && f.landmarkIndex >= m.landmarks.size())
                return bad(ErrorCode::BadFormat,
                           "feature " + std::to_string(f.id) + " refers to a missing landmark");
            if (!finite(f.boundsM) || !std::isfinite(f.baseM) || !std::isfinite(f.heightM) ||
                !std::isfinite(f.sigmaM))
                return bad(ErrorCode::BadFormat,
                           "feature " + std::to_string(f.id) + " has non-finite numbers");
        }
        if (auto it = sections.find(kSectionFeatureSources); it != sections.end())
            if (auto ok = decodeFeatureSources(it->second.payload, it->second.count, m.features);
                !ok)
                return bad(ok.error().code, ok.error().message);
    }
    if (auto it = sections.find(kSectionTerrain); it != sections.end() && it->second.count == 1) {
        ByteCursor s(it->second.payload);
        m.terrain.present = true;
        m.terrain.minM = s.get<float>();
        m.terrain.maxM = s.get<float>();
        m.terrain.boundsM = getArray<float, 4>(s);
        m.terrain.tileCount = s.get<std::uint32_t>();
    }
    if (auto it = sections.find(kSectionRoads); it != sections.end()) {
        auto roads = decodeRoadNetwork(it->second.payload, it->second.count);
        if (!roads) return bad(roads.error().code, roads.error().message);
        for (const NetworkRoad &r : roads->roads)
            if (r.firstLoa != kRoadNotDrawn &&
                (r.firstLoa > r.lastLoa || r.lastLoa >= m.loas.size()))
                return bad(ErrorCode::BadFormat, "road network: a road's LOAs are out of range");
        m.roads = std::move(*roads);
    }
    if (auto it = sections.find(kSectionGlyphs); it != sections.end()) {
        auto atlas = decodeGlyphAtlas(it->second.payload, it->second.count);
        if (!atlas) return bad(atlas.error().code, atlas.error().message);
        m.glyphs = std::move(*atlas);
    }
    if (auto it = sections.find(kSectionLabels); it != sections.end()) {
        auto labels =
            decodeLabels(it->second.payload, it->second.count, m.glyphs.glyphs.size(), m.roads);
        if (!labels) return bad(labels.error().code, labels.error().message);
        for (const Label &l : *labels)
            if (l.featureId != kNoLabelFeature &&
                (m.features.empty() || l.featureId > m.features.back().id))
                return bad(ErrorCode::BadFormat, "labels: a label's feature is not in the pack");
        m.labels = std::move(*labels);
    }
    if (auto it = sections.find(kSectionPois); it != sections.end()) {
        auto pois =
            decodePois(it->second.payload, it->second.count, m.labels, m.glyphs.glyphs.size());
        if (!pois) return bad(pois.error().code, pois.error().message);
        m.pois = std::move(*pois);
    }
    if (auto it = sections.find(kSectionAttribution); it != sections.end()) {
        auto notices = decodeAttribution(it->second.payload, it->second.count);
        if (!notices) return bad(notices.error().code, notices.error().message);
        m.attribution = std::move(*notices);
    }
    if (auto it = sections.find(kSectionEdge); it != sections.end()) {
        const auto &e = it->second;
        if (e.count < 4 || e.count % 4 != 0)
            return bad(ErrorCode::BadFormat, "edge: sample count is not a multiple of 4");
        m.edgeWater.assign(e.payload.begin(), e.payload.end());
        for (std::uint8_t v : m.edgeWater)
            if (v > 1) return bad(ErrorCode::BadFormat, "edge: a sample is neither land nor water");
    }
    m.costs.sections = std::move(sectionCosts);
    m.costs.manifestStored = storedManifest.size();
    for (const TileEntry &t : m.tiles)
        m.costs.tileBlobs += t.size;
    return PackReader(std::move(storage), std::move(m), std::move(path));
}

Result<std::span<const std::uint8_t>> PackReader::tileBlob(std::size_t index) const {
    if (index >= mManifest.tiles.size())
        return fail(ErrorCode::InvalidArgument,
                    "tile index " + std::to_string(index) + " out of range", mPath);
    if (mStorage->source)
        return fail(ErrorCode::Unsupported, "a streamed pack's tiles come through fetchTile",
                    mPath);
    const TileEntry &t = mManifest.tiles[index];
    const auto file = mStorage->bytes();
    std::uint64_t blobsOffset = 0;
    std::memcpy(&blobsOffset, file.data() + kHeaderBlobOffset,
                sizeof blobsOffset); // validated in parse()
    auto blob = file.subspan(static_cast<std::size_t>(blobsOffset + t.offset),
                             static_cast<std::size_t>(t.size));
    if (crc32(blob.data(), blob.size()) != t.crc32)
        return fail(ErrorCode::Checksum,
                    "tile " + std::to_string(index) + " (LOA " + std::to_string(t.loa) +
                        ") checksum mismatch",
                    mPath);
    return blob;
}

} // namespace loamap::pack
