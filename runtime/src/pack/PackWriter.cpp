// SPDX-License-Identifier: MIT
#include "ContentColumns.h"
#include "FeatureColumns.h"
#include "LabelColumns.h"
#include "RoadColumns.h"

#include <loamap/Check.h>
#include <loamap/FileIo.h>
#include <loamap/pack/Bytes.h>
#include <loamap/pack/Compress.h>
#include <loamap/pack/PackWriter.h>

namespace loamap::pack {

namespace {

// Writes one section: header with count and payload size, then `writeRecords`.
template <typename F>
void section(ByteWriter &w, std::uint32_t id, std::size_t count, F &&writeRecords) {
    w.put<std::uint32_t>(id);
    w.put<std::uint32_t>(static_cast<std::uint32_t>(count));
    const std::size_t sizeAt = w.size();
    w.put<std::uint64_t>(0);
    const std::size_t start = w.size();
    writeRecords();
    w.patch<std::uint64_t>(sizeAt, static_cast<std::uint64_t>(w.size() - start));
}

template <typename T, std::size_t N> void putArray(ByteWriter &w, const std::array<T, N> &a) {
    for (T v : a)
        w.put<T>(v);
}

std::vector<std::uint8_t> serializeManifest(const Manifest &m) {
    ByteWriter w;
    section(w, kSectionOrigin, 1, [&] {
        w.put<double>(m.origin.latDeg);
        w.put<double>(m.origin.lonDeg);
        w.put<double>(m.origin.heightM);
        putArray(w, m.origin.boundsM);
    });
    section(w, kSectionLoas, m.loas.size(), [&] {
        for (const LoaInfo &l : m.loas) {
            w.put<std::uint32_t>(l.index);
            w.put<std::uint32_t>(l.itemCount);
            putArray(w, l.rangeM);
            w.put<std::uint32_t>(l.firstTile);
            w.put<std::uint32_t>(l.tileCount);
        }
    });
    section(w, kSectionTiles, m.tiles.size(), [&] {
        for (const TileEntry &t : m.tiles) {
            w.put<std::uint32_t>(t.loa);
            w.put<std::uint32_t>(t.level);
            w.put<std::uint32_t>(t.x);
            w.put<std::uint32_t>(t.y);
            putArray(w, t.boundsM);
            w.put<std::uint64_t>(t.offset);
            w.put<std::uint64_t>(t.size);
            w.put<std::uint32_t>(t.crc32);
            w.put<std::uint32_t>(t.triangleCount);
            w.put<std::uint32_t>(t.lastLoa);
            w.put<std::uint32_t>(0);
        }
    });
    std::string strings;
    section(w, kSectionFeatures, m.features.size(), [&] {
        const auto columns = encodeFeatureColumns(m.features, strings);
        w.putBytes(columns.data(), columns.size());
    });
    std::uint32_t sourceCount = 0;
    const auto sources = encodeFeatureSources(m.features, sourceCount);
    if (sourceCount > 0)
        section(w, kSectionFeatureSources, sourceCount,
                [&] { w.putBytes(sources.data(), sources.size()); });
    section(w, kSectionLandmarks, m.landmarks.size(), [&] {
        for (const Landmark &l : m.landmarks) {
            w.put<std::uint32_t>(l.featureId);
            w.put<std::uint32_t>(l.level);
            w.put<std::int64_t>(l.osmId);
            w.put<std::uint32_t>(static_cast<std::uint32_t>(strings.size()));
            w.put<std::uint32_t>(static_cast<std::uint32_t>(l.name.size()));
            strings += l.name;
            putArray(w, l.centroidM);
            w.put<float>(l.radiusM);
            w.put<float>(l.heightM);
            w.put<float>(l.weight);
            w.put<float>(l.dStartM);
            w.put<float>(l.dEndM);
            w.put<std::uint32_t>(0);
        }
    });
    section(w, kSectionStrings, strings.size(),
            [&] { w.putBytes(strings.data(), strings.size()); });
    if (!m.roads.empty())
        section(w, kSectionRoads, m.roads.roads.size(), [&] {
            const auto bytes = encodeRoadNetwork(m.roads);
            w.putBytes(bytes.data(), bytes.size());
        });
    if (!m.labels.empty()) {
        section(w, kSectionGlyphs, m.glyphs.glyphs.size(), [&] {
            const auto bytes = encodeGlyphAtlas(m.glyphs);
            w.putBytes(bytes.data(), bytes.size());
        });
        section(w, kSectionLabels, m.labels.size(), [&] {
            const auto bytes = encodeLabels(m.labels);
            w.putBytes(bytes.data(), bytes.size());
        });
        if (!m.pois.empty())
            section(w, kSectionPois, m.pois.size(), [&] {
                const auto bytes = encodePois(m.pois);
                w.putBytes(bytes.data(), bytes.size());
            });
    }
    if (!m.attribution.empty())
        section(w, kSectionAttribution, m.attribution.size(), [&] {
            const auto bytes = encodeAttribution(m.attribution);
            w.putBytes(bytes.data(), bytes.size());
        });
    if (!m.edgeWater.empty())
        section(w, kSectionEdge, m.edgeWater.size(),
                [&] { w.putBytes(m.edgeWater.data(), m.edgeWater.size()); });
    section(w, kSectionTerrain, m.terrain.present ? 1 : 0, [&] {
        if (!m.terrain.present) return;
        w.put<float>(m.terrain.minM);
        w.put<float>(m.terrain.maxM);
        putArray(w, m.terrain.boundsM);
        w.put<std::uint32_t>(m.terrain.tileCount);
        w.put<std::uint32_t>(0);
    });
    return std::move(w.bytes());
}

} // namespace

Result<std::vector<std::uint8_t>>
serializePack(Manifest m, const std::vector<std::vector<std::uint8_t>> &blobs) {
    if (blobs.size() != m.tiles.size())
        return fail(ErrorCode::InvalidArgument, "tile count and blob count differ");
    if (m.loas.size() > kMaxLoas || m.tiles.size() > kMaxTiles ||
        m.features.size() > kMaxFeatures || m.landmarks.size() > kMaxLandmarkRecords ||
        m.roads.roads.size() > kMaxRoads || m.roads.nodesM.size() > kMaxRoadNodes ||
        m.labels.size() > kMaxLabels || m.glyphs.glyphs.size() > kMaxAtlasGlyphs ||
        m.pois.size() > kMaxPois || m.attribution.size() > kMaxAttributionStrings)
        return fail(ErrorCode::InvalidArgument,
                    "pack exceeds a format limit (LOAs, tiles, features, landmarks, roads, labels, "
                    "POIs or attribution)");
    std::uint64_t offset = 0;
    for (std::size_t i = 0; i < blobs.size(); ++i) {
        m.tiles[i].offset = offset;
        m.tiles[i].size = blobs[i].size();
        m.tiles[i].crc32 = crc32(blobs[i].data(), blobs[i].size());
        offset += blobs[i].size();
    }
    const std::vector<std::uint8_t> plain = serializeManifest(m);
    const std::vector<std::uint8_t> manifest = compressBytes(plain);
    if (manifest.empty() || plain.size() > kMaxManifestBytes)
        return fail(ErrorCode::InvalidArgument, "manifest too large to compress");
    ByteWriter w;
    w.putBytes(kMagic, sizeof kMagic);
    // Each field lands at its Format.h offset (checked in debug builds).
    const auto at = [&w](std::size_t field) {
        LOAMAP_ASSERT(w.size() == field, "a pack header field off its Format.h offset");
        (void)w, (void)field; // used by the assert only
    };
    at(kHeaderVersionOffset);
    w.put<std::uint32_t>(kFormatVersion);
    at(kHeaderSizeOffset);
    w.put<std::uint32_t>(static_cast<std::uint32_t>(kHeaderSize));
    const std::uint64_t manifestOffset = kHeaderSize;
    const std::uint64_t blobsOffset = manifestOffset + manifest.size();
    at(kHeaderFileSizeOffset);
    w.put<std::uint64_t>(blobsOffset + offset); // file size
    at(kHeaderManifestOffset);
    w.put<std::uint64_t>(manifestOffset);
    at(kHeaderManifestSizeOffset);
    w.put<std::uint64_t>(manifest.size());
    at(kHeaderManifestCrcOffset);
    w.put<std::uint32_t>(crc32(manifest.data(), manifest.size()));
    at(kHeaderFlagsOffset);
    w.put<std::uint32_t>(kHeaderFlagManifestCompressed);
    at(kHeaderBlobOffset);
    w.put<std::uint64_t>(blobsOffset);
    at(kHeaderCrcOffset);
    w.put<std::uint32_t>(crc32(w.bytes().data(), w.size()));
    at(kHeaderPlainSizeOffset);
    w.put<std::uint32_t>(static_cast<std::uint32_t>(plain.size()));
    w.putBytes(manifest.data(), manifest.size());
    for (const auto &b : blobs)
        w.putBytes(b.data(), b.size());
    return std::move(w.bytes());
}

Result<void> writePack(const std::string &path, const Manifest &manifest,
                       const std::vector<std::vector<std::uint8_t>> &blobs) {
    auto bytes = serializePack(manifest, blobs);
    if (!bytes) {
        bytes.error().path = path;
        return tl::unexpected(bytes.error());
    }
    return writeFileAtomically(path, *bytes);
}

} // namespace loamap::pack
