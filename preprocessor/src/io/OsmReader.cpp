// SPDX-License-Identifier: MIT
// OSM input (libosmium): buildings and non-building areas through the multipolygon
// assembler, infrastructure lines from ways. Missing node references (hard clips such as
// the Helsinki extract) are skipped and counted, never fatal.
#include "io/OsmReader.h"

#include "LocalFrame.h"
#include "io/OsmPois.h"
#include "io/OsmTags.h"
#include "model/model.h"

#include <osmium/area/assembler.hpp>
#include <osmium/area/multipolygon_manager.hpp>
#include <osmium/handler.hpp>
#include <osmium/handler/node_locations_for_ways.hpp>
#include <osmium/index/map/flex_mem.hpp>
#include <osmium/io/any_input.hpp>
#include <osmium/tags/tags_filter.hpp>
#include <osmium/visitor.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <numeric>
#include <optional>

namespace loamap::prep {

namespace {

struct GeoRing {
    std::vector<glm::dvec2> lonLat;
};
struct GeoPolygon {
    GeoRing outer;
    std::vector<GeoRing> holes;
};

struct RawBuilding {
    Building b;
    std::vector<GeoPolygon> parts; // multipolygons: each outer ring becomes one footprint
};

class Collector : public osmium::handler::Handler {
  public:
    explicit Collector(const Settings &s) : mSettings(s) {}

    std::vector<RawBuilding> buildings;
    std::vector<std::pair<Road, std::vector<glm::dvec2>>> roads; // lon/lat line
    std::vector<std::pair<Area, std::vector<GeoPolygon>>> areas;
    std::vector<std::pair<Place, glm::dvec2>> places;            // lon/lat
    std::vector<std::pair<PoiSource, glm::dvec2>> pois;          // lon/lat
    std::vector<std::pair<Building, glm::dvec2>> pointLandmarks; // radius in areaM2; lon/lat
    ReadStats stats;
    std::uint64_t buildingCandidates = 0;

    // A named POI (a node, or a closed way at the mean of its nodes).
    void poi(const osmium::OSMObject &o, pack::OsmType type, glm::dvec2 lonLat) {
        const char *name = o.tags().get_value_by_key("name");
        if (!name || !*name) return;
        const auto tagging = poiOf(o.tags());
        if (!tagging) return;
        PoiSource p;
        p.osmId = o.id(), p.osmType = type, p.name = name;
        p.category = tagging->category, p.rank = tagging->rank;
        pois.emplace_back(std::move(p), lonLat);
    }

    void node(const osmium::Node &n) {
        if (n.location().valid() && !n.tags().empty()) {
            const glm::dvec2 ll(n.location().lon(), n.location().lat());
            poi(n, pack::OsmType::Node, ll);
            if (const auto h = pointLandmarkHeightM(n.tags())) {
                Building b;
                b.osmId = n.id();
                b.source = pack::kFeatureSourceOsmNode;
                b.heightM = *h;
                b.areaM2 = std::clamp(0.25 * *h, 2.0, 6.0); // the prism's radius
                b.taggedLandmark = true;
                b.tagClass = std::uint8_t(std::max(1, landmarkTagClass(n.tags())));
                b.setName(n.tags().get_value_by_key("name"));
                pointLandmarks.emplace_back(std::move(b), ll);
            }
        }
        const char *place = n.tags().get_value_by_key("place");
        const char *name = place ? n.tags().get_value_by_key("name") : nullptr;
        if (!name || !*name || !n.location().valid()) return;
        Place p;
        p.osmId = n.id();
        p.name = name;
        p.rank = placeRank(place);
        places.emplace_back(std::move(p), glm::dvec2(n.location().lon(), n.location().lat()));
    }

    void way(const osmium::Way &w) {
        const auto &tags = w.tags();
        if (isBuilding(tags) && w.is_closed()) ++buildingCandidates;
        if (tags.has_key("name"))
            if (const auto c = smallAreaCentre(w)) poi(w, pack::OsmType::Way, *c);
        const std::pair<int, int> roadClass =
            roadClassOf(tags); // no structured binding: clang 14 cannot capture one
        const int weight = roadClass.first, style = roadClass.second;
        if (weight < 0) return;
        // Split at missing nodes: a hard clip leaves runs of valid locations.
        std::vector<glm::dvec2> run;
        bool missing = false;
        auto flush = [&] {
            if (run.size() >= 2) {
                Road r;
                r.osmId = w.id();
                if (const char *name = w.tags().get_value_by_key("name")) r.name = name;
                if (const char *ref = w.tags().get_value_by_key("ref")) r.ref = ref;
                r.oneway = std::int8_t(onewayOf(w.tags()));
                r.roundabout = isRoundabout(w.tags());
                r.weight = weight;
                r.styleClass = static_cast<std::uint8_t>(style);
                roads.emplace_back(std::move(r), run);
            }
            run.clear();
        };
        for (const auto &n : w.nodes()) {
            if (!n.location().valid()) {
                missing = true;
                flush();
                continue;
            }
            run.emplace_back(n.location().lon(), n.location().lat());
        }
        flush();
        if (missing) stats.skipped["road ways clipped at missing nodes"]++;
    }

