// SPDX-License-Identifier: MIT
// CityJSON 1.1 / 2.0: buildings from their LoD1/LoD2 geometry, roads and squares as
// cell barriers, land use, plant cover and water as areas. Vertices are integers scaled and
// translated by `transform`, in the CRS of metadata.referenceSystem (or --crs), reprojected to
// WGS84 by GDAL/OGR (PROJ) and then into the pack's local frame like OSM.
//
// A building's footprint is the union of its surfaces projected on the ground (the ground
// surface of a solid, the plan of its roofs for a LoD2 multi-surface), its height the highest
// vertex minus the lowest (roof top - ground); the parts of one building (BuildingPart with
// `parents`) are one building: the union of the parts' footprints, lowest ground, highest top.
#include "io/CityJsonReader.h"

#include "geom/clip.h"
#include "io/CityJsonGeometry.h"
#include "io/LocalFrame.h"
#include "io/SurfaceMesh.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cpl_error.h>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <ogr_spatialref.h>
#include <string_view>

namespace loamap::prep {

namespace {

using cityjson::lodTenths;
using cityjson::Surfaces;
using cityjson::surfacesOf;
using nlohmann::json;

// The 3D model's notice: its metadata's title and licence where it states them, else the file.
std::string modelNotice(const json &doc, const std::string &name) {
    auto text = [&](const char *key) -> std::string {
        if (!doc.contains("metadata") || !doc["metadata"].is_object()) return "";
        const json &m = doc["metadata"];
        return m.contains(key) && m[key].is_string() ? m[key].get<std::string>() : "";
    };
    std::string title = text("title");
    if (title.empty()) title = std::filesystem::path(name).filename().string();
    std::string notice = "3D model: " + title;
    for (const char *key : {"license", "licence"})
        if (const std::string l = text(key); !l.empty()) return notice + " (" + l + ")";
    return notice.substr(0, 500);
}

// "https://www.opengis.net/def/crs/EPSG/0/7415", "urn:ogc:def:crs:EPSG::2056", "EPSG:2056":
// the digits after the last of "EPSG/0/", "EPSG::" or "EPSG:". (No std::regex: GCC 12 warns
// falsely inside it under -O2 with the sanitizers, and -Werror makes that fatal.)
std::optional<int> epsgCode(const std::string &text) {
    std::string upper = text;
    for (char &c : upper)
        c = char(std::toupper(static_cast<unsigned char>(c)));
    const std::size_t at = upper.rfind("EPSG");
    if (at == std::string::npos) return std::nullopt;
    std::size_t i = at + 4;
    for (const char *sep : {"/0/", "::", ":"})
        if (upper.compare(i, std::strlen(sep), sep) == 0) {
            i += std::strlen(sep);
            break;
        }
    int code = 0, digits = 0;
    for (; i < upper.size() && std::isdigit(static_cast<unsigned char>(upper[i])) && digits < 9;
         ++i, ++digits)
        code = code * 10 + (upper[i] - '0');
    if (digits == 0) return std::nullopt;
    return code;
}

struct Transform {
    std::array<double, 3> scale{1, 1, 1}, translate{0, 0, 0};
};

// The string values of an object's attributes (class, function, usage, and whatever else a
// producer writes there: 3D BGT's bgt_fysiekvoorkomen), lower-case, space-separated.
std::string attributeText(const json &object) {
    std::string text;
    if (!object.contains("attributes") || !object["attributes"].is_object()) return text;
    for (const auto &[key, value] : object["attributes"].items()) {
        if (!value.is_string()) continue;
        for (char c : value.get<std::string>())
            text += char(std::tolower(static_cast<unsigned char>(c)));
        text += ' ';
    }
    return text;
}

// Whether a word of `text` starts with one of `stems` ("groen" finds "groenvoorziening"); a
// stem ending in '$' must be the whole word ("park$": not "parking").
bool mentions(const std::string &text, std::initializer_list<const char *> stems) {
    std::size_t at = 0;
    while (at < text.size()) {
        std::size_t end = at;
        while (end < text.size() && (std::isalnum(static_cast<unsigned char>(text[end])) ||
                                     static_cast<unsigned char>(text[end]) >= 0x80))
            ++end;
        const std::string_view word(text.data() + at, end - at);
        for (std::string_view stem : stems) {
            const bool whole = !stem.empty() && stem.back() == '$';
            if (whole) stem.remove_suffix(1);
            if (whole ? word == stem : word.substr(0, stem.size()) == stem) return true;
        }
        at = end + 1;
    }
    return false;
}

// Land use is any use of the ground (CityGML): only vegetation is drawn, as green or wood;
// paving and yards stay in their cells like OSM's residential land use. Words in the
// languages of the open 3D city models (English, Dutch, German, French).
std::optional<AreaClass> landClass(const std::string &type, const std::string &text) {
    const bool wood = mentions(text, {"forest", "wood", "bos", "wald", "forêt", "bois"});
    if (type == "PlantCover") return wood ? AreaClass::Wood : AreaClass::Green;
    if (wood) return AreaClass::Wood;
    if (mentions(text,
                 {"grass",    "gras",     "park$", "garden",   "tuin",    "groen",    "green",
                  "meadow",   "wiese",    "weide", "cemetery", "begraaf", "friedhof", "cimeti",
                  "agricult", "landbouw", "akker", "acker",    "vegetat", "jardin",   "pelouse"}))
        return AreaClass::Green;
    return std::nullopt;
}

struct Projected {
    std::vector<Polygon> plan; ///< the surfaces on the ground, each counter-clockwise
    double zMin = 1e300, zMax = -1e300;
};

} // namespace

Result<SourceData> readCityJsonBuffer(std::span<const std::uint8_t> bytes, const Settings &settings,
                                      const std::string &name) {
    json doc = json::parse(bytes.begin(), bytes.end(), nullptr, false);
    if (doc.is_discarded() || !doc.is_object())
        return fail(ErrorCode::BadFormat, "CityJSON: not valid JSON", name);
    if (!doc.contains("type") || doc["type"] != "CityJSON")
        return fail(ErrorCode::BadFormat, "CityJSON: \"type\" is not \"CityJSON\"", name);
    const std::string version = doc.contains("version") && doc["version"].is_string()
                                    ? doc["version"].get<std::string>()
                                    : std::string();
    if (version != "1.1" && version != "2.0")
        return fail(ErrorCode::Unsupported,
                    "CityJSON version \"" + version + "\" is not supported (1.1 and 2.0 are)",
                    name);
    if (!doc.contains("vertices") || !doc["vertices"].is_array())
        return fail(ErrorCode::BadFormat, "CityJSON: no \"vertices\" array", name);
    if (!doc.contains("transform") || !doc["transform"].is_object())
        return fail(ErrorCode::BadFormat, "CityJSON: no \"transform\" (required since 1.1)", name);
    if (!doc.contains("CityObjects") || !doc["CityObjects"].is_object())
        return fail(ErrorCode::BadFormat, "CityJSON: no \"CityObjects\"", name);
    Transform tf;
    {
        const json &t = doc["transform"];
        for (int a = 0; a < 3; ++a) {
            if (!t.contains("scale") || !t["scale"].is_array() || t["scale"].size() != 3 ||
                !t["scale"][a].is_number() || !t.contains("translate") ||
                !t["translate"].is_array() || t["translate"].size() != 3 ||
                !t["translate"][a].is_number())
                return fail(ErrorCode::BadFormat,
                            "CityJSON: \"transform\" needs scale and translate of 3 numbers", name);
            tf.scale[std::size_t(a)] = t["scale"][a].get<double>();
            tf.translate[std::size_t(a)] = t["translate"][a].get<double>();
        }
    }

    // The CRS: --crs wins, else metadata.referenceSystem.
    std::optional<int> epsg;
    if (!settings.crs.empty()) {
        epsg = epsgCode(settings.crs);
        if (!epsg)
            return fail(ErrorCode::InvalidArgument, "--crs must be EPSG:<code>", settings.crs);
    } else if (doc.contains("metadata") && doc["metadata"].is_object() &&
               doc["metadata"].contains("referenceSystem") &&
               doc["metadata"]["referenceSystem"].is_string()) {
        epsg = epsgCode(doc["metadata"]["referenceSystem"].get<std::string>());
    }
    if (!epsg)
        return fail(ErrorCode::BadFormat,
                    "CityJSON: no CRS in metadata.referenceSystem; give --crs EPSG:<code>", name);
    OGRSpatialReference source, wgs84;
    CPLPushErrorHandler(CPLQuietErrorHandler); // the error below says it, once
    const OGRErr imported = source.importFromEPSG(*epsg);
    CPLPopErrorHandler();
    if (imported != OGRERR_NONE)
        return fail(ErrorCode::Unsupported, "CityJSON: unknown CRS EPSG:" + std::to_string(*epsg),
                    name);
    source.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    wgs84.SetWellKnownGeogCS("WGS84");
    wgs84.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    std::unique_ptr<OGRCoordinateTransformation> toWgs84(
        OGRCreateCoordinateTransformation(&source, &wgs84));
    if (!toWgs84)
        return fail(ErrorCode::Unsupported,
                    "CityJSON: no transformation from EPSG:" + std::to_string(*epsg) + " to WGS84",
                    name);

    // Vertices: integers, scaled and translated; then lon/lat.
    const json &jv = doc["vertices"];
    std::vector<glm::dvec3> crs(jv.size());
    for (std::size_t i = 0; i < jv.size(); ++i) {
        const json &v = jv[i];
        if (!v.is_array() || v.size() != 3 || !v[0].is_number_integer() ||
            !v[1].is_number_integer() || !v[2].is_number_integer())
            return fail(ErrorCode::BadFormat,
                        "CityJSON: vertex " + std::to_string(i) + " is not 3 integers", name);
        for (int a = 0; a < 3; ++a)
            crs[i][a] = double(v[std::size_t(a)].get<std::int64_t>()) * tf.scale[std::size_t(a)] +
                        tf.translate[std::size_t(a)];
    }
    std::vector<double> xs(crs.size()), ys(crs.size());
    for (std::size_t i = 0; i < crs.size(); ++i)
        xs[i] = crs[i].x, ys[i] = crs[i].y;
    std::vector<int> ok(crs.size(), 0);
    if (!crs.empty() && !toWgs84->Transform(crs.size(), xs.data(), ys.data(), nullptr, ok.data()))
        return fail(ErrorCode::BadFormat,
                    "CityJSON: vertices outside EPSG:" + std::to_string(*epsg) + "'s area", name);

    SourceData out;
    std::uint64_t badIndices = 0;
    const std::string wantedLod = settings.lod;
    // Buildings first, to place the frame at their centre as the OSM reader does.
    struct Raw {
        std::string id;
        std::vector<std::vector<std::uint32_t>> rings; ///< outer rings, for the footprint
        std::vector<std::vector<SurfaceRings>> parts;  ///< every surface, per part
        std::string lod;
        std::string name;
    };
    std::vector<Raw> buildings;
    struct RawArea {
        AreaClass cls;
        bool barrier;
        std::uint8_t roadStyle; ///< barriers: the road style class they are drawn in
        std::vector<std::vector<std::uint32_t>> rings;
    };
    std::vector<RawArea> areas;
    std::map<std::string, std::size_t> buildingIndex;
    for (const auto &[id, object] : doc["CityObjects"].items()) {
        if (!object.is_object() || !object.contains("type") || !object["type"].is_string())
            continue;
        const std::string type = object["type"].get<std::string>();
        if (type == "Building" || type == "BuildingPart") {
            Surfaces s = surfacesOf(object, wantedLod, crs.size(), badIndices);
            std::string parent;
            if (type == "BuildingPart" && object.contains("parents") &&
                object["parents"].is_array() && !object["parents"].empty() &&
                object["parents"][0].is_string())
                parent = object["parents"][0].get<std::string>();
            std::string nm;
            if (object.contains("attributes") && object["attributes"].is_object() &&
                object["attributes"].contains("name") && object["attributes"]["name"].is_string())
                nm = object["attributes"]["name"].get<std::string>();
            const std::string key = parent.empty() ? id : parent;
            auto [it, inserted] = buildingIndex.try_emplace(key, buildings.size());
            if (inserted) buildings.push_back({key, {}, {}, "", ""});
            Raw &b = buildings[it->second];
            const auto outer = s.outerRings();
            b.rings.insert(b.rings.end(), outer.begin(), outer.end());
            if (!s.surfaces.empty()) b.parts.push_back(std::move(s.surfaces));
            if (!s.lod.empty() && s.lod > b.lod) b.lod = s.lod;
            if (!nm.empty()) b.name = nm;
            continue;
        }
        const bool barrier = type == "Road" || type == "TransportationSquare" || type == "Railway";
        std::optional<AreaClass> cls;
        if (type == "WaterBody") cls = AreaClass::Water;
        if (type == "PlantCover" || type == "LandUse") {
            cls = landClass(type, attributeText(object));
            if (!cls) out.stats.skipped["CityJSON LandUse not vegetation (left in its cell)"]++;
        }
        if (barrier) cls = AreaClass::Road;
        if (!cls) continue;
        Surfaces s = surfacesOf(object, "", crs.size(), badIndices);
        if (!s.found) continue;
        areas.push_back(
            {*cls, barrier, type == "Railway" ? std::uint8_t(6) : std::uint8_t(1), s.outerRings()});
    }

    // The frame: the centre of the buildings' vertices (of everything without buildings).
    double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
    auto grow = [&](std::uint32_t i) {
        if (!ok[i]) return;
        lo[0] = std::min(lo[0], xs[i]), hi[0] = std::max(hi[0], xs[i]);
        lo[1] = std::min(lo[1], ys[i]), hi[1] = std::max(hi[1], ys[i]);
    };
    for (const Raw &b : buildings)
        for (const auto &r : b.rings)
            for (std::uint32_t i : r)
                grow(i);
    if (lo[0] > hi[0])
        for (const RawArea &a : areas)
            for (const auto &r : a.rings)
                for (std::uint32_t i : r)
                    grow(i);
    if (lo[0] > hi[0]) return fail(ErrorCode::BadFormat, "CityJSON: no buildings or areas", name);
    out.originLonDeg = 0.5 * (lo[0] + hi[0]);
    out.originLatDeg = 0.5 * (lo[1] + hi[1]);
    const LocalFrame frame(out.originLatDeg, out.originLonDeg);
    std::vector<glm::dvec2> local(crs.size());
    for (std::size_t i = 0; i < crs.size(); ++i)
        if (ok[i]) local[i] = frame.toLocal(xs[i], ys[i]);
    // For meshes: local x, y and the CRS height; NaN where reprojection failed (the surfaces
    // with such a vertex fail to triangulate and are counted).
    std::vector<glm::dvec3> local3(crs.size(), glm::dvec3(std::nan("")));
    for (std::size_t i = 0; i < crs.size(); ++i)
        if (ok[i]) local3[i] = glm::dvec3(local[i], crs[i].z);
    const bool meshes = settings.modelGeometry != Settings::ModelGeometry::None;
    SurfaceMeshStats meshStats;

    // Each surface projected on the ground; vertical walls vanish in the union.
    auto project = [&](const std::vector<std::vector<std::uint32_t>> &rings) {
        Projected p;
        for (const auto &r : rings) {
            Polygon poly;
            bool good = true;
            for (std::uint32_t i : r) {
                if (!ok[i]) {
                    good = false;
                    break;
                }
                poly.outer.push_back(local[i]);
                p.zMin = std::min(p.zMin, crs[i].z), p.zMax = std::max(p.zMax, crs[i].z);
            }
            if (!good || std::abs(signedArea(poly.outer)) < 0.01) continue; // walls, slivers
            if (signedArea(poly.outer) < 0) std::reverse(poly.outer.begin(), poly.outer.end());
            p.plan.push_back(std::move(poly));
        }
        p.plan = clip::unite(p.plan);
        return p;
    };

    std::map<std::string, std::uint64_t> lods;
    for (const Raw &raw : buildings) {
        out.stats.buildingsRead++;
        if (raw.rings.empty()) {
            out.stats.skipped["CityJSON buildings without geometry"]++;
            continue;
        }
        Projected p = project(raw.rings);
        const double heightM = p.zMax - p.zMin;
        if (p.plan.empty() || !(heightM > 0.0) || heightM > settings.maxHeightM) {
            out.stats.skipped["CityJSON buildings with no footprint or height"]++;
            continue;
        }
        lods["LoD" + raw.lod]++;
        std::shared_ptr<const ModelMesh> mesh;
        if (meshes) mesh = meshOfSurfaces(local3, raw.parts, p.zMin, meshStats);
        for (Polygon &fp : p.plan) { // a building in pieces: one footprint each
            Building b;
            b.setFootprint(std::move(fp));
            b.areaM2 = area(b.footprint());
            if (b.areaM2 < 1.0) continue;
            b.heightM = heightM;
            b.setName(raw.name);
            b.centroidM = centroid(b.footprint());
            b.source = pack::kFeatureSourceCityJson;
            b.lodTenths = lodTenths(raw.lod);
            if (mesh) b.setMesh(p.plan.size() == 1 ? mesh : meshOver(*mesh, b.footprint(), 0.05));
            out.buildings.push_back(std::move(b));
        }
    }
    for (const auto &[lod, n] : lods)
        out.stats.repaired["CityJSON buildings from " + lod + " (height = top - ground)"] += n;
    if (badIndices)
        out.stats.skipped["CityJSON surfaces with vertex indices out of range"] += badIndices;
    if (meshStats.failed)
        out.stats
            .skipped["CityJSON surfaces degenerate or self-intersecting (left out of meshes)"] +=
            meshStats.failed;
    if (meshStats.nonPlanar)
        out.stats
            .repaired["CityJSON surfaces non-planar by > 0.1 m (triangulated in their plane)"] +=
            meshStats.nonPlanar;

    for (const RawArea &a : areas) {
        for (Polygon &poly : project(a.rings).plan) {
            // Road surfaces bound the finest cells and are drawn as roads.
            if (a.barrier) out.barriers.push_back(poly);
            Area x;
            x.polygon = std::move(poly);
            x.cls = a.cls;
            x.roadStyle = a.roadStyle;
            x.source = pack::kFeatureSourceCityJson;
            out.areas.push_back(std::move(x));
        }
    }

    // Bounds: everything read, with the OSM reader's margin.
    double b0 = 1e300, b1 = 1e300, b2 = -1e300, b3 = -1e300;
    auto box = [&](const Polygon &p) {
        const auto bb = bounds(p);
        b0 = std::min(b0, bb[0]), b1 = std::min(b1, bb[1]);
        b2 = std::max(b2, bb[2]), b3 = std::max(b3, bb[3]);
    };
    for (const Building &b : out.buildings)
        box(b.footprint());
    for (const Area &a : out.areas)
        box(a.polygon);
    for (const Polygon &p : out.barriers)
        box(p);
    if (b0 > b2) return fail(ErrorCode::BadFormat, "CityJSON: nothing with a footprint", name);
    constexpr double kMarginM = 30.0;
    out.boundsM = {std::floor(b0 - kMarginM), std::floor(b1 - kMarginM), std::ceil(b2 + kMarginM),
                   std::ceil(b3 + kMarginM)};
    out.stats.areas = out.areas.size();
    out.attribution.push_back(modelNotice(doc, name));
    out.positionAccuracyM = kModelPositionAccuracyM;
    return out;
}

} // namespace loamap::prep
