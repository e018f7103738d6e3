// SPDX-License-Identifier: MIT
// Points of interest and attribution: the POIS and ATTR sections' in-memory form and the POI
// categories (their codes are part of the pack format; docs/map-content.md is the table of
// categories, the OSM tags that make them and their icons).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace loamap::pack {

/** A POI's category. The codes are stored in packs: append, never renumber. */
enum class PoiCategory : std::uint8_t {
    Restaurant = 0,
    FastFood,
    Cafe,
    Bar,
    Nightlife,
    Supermarket,
    Shop,
    Pharmacy,
    Hospital,
    Doctor,
    Bank,
    Atm,
    PostOffice,
    Fuel,
    Parking,
    BusStop,
    TramStop,
    Station,
    Subway,
    Taxi,
    Bicycle,
    Ferry,
    Airport,
    Hotel,
    Museum,
    Attraction,
    Viewpoint,
    Information,
    Theatre,
    Library,
    School,
    PlaceOfWorship,
    Park,
    Playground,
    Sports,
    Toilets,
    Police,
    FireStation,
    TownHall,
    Monument,
};
inline constexpr std::uint8_t kPoiCategoryCount = 40;

/** The category's name in JSON and the C API ("restaurant", "bus_stop", ...). */
inline std::string_view poiCategoryName(PoiCategory c) {
    static constexpr std::array<std::string_view, kPoiCategoryCount> kNames{
        "restaurant",  "fast_food",    "cafe",      "bar",
        "nightlife",   "supermarket",  "shop",      "pharmacy",
        "hospital",    "doctor",       "bank",      "atm",
        "post_office", "fuel",         "parking",   "bus_stop",
        "tram_stop",   "station",      "subway",    "taxi",
        "bicycle",     "ferry",        "airport",   "hotel",
        "museum",      "attraction",   "viewpoint", "information",
        "theatre",     "library",      "school",    "place_of_worship",
        "park",        "playground",   "sports",    "toilets",
        "police",      "fire_station", "town_hall", "monument"};
    const auto i = std::size_t(c);
    return i < kNames.size() ? kNames[i] : std::string_view("unknown");
}

/** A notice the pack's sources ask for: the map data's licence, the DEM's, the 3D model's,
 *  the app's; `onMap`: drawn in the map's corner (false: credited in loamap_attribution only, as
 *  the icon font's licence asks). */
struct Notice {
    std::string text;
    bool onMap = true;
    bool operator==(const Notice &) const = default;
};

/** Which OSM element a POI comes from. */
enum class OsmType : std::uint8_t { Node = 0, Way = 1, Relation = 2 };

/** A named point of interest. Its name is the label `label` (LabelKind::Poi): the name's
 *  glyphs, its point (local metres, z the ground) and its rank (prominence, 0..255: from the
 *  category and tags such as wikidata) live there. */
struct Poi {
    std::uint32_t label = 0; ///< index in Manifest::labels
    std::int64_t osmId = 0;  ///< the element's id (positive)
    OsmType osmType = OsmType::Node;
    PoiCategory category = PoiCategory::Shop;
    std::uint16_t iconGlyph = 0; ///< the category's icon in the glyph atlas (an SDF glyph)
};

} // namespace loamap::pack
