// SPDX-License-Identifier: MIT
// A pack tile's mesh as the tile codecs decode it (runtime/src/codec/): what the tile cache
// uploads and what loamap-inspect checks and exports. For the tree only, never installed.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace loamap {

/** A decoded city or terrain tile: indexed triangles with a feature id per vertex. */
struct TileMesh {
    std::vector<glm::vec3> positions; ///< local ENU metres (z up)
    std::vector<glm::vec3> normals;
    std::vector<std::uint32_t> featureIds;
    std::vector<std::uint32_t> indices;
};

} // namespace loamap
