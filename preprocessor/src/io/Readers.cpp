// SPDX-License-Identifier: MIT
#include "Readers.h"

#include "io/CityJsonReader.h"
#include "io/LocalFrame.h"
#include "io/OsmReader.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <fstream>
#include <vector>

namespace loamap::prep {

namespace {

bool contains(std::span<const std::uint8_t> head, std::string_view what) {
    return std::search(head.begin(), head.end(), what.begin(), what.end()) != head.end();
}

bool endsWith(std::string_view s, std::string_view suffix) {
    return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

// OSM PBF: a 4-byte header length, then a BlobHeader whose type is "OSMHeader". OSM XML: an
// XML document (after an optional BOM) with an <osm element early on. libosmium also reads
// bzip2/gzip XML, which only the extension names.
bool sniffPbf(std::span<const std::uint8_t> head, std::string_view) {
    return head.size() >= 16 &&
           contains(head.first(std::min<std::size_t>(head.size(), 32)), "OSMHeader");
}

bool sniffCompressedXml(std::span<const std::uint8_t>, std::string_view path) {
    return endsWith(path, ".osm.bz2") || endsWith(path, ".osm.gz");
}

// The first byte after an optional UTF-8 BOM and white space.
std::size_t textStart(std::span<const std::uint8_t> head) {
    std::size_t at = 0;
    if (head.size() >= 3 && head[0] == 0xEF && head[1] == 0xBB && head[2] == 0xBF) at = 3;
    while (at < head.size() &&
           (head[at] == ' ' || head[at] == '\t' || head[at] == '\r' || head[at] == '\n'))
        ++at;
    return at;
}

bool sniffXml(std::span<const std::uint8_t> head, std::string_view) {
    const std::size_t at = textStart(head);
    return at < head.size() && head[at] == '<' && contains(head.subspan(at), "<osm");
}

// CityJSON: a JSON object (after an optional BOM) with "type": "CityJSON" or "CityObjects" in
// its first bytes (writers that sort keys put the objects first).
bool sniffCityJson(std::span<const std::uint8_t> head, std::string_view) {
    const std::size_t at = textStart(head);
    return at < head.size() && head[at] == '{' &&
           (contains(head.subspan(at), "\"CityJSON\"") ||
            contains(head.subspan(at), "\"CityObjects\"")); // keys in any order
}

Result<SourceData> readCityJsonFile(const std::string &path, const Settings &s) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return fail(ErrorCode::Io, "cannot open input", path);
    std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), {});
    return readCityJsonBuffer(bytes, s, path);
}

Result<SourceData> readPbf(const std::string &path, const Settings &s) {
    return readOsm(path, s, "pbf");
}
Result<SourceData> readXml(const std::string &path, const Settings &s) {
    return readOsm(path, s, "xml");
}
Result<SourceData> readByName(const std::string &path, const Settings &s) {
    return readOsm(path, s, "");
}

constexpr std::array<SourceReader, 4> kReaders{{
    {"osm", "OpenStreetMap PBF", sniffPbf, readPbf},
    {"osm", "OpenStreetMap XML", sniffXml, readXml},
    {"osm", "OpenStreetMap XML, bzip2 or gzip (.osm.bz2, .osm.gz)", sniffCompressedXml, readByName},
    {"cityjson", "CityJSON 1.1 or 2.0", sniffCityJson, readCityJsonFile},
}};

} // namespace

std::span<const SourceReader> sourceReaders() { return kReaders; }

Result<SourceData> readSource(const std::string &path, const Settings &settings) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return fail(ErrorCode::Io, "cannot open input", path);
    std::vector<std::uint8_t> head(4096);
    in.read(reinterpret_cast<char *>(head.data()), std::streamsize(head.size()));
    head.resize(std::size_t(in.gcount()));
    if (head.empty()) return fail(ErrorCode::BadFormat, "input file is empty", path);
    for (const SourceReader &r : kReaders)
        if (r.sniff(head, path)) return r.read(path, settings);
    std::string formats;
    for (const SourceReader &r : kReaders)
        formats += (formats.empty() ? "" : "; ") + std::string(r.description);
    return fail(ErrorCode::BadFormat,
                "cannot read as OSM or any other input format (" + formats + ")", path);
}

Result<void> addOsmLinework(SourceData &data, const std::string &path, const Settings &settings) {
    Settings s = settings;
    s.bboxDeg.reset(); // the model's extent decides, below
    auto osm = readOsm(path, s, "");
    if (!osm) return tl::unexpected(osm.error());
    const LocalFrame from(osm->originLatDeg, osm->originLonDeg);
    const LocalFrame to(data.originLatDeg, data.originLonDeg);
    auto move = [&](glm::dvec2 p) {
        const glm::dvec3 g = from.toGeodetic({p.x, p.y, 0.0});
        return to.toLocal(g.x, g.y);
    };
    const auto &b = data.boundsM;
    auto inside = [&](glm::dvec2 p) {
        return p.x >= b[0] && p.x <= b[2] && p.y >= b[1] && p.y <= b[3];
    };
    std::uint64_t roads = 0, areas = 0;
    for (Road r : osm->roads) {
        bool reaches = false;
        for (glm::dvec2 &p : r.line) {
            p = move(p);
            reaches = reaches || inside(p);
        }
        if (!reaches) continue;
        data.roads.push_back(std::move(r));
        ++roads;
    }
    for (Area a : osm->areas) {
        bool reaches = false;
        for (glm::dvec2 &p : a.polygon.outer) {
            p = move(p);
            reaches = reaches || inside(p);
        }
        for (Ring &h : a.polygon.holes)
            for (glm::dvec2 &p : h)
                p = move(p);
        if (!reaches) continue;
        data.areas.push_back(std::move(a));
        ++areas;
    }
    for (Place p : osm->places) {
        p.pointM = move(p.pointM);
        if (inside(p.pointM)) data.places.push_back(std::move(p));
    }
    for (PoiSource p : osm->pois) {
        p.pointM = move(p.pointM);
        if (inside(p.pointM)) data.pois.push_back(std::move(p));
    }
    data.attribution.insert(data.attribution.end(), osm->attribution.begin(),
                            osm->attribution.end());
    data.stats.roads += roads;
    data.stats.areas += areas;
    data.stats.repaired["roads from --osm (in the model's frame)"] += roads;
    data.stats.repaired["areas from --osm (in the model's frame)"] += areas;
    return {};
}

} // namespace loamap::prep
