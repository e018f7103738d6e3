// SPDX-License-Identifier: MIT
#include "io/OsmPois.h"

#include "io/LocalFrame.h"
#include "io/OsmTags.h"

#include <loamap/Planar.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

namespace loamap::prep {

namespace {

using C = pack::PoiCategory;

struct Rule {
    const char *key;
    const char *value; ///< nullptr: any value
    C category;
};

// Base prominence by category: what a visitor looks for first on a city map ranks highest
// (transport hubs, hospitals, sights), everyday shops lowest.
constexpr std::array<std::uint8_t, pack::kPoiCategoryCount> kBaseRank{
    90, 60,  70,  70,  60,  80,  40,  110, 170, 80,  60, 40,  90,  100, 70, 70, 90,  200, 160, 70,
    60, 160, 220, 100, 170, 160, 130, 110, 120, 100, 80, 120, 120, 50,  90, 90, 120, 90,  140, 130};

constexpr Rule kRules[] = {
    {"aeroway", "aerodrome", C::Airport},
    {"aeroway", "terminal", C::Airport},
    {"railway", "station", C::Station},
    {"railway", "halt", C::Station},
    {"public_transport", "station", C::Station},
    {"railway", "subway_entrance", C::Subway},
    {"station", "subway", C::Subway},
    {"railway", "tram_stop", C::TramStop},
    {"highway", "bus_stop", C::BusStop},
    {"amenity", "bus_station", C::BusStop},
    {"amenity", "ferry_terminal", C::Ferry},
    {"amenity", "taxi", C::Taxi},
    {"amenity", "hospital", C::Hospital},
    {"healthcare", "hospital", C::Hospital},
    {"amenity", "clinic", C::Hospital},
    {"amenity", "pharmacy", C::Pharmacy},
    {"healthcare", "pharmacy", C::Pharmacy},
    {"amenity", "doctors", C::Doctor},
    {"amenity", "dentist", C::Doctor},
    {"healthcare", "doctor", C::Doctor},
    {"amenity", "police", C::Police},
    {"amenity", "fire_station", C::FireStation},
    {"amenity", "townhall", C::TownHall},
    {"tourism", "museum", C::Museum},
    {"tourism", "gallery", C::Museum},
    {"amenity", "arts_centre", C::Museum},
    {"historic", "monument", C::Monument},
    {"historic", "memorial", C::Monument},
    {"historic", "castle", C::Monument},
    {"tourism", "viewpoint", C::Viewpoint},
    {"tourism", "attraction", C::Attraction},
    {"tourism", "information", C::Information},
    {"amenity", "theatre", C::Theatre},
    {"amenity", "cinema", C::Theatre},
    {"amenity", "library", C::Library},
    {"amenity", "school", C::School},
    {"amenity", "university", C::School},
    {"amenity", "college", C::School},
    {"amenity", "kindergarten", C::School},
    {"amenity", "place_of_worship", C::PlaceOfWorship},
    {"tourism", "hotel", C::Hotel},
    {"tourism", "hostel", C::Hotel},
    {"tourism", "guest_house", C::Hotel},
    {"tourism", "motel", C::Hotel},
    {"tourism", "apartment", C::Hotel},
    {"amenity", "restaurant", C::Restaurant},
    {"amenity", "food_court", C::Restaurant},
    {"amenity", "fast_food", C::FastFood},
    {"amenity", "ice_cream", C::FastFood},
    {"amenity", "cafe", C::Cafe},
    {"amenity", "bar", C::Bar},
    {"amenity", "pub", C::Bar},
    {"amenity", "biergarten", C::Bar},
    {"amenity", "nightclub", C::Nightlife},
    {"amenity", "casino", C::Nightlife},
    {"amenity", "bank", C::Bank},
    {"amenity", "bureau_de_change", C::Bank},
    {"amenity", "atm", C::Atm},
    {"amenity", "post_office", C::PostOffice},
    {"amenity", "fuel", C::Fuel},
    {"amenity", "charging_station", C::Fuel},
    {"amenity", "parking", C::Parking},
    {"amenity", "bicycle_rental", C::Bicycle},
    {"shop", "bicycle", C::Bicycle},
    {"shop", "supermarket", C::Supermarket},
    {"shop", "convenience", C::Supermarket},
    {"amenity", "marketplace", C::Supermarket},
    {"shop", nullptr, C::Shop},
    {"leisure", "park", C::Park},
    {"leisure", "garden", C::Park},
    {"leisure", "playground", C::Playground},
    {"leisure", "sports_centre", C::Sports},
    {"leisure", "stadium", C::Sports},
    {"leisure", "swimming_pool", C::Sports},
    {"amenity", "toilets", C::Toilets},
};

} // namespace

std::optional<PoiTagging> poiOf(const osmium::TagList &tags) {
    for (const Rule &r : kRules) {
        const char *v = tags.get_value_by_key(r.key);
        if (!v || std::strcmp(v, "no") == 0 || (r.value && std::strcmp(v, r.value) != 0)) continue;
        PoiTagging out;
        out.category = r.category;
        int rank = kBaseRank[std::size_t(r.category)];
        // Known well beyond the street: a Wikidata item or a Wikipedia article.
        if (hasTag(tags, "wikidata") || hasTag(tags, "wikipedia")) rank += 60;
        if (hasTag(tags, "tourism", "attraction") && r.category != C::Attraction) rank += 20;
        out.rank = std::uint8_t(std::clamp(rank, 0, 255));
        return out;
    }
    return std::nullopt;
}

std::optional<glm::dvec2> smallAreaCentre(const osmium::Way &w) {
    if (!w.is_closed() || w.nodes().size() < 4) return std::nullopt;
    glm::dvec2 lo(1e9), hi(-1e9), sum(0.0);
    std::size_t n = 0;
    for (const auto &nr : w.nodes())
        if (nr.location().valid()) {
            const glm::dvec2 ll(nr.location().lon(), nr.location().lat());
            lo = glm::min(lo, ll), hi = glm::max(hi, ll), sum += ll, ++n;
        }
    // Small areas only: a POI marks a place, not a district.
    constexpr double kMaxSpanDeg = 0.005; // about 500 m
    if (n < 3 || hi.x - lo.x >= kMaxSpanDeg || hi.y - lo.y >= kMaxSpanDeg) return std::nullopt;
    return sum / double(n - 1); // the closing node once
}

std::optional<double> pointLandmarkHeightM(const osmium::TagList &tags) {
    if (!tags.get_value_by_key("name")) return std::nullopt;
    double fallback = 0.0;
    if (hasTag(tags, "man_made", "tower") || hasTag(tags, "man_made", "lighthouse"))
        fallback = 25.0;
    else if (hasTag(tags, "man_made", "obelisk") || hasTag(tags, "historic", "monument"))
        fallback = 12.0;
    else if (hasTag(tags, "historic", "memorial") &&
             (hasTag(tags, "memorial", "statue") || hasTag(tags, "memorial", "obelisk")))
        fallback = 8.0;
    if (fallback <= 0.0) return std::nullopt;
    if (const char *h = tags.get_value_by_key("height"))
        if (auto v = parseHeightM(h); v && *v > 1.0 && *v < 400.0) return *v;
    return fallback;
}

// Named monuments and towers mapped as nodes become small octagonal prisms, tagged
// landmarks like buildings (thesis 3.9.1), unless a building already stands there.
void addPointLandmarks(const std::vector<std::pair<Building, glm::dvec2>> &points,
                       const LocalFrame &frame, const Settings &settings, SourceData &out) {
    for (const auto &[proto, ll] : points) {
        if (const auto &b = settings.bboxDeg;
            b && !(ll.x >= (*b)[0] && ll.x <= (*b)[2] && ll.y >= (*b)[1] && ll.y <= (*b)[3]))
            continue;
        const glm::dvec2 c = frame.toLocal(ll.x, ll.y);
        const auto &e = out.boundsM; // the map's extent: nothing is drawn beyond it
        if (c.x < e[0] || c.x > e[2] || c.y < e[1] || c.y > e[3]) continue;
        const bool covered = std::any_of(out.buildings.begin(), out.buildings.end(), [&](auto &b) {
            return glm::distance(b.centroidM, c) < 200.0 &&
                   planar::insideRing(b.footprint().outer, c);
        });
        if (covered) continue;
        Building b = proto;
        const double r = proto.areaM2;
        Polygon p;
        for (int k = 0; k < 8; ++k) {
            const double a = (k + 0.5) * 3.14159265358979 / 4.0;
            p.outer.push_back(c + r * glm::dvec2(std::cos(a), std::sin(a)));
        }
        b.setFootprint(std::move(p));
        b.areaM2 = area(b.footprint());
        b.centroidM = c;
        out.buildings.push_back(std::move(b));
    }
}

} // namespace loamap::prep