    void relation(const osmium::Relation &r) {
        if (isBuilding(r.tags()) && hasTag(r.tags(), "type", "multipolygon")) ++buildingCandidates;
    }

    void area(const osmium::Area &a) {
        const auto &tags = a.tags();
        std::vector<GeoPolygon> polys;
        for (const auto &outer : a.outer_rings()) {
            GeoPolygon gp;
            for (const auto &nr : outer)
                gp.outer.lonLat.emplace_back(nr.location().lon(), nr.location().lat());
            for (const auto &inner : a.inner_rings(outer)) {
                GeoRing h;
                for (const auto &nr : inner)
                    h.lonLat.emplace_back(nr.location().lon(), nr.location().lat());
                gp.holes.push_back(std::move(h));
            }
            polys.push_back(std::move(gp));
        }
        if (polys.empty()) return;
        const std::int64_t osmId = a.from_way() ? a.orig_id() : -a.orig_id();
        if (isBuilding(tags)) {
            RawBuilding rb;
            rb.b.osmId = osmId;
            buildingHeights(tags, mSettings, rb.b, stats.repaired);
            rb.b.tagClass = std::uint8_t(landmarkTagClass(tags)); // 0..2
            rb.b.taggedLandmark = rb.b.tagClass > 0;
            if (const char *name = tags.get_value_by_key("name")) rb.b.setName(name);
            rb.parts = std::move(polys);
            buildings.push_back(std::move(rb));
            return;
        }
        if (auto cls = areaClassOf(tags)) {
            Area ar;
            ar.osmId = osmId;
            if (const char *name = tags.get_value_by_key("name")) ar.name = name;
            ar.cls = *cls;
            areas.emplace_back(std::move(ar), std::move(polys));
        }
    }

    static bool isBuilding(const osmium::TagList &t) {
        const char *b = t.get_value_by_key("building");
        return b && std::strcmp(b, "no") != 0;
    }

