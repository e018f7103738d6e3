// SPDX-License-Identifier: MIT
// Roads never thinner than MapStyle::roadMinWidthPx on screen (thesis 3.8.3: roads are
// enlarged to stay legible): the road network's centrelines drawn as the route's ribbon
// (routeRibbon, chunks/ribbon.glsl) of that width in pixels, in the road's class colour,
// after the city. Where a road's own surface is wider it covers the ribbon; far away, where
// it shrinks below a pixel, the ribbon keeps it an unbroken line. Each road fades with the
// LOAs that draw it (NetworkRoad::firstLoa..lastLoa), as its surface does. Not in the id
// pass: picking finds the road's own surface. The frame, LOA and bend blocks are bound by the
// caller. The ribbons are stored in runs of one class and one grid square; a frame draws the
// runs in its frustum (through the bend) that reach beyond where every road of their class
// is at least twice the minimum wide on screen (nearer, the shader fades them all out). Each
// run is stored in versions, its centrelines simplified within 0, 1, 2, 4 ... 32 m (each kept
// where it saves a fifth of the triangles of the one before); a run draws the coarsest within
// a pixel where it comes nearest the eye, as the tiles do.
#pragma once

#include "gl/Objects.h"

#include <loamap/Camera.h>
#include <loamap/MapOptions.h>
#include <loamap/pack/Manifest.h>

#include <array>
#include <vector>

namespace loamap {

class RoadLinesPass {
  public:
    /** Uploads the ribbons of every drawn road of `network` (none: nothing to draw). */
    void set(const pack::RoadNetwork &network);
    bool empty() const noexcept { return mMesh.indexCount == 0; }
    /** Draws them `style.roadMinWidthPx` wide, each run at its coarsest version within a pixel
     *  (`farVersions` false: every run as it is); returns the triangles drawn. */
    std::uint64_t draw(const gl::Program &program, const Camera &camera, const Bend &bend,
                       int viewportWidth, int viewportHeight, const MapStyle &style,
                       bool farVersions = true) const;

    /** For each feature id below `idCount`: where `m`'s feature is the surface or casing of a
     *  road this pass draws as a line (a network road of that OSM way and a highway class,
     *  drawn in every LOA that holds the feature), the width the line fades out from: its
     *  class's usual width with its casing (m); else 0. Where both that and the surface itself
     *  are under the minimum on screen, the line, opaque, covers the surface, and a frame need
     *  not draw it. */
    std::vector<float> coveredWidths(const pack::Manifest &m, std::uint32_t idCount) const;

  private:
    struct Span {
        std::uint32_t first = 0, count = 0; // indices
    };
    struct Run {
        std::vector<Span> versions; // by tolerance
        int roadClass = 0;
        std::array<float, 6> box{}; // its roads' nodes: min x, y, z, max x, y, z (m)
    };
    gl::Mesh mMesh;
    std::vector<Run> mRuns; // by class (minor first), then by grid square
    std::vector<float> mToleranceM;
    struct Way {
        std::int64_t osmId;
        std::uint8_t firstLoa, lastLoa;
        bool operator<(const Way &o) const { return osmId < o.osmId; }
    };
    std::vector<Way> mWays; // the ways drawn and their LOAs, by OSM id
};

} // namespace loamap
