// SPDX-License-Identifier: MIT
// Lens shapes as signed distances: exact on the CPU (shapeDistance) and as the
// field the shaders read (chunks/lens.glsl): kLensFieldTexels² distances over a rectangle
// around the shape, bilinearly filtered. Distances are smooth across texels (unlike an
// inside/outside mask), so the drawn edge follows the shape without a staircase. Pure (no GL).
#pragma once

#include <loamap/Lenses.h>

#include <array>
#include <string>
#include <vector>

namespace loamap {

inline constexpr int kLensFieldTexels = 256; ///< LOAMAP_LENS_FIELD_TEXELS

/** Signed distance (m) from `p` to the lens' shape in its own frame (no offset, no anchor):
 *  negative inside; a polyline's shape is its buffer of half-width radiusM. */
double shapeDistance(const GeneralizationLens &lens, glm::dvec2 p);

/** The shape's bounds x0, y0, x1, y1 in its own frame (a polyline grown by its half-width). */
std::array<double, 4> shapeBounds(const GeneralizationLens &lens);

struct LensField {
    std::array<double, 4> rectM{}; ///< the field's rectangle in the shape's frame
    std::vector<float> distancesM; ///< kLensFieldTexels² texel centres, row 0 at y0
};

/** The field over the shape's bounds grown by `marginM` (>= 0). Beyond the rectangle the
 *  shaders add the distance to it, which is exact there as long as the margin exceeds every
 *  radius and soft edge a decision reads. */
LensField lensField(const GeneralizationLens &lens, double marginM);

/** A polyline lens' field over `rectM` only (shape frame), from the segments that come near
 *  it: for a polyline too long for kLensFieldTexels texels over its whole bounds to resolve
 *  its half-width, the field follows the view (LensStack::followView). */
LensField polylineFieldIn(const GeneralizationLens &lens, const std::array<double, 4> &rectM,
                          double marginM);

/** What the shaders read at `p` (shape frame): the bilinear field inside the rectangle, plus
 *  the distance to it outside (the twin of lensDistance() in chunks/lens.glsl). */
double fieldDistance(const LensField &field, glm::dvec2 p);

/** Empty when the lens can be drawn, else why not (for an InvalidArgument error). */
std::string lensProblem(const GeneralizationLens &lens, std::size_t loaCount);

} // namespace loamap
