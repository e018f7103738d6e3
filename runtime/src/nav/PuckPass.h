// SPDX-License-Identifier: MIT
// The user's position drawn in its own pass, after the city and the route: the accuracy circle
// on the ground, then an arrow along the heading (a dot where it is unknown), a constant size
// on screen, bent with the scene and placed on the ground under it. Like the route it is never
// hidden: in full where it is in front, at kPuckHiddenAlpha behind buildings and blocks. Grey
// when the fix is stale. The frame and bend blocks are bound by the caller.
#pragma once

#include "gl/Objects.h"

#include <loamap/Camera.h>
#include <loamap/Navigation.h>

#include <glm/glm.hpp>

namespace loamap {

inline constexpr float kPuckSizePx = 28.0f;
inline constexpr float kPuckHiddenAlpha = 0.5f;
inline constexpr glm::vec4 kPuckColour{0.16f, 0.47f, 0.96f, 1.0f};
inline constexpr glm::vec4 kPuckStaleColour{0.55f, 0.57f, 0.60f, 1.0f};

class PuckPass {
  public:
    /** Draws `shown` on the ground at `groundZ` (pixel sizes times `pixelRatio`); returns the
     *  triangles drawn. */
    std::uint64_t draw(const gl::Program &program, const Camera &camera, int viewportHeight,
                       const ShownLocation &shown, double groundZ, float pixelRatio);

  private:
    gl::Mesh mQuad; // uploaded on first use (a GL context is current then)
};

} // namespace loamap
