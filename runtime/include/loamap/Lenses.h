// SPDX-License-Identifier: MIT
// Generalization lenses (thesis 3.9.2): regions where a chosen LOA replaces the one
// the camera distance picks, e.g. full detail along a route or around a car in an otherwise
// abstract city. Pure data; MapRenderer::addLens() draws them.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace loamap {

enum class LensShape {
    Circle,   ///< `centreM`, `radiusM`
    Polygon,  ///< `pointsM` (a ring, either orientation, no holes)
    Polyline, ///< `pointsM` buffered to `radiusM` on each side (round ends)
};

/** Where the shape sits. */
enum class LensAnchor {
    World,  ///< at `centreM` / `pointsM` (local metres), moved by `offsetM`
    LookAt, ///< follows the camera's look-at point: the shape's coordinates are relative to it
    /** Follows the user's position (MapRenderer::setLocation): the shape's coordinates are
     *  relative to it, `offsetM` turned with the heading (x to the right, y ahead), so a lens
     *  can keep full detail around and ahead of the user. At the look-at until a fix arrives. */
    Location,
};

/** How lens edges cut the map (LoaOptions::lensCut, for every lens). */
enum class LensCut {
    /** Each feature is in or out as a whole, by its footprint disc touching the shape (a
     *  building or block is never cut in half). Buildings follow their block: where a block
     *  is taken out, all of its buildings come in, so nothing leaves a hole. Roads and areas
     *  are judged by their centre. */
    Feature,
    /** Fragment by fragment at its ground position: the drawn boundary is the shape itself
     *  (within a pixel), features that straddle it are cut. */
    Fragment,
};

struct GeneralizationLens {
    LensShape shape = LensShape::Circle;
    LensAnchor anchor = LensAnchor::World;
    glm::dvec2 centreM{0.0};         ///< circle centre
    double radiusM = 100.0;          ///< circle radius; polyline half-width (> 0)
    std::vector<glm::dvec2> pointsM; ///< polygon ring / polyline (>= 3 / >= 2 points)
    glm::dvec2 offsetM{0.0};         ///< moves the whole shape: a uniform, no re-upload
    std::uint32_t loa = 0;           ///< the LOA shown inside
    int priority = 0;                ///< overlapping lenses: the higher one wins
    double softM = 0.0;              ///< width of the soft edge outside the shape (0: hard)
};

using LensId = std::uint32_t;

/** The most lenses drawn at once (LOAMAP_MAX_LENSES). */
inline constexpr std::size_t kMaxLenses = 8;

} // namespace loamap
