// SPDX-License-Identifier: MIT
// Frustum culling of axis-aligned boxes, straight or through the non-linear view's bend. Pure
// (no GL): tested in tests/unit/CullingTest.cpp.
#pragma once

#include <loamap/NonLinearView.h>

#include <glm/glm.hpp>

#include <array>

namespace loamap {

struct Plane {
    glm::dvec3 n; ///< unit normal pointing into the frustum
    double d;
};
using Frustum = std::array<Plane, 6>;

/** The six planes of a view-projection matrix (Gribb/Hartmann), pointing inwards. */
Frustum frustumPlanes(const glm::dmat4 &viewProj);

/** False only when box {min x, y, z, max x, y, z} lies wholly outside one plane. */
bool boxInFrustum(const Frustum &planes, const std::array<float, 6> &box);

/** The box after the bend: 18 points of it (3 along each ground axis, bottom and top) bent,
 *  their bounding box grown by 5 m tested. The arc between samples bulges by at most
 *  R(1 - cos(dθ/2)), a few metres, which the 5 m absorb. Straight when the bend is off. */
bool bentBoxInFrustum(const Frustum &planes, const std::array<float, 6> &box, const Bend &bend);

} // namespace loamap
