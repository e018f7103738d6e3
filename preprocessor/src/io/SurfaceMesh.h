// SPDX-License-Identifier: MIT
// The surfaces of a 3D city model's building (planar polygons with holes, as vertex indices)
// as one triangle mesh (model/building.h ModelMesh): each surface triangulated in the plane it lies
// in (CGAL's constrained Delaunay, through the CGAL door), flat-shaded, every part of the building
// turned outward by the sign of its volume.
#pragma once

#include "model/model.h"

#include <cstdint>
#include <span>
#include <vector>

namespace loamap::prep {

/** One surface: its outer ring, then its holes; each ring indices into the vertices. */
using SurfaceRings = std::vector<std::vector<std::uint32_t>>;

struct SurfaceMeshStats {
    std::uint64_t nonPlanar = 0; ///< bent by more than kPlanarToleranceM: triangulated anyway
    std::uint64_t failed = 0;    ///< degenerate or self-intersecting: left out of the mesh
};

/** Vertices further than this from a surface's best plane make it non-planar (counted). */
inline constexpr double kPlanarToleranceM = 0.1;

/** The mesh of a building made of `parts` (each a list of surfaces), over `vertices` (local
 *  metres), with z measured from `groundZ` (the building's lowest vertex). Each part is oriented on
 * its own: its signed volume about its lowest centre decides, so a shell without a floor orients as
 * well as a closed one. Downward surfaces at the ground are left out (nothing sees them). Null when
 * no surface could be triangulated. */
std::shared_ptr<ModelMesh> meshOfSurfaces(std::span<const glm::dvec3> vertices,
                                          const std::vector<std::vector<SurfaceRings>> &parts,
                                          double groundZ, SurfaceMeshStats &stats);

/** The triangles of `mesh` whose centre lies over `footprint` (within `marginM` of it, for
 *  walls on its edge), as their own mesh; null when none. For a building whose surfaces
 *  project to several separate footprints. */
std::shared_ptr<ModelMesh> meshOver(const ModelMesh &mesh, const Polygon &footprint,
                                    double marginM);

} // namespace loamap::prep
