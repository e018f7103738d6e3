// SPDX-License-Identifier: MIT
#include "io/OsmTags.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>

namespace loamap::prep {

std::optional<double> parseHeightM(const std::string &text) {
    std::string s = text;
    std::replace(s.begin(), s.end(), ',', '.');
    const char *p = s.c_str();
    while (*p == ' ')
        ++p;
    char *end = nullptr;
    double v = std::strtod(p, &end);
    if (end == p || !std::isfinite(v) || v < 0) return std::nullopt;
    std::string rest(end);
    rest.erase(std::remove(rest.begin(), rest.end(), ' '), rest.end());
    if (rest.empty() || rest == "m" || rest == "meters" || rest == "metres") return v;
    if (rest == "ft" || rest == "feet") return v * 0.3048;
    if (rest.size() >= 1 && rest[0] == '\'') { // 40' or 10'6"
        double inches = 0.0;
        if (rest.size() > 1) {
            char *e2 = nullptr;
            inches = std::strtod(rest.c_str() + 1, &e2);
            if (e2 == rest.c_str() + 1 || std::string(e2) != "\"") return std::nullopt;
        }
        return v * 0.3048 + inches * 0.0254;
    }
    return std::nullopt;
}

bool hasTag(const osmium::TagList &t, const char *key, const char *value) {
    const char *v = t.get_value_by_key(key);
    if (!v) return false;
    return value == nullptr || std::strcmp(v, value) == 0;
}

std::optional<AreaClass> areaClassOf(const osmium::TagList &t) {
    const char *natural = t.get_value_by_key("natural");
    const char *landuse = t.get_value_by_key("landuse");
    const char *leisure = t.get_value_by_key("leisure");
    const char *waterway = t.get_value_by_key("waterway");
    auto is = [](const char *v, std::initializer_list<const char *> list) {
        if (!v) return false;
        for (const char *x : list)
            if (std::strcmp(v, x) == 0) return true;
        return false;
    };
    if (is(natural, {"water", "bay"}) || is(waterway, {"riverbank", "dock"}) ||
        is(landuse, {"reservoir", "basin"}) || is(leisure, {"swimming_pool", "marina"}))
        return AreaClass::Water;
    if (is(natural, {"wood"}) || is(landuse, {"forest"})) return AreaClass::Wood;
    if (is(natural, {"grassland", "scrub", "heath", "beach"}) ||
        is(landuse, {"grass", "meadow", "cemetery", "village_green", "recreation_ground", "orchard",
                     "vineyard", "allotments"}) ||
        is(leisure, {"park", "garden", "golf_course", "pitch", "nature_reserve", "playground"}) ||
        hasTag(t, "amenity", "grave_yard"))
        return AreaClass::Green;
    return std::nullopt;
}

// Road weight and style class, or -1 when the way is not infrastructure that bounds cells.
std::pair<int, int> roadClassOf(const osmium::TagList &t) {
    if (hasTag(t, "tunnel") && !hasTag(t, "tunnel", "no")) return {-1, 0};
    if (hasTag(t, "area", "yes")) return {-1, 0};
    if (const char *h = t.get_value_by_key("highway")) {
        std::string v = h;
        if (v.ends_with("_link")) v = v.substr(0, v.size() - 5);
        if (v == "motorway" || v == "trunk") return {5, 5};
        if (v == "primary") return {4, 4};
        if (v == "secondary") return {3, 3};
        if (v == "tertiary") return {2, 2};
        if (v == "residential" || v == "unclassified" || v == "living_street") return {1, 1};
        return {0, 0};
    }
    if (const char *r = t.get_value_by_key("railway")) {
        if (std::strcmp(r, "rail") == 0 || std::strcmp(r, "light_rail") == 0)
            return {kMaxWeight, 6};
        return {-1, 0};
    }
    if (const char *w = t.get_value_by_key("waterway")) {
        if (std::strcmp(w, "river") == 0 || std::strcmp(w, "canal") == 0) return {kMaxWeight, 7};
        return {-1, 0};
    }
    if (hasTag(t, "natural", "coastline")) return {kMaxWeight, 8};
    return {-1, 0};
}

int onewayOf(const osmium::TagList &t) {
    if (const char *o = t.get_value_by_key("oneway")) {
        const std::string v = o;
        if (v == "yes" || v == "true" || v == "1") return 1;
        if (v == "-1" || v == "reverse") return -1;
        return 0; // no, false, 0, alternating, reversible...: both ways as far as we know
    }
    if (isRoundabout(t)) return 1;
    if (hasTag(t, "highway", "motorway") || hasTag(t, "highway", "motorway_link")) return 1;
    return 0;
}

bool isRoundabout(const osmium::TagList &t) {
    return hasTag(t, "junction", "roundabout") || hasTag(t, "junction", "circular");
}

int landmarkTagClass(const osmium::TagList &t) {
    if (hasTag(t, "tourism", "attraction") || hasTag(t, "wikidata")) return 2;
    const char *b = t.get_value_by_key("building");
    const bool religiousBuilding =
        b && (std::strcmp(b, "church") == 0 || std::strcmp(b, "cathedral") == 0 ||
              std::strcmp(b, "chapel") == 0 || std::strcmp(b, "mosque") == 0 ||
              std::strcmp(b, "temple") == 0 || std::strcmp(b, "synagogue") == 0 ||
              std::strcmp(b, "castle") == 0 || std::strcmp(b, "tower") == 0);
    if (hasTag(t, "amenity", "place_of_worship") || religiousBuilding || hasTag(t, "historic") ||
        hasTag(t, "man_made", "tower") || hasTag(t, "tourism", "museum"))
        return 1;
    return 0;
}

std::uint8_t placeRank(std::string_view v) {
    if (v == "city") return 5;
    if (v == "town") return 4;
    if (v == "suburb" || v == "village" || v == "borough") return 3;
    if (v == "quarter" || v == "hamlet") return 2;
    if (v == "neighbourhood" || v == "locality" || v == "square") return 1;
    return 0;
}

namespace {

// A plausible height (0 < h <= maxHeightM) or nothing; an implausible one is counted.
std::optional<double> plausible(std::optional<double> h, const char *what, const Settings &s,
                                std::map<std::string, std::uint64_t> &repaired) {
    if (h && *h > s.maxHeightM) {
        repaired[std::string(what) + " above " + std::to_string(int(s.maxHeightM)) +
                 " m ignored"]++;
        return std::nullopt;
    }
    return h;
}

} // namespace

void buildingHeights(const osmium::TagList &t, const Settings &s, Building &b,
                     std::map<std::string, std::uint64_t> &repaired) {
    std::optional<double> h;
    if (const char *v = t.get_value_by_key("height"))
        h = plausible(parseHeightM(v), "height", s, repaired);
    if (!h) {
        if (const char *v = t.get_value_by_key("building:levels")) {
            if (auto levels = parseHeightM(v)) {
                h = *levels * s.levelHeightM;
                if (const char *rh = t.get_value_by_key("roof:height"))
                    if (auto r = parseHeightM(rh)) *h += *r;
                h = plausible(h, "building:levels", s, repaired);
            }
        }
    }
    std::optional<double> base;
    if (const char *v = t.get_value_by_key("min_height")) {
        base = plausible(parseHeightM(v), "min_height", s, repaired);
    } else if (const char *v2 = t.get_value_by_key("building:min_level")) {
        if (auto m = parseHeightM(v2))
            base = plausible(*m * s.levelHeightM, "building:min_level", s, repaired);
    }
    if (!h || *h <= 0.0) {
        h = s.defaultHeightM;
        b.heightDefaulted = true;
    }
    if (base && *base >= *h) {
        // A base at or above the top: a part floating on nothing; stand it on the ground.
        repaired["min_height at or above height ignored"]++;
        base.reset();
    }
    b.baseM = base.value_or(0.0);
    b.heightM = *h;
}

} // namespace loamap::prep
