// SPDX-License-Identifier: MIT
// The route overlay that abstraction cannot hide (thesis 3.8.3): a ribbon drawn
// after the city, in full colour where it is in front (depth <=) and at `hiddenAlpha` where a
// building or block stands before it (depth >), so the route reads through every LOA, view
// and terrain. The part already travelled is dimmed. The frame and bend blocks are bound by the
// caller.
#pragma once

#include "gl/Objects.h"

#include <loamap/Camera.h>
#include <loamap/MapOptions.h>

#include <glm/glm.hpp>

#include <span>
#include <vector>

namespace loamap {

/** The ribbon's vertices: two per route point (left, right), and its triangle indices. */
struct RouteRibbon {
    struct Vertex {
        glm::vec3 point, previous, next;
        float side;
        float along; ///< metres along the route (in plan) to this point
    };
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices;
};
RouteRibbon routeRibbon(std::span<const glm::dvec3> pointsEnu);
/** Uploads `ribbon` with the attributes chunks/ribbon.glsl's programs read (`along` as
 *  LOAMAP_ATTR_FEATURE). */
void uploadRibbon(gl::Mesh &mesh, const RouteRibbon &ribbon);
/** The size of a pixel 1 m from the eye (m): the ribbon programs' u_metresPerPxAt1M. */
float metresPerPxAt1M(const Camera &camera, int viewportHeight);

class RoutePass {
  public:
    /** Keeps the ribbon of `pointsEnu` (ground points, lifted by the options when drawn); the
     *  next draw uploads it (no GL here). */
    void set(std::span<const glm::dvec3> pointsEnu);
    void clear();
    bool empty() const noexcept { return mRibbon.indices.empty(); }
    /** Forgets the GL objects (inside a gl::ContextLostScope); the next draw uploads again. */
    void forgetGl() { mMesh = gl::Mesh{}, mUploaded = false; }
    /** Both draws, the first `travelledM` metres dimmed (the part behind the user; < 0:
     *  none), at `opacity` (a cross-fade); returns the triangles drawn. */
    std::uint64_t draw(const gl::Program &program, const Camera &camera, int viewportHeight,
                       const RouteOverlayOptions &options, double travelledM = -1.0,
                       float opacity = 1.0f) const;

  private:
    RouteRibbon mRibbon; // kept: a lost context gets it again
    mutable gl::Mesh mMesh;
    mutable bool mUploaded = false;
};

} // namespace loamap
