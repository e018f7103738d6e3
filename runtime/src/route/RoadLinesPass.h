// SPDX-License-Identifier: MIT
// Roads never thinner than MapStyle::roadMinWidthPx on screen (thesis 3.8.3: roads are
// enlarged to stay legible): the road network's centrelines drawn as the route's ribbon
// (routeRibbon, chunks/ribbon.glsl) of that width in pixels, in the road's class colour,
// after the city. Where a road's own surface is wider it covers the ribbon; far away, where
// it shrinks below a pixel, the ribbon keeps it an unbroken line. Each road fades with the
// LOAs that draw it (NetworkRoad::firstLoa..lastLoa), as its surface does. Not in the id
// pass: picking finds the road's own surface. The frame, LOA and bend blocks are bound by the
// caller.
#pragma once

#include "gl/Objects.h"

#include <loamap/Camera.h>
#include <loamap/MapOptions.h>
#include <loamap/pack/Manifest.h>

namespace loamap {

class RoadLinesPass {
  public:
    /** Uploads the ribbons of every drawn road of `network` (none: nothing to draw). */
    void set(const pack::RoadNetwork &network);
    bool empty() const noexcept { return mMesh.indexCount == 0; }
    /** Draws them `style.roadMinWidthPx` wide; returns the triangles drawn. */
    std::uint64_t draw(const gl::Program &program, const Camera &camera, int viewportHeight,
                       const MapStyle &style) const;

  private:
    gl::Mesh mMesh;
};

} // namespace loamap