  private:
    const Settings &mSettings;
};

Ring toLocalRing(const LocalFrame &f, const GeoRing &g) {
    Ring r;
    r.reserve(g.lonLat.size());
    for (const auto &ll : g.lonLat)
        r.push_back(f.toLocal(ll.x, ll.y));
    if (r.size() > 1 && r.front() == r.back()) r.pop_back();
    return r;
}

Polygon toLocalPolygon(const LocalFrame &f, const GeoPolygon &g) {
    Polygon p;
    p.outer = toLocalRing(f, g.outer);
    if (signedArea(p.outer) < 0) std::reverse(p.outer.begin(), p.outer.end());
    for (const auto &h : g.holes) {
        Ring r = toLocalRing(f, h);
        if (signedArea(r) > 0) std::reverse(r.begin(), r.end());
        p.holes.push_back(std::move(r));
    }
    return p;
}

bool insideBbox(const std::array<double, 4> &b, glm::dvec2 lonLat) {
    return lonLat.x >= b[0] && lonLat.x <= b[2] && lonLat.y >= b[1] && lonLat.y <= b[3];
}

} // namespace

namespace {

// Reads `file` (a path or a buffer); `path` names it in messages.
Result<SourceData> readOsmFile(const osmium::io::File &file, const std::string &path,
                               const Settings &settings) {
    Collector collector(settings);
    try {
        osmium::area::Assembler::config_type config;
        osmium::TagsFilter filter(false);
        for (const char *key : {"building", "landuse", "natural", "leisure", "waterway", "amenity"})
            filter.add_rule(true, osmium::TagMatcher(key));
        osmium::area::MultipolygonManager<osmium::area::Assembler> manager(config, filter);
        osmium::relations::read_relations(file, manager);

        using Index =
            osmium::index::map::FlexMem<osmium::unsigned_object_id_type, osmium::Location>;
        Index index;
        osmium::handler::NodeLocationsForWays<Index> locations(index);
        locations.ignore_errors(); // missing nodes become invalid locations, handled per way
        osmium::io::Reader reader(file, osmium::osm_entity_bits::object);
        osmium::apply(reader, locations, collector,
                      manager.handler([&collector](osmium::memory::Buffer &&buffer) {
                          osmium::apply(buffer, collector);
                      }));
        reader.close();
        osmium::apply(manager.read(), collector); // areas completed at the end
    } catch (const std::exception &e) {
        return fail(ErrorCode::BadFormat, std::string("cannot read as OSM: ") + e.what(), path);
    }

    // Origin: centre of the building extent (else the roads'): real extracts carry far-away
    // boundary relations (Monaco's maritime border) that would pull a bbox centre out to sea.
    // With --bbox, the whole input's too (neighbouring boxes' extents meet at the cut).
    LonLatExtent ext;
    glm::dvec2 &lo = ext.lo, &hi = ext.hi;
    for (const auto &rb : collector.buildings)
        for (const auto &p : rb.parts)
            for (const auto &ll : p.outer.lonLat)
                ext.grow(ll, settings.bboxDeg);
    if (lo[0] > hi[0]) {
        ext = {}; // the roads', like the origin
        for (const auto &[r, line] : collector.roads)
            for (const auto &ll : line)
                ext.grow(ll, settings.bboxDeg);
    }
    if (lo[0] > hi[0])
        return fail(ErrorCode::BadFormat, "no buildings or roads found (inside the bbox)", path);
    bool unwrapped = false;
    if (hi[0] - lo[0] > 180.0) {
        // Data on both sides of the antimeridian: measure the extent with western longitudes
        // shifted by 360 degrees, so the frame sits at 180 degrees and not on the far side of
        // the Earth (the local frame converts through ECEF, so any longitude is fine after).
        double wlo = 1e9, whi = -1e9;
        auto unwrap = [&](glm::dvec2 ll) {
            if (settings.bboxDeg && !insideBbox(*settings.bboxDeg, ll)) return;
            const double x = ll.x < 0.0 ? ll.x + 360.0 : ll.x;
            wlo = std::min(wlo, x), whi = std::max(whi, x);
        };
        for (const auto &rb : collector.buildings)
            for (const auto &p : rb.parts)
                for (const auto &ll : p.outer.lonLat)
                    unwrap(ll);
        if (collector.buildings.empty())
            for (const auto &[r, line] : collector.roads)
                for (const auto &ll : line)
                    unwrap(ll);
        if (whi - wlo < hi[0] - lo[0]) {
            lo[0] = wlo, hi[0] = whi;
            unwrapped = true;
        }
    }

    SourceData out;
    out.originLatDeg = 0.5 * (lo[1] + hi[1]);
    out.originLonDeg = 0.5 * (lo[0] + hi[0]);
    if (out.originLonDeg >= 180.0) out.originLonDeg -= 360.0;
    const LocalFrame frame(out.originLatDeg, out.originLonDeg);
    const bool whole = settings.bboxDeg && !unwrapped;
    const glm::dvec2 from = whole ? ext.allLo : lo, to = whole ? ext.allHi : hi;
    const glm::dvec2 sw = frame.toLocal(from.x, from.y), ne = frame.toLocal(to.x, to.y);
    constexpr double kMarginM = 30.0; // room for the outermost roads' buffers
    out.boundsM = {std::floor(sw.x - kMarginM), std::floor(sw.y - kMarginM),
                   std::ceil(ne.x + kMarginM), std::ceil(ne.y + kMarginM)};
    // With a box, the buildings and roads within cutContextM of it are read too, for the cells
    // the cut splits (SourceData::cellBoundsM; not across the antimeridian).
    std::optional<std::array<double, 4>> context;
    if (settings.bboxDeg) {
        const CutExtents cut = cutExtents(frame, out.boundsM, *settings.bboxDeg,
                                          unwrapped ? 0.0 : settings.cutContextM);
        out.boundsM = cut.boundsM, out.cellBoundsM = cut.cellBoundsM;
        out.cellBoundsCut = cut.cellBoundsCut, context = cut.contextDeg;
    }
    out.stats = collector.stats;
    if (unwrapped) out.stats.repaired["extent across the antimeridian (longitudes unwrapped)"]++;

    const std::uint64_t assembled = collector.buildings.size();
    if (collector.buildingCandidates > assembled)
        out.stats.skipped["buildings with missing nodes or invalid rings"] +=
            collector.buildingCandidates - assembled;
    for (auto &rb : collector.buildings) {
        bool beyond = false; // the neighbour's, read for the cells the cut splits (context)
        if (settings.bboxDeg) {
            // In the half-open box holding its vertex mean: adjacent boxes share none, lose none.
            const auto &ring = rb.parts.front().outer.lonLat;
            const auto &bb = *settings.bboxDeg;
            const glm::dvec2 c = std::accumulate(ring.begin(), ring.end(), glm::dvec2(0.0)) /
                                 double(std::max<std::size_t>(ring.size(), 1));
            beyond = !(c.x >= bb[0] && c.x < bb[2] && c.y >= bb[1] && c.y < bb[3]);
            if (ring.empty() || (beyond && !(context && insideBbox(*context, c)))) {
                out.stats.skipped["buildings outside the bbox"]++;
                continue;
            }
        }
        std::size_t partIndex = 0;
        for (const auto &gp : rb.parts) {
            Building b = rb.b;
            b.setFootprint(toLocalPolygon(frame, gp));
            b.areaM2 = area(b.footprint());
            if (b.footprint().outer.size() < 3 || b.areaM2 < 1.0) {
                if (!beyond) out.stats.skipped["building rings under 1 m2 or degenerate"]++;
                continue;
            }
            b.centroidM = centroid(b.footprint());
            if (partIndex++ > 0) b.taggedLandmark = false, b.tagClass = 0; // tag once per relation
            b.context = beyond;
            out.contextBuildings += beyond ? 1 : 0;
            out.buildings.push_back(std::move(b));
        }
        if (beyond) continue; // counted by the neighbour's pack
        out.stats.buildingsRead++;
        if (rb.b.heightDefaulted) out.stats.buildingsDefaultedHeight++;
    }
    for (auto &[r, line] : collector.roads) {
        Road road = r;
        bool any = !settings.bboxDeg;
        for (const auto &ll : line) {
            road.line.push_back(frame.toLocal(ll.x, ll.y));
            any = any || insideBbox(context ? *context : *settings.bboxDeg, ll);
        }
        if (any) out.roads.push_back(std::move(road));
    }
    for (auto &[ar, polys] : collector.areas) {
        for (const auto &gp : polys) {
            Area x = ar;
            x.polygon = toLocalPolygon(frame, gp);
            if (x.polygon.outer.size() >= 3) out.areas.push_back(std::move(x));
        }
    }
    for (auto &[p, ll] : collector.pois) {
        if (settings.bboxDeg && !insideBbox(*settings.bboxDeg, ll)) continue;
        PoiSource x = p;
        x.pointM = frame.toLocal(ll.x, ll.y);
        const auto &b = out.boundsM; // the map's extent: nothing is drawn beyond it
        if (x.pointM.x < b[0] || x.pointM.x > b[2] || x.pointM.y < b[1] || x.pointM.y > b[3])
            continue;
        out.pois.push_back(std::move(x));
    }
    std::sort(out.pois.begin(), out.pois.end(), [](const PoiSource &a, const PoiSource &b) {
        return std::pair(a.osmType, a.osmId) < std::pair(b.osmType, b.osmId);
    });
    addPointLandmarks(collector.pointLandmarks, frame, settings, out);
    out.attribution.push_back("\u00A9 OpenStreetMap contributors (ODbL)");
    out.positionAccuracyM = kOsmPositionAccuracyM;
    for (auto &[pl, ll] : collector.places) {
        if (settings.bboxDeg && !insideBbox(*settings.bboxDeg, ll)) continue;
        Place x = pl;
        x.pointM = frame.toLocal(ll.x, ll.y);
        out.places.push_back(std::move(x));
    }
    // Deterministic order regardless of input order.
    std::stable_sort(out.buildings.begin(), out.buildings.end(),
                     [](const Building &x, const Building &y) { return x.osmId < y.osmId; });
    out.stats.roads = out.roads.size();
    out.stats.areas = out.areas.size();
    // Held to the end of the pack, on every rank of a split: no spare capacity.
    out.buildings.shrink_to_fit(), out.roads.shrink_to_fit(), out.areas.shrink_to_fit();
    return out;
}

} // namespace

Result<SourceData> readOsm(const std::string &path, const Settings &settings,
                           const std::string &format) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        return fail(ErrorCode::Io, "no such file", path);
    if (std::filesystem::file_size(path, ec) == 0)
        return fail(ErrorCode::BadFormat, "empty file", path);
    return readOsmFile(osmium::io::File(path, format), path, settings); // "" = by the file name
}

Result<SourceData> readOsmBuffer(std::span<const std::uint8_t> bytes, const std::string &format,
                                 const Settings &settings, const std::string &name) {
    if (bytes.empty()) return fail(ErrorCode::BadFormat, "empty file", name);
    if (format != "pbf" && format != "xml")
        return fail(ErrorCode::InvalidArgument, "in-memory OSM needs format pbf or xml", name);
    try {
        return readOsmFile(
            osmium::io::File(reinterpret_cast<const char *>(bytes.data()), bytes.size(), format),
            name, settings);
    } catch (const std::exception &e) {
        return fail(ErrorCode::BadFormat, std::string("cannot read as OSM: ") + e.what(), name);
    }
}

} // namespace loamap::prep
