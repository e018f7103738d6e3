// SPDX-License-Identifier: MIT
// loamap-inspect PACK [--json] [--features] [--labels] [--pois] [--roads] [--verify]
// [--extract DIR]:
// manifest summary, machine-readable manifest and feature list (docs/pack-format.md), full checksum
// + decode verification, .glb extraction (LOAMAP_prisms tiles extruded into plain glTF).
#include "PlainGlb.h"

#include <loamap/Args.h>
#include <loamap/Names.h>
#include <loamap/pack/Compress.h>
#include <loamap/pack/Format.h>
#include <loamap/pack/PackReader.h>
#include <loamap/pack/Quality.h>
#include <loamap/testing/Tiles.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>

using namespace loamap;

namespace {

std::string num(double v) {
    if (std::isinf(v)) return "null"; // JSON has no infinity: d_end of global landmarks
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

std::string str(const std::string &s) {
    std::string o = "\"";
    for (unsigned char c : s) {
        if (c == '"' || c == '\\')
            o += '\\', o += char(c);
        else if (c < 0x20) {
            char b[8];
            std::snprintf(b, sizeof b, "\\u%04x", c);
            o += b;
        } else
            o += char(c);
    }
    return o + "\"";
}

// Each manifest section's payload compressed on its own (the manifest is compressed as a
// whole, so this is what a section would cost alone): FourCC -> bytes. Empty when the file
// cannot be read again (it was read and checked once already).
std::map<std::uint32_t, std::size_t> sectionsAlone(const std::string &path) {
    std::ifstream in(path, std::ios::binary);
    const std::vector<std::uint8_t> file((std::istreambuf_iterator<char>(in)),
                                         std::istreambuf_iterator<char>());
    auto get = [&](std::size_t at, std::size_t n) {
        std::uint64_t v = 0;
        for (std::size_t k = 0; k < n && at + k < file.size(); ++k)
            v |= std::uint64_t(file[at + k]) << (8 * k);
        return v;
    };
    if (file.size() < pack::kHeaderSize) return {};
    const std::uint64_t at = get(pack::kHeaderManifestOffset, 8),
                        size = get(pack::kHeaderManifestSizeOffset, 8);
    if (at > file.size() || size > file.size() - at) return {};
    std::vector<std::uint8_t> plain(file.begin() + std::ptrdiff_t(at),
                                    file.begin() + std::ptrdiff_t(at + size));
    if (get(pack::kHeaderFlagsOffset, 4) & pack::kHeaderFlagManifestCompressed) {
        auto d = pack::decompressBytes(plain, std::size_t(get(pack::kHeaderPlainSizeOffset, 4)));
        if (!d) return {};
        plain = std::move(*d);
    }
    std::map<std::uint32_t, std::size_t> out;
    for (std::size_t p = 0; p + pack::kSectionHeaderSize <= plain.size();) {
        std::uint64_t id = 0, n = 0;
        for (int k = 0; k < 4; ++k)
            id |= std::uint64_t(plain[p + std::size_t(k)]) << (8 * k);
        for (int k = 0; k < 8; ++k)
            n |= std::uint64_t(plain[p + 8 + std::size_t(k)]) << (8 * k);
        p += pack::kSectionHeaderSize;
        if (n > plain.size() - p) break;
        out[std::uint32_t(id)] =
            pack::compressBytes(std::span(plain).subspan(p, std::size_t(n))).size();
        p += std::size_t(n);
    }
    return out;
}

void printJson(const pack::Manifest &m, const std::string &path,
               const std::vector<pack::LoaQuality> &quality) {
    std::printf("{\n  \"format_version\": %u,\n", pack::kFormatVersion);
    std::printf("  \"origin\": {\"lat\": %.9f, \"lon\": %.9f, \"height_m\": %s},\n",
                m.origin.latDeg, m.origin.lonDeg, num(m.origin.heightM).c_str());
    const auto &b = m.origin.boundsM;
    std::printf("  \"bounds_m\": [%s, %s, %s, %s],\n", num(b[0]).c_str(), num(b[1]).c_str(),
                num(b[2]).c_str(), num(b[3]).c_str());
    std::printf("  \"loas\": [");
    for (std::size_t i = 0; i < m.loas.size(); ++i) {
        const auto &l = m.loas[i];
        std::printf(
            "%s\n    {\"index\": %u, \"items\": %u, \"range_m\": [%s, %s, %s, %s], \"tiles\": %u}",
            i ? "," : "", l.index, l.itemCount, num(l.rangeM[0]).c_str(), num(l.rangeM[1]).c_str(),
            num(l.rangeM[2]).c_str(), num(l.rangeM[3]).c_str(), l.tileCount);
    }
    std::printf("\n  ],\n  \"features\": %zu,\n  \"landmarks\": [", m.features.size());
    for (std::size_t i = 0; i < m.landmarks.size(); ++i) {
        const auto &l = m.landmarks[i];
        std::printf(
            "%s\n    {\"id\": %u, \"osm_id\": %lld, \"name\": %s, \"height_m\": %s, \"weight\": "
            "%s, \"level\": %u, "
            "\"d_start_m\": %s, \"d_end_m\": %s, \"centroid_m\": [%s, %s], \"radius_m\": %s}",
            i ? "," : "", l.featureId, static_cast<long long>(std::llabs(l.osmId)),
            str(l.name).c_str(), num(l.heightM).c_str(), num(l.weight).c_str(), l.level,
            num(l.dStartM).c_str(), num(l.dEndM).c_str(), num(l.centroidM[0]).c_str(),
            num(l.centroidM[1]).c_str(), num(l.radiusM).c_str());
    }
    const pack::RoadSummary rs = pack::summarizeRoads(m.roads);
    std::printf("\n  ],\n  \"roads\": {\"count\": %zu, \"named\": %zu, \"junctions\": %zu, "
                "\"nodes\": %zu, \"length_m\": %s},",
                rs.roads, rs.named, rs.junctions, m.roads.nodesM.size(), num(rs.lengthM).c_str());
    std::printf("\n  \"pois\": %zu,\n  \"attribution\": [", m.pois.size());
    for (std::size_t i = 0; i < m.attribution.size(); ++i)
        std::printf("%s{\"text\": %s, \"on_map\": %s}", i ? ", " : "",
                    str(m.attribution[i].text).c_str(), m.attribution[i].onMap ? "true" : "false");
    // What each section costs: its decompressed bytes, and those compressed alone (the
    // manifest is stored compressed as a whole).
    std::printf("],\n  \"bytes\": {\"manifest_stored\": %llu, \"tiles\": %llu, \"sections\": {",
                static_cast<unsigned long long>(m.costs.manifestStored),
                static_cast<unsigned long long>(m.costs.tileBlobs));
    auto name = [](std::uint32_t id) {
        return std::string{char(id & 0xFF), char(id >> 8 & 0xFF), char(id >> 16 & 0xFF),
                           char(id >> 24 & 0xFF)};
    };
    for (std::size_t i = 0; i < m.costs.sections.size(); ++i)
        std::printf("%s\"%s\": %llu", i ? ", " : "", name(m.costs.sections[i].first).c_str(),
                    static_cast<unsigned long long>(m.costs.sections[i].second));
    std::printf("}, \"sections_compressed_alone\": {");
    const auto alone = sectionsAlone(path);
    for (auto it = alone.begin(); it != alone.end(); ++it)
        std::printf("%s\"%s\": %zu", it == alone.begin() ? "" : ", ", name(it->first).c_str(),
                    it->second);
    std::printf("}},\n  \"quality\": [");
    for (std::size_t k = 0; k < quality.size(); ++k) {
        const pack::LoaQuality &q = quality[k];
        std::printf("%s\n    {\"loa\": %u, \"blocks\": %u, \"volume_error\": %s, "
                    "\"hausdorff_mean_m\": %s, \"hausdorff_p95_m\": %s}",
                    k ? "," : "", q.loa, q.blocks, num(float(q.volumeError)).c_str(),
                    num(float(q.hausdorffMeanM)).c_str(), num(float(q.hausdorffP95M)).c_str());
    }
    std::printf("],\n  \"terrain\": ");
    if (!m.terrain.present)
        std::printf("null\n}\n");
    else {
        const auto &t = m.terrain;
        std::printf(
            "{\"tiles\": %u, \"min_m\": %s, \"max_m\": %s, \"bounds_m\": [%s, %s, %s, %s]}\n}\n",
            t.tileCount, num(t.minM).c_str(), num(t.maxM).c_str(), num(t.boundsM[0]).c_str(),
            num(t.boundsM[1]).c_str(), num(t.boundsM[2]).c_str(), num(t.boundsM[3]).c_str());
    }
}

// A 3D model's LoD from tenths: 22 -> "2.2", 20 -> "2".
std::string lodName(std::uint8_t tenths) {
    char text[8];
    if (tenths % 10)
        std::snprintf(text, sizeof text, "%u.%u", unsigned(tenths / 10), unsigned(tenths % 10));
    else
        std::snprintf(text, sizeof text, "%u", unsigned(tenths / 10));
    return text;
}

// One object per feature: the id the runtime and the id buffer use, its source and extent;
// `source` (osm, cityjson), the 3D model's `lod` and whether it is drawn as the model's own
// mesh or extruded (`geometry`) from the FSRC section.
void printFeatures(const pack::Manifest &m) {
    std::printf("[");
    for (std::size_t i = 0; i < m.features.size(); ++i) {
        const pack::Feature &f = m.features[i];
        const auto &b = f.boundsM;
        std::printf("%s\n  {\"id\": %u, \"osm_id\": %lld, \"kind\": \"%s\", \"loa\": %u, "
                    "\"last_loa\": %u, \"centroid_m\": [%s, %s], \"bbox_m\": [%s, %s, %s, %s], "
                    "\"height_m\": %s, \"name\": %s, \"source\": \"%s\", \"lod\": %s, "
                    "\"geometry\": \"%s\"}",
                    i ? "," : "", f.id, static_cast<long long>(f.osmId),
                    std::string(featureKindName(f)).c_str(), f.loa, f.lastLoa,
                    num(0.5 * (b[0] + b[2])).c_str(), num(0.5 * (b[1] + b[3])).c_str(),
                    num(b[0]).c_str(), num(b[1]).c_str(), num(b[2]).c_str(), num(b[3]).c_str(),
                    num(f.heightM).c_str(), str(f.name).c_str(),
                    f.source == pack::kFeatureSourceCityJson  ? "cityjson"
                    : f.source == pack::kFeatureSourceOsmNode ? "osm_node"
                                                              : "osm",
                    f.lodTenths ? str(lodName(f.lodTenths)).c_str() : "null",
                    f.modelMesh ? "model" : "extruded");
    }
    std::printf("\n]\n");
}

// One object per label candidate: its text, kind, rank, feature and where it is anchored.
void printLabels(const pack::Manifest &m) {
    std::printf("[");
    for (std::size_t i = 0; i < m.labels.size(); ++i) {
        const pack::Label &l = m.labels[i];
        const auto p = l.pointsM.empty() ? std::array<float, 3>{} : l.pointsM.front();
        std::printf("%s\n  {\"text\": %s, \"kind\": \"%s\", \"rank\": %u, \"feature\": %s, "
                    "\"glyphs\": %zu, \"points\": %zu, \"first_point_m\": [%s, %s, %s]}",
                    i ? "," : "", str(l.text).c_str(), std::string(nameOf(l.kind)).c_str(), l.rank,
                    l.featureId == pack::kNoLabelFeature ? "null"
                                                         : std::to_string(l.featureId).c_str(),
                    l.glyphs.size(), l.pointsM.size(), num(p[0]).c_str(), num(p[1]).c_str(),
                    num(p[2]).c_str());
    }
    std::printf("\n]\n");
}

// One object per point of interest: its id (index in the POI table, as the runtime reports it),
// the OSM element, category, name, point and rank.
void printPois(const pack::Manifest &m) {
    static constexpr const char *kTypes[] = {"node", "way", "relation"};
    std::printf("[");
    for (std::size_t i = 0; i < m.pois.size(); ++i) {
        const pack::Poi &p = m.pois[i];
        const pack::Label &l = m.labels[p.label];
        const auto pt = l.pointsM.front();
        std::printf("%s\n  {\"id\": %zu, \"osm_id\": %lld, \"osm_type\": \"%s\", \"category\": "
                    "\"%s\", \"name\": %s, \"point_m\": [%s, %s, %s], \"rank\": %u}",
                    i ? "," : "", i, static_cast<long long>(p.osmId),
                    kTypes[std::size_t(p.osmType)],
                    std::string(pack::poiCategoryName(p.category)).c_str(), str(l.text).c_str(),
                    num(pt[0]).c_str(), num(pt[1]).c_str(), num(pt[2]).c_str(), l.rank);
    }
    std::printf("\n]\n");
}

// The road network, one object per road: its index, class (highway weight 0..5), name (else
// ref), the LOAs that draw it (null: none) and its points (pack metres).
void printRoads(const pack::Manifest &m) {
    std::printf("[");
    for (std::size_t i = 0; i < m.roads.roads.size(); ++i) {
        const pack::NetworkRoad &r = m.roads.roads[i];
        char loas[32] = "null";
        if (r.firstLoa != pack::kRoadNotDrawn)
            std::snprintf(loas, sizeof loas, "[%u, %u]", r.firstLoa, r.lastLoa);
        std::printf("%s\n  {\"id\": %zu, \"osm_id\": %lld, \"class\": %u, \"name\": %s, "
                    "\"loas\": %s, \"points_m\": [",
                    i ? "," : "", i, static_cast<long long>(r.osmId), r.roadClass,
                    str(r.name.empty() ? r.ref : r.name).c_str(), loas);
        for (std::size_t k = 0; k < r.nodes.size(); ++k) {
            const auto &p = m.roads.nodesM[r.nodes[k]];
            std::printf("%s[%s, %s]", k ? ", " : "", num(p[0]).c_str(), num(p[1]).c_str());
        }
        std::printf("]}");
    }
    std::printf("\n]\n");
}

Result<int> run(int argc, char **argv) {
    auto args = tools::Args::parse(
        argc, argv, {"extract"}, {"json", "features", "labels", "pois", "roads", "verify", "help"});
    if (!args) return tl::unexpected(args.error());
    if (args->has("help") || args->positionals().size() != 1) {
        std::fputs("usage: loamap-inspect PACK [--json] [--features] [--labels] [--pois] "
                   "[--roads] [--verify] [--extract DIR]\n",
                   args->has("help") ? stdout : stderr);
        return args->has("help") ? 0 : 2;
    }
    auto reader = pack::PackReader::open(args->positionals()[0]);
    if (!reader) return tl::unexpected(reader.error());
    const pack::Manifest &m = reader->manifest();
    int problems = 0;
    if (args->has("verify") || args->has("extract")) {
        std::filesystem::path dir;
        if (auto d = args->get("extract")) {
            dir = *d;
            std::error_code ec;
            std::filesystem::create_directories(dir, ec);
            if (ec) return fail(ErrorCode::Io, "cannot create directory: " + ec.message(), *d);
        }
        for (std::size_t i = 0; i < m.tiles.size(); ++i) {
            auto blob = reader->tileBlob(i);
            if (!blob) {
                std::fprintf(stderr, "loamap-inspect: %s\n", blob.error().describe().c_str());
                ++problems;
                continue;
            }
            if (args->has("verify")) {
                auto tile = testing::decodeTile(*blob);
                if (!tile) {
                    std::fprintf(stderr, "loamap-inspect: tile %zu: %s\n", i,
                                 tile.error().message.c_str());
                    ++problems;
                } else if (tile->indices.size() / 3 != m.tiles[i].triangleCount) {
                    std::fprintf(stderr, "loamap-inspect: tile %zu: %zu triangles, index says %u\n",
                                 i, tile->indices.size() / 3, m.tiles[i].triangleCount);
                    ++problems;
                }
            }
            if (!dir.empty()) {
                const auto &t = m.tiles[i];
                char name[96];
                if (t.loa == pack::kTerrainLoa)
                    std::snprintf(name, sizeof name, "terrain_L%u_%u_%u.glb", t.level, t.x, t.y);
                else
                    std::snprintf(name, sizeof name, "loa%u-%u_L%u_%u_%u.glb", t.loa, t.lastLoa,
                                  t.level, t.x, t.y);
                std::vector<std::uint8_t> plain;
                if (testing::isPrismTile(*blob)) {
                    auto tile = testing::decodeTile(*blob);
                    if (!tile) {
                        std::fprintf(stderr, "loamap-inspect: tile %zu: %s\n", i,
                                     tile.error().message.c_str());
                        ++problems;
                        continue;
                    }
                    plain = tools::plainGlb(*tile);
                }
                const std::span<const std::uint8_t> bytes = plain.empty() ? *blob : plain;
                std::ofstream out(dir / name, std::ios::binary);
                out.write(reinterpret_cast<const char *>(bytes.data()),
                          static_cast<std::streamsize>(bytes.size()));
                if (!out) return fail(ErrorCode::Io, "cannot write", (dir / name).string());
            }
        }
    }
    if (args->has("features")) {
        printFeatures(m);
    } else if (args->has("labels")) {
        printLabels(m);
    } else if (args->has("pois")) {
        printPois(m);
    } else if (args->has("roads")) {
        printRoads(m);
    } else if (args->has("json")) {
        auto quality = pack::measureQuality(*reader);
        if (!quality) return tl::unexpected(quality.error());
        printJson(m, args->positionals()[0], *quality);
    } else {
        std::printf("%s: loamap pack v%u, origin %.6f, %.6f\n", reader->path().c_str(),
                    pack::kFormatVersion, m.origin.latDeg, m.origin.lonDeg);
        for (const auto &l : m.loas)
            std::printf("  LOA%u: %u items, %u tiles, range %.0f/%.0f/%.0f/%.0f m\n", l.index,
                        l.itemCount, l.tileCount, l.rangeM[0], l.rangeM[1], l.rangeM[2],
                        l.rangeM[3]);
        std::printf("  %zu features, %zu landmarks, %zu tiles, terrain %s\n", m.features.size(),
                    m.landmarks.size(), m.tiles.size(), m.terrain.present ? "yes" : "no");
        const pack::RoadSummary rs = pack::summarizeRoads(m.roads);
        std::printf("  road network: %zu roads (%zu named), %zu junctions, %.1f km\n", rs.roads,
                    rs.named, rs.junctions, rs.lengthM / 1000.0);
        std::printf("  %zu points of interest, %zu labels\n", m.pois.size(), m.labels.size());
        for (const pack::Notice &n : m.attribution)
            std::printf("  attribution: %s%s\n", n.text.c_str(),
                        n.onMap ? "" : " (not on the map)");
    }
    if (args->has("verify")) {
        std::fprintf(stderr, "loamap-inspect: verified %zu tiles, %d problem(s)\n", m.tiles.size(),
                     problems);
    }
    return problems ? 1 : 0;
}

} // namespace

int main(int argc, char **argv) { return tools::runTool("loamap-inspect", run, argc, argv); }
