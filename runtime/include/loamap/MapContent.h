// SPDX-License-Identifier: MIT
// What an app puts on the map and asks of it: markers (its own images), what a pick hit, and
// what the pack knows of a feature.
#pragma once

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace loamap {

/** An app's pin: an RGBA image (premultiplied alpha, row 0 at the top) drawn at a point,
 *  upright on screen through the view's bend and on the ground drawn there, with an optional
 *  text below it from the pack's charset (ASCII, the attribution's characters and the
 *  Latin-1 letters the names use; others are left out). */
struct Marker {
    std::uint32_t id = 0;      ///< the app's (below 2^30)
    glm::dvec2 positionM{0.0}; ///< local metres
    std::vector<std::uint8_t> rgba;
    int width = 0, height = 0;    ///< image pixels, drawn as CSS px (x the pixel ratio)
    glm::vec2 anchor{0.5f, 1.0f}; ///< the image point on the position (0..1; a pin's tip)
    std::string text;
    int priority = 0; ///< higher first; markers are placed before every label
    /** Drawn whatever it overlaps; else hidden where a marker placed before it is. Either way
     *  labels and POIs keep clear of it. */
    bool alwaysOnTop = false;
};
inline constexpr std::uint32_t kMaxMarkerId = (1u << 30) - 1;
inline constexpr int kMaxMarkerSidePx = 256;
inline constexpr std::size_t kMaxMarkers = 4096;

/** What is drawn under a pixel, topmost first: a marker, a POI (icon or name), the user's
 *  position, else a feature of the id pass. */
enum class HitKind : std::uint8_t { None = 0, Feature = 1, Marker = 2, Poi = 3, Location = 4 };
struct Hit {
    HitKind kind = HitKind::None;
    std::uint32_t id = 0; ///< feature id, marker id or POI index (loamap-inspect --pois)
    /** A feature's or POI's pack: its place in MapRenderer::packs() (0: the renderer's
     *  first). */
    std::uint32_t pack = 0;
};

/** What the pack says of a feature. */
struct FeatureInfo {
    std::uint32_t id = 0;
    std::string kind; ///< featureKindName: "building", "block", "landmark", "road", ...
    std::string name;
    std::int64_t osmId = 0; ///< ways positive, relations negative; 0: none
    std::string sourceId;   ///< "osm:way/123", "osm:relation/4", "cityjson" or ""
    double heightM = 0.0, baseM = 0.0;
    std::uint32_t loa = 0, lastLoa = 0;
    int landmarkLevel = -1;            ///< its level in the landmark hierarchy; -1: not a landmark
    double latDeg = 0.0, lonDeg = 0.0; ///< its footprint's centre
    /** Footprint x0, y0, x1, y1 (local metres of the renderer's first pack; another pack's
     *  footprint is carried into that frame: the box around it). */
    std::array<double, 4> boundsM{};
};

/** A drawn point of interest (MapRenderer::poiInfo). */
struct PoiInfo {
    std::uint32_t index = 0;
    std::string category, name;
    std::int64_t osmId = 0;
    std::string osmType; ///< "node", "way" or "relation"
    std::uint8_t rank = 0;
    glm::dvec3 pointM{0.0};
    double latDeg = 0.0, lonDeg = 0.0;
};

} // namespace loamap
